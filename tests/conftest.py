"""Shared fixtures: the repository root, the default configuration, the smoke study."""

from __future__ import annotations

import copy
import inspect
import os
import shutil
import subprocess
import sys
from pathlib import Path

import pytest
import yaml

from intruders.config import read_study_config

ROOT = Path(__file__).resolve().parents[1]


@pytest.fixture(scope="session")
def root() -> Path:
    return ROOT


@pytest.fixture()
def default_config() -> dict:
    """config.yaml as the workflow reads it: its model catalogue (model_files) merged in."""
    return copy.deepcopy(read_study_config(ROOT / "config.yaml", ROOT))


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


TINY = "configs/smoke.yaml"


def config_error(config: dict, check_engine: bool = False) -> Exception:
    """The ConfigError a config stops with (the test fails if it resolves)."""
    from intruders.config import ConfigError, resolve_config

    with pytest.raises(ConfigError) as info:
        resolve_config(config, check_engine=check_engine)
    return info.value


@pytest.fixture(scope="session")
def tiny_results(root, tmp_path_factory, snakemake_cmd, clean_env):
    """The smoke study run once by real Snakemake (and the sinker, the smoke sensitivity study,
    calibration and stability sweep): (results/tiny, config).
    Session-wide, because the determinism and resume tests compare against it."""
    out = tmp_path_factory.mktemp("tiny")
    result = subprocess.run(
        snakemake_cmd + ["--cores", "2", "--configfile", TINY, "--config", f"results_dir={out}",
                         "--", "all", f"{out}/tiny/runs/sinker/seed1.nc", "sensitivity",
                         "calibration", "stability"],
        cwd=root, capture_output=True, text=True, env=clean_env, timeout=900)
    assert result.returncode == 0, result.stderr[-4000:]
    config = yaml.safe_load((root / TINY).read_text())
    return out / "tiny", config


@pytest.fixture(scope="session")
def smoke_report(tiny_results, tmp_path_factory, root, snakemake_cmd, clean_env) -> Path:
    """``snakemake --report`` of the smoke study, built once for the tests that read it."""
    out, _ = tiny_results
    report = tmp_path_factory.mktemp("report") / "report.html"
    built = subprocess.run(
        snakemake_cmd + ["--configfile", TINY, "--config", f"results_dir={out.parent}",
                         "--report", str(report)],
        cwd=root, capture_output=True, text=True, env=clean_env, timeout=300)
    assert built.returncode == 0, built.stderr[-3000:]
    return report


#: fixtures that run real Snakemake and LAMMPS end to end: a test using one is ``slow``
SLOW_FIXTURES = {"tiny_results", "slurm_run", "snakemake_cmd"}


#: calls that start LAMMPS in the test's own process: a test making one is ``slow`` too
ENGINE_CALLS = ("Simulation(", "release_run(", "lattice_bed(", "relax_bed(", "prepare_bed(",
                "pour_bed(", "open_lammps(")


def _calls_the_engine(item: pytest.Item) -> bool:
    function = getattr(item, "function", None)
    try:
        source = inspect.getsource(function) if function is not None else ""
    except (OSError, TypeError):
        return False
    return any(call in source for call in ENGINE_CALLS)


def pytest_collection_modifyitems(items: list[pytest.Item]) -> None:
    """Mark the end-to-end tests and those that run LAMMPS themselves ``slow``, so ``pytest -m
    "not slow"`` is a quick loop; the README's plain ``pytest`` still runs everything."""
    for item in items:
        if SLOW_FIXTURES & set(getattr(item, "fixturenames", ())) or _calls_the_engine(item):
            item.add_marker(pytest.mark.slow)
