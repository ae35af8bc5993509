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
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass

import numpy as np
import xarray as xr

from intruders.paper import BARELY_M, NEAR_FROZEN_S, SNAPSHOT_TIMES_S, number
from intruders.simulate.trajectory import final_mask, settle_time_of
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

CM = 100.0
#: two cells are the same when their widths differ by less than this, m
SAME_CELL_M = 1e-6
BARELY: tuple[float, float] = (-BARELY_M, BARELY_M)


@dataclass
class Claim:
    number: int
    statement: str
    paper: str
    measured: str
    verdict: str
    figure: str
    #: None: final values at rest; else the time (s) the values were read at (:func:`at_frame`)
    frame_s: float | None = None


#: the attribute :func:`at_frame` sets: claims read at this time (s) instead of at rest
FRAME_ATTR = "claims_frame_s"


def at_frame(ds: xr.Dataset, time_s: float) -> xr.Dataset:
    """The dataset as it stood at ``time_s`` (the paper's last frame, 0.62 s): cut there, and
    marked so that the claims take every ok run's value then, at rest or still moving.  Those are
    not final values; they compare the model with the paper on the paper's own time axis."""
    cut = ds.sel(time=slice(None, time_s + 1e-9))
    cut.attrs = {**ds.attrs, FRAME_ATTR: float(time_s)}
    return cut


def _kept(ds: xr.Dataset) -> xr.DataArray:
    """(scene, seed): the runs whose last sample counts: those at rest (or at the bottom) for
    final values, every ok run on a dataset cut :func:`at_frame`."""
    if FRAME_ATTR in ds.attrs:
        return ds.run_status == "ok"
    return final_mask(ds)


def finals_per_scene(ds: xr.Dataset) -> str:
    """Per scene, how many ok runs have a final value (at rest or at the bottom) of how many
    ok runs: the rest are kept for their time series only."""
    ok, final = ds.run_status == "ok", final_mask(ds)
    return ", ".join(f"{s} {int(final.sel(scene=s).sum())}/{int(ok.sel(scene=s).sum())}"
                     for s in ds.scene.values)


def _final(ds: xr.Dataset, scene: str, var: str, intruder: int | None = 0) -> np.ndarray:
    """Final value per seed of a per-intruder or a CM variable: NaN unless the run's end is
    final, i.e. at rest (:func:`intruders.simulate.trajectory.final_mask`); on a dataset cut
    :func:`at_frame`, every ok run's value at that frame."""
    sub = ds[var].sel(scene=scene).where(_kept(ds).sel(scene=scene))
    if intruder is not None and "intruder" in sub.dims:
        sub = sub.isel(intruder=intruder)
    return sub.isel(time=-1).values


def _at(ds: xr.Dataset, scene: str, var: str, t: float, intruder: int | None = 0) -> np.ndarray:
    sub = ds[var].sel(scene=scene).where(ds.run_status.sel(scene=scene) == "ok")
    if intruder is not None and "intruder" in sub.dims:
        sub = sub.isel(intruder=intruder)
    return sub.sel(time=t, method="nearest").values


def _cm(estimate: Estimate) -> str:
    return estimate.text(CM, "cm")


def _need(ds: xr.Dataset, *scenes: str) -> bool:
    return all(s in ds.scene.values and (ds.run_status.sel(scene=s) == "ok").any()
               for s in scenes)


