"""The stability sweep's products in one call per base model: its dataset (netCDF), map (PNG/PDF)
and markdown summary; apart from its computation (:mod:`.analysis`)."""

from __future__ import annotations

import dataclasses
from typing import Any

import numpy as np

from intruders.figures.charts import stability_map
from intruders.figures.tables import markdown_table
from intruders.files import write_text
from intruders.kernel.step_bounds import step_bounds
from intruders.models import model_from_dict
from intruders.simulate.trajectory import write_atomic
from intruders.studies.stability.analysis import last_stable, sweep_dataset


def map_products(run_paths: list[str], sweep: Any, base_model: str, study: Any,
                 out: Any) -> None:
    """Write one base model's sweep dataset (netCDF), map (PNG/PDF) and markdown summary.

    ``sweep`` is the study's :class:`intruders.studies.stability.section.StabilitySection`."""
    base = study.models[base_model]
    ds = sweep_dataset(run_paths, sweep.points_of(base_model), base_model)
    e_grid = np.logspace(6, 10, 60)
    rows = [step_bounds(dataclasses.replace(
        base, contact=dataclasses.replace(base.contact, youngs_modulus_Pa=e))) for e in e_grid]
    bounds = {"E": e_grid, "soft_dt": np.array([b.soft_limit_s for b in rows]),
              "hard_dt": np.array([b.hard_limit_s for b in rows]),
              "rayleigh": np.array([b.rayleigh_time_s for b in rows])}
    paper = model_from_dict("paper", {"dimension": 3, "time_step_s": 5.6e-7,
                                      "contact": {"youngs_modulus_Pa": 5e9}})
    paper_bounds = step_bounds(paper)
    ds.attrs.update(paper_steps_per_contact=paper_bounds.steps_per_contact,
                    paper_contact_time_s=paper_bounds.contact_time_s)
    write_atomic(ds, out.data)
    stability_map(ds, bounds, paper_bounds.steps_per_contact, out.png)
    lines = [f"# Stability sweep of `{sweep.scene}` on `{base.name}`", "",
             f"Paper: E = 5 GPa, dt = 5.6e-7 s, 3D spheres: t_c = "
             f"{paper_bounds.contact_time_s:.3g} s, {paper_bounds.steps_per_contact:.2f} steps "
             "per contact (our soft bound 20, hard bound 5).", ""]
    rows = []
    for e, dt in last_stable(ds).items():
        row = ds.sel(youngs_modulus=e)
        # the limiting time (contact or rolling) = step x steps per contact, at any k
        t_c = float(row.time_step_s.isel(steps_per_contact=0) * row.steps_per_contact[0])
        statuses = "; ".join(
            f"k={float(k):g}: "
            + ",".join(str(s) for s in row.status.sel(steps_per_contact=k).values)
            for k in row.steps_per_contact.values)
        k_text = f"{t_c / dt:.3g}" if dt else "-"
        rows.append([f"{e:.0e}", dt if dt else "none", k_text, statuses])
    lines += markdown_table(["E (Pa)", "last stable dt (s)", "its steps per contact",
                             "statuses by k"], rows)
    write_text(out.summary, "\n".join(lines) + "\n")
