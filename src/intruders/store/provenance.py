"""Provenance attributes stored with every product: config hash, engine version, git revision."""

from __future__ import annotations

import functools
import hashlib
import subprocess
from collections.abc import Mapping
from dataclasses import asdict
from pathlib import Path
from typing import Any

from intruders.config import config_hash
from intruders.kernel.engine import lammps_version
from intruders.kernel.native.build import sources_digest
from intruders.models import Model, model_dict, model_identity
from intruders.scenes import Scene


@functools.cache
def git_revision(where: str = ".") -> str:
    """Commit of the workflow checkout, with ``-dirty`` if it has uncommitted changes."""
    try:
        rev = subprocess.run(["git", "-C", where, "rev-parse", "HEAD"], capture_output=True,
                             text=True, check=True).stdout.strip()
        return rev + ("-dirty" if changed_files(where) else "")
    except (OSError, subprocess.CalledProcessError):
        return "unknown"


#: where this process imports the package from (its checkout, for an editable install)
PACKAGE_DIR = Path(__file__).resolve().parents[1]


def code_revision(workflow_dir: str | Path = ".", package_dir: str | Path = PACKAGE_DIR) -> str:
    """Revision of the code a job runs: the workflow checkout's, or both where they differ.

    The rules and scripts come from the workflow checkout, the ``intruders`` package from
    wherever Python imports it.  An editable install made in one checkout and used from
    another (a worktree) would run one revision's package under another's label; then the
    record names both (``<workflow>+package:<package>``), so a clean-looking label can never
    hide other code.
    """
    workflow = git_revision(str(workflow_dir))
    package = git_revision(str(package_dir))
    return workflow if package in (workflow, "unknown") else f"{workflow}+package:{package}"


class DirtyTreeError(RuntimeError):
    """Publishing from a checkout with uncommitted changes: the record could not be reproduced."""


def file_sha256(path: str | Path) -> str:
    """A file's SHA-256 (hex): what a publication manifest records of each file it wrote."""
    return hashlib.sha256(Path(path).read_bytes()).hexdigest()


def changed_files(where: str | Path) -> list[str]:
    """Tracked files of the checkout that differ from its commit (paths relative to its root)."""
    out = subprocess.run(["git", "-C", str(where), "status", "--porcelain", "-uno"],
                         capture_output=True, text=True, check=True).stdout
    return [line[3:].split(" -> ")[-1] for line in out.splitlines() if line.strip()]


def earlier_parts(markers_dir: str | Path, where: str | Path = ".") -> dict[str, str]:
    """{path: SHA-256} of the files the publication markers in ``markers_dir`` (``<results>/
    published/<part>.txt``: a ``revision`` line, then ``sha256  path`` per file written) say
    were published from the checkout's current commit; markers of other commits count for
    nothing."""
    head = git_revision(str(where)).removesuffix("-dirty")
    files: dict[str, str] = {}
    for marker in sorted(Path(markers_dir).glob("*.txt")):
        lines = marker.read_text().splitlines()
        if not lines or lines[0] != f"revision {head}":
            continue
        for line in lines[1:]:
            sha, _, path = line.partition("  ")
            files[path] = sha
    return files


def clean_revision(where: str | Path = ".", package_dir: str | Path = PACKAGE_DIR,
                   published: Mapping[str, str] | None = None) -> str:
    """The checkout's commit, or :class:`DirtyTreeError`: a published study must come from a
    clean revision (tracked files as committed), so that its ``publish_git_revision`` says
    exactly what produced it.  ``published`` (path under the checkout -> SHA-256): files an
    earlier part of the same publication wrote from this commit (``snakemake publish`` runs
    every part in one go); a change is tolerated only where the file is still exactly that."""
    revision = code_revision(where, package_dir)
    if published and revision.endswith("-dirty") and "+package:" not in revision:
        unexplained = [path for path in changed_files(where)
                       if published.get(path) != file_sha256(Path(where, path))]
        if not unexplained:
            revision = revision.removesuffix("-dirty")
    if "-dirty" in revision or "+package:" in revision or revision == "unknown":
        raise DirtyTreeError(
            f"refusing to publish from {where}: revision {revision}; commit (or stash) the "
            "changes to tracked files first, and import the package from this checkout "
            "(PYTHONPATH=src), then publish again")
    return revision


@functools.cache
def host_cpu() -> str:
    """The processor a job ran on (``model name`` of /proc/cpuinfo, else the platform's word):
    CPU seconds measured on one machine are not another's (docs/benchmarks.md: the same release
    ran 2x slower per core on one machine of this workplace than on another)."""
    try:
        for line in Path("/proc/cpuinfo").read_text().splitlines():
            if line.startswith("model name"):
                return line.split(":", 1)[1].strip()
    except OSError:
        pass
    import platform  # noqa: PLC0415

    return platform.processor() or platform.machine() or "unknown"


#: the parts of a model that make its bed (a release's settings are not among them)
BED_PARTS = ("dimension", "time_step_s", "container", "bed", "contact", "relax", "engine")


def bed_hash(model: Model) -> str:
    """The hash of what makes a model's bed: changing it re-makes the bed (the bed rules' params),
    and a committed bed stands in only while it is the current one
    (:mod:`intruders.store.committed`)."""
    parts = model_dict(model)
    return config_hash({part: parts[part] for part in BED_PARTS})


def release_hash(model: Model, scene: Scene) -> str:
    """The hash of a release's model identity and scene, seeds aside: the release rule's params,
    so that a changed model or scene re-runs its releases (Snakemake's params trigger)."""
    return config_hash(model_identity(model), asdict(scene))


def run_config_hash(model: Model, scene: Scene, seed: int) -> str:
    """The hash that names one run: the model's identity, the scene and the seed (what a
    committed run or a committed dataset is checked against, :mod:`intruders.store.committed`)."""
    return config_hash(model_identity(model), asdict(scene), seed)


def kernel_provenance(model: Model) -> dict[str, str]:
    """What a model on the compiled kernel records of it: the digest of the kernel's sources
    (``kernel_sources_sha256``, the one its build record holds: a kernel loads only when its
    record names the present sources, :func:`intruders.kernel.native.library_path`); nothing for
    a model on ``pair granular``."""
    if model.engine.kernel != "compiled":
        return {}
    return {"kernel_sources_sha256": sources_digest()}


def run_provenance(model: Model, scene: Scene, seed: int,
                   workflow_dir: str | Path) -> dict[str, Any]:
    """Attributes identifying exactly what produced a run: its config, the engine (LAMMPS's
    release and, on the compiled kernel, its sources), the code and the processor."""
    return {
        "config_hash": run_config_hash(model, scene, seed),
        "model_config_hash": config_hash(model_identity(model)),
        "lammps_version": lammps_version(),
        **kernel_provenance(model),
        "git_revision": code_revision(str(workflow_dir)),
        "host_cpu": host_cpu(),
    }
