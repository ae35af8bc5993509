"""What a study still costs to (re)build: its runs and beds that neither the results folder nor
the committed runs hold, and their CPU seconds, before any job starts.

The results folder may not outlive a session (docs/restarts.md), and a 3D release costs
400-9 000 CPU s, so a study is planned like money: ``python -m intruders.schedule.plan slab
calibration`` takes Snakemake's targets (none, or ``all``: the default study, what ``snakemake``
alone makes; ``publish``: every study; a config section's name, ``study`` for the default, too)
and ``--config KEY=VALUE`` as Snakemake does.  It lists, per study (config section) and model,
the runs asked for, how many are already made (in ``results_dir``) or committed
(``committed_runs``, :mod:`intruders.store.committed`; for the ladder and the slab study also the
committed datasets, ``committed_datasets``: the ladder's whole, the slab study's run by run), and
the CPU the rest will take:

- a release: the mean ``cpu_s`` of the made or committed runs of the same model and scene (and of
  the runs behind the committed datasets, which record theirs), else of the model's
  other scenes, else the particle-steps estimate of :mod:`intruders.schedule.cluster` (its engine
  rate, no margin, every run to ``t_max``: runs stopped at rest have taken a third of it);
- a bed (prepare + relax, for each (bed model, seed) a run to make needs, or the default study's
  bed history reads (the seeds the default study releases on that bed model), and neither the
  results nor the committed beds, ``committed_beds``, hold): the mean of the model's measured
  beds, made or committed (``poured.json``, ``bed_state.json``); else the mean CPU per grain of
  the measured beds of other models of its dimension (made or committed, whatever their hash)
  times its grains;
  else the particle-steps estimate.

Measured CPU depends on what ran beside a job (two single-rank jobs on two cores are slower than
one alone) and on the machine (a run records its ``host_cpu``; one machine here ran a core at half
another's speed, docs/benchmarks.md): an estimate to plan with, not a benchmark.
"""

from __future__ import annotations

import argparse
import json
import sys
from collections.abc import Iterable
from dataclasses import dataclass, field
from pathlib import Path
from statistics import fmean
from typing import Any

from intruders.config import ConfigError, read_study_config, resolve_config
from intruders.figures.tables import markdown_table
from intruders.files import netcdf_attrs
from intruders.kernel.restart import restart_root
from intruders.layout import Layout
from intruders.schedule.cluster import estimate_cpu_s
from intruders.store.committed import COMMITTED_BEDS_DIR, restored, stand_ins
from intruders.studies import TARGETS

Run = tuple[str, str, int]  # (model, scene, seed)


def _cpu_of_run(path: Path) -> float | None:
    try:
        return float(netcdf_attrs(path)["cpu_s"])
    except (OSError, ValueError, KeyError):
        return None


def _restart_steps(run_file: Path) -> int | None:
    """Steps reached by the newest restart an unfinished run left (None: it left none)."""
    steps = [int(p.name[4:]) for p in restart_root(run_file).glob("*/step*")
             if (p / "state.json").exists()]
    return max(steps) if steps else None


def _cpu_of_dataset(path: str) -> dict[tuple[str, int], float]:
    """CPU s per (scene, seed) that a committed aggregated dataset recorded of its runs."""
    import xarray as xr  # noqa: PLC0415

    with xr.open_dataset(path) as ds:
        if "run_cpu_s" not in ds:
            return {}
        return {(str(sc), int(se)): float(ds.run_cpu_s.sel(scene=sc, seed=se))
                for sc in ds.scene.values for se in ds.seed.values
                if float(ds.run_cpu_s.sel(scene=sc, seed=se)) > 0}


def _cpu_of_bed(bed_dir: Path) -> float | None:
    """Prepare plus relax CPU s of a made bed, from the records its rules write."""
    try:
        return sum(float(json.loads((bed_dir / name).read_text())["cpu_s"])
                   for name in ("poured.json", "bed_state.json"))
    except (OSError, ValueError, KeyError):
        return None


