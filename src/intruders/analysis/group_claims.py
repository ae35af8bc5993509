"""The paper's claims on groups of intruders and on the drops: the quartets (claims 6, 8) and the
single intruder dropped from the vertical quartet's centre height (claims 11, 12), each scene
against another of the same cell, seed by seed (the rule: :mod:`.claims`)."""

from __future__ import annotations

import numpy as np
import xarray as xr

from intruders.analysis.claim_parts import (
    FRAME_ATTR,
    Claim,
    across_scenes,
    cm_text,
    final_of,
    has_ok_runs,
    seed_cm,
)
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


def claim_11(ds: xr.Dataset) -> Claim:
    """The 1x drop from the column's CM height moves less than the column's centre: paired
    drop − column of final Δx below 0 and of final Δz above 0 (shallower); same cell only."""
    c = Claim(11, "A single intruder dropped from the vertical quartet's CM height (11.25 cm), "
              "at the experimental density, moves less sideways and sinks less than the quartet.",
              "Δx_drop < Δx_CM(vertical), |Δz_drop| < |Δz_CM(vertical)| (main text)", "",
              "not measured", "snapshots_quartet_vertical.png")
    if not has_ok_runs(ds, "drop_1x", "quartet_vertical"):
        return c
    dx, vx = final_of(ds, "drop_1x", "dx_m"), final_of(ds, "quartet_vertical", "cm_dx_m", None)
    dz, vz = final_of(ds, "drop_1x", "dz_m"), final_of(ds, "quartet_vertical", "cm_dz_m", None)
    less_x, less_z = paired_difference(dx, vx), paired_difference(dz, vz)
    parts = across_scenes(ds, ("drop_1x", "quartet_vertical"), (less_x, NEGATIVE),
                          (less_z, POSITIVE))
    c.measured = (f"Δx: drop {seed_cm(dx)}, column CM {seed_cm(vx)}, "
                  f"drop − column {cm_text(less_x)}: {parts[0]}; Δz: drop {seed_cm(dz)}, "
                  f"column CM {seed_cm(vz)}, drop − column {cm_text(less_z)}: {parts[1]}")
    c.verdict = combine(parts)
    return c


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


def claim_12(ds: xr.Dataset) -> Claim:
    """The 4x-dense drop reaches the floor (every run: :func:`reached_bottom`) with less sideways
    motion than the column's centre (paired drop − column of final Δx below 0; the paper's
    "much smaller" has no number, so the test is the sign); same cell only."""
    c = Claim(12, "A single intruder of 4 times the density, dropped from the vertical quartet's "
              "CM height (11.25 cm), touches the bottom of the cell with a much smaller lateral "
              "displacement than the quartet.",
              "reaches the floor; Δx_drop(4x) < Δx_CM(vertical) (main text)", "",
              "not measured", "snapshots_quartet_vertical.png")
    if not has_ok_runs(ds, "drop_4x"):
        return c
    hits, runs, bottom = reached_bottom(ds, "drop_4x")
    parts = [bottom]
    c.measured = f"reached the floor in {hits} of {runs} runs: {bottom}"
    if has_ok_runs(ds, "quartet_vertical"):
        dx = final_of(ds, "drop_4x", "dx_m")
        vx = final_of(ds, "quartet_vertical", "cm_dx_m", None)
        less = paired_difference(dx, vx)
        parts += across_scenes(ds, ("drop_4x", "quartet_vertical"), (less, NEGATIVE))
        c.measured += (f"; Δx: drop {seed_cm(dx)}, column CM "
                       f"{seed_cm(vx)}, drop − column {cm_text(less)}: {parts[1]}")
    c.verdict = combine(parts)
    return c
