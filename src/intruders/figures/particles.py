"""Figures of particles to scale: snapshots of a run (paper Figs. 2, 6, 7) and the prepared bed
(supplement Fig. S1).  Axes are in cm from the near wall and the floor, with a scale bar and the
cell's width; the intruders' centre paths are drawn at equal aspect."""

from __future__ import annotations

from collections.abc import Sequence
from pathlib import Path

import numpy as np
from matplotlib.collections import PatchCollection
from matplotlib.patches import Circle
from matplotlib.ticker import FuncFormatter
from mpl_toolkits.axes_grid1.anchored_artists import AnchoredSizeBar

from intruders.figures.paper_figures import COLORS, plt, save
from intruders.files import load_dataset

#: length of the scale bar, m
SCALE_BAR_M = 0.05
_CM = FuncFormatter(lambda value, _: f"{value * 100:g}")


def read_dump(path: str | Path) -> dict[str, np.ndarray]:
    """Columns of a one-frame LAMMPS text dump (as written by ``write_dump ... custom``)."""
    lines = Path(path).read_text().splitlines()
    start = next(i for i, line in enumerate(lines) if line.startswith("ITEM: ATOMS"))
    names = lines[start].split()[2:]
    rows = np.array([line.split() for line in lines[start + 1:]], dtype=float)
    return {name: rows[:, k] for k, name in enumerate(names)}


def read_data_file(path: str | Path) -> dict[str, np.ndarray]:
    """Particles of a LAMMPS data file written by ``write_data`` (atom style sphere)."""
    lines = Path(path).read_text().splitlines()
    start = next(i for i, line in enumerate(lines) if line.startswith("Atoms"))
    rows = []
    for line in lines[start + 2:]:
        if not line.strip():
            break
        rows.append(line.split()[:7])
    data = np.array(rows, dtype=float)  # id type diameter density x y z
    return {"id": data[:, 0], "type": data[:, 1], "radius": data[:, 2] / 2, "x": data[:, 4],
            "y": data[:, 5], "z": data[:, 6]}


def _vertical(frame: dict[str, np.ndarray]) -> np.ndarray:
    return frame["z"] if np.ptp(frame["z"]) > 1e-9 else frame["y"]


def cm_axes(ax: plt.Axes, width_m: float, left: bool = True) -> None:
    """Ticks in cm (data in m), the cell's walls drawn, a scale bar of :data:`SCALE_BAR_M`."""
    ax.xaxis.set_major_formatter(_CM)
    ax.yaxis.set_major_formatter(_CM)
    ax.set_xlabel(f"x (cm); cell width {width_m * 100:g} cm", fontsize=8)
    if left:
        ax.set_ylabel("z (cm, from the floor)", fontsize=8)
    ax.tick_params(labelsize=7)
    for x in (0.0, width_m):
        ax.axvline(x, color="black", lw=1.2)
    ax.add_artist(AnchoredSizeBar(ax.transData, SCALE_BAR_M, f"{SCALE_BAR_M * 100:g} cm",
                                  "lower right", pad=0.3, borderpad=0.3, sep=2, frameon=True,
                                  size_vertical=0.002, fontproperties={"size": 7}))


def draw_particles(ax: plt.Axes, frame: dict[str, np.ndarray], thetas: Sequence[float],
                   width_m: float,
                   intruders: Sequence[tuple[float, float, float]] | None = None,
                   grain_colors: np.ndarray | None = None) -> PatchCollection:
    """Grains and intruders to scale; a radius line marks each intruder's rotation.

    ``intruders`` are (x, vertical, radius) of each intruder; without them every non-grain
    particle is taken for an intruder (a 2D disk).  A 3D intruder is a clump: its spheres are
    drawn in projection, its outline and rotation marker from ``intruders``.  ``grain_colors``:
    values to colour the grains by (e.g. their radii), else grey.  Returns the grains.
    """
    vertical = _vertical(frame)
    grains = frame["type"] == 1
    patches = PatchCollection(
        [Circle((x, z), r) for x, z, r in zip(frame["x"][grains], vertical[grains],
                                               frame["radius"][grains], strict=True)],
        facecolor="0.75", edgecolor="0.55", lw=0.1)
    if grain_colors is not None:
        patches.set_array(np.asarray(grain_colors)[grains])
        patches.set_edgecolor("none")
    ax.add_collection(patches)
    big = np.nonzero(~grains)[0]
    if intruders is None:
        intruders = [(frame["x"][i], vertical[i], frame["radius"][i]) for i in big]
    elif len(big) > len(intruders):  # clumps of spheres
        ax.add_collection(PatchCollection(
            [Circle((frame["x"][i], vertical[i]), frame["radius"][i]) for i in big],
            facecolor="tab:orange", edgecolor="none"))
    for k, (x, z, r) in enumerate(intruders):
        face = "tab:orange" if len(big) == len(intruders) else "none"
        ax.add_patch(Circle((x, z), r, facecolor=face, edgecolor="black", lw=0.6))
        theta = thetas[k] if k < len(thetas) else 0.0
        # the marker starts pointing up; theta is clockwise positive
        ax.plot([x, x + r * np.sin(theta)], [z, z + r * np.cos(theta)], color="black", lw=1.2)
    ax.set_xlim(0, width_m)
    ax.set_aspect("equal")
    return patches


