"""Slab rungs compared with each other: seed by seed where they share beds (what the beds share
cancels), unpaired by Welch's interval where a rung needs its own (the whole cell's width).  The
band, fixed before the data, is ± the compared rung's seed std in both."""

from __future__ import annotations

import numpy as np
import xarray as xr

from intruders.figures.tables import markdown_table
from intruders.statistics import Estimate, change_from_base, common_seeds
from intruders.studies.slab.quantities import QUANTITIES, shown

#: what a comparison of two rungs looks at: the calibration's single-intruder targets (x0 = 0
#: and 11.25 cm), Single(4 cm), the twins and their ratio (a rung that did not run a quantity's
#: scenes has no row for it)
PAIRED_QUANTITIES = ("single_x0_0cm_dx", "single_x0_0cm_dz", "single_x0_11.25cm_dx",
                     "single_x0_11.25cm_dz", "single_x0_4cm_dx", "single_x0_4cm_dz", "CMTwin_dx",
                     "CMTwin_dz", "NearTwin_dtheta", "FarTwin_dtheta", "twin_single_dx_ratio")


Row = tuple[str, str, str, Estimate, float, str]


def compared_pairs(ds: xr.Dataset, shared: bool) -> list[tuple[str, str]]:
    """(rung, the rung it is compared with): on the same beds (``shared``; by default the first
    rung) or, where ``{rung}_against`` names one, on other beds."""
    beds = {m: ds.attrs.get(f"{m}_beds", m) for m in (str(x) for x in ds.model.values)}
    slab = [m for m in beds if m != ds.attrs["reference_2d"]]
    pairs = []
    for rung in slab[1:] if shared else slab:
        base = ds.attrs.get(f"{rung}_against", slab[0] if shared else None)
        if base in beds and (beds[rung] == beds[base]) == shared:
            pairs.append((rung, base))
    return pairs


def _rows(ds: xr.Dataset, shared: bool) -> list[Row]:
    """Per compared pair and quantity: (rung, the rung compared with, quantity, the difference
    with its interval, the band, the verdict).

    The band's rule is fixed before any data: ± the compared rung's seed std (ddof 1) of that
    quantity, estimated from its seeds, so a change within it is one the seeds' own scatter
    hides (a margin of one std: a generous equivalence margin, and itself uncertain by ~30 %
    with six seeds).  **agrees** (the rung gives the same result) when the whole interval lies
    inside, **disagrees** (it changes the result) when the whole interval lies outside, else
    inconclusive (:func:`intruders.statistics.change_from_base`)."""
    rows = []
    for rung, base in compared_pairs(ds, shared):
        for name in PAIRED_QUANTITIES:
            if not (_ran(ds, rung, name) and _ran(ds, base, name)):
                continue
            estimate, band, judged = change_from_base(
                ds.value.sel(model=rung, quantity=name).values,
                ds.value.sel(model=base, quantity=name).values, paired=shared)
            rows.append((rung, base, name, estimate, band, judged))
    return rows


def paired_finals(ds: xr.Dataset, rung: str, base: str, name: str
                  ) -> tuple[np.ndarray, np.ndarray]:
    """Two rungs' per-seed values of a quantity on shared beds, NaN on the seeds where either
    has no final (a pair counts only where both ended at rest)."""
    return common_seeds(ds.value.sel(model=rung, quantity=name).values,
                        ds.value.sel(model=base, quantity=name).values)


def paired_rows(ds: xr.Dataset) -> list[Row]:
    """Each rung on the beds of the rung it is compared with (``{rung}_against``, by default
    the first rung): the mean per-seed difference with its t interval (:func:`_rows`)."""
    return _rows(ds, shared=True)


def unpaired_rows(ds: xr.Dataset) -> list[Row]:
    """Each rung compared (``{rung}_against``) with a rung on other beds: the difference of the
    two seed means with Welch's interval (:func:`intruders.statistics.unpaired_difference`;
    every final of each counts), the same band.  This is how a geometry change that needs its
    own beds (the whole 47.5 cm cell) is judged."""
    return _rows(ds, shared=False)


def _ran(ds: xr.Dataset, rung: str, name: str) -> bool:
    """Whether the rung made any run of the scenes a quantity is measured on (a rung may run
    some of the section's scenes only); without the record, assume it did."""
    if "run_final" not in ds:
        return True
    scenes = {n: scene for n, scene, _, _ in QUANTITIES}
    needed = ["twins", "single_x0_4cm"] if name == "twin_single_dx_ratio" else [scenes[name]]
    made = ds.run_final.sel(model=rung, scene=needed)
    return bool(np.isfinite(made.values).any(axis=-1).all())


def _table(rows: list[Row], heading: str, explanation: str, count: str) -> list[str]:
    if not rows:
        return []
    table = []
    for rung, base, name, estimate, band, judged in rows:
        shown_band = (f"± {shown(name, Estimate(band, np.nan, 1, np.nan, np.nan)).split(' (')[0]}"
                      if np.isfinite(band) else "—")
        table.append([rung, base, name.replace("_", " "), estimate.n, shown(name, estimate),
                      shown_band, judged])
    return ["", heading, "", explanation, "", *markdown_table(
        ["rung", "against", "quantity", count, "difference", "band", "verdict"], table)]


def paired_markdown(ds: xr.Dataset) -> list[str]:
    """The paired comparisons as a table (empty when no rung shares another's beds)."""
    return _table(paired_rows(ds), "## Rungs on shared beds, paired per seed",
                  "Mean per-seed difference (rung − the rung it is compared with) ± its std "
                  "[90 % t interval]; the band, a rule fixed before the data, is ± the compared "
                  "rung's seed std: inside it the rung gives the same result (agrees), wholly "
                  "outside it the rung changes it (disagrees).", "seeds paired")


def unpaired_markdown(ds: xr.Dataset) -> list[str]:
    """The unpaired comparisons as a table (empty when no rung is compared across beds)."""
    return _table(unpaired_rows(ds), "## Rungs on their own beds, unpaired",
                  "Difference of the seed means (rung − the rung it is compared with) ± its "
                  "standard error [90 % Welch interval]; the same band as the paired table, ± "
                  "the compared rung's seed std, fixed before the data.", "finals (both)")
