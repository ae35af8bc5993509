"""The paper's figures, drawn from aggregated datasets (PNG and PDF).

Naming follows the paper: NearTwin and FarTwin (the twins), CMTwin (their common centre of mass),
RTwin (the rigid twin), Single (one intruder at a given x0).  Curves are ensemble means over the
seeds whose runs ended ok, with the band of the mean's 90 % t interval, the interval every
verdict uses (:func:`intruders.statistics.interval_half_width`); every legend says how many runs a
curve averages, and legends sit below the panels, off the curves.

Held values: a run's positions are held at their last value after its end (``run_end_time_s``).
A curve is solid while every run it averages was still running, dashed from the first run's end
to the last one's (some of its runs held), and not drawn after the last run's end (all held).

The paper's stated numbers (:mod:`intruders.paper`, nowhere else) are open diamonds with the
paper's band as a bar, in a strip beside the time axis (they are finals, which the paper states
at no time); the figure's foot says where the paper states each.  Numbers derived from
the paper's words (CMTwin ≈ 6 cm and Single(4 cm) ≈ 1 cm, from "6 times" and "a difference of
nearly 5 cm") are open squares, labelled derived, in the figures whose claim uses them; a
number is never drawn as a multiple of the model's own value.  Particle figures:
:mod:`intruders.figures.particles`; the ladder's and the stability sweep's charts:
:mod:`intruders.figures.charts`.
"""

from __future__ import annotations

import textwrap
from collections.abc import Sequence
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
import xarray as xr  # noqa: E402

from intruders import paper  # noqa: E402
from intruders.files import save_figure  # noqa: E402
from intruders.simulate.trajectory import final_mask  # noqa: E402
from intruders.statistics import interval_half_width, seed_estimate  # noqa: E402

COLORS = ["black", "tab:red", "tab:blue", "tab:green", "tab:purple", "tab:orange"]
QUANTITY = {"dx": ("dx_m", 100.0, "Δx (cm)"), "dz": ("dz_m", 100.0, "Δz (cm)"),
            "dtheta": ("dtheta_rad", 1.0, "Δθ (rad, clockwise +)")}
#: CMTwin and the Singles of Figs. 4, 5, 8 (b): hues and line styles apart
CM_STYLE = ("tab:purple", "-")
SINGLE_STYLES = {"single_x0_0cm": ("tab:orange", "-."), "single_x0_4cm": ("tab:green", ":")}
HELD_NOTE = ("solid: every run still running; dashed: some runs had ended (their positions held "
             "at the last value); the curve stops at the last run's end; an open triangle there: "
             "some of its runs were stopped by their cap while still moving (no final).")


def save(fig: plt.Figure, path_png: str | Path) -> None:
    """Write the figure as PNG and as PDF beside it, each via a temporary name."""
    save_figure(fig, path_png, dpi=150)
    plt.close(fig)


def ok_runs(ds: xr.Dataset, scene: str) -> int:
    """How many of a scene's runs ended ok (those the means average)."""
    return int((ds.run_status.sel(scene=scene) == "ok").sum())


def moving_at_cap(ds: xr.Dataset, scene: str) -> int:
    """How many of a scene's ok runs were stopped by their cap while still moving: their last
    value is no final (``run_at_rest`` 0 and the stop reason ``t_max``)."""
    if "run_at_rest" not in ds or "run_stop_reason" not in ds:
        return 0
    ok = ds.run_status.sel(scene=scene) == "ok"
    capped = (ds.run_at_rest.sel(scene=scene) == 0) & (ds.run_stop_reason.sel(scene=scene)
                                                       == "t_max")
    return int((ok & capped).sum())


def count_label(ds: xr.Dataset, scene: str, name: str) -> str:
    """A curve's legend: its name, its run count and, where some were capped while moving, how
    many (their curve ends in an open triangle: it would have gone on)."""
    moving = moving_at_cap(ds, scene)
    return f"{name} (n = {ok_runs(ds, scene)})" + (f" — {moving} moving at the cap"
                                                    if moving else "")


def _seeds(ds: xr.Dataset) -> str:
    n = ds.sizes["seed"]
    return f"{n} seed" if n == 1 else f"{n} seeds"


