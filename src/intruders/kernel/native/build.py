"""Compile the contact kernel (this folder's C++) against an installed LAMMPS.

Standard library only: ``setup.py`` loads this file by path during ``pip install`` (before the
package is importable), and ``python -m intruders.kernel.native build`` calls it for an
environment the package was not pip-installed into (a conda env, a cluster module).  The kernel
links to nothing at build time: LAMMPS's symbols resolve when LAMMPS loads it (``plugin load``)
into a process that has ``liblammps`` loaded already.
"""

from __future__ import annotations

import hashlib
import importlib.metadata
import importlib.util
import json
import os
import re
import shutil
import subprocess
import sys
from pathlib import Path

HERE = Path(__file__).resolve().parent
SOURCES = ("pair_intruders_granular.cpp", "fix_intruders_history.cpp", "fix_intruders_walls.cpp",
           "law_arguments.cpp", "plugin.cpp")
HEADERS = ("pair_intruders_granular.h", "fix_intruders_history.h", "fix_intruders_walls.h",
           "contact_law.h", "law_arguments.h", "body_masses.h", "plugin_abi.h")
#: the library's file name stem and the record written beside it
LIBRARY_STEM = "_contact_kernel"
RECORD_SUFFIX = ".json"


class KernelBuildError(RuntimeError):
    """The kernel could not be compiled here; the message says what was missing."""


def sources_digest(folder: Path = HERE) -> str:
    """SHA-256 over the kernel's sources and headers: what a built library was made from."""
    digest = hashlib.sha256()
    for name in SOURCES + HEADERS:
        digest.update(name.encode())
        digest.update((folder / name).read_bytes())
    return digest.hexdigest()


def lammps_package_dir() -> Path:
    spec = importlib.util.find_spec("lammps")
    if spec is None or not spec.submodule_search_locations:
        raise KernelBuildError("the lammps Python package is not installed")
    return Path(next(iter(spec.submodule_search_locations)))


def lammps_include_dir() -> Path:
    """The LAMMPS headers: the PyPI wheel's ``lammps/include/lammps``, else ``<prefix>/include``."""
    candidates = [lammps_package_dir() / "include" / "lammps",
                  Path(sys.prefix) / "include" / "lammps"]
    for candidate in candidates:
        if (candidate / "pair.h").exists() and (candidate / "fix.h").exists():
            return candidate
    raise KernelBuildError(f"no LAMMPS headers (pair.h, fix.h) in {[str(c) for c in candidates]}")


def mpi_include_dir() -> Path:
    """Where ``mpi.h`` is: the mpich wheel's files, else the environment's include folder."""
    try:
        files = importlib.metadata.files("mpich") or []
    except importlib.metadata.PackageNotFoundError:
        files = []
    for entry in files:
        if str(entry).replace("\\", "/").endswith("include/mpi.h"):
            return Path(entry.locate()).resolve().parent
    candidate = Path(sys.prefix) / "include"
    if (candidate / "mpi.h").exists():
        return candidate
    raise KernelBuildError("no mpi.h: install lammps[mpi] (the mpich wheel) or an MPI with headers")


def lammps_numeric_version() -> int:
    """The LAMMPS release date as LAMMPS numbers it (e.g. 20250722), from the package version
    (``2025.7.22.4.0``: year, month, day, then the wheel's own build numbers)."""
    version = importlib.metadata.version("lammps")
    match = re.match(r"^(\d{4})\.(\d{1,2})\.(\d{1,2})", version)
    if not match:
        raise KernelBuildError(f"cannot read a LAMMPS date from package version {version!r}")
    year, month, day = (int(g) for g in match.groups())
    return year * 10000 + month * 100 + day


def compile_kernel(library: Path, compiler: str | None = None) -> dict[str, object]:
    """Compile the kernel into ``library`` and write its record (``<library>.json``) beside it;
    return the record."""
    cxx = compiler or os.environ.get("CXX") or "g++"
    if shutil.which(cxx) is None:
        raise KernelBuildError(f"no C++ compiler {cxx!r} on PATH (set CXX)")
    version = lammps_numeric_version()
    library = Path(library)
    library.parent.mkdir(parents=True, exist_ok=True)
    partial = library.with_name(library.name + ".partial")
    # -fno-math-errno: sqrt as one instruction (no errno to set); results are unchanged
    command = [cxx, "-std=c++17", "-O3", "-fno-math-errno", "-fPIC", "-shared",
               "-DLAMMPS_SMALLBIG",
               f"-DINTRUDERS_LAMMPS_NUMERIC_VERSION={version}",
               f"-I{lammps_include_dir()}", f"-I{mpi_include_dir()}",
               "-o", str(partial), *[str(HERE / name) for name in SOURCES]]
    done = subprocess.run(command, capture_output=True, text=True)
    if done.returncode != 0:
        raise KernelBuildError(f"{' '.join(command)} failed:\n{done.stderr[-4000:]}")
    record = {"lammps_version": version, "sources_sha256": sources_digest(),
              "compiler": cxx, "command": command}
    partial.replace(library)
    record_path(library).write_text(json.dumps(record, indent=1) + "\n")
    return record


def record_path(library: Path) -> Path:
    return Path(library).with_name(Path(library).name + RECORD_SUFFIX)
