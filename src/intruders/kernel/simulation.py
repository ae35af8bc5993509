"""A running LAMMPS instance: feeds commands, times the engine, reads particles back.

Commands are also appended to ``<log>.in`` so every run leaves a replayable input beside its log.
A run that resumes from a restart appends to both instead of starting them over, so the log of
a killed and resumed job tells the whole story.
"""

from __future__ import annotations

import sys
import time
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np

from intruders.kernel import parallel
from intruders.kernel.engine import open_lammps
from intruders.kernel.lammps_input import run_command
from intruders.safety import check_command, lammps_path


@dataclass
class Particles:
    """A snapshot of all particles, ordered by atom id (SI)."""

    ids: np.ndarray
    types: np.ndarray
    positions: np.ndarray  # (n, 3)
    velocities: np.ndarray  # (n, 3)
    omegas: np.ndarray  # (n, 3)
    radii: np.ndarray
    masses: np.ndarray


#: commands after which the next run needs LAMMPS's setup (:meth:`Simulation.run`)
ATOMS_CHANGED = frozenset({"create_atoms", "delete_atoms"})


class Simulation:
    """Thin wrapper over an in-process LAMMPS instance."""

    def __init__(self, log_path: str | Path | None = None, append: bool = False) -> None:
        self.log_path = Path(log_path) if log_path is not None else None
        self._script = self.log_path.with_suffix(".in") if self.log_path else None
        if append and self.log_path is not None:
            self.lmp: Any = open_lammps(None)
            self.lmp.command(f"log {lammps_path(self.log_path)} append")
        else:
            self.lmp = open_lammps(self.log_path)
        self.engine_cpu_s = 0.0
        self.steps_run = 0
        self._setup_due = True  # the first run sets up; so does the first after atoms changed
        if not parallel.is_root():
            self._script = None  # rank 0 alone writes (intruders.kernel.parallel)
        if self._script and not (append and self._script.exists()):
            self._script.write_text("")

    def commands(self, commands: list[str]) -> None:
        """Execute commands in order (and record them).

        Each is checked to be one line and handed to LAMMPS on its own (``command``, never
        ``commands_list``, which splits a string at embedded newlines): one string can never
        become two commands (:mod:`intruders.safety`).
        """
        for command in commands:
            check_command(command)
        if any((command.split() or [""])[0] in ATOMS_CHANGED for command in commands):
            self._setup_due = True
        if self._script:
            with self._script.open("a") as handle:
                handle.write("\n".join(commands) + "\n")
        start = time.process_time()
        for command in commands:
            self.lmp.command(command)
        self.engine_cpu_s += time.process_time() - start

    def run(self, steps: int) -> int:
        """Advance ``steps`` time steps; return how many were run: fewer when a ``fix halt``
        guard stopped the run early.

        The first run does LAMMPS's full setup, and so does the first after a command of
        :data:`ATOMS_CHANGED` (each pour batch's); the others go on with ``pre no``.  Without a
        setup a created atom starts from whatever its force slot held (``create_atoms`` does not
        clear it: in a process that had freed memory before, pytest's, it kicked poured 2D
        grains off their plane by ~1e-9 m) and is missing from the neighbour list and the ghosts
        until a build.  The setup evaluates every atom's forces afresh, at the full-step
        velocities, where a ``pre no`` chunk goes on with the last step's (evaluated at the
        half-step velocities): the next step differs by rounding and by O(dt) in the
        velocity-dependent damping, both valid integrations.  Runs that create nothing keep
        ``pre no`` (relaxations, lattice falls, releases: their first run is their only setup)."""
        before = self.timestep
        self.commands([run_command(steps, first=self._setup_due)])
        self._setup_due = False
        advanced = self.timestep - before
        self.steps_run += advanced
        return advanced

    def write_restart(self, path: str | Path) -> None:
        """A LAMMPS restart file of the current state (kept out of the replayable input: it is
        bookkeeping, and between runs it leaves the trajectory bit-identical, as measured)."""
        start = time.process_time()
        self.lmp.command(f"write_restart {lammps_path(path)}")
        self.engine_cpu_s += time.process_time() - start

    def note(self, text: str) -> None:
        """A line in the LAMMPS log (progress, resume notices), once: a comment, which LAMMPS
        echoes into its log as it is (a ``print`` was echoed and then printed: every line twice);
        the input records it as the same comment."""
        if not parallel.is_root():
            return  # when to report is each rank's own clock: rank 0 alone writes, as it logs
        comment = check_command(f"# {text}")
        if self._script:
            with self._script.open("a") as handle:
                handle.write(f"{comment}\n")
        self.lmp.command(comment)

    @staticmethod
    def tell(text: str) -> None:
        """A line on the terminal: stderr, which Snakemake shows (rank 0 alone, as for notes)."""
        if parallel.is_root():
            print(text, file=sys.stderr, flush=True)

    def forces(self) -> dict[str, np.ndarray]:
        """Force and torque on every atom, by id: what the next step's first half-kick uses and a
        restart file does not keep (on several ranks: gathered, every rank gets all)."""
        if parallel.size() > 1:
            return {"id": self._gather("id", 0, 1).astype(np.int64),
                    "f": self._gather("f", 1, 3), "torque": self._gather("torque", 1, 3)}
        nlocal = int(self.lmp.extract_global("nlocal"))
        grab = self.lmp.numpy.extract_atom
        return {name: np.array(grab(name, nelem=nlocal), copy=True)
                for name in ("id", "f", "torque")}

    def setup_from_restart(self, saved: dict[str, np.ndarray], disc: bool) -> None:
        """The first setup after ``read_restart``, made as close to the uninterrupted run as
        LAMMPS allows (``docs/restarts.md``).

        Setup evaluates forces, and granular forces depend on velocity: the run had evaluated
        them with the half-step velocity, the restart holds the full-step one, and the setup pass
        rescales the tangential history of sliding contacts with whatever velocity it sees.  So
        setup runs on the half-step velocities rebuilt from the saved forces; then the full-step
        velocities come back and the saved forces replace the setup's, for the first half-kick.
        """
        grab = self.lmp.numpy.extract_atom
        nlocal = int(self.lmp.extract_global("nlocal"))
        ids = np.array(grab("id", nelem=nlocal), copy=True)
        order = np.argsort(saved["id"])
        at = order[np.searchsorted(saved["id"][order], ids)]
        f, torque = saved["f"][at], saved["torque"][at]
        v, omega = grab("v", nelem=nlocal), grab("omega", nelem=nlocal)
        mass, radius = grab("rmass", nelem=nlocal), grab("radius", nelem=nlocal)
        full = {i: (vel.copy(), om.copy()) for i, vel, om in zip(ids, v, omega, strict=True)}
        half_dt = 0.5 * float(self.lmp.extract_global("dt"))
        inertia = (0.5 if disc else 0.4) * radius**2 * mass
        v[:] = v - (half_dt / mass)[:, None] * f
        omega[:] = omega - (half_dt / inertia)[:, None] * torque
        self.run(0)
        nlocal = int(self.lmp.extract_global("nlocal"))
        ids = np.array(grab("id", nelem=nlocal), copy=True)  # setup sorts atoms
        at = order[np.searchsorted(saved["id"][order], ids)]
        v, omega = grab("v", nelem=nlocal), grab("omega", nelem=nlocal)
        for k, i in enumerate(ids):
            v[k], omega[k] = full[i]
        grab("f", nelem=nlocal)[:] = saved["f"][at]
        grab("torque", nelem=nlocal)[:] = saved["torque"][at]

    @property
    def timestep(self) -> int:
        """LAMMPS's step counter (continues across a restart)."""
        return int(self.lmp.extract_global("ntimestep"))

    @property
    def natoms(self) -> int:
        return int(self.lmp.get_natoms())

    @property
    def time_s(self) -> float:
        return float(self.lmp.get_thermo("time"))

    def kinetic_energy_J(self) -> float:
        """Translational kinetic energy of all particles (J): compute ``kinetic`` (``ke`` style)."""
        return float(self.lmp.extract_compute("kinetic", 0, 0))

    def particles(self) -> Particles:
        """Copy out all particles, sorted by id (on several ranks: gathered from all of them, so
        that every rank sees the same particles and takes the same decisions)."""
        if parallel.size() > 1:
            return self._gathered_particles()
        nlocal = int(self.lmp.extract_global("nlocal"))
        grab = self.lmp.numpy.extract_atom

        def arr(name: str) -> np.ndarray:
            return np.array(grab(name, nelem=nlocal), copy=True)

        ids = arr("id").astype(np.int64)
        order = np.argsort(ids)
        return Particles(
            ids=ids[order],
            types=arr("type")[order],
            positions=arr("x").reshape(nlocal, 3)[order],
            velocities=arr("v").reshape(nlocal, 3)[order],
            omegas=arr("omega").reshape(nlocal, 3)[order],
            radii=arr("radius")[order],
            masses=arr("rmass")[order],
        )

    def _gather(self, name: str, dtype: int, count: int) -> np.ndarray:
        """A per-atom quantity of all ranks' atoms (in rank order; sort by the gathered ids)."""
        values = np.ctypeslib.as_array(self.lmp.gather_atoms_concat(name, dtype, count))
        return values.reshape(self.natoms, count) if count > 1 else values.copy()

    def _gathered_particles(self) -> Particles:
        ids = self._gather("id", 0, 1).astype(np.int64)
        order = np.argsort(ids)
        return Particles(
            ids=ids[order],
            types=self._gather("type", 0, 1)[order],
            positions=self._gather("x", 1, 3)[order],
            velocities=self._gather("v", 1, 3)[order],
            omegas=self._gather("omega", 1, 3)[order],
            radii=self._gather("radius", 1, 1)[order],
            masses=self._gather("rmass", 1, 1)[order],
        )

    def fix_values(self, fix_id: str, count: int) -> np.ndarray:
        """A fix's global output as an array: its scalar when ``count`` is 1, else its vector."""
        if count == 1:
            return np.array([float(self.lmp.extract_fix(fix_id, 0, 0))])
        return np.array([float(self.lmp.extract_fix(fix_id, 0, 1, k)) for k in range(count)])

    def variables(self, names: list[str]) -> np.ndarray:
        """Current values of equal-style variables."""
        return np.array([float(self.lmp.extract_variable(name)) for name in names])

    def close(self) -> None:
        self.lmp.close()

    def __enter__(self) -> Simulation:
        return self

    def __exit__(self, *exc: object) -> None:
        self.close()
