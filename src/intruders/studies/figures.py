"""Figures of the studies built on many models: the sensitivity study's small multiples and
the calibration's targets against candidates."""

from __future__ import annotations

import textwrap
from pathlib import Path

import numpy as np
import xarray as xr

from intruders.figures.paper_figures import COLORS, plt, save
from intruders.paper import RELATIVE_BAND
from intruders.studies.calibration.analysis import TARGETS
from intruders.studies.sensitivity.analysis import PAPER_TARGETS, VARIABLE, base_point

_ROWS = (("dx", 100.0, "final Δx (cm)"), ("dz", 100.0, "final Δz (cm)"),
         ("dtheta", 1.0, "final Δθ (rad, clockwise +)"))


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


def calibration_figure(ds: xr.Dataset, path_png: str | Path) -> None:
    """One panel per target: each candidate's seed mean (bar: seed std, dots: seeds) against
    the paper's number (dashed) and its band; last panel: the rotations."""
    candidates = [str(c) for c in ds.candidate.values]
    x = np.arange(len(candidates))
    fig, axes = plt.subplots(2, 4, figsize=(13, 6.5), squeeze=False)
    for ax, target in zip(axes.flat, TARGETS, strict=False):
        scale = 100.0 if target.unit == "m" else 1.0
        values = ds.value.sel(target=target.name).values * scale
        mean = ds["mean"].sel(target=target.name).values * scale
        std = np.nan_to_num(ds["std"].sel(target=target.name).values * scale)
        ax.errorbar(x, mean, yerr=std, fmt="o", color=COLORS[0], capsize=4, ms=7)
        for k in range(values.shape[1]):
            ax.plot(x + 0.12, values[:, k], ".", color="0.5")
        low, high = target.band
        ax.axhline(target.value * scale, color="k", ls="--", lw=0.8)
        ax.axhspan(low * scale, high * scale, color="k", alpha=0.08, lw=0)
        unit = {"m": "cm", "1": "", "s": "s"}[target.unit]
        ax.set_title("\n".join(textwrap.wrap(target.description, 42)), fontsize=8)
        ax.set_ylabel(unit)
        ax.set_xticks(x, candidates, rotation=30, ha="right", fontsize=7)
        ax.set_xlim(-0.5, len(candidates) - 0.5)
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
    fig.suptitle(f"Calibration against the paper (dashed; band: ±{RELATIVE_BAND:.0%} or the "
                 f"paper's band); chosen: {ds.attrs.get('chosen', '')}", fontsize=9)
    fig.tight_layout()
    save(fig, path_png)
