"""The stability study: push the time step (and stiffness) past where integration fails.

Each sweep point is the base model with another Young's modulus E and a time step set as a number of
steps per Hertz contact time, k = t_c / dt (:mod:`intruders.kernel.step_bounds`), so that every
stiffness is pushed to the same relative edge.  Each point is an ordinary model, derived at config
load (:mod:`intruders.studies.stability.section`) and released by the ordinary ``release`` rule; it
opts out of the step bound (``enforce_step_bound: false``), so that it runs and records how it
fails.  It releases the sweep's scene on the base model's relaxed beds (a bed relaxed at one E
re-settles within a few contact times at another: overlaps under the bed's own weight are far below
a percent of a radius), and is classified like any run.  The bias before outright failure is the
normalised RMSE of the ensemble-mean trajectory against the finest step of the same stiffness.
"""

from __future__ import annotations

import dataclasses
from collections.abc import Iterable, Mapping
from pathlib import Path

import numpy as np
import xarray as xr

from intruders.files import load_dataset
from intruders.kernel.step_bounds import step_for
from intruders.models import Model
from intruders.simulate import cf


def point_name(youngs_modulus_Pa: float, steps_per_contact: float) -> str:
    """Wildcard-safe name of a sweep point, e.g. ``E5e07_k20`` or ``E2p5e08_k2p5``."""
    def text(value: float) -> str:
        return f"{value:g}".replace("+", "").replace(".", "p")

    return f"E{text(youngs_modulus_Pa)}_k{text(steps_per_contact)}"


def sweep_model(base: Model, youngs_modulus_Pa: float, steps_per_contact: float,
                t_max_s: float) -> Model:
    """The base model at another stiffness and step (dt = t_c / k), run for ``t_max_s`` on the
    base's beds, past the step bound on purpose (``enforce_step_bound`` off: its runs record
    ``step_verdict`` and how they fail instead of being refused)."""
    contact = dataclasses.replace(base.contact, youngs_modulus_Pa=youngs_modulus_Pa)
    stiff = dataclasses.replace(base, contact=contact)
    dt = step_for(stiff, steps_per_contact)
    release = dataclasses.replace(base.release, t_max_s=t_max_s, stop_at_rest=False,
                                  snapshot_times_s=())
    name = f"{base.name}__{point_name(youngs_modulus_Pa, steps_per_contact)}"
    return dataclasses.replace(stiff, name=name, time_step_s=dt, release=release,
                               bed_from=base.name, enforce_step_bound=False)


def normalised_rmse(curve: np.ndarray, reference: np.ndarray) -> float:
    """RMSE divided by the reference curve's largest magnitude (the paper's supplement)."""
    scale = np.nanmax(np.abs(reference))
    if not np.isfinite(scale) or scale == 0:
        return float("nan")
    return float(np.sqrt(np.nanmean((curve - reference) ** 2)) / scale)


