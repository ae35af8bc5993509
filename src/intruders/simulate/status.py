"""Classified run status: every run ends ``ok`` or with the name of what went wrong.

Statuses: ``ok``; ``unstable`` (NaN, kinetic energy beyond what gravity can supply, an intruder
leaving the container); ``lost_atoms`` (LAMMPS dropped particles that crossed the box);
``overlap`` (contacts deeper than a set fraction of the smaller radius); ``timeout``.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from scipy.spatial import cKDTree

STATUSES = ("ok", "unstable", "lost_atoms", "overlap", "timeout")


@dataclass
class RunState:
    status: str = "ok"
    detail: str = ""
    stop_reason: str = ""

    def fail(self, status: str, detail: str) -> None:
        if status not in STATUSES:
            raise ValueError(f"unknown status {status!r}")
        self.status, self.detail, self.stop_reason = status, detail, "failure"


def deepest_overlap_fraction(plane: np.ndarray, radii: np.ndarray, grain: np.ndarray,
                             intruder_centers: np.ndarray, intruder_radii: np.ndarray,
                             width_m: float, positions: np.ndarray | None = None) -> float:
    """Deepest grain overlap with a wall, the floor or an intruder, over the grain's radius.

    ``plane`` holds (x, vertical) per particle.  Grain-grain overlaps are not checked: grains are
    light and a grain-grain contact is never the stiffest one pressing a grain; the intruders and
    the walls are what squeeze grains.  A 2D intruder is one disk, so the distance to its centre
    is exact.  A 3D intruder is a clump of spheres whose surface dimples between its spheres;
    given ``positions`` (n, 3), grains near an intruder are measured against its spheres (every
    non-grain particle) instead, so a grain resting in a dimple is not mistaken for an overlap.
    """
    x, z, r = plane[grain, 0], plane[grain, 1], radii[grain]
    depth = np.maximum.reduce([r - x, x + r - width_m, r - z])
    near = np.zeros(len(r), dtype=bool)
    for (cx, cz), radius in zip(intruder_centers, intruder_radii, strict=True):
        projected = radius + r - np.hypot(x - cx, z - cz)
        if positions is None:
            depth = np.maximum(depth, projected)
        else:
            near |= projected > 0
    if positions is not None and near.any():
        atoms = ~grain
        closest = closest_surface_gap_m(positions[grain][near], positions[atoms], radii[atoms])
        depth[near] = np.maximum(depth[near], r[near] - closest)
    return float(np.max(depth / r)) if r.size else 0.0


def closest_surface_gap_m(points: np.ndarray, atom_xyz: np.ndarray,
                          atom_r: np.ndarray) -> np.ndarray:
    """Each point's distance (m) to the nearest surface of the spheres ``atom_xyz``, ``atom_r``
    (negative inside one).  Spheres of one size (every clump here: its lattice's spheres) have the
    nearest surface where the nearest centre is: a k-d tree finds it in O(log n) per point, where
    the distance matrix to every sphere made the release's check cost as much as a twelfth of a
    twins run, and more with more intruders; spheres of several sizes take the matrix."""
    if np.ptp(atom_r) == 0.0:
        distance, _ = cKDTree(atom_xyz).query(points)
        return distance - atom_r[0]
    closest = np.empty(len(points))
    for start in range(0, len(points), 64):  # chunks bound the distance matrix
        chunk = points[start:start + 64]
        gap = np.linalg.norm(chunk[:, None, :] - atom_xyz[None, :, :], axis=2) - atom_r
        closest[start:start + 64] = gap.min(axis=1)
    return closest


def classify_sample(*, positions: np.ndarray, natoms: int, start_atoms: int,
                    kinetic_energy_J: float, energy_cap_J: float,
                    intruder_positions: np.ndarray, width_m: float,
                    overlap_fraction: float = 0.0,
                    max_overlap_fraction: float = 1.0) -> tuple[str, str] | None:
    """Return (status, detail) if this sample shows a failure, else None."""
    if not np.all(np.isfinite(positions)) or not np.isfinite(kinetic_energy_J):
        return "unstable", "non-finite positions or kinetic energy"
    if natoms < start_atoms:
        return "lost_atoms", f"{start_atoms - natoms} particles lost"
    if kinetic_energy_J > energy_cap_J:
        return "unstable", (f"kinetic energy {kinetic_energy_J:.3g} J exceeds the "
                            f"{energy_cap_J:.3g} J gravity can supply")
    x = intruder_positions[:, 0]
    if np.any(x < 0) or np.any(x > width_m):
        return "unstable", "an intruder left the container"
    if overlap_fraction > max_overlap_fraction:
        return "overlap", (f"a grain overlaps by {overlap_fraction:.0%} of its radius "
                           f"(limit {max_overlap_fraction:.0%})")
    return None
