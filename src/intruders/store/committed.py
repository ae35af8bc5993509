"""Committed datasets and runs that stand in for releases: used only while they belong to the
current model.

A committed aggregated dataset (``committed_datasets``: model -> a file under ``inputs/``) records,
per (scene, seed), the ``config_hash`` of the run that made it: the hash of the model's identity,
the scene and the seed (:func:`intruders.store.provenance.run_provenance`).  Studies take it in one
of two ways, as each study's section says (``committed_stand_in``, gathered in :data:`STANDS_IN`):

- **whole** (the ladder, :func:`mismatch`): only when every one of its runs has the hash the
  current model would give that run and it holds every run the study asks of the model (a rung
  asked for more seeds than were committed is re-run, not padded with fewer);
- **run by run** (the slab study and the calibration, :func:`held_runs`): each run the study
  asks that the dataset holds with the current hash stands in for that run (the slab study:
  :func:`intruders.analysis.aggregate.combine_aggregates`; the calibration reads it back as its
  run, :func:`intruders.analysis.aggregate.run_of`), and the others are released.

Otherwise the model has changed since (a physics key, a rest rule, a step) or the study has grown,
and its runs are planned instead.  The other studies take none (each section says why; the
calibration takes its packing from the seed's run files).
"""

from __future__ import annotations

import functools
import json
import re
from collections.abc import Callable, Iterable, Mapping
from pathlib import Path
from typing import Any

from intruders.files import copy_file, netcdf_attrs
from intruders.layout import COMMITTED_RUNS_DIR, DEFAULT_RESULTS, Layout, parse_run
from intruders.models import Model
from intruders.store.engines import (
    Engine,
    current_engine,
    data_file_version,
    engine_mismatch,
    per_model,
)
from intruders.store.provenance import bed_hash, run_config_hash
from intruders.studies import SECTIONS


@functools.cache
def _recorded(path: str) -> tuple[tuple[str, int, str], ...]:
    """(scene, seed, config_hash) of every run of a committed dataset (read once)."""
    import xarray as xr  # noqa: PLC0415  (only where a committed dataset is named)

    with xr.open_dataset(path) as ds:
        if "run_config_hash" not in ds:
            return ()
        return tuple((str(scene), int(seed), str(ds.run_config_hash.sel(scene=scene,
                                                                          seed=seed).values))
                     for scene in ds.scene.values for seed in ds.seed.values)


def mismatch(path: str | Path, model: Model, scenes: dict[str, Any],
             runs: Iterable[tuple[str, int]] = ()) -> str | None:
    """Why the committed dataset at ``path`` cannot stand in for ``model``'s runs (None: it can).

    ``scenes`` maps scene names to :class:`intruders.scenes.Scene`; ``runs`` are the (scene, seed)
    the study asks of the model, each of which the dataset must hold.
    """
    records = _recorded(str(path))
    if not records:
        return f"{path} records no run hashes"
    held = {(scene, seed) for scene, seed, _ in records}
    missing = sorted(set(runs) - held)
    if missing:
        return (f"{path} lacks {len(missing)} of the runs the study asks of {model.name} "
                f"(first: {missing[0][0]} seed {missing[0][1]})")
    for scene, seed, recorded in records:
        if scene not in scenes:
            return f"{path}: its scene {scene} is no longer configured"
        expected = run_config_hash(model, scenes[scene], seed)
        if recorded != expected:
            return (f"{path} was made by another {model.name} (run {scene} seed {seed}: hash "
                    f"{recorded}, the current model's {expected})")
    return None


def held_runs(path: str | Path, model: Model, scenes: dict[str, Any],
              runs: Iterable[tuple[str, int]]) -> list[tuple[str, int]]:
    """The (scene, seed) of ``runs`` that the committed dataset at ``path`` holds as the current
    ``model`` would make them (same hash): those it may stand in for, run by run."""
    recorded = {(scene, seed): value for scene, seed, value in _recorded(str(path))}
    return [(scene, seed) for scene, seed in runs
            if scene in scenes and (scene, seed) in recorded
            and recorded[(scene, seed)] == run_config_hash(model, scenes[scene], seed)]


#: how each study takes committed datasets, by config key (its section's ``committed_stand_in``;
#: the others take none): "whole" or "runs"
STANDS_IN = {kind.key: kind.committed_stand_in for kind in SECTIONS if kind.committed_stand_in}


