"""Restart files: where a run keeps them, how they are written, found again and removed.

A killed Snakemake job loses its declared outputs (``--rerun-incomplete`` deletes them before the
rerun), so a product's restarts live beside it, outside them: ``<dir>/restart/<stem>/<key>/``,
e.g. ``results/tiny/runs/twins/restart/seed1/<key>/``.  The key hashes everything the run's
result depends on (model, scene, seed, the input bed's bytes, :data:`RESTART_FORMAT`), so a
changed config or bed never resumes a stale state: restarts under any other key are deleted when
a run starts.  Each restart is one directory ``step<N>/`` holding the LAMMPS restart
(``state.restart``, plus ``state.restart.rigid`` when rigid bodies exist), what it lacks
(``forces.npz``: force and torque per atom) and the Python-side state (``state.json``); it is
written under a temporary name and renamed once complete, and the older one is removed after.
A finished run removes its key's directory.
"""

from __future__ import annotations

import hashlib
import os
import shutil
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np

from intruders.files import CorruptInputError, read_json, write_json
from intruders.hashing import config_hash
from intruders.kernel import parallel

#: bump when the saved Python state changes meaning, so old restarts are never misread
RESTART_FORMAT = 2


def restart_root(product: str | Path) -> Path:
    """Where the restarts of ``product`` live: beside it, never inside a declared output."""
    product = Path(product)
    return product.parent / "restart" / product.stem


def file_digest(path: str | Path) -> str:
    """SHA-256 of a file (the bed a run starts from is part of its restart key)."""
    digest = hashlib.sha256()
    with Path(path).open("rb") as handle:
        for block in iter(lambda: handle.read(1 << 20), b""):
            digest.update(block)
    return digest.hexdigest()


@dataclass(frozen=True)
class Checkpoint:
    """One complete restart: the LAMMPS restart file and the Python state saved with it."""

    directory: Path
    state: dict[str, Any]

    @property
    def restart_file(self) -> Path:
        return self.directory / "state.restart"

    def forces(self) -> dict[str, np.ndarray]:
        try:
            with np.load(self.directory / "forces.npz") as data:
                return {name: data[name] for name in data.files}
        except (OSError, ValueError, KeyError) as error:
            raise CorruptInputError(self.directory / "forces.npz", str(error)) from None

    @property
    def rigid_file(self) -> Path:
        """The rigid bodies' state, written by ``write_restart`` beside the restart file."""
        return self.directory / "state.restart.rigid"


class RestartStore:
    """The restarts of one run (one product, one key)."""

    def __init__(self, product: str | Path, *key_parts: Any) -> None:
        self.root = restart_root(product)
        self.key = config_hash(RESTART_FORMAT, *key_parts)
        self.directory = self.root / self.key

    @property
    def staging(self) -> Path:
        """Side products a run writes before it completes (snapshots), kept across a kill."""
        return self.directory / "staging"

    def clear_stale(self) -> None:
        """Delete restarts of any other key: they belong to a config or bed that has changed."""
        if parallel.is_root() and self.root.is_dir():
            for entry in self.root.iterdir():
                if entry.name != self.key:
                    shutil.rmtree(entry, ignore_errors=True)

    def latest(self) -> Checkpoint | None:
        """The newest complete restart of this key, if any."""
        if not self.directory.is_dir():
            return None
        steps = sorted(p for p in self.directory.glob("step*") if p.is_dir())
        for directory in reversed(steps):
            if all((directory / name).exists()
                   for name in ("state.json", "state.restart", "forces.npz")):
                try:
                    return Checkpoint(directory, read_json(directory / "state.json"))
                except CorruptInputError:
                    continue
        return None

    def save(self, sim: Any, step: int, state: dict[str, Any]) -> Path:
        """Write a restart of ``sim`` at ``step`` with ``state``; keep only this one.  On several
        MPI ranks all take part in the restart and the forces, rank 0 alone writes them."""
        final = self.directory / f"step{step:012d}"
        tmp = self.directory / f".step{step:012d}.tmp"
        root = parallel.is_root()
        if root:
            shutil.rmtree(tmp, ignore_errors=True)
            tmp.mkdir(parents=True)
        sim.write_restart(tmp / "state.restart")
        forces = sim.forces()
        if not root:
            return final
        np.savez(tmp / "forces.npz", **forces)
        write_json(tmp / "state.json", state)
        shutil.rmtree(final, ignore_errors=True)
        os.replace(tmp, final)
        for older in self.directory.glob("step*"):
            if older != final:
                shutil.rmtree(older, ignore_errors=True)
        return final

    def remove(self) -> None:
        """Forget this run's restarts (it has completed), and the empty folders above them."""
        if not parallel.is_root():
            return
        shutil.rmtree(self.directory, ignore_errors=True)
        for folder in (self.root, self.root.parent):
            try:
                folder.rmdir()
            except OSError:
                break
