"""The paper's figures, drawn from aggregated datasets and particle snapshots (PNG and PDF).

Naming follows the paper: NearTwin and FarTwin (the twins), CMTwin (their common centre of mass),
RTwin (the rigid twin), Single (one intruder at a given x0).  Curves are ensemble means over seeds
with a band of one seed-to-seed standard deviation.
"""

from __future__ import annotations

from collections.abc import Sequence
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
import xarray as xr  # noqa: E402
from matplotlib.collections import PatchCollection  # noqa: E402
from matplotlib.patches import Circle  # noqa: E402

from intruders.files import load_dataset, save_figure  # noqa: E402

COLORS = ["black", "tab:red", "tab:blue", "tab:green", "tab:purple", "tab:orange"]
QUANTITY = {"dx": ("dx_m", 100.0, "Δx (cm)"), "dz": ("dz_m", 100.0, "Δz (cm)"),
            "dtheta": ("dtheta_rad", 1.0, "Δθ (rad, clockwise +)")}


def save(fig: plt.Figure, path_png: str | Path) -> None:
    """Write the figure as PNG and as PDF beside it, each via a temporary name."""
    save_figure(fig, path_png, dpi=150)
    plt.close(fig)


def _band(ax: plt.Axes, t: np.ndarray, mean: np.ndarray, std: np.ndarray, label: str,
          color: str, scale: float) -> None:
    ax.plot(t, mean * scale, "-", color=color, label=label)
    if np.isfinite(std).any():
        ax.fill_between(t, (mean - std) * scale, (mean + std) * scale, color=color, alpha=0.2,
                        lw=0)


def _labels(ds: xr.Dataset, scene: str) -> list[str]:
    return [str(v) for v in ds.intruder_label.sel(scene=scene).values if str(v)]


def _has(ds: xr.Dataset, scene: str) -> bool:
    return scene in ds.scene.values


def _finish(fig: plt.Figure, axes: Sequence[plt.Axes], ds: xr.Dataset, ylabel: str) -> None:
    for ax, tag in zip(axes, "abcdef", strict=False):
        ax.set_xlabel("t (s)")
        ax.axhline(0, color="0.85", lw=0.8)
        ax.legend(frameon=False, fontsize=8)
        ax.set_title(f"({tag})", loc="left", fontsize=9)
    axes[0].set_ylabel(ylabel)
    fig.suptitle(f"model {ds.attrs.get('model', '')}: mean ± std over {ds.sizes['seed']} seeds",
                 fontsize=9)
    fig.tight_layout()


def twins_time_series(ds: xr.Dataset, quantity: str, path_png: str | Path,
                      twins: str = "twins", singles: Sequence[str] = ("single_x0_0cm",
                                                                      "single_x0_4cm")) -> None:
    """Paper Figs. 4, 5, 8: (a) each twin; (b) CMTwin (or the twins' mean angle) and Singles."""
    name, scale, ylabel = QUANTITY[quantity]
    t = ds.time.values
    fig, (ax_a, ax_b) = plt.subplots(1, 2, figsize=(10, 4), sharey=True)
    tw = ds.sel(scene=twins)
    for k, label in enumerate(_labels(ds, twins)):
        _band(ax_a, t, tw[f"{name}_mean"].isel(intruder=k).values,
              tw[f"{name}_std"].isel(intruder=k).values, label, COLORS[k], scale)
    cm_label = "CMTwin" if quantity != "dtheta" else "twins' mean"
    _band(ax_b, t, tw[f"cm_{name}_mean"].values, tw[f"cm_{name}_std"].values, cm_label,
          "tab:gray", scale)
    for single, color in zip(singles, ("black", "tab:brown"), strict=False):
        if _has(ds, single):
            sub = ds.sel(scene=single)
            gap_cm = single.split("_x0_")[-1]
            _band(ax_b, t, sub[f"{name}_mean"].isel(intruder=0).values,
                  sub[f"{name}_std"].isel(intruder=0).values, f"Single x0={gap_cm}", color, scale)
    _finish(fig, (ax_a, ax_b), ds, ylabel)
    save(fig, path_png)


