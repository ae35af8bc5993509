"""The slab study's quantities: what its table measures, the paper's number for each where it
states one, and how each is shown (one home for the table, the comparisons and the decision)."""

from __future__ import annotations

from intruders.statistics import Estimate

CM = 100.0
#: the quantities of the table: (name, scene, variable, intruder index or None for the CM)
QUANTITIES: tuple[tuple[str, str, str, int | None], ...] = tuple(
    (f"{label}_{q}", scene, var if index is not None else f"cm_{var}", index)
    for label, scene, index in (
        ("single_x0_0cm", "single_x0_0cm", 0), ("single_x0_4cm", "single_x0_4cm", 0),
        ("single_x0_11.25cm", "single_x0_11.25cm", 0), ("NearTwin", "twins", 0),
        ("FarTwin", "twins", 1), ("CMTwin", "twins", None))
    for q, var in (("dx", "dx_m"), ("dz", "dz_m"), ("dtheta", "dtheta_rad")))
#: the paper's number for a quantity of the table, where it states one
PAPER_OF = {"single_x0_0cm_dx": "single_x0_0cm_dx", "single_x0_0cm_dz": "single_x0_0cm_dz",
            "single_x0_4cm_dx": "single_x0_4cm_dx",
            "single_x0_11.25cm_dx": "single_x0_11.25cm_dx",
            "single_x0_11.25cm_dz": "single_x0_11.25cm_dz", "CMTwin_dx": "cmtwin_dx",
            "twin_single_dx_ratio": "twin_single_dx_ratio",
            "twins_settle_time": "twins_settle_time"}
#: rotations the paper states a sense of: both twins clockwise (positive)
CLOCKWISE = ("NearTwin_dtheta", "FarTwin_dtheta")
#: the x0 of the single scenes (m), for the decay figure
SINGLE_X0_M = {"single_x0_0cm": 0.0, "single_x0_4cm": 0.04, "single_x0_11.25cm": 0.1125}


def unit_of(name: str) -> str:
    """A quantity's SI unit: m for a displacement, rad for a rotation, s for a time, else 1."""
    if name.endswith(("_dx", "_dz")):
        return "m"
    return "rad" if name.endswith("_dtheta") else "s" if name.endswith("_time") else "1"


def shown(name: str, estimate: Estimate) -> str:
    """An estimate as the table shows it: cm, rad, s, or a plain ratio."""
    if name.endswith(("_dx", "_dz")):
        return estimate.text(CM, "cm")
    if name.endswith("_dtheta"):
        return estimate.text(1.0, "rad")
    if name.endswith("_time"):
        return estimate.text(1.0, "s")
    return estimate.text(1.0, "", digits=2)
