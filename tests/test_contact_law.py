"""What the contact law's forms really do, measured with two grains in the real engine: the
restitution each damping gives, and that ``gran/hertz/history`` has the same springs as
``pair granular`` (a grain resting on the floor sinks by the same overlap)."""

from __future__ import annotations

import math
from dataclasses import replace

import numpy as np
import pytest

from intruders.config.checks import ConfigError, check_model
from intruders.kernel.contact_law import (
    hertz_history,
    hertz_history_restitution,
    match_speed_m_s,
    viscoelastic_damping_for,
    viscoelastic_restitution,
)
from intruders.kernel.engine import open_lammps
from intruders.kernel.lammps_input import pair_commands, wall_style
from intruders.models import Bed, Contact, Container, Model

RADIUS_M = 0.004  # two mean grains of the coarse slab: radii 2-6.5 mm drawn uniformly
GRAINS = Bed(fill_height_m=0.31, radius_min_m=0.002, radius_max_m=0.006, density_kg_m3=14.0)


def model(**contact) -> Model:
    return Model(name="pair", dimension=3, time_step_s=2e-7, bed=GRAINS,
                 container=Container(width_m=0.25, height_m=0.9, thickness_m=0.053),
                 contact=replace(Contact(youngs_modulus_Pa=5e7, friction=0.5), **contact))


def _engine(m: Model, positions: list[float], radius_m: float = RADIUS_M):
    lmp = open_lammps()
    for command in ["units si", "dimension 3", "atom_style sphere", "boundary f f f",
                    "newton off", "comm_modify vel yes",
                    "region box block -0.05 0.05 -0.05 0.05 -0.05 0.05", "create_box 2 box"]:
        lmp.command(command)
    for x in positions:
        lmp.command(f"create_atoms 1 single {x} 0 0")
    lmp.command(f"set type 1 diameter {2 * radius_m}")
    lmp.command(f"set type 1 density {m.bed.density_kg_m3}")
    for command in pair_commands(m):
        lmp.command(command)
    return lmp


def head_on_restitution(m: Model, speed_m_s: float, radius_m: float = RADIUS_M) -> float:
    """Two grains meeting head-on at a relative speed: rebound speed over impact speed."""
    lmp = _engine(m, [0.0, 2 * radius_m * 1.0001], radius_m)
    for command in ["group a id 1", "group b id 2", f"velocity a set {speed_m_s / 2} 0 0",
                    f"velocity b set {-speed_m_s / 2} 0 0", "fix move all nve/sphere",
                    f"timestep {m.time_step_s}", "run 20000"]:
        lmp.command(command)
    v = np.array(lmp.numpy.extract_atom("v"))
    lmp.close()
    return float((v[1, 0] - v[0, 0]) / speed_m_s)


def wall_restitution(m: Model, speed_m_s: float) -> float:
    """A grain hitting the floor head-on, no gravity: rebound speed over impact speed."""
    lmp = _engine(m, [RADIUS_M * 1.0001])
    for command in [f"fix floor all wall/gran {wall_style(m)} xplane 0 NULL",
                    f"velocity all set {-speed_m_s} 0 0", "fix move all nve/sphere",
                    f"timestep {m.time_step_s}", "run 20000"]:
        lmp.command(command)
    v = float(np.array(lmp.numpy.extract_atom("v"))[0, 0])
    lmp.close()
    return v / speed_m_s


def resting_overlap_m(m: Model) -> float:
    """A grain settled on the floor under gravity (the wall's stiffness), overlap in m."""
    lmp = _engine(m, [RADIUS_M])
    for command in [f"fix floor all wall/gran {wall_style(m)} xplane 0 NULL",
                    "fix gravity all gravity 9.81 vector -1 0 0", "fix move all nve/sphere",
                    "timestep 5e-7", "run 300000"]:
        lmp.command(command)
    x = float(np.array(lmp.numpy.extract_atom("x"))[0, 0])
    lmp.close()
    return RADIUS_M - x


