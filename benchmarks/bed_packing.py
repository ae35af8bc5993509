"""Packing of a 3D bed by distance to the front and back plates (on demand, not a test).

Why: a slab's packing fraction mixes the bulk with the looser layers that the flat plates order
next to them, and those layers are thicker where grains are larger.  This voxelises a relaxed bed
(LAMMPS data file, ``atom_style sphere``) at a given resolution and reports the packing in bands
of distance to the nearer plate, beside the whole-window value ``bed_state.json`` records
(window: 2 cm above the floor to ``--below-top`` under the mean top of the highest grains, away
from the side walls by ``--wall-margin``).

Usage: python benchmarks/bed_packing.py results/slab_coarse/beds/seed*/relaxed.data
       [--width 0.25] [--thickness 0.053] [--voxel 0.0005]
"""

from __future__ import annotations

import argparse
from pathlib import Path

import numpy as np

BANDS_M = ((0.0, 0.005), (0.005, 0.010), (0.010, 0.0265))


def read_spheres(path: Path) -> np.ndarray:
    """(x, y, z, r) in m of every atom of a ``write_data`` file of ``atom_style sphere``."""
    text = path.read_text().split("Atoms # sphere", 1)[1]
    rows = []
    for line in text.strip().splitlines():
        parts = line.split()
        if len(parts) < 7:
            break
        rows.append((float(parts[4]), float(parts[5]), float(parts[6]), float(parts[2]) / 2))
    return np.array(rows)


def solid_voxels(spheres: np.ndarray, width: float, thickness: float, top: float,
                 voxel: float) -> np.ndarray:
    """Boolean grid (x, y, z) over the cell up to ``top``: True where a voxel centre is inside."""
    shape = (int(width / voxel), int(thickness / voxel), int(top / voxel))
    grid = np.zeros(shape, dtype=bool)
    axes = [(np.arange(n) + 0.5) * voxel for n in shape]
    for x, y, z, r in spheres:
        lo = [max(0, int((c - r) / voxel)) for c in (x, y, z)]
        hi = [min(n, int((c + r) / voxel) + 1) for c, n in zip((x, y, z), shape, strict=True)]
        if any(h <= low for low, h in zip(lo, hi, strict=True)):
            continue
        gx, gy, gz = (axes[k][lo[k]:hi[k]] for k in range(3))
        inside = ((gx[:, None, None] - x) ** 2 + (gy[None, :, None] - y) ** 2
                  + (gz[None, None, :] - z) ** 2) < r * r
        grid[lo[0]:hi[0], lo[1]:hi[1], lo[2]:hi[2]] |= inside
    return grid


def profile(path: Path, width: float, thickness: float, voxel: float, wall_margin: float,
            below_top: float) -> dict[str, float]:
    spheres = read_spheres(path)
    top = float(np.sort(spheres[:, 2] + spheres[:, 3])[-50:].mean())
    grid = solid_voxels(spheres, width, thickness, top, voxel)
    x, y, z = ((np.arange(n) + 0.5) * voxel for n in grid.shape)
    keep_x = (x > wall_margin) & (x < width - wall_margin)
    keep_z = (z > 0.02) & (z < top - below_top)
    plate = np.minimum(y, thickness - y)
    window = grid[keep_x][:, :, keep_z]
    out = {"top_m": top, "whole_window": float(window.mean())}
    for low, high in BANDS_M:
        band = (plate >= low) & (plate < high)
        out[f"plate_{low * 1e3:g}-{high * 1e3:g}mm"] = float(window[:, band, :].mean())
    return out


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("beds", nargs="+", type=Path)
    parser.add_argument("--width", type=float, default=0.25)
    parser.add_argument("--thickness", type=float, default=0.053)
    parser.add_argument("--voxel", type=float, default=0.0005)
    parser.add_argument("--wall-margin", type=float, default=0.02)
    parser.add_argument("--below-top", type=float, default=0.02)
    args = parser.parse_args()
    for bed in args.beds:
        values = profile(bed, args.width, args.thickness, args.voxel, args.wall_margin,
                         args.below_top)
        print(bed, " ".join(f"{k} {v:.4f}" for k, v in values.items()))


if __name__ == "__main__":
    main()
