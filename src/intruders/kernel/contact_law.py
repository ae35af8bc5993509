"""The contact law's two LAMMPS forms, and what their restitution really is.

``pair granular`` (every model's default): ``hertz/material E e nu`` (F = 4/3 E* sqrt(R*)
delta^3/2, E* = E / (2 (1 - nu^2)) for one material), ``tangential mindlin NULL 1.0 mu``
(k_t = 8 G* a with a = sqrt(R* delta), G* = G / (2 (2 - nu)), G = E / (2 (1 + nu)); tangential
damping equal to the normal one) and a normal damping eta(delta) (``contact.damping``):

* ``tsuji``: eta = alpha(e) sqrt(m* k_n a).  In LAMMPS 22 Jul 2025 it gives a head-on restitution
  of 0.235 for e = 0.1 (0.343 for 0.2, 0.616 for 0.5; the same at 0.05 and 0.5 m/s), measured
  with two grains in ``tests/test_contact_law.py``: the engine's alpha(e) stands for Tsuji's in
  another effective-mass convention.  Every model made before this was known keeps it.
* ``coeff_restitution``: the same form with the coefficient that gives e exactly (0.100 measured).

``gran/hertz/history Kn Kt gamma_n gamma_t mu 1`` (``contact.pair_style: hertz/history``) has the
same springs with Kn = 4/3 E* and Kt = 8 G* (the force is sqrt(R* delta) times Kn delta), the same
wall stiffness (measured: a grain resting on the floor sinks by the same overlap), and computes Pair
1.65x as fast, a slab release 1.34x (measured: docs/benchmarks.md; it has an OpenMP variant,
``pair granular`` has none).  Its damping is eta = m* gamma_n a, proportional to the contact radius
(LAMMPS's ``viscoelastic`` form) where Tsuji's grows as sqrt(a), so it is not the same law: its
restitution falls as the impact speed rises, by the dimensionless damping c = gamma_n sqrt(R*)
delta0^3/2 / v, delta0 = (m* v^2 / (Kn sqrt(R*)))^2/5, which grows as v^1/5.  Here gamma_n is set so
that two mean grains meeting head-on at ``contact.damping_match_speed_m_s`` rebound with
``contact.restitution``; the speed defaults to a mean grain's after falling one mean diameter (0.41
m/s for grains of 2-6.5 mm).  One gamma_n serves every pair, and the dimensionless damping grows
as R^2 for spheres of one density, so only the mean pair has that restitution: two 2 mm grains
rebound with 0.62, a mean grain on a wall with 0.011 (:func:`hertz_history_restitution`, checked
in the engine).  It has no rolling resistance and one friction for every grain pair, so it suits
the slab only, and only as a rung measured against ``pair granular``.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from functools import lru_cache

from intruders.models import GRAVITY_M_S2, Model

#: steps of the dimensionless collision integrated to find a restitution (error < 1e-4)
_COLLISION_STEPS = 20000


def effective_youngs_Pa(model: Model) -> float:
    """E* of two bodies of the model's one material (Pa)."""
    c = model.contact
    return c.youngs_modulus_Pa / (2.0 * (1.0 - c.poisson_ratio**2))


def effective_shear_Pa(model: Model) -> float:
    """G* of two bodies of the model's one material (Pa), as Mindlin's k_t = 8 G* a uses it."""
    c = model.contact
    shear = c.youngs_modulus_Pa / (2.0 * (1.0 + c.poisson_ratio))
    return shear / (2.0 * (2.0 - c.poisson_ratio))


def viscoelastic_restitution(damping: float) -> float:
    """Head-on restitution of the dimensionless Hertz collision u'' = -(u^3/2 + c u^1/2 u'),
    u(0) = 0, u'(0) = 1 (overlap in units of delta0, time in delta0 / v), unclamped as LAMMPS
    integrates it; c is the dimensionless damping."""
    steps = _COLLISION_STEPS
    dt = 3.5 / steps  # an undamped collision lasts 3.22 delta0 / v; e = 0.1 takes 5.2
    u, w = 0.0, 1.0
    for _ in range(20 * steps):
        w -= (u**1.5 + damping * math.sqrt(u) * w) * dt
        u += w * dt
        if u < 0.0:
            return -w
    # overdamped: the grains creep apart too slowly to call it a rebound
    return 0.0


