"""One run's trajectory as a self-describing netCDF file (CF-style units and long names).

Angles: ``theta_rad`` is the rotation about the intruder's axis since release, clockwise positive
as seen with the near wall on the left (the paper's "normal" rotation is clockwise).
"""

from __future__ import annotations

import math
from pathlib import Path
from typing import Any

import numpy as np
import xarray as xr

from intruders.files import write_netcdf

VARIABLES: dict[str, tuple[str, str]] = {
    "x_m": ("m", "horizontal position of the intruder centre, from the near wall"),
    "z_m": ("m", "vertical position of the intruder centre, from the container floor"),
    "theta_rad": ("rad", "rotation about the intruder axis since release, clockwise positive"),
    "vx_m_s": ("m s-1", "horizontal velocity of the intruder centre"),
    "vz_m_s": ("m s-1", "vertical velocity of the intruder centre"),
    "omega_rad_s": ("rad s-1", "angular velocity about the intruder axis, clockwise positive"),
}


def run_dataset(time_s: np.ndarray, labels: list[str], samples: dict[str, np.ndarray],
                x0_m: np.ndarray, z0_m: np.ndarray, mass_kg: np.ndarray,
                attrs: dict[str, Any], radius_m: np.ndarray | None = None) -> xr.Dataset:
    """Assemble a run's Dataset with dims (intruder, time)."""
    data_vars = {}
    for name, (units, long_name) in VARIABLES.items():
        data_vars[name] = xr.DataArray(
            np.asarray(samples[name], dtype=float).T, dims=("intruder", "time"),
            attrs={"units": units, "long_name": long_name},
        )
    ds = xr.Dataset(
        data_vars,
        coords={
            "time": ("time", np.asarray(time_s, dtype=float),
                     {"units": "s", "long_name": "time since release", "standard_name": "time"}),
            "intruder": ("intruder", np.array(labels, dtype=object)),
            "x0_m": ("intruder", np.asarray(x0_m, float),
                     {"units": "m", "long_name": "initial centre x"}),
            "z0_m": ("intruder", np.asarray(z0_m, float),
                     {"units": "m", "long_name": "initial centre height"}),
            "mass_kg": ("intruder", np.asarray(mass_kg, float),
                        {"units": "kg", "long_name": "intruder mass"}),
        },
        attrs={"featureType": "trajectory", "Conventions": "CF-1.10", **attrs},
    )
    if radius_m is not None:
        ds = ds.assign_coords(radius_m=("intruder", np.asarray(radius_m, float),
                                        {"units": "m", "long_name": "intruder radius"}))
    return ds


def write_atomic(ds: xr.Dataset, path: str | Path) -> None:
    """Write netCDF to a temporary name, then rename (:func:`intruders.files.write_netcdf`)."""
    write_netcdf(ds, path)


def final_values(run: xr.Dataset, intruder: int = 0) -> dict[str, float]:
    """Final Δx, Δz (m) and Δθ (rad) of one intruder of a run: its last sample against its
    release (NaN unless the run ended ``ok``)."""
    if run.attrs.get("status") != "ok" or run.sizes.get("time", 0) == 0:
        return {"dx": math.nan, "dz": math.nan, "dtheta": math.nan}
    last, first = run.isel(intruder=intruder, time=-1), run.isel(intruder=intruder, time=0)
    return {"dx": float(last.x_m - run.x0_m.isel(intruder=intruder)),
            "dz": float(last.z_m - run.z0_m.isel(intruder=intruder)),
            "dtheta": float(last.theta_rad - first.theta_rad)}


def settle_time_of(time_s: np.ndarray, dz_m: np.ndarray, fraction: float = 0.9) -> float:
    """First time a sinking displacement reaches ``fraction`` of its final value (s); NaN when it
    ends at or above its start (nothing sank) or is missing."""
    dz = np.asarray(dz_m, dtype=float)
    if dz.size == 0 or not math.isfinite(dz[-1]) or dz[-1] >= 0:
        return math.nan
    reached = np.nonzero(dz <= fraction * dz[-1])[0]
    return float(np.asarray(time_s)[reached[0]])