def trajectories(ds: xr.Dataset, path_png: str | Path, twins: str = "twins",
                 single: str = "single_x0_4cm", rigid: str = "rigid_twin") -> None:
    """Paper Fig. 3: (a) the twins' mean paths; (b) CMTwin (and RTwin) against Single x0=4 cm."""
    fig, (ax_a, ax_b) = plt.subplots(1, 2, figsize=(10, 4.5), sharey=True)
    tw = ds.sel(scene=twins)
    for k, label in enumerate(_labels(ds, twins)):
        x = tw.x_m.isel(intruder=k).mean("seed") * 100
        z = tw.dz_m_mean.isel(intruder=k) * 100
        ax_a.plot(x, z, ".", ms=2, color=COLORS[k], label=label)
    ax_b.plot(tw.cm_x_m.mean("seed") * 100, tw.cm_dz_m_mean * 100, ".", ms=2, color="tab:gray",
              label="CMTwin")
    if _has(ds, rigid):
        rt = ds.sel(scene=rigid)
        ax_b.plot(rt.cm_x_m.mean("seed") * 100, rt.cm_dz_m_mean * 100, ".", ms=2,
                  color="tab:blue", label="RTwin")
    if _has(ds, single):
        sg = ds.sel(scene=single)
        ax_b.plot(sg.x_m.isel(intruder=0).mean("seed") * 100, sg.dz_m_mean.isel(intruder=0) * 100,
                  ".", ms=2, color="black", label="Single x0=4cm")
    for ax, tag in ((ax_a, "(a)"), (ax_b, "(b)")):
        ax.set_xlabel("x (cm, from the wall)")
        ax.set_xlim(left=0)
        ax.legend(frameon=False, fontsize=8)
        ax.set_title(tag, loc="left", fontsize=9)
    ax_a.set_ylabel("Δz (cm)")
    fig.tight_layout()
    save(fig, path_png)


def read_dump(path: str | Path) -> dict[str, np.ndarray]:
    """Columns of a one-frame LAMMPS text dump (as written by ``write_dump ... custom``)."""
    lines = Path(path).read_text().splitlines()
    start = next(i for i, line in enumerate(lines) if line.startswith("ITEM: ATOMS"))
    names = lines[start].split()[2:]
    rows = np.array([line.split() for line in lines[start + 1:]], dtype=float)
    return {name: rows[:, k] for k, name in enumerate(names)}


def draw_particles(ax: plt.Axes, frame: dict[str, np.ndarray], thetas: Sequence[float],
                   width_m: float,
                   intruders: Sequence[tuple[float, float, float]] | None = None) -> None:
    """Grains and intruders to scale; a radius line marks each intruder's rotation.

    ``intruders`` are (x, vertical, radius) of each intruder; without them every non-grain
    particle is taken for an intruder (a 2D disk).  A 3D intruder is a clump: its spheres are
    drawn in projection, its outline and rotation marker from ``intruders``.
    """
    vertical = frame["z"] if np.ptp(frame["z"]) > 1e-9 else frame["y"]
    grains = frame["type"] == 1
    ax.add_collection(PatchCollection(
        [Circle((x, z), r) for x, z, r in zip(frame["x"][grains], vertical[grains],
                                               frame["radius"][grains], strict=True)],
        facecolor="0.75", edgecolor="0.55", lw=0.1))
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
    ax.set_xticks([])
    ax.set_yticks([])