def stand_ins(study: Any, key: str) -> dict[str, tuple[str, list[tuple[str, int]]]]:
    """The runs of study ``key`` the committed datasets (``study.committed_datasets``) stand in
    for, by model: (dataset, its runs), as :data:`STANDS_IN` says the study takes them; the one
    answer the rules and :mod:`intruders.schedule.plan` share."""
    mode = STANDS_IN.get(key)
    runs = study.study_runs(key) if mode else {}
    out: dict[str, tuple[str, list[tuple[str, int]]]] = {}
    for model, path in study.committed_datasets.items():
        asked = list(runs.get(model, []))
        if not asked or not Path(path).exists():
            continue
        if mode == "whole":
            held = asked if mismatch(path, study.models[model], study.scenes, asked) is None else []
        else:
            held = held_runs(path, study.models[model], study.scenes, asked)
        if held:
            out[model] = (str(path), held)
    return out


def unused_datasets(study: Any, key: str) -> list[str]:
    """``<model>: <why>`` for each committed dataset that stands in for none of the runs the study
    ``key`` asks of its model, taken whole (:func:`mismatch`): those runs are released instead."""
    runs, held = study.study_runs(key), stand_ins(study, key)
    return [f"{model}: {mismatch(path, study.models[model], study.scenes, runs[model])}"
            for model, path in study.committed_datasets.items()
            if runs.get(model) and Path(path).exists() and model not in held]


def run_stand_ins(study: Any) -> dict[str, dict[str, tuple[str, list[list[Any]]]]]:
    """``{study: {model: (dataset, [[scene, seed], ...])}}`` for every study that takes committed
    datasets run by run (:data:`STANDS_IN`): what the rules hand its table, and the runs they
    release no more (plain lists: a rule's params are compared as data)."""
    return {key: {model: (path, [list(run) for run in held])
                  for model, (path, held) in stand_ins(study, key).items()}
            for key, mode in STANDS_IN.items() if mode == "runs"}


# --- committed runs --------------------------------------------------------------------------
# The results folder is not kept between sessions on every machine (a machine handed back takes
# it along), and a 3D release costs 400-9 000 CPU s.  A finished run's file is therefore kept in
# the repository (``committed_runs``, default ``inputs/runs``: ``<model>/<scene>/seed<seed>.nc``
# and its Snakemake benchmark ``.tsv``) and copied back into results/ instead of re-running it,
# but only while its ``config_hash`` is the one the current model, scene and seed give
# (:func:`intruders.store.provenance.run_provenance`) and the engine that made it is the one that
# runs (:mod:`intruders.store.engines`): the file is then what the release would write.

RUN_FILE = re.compile(r"seed[0-9]+\.nc")


def committed_runs(directory: str | Path, models: dict[str, Model], scenes: dict[str, Any],
                   drawn: Iterable[tuple[str, str, int]] = (), engine: Engine | None = None
                   ) -> tuple[dict[tuple[str, str, int], Path], list[str], list[str]]:
    """The committed runs that stand in for releases, by (model, scene, seed); a line for each
    committed run that does not (its model or scene is gone, or it was made by another model, or
    it is one of ``drawn``: runs whose particles the default study draws, which a committed run
    lacks, ``ResolvedConfig.snapshot_runs``); and one line per model for those another engine
    made (:mod:`intruders.store.engines`; ``engine``: the one that runs, by default this one's)."""
    usable: dict[tuple[str, str, int], Path] = {}
    stale: list[str] = []
    other_engine: dict[tuple[str, str], list[Path]] = {}
    running = engine or current_engine()
    for path in sorted(Path(directory).glob("*/*/seed*.nc")):
        if not RUN_FILE.fullmatch(path.name):
            stale.append(f"{path}: not a run's name (seed<N>.nc)")
            continue
        model_name, scene_name, seed = path.parts[-3], path.parts[-2], int(path.stem[4:])
        try:
            attrs = netcdf_attrs(path)
        except (OSError, ValueError) as error:  # truncated or not netCDF
            stale.append(f"{path} cannot be read: {str(error).splitlines()[0]}")
            continue
        recorded = (attrs.get("model"), attrs.get("scene"), int(attrs.get("seed", -1)))
        if recorded != (model_name, scene_name, seed):
            stale.append(f"{path}: it holds run {recorded}, not the one its name says")
        elif model_name not in models or scene_name not in scenes:
            stale.append(f"{path}: model {model_name} or scene {scene_name} is not configured")
        elif not path.with_suffix(".tsv").exists():
            stale.append(f"{path}: its benchmark {path.with_suffix('.tsv').name} is missing")
        else:
            expected = run_config_hash(models[model_name], scenes[scene_name], seed)
            if attrs.get("config_hash") != expected:
                stale.append(f"{path} was made by another {model_name} (hash "
                             f"{attrs.get('config_hash')}, the current model's {expected})")
            elif why := engine_mismatch(attrs, models[model_name], running):
                other_engine.setdefault((model_name, why), []).append(path)
            else:
                usable[(model_name, scene_name, seed)] = path
    for run in sorted(drawn):
        path = usable.pop(run, None)
        if path is not None:
            stale.append(f"{path}: the default study draws its particles (snapshots)")
    return usable, stale, per_model(other_engine, "runs")