def same_cell(ds: xr.Dataset, *scenes: str) -> bool:
    """Whether the scenes' ok runs all ran in one cell width (the release records it per run;
    a dataset without ``run_cell_width_m`` cannot show it, so: no)."""
    if "run_cell_width_m" not in ds:
        return False
    widths = np.concatenate([
        ds.run_cell_width_m.sel(scene=s).where(ds.run_status.sel(scene=s) == "ok").values
        for s in scenes])
    widths = widths[np.isfinite(widths)]
    return widths.size > 0 and float(widths.max() - widths.min()) < SAME_CELL_M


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
                   for s in ds.scene.values if str(s).startswith("single_x0_") and _need(ds, s))
    base = Claim(1, "Single intruders are repelled by the wall; at x0 = 0 the final Δx is about "
                 "5 cm; the effect decays with x0.", f"Δx ≈ {stated.text()} at x0 = 0, decaying",
                 "", "not measured", "x0_sweep.png")
    if not sweep or sweep[0][0] != 0.0:
        return base
    finals = [_final(ds, s, "dx_m") for _, s in sweep]
    at_wall = seed_estimate(finals[0])
    parts = [verdict(at_wall, stated.band)]
    text = f"Δx(x0=0) {_cm(at_wall)}: {parts[0]}"
    if len(sweep) > 1:
        if same_cell(ds, *(s for _, s in sweep)):
            steps = [paired_difference(a, b) for a, b in zip(finals, finals[1:], strict=False)]
            parts.append(decays(paired_difference(finals[0], finals[-1]), steps))
        else:
            parts.append(NOT_COMPARABLE)
        text += ("; final Δx by x0 (cm): "
                 + ", ".join(f"{x0:g}: {_cm(seed_estimate(f))}"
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
    if not _need(ds, "twins", "single_x0_4cm"):
        return c
    cm = _final(ds, "twins", "cm_dx_m", None)
    single = _final(ds, "single_x0_4cm", "dx_m")
    ratio = paired_ratio(cm, single)
    c.measured = (f"CMTwin {_cm(seed_estimate(cm))} (paper ≈ {number('cmtwin_dx').text()}), "
                  f"Single(4 cm) {_cm(seed_estimate(single))} (paper ≈ "
                  f"{number('single_x0_4cm_dx').text()}), per-seed ratio {ratio.text()}")
    c.verdict = verdict(ratio, stated.band) if same_cell(ds, "twins", "single_x0_4cm") \
        else NOT_COMPARABLE
    return c


def claim_3(ds: xr.Dataset) -> Claim:
    """NearTwin's Δz change over 0.04–0.10 s is "barely any" (±1 cm), and FarTwin sinks more
    than NearTwin over it (paired difference Near − Far above 0)."""
    t0, t1 = NEAR_FROZEN_S
    c = Claim(3, f"NearTwin is almost frozen (little Δz) between ~{t0:g} s and ~{t1:g} s while "
              "FarTwin moves.", f"NearTwin Δz change within ±{BARELY_M * CM:g} cm (barely any); "
              "FarTwin sinks more over the window (main text, Fig. 5(a))", "", "not measured",
              "fig5_dz.png")
    if not _need(ds, "twins"):
        return c
    near = _at(ds, "twins", "dz_m", t1, 0) - _at(ds, "twins", "dz_m", t0, 0)
    far = _at(ds, "twins", "dz_m", t1, 1) - _at(ds, "twins", "dz_m", t0, 1)
    frozen, moves = seed_estimate(near), paired_difference(near, far)
    parts = [verdict(frozen, BARELY), verdict(moves, POSITIVE)]
    c.measured = (f"Δz({t1:g}) − Δz({t0:g}): NearTwin {_cm(frozen)}: {parts[0]}; FarTwin "
                  f"{_cm(seed_estimate(far))}; Near − Far {_cm(moves)}: {parts[1]}")
    c.verdict = combine(parts)
    return c


def claim_4(ds: xr.Dataset) -> Claim:
    """CMTwin's settle time (90 % of its final Δz) against 0.2 s ± 30 %, and CMTwin ends
    shallower than Single(4 cm) (paired Δz_CM − Δz_Single above 0; same cell only)."""
    stated = number("twins_settle_time")
    c = Claim(4, "After ~0.2 s the twins basically stop sinking; CMTwin penetrates less than "
              "Single (x0 = 4 cm).", f"CMTwin settles (90 % of its Δz) at {stated.text()}; "
              "|Δz_CM| < |Δz_Single|", "", "not measured", "fig5_dz.png")
    if not _need(ds, "twins", "single_x0_4cm"):
        return c
    series = ds.cm_dz_m.sel(scene="twins").where(_kept(ds).sel(scene="twins"))
    settle = seed_estimate([settle_time_of(ds.time.values, series.sel(seed=k).values)
                            for k in ds.seed.values])
    total = _final(ds, "twins", "cm_dz_m", None)
    single = _final(ds, "single_x0_4cm", "dz_m")
    shallower = paired_difference(total, single)
    parts = [verdict(settle, stated.band),
             verdict(shallower, POSITIVE) if same_cell(ds, "twins", "single_x0_4cm")
             else NOT_COMPARABLE]
    c.measured = (f"CMTwin settles at {settle.text(1.0, 's')}: {parts[0]}; final Δz CMTwin "
                  f"{_cm(seed_estimate(total))}, Single(4 cm) {_cm(seed_estimate(single))}, "
                  f"CM − Single {_cm(shallower)}: {parts[1]}")
    c.verdict = combine(parts)
    return c


def claim_5(ds: xr.Dataset) -> Claim:
    """The per-seed ratio RTwin Δx / CMTwin Δx against 1 ± 30 % ("approximately the same"), and
    RTwin ends shallower (paired Δz_R − Δz_CM above 0); same cell only."""
    stated = number("rtwin_cmtwin_dx_ratio")
    c = Claim(5, "RTwin's centre is repelled about as much as CMTwin but penetrates less.",
              f"Δx_RTwin / Δx_CMTwin ≈ {stated.text()}; |Δz_RTwin| < |Δz_CMTwin|", "",
              "not measured", "fig3_trajectories.png")
    if not _need(ds, "twins", "rigid_twin"):
        return c
    rx, cx = _final(ds, "rigid_twin", "cm_dx_m", None), _final(ds, "twins", "cm_dx_m", None)
    rz, cz = _final(ds, "rigid_twin", "cm_dz_m", None), _final(ds, "twins", "cm_dz_m", None)
    ratio, shallower = paired_ratio(rx, cx), paired_difference(rz, cz)
    if same_cell(ds, "twins", "rigid_twin"):
        parts = [verdict(ratio, stated.band), verdict(shallower, POSITIVE)]
    else:
        parts = [NOT_COMPARABLE, NOT_COMPARABLE]
    c.measured = (f"Δx: RTwin {_cm(seed_estimate(rx))}, CMTwin {_cm(seed_estimate(cx))}, "
                  f"ratio {ratio.text()}: {parts[0]}; Δz: RTwin {_cm(seed_estimate(rz))}, "
                  f"CMTwin {_cm(seed_estimate(cz))}, R − CM {_cm(shallower)}: {parts[1]}")
    c.verdict = combine(parts)
    return c


def claim_6(ds: xr.Dataset) -> Claim:
    """Along the row, each intruder's final Δx exceeds its nearer neighbour's and its Δz is
    deeper: every paired neighbour difference by its interval (one scene, one cell)."""
    c = Claim(6, "Horizontal quartet: repulsion and penetration increase from the nearest to the "
              "farthest intruder.", "Δx and |Δz| increase along the row (main text, Fig. 6(e))",
              "", "not measured", "snapshots_quartet_horizontal.png")
    if not _need(ds, "quartet_horizontal"):
        return c
    n = int((ds.intruder_label.sel(scene="quartet_horizontal") != "").sum())
    dx = [_final(ds, "quartet_horizontal", "dx_m", k) for k in range(n)]
    dz = [_final(ds, "quartet_horizontal", "dz_m", k) for k in range(n)]
    steps_x = [paired_difference(b, a) for a, b in zip(dx, dx[1:], strict=False)]
    steps_z = [paired_difference(b, a) for a, b in zip(dz, dz[1:], strict=False)]
    parts_x = [verdict(s, POSITIVE) for s in steps_x]
    parts_z = [verdict(s, NEGATIVE) for s in steps_z]
    c.measured = ("final Δx (cm): " + ", ".join(_cm(seed_estimate(v)) for v in dx)
                  + "; neighbour steps: " + ", ".join(parts_x)
                  + "; final Δz (cm): " + ", ".join(_cm(seed_estimate(v)) for v in dz)
                  + "; neighbour steps: " + ", ".join(parts_z))
    c.verdict = combine(parts_x + parts_z)
    return c


def claim_7(ds: xr.Dataset) -> Claim:
    """Δx against "barely any" (±1 cm) and Δz against −15 cm ± 30 %."""
    dx_stated, dz_stated = number("single_x0_11.25cm_dx"), number("single_x0_11.25cm_dz")
    c = Claim(7, "Single at x0 = 11.25 cm barely moves sideways and sinks ~15 cm.",
              f"Δx {dx_stated.text()}, Δz {dz_stated.text()}", "", "not measured",
              "x0_sweep.png")
    scene = "single_x0_11.25cm"
    if not _need(ds, scene):
        return c
    dx, dz = seed_estimate(_final(ds, scene, "dx_m")), seed_estimate(_final(ds, scene, "dz_m"))
    parts = [verdict(dx, dx_stated.band), verdict(dz, dz_stated.band)]
    c.measured = f"Δx {_cm(dx)}: {parts[0]}; Δz {_cm(dz)}: {parts[1]}"
    c.verdict = combine(parts)
    return c


def claim_8(ds: xr.Dataset) -> Claim:
    """The column's centre moves farther from the wall and sinks deeper than the row's: paired
    differences vertical − horizontal of CM Δx above 0 and of CM Δz below 0.  The paper's "much
    larger" has no number, so the test is the sign.  Same cell only; note the column's upper
    intruders start above the surface, so part of its Δz is their fall onto it."""
    c = Claim(8, "Vertical quartet bends away from the wall: much larger net Δx and Δz than the "
              "horizontal one.", "CM Δx and |Δz| vertical > horizontal (main text, Figs. 6(e), "
              "7(e))", "", "not measured", "snapshots_quartet_vertical.png")
    if not _need(ds, "quartet_vertical", "quartet_horizontal"):
        return c
    vx, hx = (_final(ds, s, "cm_dx_m", None) for s in ("quartet_vertical", "quartet_horizontal"))
    vz, hz = (_final(ds, s, "cm_dz_m", None) for s in ("quartet_vertical", "quartet_horizontal"))
    farther, deeper = paired_difference(vx, hx), paired_difference(vz, hz)
    if same_cell(ds, "quartet_vertical", "quartet_horizontal"):
        parts = [verdict(farther, POSITIVE), verdict(deeper, NEGATIVE)]
    else:
        parts = [NOT_COMPARABLE, NOT_COMPARABLE]
    c.measured = (f"CM Δx: vertical {_cm(seed_estimate(vx))}, horizontal "
                  f"{_cm(seed_estimate(hx))}, V − H {_cm(farther)}: {parts[0]}; CM Δz: vertical "
                  f"{_cm(seed_estimate(vz))}, horizontal {_cm(seed_estimate(hz))}, V − H "
                  f"{_cm(deeper)}: {parts[1]}")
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
    if not _need(ds, "twins", "single_x0_0cm"):
        return c
    near, far = _final(ds, "twins", "dtheta_rad", 0), _final(ds, "twins", "dtheta_rad", 1)
    single = _final(ds, "single_x0_0cm", "dtheta_rad")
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
    if not _need(ds, "twins"):
        return c
    near, far = _final(ds, "twins", "dz_m", 0), _final(ds, "twins", "dz_m", 1)
    deeper = paired_difference(near, far)
    c.verdict = verdict(deeper, NEGATIVE)
    c.measured = (f"final Δz: NearTwin {_cm(seed_estimate(near))}, FarTwin "
                  f"{_cm(seed_estimate(far))}, Near − Far {_cm(deeper)}: {c.verdict}")
    return c


def claim_11(ds: xr.Dataset) -> Claim:
    """The 1x drop from the column's CM height moves less than the column's centre: paired
    drop − column of final Δx below 0 and of final Δz above 0 (shallower); same cell only."""
    c = Claim(11, "A single intruder dropped from the vertical quartet's CM height (11.25 cm), "
              "at the experimental density, moves less sideways and sinks less than the quartet.",
              "Δx_drop < Δx_CM(vertical), |Δz_drop| < |Δz_CM(vertical)| (main text)", "",
              "not measured", "snapshots_quartet_vertical.png")
    if not _need(ds, "drop_1x", "quartet_vertical"):
        return c
    dx, vx = _final(ds, "drop_1x", "dx_m"), _final(ds, "quartet_vertical", "cm_dx_m", None)
    dz, vz = _final(ds, "drop_1x", "dz_m"), _final(ds, "quartet_vertical", "cm_dz_m", None)
    less_x, less_z = paired_difference(dx, vx), paired_difference(dz, vz)
    if same_cell(ds, "drop_1x", "quartet_vertical"):
        parts = [verdict(less_x, NEGATIVE), verdict(less_z, POSITIVE)]
    else:
        parts = [NOT_COMPARABLE, NOT_COMPARABLE]
    c.measured = (f"Δx: drop {_cm(seed_estimate(dx))}, column CM {_cm(seed_estimate(vx))}, "
                  f"drop − column {_cm(less_x)}: {parts[0]}; Δz: drop {_cm(seed_estimate(dz))}, "
                  f"column CM {_cm(seed_estimate(vz))}, drop − column {_cm(less_z)}: {parts[1]}")
    c.verdict = combine(parts)
    return c


CLAIMS: tuple[Callable[[xr.Dataset], Claim], ...] = (
    claim_1, claim_2, claim_3, claim_4, claim_5, claim_6, claim_7, claim_8, claim_9, claim_10,
    claim_11)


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
