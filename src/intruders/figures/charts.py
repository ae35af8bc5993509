"""Charts of the studies of models: the stability sweep's map, the ladder's speed against
accuracy and a rung's curves against the reference's.  Labels are placed so that none overlaps
another (:func:`place_labels`)."""

from __future__ import annotations

from collections.abc import Sequence
from pathlib import Path

import numpy as np
import xarray as xr
from matplotlib.transforms import Bbox

from intruders.figures.paper_figures import COLORS, QUANTITY, _band, _labels, foot, plt, save

STATUS_STYLE = {"ok": ("o", "tab:green"), "unstable": ("X", "tab:red"),
                "lost_atoms": ("v", "tab:red"), "overlap": ("s", "tab:orange"),
                "timeout": ("d", "tab:gray")}


def stability_map(ds: xr.Dataset, bounds: dict[str, np.ndarray], paper_k: float,
                  path_png: str | Path) -> plt.Figure:
    """Stable and failed runs over (stiffness, step), analytic bounds, the paper's point.

    ``bounds`` holds arrays ``E``, ``soft_dt``, ``hard_dt`` and ``rayleigh`` for the base model.
    (a) absolute steps; (b) steps per Hertz contact, where the paper's 3D point can be placed;
    (c) the bias of stable runs against the finest step.
    """
    fig, (ax_a, ax_b, ax_c) = plt.subplots(1, 3, figsize=(15, 4.5))
    seen: set[str] = set()
    for e in ds.youngs_modulus.values:
        for k in ds.steps_per_contact.values:
            point = ds.sel(youngs_modulus=e, steps_per_contact=k)
            statuses = [str(s) for s in point.status.values if str(s)]
            worst = next((s for s in statuses if s != "ok"), "ok") if statuses else "timeout"
            marker, color = STATUS_STYLE.get(worst, ("P", "black"))
            label = worst if worst not in seen else None
            seen.add(worst)
            ax_a.scatter(e, float(point.time_step_s), marker=marker, color=color, s=60,
                         label=label, zorder=3)
            ax_b.scatter(e, k, marker=marker, color=color, s=60, zorder=3)
    ax_a.plot(bounds["E"], bounds["soft_dt"], "--", color="tab:green", label="soft bound t_c/20")
    ax_a.plot(bounds["E"], bounds["hard_dt"], "-", color="tab:red", label="hard bound t_c/5")
    ax_a.plot(bounds["E"], bounds["rayleigh"], ":", color="tab:purple", label="Rayleigh time")
    ax_b.axhline(20, ls="--", color="tab:green", label="soft bound: 20 steps")
    ax_b.axhline(5, ls="-", color="tab:red", label="hard bound: 5 steps")
    # the paper's point, named beside it (no legend entry: a legend marker would be a second star)
    paper_e = float(ds.attrs["paper_youngs_modulus_Pa"])
    ax_b.scatter(paper_e, paper_k, marker="*", s=250, color="gold", edgecolor="black", zorder=4)
    ax_b.annotate(f"paper: 3D, E = {paper_e / 1e9:g} GPa,\n"
                  f"dt = {ds.attrs.get('paper_time_step_s', float('nan')):.2g} s: "
                  f"{paper_k:.1f} steps per contact", (paper_e, paper_k), xytext=(-150, -38),
                  textcoords="offset points", fontsize=7,
                  arrowprops={"arrowstyle": "->", "color": "0.3", "lw": 0.8})
    for q, style in (("bias_dx", "o-"), ("bias_dz", "s--")):
        for i, e in enumerate(ds.youngs_modulus.values):
            ax_c.plot(ds.steps_per_contact, ds[q].isel(youngs_modulus=i), style,
                      color=COLORS[i % len(COLORS)], label=f"{q[5:]} E={e:.0e} Pa")
    ax_a.set(xscale="log", yscale="log", xlabel="Young's modulus E (Pa)", ylabel="time step (s)")
    ax_b.set(xscale="log", yscale="log", xlabel="Young's modulus E (Pa)",
             ylabel="steps per contact t_c / dt")
    ax_c.set(xscale="log", yscale="log", xlabel="steps per contact t_c / dt",
             ylabel="nRMSE against the finest step")
    ax_b.set_xlim(ax_a.get_xlim())
    ax_c.invert_xaxis()
    for ax, tag in ((ax_a, "(a)"), (ax_b, "(b)"), (ax_c, "(c)")):
        ax.legend(frameon=False, fontsize=7)
        ax.set_title(tag, loc="left", fontsize=9)
    fig.suptitle(f"stability of scene {ds.attrs.get('scene', '')} on model "
                 f"{ds.attrs.get('base_model', '')} ({ds.sizes['seed']} seeds)", fontsize=9)
    fig.tight_layout()
    save(fig, path_png)
    return fig


