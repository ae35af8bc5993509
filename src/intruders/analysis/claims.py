"""The paper's claims, measured on a model's dataset, each with its interval and a verdict.

Every number is a seed mean ± seed std (ddof 1) with its 90 % t interval
(:mod:`intruders.statistics`), and every verdict is the one interval rule,
:func:`intruders.statistics.verdict`, against a band: the paper's number with its band
(:mod:`intruders.paper`), or for a qualitative statement (an ordering, a sign) the band (0, inf)
or (-inf, 0) of a paired per-seed difference.  All scenes of a model release on the same bed per
seed, so two scenes are compared seed by seed; they are compared only when they ran in the same
cell (``run_cell_width_m``), otherwise the part is ``not comparable``.  A claim of several parts
combines them with :func:`intruders.statistics.combine` (any part disagreeing disagrees; it agrees
only when all parts agree).  ``not measured``: a scene it needs is missing or every run failed.
The claims on quartets and drops: :mod:`.group_claims`; what every claim is built from:
:mod:`.claim_parts`.
"""

from __future__ import annotations

from collections.abc import Callable

import numpy as np
import xarray as xr

from intruders.analysis.claim_parts import (
    BARELY,
    CM,
    Claim,
    across_scenes,
    at_frame,
    cm_text,
    final_of,
    has_ok_runs,
    kept_runs,
    same_cell,
    seed_cm,
    value_at,
)
from intruders.analysis.group_claims import claim_6, claim_8, claim_11, claim_12
from intruders.paper import BARELY_M, NEAR_FROZEN_S, SNAPSHOT_TIMES_S, number
from intruders.simulate.trajectory import settle_time_of
from intruders.statistics import (
    AGREES,
    DISAGREES,
    INCONCLUSIVE,
    NEGATIVE,
    NOT_COMPARABLE,
    POSITIVE,
    Estimate,
    combine,
    paired_difference,
    paired_ratio,
    seed_estimate,
    verdict,
)


def decays(first_last: Estimate, steps: list[Estimate]) -> str:
    """"The effect decays with x0", decided once: the nearest x0's final Δx exceeds the
    farthest's (paired difference above 0) and no step between neighbouring x0 is a rise (a
    step whose whole interval is below 0 disagrees).  A step whose interval straddles 0 is a
    plateau within the scatter and does not count against the decay."""
    overall = verdict(first_last, POSITIVE)
    if overall == DISAGREES or any(verdict(s, POSITIVE) == DISAGREES for s in steps):
        return DISAGREES
    return AGREES if overall == AGREES else INCONCLUSIVE


def claim_1(ds: xr.Dataset) -> Claim:
    """Δx at the wall against the paper's 5 cm ± 30 %, and :func:`decays` over the x0 sweep
    (scenes of one cell only)."""
    stated = number("single_x0_0cm_dx")
    sweep = sorted((float(str(s).split("_x0_")[1].removesuffix("cm")), str(s))
                   for s in ds.scene.values
                   if str(s).startswith("single_x0_") and has_ok_runs(ds, s))
    base = Claim(1, "Single intruders are repelled by the wall; at x0 = 0 the final Δx is about "
                 "5 cm; the effect decays with x0.", f"Δx ≈ {stated.text()} at x0 = 0, decaying",
                 "", "not measured", "x0_sweep.png")
    if not sweep or sweep[0][0] != 0.0:
        return base
    finals = [final_of(ds, s, "dx_m") for _, s in sweep]
    at_wall = seed_estimate(finals[0])
    parts = [verdict(at_wall, stated.band)]
    text = f"Δx(x0=0) {cm_text(at_wall)}: {parts[0]}"
    if len(sweep) > 1:
        if same_cell(ds, *(s for _, s in sweep)):
            steps = [paired_difference(a, b) for a, b in zip(finals, finals[1:], strict=False)]
            parts.append(decays(paired_difference(finals[0], finals[-1]), steps))
        else:
            parts.append(NOT_COMPARABLE)
        text += ("; final Δx by x0 (cm): "
                 + ", ".join(f"{x0:g}: {seed_cm(f)}"
                             for (x0, _), f in zip(sweep, finals, strict=True))
                 + f"; decays: {parts[-1]}")
    base.measured, base.verdict = text, combine(parts)
    return base


def claim_2(ds: xr.Dataset) -> Claim:
    """The per-seed ratio CMTwin Δx / Single(4 cm) Δx (paired: one bed per seed) against
    6 ± 30 %; same cell only."""
    stated = number("twin_single_dx_ratio")
    c = Claim(2, "CMTwin's net Δx is about 6 times that of Single at x0 = 4 cm.",
              f"ratio ≈ {stated.text()}", "", "not measured", "fig4_dx.png")
    if not has_ok_runs(ds, "twins", "single_x0_4cm"):
        return c
    cm = final_of(ds, "twins", "cm_dx_m", None)
    single = final_of(ds, "single_x0_4cm", "dx_m")
    ratio = paired_ratio(cm, single)
    c.measured = (f"CMTwin {seed_cm(cm)} (paper ≈ {number('cmtwin_dx').text()}), "
                  f"Single(4 cm) {seed_cm(single)} (paper ≈ "
                  f"{number('single_x0_4cm_dx').text()}), per-seed ratio {ratio.text()}")
    (c.verdict,) = across_scenes(ds, ("twins", "single_x0_4cm"), (ratio, stated.band))
    return c