def _measured_beds(layout: Layout, committed_beds: str | Path) -> dict[str, list[float]]:
    """CPU s per grain of every measured bed, made or committed (whatever its hash: a cost, not a
    result), by the model that made it."""
    per_grain: dict[str, dict[str, float]] = {}
    folders = [*sorted(Path(layout.root).glob("*/beds/seed*")),
               *sorted(Path(committed_beds).glob("*/seed*"))]
    for folder in folders:
        model = folder.parent.parent.name if folder.parent.name == "beds" else folder.parent.name
        cpu = _cpu_of_bed(folder)
        try:
            grains = int(json.loads((folder / "bed_state.json").read_text())["grain_count"])
        except (OSError, ValueError, KeyError):
            continue
        if cpu is not None and grains > 0:  # a bed both made and committed counts once
            per_grain.setdefault(model, {}).setdefault(folder.name, cpu / grains)
    return {model: list(seeds.values()) for model, seeds in per_grain.items()}


def _bed_estimate(models: dict[str, Any], owner: str, measured: dict[str, list[float]]
                  ) -> tuple[float, str]:
    """A bed none of whose model's restorable beds was measured: the CPU per grain of the model's
    own measured beds that are not restored (committed for another engine or hash, or left out
    by ``from_scratch``: a cost, not a result); else of other models' beds of its dimension
    (each model's beds averaged, then the models); times its grains.  Where none was measured,
    the particle-steps estimate of both its jobs."""
    mine = models[owner]
    grains = mine.target_grain_count()
    if measured.get(owner):
        own = measured[owner]
        return (fmean(own) * grains, f"measured on {len(own)} of its beds not restored (mean "
                                     f"CPU per grain x {grains} grains)")
    kin = {m: cpus for m, cpus in measured.items()
           if m != owner and m in models and models[m].dimension == mine.dimension}
    if kin:
        beds = sum(len(cpus) for cpus in kin.values())
        whose = f"{len(kin)} models'" if len(kin) > 1 else f"{next(iter(kin))}'s"
        return (fmean(fmean(cpus) for cpus in kin.values()) * grains,
                f"estimated from {beds} measured bed{'s' * (beds > 1)} of other models "
                f"({whose} mean CPU per grain x {grains} grains)")
    return (estimate_cpu_s("prepare_bed", mine) + estimate_cpu_s("relax", mine),
            "estimate (its particle-steps at the cluster's rate: high)")


@dataclass
class Plan:
    """The runs asked for, where each already is, and what the rest costs (CPU s)."""

    wanted: dict[str, list[Run]] = field(default_factory=dict)  # by study key
    made: dict[Run, Path] = field(default_factory=dict)
    committed: dict[Run, Path] = field(default_factory=dict)
    #: by study key: runs a committed dataset stands in for there (the ladder, the slab study)
    stand_in: dict[str, set[Run]] = field(default_factory=dict)
    release_cpu: dict[Run, tuple[float, str]] = field(default_factory=dict)
    beds: dict[tuple[str, int], tuple[float, str]] = field(default_factory=dict)
    #: runs to make that left a restart: the simulated time (s) they resume from
    in_flight: dict[Run, float] = field(default_factory=dict)
    #: committed runs and beds another engine made, one line per model: planned to make
    other_engine: list[str] = field(default_factory=list)

    def needed(self, key: str) -> list[Run]:
        """The runs of study ``key`` that nothing holds yet."""
        covered = self.stand_in.get(key, set())
        return [r for r in self.wanted[key]
                if r not in self.made and r not in self.committed and r not in covered]

    def to_make(self) -> list[Run]:
        """Every study's needed runs, each once, in the order the studies were asked."""
        return list(dict.fromkeys(run for key in self.wanted for run in self.needed(key)))

    def markdown(self) -> str:
        rows = []
        counted: set[Run] = set()  # a run two studies ask for is costed in the first one only
        for key, runs in self.wanted.items():
            needed = self.needed(key)
            for model in dict.fromkeys(m for m, _, _ in runs):
                mine = [r for r in runs if r[0] == model]
                todo = [r for r in needed if r[0] == model and r not in counted]
                counted |= set(todo)
                cpu = sum(self.release_cpu[r][0] for r in todo)
                sources = ", ".join(sorted({self.release_cpu[r][1] for r in todo})) or "-"
                made = sum(r in self.made for r in mine)
                covered = self.stand_in.get(key, set())
                # a committed run already restored into the results counts as made only
                held = sum((r in self.committed or r in covered) and r not in self.made
                           for r in mine)
                resuming = sum(r in self.in_flight for r in todo)
                rows.append((key, model, len(mine), made, held, len(todo), resuming,
                             f"{cpu:.0f}", sources))
        lines = markdown_table(["study", "model", "runs asked", "made", "committed", "to make",
                                "of them resuming", "CPU s to make", "from"], rows,
                               short_rule=True)
        release = sum(self.release_cpu[r][0] for r in self.to_make())
        bed_cpu = sum(c for c, _ in self.beds.values())
        # beds priced from another model's or the estimate, named with how
        priced: dict[str, list[str]] = {}
        for (m, seed), (_, source) in self.beds.items():
            if not source.startswith("measured"):
                priced.setdefault(source, []).append(f"{m} seed {seed}")
        how = "".join(f"; {', '.join(beds)}: {source}" for source, beds in priced.items())
        resuming = (f" {len(self.in_flight)} of them resume from a restart (at "
                    + ", ".join(f"{t:.3g}" for t in self.in_flight.values())
                    + " s simulated), priced whole." if self.in_flight else "")
        lines += ["", f"Releases to make: {len(self.to_make())}, about {release:.0f} CPU s."
                  + resuming,
                  f"Beds to make: {len(self.beds)}, about {bed_cpu:.0f} CPU s{how}."]
        lines += [f"Not restored: {line}" for line in self.other_engine]
        return "\n".join(lines) + "\n"


