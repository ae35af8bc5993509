"""The compiled contact kernel: ``pair_style intruders/granular``, loaded into LAMMPS as a plugin.

``pair granular`` evaluates the project's law (``hertz/material``, ``tsuji`` or
``coeff_restitution`` damping, ``mindlin`` tangential with history) through a chain of sub-model
objects per contact; this kernel is that one law compiled (this folder's C++, written for the
project), with the tangential history kept by its own companion fix (``fix intruders/history``:
per-atom, keyed by the partner's tag, carried through sorting, rank exchange and restart files).
Its forces and torques equal ``pair granular``'s to round-off, contact by contact
(``tests/test_contact_kernel.py``); a model chooses it with ``engine.kernel: compiled``.

``pip install`` compiles it (``setup.py``, against the installed wheel's headers); an environment
without pip runs ``python -m intruders.kernel.native build`` once.  At load the library's record
must name the running LAMMPS and the present sources, else the load stops naming both.
"""

from __future__ import annotations

import json
import sys
from pathlib import Path

from intruders.kernel.native.build import HERE, LIBRARY_STEM, record_path, sources_digest

#: the pair style the kernel registers (its companion fix, ``intruders/history``, it adds itself)
PAIR_STYLE = "intruders/granular"
#: the kernel's walls: every flat wall pair of the cell in one fix, the same law
WALLS_FIX_STYLE = "intruders/walls"


class KernelUnavailableError(RuntimeError):
    """The compiled kernel is missing, stale or built for another LAMMPS."""


def environment_library() -> Path:
    """Where ``python -m intruders.kernel.native build`` puts the kernel for this environment."""
    return Path(sys.prefix) / "lib" / "intruders" / f"{LIBRARY_STEM}.so"


def candidate_libraries() -> list[Path]:
    """Built kernels, the package's own (pip's build) first."""
    found = sorted(HERE.glob(f"{LIBRARY_STEM}*.so"))
    if environment_library().exists():
        found.append(environment_library())
    return found


def kernel_record(library: Path) -> dict[str, object]:
    path = record_path(library)
    if not path.exists():
        raise KernelUnavailableError(f"{library} has no build record {path.name}: rebuild it")
    return json.loads(path.read_text())


def library_path(lammps_version: str | int) -> Path:
    """The built kernel for the running LAMMPS (its numeric date) and these sources."""
    libraries = candidate_libraries()
    if not libraries:
        raise KernelUnavailableError(
            "the compiled contact kernel (engine.kernel: compiled) is not built: run "
            "`pip install -e .` (needs g++) or `python -m intruders.kernel.native build`")
    digest = sources_digest()
    problems = []
    for library in libraries:
        record = kernel_record(library)
        if int(record["lammps_version"]) != int(lammps_version):
            problems.append(f"{library} was built for LAMMPS {record['lammps_version']}, "
                            f"this is LAMMPS {lammps_version}")
        elif record["sources_sha256"] != digest:
            problems.append(f"{library} was built from other sources than "
                            f"{HERE} holds now")
        else:
            return library
    raise KernelUnavailableError("; ".join(problems) + ": rebuild with `pip install -e .` or "
                                 "`python -m intruders.kernel.native build`")

