"""What a study still costs to (re)build: its runs and beds that neither the results folder nor
the committed runs hold, and their CPU seconds, before any job starts.

The results folder may not outlive a session (docs/restarts.md), and a 3D release costs
400-9 000 CPU s, so a study is planned like money: ``python -m intruders.schedule.plan slab_study
calibration`` lists, per model, the runs each study asks for, how many are already made (in
``results_dir``) or committed (``committed_runs``, :mod:`intruders.store.committed`; for the
ladder and the slab study also the committed datasets, ``committed_datasets``: the ladder's
whole, the slab study's run by run), and the CPU the rest will take:

- a release: the mean ``cpu_s`` of the made or committed runs of the same model and scene (and of
  the runs behind the committed datasets, which record theirs), else of the model's
  other scenes, else the particle-steps estimate of :mod:`intruders.schedule.cluster` (its engine
  rate, no margin, every run to ``t_max``: runs stopped at rest have taken a third of it);
- a bed (prepare + relax, for each (bed model, seed) a run to make needs and neither the results
  nor the committed beds, ``committed_beds``, hold): the mean of the model's measured beds, made or
  committed (``poured.json``, ``bed_state.json``), else unmeasured.

Measured CPU depends on what ran beside a job (two single-rank jobs on two cores are slower than
one alone) and on the machine (a run records its ``host_cpu``; one machine here ran a core at half
another's speed, docs/benchmarks.md): an estimate to plan with, not a benchmark.
"""

from __future__ import annotations

import argparse
import json
from collections.abc import Iterable
from dataclasses import dataclass, field
from pathlib import Path
from statistics import fmean
from typing import Any

from intruders.config import read_study_config, resolve_config
from intruders.files import netcdf_attrs
from intruders.kernel.restart import restart_root
from intruders.layout import Layout
from intruders.schedule.cluster import estimate_cpu_s
from intruders.store.committed import restored, stand_ins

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


@dataclass
class Plan:
    """The runs asked for, where each already is, and what the rest costs (CPU s)."""

    wanted: dict[str, list[Run]] = field(default_factory=dict)  # by study key
    made: dict[Run, Path] = field(default_factory=dict)
    committed: dict[Run, Path] = field(default_factory=dict)
    #: by study key: runs a committed dataset stands in for there (the ladder, the slab study)
    stand_in: dict[str, set[Run]] = field(default_factory=dict)
    release_cpu: dict[Run, tuple[float, str]] = field(default_factory=dict)
    beds: dict[tuple[str, int], tuple[float | None, str]] = field(default_factory=dict)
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
        lines = ["| study | model | runs asked | made | committed | to make | of them resuming "
                 "| CPU s to make | from |", "|" + " --- |" * 9]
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
                lines.append(f"| {key} | {model} | {len(mine)} | {made} | {held} | {len(todo)} "
                             f"| {resuming} | {cpu:.0f} | {sources} |")
        release = sum(self.release_cpu[r][0] for r in self.to_make())
        bed_cpu = [c for c, _ in self.beds.values() if c is not None]
        unmeasured = [f"{m} seed {s}" for (m, s), (c, _) in self.beds.items() if c is None]
        resuming = (f" {len(self.in_flight)} of them resume from a restart (at "
                    + ", ".join(f"{t:.3g}" for t in self.in_flight.values())
                    + " s simulated), priced whole." if self.in_flight else "")
        lines += ["", f"Releases to make: {len(self.to_make())}, about {release:.0f} CPU s."
                  + resuming,
                  f"Beds to make: {len(self.beds)}, about {sum(bed_cpu):.0f} CPU s"
                  + (f" plus {len(unmeasured)} unmeasured ({', '.join(unmeasured)})"
                     if unmeasured else "") + "."]
        lines += [f"Not restored: {line}" for line in self.other_engine]
        return "\n".join(lines) + "\n"


def _same_numerics(models: dict[str, Any], model: str, measured: set[str]) -> str | None:
    """A measured model whose runs cost what this one's will: the same step, cell and beds (a
    physics lever such as a friction or a mass changes the cost per step little; the step, the
    cell and the grains set it)."""
    mine = models[model]
    for other in sorted(measured):
        theirs = models.get(other)
        if theirs is not None and other != model and (
                theirs.time_step_s, theirs.container, theirs.bed_model, theirs.dimension) == (
                mine.time_step_s, mine.container, mine.bed_model, mine.dimension):
            return other
    return None


def plan(config: dict[str, Any], keys: Iterable[str], results: str | Path | None = None,
         committed: str | Path | None = None) -> Plan:
    """The plan of the studies ``keys`` (config section names, ``study`` for the default)."""
    study = resolve_config(config, check_engine=False)
    layout = Layout(str(results)) if results else Layout.of(config)
    (held_runs, _, runs_elsewhere), (kept_beds, _, beds_elsewhere) = restored(
        config, study, committed)
    out = Plan(committed=held_runs, other_engine=runs_elsewhere + beds_elsewhere)
    for key in keys:
        if key == "study":
            runs = {m: study.default_runs(m) for m in study.models_in_use}
        elif key in study.sections:
            runs = study.study_runs(key)
        else:
            raise SystemExit(f"no study {key!r} configured (study, {', '.join(study.sections)})")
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
            out.release_cpu[run] = (fmean(kin), f"measured on {sibling} (same step, cell and "
                                                f"beds; mean of {len(kin)})")
        else:
            out.release_cpu[run] = (estimate_cpu_s("release", study.models[model],
                                                   study.scenes[scene]),
                                    "estimate (to t_max at the cluster's rate: high)")
    for model, _, seed in out.to_make():
        owner = study.models[model].bed_model
        bed_dir = layout.beds_dir(owner)
        if (owner, seed) in out.beds or (owner, seed) in kept_beds or (
                bed_dir / f"seed{seed}" / "relaxed.data").exists():
            continue
        made = [*sorted(bed_dir.glob("seed*")),
                *(folder for (m, _), folder in sorted(kept_beds.items()) if m == owner)]
        cpus = [c for d in made if (c := _cpu_of_bed(d)) is not None]
        out.beds[(owner, seed)] = ((fmean(cpus), f"measured (mean of {len(cpus)})") if cpus
                                   else (None, "unmeasured"))
    return out


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("studies", nargs="+", help="config sections (study: the default study)")
    parser.add_argument("--configfile", default="config.yaml")
    parser.add_argument("--results", help="the results folder (default: results_dir)")
    parser.add_argument("--committed", help="the committed runs (default: committed_runs)")
    args = parser.parse_args(argv)
    config = read_study_config(args.configfile)
    print(plan(config, args.studies, args.results, args.committed).markdown(), end="")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