#: offsets (points) tried in turn for a label beside its marker: right, left, above, below...
_OFFSETS = ((6, 3), (6, -11), (-6, 3), (-6, -11), (0, 9), (0, -17), (12, 14), (12, -22),
            (-12, 14), (-12, -22), (22, 3), (-22, 3), (0, 24), (0, -30))


def place_labels(ax: plt.Axes, xs: Sequence[float], ys: Sequence[float],
                 texts: Sequence[str], colors: Sequence[str] | None = None,
                 fontsize: float = 7.5) -> list[plt.Text]:
    """Annotate each point with its text at the first offset where the label overlaps no label
    placed before and no marker (the least overlap where none is free).  The axes' limits must
    be final: the placement is in display coordinates."""
    fig = ax.figure
    renderer = fig.canvas.get_renderer()
    to_display = ax.transData.transform
    markers = [Bbox.from_bounds(*(to_display((x, y)) - 5), 10, 10) for x, y in zip(xs, ys,
                                                                                     strict=True)]
    placed: list[Bbox] = []
    out = []
    for k, (x, y, text) in enumerate(zip(xs, ys, texts, strict=True)):
        best, best_cost = None, np.inf
        for dx, dy in _OFFSETS:
            label = ax.annotate(text, (x, y), xytext=(dx, dy), textcoords="offset points",
                                fontsize=fontsize, ha="left" if dx >= 0 else "right",
                                color=(colors[k] if colors else "black"),
                                annotation_clip=False)
            box = label.get_window_extent(renderer)
            others = placed + [m for i, m in enumerate(markers) if i != k]
            cost = sum(_overlap(box, other) for other in others)
            cost += _outside(box, ax.get_window_extent(renderer))
            if cost < best_cost:
                if best is not None:
                    best[0].remove()
                best, best_cost = (label, box), cost
            else:
                label.remove()
            if cost == 0:
                break
        placed.append(best[1])
        out.append(best[0])
    return out


def _overlap(a: Bbox, b: Bbox) -> float:
    width = min(a.x1, b.x1) - max(a.x0, b.x0)
    height = min(a.y1, b.y1) - max(a.y0, b.y0)
    return max(width, 0.0) * max(height, 0.0)


def _outside(box: Bbox, frame: Bbox) -> float:
    inside = _overlap(box, frame)
    return box.width * box.height - inside