def run_ends(ds: xr.Dataset, scene: str) -> tuple[float, float]:
    """(earliest, latest) end of a scene's ok runs, s; the time axis' end where unrecorded."""
    last = float(ds.time.values[-1])
    if "run_end_time_s" not in ds:
        return last, last
    ends = ds.run_end_time_s.sel(scene=scene).where(ds.run_status.sel(scene=scene) == "ok").values
    ends = ends[np.isfinite(ends)]
    return (float(ends.min()), float(ends.max())) if ends.size else (last, last)


def _band(ax: plt.Axes, t: np.ndarray, mean: np.ndarray, half_width: np.ndarray, label: str,
          color: str, scale: float, ends: tuple[float, float] | None = None,
          style: str = "-", moving: bool = False) -> None:
    """Mean and its ± ``half_width`` band: solid up to ``ends[0]``, dashed (thin) to
    ``ends[1]``, then nothing; with ``moving`` (some runs capped while moving) an open triangle
    at its end."""
    first, last = ends if ends is not None else (t[-1], t[-1])
    measured, held = t <= first, (t >= first) & (t <= last)
    if moving and (t <= last).any():
        end = int(np.flatnonzero(t <= last)[-1])
        ax.plot([t[end]], [mean[end] * scale], ">", ms=7, mfc="white", mec=color, zorder=4)
    ax.plot(t[measured], mean[measured] * scale, style, color=color, label=label)
    if held.sum() > 1 and last > first:
        ax.plot(t[held], mean[held] * scale, "--", color=color, lw=0.8)
    shown = t <= last
    if np.isfinite(half_width[shown]).any():
        ax.fill_between(t[shown], (mean - half_width)[shown] * scale,
                        (mean + half_width)[shown] * scale, color=color, alpha=0.18, lw=0)


def interval_of(ds: xr.Dataset, scene: str, std: xr.DataArray) -> np.ndarray:
    """The 90 % t half width of a scene's mean curve from its seed std over its ok runs."""
    return interval_half_width(std.values, ok_runs(ds, scene))


def _labels(ds: xr.Dataset, scene: str) -> list[str]:
    return [str(v) for v in ds.intruder_label.sel(scene=scene).values if str(v)]


def _has(ds: xr.Dataset, scene: str) -> bool:
    return scene in ds.scene.values


def is_derived(number: paper.Stated) -> bool:
    """Whether the number is the paper's words combined by us, not a number it states."""
    return number.origin == paper.DERIVED


def stated(name: str, derived: bool = False) -> paper.Stated | None:
    """The paper's number ``name`` if the paper states it (or, with ``derived``, if it is
    derived from the paper's words), else None."""
    number = paper.BY_NAME.get(name)
    return None if number is None or (is_derived(number) and not derived) else number


def paper_marker(ax: plt.Axes, x: float, value: float, half_width: float, scale: float,
                 color: str, label: str, derived: bool = False) -> None:
    """The paper's number as an open diamond (a square when derived) with its band as a bar."""
    ax.errorbar([x], [value * scale], yerr=[half_width * scale], fmt="s" if derived else "D",
                ms=7, mfc="white", mec=color, mew=1.5, color=color, capsize=4, lw=1.2,
                label=label, zorder=5)


def paper_number(ax: plt.Axes, x: float, number: paper.Stated, scale: float,
                 color: str) -> str:
    """Draw ``number`` (:func:`paper_marker`); return its source line for the figure's foot."""
    derived = is_derived(number)
    paper_marker(ax, x, number.value, number.allowed, scale, color,
                 f"paper{' (derived)' if derived else ''}: {number.description}, "
                 f"{number.text()}", derived)
    return f"{number.description}: {number.source}, {number.where}"


def foot(fig: plt.Figure, lines: Sequence[str]) -> None:
    """The figure's caption at its foot (markers' sources, what the line styles mean)."""
    text = "\n".join(textwrap.fill(line, 170) for line in lines if line)
    rows = text.count("\n") + 1
    line_height = 8.5 / 72 / fig.get_figheight()  # 6.5 pt type, as a share of the height
    fig.text(0.01, 0.01, text, fontsize=6.5, va="bottom", ha="left", color="0.25")
    fig.tight_layout(rect=(0, min(0.015 + line_height * rows, 0.45), 1, 1))


