"""MPI ranks of the in-process engine: who writes, decisions all ranks share, re-launching a job.

One rank is the default everywhere.  A job whose resources ask for ``tasks`` > 1 and an ``mpi``
launcher (``srun`` in the SLURM profile, for the 3D models) re-runs its own Snakemake script as
``<mpi> -n <tasks> python <script>`` (:func:`relaunch_under_mpi`): every rank executes the same
Python, LAMMPS splits the particles among them,
:meth:`intruders.kernel.simulation.Simulation.particles` gathers them back so every rank takes the
same decisions, and rank 0 alone writes files.

The rank and size are those of the engine's communicator, recorded when LAMMPS opens
(:func:`intruders.kernel.engine.open_lammps`); before that a process counts as rank 0 of 1.
"""

from __future__ import annotations

import ctypes
import os
import shlex
import shutil
import subprocess
import sys
from typing import Any

from intruders.kernel.engine import preload_mpi
from intruders.world import is_root, rank, size

__all__ = ["any_rank", "is_root", "launch_command", "rank", "relaunch_under_mpi", "size", "total"]

CHILD_ENV = "INTRUDERS_MPI_RANK"  # set in the ranks a job re-launched itself as

# MPICH ABI handles (libmpi.so.12: MPICH, Intel MPI, Cray MPICH), from mpich's mpi.h
_MPICH = {"MPI_COMM_WORLD": 0x44000000, "MPI_DOUBLE": 0x4C00080B, "MPI_SUM": 0x58000003,
          "MPI_MAX": 0x58000001}


def _allreduce(value: float, op: str) -> float:
    """``MPI_Allreduce`` of one double over the world (``op``: ``"MAX"`` or ``"SUM"``)."""
    try:
        from mpi4py import MPI  # noqa: PLC0415  (conda environments may bring it)

        return float(MPI.COMM_WORLD.allreduce(value, op=getattr(MPI, op)))
    except ImportError:
        pass
    path = preload_mpi()
    if path is None:
        raise RuntimeError("several MPI ranks but neither mpi4py nor libmpi.so.12 is available")
    lib = ctypes.CDLL(path)
    send, recv = ctypes.c_double(value), ctypes.c_double(0.0)
    code = lib.MPI_Allreduce(ctypes.byref(send), ctypes.byref(recv), 1,
                             ctypes.c_int(_MPICH["MPI_DOUBLE"]), ctypes.c_int(_MPICH[f"MPI_{op}"]),
                             ctypes.c_int(_MPICH["MPI_COMM_WORLD"]))
    if code != 0:
        raise RuntimeError(f"MPI_Allreduce failed with code {code}")
    return recv.value


def any_rank(flag: bool) -> bool:
    """True on every rank when it is true on any: for decisions taken from a rank's own clock."""
    return flag if size() == 1 else _allreduce(float(bool(flag)), "MAX") > 0


def total(value: float) -> float:
    """Sum over the ranks (CPU seconds of the whole job)."""
    return value if size() == 1 else _allreduce(float(value), "SUM")


def launch_command(resources: Any, script: str) -> list[str] | None:
    """The command that re-runs ``script`` on the job's MPI ranks, or None to stay serial.

    Serial when: this already is a rank; ``tasks`` <= 1 or no ``mpi`` launcher; the launcher is
    not installed; or it is ``srun`` outside a SLURM allocation (a laptop: the 3D models ask for
    ``srun`` but run on one rank there).
    """
    if os.environ.get(CHILD_ENV) is not None:
        return None
    tasks = int(getattr(resources, "tasks", 1) or 1)
    launcher = shlex.split(str(getattr(resources, "mpi", "") or ""))
    if tasks <= 1 or not launcher:
        return None
    # on PATH, or beside this interpreter (the mpich wheel's mpiexec in an unactivated venv)
    found = shutil.which(launcher[0]) or shutil.which(launcher[0], path=os.path.dirname(
        sys.executable))
    if found is None:
        return None
    launcher[0] = found
    if os.path.basename(launcher[0]) == "srun" and "SLURM_JOB_ID" not in os.environ:
        return None
    return [*launcher, "-n", str(tasks), sys.executable, script]


def relaunch_under_mpi(snakemake: Any) -> None:
    """In a Snakemake script: run this same script on ``resources.tasks`` MPI ranks, then exit.

    Returns at once (and the script goes on serially) where :func:`launch_command` says serial.
    Each rank unpickles the same ``snakemake`` object from the script file Snakemake wrote.
    """
    command = launch_command(snakemake.resources, os.path.abspath(sys.argv[0]))
    if command is None:
        return
    env = dict(os.environ, **{CHILD_ENV: "1"})
    print(f"intruders: {shlex.join(command)}", file=sys.stderr, flush=True)
    sys.exit(subprocess.run(command, env=env).returncode)
