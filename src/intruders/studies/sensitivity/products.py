"""The sensitivity study's products in one call: its dataset (netCDF), figure (small multiples,
PNG/PDF) and markdown summary; apart from its computation (:mod:`.analysis`)."""

from __future__ import annotations

from collections.abc import Iterable
from pathlib import Path
from typing import Any

import numpy as np
import xarray as xr

from intruders.figures.paper_figures import COLORS, plt, save
from intruders.files import write_text
from intruders.layout import parse_run
from intruders.paper import RELATIVE_BAND
from intruders.simulate.trajectory import write_atomic
from intruders.studies.sensitivity import analysis as sensitivity
from intruders.studies.sensitivity.analysis import PAPER_TARGETS, VARIABLE, base_point
from intruders.studies.sensitivity.section import SensitivitySection

_ROWS = (("dx", 100.0, "final Δx (cm)"), ("dz", 100.0, "final Δz (cm)"),
         ("dtheta", 1.0, "final Δθ (rad, clockwise +)"))


def write_sensitivity_products(study: Any, run_paths: Iterable[str | Path],
                               out: Any) -> xr.Dataset:
    """The dataset (netCDF), the figure (PNG/PDF) and the markdown summary of the study.

    ``run_paths`` are ``{results}/{point}/runs/{scene}/seed{seed}.nc``: grouped by point.
    """
    section: SensitivitySection = study.section("sensitivity")
    scenes, seeds = list(section.scenes), list(section.seeds)
    points = dict(section.points)
    runs: dict[str, list[str]] = {point: [] for point in points}
    for path in run_paths:
        runs[parse_run(path)[0]].append(str(path))
    ds = sensitivity.sensitivity_dataset(runs, points, scenes, seeds)
    base = study.models[section.base_model]
    ds.attrs.update(base_model=base.name, base_time_step_s=base.time_step_s)
    base_values = {}
    for key, _ in points.values():
        if key != "base":
            value = sensitivity.base_value(base, key)
            base_values[key] = float(value) if value is not None else None
    for key, value in base_values.items():
        ds.attrs[f"base_{key}"] = value if value is not None else "none"
    write_atomic(ds, out.data)
    sensitivity_figure(ds, base_values, out.png)
    write_text(out.summary, sensitivity.summary_markdown(ds, base.name))
    return ds


def sensitivity_figure(ds: xr.Dataset, base_values: dict[str, float], path_png: str | Path) -> None:
    """One column per knob, one row per quantity: final values against the knob's value.

    Each scene is a line through the base point (open marker at the base's value), with the seed
    spread as error bars; the paper's numbers are dashed lines with their band (intruders.paper).
    """
    knobs = list(dict.fromkeys(str(k) for k in ds.knob.values if k != "base"))
    base = base_point(ds)
    fig, axes = plt.subplots(len(_ROWS), len(knobs), figsize=(2.6 * len(knobs) + 1, 7.5),
                             squeeze=False, sharey="row")
    for col, knob in enumerate(knobs):
        points = [p for p, k in zip(ds.point.values, ds.knob.values, strict=True) if k == knob]
        values = [float(ds.value.sel(point=p)) for p in points]
        base_value = base_values.get(knob)
        xs = [*values, base_value if base_value is not None else np.nan]
        order = np.argsort(xs)
        for row, (q, scale, label) in enumerate(_ROWS):
            ax = axes[row, col]
            for s, scene in enumerate(ds.scene.values):
                color = COLORS[(s + 1) % len(COLORS)]
                means = [float(ds[VARIABLE[q] + "_mean"].sel(point=p, scene=scene)) for p in points]
                stds = [float(ds[VARIABLE[q] + "_std"].sel(point=p, scene=scene)) for p in points]
                means.append(float(ds[VARIABLE[q] + "_mean"].sel(point=base, scene=scene)))
                stds.append(float(ds[VARIABLE[q] + "_std"].sel(point=base, scene=scene)))
                x = np.asarray(xs)[order]
                y = np.asarray(means)[order] * scale
                e = np.nan_to_num(np.asarray(stds)[order] * scale)
                ax.errorbar(x, y, yerr=e, fmt="o-", color=color, capsize=3, ms=5,
                            label=str(scene) if col == 0 and row == 0 else None)
                if base_value is not None:
                    ax.plot(base_value, means[-1] * scale, "o", mfc="white", mec=color, ms=8)
                target = PAPER_TARGETS.get((str(scene), q))
                if target is not None:
                    ax.axhline(target.value * scale, color=color, ls="--", lw=0.8)
                    low, high = target.band
                    ax.axhspan(low * scale, high * scale, color=color, alpha=0.08, lw=0)
            if knob.endswith("_Pa"):
                ax.set_xscale("log")
            if row == len(_ROWS) - 1:
                ax.set_xlabel(knob.replace(".", ".\n"), fontsize=8)
            if col == 0:
                ax.set_ylabel(label)
            ax.tick_params(labelsize=7)
    axes[0, 0].legend(frameon=False, fontsize=7)
    fig.suptitle(f"Sensitivity around {ds.attrs.get('base_model', '')}: one knob at a time\n"
                 f"(open marker: base; dashed: paper, band ±{RELATIVE_BAND:.0%} or 1 cm; "
                 f"bars: seed std)", fontsize=9)
    fig.tight_layout()
    save(fig, path_png)