def snapshots(run_path: str | Path, snapshot_dir: str | Path, path_png: str | Path,
              width_m: float, trajectory_panel: bool = True) -> None:
    """Paper Figs. 2, 6, 7: particles at the snapshot times, and the intruders' paths.

    ``width_m`` is the container's; a run in a cut cell draws its own width (``cell_width_m``)."""
    run = load_dataset(run_path)
    width_m = float(run.attrs.get("cell_width_m", width_m))
    dumps = sorted(Path(snapshot_dir).glob("t*.dump"))
    panels = len(dumps) + int(trajectory_panel)
    fig, axes = plt.subplots(1, panels, figsize=(3.2 * panels, 3.6))
    axes = np.atleast_1d(axes)
    top = 0.0
    for ax, dump in zip(axes, dumps, strict=False):
        t = float(dump.stem[1:-1])
        frame = read_dump(dump)
        k = int(np.argmin(np.abs(run.time.values - t)))
        now = run.isel(time=k)
        radii = run["radius_m"].values if "radius_m" in run else [None] * run.sizes["intruder"]
        centres = None if radii[0] is None else list(zip(
            now.x_m.values, now.z_m.values, radii, strict=True))
        draw_particles(ax, frame, now.theta_rad.values, width_m, centres)
        vertical = frame["z"] if np.ptp(frame["z"]) > 1e-9 else frame["y"]
        top = max(top, float(np.max(vertical + frame["radius"])))
        ax.set_title(f"t = {t:.3f} s", fontsize=9)
    for ax in axes[: len(dumps)]:
        ax.set_ylim(0.0, top + 0.02)  # from the floor: deep intruders stay in view
    if trajectory_panel:
        ax = axes[-1]
        for k, label in enumerate(run.intruder.values):
            ax.plot(run.x_m.isel(intruder=k) * 100, run.z_m.isel(intruder=k) * 100, "-",
                    color=COLORS[k % len(COLORS)], label=str(label))
        ax.set_xlabel("x (cm)")
        ax.set_ylabel("z (cm)")
        ax.set_xlim(left=0)
        ax.legend(frameon=False, fontsize=7)
        ax.set_title(f"centre paths (seed {run.attrs.get('seed', '')})", fontsize=9)
    fig.suptitle(f"{run.attrs.get('scene', '')}, model {run.attrs.get('model', '')}", fontsize=9)
    fig.tight_layout()
    save(fig, path_png)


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


def bed_render(bed_data: str | Path, path_png: str | Path, width_m: float) -> None:
    """Supplement Fig. S1: the prepared bed (from its LAMMPS data file)."""
    fig, ax = plt.subplots(figsize=(5, 5))
    draw_particles(ax, read_data_file(bed_data), [], width_m)
    ax.set_ylim(bottom=0)
    ax.autoscale_view()
    ax.set_title("relaxed bed", fontsize=9)
    fig.tight_layout()
    save(fig, path_png)


def x0_sweep(ds: xr.Dataset, path_png: str | Path, prefix: str = "single_x0_") -> None:
    """Claim 1: the final repulsion of a single intruder against its release distance x0."""
    scenes = [str(s) for s in ds.scene.values if str(s).startswith(prefix)]
    x0 = np.array([float(s.removeprefix(prefix).removesuffix("cm")) for s in scenes])
    order = np.argsort(x0)
    fig, (ax_x, ax_z) = plt.subplots(1, 2, figsize=(9, 3.8))
    for ax, var, label in ((ax_x, "dx_m", "final Δx (cm)"), (ax_z, "dz_m", "final Δz (cm)")):
        final = np.array([ds.sel(scene=s)[var].isel(intruder=0, time=-1).values for s in scenes])
        mean, std = np.nanmean(final, axis=1) * 100, np.nanstd(final, axis=1, ddof=1) * 100
        ax.errorbar(x0[order], mean[order], yerr=std[order], fmt="o-", color="black", capsize=3)
        ax.set_xlabel("x0 (cm)")
        ax.set_ylabel(label)
        ax.axhline(0, color="0.85", lw=0.8)
    fig.suptitle(f"single intruder x0 sweep, model {ds.attrs.get('model', '')}", fontsize=9)
    fig.tight_layout()
    save(fig, path_png)


STATUS_STYLE = {"ok": ("o", "tab:green"), "unstable": ("X", "tab:red"),
                "lost_atoms": ("v", "tab:red"), "overlap": ("s", "tab:orange"),
                "timeout": ("d", "tab:gray")}