def snapshots(run_path: str | Path, snapshot_dir: str | Path, path_png: str | Path,
              width_m: float, trajectory_panel: bool = True) -> plt.Figure:
    """Paper Figs. 2, 6, 7: particles at the snapshot times, and the intruders' paths.

    ``width_m`` is the container's; a run in a cut cell draws its own width (``cell_width_m``).
    The paths end at the run's last sample (a run file holds nothing after its end)."""
    run = load_dataset(run_path)
    width_m = float(run.attrs.get("cell_width_m", width_m))
    dumps = sorted(Path(snapshot_dir).glob("t*.dump"))
    panels = len(dumps) + int(trajectory_panel)
    fig, axes = plt.subplots(1, panels, figsize=(3.3 * panels, 3.9))
    axes = np.atleast_1d(axes)
    top = 0.0
    for n, (ax, dump) in enumerate(zip(axes, dumps, strict=False)):
        t = float(dump.stem[1:-1])
        frame = read_dump(dump)
        k = int(np.argmin(np.abs(run.time.values - t)))
        now = run.isel(time=k)
        radii = run["radius_m"].values if "radius_m" in run else [None] * run.sizes["intruder"]
        centres = None if radii[0] is None else list(zip(
            now.x_m.values, now.z_m.values, radii, strict=True))
        draw_particles(ax, frame, now.theta_rad.values, width_m, centres)
        top = max(top, float(np.max(_vertical(frame) + frame["radius"])))
        cm_axes(ax, width_m, left=n == 0)
        ax.set_title(f"t = {t:.3f} s", fontsize=9)
    for ax in axes[: len(dumps)]:
        ax.set_ylim(0.0, top + 0.02)  # from the floor: deep intruders stay in view
    if trajectory_panel:
        ax = axes[-1]
        for k, label in enumerate(run.intruder.values):
            ax.plot(run.x_m.isel(intruder=k) * 100, run.z_m.isel(intruder=k) * 100, "-",
                    color=COLORS[k % len(COLORS)], label=str(label))
        ax.set_xlabel("x (cm, from the near wall)", fontsize=8)
        ax.set_ylabel("z (cm, from the floor)", fontsize=8)
        ax.set_aspect("equal", adjustable="datalim")
        ax.tick_params(labelsize=7)
        ax.legend(frameon=False, fontsize=7)
        end = float(run.time.values[-1]) if run.sizes["time"] else float("nan")
        ax.set_title(f"centre paths to the run's end, {end:.3f} s", fontsize=9)
    fig.suptitle(f"{run.attrs.get('scene', '')}, model {run.attrs.get('model', '')}: one run "
                 f"(seed {run.attrs.get('seed', '')}, 1 of the study's seeds), "
                 f"cell {width_m * 100:g} cm wide", fontsize=9)
    fig.tight_layout()
    save(fig, path_png)
    return fig


def bed_render(bed_data: str | Path, path_png: str | Path, width_m: float) -> plt.Figure:
    """Supplement Fig. S1: the prepared bed (from its LAMMPS data file), grains coloured by
    radius, and the radii's distribution beside it."""
    frame = read_data_file(bed_data)
    grains = frame["type"] == 1
    radii_mm = frame["radius"] * 1000
    fig, (ax, ax_h) = plt.subplots(1, 2, figsize=(8.5, 5), width_ratios=(3, 1.3))
    patches = draw_particles(ax, frame, [], width_m, grain_colors=radii_mm)
    patches.set_cmap("viridis")
    top = float(np.max(_vertical(frame) + frame["radius"]))
    ax.set_ylim(0, top * 1.05)
    cm_axes(ax, width_m)
    fig.colorbar(patches, ax=ax, label="grain radius (mm)", shrink=0.8)
    ax.set_title(f"relaxed bed: {int(grains.sum())} grains", fontsize=9)
    ax_h.hist(radii_mm[grains], bins=20, color="tab:green", edgecolor="white", lw=0.5)
    ax_h.set_xlabel("grain radius (mm)", fontsize=8)
    ax_h.set_ylabel("grains", fontsize=8)
    ax_h.tick_params(labelsize=7)
    ax_h.set_title(f"radii: {radii_mm[grains].min():.2f} to {radii_mm[grains].max():.2f} mm",
                   fontsize=9)
    fig.suptitle(f"prepared bed ({Path(bed_data).parent.name}, {Path(bed_data).name}), to scale; "
                 "colour and histogram: the grain radii", fontsize=9)
    fig.tight_layout()
    save(fig, path_png)
    return fig
