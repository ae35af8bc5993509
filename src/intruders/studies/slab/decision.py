"""Which model comes closer to the paper where the paper's headline lives: the x0 decay of a
single intruder's repulsion and the twins' ratio CMTwin Δx / Single(4 cm) Δx.

The rule (fixed in code, with the issue that asked for it; the first slab table existed when it
was written, so it is stated here, not tuned): for each decisive quantity, each model's 90 %
interval gives an interval of distances to the paper's number (zero where it covers it).  Model A
is **closer** than B when A's largest distance is below B's smallest; otherwise neither is
(inconclusive); a model without an interval decides nothing (not measured).  A slab rung
**comes closer** than the 2D reference when it is closer on at least one x0 point and on the
ratio, and the reference is closer on none, and the rung is measured on every decisive quantity
the reference is measured on.  That last clause was added after the 2D side became the main
job's model (session of 2026-12-16): a rung measured on two of the four quantities was then
chosen over rungs measured on all four, because a quantity it never ran could not go against
it.  The 2D reference never comes to rest within its
cap, so its values are those at the cap (the study's table says so too).

Among the rungs that come closer, one in the paper's own cell (:data:`paper.CELL_WIDTH_M`) is
chosen before a narrower one, then the study's order.  This preference was added after the first
whole-cell runs: the slab's width check (the study's unpaired table) found that the 25 cm cell
holds the twins back, beyond the seeds' scatter, so a narrower cell is a model of a different
experiment whatever its score, and a reference should be the paper's geometry where one is
measured.
"""

from __future__ import annotations

import math

import numpy as np
import xarray as xr

from intruders.figures.tables import markdown_table
from intruders.paper import BY_NAME, CELL_WIDTH_M
from intruders.statistics import Estimate, paired_ratio, seed_estimate
from intruders.studies.slab.quantities import PAPER_OF

#: the x0 decay's points (table quantity -> the paper's number) and the twins' ratio
DECAY = {q: PAPER_OF[q] for q in ("single_x0_0cm_dx", "single_x0_4cm_dx", "single_x0_11.25cm_dx")}
RATIO = ("twin_single_dx_ratio", PAPER_OF["twin_single_dx_ratio"])
#: every quantity the decision looks at, in the table's order
DECISIVE = (*DECAY, RATIO[0])
NEITHER, UNMEASURED = "inconclusive", "not measured"


def distance_interval(estimate: Estimate, paper: float) -> tuple[float, float]:
    """(smallest, largest) distance to ``paper`` over the estimate's 90 % interval; NaN without
    an interval."""
    if not estimate.has_interval:
        return (math.nan, math.nan)
    low, high = estimate.low - paper, estimate.high - paper
    nearest = 0.0 if low <= 0.0 <= high else min(abs(low), abs(high))
    return (nearest, max(abs(low), abs(high)))


def _estimate(ds: xr.Dataset, model: str, quantity: str) -> Estimate:
    if quantity == RATIO[0]:
        return paired_ratio(ds.value.sel(model=model, quantity="CMTwin_dx").values,
                            ds.value.sel(model=model, quantity="single_x0_4cm_dx").values)
    return seed_estimate(ds.value.sel(model=model, quantity=quantity).values)


def compare(ds: xr.Dataset, a: str, b: str, quantity: str, paper_name: str) -> str:
    """``a`` (closer than b), ``b``, inconclusive, or not measured (either has no interval),
    on one quantity."""
    paper = BY_NAME[paper_name].value
    da = distance_interval(_estimate(ds, a, quantity), paper)
    db = distance_interval(_estimate(ds, b, quantity), paper)
    if not all(np.isfinite(da + db)):
        return UNMEASURED
    if da[1] < db[0]:
        return a
    if db[1] < da[0]:
        return b
    return NEITHER


def in_paper_cell(ds: xr.Dataset, model: str) -> bool:
    """Whether the model's runs used the paper's whole cell (to the millimetre)."""
    width = float(ds.cell_width_m.sel(model=model)) if "cell_width_m" in ds else math.nan
    return abs(width - CELL_WIDTH_M) < 1e-3


def decide(ds: xr.Dataset) -> tuple[str, dict[str, dict[str, str]]]:
    """The slab rung that comes closer to the paper than the 2D reference (one in the paper's
    cell first, then the study's order), or "" when none does; and every rung's outcome per
    decisive quantity."""
    reference = ds.attrs["reference_2d"]
    rungs = [str(m) for m in ds.model.values if str(m) != reference]
    outcomes = {rung: {q: compare(ds, rung, reference, q, p)
                       for q, p in [*DECAY.items(), RATIO]} for rung in rungs}
    measured = [q for q in DECISIVE if _estimate(ds, reference, q).has_interval]
    closer = [rung for rung in rungs
              if rung in [outcomes[rung][q] for q in DECAY]
              and outcomes[rung][RATIO[0]] == rung and reference not in outcomes[rung].values()
              and all(outcomes[rung][q] != UNMEASURED for q in measured)]
    closer.sort(key=lambda rung: not in_paper_cell(ds, rung))  # stable: the study's order next
    return (closer[0] if closer else ""), outcomes


def decision_markdown(ds: xr.Dataset) -> list[str]:
    """The decision as a short section of the slab study's table."""
    chosen, outcomes = decide(ds)
    reference = ds.attrs["reference_2d"]
    quantities = list(DECISIVE)
    lines = ["", "## Which model comes closer to the paper", "",
             "Per decisive quantity, the model whose 90 % interval lies wholly nearer the paper's "
             f"number than the other's (else inconclusive), each slab rung against `{reference}` "
             "(at its cap).  A rung comes closer when it is closer on an x0 point and on the "
             "ratio, the 2D reference on none, and the rung is measured wherever the reference "
             "is; of those, one in the paper's "
             f"{CELL_WIDTH_M * 100:g} cm cell first (`intruders.studies.slab.decision`).", "",
             *markdown_table(["rung", *(q.replace("_", " ") for q in quantities)],
                             ([rung, *(won[q] for q in quantities)]
                              for rung, won in outcomes.items()))]
    lines += ["", f"Closer to the paper: **{chosen or 'none'}**."]
    return lines
