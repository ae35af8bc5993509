"""Which engine made a committed run or bed, and whether it is the engine that runs now.

A committed run stands in for a release only where the release would write it: the same config
(its hash, :mod:`intruders.store.committed`) and the same engine.  The engine is LAMMPS's release
(a run's ``lammps_version`` attribute; a bed's ``relaxed.data`` header, which ``write_data``
writes itself) and, for a model on the compiled kernel (``engine.kernel: compiled``), the
digest of the kernel's sources (``kernel_sources_sha256``, what its build record holds: a kernel
loads only when its record names the present sources and the running LAMMPS).

Runs and beds record the kernel's digest since it became part of the match.  The kernel runs
committed before (the 33 of the main job, made at 78ecdfd) do not: they are taken as made from
:data:`UNRECORDED_KERNEL_SOURCES`, the sources of the commit that began the record.  What
changed in the kernel between them (019ef3e, ae6464c) moved code, not the law: the kernel is
held to ``pair granular``'s forces and torques to round-off, contact by contact, with every
change (tests/test_contact_kernel.py; ae6464c left that test's worst values unchanged to the
bit), so a release today differs from them by round-off only, which these packings amplify into
a new sample of the seed, as a run made on another machine is (docs/restarts.md).  Any later
change of the kernel's sources re-plans them with every run that records its digest.
"""

from __future__ import annotations

import re
from collections.abc import Mapping
from dataclasses import dataclass
from datetime import datetime
from pathlib import Path
from typing import Any

from intruders.kernel.engine import running_lammps_version
from intruders.kernel.native.build import sources_digest
from intruders.models import Model

#: the kernel's sources at the commit that began recording them: what a kernel run that records
#: no digest is taken as made from (the module's docstring says why)
UNRECORDED_KERNEL_SOURCES = "f4f1cdccc8ff1449ae6d6b92deb1d5b5b61d63e91e802e94bdc5b75426b5edbb"
#: the header ``write_data`` gives a LAMMPS data file: ``... write_data, version 22 Jul 2025, ...``
_DATA_VERSION = re.compile(r"write_data, version (\d{1,2} [A-Z][a-z]{2} \d{4})")


@dataclass(frozen=True)
class Engine:
    """What makes a run besides its config: LAMMPS's release (its numeric date, ``20250722``)
    and the compiled kernel's sources digest."""

    lammps_version: str
    kernel_sources_sha256: str


def current_engine() -> Engine:
    """The engine this checkout's jobs run (:func:`intruders.kernel.engine.running_lammps_version`
    and the kernel's present sources)."""
    return Engine(running_lammps_version(), sources_digest())


def data_file_version(path: str | Path) -> str:
    """The LAMMPS release that wrote a data file, from its header (``""`` where it names none)."""
    with open(path, encoding="utf-8", errors="replace") as file:
        match = _DATA_VERSION.search(file.readline())
    if not match:
        return ""
    return datetime.strptime(match.group(1), "%d %b %Y").strftime("%Y%m%d")


def engine_mismatch(recorded: Mapping[str, Any], model: Model, engine: Engine) -> str | None:
    """Why what ``recorded`` (a run's attributes, or a bed's record) names was made by another
    engine than ``engine`` for ``model`` (None: by this one)."""
    version = str(recorded.get("lammps_version") or "")
    if version != engine.lammps_version:
        return (f"made by LAMMPS {version or '(not recorded)'}, this is LAMMPS "
                f"{engine.lammps_version}")
    if model.engine.kernel != "compiled":
        return None
    digest = str(recorded.get("kernel_sources_sha256") or "") or UNRECORDED_KERNEL_SOURCES
    if digest != engine.kernel_sources_sha256:
        return (f"made by the compiled kernel from other sources (sha256 {digest[:12]}, the "
                f"present {engine.kernel_sources_sha256[:12]})")
    return None


def per_model(mismatches: Mapping[tuple[str, str], list[Path]], what: str) -> list[str]:
    """One line per (model, reason) of the committed ``what`` (runs, beds) another engine made."""
    return [f"{len(paths)} committed {what} of {model} (first {paths[0]}): {reason}"
            for (model, reason), paths in sorted(mismatches.items())]
