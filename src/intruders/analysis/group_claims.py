"""The paper's claims on groups of intruders and on the drops: the quartets (claims 6, 8) and the
single intruder dropped from the vertical quartet's centre height (claims 11, 12), each scene
against another of the same cell, seed by seed (the rule: :mod:`.claims`)."""

from __future__ import annotations

import numpy as np
import xarray as xr

from intruders.analysis.claim_parts import (
    FRAME_ATTR,
    Claim,
    Reading,
    across_scenes,
    cm_text,
    final_of,
    has_ok_runs,
    seed_cm,
    with_readings,
)
from intruders.paper import DROP_1X_SENTENCE, DROP_4X_SENTENCE
from intruders.statistics import (
    AGREES,
    DISAGREES,
    INCONCLUSIVE,
    NEGATIVE,
    POSITIVE,
    combine,
    paired_difference,
    verdict,
)

#: the stop reason of a run whose intruder came within a grain diameter of the floor
BOTTOM = "bottom"


def claim_6(ds: xr.Dataset) -> Claim:
    """Along the row, each intruder's final Δx exceeds its nearer neighbour's and its Δz is
    deeper: every paired neighbour difference by its interval (one scene, one cell)."""
    c = Claim(6, "Horizontal quartet: repulsion and penetration increase from the nearest to the "
              "farthest intruder.", "Δx and |Δz| increase along the row (main text, Fig. 6(e))",
              "", "not measured", "snapshots_quartet_horizontal.png")
    if not has_ok_runs(ds, "quartet_horizontal"):
        return c
    n = int((ds.intruder_label.sel(scene="quartet_horizontal") != "").sum())
    dx = [final_of(ds, "quartet_horizontal", "dx_m", k) for k in range(n)]
    dz = [final_of(ds, "quartet_horizontal", "dz_m", k) for k in range(n)]
    steps_x = [paired_difference(b, a) for a, b in zip(dx, dx[1:], strict=False)]
    steps_z = [paired_difference(b, a) for a, b in zip(dz, dz[1:], strict=False)]
    parts_x = [verdict(s, POSITIVE) for s in steps_x]
    parts_z = [verdict(s, NEGATIVE) for s in steps_z]
    c.measured = ("final Δx (cm): " + ", ".join(seed_cm(v) for v in dx)
                  + "; neighbour steps: " + ", ".join(parts_x)
                  + "; final Δz (cm): " + ", ".join(seed_cm(v) for v in dz)
                  + "; neighbour steps: " + ", ".join(parts_z))
    c.verdict = combine(parts_x + parts_z)
    return c


def claim_8(ds: xr.Dataset) -> Claim:
    """The column's centre moves farther from the wall and sinks deeper than the row's: paired
    differences vertical − horizontal of CM Δx above 0 and of CM Δz below 0.  The paper's "much
    larger" has no number, so the test is the sign.  Same cell only; note the column's upper
    intruders start above the surface, so part of its Δz is their fall onto it."""
    c = Claim(8, "Vertical quartet bends away from the wall: much larger net Δx and Δz than the "
              "horizontal one.", "CM Δx and |Δz| vertical > horizontal (main text, Figs. 6(e), "
              "7(e))", "", "not measured", "snapshots_quartet_vertical.png")
    if not has_ok_runs(ds, "quartet_vertical", "quartet_horizontal"):
        return c
    vx, hx = (final_of(ds, s, "cm_dx_m", None) for s in ("quartet_vertical", "quartet_horizontal"))
    vz, hz = (final_of(ds, s, "cm_dz_m", None) for s in ("quartet_vertical", "quartet_horizontal"))
    farther, deeper = paired_difference(vx, hx), paired_difference(vz, hz)
    parts = across_scenes(ds, ("quartet_vertical", "quartet_horizontal"),
                          (farther, POSITIVE), (deeper, NEGATIVE))
    c.measured = (f"CM Δx: vertical {seed_cm(vx)}, horizontal "
                  f"{seed_cm(hx)}, V − H {cm_text(farther)}: {parts[0]}; CM Δz: vertical "
                  f"{seed_cm(vz)}, horizontal {seed_cm(hz)}, V − H "
                  f"{cm_text(deeper)}: {parts[1]}")
    c.verdict = combine(parts)
    return c


#: why the readings of claims 11 and 12 that their verdicts use compare with the column's centre
#: (chosen from the paper's words, before any data: :data:`intruders.paper.DROP_4X_SENTENCE`)
SYSTEM_WHY = ("the sentence names 'the system of the 4 vertical intruders': the four together, "
              "whose displacement is their centre of mass's, and the drop starts at that "
              "centre's height as the column's control")
CARRIED_WHY = ("'the same simulation' changes only the density of the previous sentence's "
               "drop, so its comparator carries over: the column ('the system of the 4 vertical "
               "intruders'), whose control both drops are")
NEAREST_WHY = ("the nearest antecedent, the 4x drop: grammatical, but it compares two controls "
               "and says nothing of the column the paragraph is about")
LOWEST_WHY = ("the column's lower end, 'very strongly repelled' (abstract), which the "
              "paragraph's next sentences explain; but the sentence names the system, not its end")