def _numerics(model: Any) -> tuple[Any, ...]:
    """What sets a run's cost: the step, the cell, the grains and the engine (the compiled
    kernel costs about half of ``pair granular`` per step: ``benchmarks/kernel_main_job.md``)."""
    return (model.time_step_s, model.container, model.bed_model, model.dimension,
            model.engine.kernel)


def _same_numerics(models: dict[str, Any], model: str, measured: set[str]) -> str | None:
    """A measured model whose runs cost what this one's will: the same step, cell, beds and
    engine (a physics lever such as a friction or a mass changes the cost per step little)."""
    mine = _numerics(models[model])
    for other in sorted(measured):
        theirs = models.get(other)
        if theirs is not None and other != model and _numerics(theirs) == mine:
            return other
    return None


#: the workflow's targets that are no study's own rule: the default (``rule all``) and ``publish``
DEFAULT_TARGET, PUBLISH_TARGET = "all", "publish"


def study_keys(targets: Iterable[str], configured: Iterable[str]) -> list[str]:
    """The config sections (``study``: the default study) that Snakemake targets make, each once:
    none or ``all``, the default study; ``publish``, it and every configured study; a study's
    target (:data:`intruders.studies.TARGETS`, ``slab`` for ``slab_study``) or its section."""
    configured = list(configured)
    by_target = {TARGETS[key]: key for key in TARGETS}
    keys: list[str] = []
    for target in list(targets) or [DEFAULT_TARGET]:
        if target in (DEFAULT_TARGET, "study"):
            keys.append("study")
        elif target == PUBLISH_TARGET:
            keys += ["study", *configured]
        elif (key := by_target.get(target, target)) in configured:
            keys.append(key)
        elif key in TARGETS:
            raise SystemExit(f"no study {key!r} configured (target {TARGETS[key]}): this config "
                             f"has {', '.join(['study', *configured])}")
        else:
            names = [DEFAULT_TARGET, PUBLISH_TARGET, *(TARGETS[k] for k in configured)]
            raise SystemExit(f"no target {target!r}: the planner takes {', '.join(names)} (or "
                             "a config section's name)")
    return list(dict.fromkeys(keys))