def legend_below(ax: plt.Axes, extra: Sequence[plt.Axes] = (), below: float = 0.16) -> None:
    """The panel's legend (with the entries of ``extra`` axes) below it, off every curve;
    ``below``: its top under the axes' bottom, in axes heights (clear of the tick labels)."""
    handles, labels = ax.get_legend_handles_labels()
    for other in extra:
        more = other.get_legend_handles_labels()
        handles, labels = handles + more[0], labels + more[1]
    if handles:
        ax.legend(handles, labels, frameon=False, fontsize=7, loc="upper left",
                  bbox_to_anchor=(0.0, -below), ncol=1)


def _finish(fig: plt.Figure, axes: Sequence[plt.Axes], ds: xr.Dataset, ylabel: str,
            strip: plt.Axes | None = None) -> None:
    for ax, tag in zip(axes, "abcdef", strict=False):
        ax.set_xlabel("t (s)")
        ax.axhline(0, color="0.85", lw=0.8)
        legend_below(ax, [strip] if strip is not None and ax is axes[-1] else [])
        ax.set_title(f"({tag})", loc="left", fontsize=9)
    axes[0].set_ylabel(ylabel)
    fig.suptitle(f"model {ds.attrs.get('model', '')}: mean over the seeds' ok runs, band: its "
                 f"90 % t interval ({_seeds(ds)}; n in the legends)", fontsize=9)


def paper_strip(strip: plt.Axes, markers: int) -> None:
    """The narrow panel right of (b), on its y axis, for the paper's finals: the paper states
    them at no time, so they stand off the time axis, one column each (none: no panel)."""
    if not markers:
        strip.set_axis_off()
        return
    strip.set_xlim(-0.7, max(markers, 1) - 0.3)
    strip.set_xticks([])
    strip.tick_params(labelleft=False)
    strip.set_title("paper,\nfinal", fontsize=7)
    strip.axhline(0, color="0.85", lw=0.8)


def twins_time_series(ds: xr.Dataset, quantity: str, path_png: str | Path, twins: str = "twins",
                      singles: Sequence[str] = ("single_x0_0cm", "single_x0_4cm")) -> plt.Figure:
    """Paper Figs. 4, 5, 8: (a) each twin; (b) CMTwin (or the twins' mean angle) and Singles,
    with the paper's final numbers where it states one (Single x0 = 0; CMTwin ≈ 6 × Single)."""
    name, scale, ylabel = QUANTITY[quantity]
    t = ds.time.values
    fig, (ax_a, ax_b, strip) = plt.subplots(1, 3, figsize=(10.6, 5.8), sharey=True,
                                            gridspec_kw={"width_ratios": (1, 1, 0.09)})
    tw = ds.sel(scene=twins)
    ends = run_ends(ds, twins)
    moving = moving_at_cap(ds, twins) > 0
    for k, label in enumerate(_labels(ds, twins)):
        _band(ax_a, t, tw[f"{name}_mean"].isel(intruder=k).values,
              interval_of(ds, twins, tw[f"{name}_std"].isel(intruder=k)),
              count_label(ds, twins, label), COLORS[k], scale, ends, moving=moving)
    cm_label = "CMTwin" if quantity != "dtheta" else "twins' mean"
    _band(ax_b, t, tw[f"cm_{name}_mean"].values, interval_of(ds, twins, tw[f"cm_{name}_std"]),
          count_label(ds, twins, cm_label), CM_STYLE[0], scale, ends, CM_STYLE[1],
          moving=moving)
    numbers: list[tuple[paper.Stated, str]] = []
    for single in singles:
        if not _has(ds, single):
            continue
        color, style = SINGLE_STYLES.get(single, ("tab:brown", "-"))
        sub = ds.sel(scene=single)
        gap_cm = single.split("_x0_")[-1]
        _band(ax_b, t, sub[f"{name}_mean"].isel(intruder=0).values,
              interval_of(ds, single, sub[f"{name}_std"].isel(intruder=0)),
              count_label(ds, single, f"Single x0={gap_cm}"), color, scale,
              run_ends(ds, single), style, moving=moving_at_cap(ds, single) > 0)
        number = stated(f"{single}_{quantity}", derived=True)
        if number is not None:
            numbers.append((number, color))
    cm_number = stated(f"cmtwin_{quantity}", derived=True)
    if cm_number is not None:
        numbers.append((cm_number, CM_STYLE[0]))
    sources = [paper_number(strip, column, number, scale, color)
               for column, (number, color) in enumerate(numbers)]
    paper_strip(strip, len(numbers))
    _finish(fig, (ax_a, ax_b), ds, ylabel, strip)
    notes = ["Paper's numbers (right strip: finals, which the paper states at no time; open "
             "diamonds; squares: derived from its words; bar: the band that counts as "
             "agreeing), from intruders.paper: " + "; ".join(sources) + "." if sources else
             "The paper states no number for this figure."]
    foot(fig, [*notes, HELD_NOTE])
    save(fig, path_png)
    return fig