def claim_11(ds: xr.Dataset) -> Claim:
    """The 1x drop from the column's CM height is shallower and nearer the wall than its
    comparator, which the paper leaves open (:data:`intruders.paper.DROP_1X_SENTENCE`): the
    column's centre (the verdict's reading) or the 4x drop; paired drop − comparator of final Δx
    below 0 and of final Δz above 0 (shallower); same cell only."""
    c = Claim(11, "A single intruder dropped from the vertical quartet's CM height (11.25 cm), "
              "at the experimental density, moves less sideways and sinks less.",
              f"'{DROP_1X_SENTENCE}' Read: Δx_drop < Δx_CM(vertical), |Δz_drop| < "
              "|Δz_CM(vertical)| (main text)", "", "not measured", "snapshots_quartet_vertical.png")
    if not has_ok_runs(ds, "drop_1x", "quartet_vertical"):
        return c
    dx, dz = final_of(ds, "drop_1x", "dx_m"), final_of(ds, "drop_1x", "dz_m")
    comparators = [("the column's centre", "quartet_vertical", None, CARRIED_WHY, True)]
    if has_ok_runs(ds, "drop_4x"):
        comparators.append(("the 4x drop", "drop_4x", 0, NEAREST_WHY, False))
    readings = []
    for name, scene, intruder, why, used in comparators:
        other_x = final_of(ds, scene, "cm_dx_m" if intruder is None else "dx_m", intruder)
        other_z = final_of(ds, scene, "cm_dz_m" if intruder is None else "dz_m", intruder)
        less_x, less_z = paired_difference(dx, other_x), paired_difference(dz, other_z)
        parts = across_scenes(ds, ("drop_1x", scene), (less_x, NEGATIVE), (less_z, POSITIVE))
        readings.append(Reading(
            name, why, f"Δx: drop {seed_cm(dx)}, {name} {seed_cm(other_x)}, difference "
            f"{cm_text(less_x)}: {parts[0]}; Δz: drop {seed_cm(dz)}, {name} {seed_cm(other_z)}, "
            f"difference {cm_text(less_z)}: {parts[1]}", combine(parts), used))
    return with_readings(c, DROP_1X_SENTENCE, tuple(readings))


def reached_bottom(ds: xr.Dataset, scene: str) -> tuple[int, int, str]:
    """(runs that reached the floor, ok runs, verdict) of a scene: a yes or no per seed, so the
    verdict is a count, not an interval: agrees when every ok run reached it, disagrees when
    none did, inconclusive otherwise."""
    ok = (ds.run_status.sel(scene=scene) == "ok").values
    bottom = ((ds.run_stop_reason.sel(scene=scene) == BOTTOM).values
              if "run_stop_reason" in ds else np.zeros_like(ok))
    if FRAME_ATTR in ds.attrs and "run_end_time_s" in ds:  # read at a frame: reached by then
        bottom = bottom & (ds.run_end_time_s.sel(scene=scene).values
                           <= ds.attrs[FRAME_ATTR] + 1e-9)
    hits, runs = int((bottom & ok).sum()), int(ok.sum())
    return hits, runs, AGREES if hits == runs else DISAGREES if hits == 0 else INCONCLUSIVE


def lowest_intruder(ds: xr.Dataset, scene: str) -> int:
    """The index of a scene's intruder that starts lowest (the column's lower end)."""
    return int(ds.z0_m.sel(scene=scene).mean("seed").argmin("intruder"))


def claim_12(ds: xr.Dataset) -> Claim:
    """The 4x-dense drop reaches the floor (every run: :func:`reached_bottom`) with less sideways
    motion than the column (paired drop − column of final Δx below 0; the paper's "much smaller"
    has no number, so the test is the sign); which part of the column the paper leaves open
    (:data:`intruders.paper.DROP_4X_SENTENCE`): its centre (the verdict's reading) or its lowest
    intruder; same cell only."""
    c = Claim(12, "A single intruder of 4 times the density, dropped from the vertical quartet's "
              "CM height (11.25 cm), touches the bottom of the cell with a much smaller lateral "
              "displacement than the quartet.",
              f"'{DROP_4X_SENTENCE}' Read: reaches the floor; Δx_drop(4x) < Δx_CM(vertical) "
              "(main text)", "", "not measured", "snapshots_quartet_vertical.png")
    if not has_ok_runs(ds, "drop_4x"):
        return c
    hits, runs, bottom = reached_bottom(ds, "drop_4x")
    c.measured, c.verdict = f"reached the floor in {hits} of {runs} runs: {bottom}", bottom
    if not has_ok_runs(ds, "quartet_vertical"):
        return c
    dx = final_of(ds, "drop_4x", "dx_m")
    comparators = [("the column's centre", final_of(ds, "quartet_vertical", "cm_dx_m", None),
                    SYSTEM_WHY, True)]
    if "z0_m" in ds:
        lowest = lowest_intruder(ds, "quartet_vertical")
        comparators.append(("the column's lowest intruder",
                            final_of(ds, "quartet_vertical", "dx_m", lowest), LOWEST_WHY, False))
    readings = []
    for name, other, why, used in comparators:
        less = paired_difference(dx, other)
        (part,) = across_scenes(ds, ("drop_4x", "quartet_vertical"), (less, NEGATIVE))
        readings.append(Reading(
            name, why, f"reached the floor in {hits} of {runs} runs: {bottom}; Δx: drop "
            f"{seed_cm(dx)}, {name} {seed_cm(other)}, difference {cm_text(less)}: {part}",
            combine([bottom, part]), used))
    return with_readings(c, DROP_4X_SENTENCE, tuple(readings))