def claim_3(ds: xr.Dataset) -> Claim:
    """NearTwin's Δz change over 0.04–0.10 s is "barely any" (±1 cm), and FarTwin sinks more
    than NearTwin over it (paired difference Near − Far above 0)."""
    t0, t1 = NEAR_FROZEN_S
    c = Claim(3, f"NearTwin is almost frozen (little Δz) between ~{t0:g} s and ~{t1:g} s while "
              "FarTwin moves.", f"NearTwin Δz change within ±{BARELY_M * CM:g} cm (barely any); "
              "FarTwin sinks more over the window (main text, Fig. 5(a))", "", "not measured",
              "fig5_dz.png")
    if not has_ok_runs(ds, "twins"):
        return c
    near = value_at(ds, "twins", "dz_m", t1, 0) - value_at(ds, "twins", "dz_m", t0, 0)
    far = value_at(ds, "twins", "dz_m", t1, 1) - value_at(ds, "twins", "dz_m", t0, 1)
    frozen, moves = seed_estimate(near), paired_difference(near, far)
    parts = [verdict(frozen, BARELY), verdict(moves, POSITIVE)]
    c.measured = (f"Δz({t1:g}) − Δz({t0:g}): NearTwin {cm_text(frozen)}: {parts[0]}; FarTwin "
                  f"{seed_cm(far)}; Near − Far {cm_text(moves)}: {parts[1]}")
    c.verdict = combine(parts)
    return c


def claim_4(ds: xr.Dataset) -> Claim:
    """CMTwin's settle time (90 % of its final Δz) against 0.2 s ± 30 %, and CMTwin ends
    shallower than Single(4 cm) (paired Δz_CM − Δz_Single above 0; same cell only)."""
    stated = number("twins_settle_time")
    c = Claim(4, "After ~0.2 s the twins basically stop sinking; CMTwin penetrates less than "
              "Single (x0 = 4 cm).", f"CMTwin settles (90 % of its Δz) at {stated.text()}; "
              "|Δz_CM| < |Δz_Single|", "", "not measured", "fig5_dz.png")
    if not has_ok_runs(ds, "twins", "single_x0_4cm"):
        return c
    series = ds.cm_dz_m.sel(scene="twins").where(kept_runs(ds).sel(scene="twins"))
    settle = seed_estimate([settle_time_of(ds.time.values, series.sel(seed=k).values)
                            for k in ds.seed.values])
    total = final_of(ds, "twins", "cm_dz_m", None)
    single = final_of(ds, "single_x0_4cm", "dz_m")
    shallower = paired_difference(total, single)
    parts = [verdict(settle, stated.band),
             *across_scenes(ds, ("twins", "single_x0_4cm"), (shallower, POSITIVE))]
    c.measured = (f"CMTwin settles at {settle.text(1.0, 's')}: {parts[0]}; final Δz CMTwin "
                  f"{seed_cm(total)}, Single(4 cm) {seed_cm(single)}, "
                  f"CM − Single {cm_text(shallower)}: {parts[1]}")
    c.verdict = combine(parts)
    return c


def claim_5(ds: xr.Dataset) -> Claim:
    """The per-seed ratio RTwin Δx / CMTwin Δx against 1 ± 30 % ("approximately the same"), and
    RTwin ends shallower (paired Δz_R − Δz_CM above 0); same cell only."""
    stated = number("rtwin_cmtwin_dx_ratio")
    c = Claim(5, "RTwin's centre is repelled about as much as CMTwin but penetrates less.",
              f"Δx_RTwin / Δx_CMTwin ≈ {stated.text()}; |Δz_RTwin| < |Δz_CMTwin|", "",
              "not measured", "fig3_trajectories.png")
    if not has_ok_runs(ds, "twins", "rigid_twin"):
        return c
    rx, cx = final_of(ds, "rigid_twin", "cm_dx_m", None), final_of(ds, "twins", "cm_dx_m", None)
    rz, cz = final_of(ds, "rigid_twin", "cm_dz_m", None), final_of(ds, "twins", "cm_dz_m", None)
    ratio, shallower = paired_ratio(rx, cx), paired_difference(rz, cz)
    parts = across_scenes(ds, ("twins", "rigid_twin"), (ratio, stated.band),
                          (shallower, POSITIVE))
    c.measured = (f"Δx: RTwin {seed_cm(rx)}, CMTwin {seed_cm(cx)}, "
                  f"ratio {ratio.text()}: {parts[0]}; Δz: RTwin {seed_cm(rz)}, "
                  f"CMTwin {seed_cm(cz)}, R − CM {cm_text(shallower)}: {parts[1]}")
    c.verdict = combine(parts)
    return c


