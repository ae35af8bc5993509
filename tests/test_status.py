"""Failure classification of a sample (pure function)."""

from __future__ import annotations

import numpy as np
import pytest

from intruders.simulate.status import classify_sample, deepest_overlap_fraction


def sample(**overrides):
    args = dict(positions=np.zeros((3, 3)), natoms=3, start_atoms=3, kinetic_energy_J=1.0,
                energy_cap_J=10.0, intruder_positions=np.array([[0.1, 0.0, 0.1]]), width_m=0.2)
    args.update(overrides)
    return classify_sample(**args)


def test_healthy_sample_passes():
    assert sample() is None


def test_nan_is_unstable():
    positions = np.zeros((3, 3))
    positions[1, 0] = np.nan
    assert sample(positions=positions)[0] == "unstable"


def test_lost_atoms():
    assert sample(natoms=2)[0] == "lost_atoms"


def test_energy_beyond_gravity_is_unstable():
    assert sample(kinetic_energy_J=11.0)[0] == "unstable"


def test_intruder_leaving_the_container_is_unstable():
    assert sample(intruder_positions=np.array([[0.25, 0.0, 0.1]]))[0] == "unstable"


def test_deep_overlap():
    assert sample(overlap_fraction=0.3, max_overlap_fraction=0.25)[0] == "overlap"


def test_deepest_overlap_against_floor_wall_and_intruder():
    plane = np.array([[0.05, 0.0005], [0.0002, 0.05], [0.1 + 0.02 + 0.0009, 0.1]])
    radii = np.array([0.001, 0.001, 0.001])
    grains = np.array([True, True, True])
    frac = deepest_overlap_fraction(plane, radii, grains, np.array([[0.1, 0.1]]),
                                    np.array([0.02]), 0.2)
    assert frac == pytest.approx(0.8)  # the grain 0.2 mm from the left wall overlaps it by 0.8 r


def test_the_nearest_clump_surface_is_the_distance_matrixs_for_one_sphere_size():
    """The k-d tree the overlap check takes for spheres of one size gives each point's nearest
    surface as the distance to every sphere does, and several sizes still take the matrix."""
    from intruders.simulate.status import closest_surface_gap_m

    rng = np.random.default_rng(7)
    atoms, points = rng.uniform(0, 0.1, (4000, 3)), rng.uniform(0, 0.1, (300, 3))
    dense = np.linalg.norm(points[:, None, :] - atoms[None, :, :], axis=2)
    one_size = np.full(len(atoms), 0.0015)
    assert np.allclose(closest_surface_gap_m(points, atoms, one_size),
                       dense.min(axis=1) - 0.0015, rtol=0, atol=1e-15)
    sizes = rng.uniform(0.001, 0.002, len(atoms))
    assert np.array_equal(closest_surface_gap_m(points, atoms, sizes),
                          (dense - sizes).min(axis=1))
