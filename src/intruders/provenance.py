"""Provenance attributes stored with every product: config hash, engine version, git revision."""

from __future__ import annotations

import functools
import subprocess
from dataclasses import asdict
from pathlib import Path
from typing import Any

from intruders.config import config_hash
from intruders.engine import lammps_version
from intruders.models import Model, model_identity
from intruders.scenes import Scene


@functools.cache
def git_revision(where: str = ".") -> str:
    """Commit of the workflow checkout, with ``-dirty`` if it has uncommitted changes."""
    try:
        rev = subprocess.run(["git", "-C", where, "rev-parse", "HEAD"], capture_output=True,
                             text=True, check=True).stdout.strip()
        dirty = subprocess.run(["git", "-C", where, "status", "--porcelain", "-uno"],
                               capture_output=True, text=True, check=True).stdout.strip()
        return rev + ("-dirty" if dirty else "")
    except (OSError, subprocess.CalledProcessError):
        return "unknown"


def run_provenance(model: Model, scene: Scene, seed: int,
                   workflow_dir: str | Path) -> dict[str, Any]:
    """Attributes identifying exactly what produced a run."""
    return {
        "config_hash": config_hash(model_identity(model), asdict(scene), seed),
        "model_config_hash": config_hash(model_identity(model)),
        "lammps_version": lammps_version(),
        "git_revision": git_revision(str(workflow_dir)),
    }