@lru_cache(maxsize=64)
def viscoelastic_damping_for(restitution: float) -> float:
    """The dimensionless damping c whose head-on restitution is ``restitution`` (bisection)."""
    if not 0.0 < restitution < 1.0:
        raise ValueError(f"restitution {restitution!r} must lie in (0, 1)")
    low, high = 0.0, 1.0
    while viscoelastic_restitution(high) > restitution:
        low, high = high, 2.0 * high
    for _ in range(40):
        middle = 0.5 * (low + high)
        if viscoelastic_restitution(middle) > restitution:
            low = middle
        else:
            high = middle
    return 0.5 * (low + high)


@dataclass(frozen=True)
class HertzHistory:
    """``gran/hertz/history`` coefficients (SI): Kn and Kt in Pa, gamma_n = gamma_t in 1/(m s)."""

    kn_Pa: float
    kt_Pa: float
    gamma_n_per_m_s: float
    gamma_t_per_m_s: float
    match_speed_m_s: float

    def args(self, friction: float) -> str:
        """The style's arguments: Kn Kt gamma_n gamma_t mu dampflag (1: tangential damping on)."""
        return (f"{self.kn_Pa:.10g} {self.kt_Pa:.10g} {self.gamma_n_per_m_s:.10g} "
                f"{self.gamma_t_per_m_s:.10g} {friction:.8g} 1")


def match_speed_m_s(model: Model) -> float:
    """The impact speed at which hertz/history's restitution is the model's (m/s)."""
    speed = model.contact.damping_match_speed_m_s
    if speed is not None:
        return speed
    return math.sqrt(2.0 * GRAVITY_M_S2 * 2.0 * model.bed.radius_moment(1))


def hertz_history(model: Model) -> HertzHistory:
    """The coefficients of ``gran/hertz/history`` for the model's contact law (module doc)."""
    kn = 4.0 / 3.0 * effective_youngs_Pa(model)
    kt = 8.0 * effective_shear_Pa(model)
    speed = match_speed_m_s(model)
    radius = model.bed.radius_moment(1)
    m_eff, r_eff = _pair(model, radius, radius)
    damping = viscoelastic_damping_for(model.contact.restitution)
    gamma = damping * speed / (math.sqrt(r_eff) * _delta0(m_eff, r_eff, kn, speed) ** 1.5)
    return HertzHistory(kn_Pa=kn, kt_Pa=kt, gamma_n_per_m_s=gamma, gamma_t_per_m_s=gamma,
                        match_speed_m_s=speed)


def _pair(model: Model, radius_m: float, other_m: float | None) -> tuple[float, float]:
    """Effective mass (kg) and radius (m) of two grains, or of a grain and a wall (None)."""
    mass = model.grain_mass_kg(radius_m)
    if other_m is None:
        return mass, radius_m
    other = model.grain_mass_kg(other_m)
    return mass * other / (mass + other), radius_m * other_m / (radius_m + other_m)


def _delta0(m_eff: float, r_eff: float, kn: float, speed: float) -> float:
    return (m_eff * speed**2 / (kn * math.sqrt(r_eff))) ** 0.4


def hertz_history_restitution(model: Model, radius_m: float, other_m: float | None,
                              speed_m_s: float | None = None) -> float:
    """The head-on restitution ``gran/hertz/history`` gives two grains (or a grain and a wall,
    ``other_m`` None) at a speed (default the match speed).  One gamma_n serves every pair, and
    the dimensionless damping grows as R^2 for spheres of one density (m* ~ R^3), so only the
    mean pair rebounds with the model's restitution: small grains more, large ones and walls
    (m* = m, R* = R) far less."""
    coefficients = hertz_history(model)
    speed = coefficients.match_speed_m_s if speed_m_s is None else speed_m_s
    m_eff, r_eff = _pair(model, radius_m, other_m)
    damping = (coefficients.gamma_n_per_m_s * math.sqrt(r_eff)
               * _delta0(m_eff, r_eff, coefficients.kn_Pa, speed) ** 1.5 / speed)
    return viscoelastic_restitution(damping)
