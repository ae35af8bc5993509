"""Which MPI rank this process is: the one fact that both the kernel and the file writers need.

One rank is the default everywhere; the engine records the rank and size of its communicator when
LAMMPS opens (:func:`intruders.kernel.engine.open_lammps`), before which a process counts as rank
0 of 1.  What the ranks do together (gathering, reductions, re-launching a job under MPI) is
:mod:`intruders.kernel.parallel`.
"""

from __future__ import annotations

_world = {"rank": 0, "size": 1}


def record_world(rank: int, size: int) -> None:
    """Called by the engine when LAMMPS opens: this process's place in its communicator."""
    _world.update(rank=int(rank), size=int(size))


def rank() -> int:
    return _world["rank"]


def size() -> int:
    return _world["size"]


def is_root() -> bool:
    """True on rank 0 (and in every serial run): the one rank that writes files."""
    return _world["rank"] == 0