def _path(ds: xr.Dataset, scene: str, x: xr.DataArray, dz: xr.DataArray) -> tuple[np.ndarray,
                                                                                  np.ndarray]:
    """The mean path up to the last run's end (held samples after it dropped)."""
    keep = ds.time.values <= run_ends(ds, scene)[1]
    return x.values[keep] * 100, dz.values[keep] * 100


def trajectories(ds: xr.Dataset, path_png: str | Path, twins: str = "twins",
                 single: str = "single_x0_4cm", rigid: str = "rigid_twin") -> plt.Figure:
    """Paper Fig. 3: (a) the twins' mean paths; (b) CMTwin (and RTwin) against Single x0=4 cm;
    x and Δz in cm at equal aspect."""
    fig, (ax_a, ax_b) = plt.subplots(1, 2, figsize=(10, 4.8))
    tw = ds.sel(scene=twins)
    n = ok_runs(ds, twins)
    for k, label in enumerate(_labels(ds, twins)):
        x = tw.x_m.isel(intruder=k).where(tw.run_status == "ok").mean("seed")
        ax_a.plot(*_path(ds, twins, x, tw.dz_m_mean.isel(intruder=k)), ".", ms=2,
                  color=COLORS[k], label=f"{label} (n = {n})")
    cm_x = tw.cm_x_m.where(tw.run_status == "ok").mean("seed")
    ax_b.plot(*_path(ds, twins, cm_x, tw.cm_dz_m_mean), ".", ms=2, color=CM_STYLE[0],
              label=f"CMTwin (n = {n})")
    if _has(ds, rigid):
        rt = ds.sel(scene=rigid)
        rt_x = rt.cm_x_m.where(rt.run_status == "ok").mean("seed")
        ax_b.plot(*_path(ds, rigid, rt_x, rt.cm_dz_m_mean), ".", ms=2, color="tab:blue",
                  label=f"RTwin (n = {ok_runs(ds, rigid)})")
    if _has(ds, single):
        sg = ds.sel(scene=single)
        sg_x = sg.x_m.isel(intruder=0).where(sg.run_status == "ok").mean("seed")
        ax_b.plot(*_path(ds, single, sg_x, sg.dz_m_mean.isel(intruder=0)), ".", ms=2,
                  color=SINGLE_STYLES[single][0] if single in SINGLE_STYLES else "black",
                  label=f"Single x0=4cm (n = {ok_runs(ds, single)})")
    for ax, tag in ((ax_a, "(a)"), (ax_b, "(b)")):
        ax.set_xlabel("x (cm, from the wall)")
        ax.set_ylabel("Δz (cm)")
        ax.set_xlim(left=0)
        ax.set_aspect("equal", adjustable="datalim")
        legend_below(ax)
        ax.set_title(tag, loc="left", fontsize=9)
    fig.suptitle(f"model {ds.attrs.get('model', '')}: mean centre paths over the seeds' ok runs "
                 f"({_seeds(ds)}), to the last run's end; equal aspect", fontsize=9)
    fig.tight_layout()
    save(fig, path_png)
    return fig


def seed_means(values: np.ndarray, scale: float) -> tuple[np.ndarray, np.ndarray]:
    """(mean, 90 % t half width) of each row's finite values (one row per point, one value per
    seed), scaled: the verdicts' estimate (:func:`intruders.statistics.seed_estimate`)."""
    estimates = [seed_estimate(row) for row in values]
    return (np.array([e.mean for e in estimates]) * scale,
            np.array([e.high - e.mean for e in estimates]) * scale)


