"""A running LAMMPS instance: feeds commands, times the engine, reads particles back.

Commands are also appended to ``<log>.in`` so every run leaves a replayable input beside its log.
"""

from __future__ import annotations

import time
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np

from intruders.engine import open_lammps
from intruders.lammps_input import run_command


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


class Simulation:
    """Thin wrapper over an in-process LAMMPS instance."""

    def __init__(self, log_path: str | Path | None = None) -> None:
        self.log_path = Path(log_path) if log_path is not None else None
        self.lmp: Any = open_lammps(self.log_path)
        self.engine_cpu_s = 0.0
        self.steps_run = 0
        self._has_run = False
        self._script = self.log_path.with_suffix(".in") if self.log_path else None
        if self._script:
            self._script.write_text("")

    def commands(self, commands: list[str]) -> None:
        """Execute commands in order (and record them)."""
        if self._script:
            with self._script.open("a") as handle:
                handle.write("\n".join(commands) + "\n")
        start = time.process_time()
        self.lmp.commands_list(commands)
        self.engine_cpu_s += time.process_time() - start

    def run(self, steps: int) -> None:
        """Advance ``steps`` time steps; the first call does the full setup."""
        self.commands([run_command(steps, first=not self._has_run)])
        self._has_run = True
        self.steps_run += steps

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
        """Copy out all local particles, sorted by id."""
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