@pytest.mark.parametrize("speed_m_s", [0.05, 0.5])
def test_tsuji_damping_makes_0235_of_restitution_01_whatever_the_speed(speed_m_s):
    # the engine fact every model before the slab's e01 rungs carries (docs/physics.md)
    assert head_on_restitution(model(), speed_m_s) == pytest.approx(0.235, abs=0.003)


@pytest.mark.parametrize("speed_m_s", [0.05, 0.5])
def test_coeff_restitution_damping_gives_the_restitution(speed_m_s):
    m = model(damping="coeff_restitution")
    assert head_on_restitution(m, speed_m_s) == pytest.approx(0.1, abs=0.003)


def test_hertz_history_has_the_restitution_at_its_match_speed_and_more_below_it():
    m = model(damping="coeff_restitution", pair_style="hertz/history")
    speed = match_speed_m_s(m)
    assert speed == pytest.approx(math.sqrt(2 * 9.81 * 0.008))
    assert head_on_restitution(m, speed) == pytest.approx(0.1, abs=0.005)
    # damping proportional to the contact radius: slower impacts rebound more
    assert head_on_restitution(m, speed / 10) > 0.15


def test_hertz_history_restitution_depends_on_the_pair_as_predicted():
    # one gamma_n for every pair: small grains rebound more, a grain on a wall far less
    m = model(damping="coeff_restitution", pair_style="hertz/history")
    speed = match_speed_m_s(m)
    small = hertz_history_restitution(m, 0.002, 0.002)
    on_wall = hertz_history_restitution(m, RADIUS_M, None)
    assert small > 0.5 and on_wall < 0.03
    assert head_on_restitution(m, speed, radius_m=0.002) == pytest.approx(small, abs=0.01)
    assert wall_restitution(m, speed) == pytest.approx(on_wall, abs=0.005)
    # pair granular with coeff_restitution keeps 0.1 on the wall too
    assert wall_restitution(model(damping="coeff_restitution"), speed) == pytest.approx(0.1,
                                                                                      abs=0.003)


def test_hertz_history_has_the_same_springs_on_the_wall():
    granular = resting_overlap_m(model())
    assert resting_overlap_m(model(damping="coeff_restitution",
                                   pair_style="hertz/history")) == pytest.approx(granular,
                                                                                 rel=1e-3)
    # and it is Hertz's overlap for E* = E / (2 (1 - nu^2)) with the wall
    m = model()
    e_star = 5e7 / (2 * (1 - m.contact.poisson_ratio**2))
    weight = m.grain_mass_kg(RADIUS_M) * 9.81
    assert granular == pytest.approx((weight / (4 / 3 * e_star * math.sqrt(RADIUS_M))) ** (2 / 3),
                                     rel=1e-3)


def test_the_dimensionless_collision():
    assert viscoelastic_restitution(0.0) == pytest.approx(1.0, abs=1e-6)
    for e in (0.1, 0.5, 0.9):
        assert viscoelastic_restitution(viscoelastic_damping_for(e)) == pytest.approx(e, abs=1e-4)
    coefficients = hertz_history(model(damping="coeff_restitution", pair_style="hertz/history"))
    assert coefficients.gamma_n_per_m_s == coefficients.gamma_t_per_m_s > 0


@pytest.mark.parametrize(("contact", "key"), [
    ({"pair_style": "hertz/history"}, "contact.damping"),
    ({"pair_style": "hertz/history", "damping": "coeff_restitution", "rolling_friction": 1.0},
     "contact.rolling_friction"),
    ({"pair_style": "hertz/history", "damping": "coeff_restitution", "intruder_friction": 1.0},
     "contact.intruder_friction"),
    ({"pair_style": "gran/hooke"}, "contact.pair_style"),
    ({"damping": "viscoelastic"}, "contact.damping"),
    ({"damping_match_speed_m_s": -1.0}, "contact.damping_match_speed_m_s"),
])
def test_contact_forms_it_cannot_express_are_refused_by_key(contact, key):
    with pytest.raises(ConfigError) as error:
        check_model(model(**contact))
    assert key in str(error.value)