def committed_file(runs: Mapping[tuple[str, str, int], Path], model: str, scene: str,
                   seed: object, suffix: str) -> str:
    """The committed run's file (``.nc``) or benchmark (``.tsv``) of :func:`committed_runs`; for a
    run that is not committed, a path no rule makes, so that ``release`` makes the run instead
    (the rules' ``ruleorder``)."""
    path = runs.get((model, scene, int(str(seed))))
    if path is None:
        return f"not-committed:{model}/{scene}/seed{seed}{suffix}"
    return str(path.with_suffix(suffix))


def stopped_models(runs: Mapping[tuple[str, str, int], Path], scenes: Iterable[str]) -> set[str]:
    """Models that a committed run of one of ``scenes`` shows stopped on a guard (its status not
    ``ok``, e.g. ``overlap``): such a rung cannot run those scenes, whatever the ladder says of it
    on its own (:func:`intruders.studies.ladder.analysis.select_model_for_scenes`)."""
    wanted = set(scenes)
    return {model for (model, scene, _), path in runs.items()
            if scene in wanted and str(netcdf_attrs(path).get("status", "")) != "ok"}


# --- committed beds ---------------------------------------------------------------------------
# A 3D bed costs 400-9 000 CPU s too, and every run of a seed needs it.  A relaxed bed (its
# ``relaxed.data``, ``bed_state.json``, the relaxation's ``relax_chunks/`` records and the
# preparation's ``poured.json``, what it cost) is kept in
# ``inputs/beds/<model>/seed<N>/``, and the releases, the bed history and the bed figure read it
# there instead of the bed being prepared again, while the ``bed_hash`` its state records (written
# by the relax job) is the current model's (:func:`intruders.store.provenance.bed_hash`) and its
# engine the one that runs (:mod:`intruders.store.engines`).

#: where committed beds live unless ``committed_beds`` says otherwise (relative to the repository)
COMMITTED_BEDS_DIR = "inputs/beds"
BED_FILES = ("relaxed.data", "bed_state.json", "relax_chunks")


def committed_beds(directory: str | Path, models: dict[str, Model],
                   engine: Engine | None = None
                   ) -> tuple[dict[tuple[str, int], Path], list[str], list[str]]:
    """The committed beds that stand in for preparing and relaxing one, by (model, seed): each
    one's folder; a line for each committed bed that does not (gone model, another model, not
    at rest); and one line per model for those another engine made (its LAMMPS from the data
    file's header, which LAMMPS writes; the kernel's digest from the bed's state)."""
    usable: dict[tuple[str, int], Path] = {}
    stale: list[str] = []
    other_engine: dict[tuple[str, str], list[Path]] = {}
    running = engine or current_engine()
    for folder in sorted(Path(directory).glob("*/seed*")):
        model_name, seed_name = folder.parts[-2], folder.name
        if not re.fullmatch(r"seed[0-9]+", seed_name) or not all(
                (folder / name).exists() for name in BED_FILES):
            stale.append(f"{folder}: not a committed bed (seed<N>/ with {' and '.join(BED_FILES)})")
            continue
        try:
            state = json.loads((folder / "bed_state.json").read_text())
        except (OSError, ValueError) as error:
            stale.append(f"{folder}/bed_state.json cannot be read: {error}")
            continue
        if model_name not in models:
            stale.append(f"{folder}: model {model_name} is not configured")
        elif (state.get("model"), state.get("seed")) != (model_name, int(seed_name[4:])):
            stale.append(f"{folder}: it holds the bed of {state.get('model')} seed "
                         f"{state.get('seed')}, not the one its folder says")
        elif state.get("status") != "ok":
            stale.append(f"{folder}: the bed's status is {state.get('status')}, not ok")
        elif not state.get("bed_hash"):
            stale.append(f"{folder}: its state records no bed hash (a bed relaxed before they "
                         "were recorded): what made it cannot be checked")
        elif state["bed_hash"] != (expected := bed_hash(models[model_name])):
            stale.append(f"{folder} was made by another {model_name} (bed hash "
                         f"{state['bed_hash']}, the current model's {expected})")
        elif why := engine_mismatch(
                {**state, "lammps_version": data_file_version(folder / "relaxed.data")},
                models[model_name], running):
            other_engine.setdefault((model_name, why), []).append(folder)
        else:
            usable[(model_name, int(seed_name[4:]))] = folder
    return usable, stale, per_model(other_engine, "beds")


