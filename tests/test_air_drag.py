"""Still air's drag on the grains (``release.air_drag_Pa_s``): a grain falling through it in real
LAMMPS follows v(t) = -g tau (1 - exp(-t / tau)) with tau = m / (c d), an intruder's atom falls
freely, no drag writes no command, and the knob moves no existing identity."""

from __future__ import annotations

import math
from dataclasses import replace

import pytest
from conftest import config_error

from intruders.config import resolve_config
from intruders.kernel import lammps_input as li
from intruders.kernel.simulation import Simulation
from intruders.models import GRAVITY_M_S2, model_identity

ERGUN_PA_S = 5.3e-3


@pytest.fixture()
def models(default_config):
    return resolve_config(default_config, check_engine=False).models


def test_a_grain_falls_at_the_drag_law_and_an_intruder_atom_freely(models):
    base = models["slab_coarse_wide_E5M_s8"]
    model = replace(base, release=replace(base.release, air_drag_Pa_s=ERGUN_PA_S))
    diameter_m, z0 = 8e-3, 0.3
    mid_y = model.container.thickness_m / 2
    steps = 6000
    with Simulation(None) as sim:
        sim.commands(li.box_commands(model) + li.interaction_commands(model)
                     + li.grain_commands(model, 1, [0.1], [z0], [diameter_m / 2]))
        # an intruder's atom (type 2) far from the grain: the drag must leave it alone
        sim.commands([f"create_atoms {li.INTRUDER_TYPE} single 0.3 {mid_y:.9g} {z0} units box",
                      f"set atom 2 diameter {diameter_m} density {model.bed.density_kg_m3}"])
        sim.commands(li.air_drag_commands(model))
        sim.run(steps)
        particles = sim.particles()
    t = steps * model.time_step_s
    mass = model.bed.density_kg_m3 * math.pi * diameter_m ** 3 / 6
    tau = mass / (ERGUN_PA_S * diameter_m)
    grain, intruder = 0, 1  # ordered by atom id
    expected = -GRAVITY_M_S2 * tau * (1 - math.exp(-t / tau))
    assert particles.velocities[grain][2] == pytest.approx(expected, rel=1e-3)
    assert abs(expected) < 0.8 * GRAVITY_M_S2 * t  # the drag is not lost in the tolerance
    assert particles.velocities[intruder][2] == pytest.approx(-GRAVITY_M_S2 * t, rel=1e-6)


def test_no_air_writes_nothing_and_moves_no_identity(models):
    base = models["slab_coarse_wide_E5M_s8_m0p5_kernel"]
    assert li.air_drag_commands(base) == []
    air = models["slab_coarse_wide_E5M_s8_m0p5_kernel_air"]
    assert air.release.air_drag_Pa_s == ERGUN_PA_S
    assert model_identity(air) != model_identity(base)
    same_but_air = replace(air, name=base.name, release=base.release)
    assert model_identity(same_but_air) == model_identity(base)


@pytest.mark.parametrize("value", [-1e-3, 2.0])
def test_a_drag_out_of_range_is_refused_by_name(default_config, value):
    default_config["models"]["2d"].setdefault("release", {})["air_drag_Pa_s"] = value
    error = config_error(default_config)
    assert error.key == "models.2d.release.air_drag_Pa_s" and error.value == value
