"""Load the LAMMPS library from the `lammps[mpi]` wheel, invisibly to users.

The PyPI wheel's ``liblammps.so`` links against ``libmpi.so.12``, which the ``mpich`` wheel puts in
``<prefix>/lib``; the dynamic loader does not look there.  Loading that library first with
``RTLD_GLOBAL`` satisfies the dependency without touching ``LD_LIBRARY_PATH``.
"""

from __future__ import annotations

import atexit
import ctypes
import functools
import os
import sys
from pathlib import Path
from typing import Any

from intruders import world

MPI_LIBRARY = "libmpi.so.12"


def _prefix_lib_dirs() -> list[Path]:
    """Directories where the mpich wheel may have put ``libmpi.so.12``."""
    candidates = [Path(sys.prefix) / "lib", Path(sys.base_prefix) / "lib"]
    return [d for d in candidates if (d / MPI_LIBRARY).exists()]


@functools.cache
def preload_mpi() -> str | None:
    """Load ``libmpi.so.12`` globally so that ``liblammps.so`` resolves; return its path."""
    for directory in _prefix_lib_dirs():
        path = directory / MPI_LIBRARY
        ctypes.CDLL(str(path), mode=ctypes.RTLD_GLOBAL)
        return str(path)
    return None


def open_lammps(log_path: str | os.PathLike[str] | None = None) -> Any:
    """Start an in-process LAMMPS instance writing its log to ``log_path`` (or nowhere)."""
    preload_mpi()
    import lammps  # noqa: PLC0415  (import only after libmpi is loaded)

    log = str(log_path) if log_path is not None else "none"
    lmp = lammps.lammps(cmdargs=["-screen", "none", "-log", log, "-nocite"])
    # several ranks when launched by srun/mpiexec (intruders.kernel.parallel): which one is this
    world.record_world(lmp.extract_setting("world_rank"), lmp.extract_setting("world_size"))
    _finalize_mpi_at_exit(lmp.lib)
    return lmp


@functools.cache
def _finalize_mpi_at_exit(lib: Any) -> None:
    """LAMMPS initialises MPI on first use; finalise it when the process ends.  Without this every
    process leaves its ``/dev/shm/mpich_shm_*`` segment behind, and the ranks of a later SLURM
    step with the same job id attach to the stale one and hang in ``MPI_Init``."""
    atexit.register(lib.lammps_mpi_finalize)


@functools.cache
def installed_styles() -> dict[str, frozenset[str]]:
    """Styles compiled into the installed engine, by category (pair, fix, compute, atom)."""
    lmp = open_lammps()
    try:
        return {
            category: frozenset(lmp.available_styles(category))
            for category in ("atom", "pair", "fix", "compute", "region")
        }
    finally:
        lmp.close()


@functools.cache
def lammps_version() -> str:
    """LAMMPS version as an integer date string, e.g. ``20250722``."""
    lmp = open_lammps()
    try:
        return str(lmp.version())
    finally:
        lmp.close()


#: the LAMMPS release the project pins, as LAMMPS numbers it: pyproject's ``lammps[mpi]`` and
#: envs/lammps.yaml name the same release (tests/test_tooling.py)
PINNED_LAMMPS_VERSION = "20250722"


def running_lammps_version() -> str:
    """The LAMMPS the jobs run: this process's where it imports one, else the pinned release
    (under ``--sdm conda`` the Snakemake process may have none, and the jobs run the LAMMPS of
    envs/lammps.yaml, which pins it)."""
    import importlib.util  # noqa: PLC0415

    if importlib.util.find_spec("lammps") is None:
        return PINNED_LAMMPS_VERSION
    return lammps_version()