def stability_map(ds: xr.Dataset, bounds: dict[str, np.ndarray], paper_k: float,
                  path_png: str | Path) -> None:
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
            marker, color = STATUS_STYLE.get(worst, ("*", "black"))
            label = worst if worst not in seen else None
            seen.add(worst)
            ax_a.scatter(e, float(point.time_step_s), marker=marker, color=color, s=60,
                         label=label, zorder=3)
            ax_b.scatter(e, k, marker=marker, color=color, s=60, zorder=3)
    ax_a.plot(bounds["E"], bounds["soft_dt"], "--", color="tab:green", label="soft bound t_c/20")
    ax_a.plot(bounds["E"], bounds["hard_dt"], "-", color="tab:red", label="hard bound t_c/5")
    ax_a.plot(bounds["E"], bounds["rayleigh"], ":", color="tab:purple", label="Rayleigh time")
    ax_b.axhline(20, ls="--", color="tab:green")
    ax_b.axhline(5, ls="-", color="tab:red")
    ax_b.scatter(ds.attrs["paper_youngs_modulus_Pa"], paper_k, marker="*", s=250,
                 color="gold", edgecolor="black", zorder=4, label="paper (3D, E=5 GPa, 5.6e-7 s)")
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


def speed_accuracy_chart(table: xr.Dataset, front: Sequence[int], path_png: str | Path) -> None:
    """Error against cost (log axes), one marker per model, Pareto front, noise floor shaded."""
    fig, ax = plt.subplots(figsize=(7, 5))
    cost = table.cpu_s_per_run.values
    error = table.error.values
    floors = table.noise_floor.sel(quantity=["dx", "dz"]).values
    floor = float(np.nanmax(floors)) if np.isfinite(floors).any() else float("nan")
    positive = error[np.isfinite(error) & (error > 0)]
    low = np.nanmin([floor, positive.min() if positive.size else 1e-3]) / 3
    if np.isfinite(floor):
        ax.axhspan(low, floor, color="0.85", label="noise floor (reference seed scatter)")
    failed_y = 2 * np.nanmax(positive) if positive.size else 1.0
    for i, name in enumerate(table.model.values):
        is_ref = str(name) == table.attrs.get("reference")
        if not np.isfinite(cost[i]):
            continue
        if not np.isfinite(error[i]):  # every run of the model failed: no error to measure
            ax.scatter(cost[i], failed_y, s=70, marker="X", color="tab:red", zorder=3)
            ax.annotate(f"{name} (runs failed)", (cost[i], failed_y), textcoords="offset points",
                        xytext=(6, 4), fontsize=8, color="tab:red")
            continue
        y = error[i] if error[i] > 0 else low * 1.5
        ok = float(table.ok_fraction.values[i]) if "ok_fraction" in table else 1.0
        note = " (reference)" if is_ref else ("" if ok >= 1 else f" ({ok:.0%} of runs ok)")
        ax.scatter(cost[i], y, s=90 if is_ref else 60, marker="*" if is_ref else "o",
                   color="gold" if is_ref else ("tab:blue" if ok >= 1 else "white"),
                   edgecolor="black" if ok >= 1 else "tab:red", zorder=3)
        ax.annotate(f"{name}{note}", (cost[i], y), textcoords="offset points", xytext=(6, 4),
                    fontsize=8, color="black" if ok >= 1 else "tab:red")
    ax.plot(cost[list(front)], [error[i] if error[i] > 0 else low * 1.5 for i in front], "-",
            color="tab:red", lw=1, label="Pareto front", zorder=2)
    ax.set(xscale="log", yscale="log", xlabel="CPU seconds per release run",
           ylabel="worst nRMSE of mean Δx, Δz against the reference")
    ax.legend(frameon=False, fontsize=8, loc="lower left")
    ax.set_title(f"speed against accuracy (reference {table.attrs.get('reference', '')})",
                 fontsize=10)
    fig.tight_layout()
    save(fig, path_png)


def reference_comparison(model_ds: xr.Dataset, reference_ds: xr.Dataset, table: xr.Dataset,
                         model: str, path_png: str | Path) -> None:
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
                              f"{name} ({table.attrs.get('reference', 'reference')})",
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
