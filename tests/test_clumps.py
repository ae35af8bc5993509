"""3D intruder clumps: where the spheres go, and how grain overlaps with them are measured."""

from __future__ import annotations

import numpy as np
import pytest

from intruders.kernel.clumps import cylinder_clump
from intruders.simulate.status import deepest_overlap_fraction

R, L = 0.0375, 0.052


@pytest.mark.parametrize("spacing", [0.001, 0.003, 0.005])
def test_clump_surface_is_the_cylinder_and_neighbours_touch(spacing):
    points = cylinder_clump(R, L, spacing)
    rho = np.hypot(points[:, 0], points[:, 2])
    assert rho.max() + spacing / 2 == pytest.approx(R)
    assert np.abs(points[:, 1]).max() + spacing / 2 == pytest.approx(L / 2)
    rim = points[np.isclose(rho, R - spacing / 2) & np.isclose(points[:, 1], points[0, 1])]
    step = np.linalg.norm(np.diff(rim[np.argsort(np.arctan2(rim[:, 2], rim[:, 0]))], axis=0),
                          axis=1)
    assert step.max() == pytest.approx(spacing, rel=0.05)


def test_filled_clump_adds_the_interior_only():
    shell, filled = cylinder_clump(R, L, 0.005), cylinder_clump(R, L, 0.005, filled=True)
    assert len(filled) > 2 * len(shell)
    assert np.hypot(filled[:, 0], filled[:, 2]).min() < 0.005


def test_bad_spacing_is_refused():
    with pytest.raises(ValueError, match="lattice spacing"):
        cylinder_clump(R, L, 0.05)


def test_grain_in_a_dimple_is_not_an_overlap_but_a_pressed_grain_is():
    spacing, r = 0.005, 0.003
    atoms = cylinder_clump(R, L, spacing) + np.array([0.1, 0.0265, 0.1])
    # a grain nestled between four rim spheres: inside the cylinder's radius, touching nothing
    rim = atoms[np.isclose(np.hypot(atoms[:, 0] - 0.1, atoms[:, 2] - 0.1), R - spacing / 2)]
    a, b = rim[0], rim[np.argsort(np.linalg.norm(rim - rim[0], axis=1))[3]]
    mid = 0.5 * (a + b)
    outward = np.array([mid[0] - 0.1, 0.0, mid[2] - 0.1])
    outward /= np.linalg.norm(outward)
    gap = np.linalg.norm(atoms - mid, axis=1).min()
    grain = mid + outward * np.sqrt(max((spacing / 2 + r) ** 2 - gap ** 2, 0.0))
    positions = np.vstack([grain, atoms])
    radii = np.concatenate([[r], np.full(len(atoms), spacing / 2)])
    is_grain = np.zeros(len(radii), dtype=bool)
    is_grain[0] = True
    plane = positions[:, [0, 2]]
    centre = np.array([[0.1, 0.1]])
    projected = deepest_overlap_fraction(plane, radii, is_grain, centre, [R], 1.0)
    exact = deepest_overlap_fraction(plane, radii, is_grain, centre, [R], 1.0,
                                     positions=positions)
    assert projected > 0.05 and exact < 0.02
    pressed = positions.copy()
    pressed[0] -= outward * 0.3 * r
    assert deepest_overlap_fraction(pressed[:, [0, 2]], radii, is_grain, centre, [R], 1.0,
                                    positions=pressed) > 0.25


def test_the_widest_shell_spacing_is_where_the_smallest_grain_fits_a_square_hole():
    from intruders.kernel.clumps import largest_shell_spacing_m

    r_min = 0.002
    spacing = largest_shell_spacing_m(r_min)
    # four touching spheres on a square of side `spacing`: a grain centred in the hole, in their
    # plane, touches all four exactly at the bound; any wider and it passes
    corners = np.array([[0, 0], [spacing, 0], [0, spacing], [spacing, spacing]])
    gap = np.linalg.norm(corners - spacing / 2, axis=1) - spacing / 2
    assert gap == pytest.approx(np.full(4, r_min))
    assert 2 * r_min < spacing < 5 * r_min


@pytest.mark.parametrize("spacing", [0.003, 0.005, 0.006])
def test_markers_are_mirror_images_on_the_rim_nearest_the_mid_plane(spacing):
    """The pair whose midpoint reads a clump's rotation: on the rim, across the mid-plane."""
    from dataclasses import replace

    from intruders.config import read_study_config, resolve_config
    from intruders.kernel.lammps_input import intruder_atom_offsets, marker_atom_ids

    study = resolve_config(read_study_config("config.yaml"), check_engine=False)
    model = study.models["slab_coarse_wide"]
    model = replace(model, shell=replace(model.shell, lattice_spacing_m=spacing))
    offsets, _ = intruder_atom_offsets(model, R, L)
    first = 1000
    (a, b), (c, d) = marker_atom_ids(model, first, [R, R], [L, L])
    pa, pb = offsets[a - first], offsets[b - first]
    rim = np.hypot(offsets[:, 0], offsets[:, 2]).max()
    assert np.hypot(pa[0], pa[2]) == pytest.approx(rim)
    assert pa[[0, 2]] == pytest.approx(pb[[0, 2]])
    assert pa[1] == pytest.approx(-pb[1], abs=1e-12)
    on_rim = np.isclose(np.hypot(offsets[:, 0], offsets[:, 2]), rim)
    assert abs(pa[1]) == pytest.approx(np.abs(offsets[on_rim, 1]).min())
    assert (c - a, d - b) == (len(offsets), len(offsets))  # the second clump's, in id order
    assert marker_atom_ids(study.models["2d_stiff_deep"], first, [R], [L]) == []


def test_marker_theta_unwraps_through_half_turns_clockwise_positive():
    from intruders.simulate.placement import Placement
    from intruders.simulate.release import ReleaseState

    state = ReleaseState(Placement(0.3, [(0.0, 0.0)], [R], 0, 1), 10, 1.0, [])
    # a marker turning from +x towards -z (x right, z up): clockwise as seen with the wall left
    angles = -np.linspace(0.0, 3 * np.pi, 31)
    wrapped = np.arctan2(np.sin(angles), np.cos(angles))
    theta = [state.marker_theta(1.0, np.array([a]))[0] for a in wrapped]
    assert theta == pytest.approx(-angles)
    # saved and read back (a restart), the unwrapping goes on from the last sample
    again = ReleaseState.from_json(state.to_json())
    later = -3.1 * np.pi
    assert again.marker_theta(1.0, np.array([np.arctan2(np.sin(later), np.cos(later))]))[0] == \
        pytest.approx(3.1 * np.pi)
