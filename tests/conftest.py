"""Shared fixtures: the repository root and the default configuration."""

from __future__ import annotations

import copy
import os
import shutil
import sys
from pathlib import Path

import pytest
import yaml

ROOT = Path(__file__).resolve().parents[1]


@pytest.fixture(scope="session")
def root() -> Path:
    return ROOT


@pytest.fixture()
def default_config() -> dict:
    return copy.deepcopy(yaml.safe_load((ROOT / "config.yaml").read_text()))


def snakemake_command() -> list[str]:
    """The snakemake of this interpreter's environment."""
    exe = Path(sys.executable).with_name("snakemake")
    return [str(exe)] if exe.exists() else [shutil.which("snakemake") or "snakemake"]


@pytest.fixture(scope="session")
def snakemake_cmd() -> list[str]:
    return snakemake_command()


@pytest.fixture(scope="session")
def clean_env() -> dict[str, str]:
    """Environment without LD_LIBRARY_PATH: the project must find libmpi by itself."""
    env = dict(os.environ)
    env.pop("LD_LIBRARY_PATH", None)
    return env
