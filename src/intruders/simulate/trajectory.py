"""One run's trajectory as a self-describing netCDF file (CF-1.10: :mod:`intruders.simulate.cf`;
the run is the trajectory, ``run_id`` its identifier).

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
from intruders.models import Release
from intruders.simulate import cf, rest

VARIABLES: dict[str, tuple[str, str]] = {
    "x_m": ("m", "horizontal position of the intruder centre, from the near wall"),
    "z_m": ("m", "vertical position of the intruder centre, from the container floor"),
    "theta_rad": ("rad", "rotation about the intruder axis since release, clockwise positive"),
    "vx_m_s": ("m s-1", "horizontal velocity of the intruder centre"),
    "vz_m_s": ("m s-1", "vertical velocity of the intruder centre"),
    "omega_rad_s": ("rad s-1", "angular velocity about the intruder axis, clockwise positive"),
}

#: a 3D run's plate diagnosis (``release.plate_forces``), written when sampled
PLATE_VARIABLES: dict[str, tuple[str, str]] = {
    "plate_fx_N": ("N", "the plates' horizontal (in-plane, frictional) force on the intruder"),
    "plate_fz_N": ("N", "the plates' vertical (in-plane, frictional) force on the intruder"),
    "plate_squeeze_N": ("N", "the plates' normal forces on the intruder, summed in magnitude"),
    "y_m": ("m", "the intruder centre's position across the gap, from the front plate"),
    "tilt_rad": ("rad", "the intruder axis's tilt out of the plates' normal (y)"),
}


def run_dataset(time_s: np.ndarray, labels: list[str], samples: dict[str, np.ndarray],
                x0_m: np.ndarray, z0_m: np.ndarray, mass_kg: np.ndarray,
                attrs: dict[str, Any], radius_m: np.ndarray | None = None) -> xr.Dataset:
    """Assemble a run's Dataset with dims (intruder, time); ``attrs`` name its model, scene and
    seed (its ``run_id``)."""
    data_vars = {}
    described = {**VARIABLES, **{k: v for k, v in PLATE_VARIABLES.items() if k in samples}}
    for name, (units, long_name) in described.items():
        data_vars[name] = xr.DataArray(
            np.asarray(samples[name], dtype=float).T, dims=("intruder", "time"),
            attrs={"units": units, "long_name": long_name},
        )
    ds = xr.Dataset(
        data_vars,
        coords={
            "time": ("time", np.asarray(time_s, dtype=float), cf.TIME),
            "intruder": ("intruder", np.array(labels, dtype=object),
                         {"long_name": "intruder label within its scene"}),
            "x0_m": ("intruder", np.asarray(x0_m, float),
                     {"units": "m", "long_name": "initial centre x"}),
            "z0_m": ("intruder", np.asarray(z0_m, float),
                     {"units": "m", "long_name": "initial centre height"}),
            "mass_kg": ("intruder", np.asarray(mass_kg, float),
                        {"units": "kg", "long_name": "intruder mass"}),
        },
        attrs={"featureType": "trajectory", "Conventions": cf.CONVENTIONS, **attrs},
    )
    ds["run_id"] = ((), cf.run_id(attrs["model"], attrs["scene"], attrs["seed"]),
                    cf.run_id_attrs())
    if radius_m is not None:
        ds = ds.assign_coords(radius_m=("intruder", np.asarray(radius_m, float),
                                        {"units": "m", "long_name": "intruder radius"}))
    return ds


def write_atomic(ds: xr.Dataset, path: str | Path) -> None:
    """Write netCDF to a temporary name, then rename (:func:`intruders.files.write_netcdf`)."""
    write_netcdf(ds, path)


#: a run's end is "final" when it stopped for one of these (otherwise: its at_rest record)
FINAL_STOPS = ("rest", "bottom")
#: the radius assumed for a run file older than its ``radius_m`` coordinate (the paper's)
PAPER_RADIUS_M = 0.0375


def ended_at_rest(time_s: np.ndarray, x_m: np.ndarray, z_m: np.ndarray, theta_rad: np.ndarray,
                  radius_m: np.ndarray) -> bool:
    """The release's rest rule (:mod:`intruders.simulate.rest`, the default window and distance)
    applied to a record's end: for runs written before they recorded ``at_rest`` themselves."""
    rule = Release()
    motion = rest.trailing_motion_m(time_s, x_m, z_m, theta_rad, radius_m, rule.rest_hold_s)
    return rest.at_rest(motion, rule.rest_displacement_m)


def is_final(run: xr.Dataset) -> bool:
    """Whether a run's last sample is a final value: "final" means at rest.  It ended ok, and
    either at rest or at the bottom, or (capped at t_max) it was at rest then by its own
    ``at_rest`` record (or, for an older file, by the rest rule applied to its record).  A run
    capped while moving is kept for its time series and has no final values."""
    if run.attrs.get("status") != "ok" or run.sizes.get("time", 0) == 0:
        return False
    if run.attrs.get("stop_reason") in FINAL_STOPS:
        return True
    if "at_rest" in run.attrs:
        return bool(int(run.attrs["at_rest"]))
    radius = (run["radius_m"].values if "radius_m" in run.coords
              else np.full(run.sizes["intruder"], PAPER_RADIUS_M))
    return ended_at_rest(run["time"].values, run.x_m.values.T, run.z_m.values.T,
                         run.theta_rad.values.T, radius)


def final_mask(ds: xr.Dataset) -> xr.DataArray:
    """(scene, seed) of an aggregated dataset: True where the run's end is final (:func:`is_final`,
    the same rule on the dataset's per-run records)."""
    ok = ds.run_status == "ok"
    stopped = (ds.run_stop_reason.isin(list(FINAL_STOPS)) if "run_stop_reason" in ds
               else xr.zeros_like(ok))
    if "run_at_rest" in ds:
        recorded = ds.run_at_rest == 1
        return ok & (stopped | recorded)
    rested = np.zeros(ok.shape, dtype=bool)
    for i in range(ds.sizes["scene"]):
        for j in range(ds.sizes["seed"]):
            if bool(stopped[i, j]) or "x_m" not in ds:
                continue
            run = ds.isel(scene=i, seed=j)
            keep = np.isfinite(run.x_m.values).any(axis=-1)  # the scene's own intruders
            rested[i, j] = ended_at_rest(
                ds["time"].values, run.x_m.values[keep].T, run.z_m.values[keep].T,
                run.theta_rad.values[keep].T, np.full(int(keep.sum()), PAPER_RADIUS_M))
    return ok & (stopped | xr.DataArray(rested, dims=("scene", "seed"), coords=ok.coords))


def final_values(run: xr.Dataset, intruder: int = 0) -> dict[str, float]:
    """Final Δx, Δz (m) and Δθ (rad) of one intruder of a run: its last sample against its
    release (NaN unless the run's end is final: :func:`is_final`)."""
    if not is_final(run):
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