def relax_records(beds: Mapping[tuple[str, int], Path], model: str, seeds: Iterable[int],
                  relaxed: Callable[[int], str]) -> list[str]:
    """Every relaxation chunk record of a model's beds: a committed bed's own (``beds``, of
    :func:`committed_beds`), else those its relax job wrote (``relaxed(seed)``: the folder, known
    once the relax checkpoint has run)."""
    records = []
    for seed in seeds:
        committed = beds.get((model, int(seed)))
        folder = committed / "relax_chunks" if committed else Path(relaxed(seed))
        records += sorted(str(path) for path in folder.glob("chunk_*.json"))
    return records


Restored = tuple[dict[Any, Path], list[str], list[str]]


def restored(config: Mapping[str, Any], study: Any, runs_dir: str | Path | None = None,
             engine: Engine | None = None) -> tuple[Restored, Restored]:
    """The committed runs and beds that stand in for the releases and beds of ``study`` (the
    ``ResolvedConfig`` of ``config``), each with its lines of those that do not and its lines
    of those another engine made (:func:`committed_runs`, :func:`committed_beds`): none with
    ``from_scratch``.  ``runs_dir`` overrides ``committed_runs``.  The workflow and the planner
    both take them from here."""
    if study.from_scratch:
        return ({}, [], []), ({}, [], [])
    runs = committed_runs(runs_dir or config.get("committed_runs", COMMITTED_RUNS_DIR),
                          study.models, study.scenes, study.snapshot_runs, engine)
    beds = committed_beds(config.get("committed_beds", COMMITTED_BEDS_DIR), study.models, engine)
    return runs, beds


def keep_beds(results_dir: str | Path, models: Iterable[str],
              directory: str | Path = COMMITTED_BEDS_DIR) -> list[Path]:
    """Copy every relaxed bed of ``models`` that ended at rest and records its bed hash from
    ``results_dir`` into the committed beds; returns the folders written."""
    written = []
    for model in models:
        for folder in sorted(Layout(str(results_dir)).beds_dir(model).glob("seed*")):
            state_file = folder / "bed_state.json"
            if not all((folder / name).exists() for name in BED_FILES):
                continue
            state = json.loads(state_file.read_text())
            if state.get("status") != "ok" or not state.get("bed_hash"):
                continue
            target = Path(directory, model, folder.name)
            for name in ("relaxed.data", "bed_state.json", "poured.json"):
                if (folder / name).exists():  # poured.json: what preparing it cost (the planner)
                    copy_file(folder / name, target / name)
            records = sorted((folder / "relax_chunks").glob("chunk_*.json"))
            # a bed kept again replaces the last one: its records only, not a mix of two beds
            names = {record.name for record in records}
            for stale in (target / "relax_chunks").glob("chunk_*.json"):
                if stale.name not in names:
                    stale.unlink()
            for record in records:
                copy_file(record, target / "relax_chunks" / record.name)
            written.append(target)
    return written


def keep_runs(results_dir: str | Path, models: Iterable[str],
              directory: str | Path = COMMITTED_RUNS_DIR) -> list[Path]:
    """Copy every finished run of ``models`` (its file and benchmark) from ``results_dir`` into
    the committed runs; returns the files written.  Only runs whose benchmark exists: a run still
    being written, or one killed, has none."""
    written = []
    for model in models:
        layout = Layout(str(results_dir))
        for run in sorted(layout.runs_dir(model).glob("*/seed*.nc")):
            _, scene, seed = parse_run(run)
            bench = Path(layout.run_benchmark(model, scene, seed))
            if not bench.exists():
                continue
            target = Path(directory, model, scene, run.name)
            copy_file(run, target)
            copy_file(bench, target.with_suffix(".tsv"))
            written.append(target)
    return written


def main(argv: list[str] | None = None) -> int:
    """``python -m intruders.store.committed [--results DIR] [--into DIR] [--beds] MODEL...``: keep
    the finished runs of the models (with ``--beds`` their relaxed beds too: megabytes each) in the
    repository (commit them afterwards)."""
    import argparse  # noqa: PLC0415

    parser = argparse.ArgumentParser(prog="python -m intruders.store.committed",
                                     description=main.__doc__)
    parser.add_argument("models", nargs="+")
    parser.add_argument("--results", default=DEFAULT_RESULTS)
    parser.add_argument("--into", default=COMMITTED_RUNS_DIR)
    parser.add_argument("--beds", action="store_true", help="keep the relaxed beds too")
    parser.add_argument("--beds-into", default=COMMITTED_BEDS_DIR)
    args = parser.parse_args(argv)
    written = keep_runs(args.results, args.models, args.into)
    for path in written:
        print(path)
    print(f"{len(written)} runs written to {args.into} (commit them)")
    if args.beds:
        beds = keep_beds(args.results, args.models, args.beds_into)
        for path in beds:
            print(path)
        print(f"{len(beds)} beds written to {args.beds_into} (commit them)")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
