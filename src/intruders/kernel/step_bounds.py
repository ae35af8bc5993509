"""Analytic time-step bounds for Hertzian contacts, checked before every run starts.

* Hertz contact duration of two elastic spheres colliding at relative speed v (Johnson,
  *Contact Mechanics*, 1985, eq. 11.24; also Luding 1998, the paper's ref. for its step):
  ``t_c = 2.868 * (m*^2 / (R* E*^2 v))^(1/5)``, with the effective mass m* = m1 m2/(m1 + m2),
  radius R* = R1 R2/(R1 + R2) and modulus E* = E / (2 (1 - nu^2)) for equal materials.
* Rayleigh time, the period of surface waves across a grain (Li, Xu & Thornton 2005, Powder
  Technol. 160, 219): ``t_R = pi R sqrt(rho / G) / (0.1631 nu + 0.8766)``, G = E / (2 (1 + nu)).
  In 2D, rho is the density the disk's mass implies for a sphere of its radius.

* With rolling resistance (``rolling sds``), the rolling spring k_roll on a disk or sphere of
  inertia I oscillates with period ``t_roll = 2 pi sqrt(I / (k_roll r^2))``; the bounds use the
  shorter of t_c and t_roll.

The step must resolve the shortest contact.  We call the step *safe* below ``t_c / 20`` (soft
bound: a warning is recorded above it, as the integration error grows) and refuse it above
``t_c / 5`` (hard bound: velocity-Verlet with so few steps per contact gains energy and loses
grains).  Measured between the two (``studies/stability``): the 3D slab (``slab_coarse``, E =
50 MPa, the twins for 0.15 s) held at 12 and at 8 steps per contact and lost atoms at 5, 3.5 and
2; 8 is the fewest a 3D model here runs at (``slab_coarse_wide_s8``, ``_E5M_s8``), 12 the
default.  A contact with the intruder is no shorter than a grain-grain one (the grain's mass
dominates m*), and a wall contact (R* = r, m* = m) is longer, so the smallest pair of grains sets
the bound.  The impact speed is that of a grain falling ``impact_height_m`` (pouring) or the
intruder's free-fall speed over one diameter, whichever is larger.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, replace

from intruders.models import GRAVITY_M_S2, Model

SOFT_STEPS_PER_CONTACT = 20.0
HARD_STEPS_PER_CONTACT = 5.0


def effective_modulus_Pa(youngs_modulus_Pa: float, poisson_ratio: float) -> float:
    """E* of two bodies of the same material."""
    return youngs_modulus_Pa / (2.0 * (1.0 - poisson_ratio**2))


def hertz_contact_time_s(mass_kg: float, radius_m: float, youngs_modulus_Pa: float,
                         poisson_ratio: float, impact_speed_m_s: float) -> float:
    """Duration of a head-on Hertz collision of two equal grains (mass, radius) at a speed."""
    m_eff = mass_kg / 2.0
    r_eff = radius_m / 2.0
    e_eff = effective_modulus_Pa(youngs_modulus_Pa, poisson_ratio)
    return 2.868 * (m_eff**2 / (r_eff * e_eff**2 * impact_speed_m_s)) ** 0.2


def rayleigh_time_s(radius_m: float, density_kg_m3: float, youngs_modulus_Pa: float,
                    poisson_ratio: float) -> float:
    """Rayleigh wave time across a grain of the given radius."""
    shear_modulus = youngs_modulus_Pa / (2.0 * (1.0 + poisson_ratio))
    return (math.pi * radius_m * math.sqrt(density_kg_m3 / shear_modulus)
            / (0.1631 * poisson_ratio + 0.8766))


@dataclass(frozen=True)
class StepBounds:
    """The analytic bounds of a model's time step (s) and where its step lies."""

    contact_time_s: float
    rayleigh_time_s: float
    rolling_period_s: float
    impact_speed_m_s: float
    soft_limit_s: float
    hard_limit_s: float
    time_step_s: float

    @property
    def limiting_time_s(self) -> float:
        """The shortest time the step must resolve: Hertz contact or rolling period."""
        return min(self.contact_time_s, self.rolling_period_s)

    @property
    def steps_per_contact(self) -> float:
        """Steps per the shortest resolved time (Hertz contact or rolling period)."""
        return self.limiting_time_s / self.time_step_s

    @property
    def verdict(self) -> str:
        if self.time_step_s > self.hard_limit_s:
            return "refused"
        return "warn" if self.time_step_s > self.soft_limit_s else "safe"


def impact_speed_m_s(model: Model, intruder_diameter_m: float = 0.075) -> float:
    """Highest expected collision speed at the model's own step: pouring fall or intruder plunge,
    whichever is larger.  A lattice bed falls at a step of its own (:func:`fall_impact_speed_m_s`),
    so only the plunge counts for it."""
    fall = intruder_diameter_m
    if model.bed.method == "pour":
        fall = max(fall, model.bed.batch_band_height_m + model.bed.batch_gap_m)
    return math.sqrt(2.0 * GRAVITY_M_S2 * fall)