def sweep_dataset(paths: Iterable[str | Path], points: Mapping[str, tuple[float, float]],
                  base_model: str) -> xr.Dataset:
    """Sweep runs in dims (youngs_modulus, steps_per_contact, seed), with status and bias.

    ``paths`` are ordinary runs ``{results}/{point}/runs/{scene}/seed{seed}.nc``; ``points`` maps
    each point model to its (E, k).
    """
    paths = [Path(p) for p in paths]
    runs = [load_dataset(p) for p in paths]
    sweep = [points[p.parts[-4]] for p in paths]
    e_values = sorted({e for e, _ in sweep})
    k_values = sorted({k for _, k in sweep}, reverse=True)
    seeds = sorted({int(r.attrs["seed"]) for r in runs})
    shape = (len(e_values), len(k_values), len(seeds))
    status = np.full(shape, "", dtype=object)
    dt = np.full(shape[:2], np.nan)
    cpu = np.full(shape, np.nan)
    reached = np.full(shape, np.nan)
    curves: dict[tuple[int, int], list[xr.Dataset]] = {}
    for r, (e, k) in zip(runs, sweep, strict=True):
        i, j = e_values.index(e), k_values.index(k)
        s = seeds.index(int(r.attrs["seed"]))
        status[i, j, s] = r.attrs["status"]
        dt[i, j] = float(r.attrs["time_step_s"])
        cpu[i, j, s] = float(r.attrs["cpu_s"])
        reached[i, j, s] = float(r.time.values[-1]) if r.sizes["time"] else 0.0
        if r.attrs["status"] == "ok":
            curves.setdefault((i, j), []).append(r)
    bias = {q: np.full(shape[:2], np.nan) for q in ("dx", "dz")}
    for i in range(len(e_values)):
        finest = curves.get((i, 0))
        if not finest:
            continue
        ref = _mean_cm(finest)
        for j in range(len(k_values)):
            if (i, j) not in curves:
                continue
            mean = _mean_cm(curves[(i, j)])
            n = min(len(mean[0]), len(ref[0]))
            for q, idx in (("dx", 0), ("dz", 1)):
                bias[q][i, j] = normalised_rmse(mean[idx][:n], ref[idx][:n])
    ds = xr.Dataset(
        {
            "status": (("youngs_modulus", "steps_per_contact", "seed"), status.astype(str)),
            "time_step_s": (("youngs_modulus", "steps_per_contact"), dt, {"units": "s"}),
            "cpu_s": (("youngs_modulus", "steps_per_contact", "seed"), cpu, {"units": "s"}),
            "time_reached_s": (("youngs_modulus", "steps_per_contact", "seed"), reached,
                               {"units": "s", "long_name": "simulated time before stopping"}),
            "bias_dx": (("youngs_modulus", "steps_per_contact"), bias["dx"],
                        {"long_name": "nRMSE of mean CM dx against the finest step"}),
            "bias_dz": (("youngs_modulus", "steps_per_contact"), bias["dz"],
                        {"long_name": "nRMSE of mean CM dz against the finest step"}),
        },
        coords={"youngs_modulus": ("youngs_modulus", e_values, {"units": "Pa"}),
                "steps_per_contact": ("steps_per_contact", k_values,
                                      {"long_name": "Hertz contact time / time step"}),
                "seed": seeds},
        attrs={"scene": runs[0].attrs["scene"] if runs else "",
               "base_model": base_model,
               "paper_youngs_modulus_Pa": 5e9, "paper_time_step_s": 5.6e-7},
    )
    ds["stable"] = (ds.status == "ok").all("seed")
    return cf.describe(ds, {
        "youngs_modulus": {"long_name": "Young's modulus of the contacts"},
        "steps_per_contact": {"units": "1"},
        "seed": {"long_name": "seed of the bed's preparation (the replicate)"},
        "status": {"long_name": "the run's status: ok, or the failure that stopped it"},
        "time_step_s": {"long_name": "time step of the point"},
        "cpu_s": {"long_name": "CPU seconds of the release run"},
        "bias_dx": {"units": "1"}, "bias_dz": {"units": "1"},
        "stable": {"long_name": "every seed's run ended ok"}})


def _mean_cm(runs: list[xr.Dataset]) -> tuple[np.ndarray, np.ndarray]:
    """Ensemble mean over seeds of the centre-of-mass dx(t), dz(t) (equal-mass intruders)."""
    n = min(r.sizes["time"] for r in runs)
    dx = np.mean([(r.x_m - r.x0_m).mean("intruder").values[:n] for r in runs], axis=0)
    dz = np.mean([(r.z_m - r.z0_m).mean("intruder").values[:n] for r in runs], axis=0)
    return dx, dz


def last_stable(ds: xr.Dataset) -> dict[float, float | None]:
    """Per stiffness, the largest step whose runs were all ok (None if none)."""
    out: dict[float, float | None] = {}
    for e in ds.youngs_modulus.values:
        row = ds.sel(youngs_modulus=e)
        ok = row.time_step_s.where(row.stable)
        out[float(e)] = float(ok.max()) if np.isfinite(ok.max()) else None
    return out
