"""The free surface an intruder starts on is made of grains that rest on something: a grain left
hanging in the air (thrown up by the relaxation's jolt, its velocity zeroed at rest) is no part of
it, wherever it hangs."""

from __future__ import annotations

import numpy as np
import pytest

from intruders.kernel.lammps_input import GRAIN_TYPE
from intruders.kernel.simulation import Particles
from intruders.models import Bed, Contact, Container, Model
from intruders.simulate.bed_state import bed_statistics, surface_grains, surface_height_m

RADIUS_M = 0.002


def model() -> Model:
    return Model(name="surface", dimension=3, time_step_s=1e-6,
                 container=Container(width_m=0.04, height_m=0.9, thickness_m=0.004),
                 bed=Bed(fill_height_m=0.02, radius_min_m=RADIUS_M, radius_max_m=RADIUS_M),
                 contact=Contact(youngs_modulus_Pa=5e7))


def bed(extra: list[tuple[float, float]]) -> Particles:
    """Columns of touching grains 4 layers high across the 4 cm cell, and grains at (x, z)."""
    centres = [(x, RADIUS_M + 2 * RADIUS_M * k)
               for x in np.arange(RADIUS_M, 0.04, 2 * RADIUS_M) for k in range(4)]
    centres += extra
    n = len(centres)
    positions = np.array([(x, RADIUS_M, z) for x, z in centres])
    return Particles(ids=np.arange(1, n + 1), types=np.full(n, GRAIN_TYPE), positions=positions,
                     velocities=np.zeros((n, 3)), omegas=np.zeros((n, 3)),
                     radii=np.full(n, RADIUS_M), masses=np.ones(n))


TOP_M = 8 * RADIUS_M  # the columns' top: 4 grains of diameter 4 mm


def test_a_level_bed_has_its_top_for_surface():
    particles = bed([])
    assert surface_height_m(particles, model()) == pytest.approx(TOP_M)
    assert surface_grains(particles, model())[1] == 0


def test_a_grain_hanging_above_the_bed_is_no_part_of_its_surface():
    hanging = bed([(0.015, 0.2)])
    assert surface_height_m(hanging, model(), (0.0, 0.02)) == pytest.approx(TOP_M)
    counted, airborne = surface_grains(hanging, model())
    assert airborne == 1 and not counted[-1]
    stats = bed_statistics(hanging, model())
    assert stats["airborne_grains"] == 1 and stats["surface_height_max_m"] == pytest.approx(TOP_M)


def test_a_grain_resting_on_the_bed_is_its_surface_there():
    resting = bed([(0.014, 9 * RADIUS_M)])  # on top of the column at x = 1.4 cm
    counted, airborne = surface_grains(resting, model())
    assert airborne == 0 and counted[-1]
    assert surface_height_m(resting, model(), (0.01, 0.02)) == pytest.approx(10 * RADIUS_M)
