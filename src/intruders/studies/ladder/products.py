"""The ladder's products in one call: its table (netCDF), chart (PNG/PDF) and markdown summary
with the choice by data; apart from its computation (:mod:`.analysis`)."""

from __future__ import annotations

from collections.abc import Iterable, Mapping

import numpy as np
import xarray as xr

from intruders.figures.charts import ladder_baseline, speed_accuracy_chart
from intruders.figures.tables import markdown_table
from intruders.files import write_text
from intruders.simulate.trajectory import write_atomic
from intruders.studies.ladder.analysis import (
    QUANTITIES,
    _interval,
    baseline_choices,
    convergence_markdown,
    convergence_table,
    pareto_front,
    select_model,
    speed_accuracy_table,
)


def write_ladder_products(datasets: Mapping[str, xr.Dataset], reference: str,
                          scenes: Iterable[str], tolerance: float, out,  # noqa: ANN001
                          descriptions: Mapping[str, str] | None = None,
                          beds: Mapping[str, str] | None = None,
                          convergence: Iterable[str] = (),
                          baselines: Mapping[str, str] | None = None) -> xr.Dataset:
    """The table (netCDF), the chart (PNG/PDF) and a markdown summary with the default's choice;
    ``descriptions`` (model -> physics and numerics in one line) label the rungs; ``beds`` and
    ``baselines`` as in :func:`speed_accuracy_table`; ``convergence`` names the rungs of the
    convergence table."""
    table = speed_accuracy_table(datasets, reference, scenes, beds, baselines)
    measured_against = {str(m): ladder_baseline(table, m) for m in table.model.values}
    several = any(b != reference for b in measured_against.values())
    # models with failed runs are not candidates: their error is that of the survivors only
    candidate_error = np.where(table.ok_fraction.values >= 1.0, table.error.values, np.nan)
    front = pareto_front(table.cpu_s_per_run.values, candidate_error)
    table["on_pareto_front"] = ("model", np.isin(np.arange(table.sizes["model"]), front),
                                {"long_name": "on the Pareto front of CPU against error "
                                 "(candidates: every run ok)"})
    provenance = {m: ds.attrs.get("git_revision", "") for m, ds in datasets.items()}
    table.attrs["git_revisions"] = "; ".join(f"{m}: {r}" for m, r in provenance.items())
    choice, why = select_model(table, tolerance)
    table.attrs.update(default_tolerance=tolerance, chosen_model=choice or "", choice_reason=why)
    at_baselines = baseline_choices(table, tolerance)
    table.attrs["baseline_choices"] = "; ".join(f"{base}: {pick or 'none'} ({reason})"
                                                for base, (pick, reason) in at_baselines.items())
    checks = convergence_table(datasets, table.scene.values, beds or {}, convergence, tolerance)
    verdicts = dict(zip(checks.rung.values, checks.verdict.values, strict=True))
    against = dict(zip(checks.rung.values, checks.against.values, strict=True))
    table["convergence_verdict"] = ("model", [str(verdicts.get(m, "")) for m in table.model.values],
                                    {"long_name": "its base's convergence in the knob this rung "
                                     "changes (else empty)"})
    table["convergence_against"] = ("model", [str(against.get(m, "")) for m in table.model.values],
                                    {"long_name": "the base of a convergence rung: the rung "
                                     "whose beds it shares (else empty)"})
    for column, source, attrs in (
            ("convergence_nrmse", "worst_nrmse", "its worst nRMSE against that base"),
            ("convergence_low", "worst_low", "90 % low of it"),
            ("convergence_high", "worst_high", "90 % high of it")):
        values = [float(checks[source].sel(rung=m)) if m in against else np.nan
                  for m in table.model.values]
        table[column] = ("model", values, {"units": "1", "long_name": attrs})
    descriptions = dict(descriptions or {})
    if descriptions:
        table["description"] = ("model", [descriptions.get(str(m), "") for m in table.model.values],
                                {"long_name": "the rung's physics and numerics in one line"})
    write_atomic(table, out.table)
    speed_accuracy_chart(table, front, out.png)
    lines = [f"# Speed against accuracy (reference `{reference}`)", ""]
    if several:
        lines += ["A rung whose intruder is not the reference's is measured against the "
                  "reference's numerics at its intruder (the column *against*): its error, "
                  "speed-up and steps ratio are its numerics', not the intruder's.  Only rungs "
                  "measured against the reference can be the ladder's choice.", ""]
    rows = []
    for m in table.model.values:
        row = table.sel(model=m)
        mean = row.nrmse.mean("scene")
        rows.append([
            m, *([measured_against[str(m)]] if several else []),
            f"{float(row.cpu_s_per_run):.0f}", f"{float(row.speedup):.1f}",
            f"{float(row.steps_per_run):.0f}", f"{float(row.step_speedup):.1f}",
            f"{float(row.cpu_ms_per_step_low):.1f}-{float(row.cpu_ms_per_step_high):.1f}",
            f"{float(row.particles):.0f}", f"{float(row.ok_fraction):.0%}",
            *(f"{float(mean.sel(quantity=q)):.3f}" for q in ("dx", "dz", "dtheta")),
            f"{float(row.error):.3f}{_interval(row)}",
            "yes" if bool(row.on_pareto_front) else ""])
    lines += markdown_table(["model", *(["against"] if several else []), "CPU s per run",
                             "speed-up", "steps per run", "fewer steps", "CPU ms per step",
                             "particles", "runs ok", "nRMSE dx", "nRMSE dz", "nRMSE dθ",
                             "worst dx/dz [90 % interval]", "Pareto"], rows)
    lines += ["", "CPU s per run is what the runs cost beside the load they ran with: on this "
              "machine's two shared cores one bed's step costs more when other runs share it "
              "(the CPU ms per step column), so the speed-up mixes the rung with the load.  The "
              "steps ratio (fewer steps) is the part of the gain no load changes; a rung on the "
              "reference's grains costs the same per step (paired benchmarks, "
              "docs/benchmarks.md), so for it the steps ratio is the gain.", "",
              "Per scene (nRMSE dx / dz; the noise floor in the last row):", ""]
    rows = []
    for m in [*table.model.values, None]:
        cells = []
        for scene in table.scene.values:
            row = (table.noise_floor if m is None else table.nrmse.sel(model=m)).sel(scene=scene)
            dx, dz = (float(row.sel(quantity=q)) for q in ("dx", "dz"))
            cells.append(f"{dx:.3f} / {dz:.3f}")
        rows.append([m if m is not None else "noise floor", *cells])
    lines += markdown_table(["model", *(str(s) for s in table.scene.values)], rows)
    if descriptions:
        lines += ["", "What each rung is:", "", *markdown_table(
            ["model", "physics and numerics"],
            ([m, descriptions.get(str(m), "")] for m in table.model.values))]
    floor = table.noise_floor.mean("scene")
    lines += ["", "Noise floor (mean over scenes): " + ", ".join(
        f"{q} {float(floor.sel(quantity=q)):.3f}" for q in QUANTITIES) + ".", "",
        f"Choice at tolerance {tolerance:g}: **{choice or 'none'}**: {why}."]
    for base, (pick, reason) in at_baselines.items():
        lines += ["", f"At `{base}`'s intruder (the rungs measured against it, by the same rule; "
                  f"not the ladder's choice, which is of the reference's physics): "
                  f"**{pick or 'none'}**: {reason}."]
    lines += convergence_markdown(checks, reference, tolerance, descriptions)
    write_text(out.summary, "\n".join(lines) + "\n")
    return table
