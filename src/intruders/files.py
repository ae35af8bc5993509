"""Files in and out: every product is written to a temporary name and moved into place, and every
input is checked on reading, so that a kill leaves no half-written file behind and a damaged file
stops the workflow with one message naming it.

Writers: :func:`replacing` (the one helper; the others use it), :func:`write_text`,
:func:`write_json`, :func:`write_netcdf`, :func:`save_figure`, :func:`copy_file`.  Readers:
:func:`load_dataset`, :func:`read_json`, :func:`check_data_file`.
"""

from __future__ import annotations

import csv
import functools
import json
import os
import shutil
import tempfile
from collections.abc import Iterable, Iterator
from contextlib import contextmanager
from pathlib import Path
from typing import TYPE_CHECKING, Any

from intruders import world

if TYPE_CHECKING:
    import xarray as xr
    from matplotlib.figure import Figure


class CorruptInputError(RuntimeError):
    """An input file that cannot be read as what it should be (truncated, damaged, empty)."""

    def __init__(self, path: str | Path, reason: str) -> None:
        self.path = Path(path)
        super().__init__(f"corrupted or truncated input {self.path}: {reason}")


@contextmanager
def replacing(path: str | Path) -> Iterator[Path]:
    """Yield a temporary path beside ``path``; on success move it onto ``path`` in one rename.

    The temporary name keeps the suffix (matplotlib and LAMMPS choose formats by it) and starts
    with a dot; on failure it is removed, so readers only ever see a complete file or none.
    """
    path = Path(path)
    if not world.is_root():
        # another MPI rank of the same job: rank 0 writes the product (LAMMPS itself writes from
        # rank 0 only); what this rank writes goes to a scratch folder and is dropped
        scratch = Path(tempfile.mkdtemp(prefix=f"intruders-rank{world.rank()}-"))
        try:
            yield scratch / path.name
        finally:
            shutil.rmtree(scratch, ignore_errors=True)
        return
    path.parent.mkdir(parents=True, exist_ok=True)
    tmp = path.with_name(f".{path.stem}.tmp{os.getpid()}{path.suffix}")
    try:
        yield tmp
        os.replace(tmp, path)
    finally:
        if tmp.exists():
            tmp.unlink()


def write_text(path: str | Path, text: str) -> None:
    with replacing(path) as tmp:
        tmp.write_text(text)


def write_json(path: str | Path, data: Any) -> None:
    """JSON with full float precision (``repr`` round-trips every double exactly)."""
    write_text(path, json.dumps(data, indent=1) + "\n")


def write_netcdf(ds: xr.Dataset, path: str | Path) -> None:
    """netCDF via a temporary name; booleans become ints and None "" (netCDF has neither)."""
    clean = ds.copy()
    for key, value in list(clean.attrs.items()):
        if isinstance(value, bool):
            clean.attrs[key] = int(value)
        elif value is None:
            clean.attrs[key] = ""
    with replacing(path) as tmp:
        clean.to_netcdf(tmp)


def save_figure(fig: Figure, path_png: str | Path, dpi: int = 150) -> None:
    """The figure as PNG and, beside it, PDF; each moved into place once complete."""
    path_png = Path(path_png)
    with replacing(path_png) as tmp:
        fig.savefig(tmp, dpi=dpi)
    with replacing(path_png.with_suffix(".pdf")) as tmp:
        fig.savefig(tmp)


def copy_file(source: str | Path, destination: str | Path) -> None:
    with replacing(destination) as tmp:
        shutil.copyfile(source, tmp)


def prune(directory: str | Path, keep: Iterable[str | Path]) -> list[Path]:
    """Remove the files directly in ``directory`` that are not in ``keep`` (its subfolders are
    left alone): a publication owns its folder's files, so a product it no longer makes (a rung
    taken off the ladder) does not linger beside the new ones.  Returns what was removed."""
    kept = {Path(p).resolve() for p in keep}
    removed = [p for p in sorted(Path(directory).iterdir())
               if p.is_file() and p.resolve() not in kept]
    for path in removed:
        path.unlink()
    return removed


