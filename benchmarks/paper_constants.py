"""What the paper's stated DEM constants describe (on demand, not a test; prints a table).

The supplement gives Kn = 3.6e5, Kt = 5.5e5, gamma_n = 6.8e6, gamma_t = gamma_n / 2, "calculated
from" E = 5 GPa, e = 0.1, nu = 2/7, with a step of 5.6e-7 s "based on the collision duration".
Read in LAMMPS's ``gran/hertz/history`` SI semantics (the force is sqrt(delta R*) (Kn delta -
m* gamma_n d(delta)/dt), so Kn = 4/3 E* and Kt = 8 G*), each constant implies a modulus or a
restitution; this integrates a head-on collision of two grains with each reading and prints the
restitution, the contact time and the steps of 5.6e-7 s per contact.

Usage: python benchmarks/paper_constants.py
"""

from __future__ import annotations

import math

from intruders.figures.tables import markdown_table
from intruders.kernel.step_bounds import effective_modulus_Pa

NU = 2.0 / 7.0
DENSITY_KG_M3 = 14.0
GAMMA_N = 6.8e6  # 1/(m s), the supplement's
PAPER_STEP_S = 5.6e-7
READINGS = {"Kn = 3.6e5 as written": 3.6e5, "Kn from E = 5 GPa (4/3 E*)": None}


def youngs_from_kn_Pa(kn: float) -> float:
    """E such that 4/3 E* = Kn, E* = E / (2 (1 - nu^2)) (like materials)."""
    return kn * 0.75 * 2.0 * (1.0 - NU**2)


def mindlin_kt_Pa(youngs_Pa: float) -> float:
    """Kt = 8 G*, G* = G / (2 (2 - nu)), G = E / (2 (1 + nu)) (like materials)."""
    return 8.0 * youngs_Pa / (2.0 * (1.0 + NU)) / (2.0 * (2.0 - NU))


def collide(radius_m: float, kn: float, gamma_n: float, speed_m_s: float) -> tuple[float, float]:
    """(restitution, contact time s) of two equal grains meeting head-on, integrated finely."""
    mass = DENSITY_KG_M3 * 4.0 / 3.0 * math.pi * radius_m**3
    m_eff, r_eff = mass / 2.0, radius_m / 2.0
    scale = (m_eff**2 / (r_eff * kn**2 * speed_m_s)) ** 0.2  # the Hertz time scale
    dt = scale / 20_000
    overlap, rate, t = 0.0, speed_m_s, 0.0
    while True:
        force = math.sqrt(max(overlap, 0.0) * r_eff) * (kn * overlap + m_eff * gamma_n * rate)
        rate -= force / m_eff * dt
        overlap += rate * dt
        t += dt
        if overlap <= 0.0:
            return -rate / speed_m_s, t


def main() -> None:
    e_paper = 5.0e9
    kn_5gpa = 4.0 / 3.0 * effective_modulus_Pa(e_paper, NU)
    print(f"Kn = 3.6e5 means E = {youngs_from_kn_Pa(3.6e5):.3g} Pa; E = 5 GPa means Kn = "
          f"{kn_5gpa:.3g}; Kt = 8 G* would be {mindlin_kt_Pa(youngs_from_kn_Pa(3.6e5)):.3g} "
          f"(stated 5.5e5), Kt / Kn = {5.5e5 / 3.6e5:.3f} (LAMMPS's default 2/7)")
    rows = []
    for label, kn in READINGS.items():
        kn = kn_5gpa if kn is None else kn
        for grain, radius in (("smallest, 1 mm", 1.0e-3), ("paper's mean, 2.125 mm", 2.125e-3),
                              ("coarse mean, 4.25 mm", 4.25e-3)):
            for speed in (0.41, 1.21):
                e, t = collide(radius, kn, GAMMA_N, speed)
                rows.append((label, grain, speed, f"{e:.3f}", f"{t * 1e6:.1f}",
                             f"{t / PAPER_STEP_S:.1f}"))
    print("\n".join(markdown_table(["reading", "grains (radius)", "speed m/s", "restitution",
                                    "contact us", "steps of 0.56 us"], rows, short_rule=True)))


if __name__ == "__main__":
    main()
