"""What makes the project's netCDF files readable by a CF-1.10 reader: one place for the
conventions every dataset kind follows, and :func:`problems`, the check the tests run on each.

- every variable and coordinate has a ``long_name``; every float a ``units`` (``1`` where
  dimensionless), except a float that holds different quantities along a dimension (CF has no
  per-entry units): it names the variable that gives each entry's unit in
  ``ancillary_variables``, or says in its ``comment`` where the unit is;
- time is ``axis: T`` (:data:`TIME`);
- a trajectory file (``featureType: trajectory``) has one variable with
  ``cf_role: trajectory_id``: the run's id (:func:`run_id`).  A trajectory is one run, the
  release of a scene on a seed's bed: the unit the workflow makes, names by its wildcards and
  keeps provenance for (``config_hash``), with one time axis from release to its end; a run's
  intruders are a further dimension of its variables.  So a run file is one feature (a scalar
  id) and an aggregated dataset one per (scene, seed), and a run's id is the same string in both;
- counts and 0/1 flags are stored as integers (:data:`COUNT`), read back as floats with NaN for
  a run that has none, as the older float files read: a reader takes both;
- means and standard deviations over seeds say so in ``cell_methods``.
"""

from __future__ import annotations

from collections.abc import Mapping
from typing import TYPE_CHECKING, Any

import numpy as np

if TYPE_CHECKING:
    import xarray as xr

CONVENTIONS = "CF-1.10"
#: a time coordinate's attributes (seconds since the release)
TIME: dict[str, str] = {"units": "s", "long_name": "time since release", "standard_name": "time",
                        "axis": "T"}
#: how a count or a 0/1 flag is stored: int32, -1 where a run has none (read back as NaN)
COUNT: dict[str, Any] = {"dtype": "int32", "_FillValue": np.int32(-1)}
#: a 0/1 flag's CF description (with :data:`COUNT`'s encoding)
FLAG: dict[str, Any] = {"flag_values": np.array([0, 1], dtype="int32")}
MEAN, STD = "seed: mean", "seed: standard_deviation"


def run_id(model: str, scene: str, seed: int) -> str:
    """A run's identifier: its results path's words, ``<model>/<scene>/seed<N>``."""
    return f"{model}/{scene}/seed{int(seed)}"


def run_id_attrs() -> dict[str, str]:
    return {"cf_role": "trajectory_id",
            "long_name": "the run: model/scene/seed, one release on one seed's bed"}


def as_count(ds: xr.Dataset, *names: str) -> xr.Dataset:
    """Store the float variables ``names`` (NaN: none) as :data:`COUNT` integers."""
    for name in names:
        if name in ds:
            ds[name].encoding.update(COUNT)
    return ds


def describe(ds: xr.Dataset, meta: Mapping[str, Mapping[str, Any]]) -> xr.Dataset:
    """Set the attributes ``meta`` gives each variable or coordinate that ``ds`` has."""
    for name, attrs in meta.items():
        if name in ds.variables:
            ds[name].attrs.update(attrs)
    ds.attrs["Conventions"] = CONVENTIONS
    return ds


def problems(ds: xr.Dataset) -> list[str]:
    """What a CF reader would miss in ``ds``, a file opened with ``decode_cf=False`` (so that
    the stored types are seen): one line each; none: [].  Rules: the module docstring."""
    found = []
    if not str(ds.attrs.get("Conventions", "")).startswith("CF-"):
        found.append("no Conventions attribute")
    for name, var in ds.variables.items():
        attrs = var.attrs
        if not attrs.get("long_name"):
            found.append(f"{name}: no long_name")
        if var.dtype.kind == "f" and "units" not in attrs:
            ancillary = str(attrs.get("ancillary_variables", ""))
            if not (ancillary and ancillary in ds.variables) and "unit" not in str(
                    attrs.get("comment", "")):
                found.append(f"{name}: a float without units")
        if name.split("_")[-1] in ("mean", "std") and "cell_methods" not in attrs:
            found.append(f"{name}: a mean or std without cell_methods")
    if "time" in ds.variables and ds["time"].attrs.get("axis") != "T":
        found.append("time: no axis T")
    if ds.attrs.get("featureType") == "trajectory":
        roles = [n for n, v in ds.variables.items() if v.attrs.get("cf_role") == "trajectory_id"]
        if len(roles) != 1:
            found.append(f"featureType trajectory with {len(roles)} cf_role=trajectory_id "
                         "variables (CF: one)")
    return found