def load_dataset(path: str | Path) -> xr.Dataset:
    """Read a netCDF file fully into memory; a damaged one raises :class:`CorruptInputError`."""
    import xarray as xr  # noqa: PLC0415  (keep this module importable without xarray loaded)

    path = Path(path)
    if not path.exists():
        raise FileNotFoundError(path)
    try:
        return xr.load_dataset(path)
    except (OSError, ValueError, RuntimeError, KeyError, IndexError) as error:
        raise CorruptInputError(path, f"not a readable netCDF file ({error})") from None


def netcdf_attrs(path: str | Path) -> dict[str, Any]:
    """A netCDF file's global attributes, the file opened for them alone; read once per process
    while the file is unchanged (the workflow reads every committed run's attributes more than
    once at start)."""
    stat = Path(path).stat()
    return dict(_attrs_of(str(path), stat.st_mtime_ns, stat.st_size))


@functools.lru_cache(maxsize=4096)
def _attrs_of(path: str, _mtime_ns: int, _size: int) -> dict[str, Any]:
    import xarray as xr  # noqa: PLC0415  (keep this module importable without xarray loaded)

    with xr.open_dataset(path) as ds:
        return dict(ds.attrs)


def netcdf_problem(path: str | Path) -> str | None:
    """Why a netCDF file cannot be opened (None when it can), in a few milliseconds: a file cut
    short (a full disk, an interrupted copy) fails here, where Snakemake would take it for done
    because it exists."""
    import netCDF4  # noqa: PLC0415

    try:
        with netCDF4.Dataset(path):
            return None
    except OSError as error:
        return f"not a readable netCDF file ({error.strerror or error})"


def read_json(path: str | Path) -> Any:
    path = Path(path)
    try:
        return json.loads(path.read_text())
    except json.JSONDecodeError as error:
        raise CorruptInputError(path, f"not valid JSON ({error})") from None
    except UnicodeDecodeError as error:
        raise CorruptInputError(path, f"not text ({error})") from None


_SECTIONS = {"Atoms", "Velocities", "Masses", "Bonds", "Ellipsoids", "Pair Coeffs"}


def check_data_file(path: str | Path) -> int:
    """Check a LAMMPS data file before LAMMPS reads it; return its atom count.

    LAMMPS reports a truncated file as an end-of-file error deep in ``read_data`` without saying
    which file; here the header's atom count must match the lines of the Atoms section (and of
    the Velocities section, if any).
    """
    path = Path(path)
    try:
        lines = path.read_text().splitlines()
    except UnicodeDecodeError as error:
        raise CorruptInputError(path, f"not a text data file ({error})") from None
    natoms = None
    for line in lines[1:40]:
        words = line.split()
        if len(words) == 2 and words[1] == "atoms" and words[0].isdigit():
            natoms = int(words[0])
            break
    if natoms is None:
        raise CorruptInputError(path, "no 'N atoms' line in the header of this LAMMPS data file")
    counts: dict[str, int] = {}
    section = None
    for line in lines:
        text = line.split("#")[0].strip()
        if text in _SECTIONS:
            section = text
            counts[section] = 0
        elif text and section is not None:
            counts[section] += 1
    for name in ("Atoms", "Velocities"):
        if name == "Atoms" or name in counts:
            found = counts.get(name, 0)
            if found != natoms:
                raise CorruptInputError(path, f"header says {natoms} atoms, the {name} section "
                                              f"has {found} lines")
    return natoms


def benchmark_cpu_s(path: str | Path) -> float:
    """CPU seconds of one job from its Snakemake benchmark file."""
    with open(path) as handle:
        row = next(csv.DictReader(handle, delimiter="\t"))
    return float(row["cpu_time"])
