"""Provenance attributes stored with every product: config hash, engine version, git revision."""

from __future__ import annotations

import functools
import subprocess
from dataclasses import asdict
from pathlib import Path
from typing import Any

from intruders.config import config_hash
from intruders.kernel.engine import lammps_version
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


class DirtyTreeError(RuntimeError):
    """Publishing from a checkout with uncommitted changes: the record could not be reproduced."""


def clean_revision(where: str | Path = ".") -> str:
    """The checkout's commit, or :class:`DirtyTreeError`: a published study must come from a
    clean revision (tracked files as committed), so that its ``publish_git_revision`` says
    exactly what produced it."""
    revision = git_revision(str(where))
    if revision.endswith("-dirty") or revision == "unknown":
        raise DirtyTreeError(
            f"refusing to publish from {where}: revision {revision}; commit (or stash) the "
            "changes to tracked files first, then publish again")
    return revision


def run_provenance(model: Model, scene: Scene, seed: int,
                   workflow_dir: str | Path) -> dict[str, Any]:
    """Attributes identifying exactly what produced a run."""
    return {
        "config_hash": config_hash(model_identity(model), asdict(scene), seed),
        "model_config_hash": config_hash(model_identity(model)),
        "lammps_version": lammps_version(),
        "git_revision": git_revision(str(workflow_dir)),
    }
