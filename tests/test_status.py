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
