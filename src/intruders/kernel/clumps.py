"""3D intruders as clumps of spheres: where the spheres of a cylinder go (body frame, SI).

A 3D intruder is a rigid body (``fix rigid``) made of equal spheres of diameter ``spacing``
whose centres lie half a spacing inside the cylinder, so the clump's outer surface is the
cylinder's.  The shell is the lateral surface and the two end faces; ``filled`` adds the interior.
Axes of the returned offsets are LAMMPS's: x across the cell, y along the cylinder axis (the cell's
depth), z up.  The body's mass and inertia are those of the solid cylinder, given to LAMMPS
explicitly; the spheres only carry the contacts.
"""

from __future__ import annotations

import math

import numpy as np


def largest_shell_spacing_m(grain_radius_min_m: float) -> float:
    """The widest clump spacing whose holes the smallest grain cannot pass (m).

    Neighbouring clump spheres touch on a lattice of side ``spacing`` (rings and layers about a
    spacing apart); the widest hole is the middle of a square of four.  A grain of radius R
    passes it when R + spacing / 2 < spacing / sqrt(2), i.e. when its diameter is below
    (sqrt 2 - 1) x spacing.  So the shell holds every grain while spacing < 2 R_min / (sqrt 2 -
    1), about 4.8 R_min.  Below that a coarser shell is a rougher surface, not a leaky one: how
    much roughness matters is measured (``slab_coarse_shell6``), not assumed.
    """
    return 2 * grain_radius_min_m / (math.sqrt(2) - 1)


def _ring(rho: float, spacing: float) -> np.ndarray:
    """Points evenly on a circle of radius ``rho`` about the axis, about ``spacing`` apart."""
    if rho < spacing / 2:
        return np.zeros((1, 2))
    count = max(3, round(2 * math.pi * rho / spacing))
    angles = 2 * math.pi * np.arange(count) / count
    return np.column_stack([rho * np.cos(angles), rho * np.sin(angles)])


def cylinder_clump(radius_m: float, length_m: float, spacing_m: float,
                   filled: bool = False) -> np.ndarray:
    """Sphere centres (n, 3) of a cylinder clump, relative to its centre (x, axial y, z)."""
    if not 0 < spacing_m < min(radius_m, length_m):
        raise ValueError(f"lattice spacing {spacing_m} m must be positive and below the "
                         f"cylinder's radius {radius_m} m and length {length_m} m")
    half = length_m / 2 - spacing_m / 2
    layers = np.linspace(-half, half, max(2, round(2 * half / spacing_m) + 1))
    outer = radius_m - spacing_m / 2
    rhos = outer - spacing_m * np.arange(int(outer // spacing_m) + 1)
    face = np.vstack([_ring(rho, spacing_m) for rho in rhos])  # a whole end face
    rim = _ring(outer, spacing_m)
    points = []
    for k, y in enumerate(layers):
        section = face if filled or k in (0, len(layers) - 1) else rim
        points.append(np.column_stack([section[:, 0], np.full(len(section), y), section[:, 1]]))
    return np.vstack(points)