def speed_accuracy_chart(table: xr.Dataset, front: Sequence[int],
                         path_png: str | Path) -> plt.Figure:
    """Error against cost, one marker per model: cost relative to the reference's, error the
    worst nRMSE of mean Δx, Δz (log axes); the reference itself, at zero error and cost 1, in a
    strip of its own below; the noise floor a line; the Pareto front; the 90 % bootstrap
    interval of each rung's error where the table carries one (``error_low``, ``error_high``)."""
    reference = str(table.attrs.get("reference", ""))
    cost = table.cpu_s_per_run.values
    ref_cost = float(table.cpu_s_per_run.sel(model=reference)) if reference in table.model else \
        float(np.nanmin(cost))
    rel = cost / ref_cost
    error = table.error.values
    has_interval = "error_low" in table and "error_high" in table
    fig, (ax, ax_zero) = plt.subplots(2, 1, figsize=(8, 6.2), sharex=True,
                                      height_ratios=(6, 0.7))
    floors = table.noise_floor.sel(quantity=["dx", "dz"]).values
    floor = float(np.nanmax(floors)) if np.isfinite(floors).any() else float("nan")
    rungs = [i for i, m in enumerate(table.model.values) if str(m) != reference
             and np.isfinite(rel[i])]
    measured = [i for i in rungs if np.isfinite(error[i]) and error[i] > 0]
    values = [error[i] for i in measured] + ([floor] if np.isfinite(floor) else [])
    low, high = (min(values) / 1.6, max(values) * 1.8) if values else (1e-2, 1.0)
    failed_y = high / 1.25
    xs, ys, texts, colors = [], [], [], []
    for i in rungs:
        name = str(table.model.values[i])
        ok = float(table.ok_fraction.values[i]) if "ok_fraction" in table else 1.0
        if not np.isfinite(error[i]):  # every run of the model failed: no error to measure
            ax.scatter(rel[i], failed_y, s=70, marker="X", color="tab:red", zorder=3)
            xs.append(rel[i]), ys.append(failed_y), texts.append(f"{name} (runs failed)")
            colors.append("tab:red")
            continue
        y = max(error[i], low)
        if has_interval and np.isfinite(table.error_low.values[i]):
            ax.errorbar(rel[i], y, yerr=[[max(y - table.error_low.values[i], 0)],
                                         [max(table.error_high.values[i] - y, 0)]],
                        fmt="none", color="0.4", capsize=2, lw=0.8, zorder=2)
        ax.scatter(rel[i], y, s=60, marker="o", color="tab:blue" if ok >= 1 else "white",
                   edgecolor="black" if ok >= 1 else "tab:red", zorder=3)
        xs.append(rel[i]), ys.append(y)
        texts.append(name + ("" if ok >= 1 else f" ({ok:.0%} of runs ok)"))
        colors.append("black" if ok >= 1 else "tab:red")
    on_front = [i for i in front if str(table.model.values[i]) != reference]
    ax.plot(rel[on_front], [max(error[i], low) for i in on_front], "-", color="tab:red", lw=1,
            label="Pareto front (the reference ends it, at zero error)", zorder=1)
    if np.isfinite(floor):
        ax.axhline(floor, color="0.45", ls="--", lw=1,
                   label=f"noise floor {floor:.3f}: two ensembles of the reference differ by this")
        ax.axhspan(low, floor, color="0.93", lw=0, zorder=0)
    finite = rel[np.isfinite(rel)]
    ax.set(xscale="log", yscale="log", ylim=(low, high),
           xlim=(finite.min() / 1.6, max(finite.max(), 1.0) * 1.9),
           ylabel="worst nRMSE of mean Δx, Δz against the reference")
    ax.legend(frameon=False, fontsize=7, loc="lower left")
    ax_zero.scatter([1.0], [0.0], marker="*", s=160, color="gold", edgecolor="black", zorder=3)
    # the label on the side with room: left of the star when some rung is cheaper (the axis
    # then spans decades below 1), right only when none is (the reference is the cheapest)
    left = bool((finite < 1.0).any())
    ax_zero.annotate(f"{reference}: the reference (error 0 by definition, cost 1 = "
                     f"{ref_cost:.0f} CPU s per run)", (1.0, 0.0),
                     xytext=(-10, 0) if left else (10, 0), textcoords="offset points",
                     ha="right" if left else "left", va="center", fontsize=7.5)
    ax_zero.set_ylim(-1, 1)
    ax_zero.set_yticks([0.0], ["0"])
    ax_zero.set_xlabel("CPU seconds per release run, relative to the reference's")
    interval = ("bars: 90 % bootstrap interval of each rung's error over seeds" if has_interval
                else "this table carries no intervals of the errors (it was built before they "
                     "were computed): none drawn")
    ax.set_title(f"speed against accuracy (reference {reference})", fontsize=9)
    foot(fig, [f"Error bars: {interval}.",
               "Open red circles: rungs some of whose runs failed (their error is that of the "
               "survivors; not candidates). Shaded: errors below the noise floor, which seeds "
               "alone would give."])
    fig.canvas.draw()  # the layout is final: labels are placed in display coordinates
    place_labels(ax, xs, ys, texts, colors)
    save(fig, path_png)
    return fig


def ladder_baseline(table: xr.Dataset, model: str) -> str:
    """What the ladder's table measured ``model`` against (tables before baselines: the
    reference)."""
    if "baseline" in table:
        return str(table.baseline.sel(model=model).item())
    return str(table.attrs.get("reference", "reference"))


def reference_comparison(model_ds: xr.Dataset, reference_ds: xr.Dataset, table: xr.Dataset,
                         model: str, path_png: str | Path) -> plt.Figure:
    """Supplement: a model's ensemble-mean Δx(t), Δz(t) against the reference's (band: the
    reference's seed spread), per ladder scene and intruder, titled with the nRMSE."""
    scenes = [str(s) for s in table.scene.values]
    fig, axes = plt.subplots(len(scenes), 2, figsize=(8, 2.6 * len(scenes)), squeeze=False)
    for row, scene in enumerate(scenes):
        for col, quantity in enumerate(("dx", "dz")):
            ax = axes[row, col]
            var, scale, label = QUANTITY[quantity]
            for source, style, ds in (("reference", "-", reference_ds), (model, "--", model_ds)):
                sub = ds[var].sel(scene=scene).where(ds.run_status.sel(scene=scene) == "ok")
                for k, name in enumerate(_labels(ds, scene)):
                    curve = sub.isel(intruder=k)
                    mean = curve.mean("seed").values
                    if source == "reference":
                        _band(ax, ds.time.values, mean, curve.std("seed").values,
                              f"{name} ({ladder_baseline(table, model)})",
                              COLORS[k], scale)
                    else:
                        ax.plot(ds.time.values, mean * scale, style, color=COLORS[k],
                                label=f"{name} ({model})")
            error = float(table.nrmse.sel(model=model, scene=scene, quantity=quantity))
            ax.set_title(f"{scene}: nRMSE {error:.3f}", fontsize=9)
            ax.set_ylabel(label)
            ax.set_xlabel("t (s)")
            ax.legend(frameon=False, fontsize=6)
    fig.tight_layout()
    save(fig, path_png)
    return fig