def x0_sweep(ds: xr.Dataset, path_png: str | Path,
             prefix: str = "single_x0_") -> plt.Figure:
    """Claim 1: the final repulsion of a single intruder against its release distance x0.

    Finals are the last samples of runs whose end is final (at rest or at the bottom,
    :func:`intruders.simulate.trajectory.final_mask`); each point says its run count and cell width.
    Beside them, open grey circles: every ok run's value at the paper's last frame (0.62 s),
    at rest or still moving, so that a sweep whose runs are capped while moving still shows
    where they were on the paper's time axis."""
    scenes = [str(s) for s in ds.scene.values if str(s).startswith(prefix)]
    x0 = np.array([float(s.removeprefix(prefix).removesuffix("cm")) for s in scenes])
    order = np.argsort(x0)
    final = final_mask(ds)
    fig, (ax_x, ax_z) = plt.subplots(1, 2, figsize=(10, 5.8))
    sources: list[str] = []
    for ax, quantity, label in ((ax_x, "dx", "Δx (cm)"), (ax_z, "dz", "Δz (cm)")):
        var, scale, _ = QUANTITY[quantity]
        values = np.array([ds.sel(scene=s)[var].isel(intruder=0, time=-1)
                           .where(final.sel(scene=s)).values for s in scenes])
        counts = np.isfinite(values).sum(axis=1)
        mean, half = seed_means(values, scale)
        # points, not a line: each x0 is its own ensemble; one run has no interval (hollow)
        several = order[counts[order] >= 2]
        single_run = order[counts[order] == 1]
        if several.size:
            ax.errorbar(x0[several], mean[several], yerr=half[several], fmt="o", color="black",
                        capsize=3, label="this model, final (at rest): mean [90 % t interval]")
        if single_run.size:
            ax.plot(x0[single_run], mean[single_run], "o", color="black", mfc="white",
                    label="this model, final: one run (no interval)")
        frame = paper.SNAPSHOT_TIMES_S[-1]
        if ds.sizes["time"] and float(ds.time[-1]) >= frame - 1e-6:
            then = np.array([ds.sel(scene=s)[var].isel(intruder=0).sel(time=frame, method="nearest")
                             .where(ds.run_status.sel(scene=s) == "ok").values for s in scenes])
            then_mean, then_half = seed_means(then, scale)
            ax.errorbar(x0[order] - 0.3, then_mean[order], yerr=np.nan_to_num(then_half[order]),
                        fmt="o", color="0.5", mfc="white", capsize=3,
                        label=f"this model at {frame:g} s, every ok run (moving or not)")
        ticks = []
        for i in order:
            width = (ds.run_cell_width_m.sel(scene=scenes[i]).values if "run_cell_width_m" in ds
                     else np.array([np.nan]))
            width = np.unique(np.round(width[np.isfinite(width)] * 100, 2))
            cell = "/".join(f"{w:g}" for w in width) if width.size else "?"
            ticks.append(f"{x0[i]:g}\nn={counts[i]}\n{cell} cm")
        ax.set_xticks(x0[order], ticks, fontsize=7)
        labelled = {False: False, True: False}
        for i, scene in enumerate(scenes):
            number = stated(f"{scene}_{quantity}", derived=True)
            if number is None:
                continue
            derived = is_derived(number)
            paper_marker(ax, x0[i] + 0.3, number.value, number.allowed, scale, "tab:red",
                         None if labelled[derived] else
                         "paper's number, derived from its words (bar: its band)" if derived
                         else "paper's number (bar: its band)", derived)
            labelled[derived] = True
            sources.append(f"{number.description}: {number.source}, {number.where}")
        ax.set_xlabel("x0 (cm); below it: final runs n, cell width")
        ax.set_ylabel(label)
        ax.axhline(0, color="0.85", lw=0.8)
        legend_below(ax, below=0.45)
    fig.suptitle(textwrap.fill(f"single intruder x0 sweep, model {ds.attrs.get('model', '')} "
                               f"({_seeds(ds)}; n: runs ending at rest or at the bottom; cell: "
                               "the cell width of the point's runs)", 120), fontsize=9)
    foot(fig, ["Paper's numbers (red open diamonds beside their x0, squares where derived from "
               "its words; bar: the band that counts as agreeing), from intruders.paper: "
               + "; ".join(sources) + "."])
    save(fig, path_png)
    return fig