def claim_7(ds: xr.Dataset) -> Claim:
    """Δx against "barely any" (±1 cm) and Δz against −15 cm ± 30 %."""
    dx_stated, dz_stated = number("single_x0_11.25cm_dx"), number("single_x0_11.25cm_dz")
    c = Claim(7, "Single at x0 = 11.25 cm barely moves sideways and sinks ~15 cm.",
              f"Δx {dx_stated.text()}, Δz {dz_stated.text()}", "", "not measured",
              "x0_sweep.png")
    scene = "single_x0_11.25cm"
    if not has_ok_runs(ds, scene):
        return c
    dx, dz = seed_estimate(final_of(ds, scene, "dx_m")), seed_estimate(final_of(ds, scene, "dz_m"))
    parts = [verdict(dx, dx_stated.band), verdict(dz, dz_stated.band)]
    c.measured = f"Δx {cm_text(dx)}: {parts[0]}; Δz {cm_text(dz)}: {parts[1]}"
    c.verdict = combine(parts)
    return c


def rotation_parts(near: np.ndarray, far: np.ndarray, single: np.ndarray) -> list[str]:
    """"Both twins clockwise, FarTwin > NearTwin > Single(0)", per seed (one bed per seed):
    verdicts of NearTwin's Δθ above 0, of the paired Far − Near above 0 and of the paired
    Near − Single(0) above 0."""
    return [verdict(seed_estimate(near), POSITIVE),
            verdict(paired_difference(far, near), POSITIVE),
            verdict(paired_difference(near, single), POSITIVE)]


def claim_9(ds: xr.Dataset) -> Claim:
    """:func:`rotation_parts`: NearTwin's Δθ above 0,
    paired Far − Near and Near − Single(0) above 0 (the last across scenes: same cell only)."""
    c = Claim(9, "Both twins rotate clockwise, FarTwin more than NearTwin, both more than Single "
              "at x0 = 0.", "Δθ_Far > Δθ_Near > Δθ_Single(0), Δθ_Near > 0 (main text, Fig. 8; "
              "supplement: the paper's DEM only qualitatively)", "", "not measured",
              "fig8_dtheta.png")
    if not has_ok_runs(ds, "twins", "single_x0_0cm"):
        return c
    near, far = final_of(ds, "twins", "dtheta_rad", 0), final_of(ds, "twins", "dtheta_rad", 1)
    single = final_of(ds, "single_x0_0cm", "dtheta_rad")
    parts = rotation_parts(near, far, single)
    if not same_cell(ds, "twins", "single_x0_0cm"):
        parts[2] = NOT_COMPARABLE
    c.measured = (f"NearTwin {seed_estimate(near).text(1, 'rad')}: {parts[0]}; Far − Near "
                  f"{paired_difference(far, near).text(1, 'rad')}: {parts[1]}; Near − Single(0) "
                  f"{paired_difference(near, single).text(1, 'rad')}: {parts[2]}")
    c.verdict = combine(parts)
    return c


def claim_10(ds: xr.Dataset) -> Claim:
    """NearTwin's final Δz is below FarTwin's: the paired difference Near − Far below 0."""
    c = Claim(10, "After ~0.1 s NearTwin starts to move, penetrating even deeper than FarTwin.",
              "Δz_Near < Δz_Far at the end (main text, Fig. 5(a))", "", "not measured",
              "fig5_dz.png")
    if not has_ok_runs(ds, "twins"):
        return c
    near, far = final_of(ds, "twins", "dz_m", 0), final_of(ds, "twins", "dz_m", 1)
    deeper = paired_difference(near, far)
    c.verdict = verdict(deeper, NEGATIVE)
    c.measured = (f"final Δz: NearTwin {seed_cm(near)}, FarTwin "
                  f"{seed_cm(far)}, Near − Far {cm_text(deeper)}: {c.verdict}")
    return c


CLAIMS: tuple[Callable[[xr.Dataset], Claim], ...] = (
    claim_1, claim_2, claim_3, claim_4, claim_5, claim_6, claim_7, claim_8, claim_9, claim_10,
    claim_11, claim_12)


def evaluate(ds: xr.Dataset, frame_s: float | None = None) -> list[Claim]:
    """Every claim on the finals at rest, or (``frame_s``) on every ok run at that time."""
    if frame_s is None:
        return [check(ds) for check in CLAIMS]
    claims = [check(at_frame(ds, frame_s)) for check in CLAIMS]
    for c in claims:
        c.frame_s = frame_s
        c.measured = c.measured.replace("final ", "")  # values at the frame, not at rest
    return claims


def last_frame_claims(ds: xr.Dataset) -> list[Claim] | None:
    """The claims at the paper's last frame (:data:`intruders.paper.SNAPSHOT_TIMES_S`), when the
    dataset's runs reach it; None for a shorter study (the smoke test's)."""
    frame = SNAPSHOT_TIMES_S[-1]
    if ds.sizes.get("time", 0) == 0 or float(ds.time[-1]) < frame - 1e-6:
        return None
    return evaluate(ds, frame)