def plan(config: dict[str, Any], targets: Iterable[str] = (),
         results: str | Path | None = None, committed: str | Path | None = None) -> Plan:
    """The plan of what the Snakemake ``targets`` make (:func:`study_keys`)."""
    study = resolve_config(config, check_engine=False)
    layout = Layout(str(results)) if results else Layout.of(config)
    (held_runs, _, runs_elsewhere), (kept_beds, _, beds_elsewhere) = restored(
        config, study, committed)
    out = Plan(committed=held_runs, other_engine=runs_elsewhere + beds_elsewhere)
    for key in study_keys(targets, study.sections):
        if key == "study":
            runs = {m: study.default_runs(m) for m in study.models_in_use}
        else:
            runs = study.study_runs(key)
        out.wanted[key] = [(m, scene, seed) for m, pairs in runs.items() for scene, seed in pairs]
        out.stand_in[key] = {(model, scene, seed) for model, (_, held)
                             in stand_ins(study, key).items() for scene, seed in held}
    every = {run for runs in out.wanted.values() for run in runs}
    for run in every:
        path = Path(layout.run(*run))
        if path.exists():
            out.made[run] = path
        elif (steps := _restart_steps(path)) is not None:
            out.in_flight[run] = steps * study.models[run[0]].time_step_s
    measured: dict[Run, float] = {}
    for model, path in study.committed_datasets.items():
        if model in study.models and Path(path).exists():  # their runs' cpu, whatever the hash
            measured.update({(model, sc, se): c for (sc, se), c in _cpu_of_dataset(path).items()})
    for run, path in [*out.made.items(), *out.committed.items()]:
        cpu = _cpu_of_run(path)
        if cpu is not None:
            measured[run] = cpu
    measured_models = {m for m, _, _ in measured}
    for run in out.to_make():
        model, scene, _ = run
        same = [c for (m, s, _), c in measured.items() if (m, s) == (model, scene)]
        other = [c for (m, _, _), c in measured.items() if m == model]
        sibling = _same_numerics(study.models, model, measured_models)
        kin = [c for (m, s, _), c in measured.items() if (m, s) == (sibling, scene)]
        if same:
            out.release_cpu[run] = (fmean(same), f"measured (mean of {len(same)})")
        elif other:
            out.release_cpu[run] = (fmean(other), "measured (other scenes)")
        elif kin:
            out.release_cpu[run] = (fmean(kin), f"measured on {sibling} (same step, cell, "
                                                f"beds and engine; mean of {len(kin)})")
        else:
            out.release_cpu[run] = (estimate_cpu_s("release", study.models[model],
                                                   study.scenes[scene]),
                                    "estimate (to t_max at the cluster's rate: high)")
    measured_beds: dict[str, list[float]] | None = None  # read where a bed needs them
    needs = [(study.models[model].bed_model, seed) for model, _, seed in out.to_make()]
    if "study" in out.wanted:  # the default study's bed history reads its seeds' beds
        needs += [(owner, seed) for owner in sorted({study.models[m].bed_model
                                                     for m in study.models_in_use})
                  for seed in study.bed_history_seeds(owner)]
    for owner, seed in needs:
        bed_dir = layout.beds_dir(owner)
        if (owner, seed) in out.beds or (owner, seed) in kept_beds or (
                bed_dir / f"seed{seed}" / "relaxed.data").exists():
            continue
        made = [*sorted(bed_dir.glob("seed*")),
                *(folder for (m, _), folder in sorted(kept_beds.items()) if m == owner)]
        cpus = [c for d in made if (c := _cpu_of_bed(d)) is not None]
        if cpus:
            out.beds[(owner, seed)] = (fmean(cpus), f"measured (mean of {len(cpus)})")
        else:
            if measured_beds is None:
                measured_beds = _measured_beds(
                    layout, config.get("committed_beds", COMMITTED_BEDS_DIR))
            out.beds[(owner, seed)] = _bed_estimate(study.models, owner, measured_beds)
    return out


def main(argv: list[str] | None = None) -> int:
    from snakemake.cli import parse_config  # noqa: PLC0415  (Snakemake's own --config parsing)

    parser = argparse.ArgumentParser(prog="python -m intruders.schedule.plan", description=__doc__,
                                     formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("targets", nargs="*", metavar="TARGET",
                        help=f"Snakemake targets: {DEFAULT_TARGET} (the default), "
                             f"{PUBLISH_TARGET}, {', '.join(TARGETS.values())}; or config "
                             "sections (study: the default study)")
    parser.add_argument("--configfile", default="config.yaml",
                        help="the config file (default config.yaml; one given stands alone)")
    parser.add_argument("--config", nargs="+", action="extend", default=[], metavar="KEY=VALUE",
                        help="merged over the config file and parsed as Snakemake's --config "
                             "(e.g. seeds=10; targets go before it)")
    parser.add_argument("--results", help="the results folder (default: results_dir)")
    parser.add_argument("--committed", help="the committed runs (default: committed_runs)")
    args = parser.parse_args(argv)
    try:
        overrides = parse_config(args.config)
    except ValueError as error:
        parser.error(f"--config {' '.join(args.config)}: {error}")
    try:
        config = read_study_config(args.configfile, overrides=overrides)
        out = plan(config, args.targets, args.results, args.committed)
    except ConfigError as error:
        print(error, file=sys.stderr)
        return 1
    print(out.markdown(), end="")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