def fall_impact_speed_m_s(model: Model) -> float:
    """Highest collision speed of a lattice fall: free fall from the container's top (m/s).

    The lattice must fit in the container (checked by the config), so no grain falls farther."""
    return math.sqrt(2.0 * GRAVITY_M_S2 * model.container.height_m)


def step_bounds(model: Model, time_step_s: float | None = None,
                impact_speed: float | None = None) -> StepBounds:
    """Bounds for the model's smallest grains (or for another step, for sweeps; or another
    impact speed in m/s, for a lattice fall)."""
    c, b = model.contact, model.bed
    r = b.radius_min_m
    mass = model.grain_mass_kg(r)
    speed = impact_speed_m_s(model) if impact_speed is None else impact_speed
    t_c = hertz_contact_time_s(mass, r, c.youngs_modulus_Pa, c.poisson_ratio, speed)
    sphere_density = mass / (4.0 / 3.0 * math.pi * r**3)
    t_r = rayleigh_time_s(r, sphere_density, c.youngs_modulus_Pa, c.poisson_ratio)
    t_roll = math.inf
    if c.rolling_friction > 0 and c.rolling_stiffness_N_m > 0:
        inertia = (0.5 if model.dimension == 2 else 0.4) * mass * r * r
        t_roll = 2 * math.pi * math.sqrt(inertia / (c.rolling_stiffness_N_m * r * r))
    limit = min(t_c, t_roll)
    return StepBounds(
        contact_time_s=t_c, rayleigh_time_s=t_r, rolling_period_s=t_roll, impact_speed_m_s=speed,
        soft_limit_s=limit / SOFT_STEPS_PER_CONTACT, hard_limit_s=limit / HARD_STEPS_PER_CONTACT,
        time_step_s=model.time_step_s if time_step_s is None else time_step_s,
    )


def step_for(model: Model, steps_per_contact: float) -> float:
    """The step that resolves the model's shortest time (Hertz contact of its smallest grains,
    or the rolling period) in ``steps_per_contact`` steps, s: what ``steps_per_contact`` in a
    model's config means (the config and the stability sweep resolve it here)."""
    return step_bounds(model).limiting_time_s / float(steps_per_contact)


def step_like(model: Model, base: Model) -> float:
    """The step that takes of ``model``'s shortest resolved time the share ``base``'s step takes
    of its own, s: ``base``'s step exactly when the two times are equal.  The sensitivity
    study's points use it instead of :func:`step_for` at the base's steps per contact, which
    would move the last bit of their steps (a ratio of the base's own step), and so the
    identities of the runs they made.  The three derivations of a step live here: this,
    :func:`step_for` and :func:`fall_model`'s."""
    ratio = step_bounds(model).limiting_time_s / step_bounds(base).limiting_time_s
    return base.time_step_s * ratio


class StepRefused(ValueError):
    """The time step is beyond the hard bound: the run would not be trustworthy."""


def fall_model(model: Model) -> Model:
    """The model a lattice bed falls with: soft contacts and a step to match.

    Contacts: Young's modulus ``bed.fall_youngs_modulus_Pa``, grain and wall friction
    ``bed.fall_friction`` (None: the model's).  Step: the same number of steps per contact as the
    model's own step takes of its shortest resolved time (``steps_per_contact``), taken of the
    soft Hertz contact time of the smallest grains at :func:`fall_impact_speed_m_s`.  A
    ``steps_per_contact`` of 12 at E = 50 MPa thus stays 12 at the soft modulus, where the
    contact lasts (E / E_soft)^(2/5) times longer (less the faster impact's (v_fall / v)^(1/5)).
    """
    b, c = model.bed, model.contact
    mu = c.friction if b.fall_friction is None else b.fall_friction
    wall_mu = c.wall_friction if b.fall_friction is None else b.fall_friction
    soft = replace(model, contact=replace(c, youngs_modulus_Pa=b.fall_youngs_modulus_Pa,
                                          friction=mu, wall_friction=wall_mu))
    per_contact = step_bounds(model).steps_per_contact
    soft_time = step_bounds(soft, impact_speed=fall_impact_speed_m_s(model)).limiting_time_s
    return replace(soft, time_step_s=soft_time / per_contact)


def check_time_step(model: Model, impact_speed: float | None = None) -> StepBounds:
    """Refuse a step beyond the hard bound (before any simulation) unless the model opts out
    (``enforce_step_bound: false``, recorded as the run's ``step_verdict``); return the bounds."""
    bounds = step_bounds(model, impact_speed=impact_speed)
    if bounds.verdict == "refused" and model.enforce_step_bound:
        raise StepRefused(
            f"models.{model.name}.time_step_s = {model.time_step_s:g}: beyond the hard bound "
            f"{bounds.hard_limit_s:.3g} s (Hertz contact time {bounds.contact_time_s:.3g} s of the "
            f"smallest grains at {bounds.impact_speed_m_s:.2g} m/s, rolling period "
            f"{bounds.rolling_period_s:.3g} s; the shorter / {HARD_STEPS_PER_CONTACT:g})")
    return bounds
