"""What every claim is built from: the claim record, the runs whose last sample counts, a
scene's final value per seed, and whether two scenes ran in one cell (:mod:`.claims` says the rule
the claims follow)."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import xarray as xr

from intruders.paper import BARELY_M
from intruders.simulate.trajectory import final_mask
from intruders.statistics import NOT_COMPARABLE, Estimate, seed_estimate, verdict

CM = 100.0
#: two cells are the same when their widths differ by less than this, m
SAME_CELL_M = 1e-6
BARELY: tuple[float, float] = (-BARELY_M, BARELY_M)


@dataclass(frozen=True)
class Reading:
    """One reading of a sentence whose comparator the paper leaves open: what it compares with,
    why the text does (``used``) or does not make it the claim's verdict, and its own verdict."""
    comparator: str
    why: str
    measured: str
    verdict: str
    used: bool


@dataclass
class Claim:
    number: int
    statement: str
    paper: str
    measured: str
    verdict: str
    figure: str
    #: None: final values at rest; else the time (s) the values were read at (:func:`at_frame`)
    frame_s: float | None = None
    #: the paper's sentence, quoted, where its comparator is open; then every reading judged
    quote: str = ""
    readings: tuple[Reading, ...] = ()


def with_readings(claim: Claim, quote: str, readings: tuple[Reading, ...]) -> Claim:
    """``claim`` judged under each reading of ``quote``: its measured text holds every reading's,
    its verdict is the one reading the text supports (``used``; chosen from the paper's words
    before the data, never by which agrees)."""
    (used,) = [r for r in readings if r.used]
    claim.quote, claim.readings, claim.verdict = quote, readings, used.verdict
    marks = {True: " (the verdict's reading)", False: ""}
    claim.measured = "; ".join(f"against {r.comparator}{marks[r.used]}: {r.measured} => "
                               f"{r.verdict}" for r in readings)
    return claim


#: the attribute :func:`at_frame` sets: claims read at this time (s) instead of at rest
FRAME_ATTR = "claims_frame_s"


def at_frame(ds: xr.Dataset, time_s: float) -> xr.Dataset:
    """The dataset as it stood at ``time_s`` (the paper's last frame, 0.62 s): cut there, and
    marked so that the claims take every ok run's value then, at rest or still moving.  Those are
    not final values; they compare the model with the paper on the paper's own time axis."""
    cut = ds.sel(time=slice(None, time_s + 1e-9))
    cut.attrs = {**ds.attrs, FRAME_ATTR: float(time_s)}
    return cut


def kept_runs(ds: xr.Dataset) -> xr.DataArray:
    """(scene, seed): the runs whose last sample counts: those at rest (or at the bottom) for
    final values, every ok run on a dataset cut :func:`at_frame`."""
    if FRAME_ATTR in ds.attrs:
        return ds.run_status == "ok"
    return final_mask(ds)


def finals_per_scene(ds: xr.Dataset) -> str:
    """Per scene, how many ok runs have a final value (at rest or at the bottom) of how many
    ok runs: the rest are kept for their time series only."""
    ok, final = ds.run_status == "ok", final_mask(ds)
    return ", ".join(f"{s} {int(final.sel(scene=s).sum())}/{int(ok.sel(scene=s).sum())}"
                     for s in ds.scene.values)


def final_of(ds: xr.Dataset, scene: str, var: str, intruder: int | None = 0) -> np.ndarray:
    """Final value per seed of a per-intruder or a CM variable: NaN unless the run's end is
    final, i.e. at rest (:func:`intruders.simulate.trajectory.final_mask`); on a dataset cut
    :func:`at_frame`, every ok run's value at that frame."""
    sub = ds[var].sel(scene=scene).where(kept_runs(ds).sel(scene=scene))
    if intruder is not None and "intruder" in sub.dims:
        sub = sub.isel(intruder=intruder)
    return sub.isel(time=-1).values


def value_at(ds: xr.Dataset, scene: str, var: str, t: float,
             intruder: int | None = 0) -> np.ndarray:
    """A scene's value per seed at time ``t`` (the nearest sample), ok runs only."""
    sub = ds[var].sel(scene=scene).where(ds.run_status.sel(scene=scene) == "ok")
    if intruder is not None and "intruder" in sub.dims:
        sub = sub.isel(intruder=intruder)
    return sub.sel(time=t, method="nearest").values


def cm_text(estimate: Estimate) -> str:
    return estimate.text(CM, "cm")


def seed_cm(values: np.ndarray) -> str:
    """Per-seed values in m as their mean ± std [interval] in cm."""
    return cm_text(seed_estimate(values))


def has_ok_runs(ds: xr.Dataset, *scenes: str) -> bool:
    return all(s in ds.scene.values and (ds.run_status.sel(scene=s) == "ok").any()
               for s in scenes)


def same_cell(ds: xr.Dataset, *scenes: str) -> bool:
    """Whether the scenes' ok runs all ran in one cell width (the release records it per run;
    a dataset without ``run_cell_width_m`` cannot show it, so: no)."""
    if "run_cell_width_m" not in ds:
        return False
    widths = np.concatenate([
        ds.run_cell_width_m.sel(scene=s).where(ds.run_status.sel(scene=s) == "ok").values
        for s in scenes])
    widths = widths[np.isfinite(widths)]
    return widths.size > 0 and float(widths.max() - widths.min()) < SAME_CELL_M


def across_scenes(ds: xr.Dataset, scenes: tuple[str, ...],
                  *judged: tuple[Estimate, tuple[float, float]]) -> list[str]:
    """The verdict of each (paired estimate, band) comparing ``scenes``, where they ran in one
    cell (:func:`same_cell`); ``not comparable`` for each otherwise: a difference across cells
    measures the cells, not the claim."""
    if not same_cell(ds, *scenes):
        return [NOT_COMPARABLE] * len(judged)
    return [verdict(estimate, band) for estimate, band in judged]
