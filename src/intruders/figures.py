"""Figures drawn from aggregated datasets (matplotlib, no screen needed)."""

from __future__ import annotations

from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
import xarray as xr  # noqa: E402


def _band(ax: plt.Axes, t: np.ndarray, mean: np.ndarray, std: np.ndarray, label: str,
          color: str, style: str = "-") -> None:
    ax.plot(t, mean * 100, style, color=color, label=label)
    if np.isfinite(std).any():
        ax.fill_between(t, (mean - std) * 100, (mean + std) * 100, color=color, alpha=0.2, lw=0)




def twins_dx_figure(ds: xr.Dataset, path_png: str | Path, twins_scene: str = "twins",
                    radius_m: float = 0.0375) -> None:
    """Paper Fig. 4: twins' dx(t) (a) and CMTwin against Single at x0 = 0 and 4 cm (b)."""
    t = ds.time.values
    fig, (ax_a, ax_b) = plt.subplots(1, 2, figsize=(10, 4), sharey=True)
    tw = ds.sel(scene=twins_scene)
    colors = ["black", "tab:red"]
    for k, label in enumerate(tw.intruder_label.values[:2]):
        _band(ax_a, t, tw.dx_m_mean.isel(intruder=k).values, tw.dx_m_std.isel(intruder=k).values,
              str(label), colors[k])
    _band(ax_b, t, tw.cm_dx_m_mean.values, tw.cm_dx_m_std.values, "CMTwin", "tab:gray")
    for x0_cm, color in ((0.0, "black"), (4.0, "tab:brown")):
        scene = next((s for s in ds.scene.values
                      if int(np.isfinite(ds.mass_kg.sel(scene=s).isel(seed=0)).sum()) == 1
                      and abs(float(ds.x0_m.sel(scene=s).isel(seed=0, intruder=0)) - radius_m
                              - x0_cm / 100) < 1e-9), None)
        if scene is None:
            continue
        sub = ds.sel(scene=scene)
        _band(ax_b, t, sub.dx_m_mean.isel(intruder=0).values,
              sub.dx_m_std.isel(intruder=0).values, f"Single x0={x0_cm:g} cm", color)
    seeds = ds.sizes["seed"]
    for ax, tag in ((ax_a, "(a)"), (ax_b, "(b)")):
        ax.set_xlabel("t (s)")
        ax.axhline(0, color="0.8", lw=0.8)
        ax.legend(frameon=False)
        ax.set_title(f"{tag} model {ds.attrs['model']}, mean ± std over {seeds} seeds",
                     fontsize=9)
    ax_a.set_ylabel("Δx (cm)")
    fig.tight_layout()
    path_png = Path(path_png)
    path_png.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(path_png, dpi=150)
    fig.savefig(path_png.with_suffix(".pdf"))
    plt.close(fig)
