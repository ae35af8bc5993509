"""The slab study's products in one call: its dataset (netCDF), figure (PNG/PDF), markdown
table and the paper's claims on its reference; apart from its computation (:mod:`.analysis`)."""

from __future__ import annotations

from collections.abc import Iterable, Mapping
from pathlib import Path
from typing import Any

import xarray as xr

from intruders.analysis import claims
from intruders.analysis.aggregate import aggregate_runs, combine_aggregates
from intruders.files import load_dataset, write_text
from intruders.layout import parse_run
from intruders.models import describe
from intruders.simulate.trajectory import write_atomic
from intruders.studies import report as claims_report
from intruders.studies.slab import analysis as slab_study
from intruders.studies.slab import decision as slab_decision
from intruders.studies.slab.comparison import compared_pairs
from intruders.studies.slab.section import SlabSection
from intruders.studies.slab.stiffness import differs_only_in_stiffness


def write_slab_products(study: Any, run_paths: Iterable[str | Path], reference_path: str | Path,
                        out: Any, stand_ins: Mapping[str, Any] | None = None) -> xr.Dataset:
    """The slab study's dataset (netCDF), figure (PNG/PDF), side-by-side table, and the paper's
    claims checked on the project's reference (``out.claims``: the claims report of
    :mod:`intruders.analysis.claims`, on the scenes the slab runs; :func:`claims_subject`).

    ``run_paths`` are ``{results}/{model}/runs/{scene}/seed{seed}.nc`` of the slab rungs: each
    model's runs are aggregated (:func:`intruders.analysis.aggregate.aggregate_runs`); the 2D
    reference is its committed aggregated dataset.  ``stand_ins`` maps a rung to a committed
    dataset and the [scene, seed] runs it stands in for (the workflow checked their hashes,
    :func:`intruders.store.committed.held_runs`): they join the rung's run files.
    """
    section: SlabSection = study.section("slab_study")
    stand_ins = dict(stand_ins or {})
    runs: dict[str, list[str]] = {m: [] for m in section.models}
    for path in run_paths:
        runs[parse_run(path)[0]].append(str(path))
    datasets = {m: _rung_dataset(m, paths, stand_ins.get(m)) for m, paths in runs.items()
                if paths or m in stand_ins}
    reference = (section.reference_model, load_dataset(reference_path))
    ds = slab_study.study_dataset(datasets, reference)
    for model, (path, held) in stand_ins.items():
        ds.attrs[f"{model}_committed"] = f"{path}: {len(held)} runs"
    for model in datasets:
        ds.attrs[f"{model}_describe"] = describe(study.models[model])
        ds.attrs[f"{model}_beds"] = study.models[model].bed_model
        ds.attrs[f"{model}_git_revision"] = datasets[model].attrs.get("git_revision", "")
        ds.attrs[f"{model}_youngs_modulus_Pa"] = study.models[model].contact.youngs_modulus_Pa
        if model in section.compared_with:
            ds.attrs[f"{model}_against"] = section.compared_with[model]
    for rung, base in compared_pairs(ds, shared=True):  # the pairs of the paired table
        if differs_only_in_stiffness(study.models[rung], study.models[base]):
            ds.attrs[f"{rung}_stiffness_of"] = base  # the stiffness extrapolation's pair
    ds.attrs[f"{reference[0]}_describe"] = describe(study.models[reference[0]])
    ds.attrs["closer_to_paper"] = slab_decision.decide(ds)[0]  # "" when no rung is
    write_atomic(ds, out.data)
    slab_study.figure(ds, out.png)
    write_text(out.summary, slab_study.summary_markdown(ds))
    subject = claims_subject(study, section)
    write_text(out.claims, claims_markdown(subject, datasets.get(subject)))
    return ds


def _rung_dataset(model: str, paths: list[str], stand_in: Any) -> xr.Dataset:
    """A rung's aggregated runs: its run files, and the runs a committed dataset stands in for."""
    if not stand_in:
        return aggregate_runs(paths, model)
    committed, held = stand_in
    parts = [(load_dataset(committed), [(str(sc), int(se)) for sc, se in held])]
    if paths:
        made = [parse_run(p)[1:] for p in paths]
        parts.append((aggregate_runs(paths, model), made))
    return combine_aggregates(parts)


def claims_subject(study: Any, section: SlabSection) -> str:
    """The rung the slab study checks the paper's claims on: the project's reference
    (``ladder.reference``) where it is a rung of the study, else the study's first rung."""
    ladder = study.section("ladder")
    if ladder is not None and ladder.reference in section.models:
        return ladder.reference
    return next(iter(section.models))


def claims_markdown(model: str, ds: xr.Dataset | None) -> str:
    """The paper's claims on one model's aggregated runs (the claims report), or a line saying
    it has none; a claim whose scenes it did not run reads "not measured"."""
    if ds is None:
        return f"# Claims of Espinosa et al. (2022), model `{model}`\n\nNo runs of it here.\n"
    return claims_report.report_markdown(ds.assign_attrs(model=model), claims.evaluate(ds),
                                         figures=False)
