"""The calibration's products in one call: its dataset (netCDF), figure (PNG/PDF) and
markdown table; apart from its computation (:mod:`.analysis`), which imports no figures."""

from __future__ import annotations

import textwrap
import warnings
from collections.abc import Iterable, Mapping
from pathlib import Path
from typing import Any

import numpy as np
import xarray as xr

from intruders.analysis.aggregate import run_of
from intruders.figures.paper_figures import COLORS, plt, save
from intruders.files import load_dataset, write_text
from intruders.layout import parse_run
from intruders.paper import RELATIVE_BAND
from intruders.simulate import cf
from intruders.simulate.trajectory import write_atomic
from intruders.studies.calibration import analysis as calibration
from intruders.studies.calibration.analysis import TARGETS
from intruders.studies.calibration.section import CalibrationSection


def write_calibration_products(study: Any, run_paths: Iterable[str | Path], out: Any,
                               stand_ins: Mapping[str, Any] | None = None) -> xr.Dataset:
    """The dataset (netCDF), the figure (PNG/PDF) and the markdown table of the calibration.

    ``run_paths`` are ``{results}/{model}/runs/{scene}/seed{seed}.nc``: grouped by model.
    ``stand_ins`` maps a candidate to a committed dataset and the [scene, seed] runs it stands
    in for (the workflow checked their hashes, :func:`intruders.store.committed.held_runs`):
    each is read back as its run (:func:`intruders.analysis.aggregate.run_of`; such a run
    carries no bed packing: its seed's packing is that of the seed's run files).
    """
    section: CalibrationSection = study.section("calibration")
    runs: dict[str, list[str | xr.Dataset]] = {c: [] for c in section.candidates}
    for path in run_paths:
        runs[parse_run(path)[0]].append(str(path))
    stand_ins = dict(stand_ins or {})
    for candidate, (committed, held) in stand_ins.items():
        dataset = load_dataset(committed)
        runs[candidate].extend(run_of(dataset, str(scene), int(seed)) for scene, seed in held)
    ds = calibration.calibration_dataset(runs, study.models, list(section.all_seeds))
    ds.attrs["chosen"] = section.chosen
    for candidate, (committed, held) in stand_ins.items():
        ds.attrs[f"{candidate}_committed"] = f"{committed}: {len(held)} runs"
    for candidate, base in section.paired_with.items():
        ds.attrs[f"{candidate}_paired_with"] = base
    write_atomic(describe(ds), out.data)
    calibration_figure(ds, out.png)
    write_text(out.summary, calibration.summary_markdown(ds, section.chosen))
    return ds


def describe(ds: xr.Dataset) -> xr.Dataset:
    """The calibration dataset's CF attributes (:mod:`intruders.simulate.cf`); a target's value
    is in the target's own unit (CF has no per-entry units): ``unit`` names it."""
    in_unit = {"ancillary_variables": "unit", "comment": "each target in its own unit (unit)"}
    return cf.describe(ds, {
        "candidate": {"long_name": "candidate reference model"},
        "target": {"long_name": "the paper's number measured (or a check beside them)"},
        "seed": {"long_name": "seed of the bed's preparation (the replicate)"},
        "value": in_unit, "paper": {"long_name": "the paper's value", **in_unit},
        "band_low": {"long_name": "low end of the band the value must lie in", **in_unit},
        "band_high": {"long_name": "high end of the band the value must lie in", **in_unit},
        "unit": {"long_name": "the target's unit (SI; 1: dimensionless)"},
        "mean": {"long_name": "seed mean of value", "cell_methods": cf.MEAN, **in_unit},
        "std": {"long_name": "seed-to-seed std of value", "cell_methods": f"{cf.STD} (ddof 1)",
                **in_unit}})


def _seed_panel(ax: plt.Axes, x: np.ndarray, candidates: list[str], values: np.ndarray,
                title: str, unit: str, paper_value: float,
                band: tuple[float, float] | None = None) -> None:
    """A target's panel: each candidate's seed mean (bar: seed std, dots: its seeds) against the
    paper's number (dashed) and, where it has one, its band (shaded)."""
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", RuntimeWarning)  # a candidate with no seed: NaN
        mean = np.nanmean(values, axis=1)
        std = np.nanstd(values, axis=1, ddof=1)
    ax.errorbar(x, mean, yerr=np.nan_to_num(std), fmt="o", color=COLORS[0], capsize=4, ms=7)
    for k in range(values.shape[1]):
        ax.plot(x + 0.12, values[:, k], ".", color="0.5")
    ax.axhline(paper_value, color="k", ls="--", lw=0.8)
    if band is not None:
        ax.axhspan(*band, color="k", alpha=0.08, lw=0)
    ax.set_title("\n".join(textwrap.wrap(title, 42)), fontsize=8)
    ax.set_ylabel(unit)
    ax.set_xticks(x, candidates, rotation=30, ha="right", fontsize=7)
    ax.set_xlim(-0.5, len(candidates) - 0.5)


def calibration_figure(ds: xr.Dataset, path_png: str | Path) -> None:
    """One panel per target: each candidate's seed mean (bar: seed std, dots: seeds) against
    the paper's number (dashed) and its band; then the rotations and the twins' early depth."""
    candidates = [str(c) for c in ds.candidate.values]
    x = np.arange(len(candidates))
    fig, axes = plt.subplots(3, 4, figsize=(13, 9.5), squeeze=False)
    for ax, target in zip(axes.flat, TARGETS, strict=False):
        scale, unit, _ = calibration.display_unit(target.name)
        low, high = target.band
        _seed_panel(ax, x, candidates, ds.value.sel(target=target.name).values * scale,
                    target.description, unit, target.value * scale, (low * scale, high * scale))
    ax = axes.flat[len(TARGETS)]
    for b, body in enumerate(("single_x0_0cm", "NearTwin", "FarTwin")):
        mean = ds["mean"].sel(target=f"dtheta_{body}").values
        ax.errorbar(x + 0.15 * (b - 1), mean,
                    yerr=np.nan_to_num(ds["std"].sel(target=f"dtheta_{body}").values),
                    fmt="o", color=COLORS[(b + 1) % len(COLORS)], capsize=3, label=body)
    ax.axhline(0.0, color="k", lw=0.6)
    ax.set_title("final Δθ (rad, clockwise +)", fontsize=8)
    ax.set_xticks(x, candidates, rotation=30, ha="right", fontsize=7)
    ax.set_xlim(-0.5, len(candidates) - 0.5)
    ax.legend(frameon=False, fontsize=7)
    ax = axes.flat[len(TARGETS) + 1]
    if calibration.EARLY_DEPTH in ds.target.values:
        _seed_panel(ax, x, candidates, ds.value.sel(target=calibration.EARLY_DEPTH).values,
                    f"twins' centre: Δz({calibration.EARLY_TIME_S:g} s) / final Δz "
                    "(paper: ≈ 1)", "", 1.0)
    for ax in axes.flat[len(TARGETS) + 2:]:
        ax.set_visible(False)
    fig.suptitle(f"Calibration against the paper (dashed; band: ±{RELATIVE_BAND:.0%} or the "
                 f"paper's band); chosen: {ds.attrs.get('chosen', '')}", fontsize=9)
    fig.tight_layout()
    save(fig, path_png)
