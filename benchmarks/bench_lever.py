"""Benchmark (on demand, not a test): one lever against its baseline, as a ratio.

This machine's throughput drifts by a quarter between runs under load, so absolute times say
little; here baseline and lever run back to back in one invocation, alternating
(A B A B ...), each the same simulated duration of the same release on the same bed, and the
report is the ratio of their CPU per simulated second (median over the pairs, and each pair's).

Levers:
* ``--set KEY=VALUE`` (repeatable): the lever is the model with these keys changed
  (``contact.youngs_modulus_Pa=5e6``, ``steps_per_contact=8``), e.g. a softer or coarser rung;
* ``--lever-model NAME --lever-bed PATH``: the lever is another model on a bed of its own (a
  rung whose grains differ, so that it cannot release on the baseline's bed);
* ``--spin-integral``: the baseline adds back the per-step spin integral that 3D releases no
  longer run (``fix ave/time 1 1 1`` of each clump's mean spin, which makes LAMMPS compute the
  virial every step); the lever is the release as it is (theta from marker atoms).

Usage: python benchmarks/bench_lever.py --model slab_coarse_wide --scene twins
       --bed inputs/beds/slab_coarse_wide/seed2/relaxed.data --duration 0.01 --pairs 3
       (--spin-integral | --set contact.youngs_modulus_Pa=5e6 ...
        | --lever-model slab_coarser_wide_E5M_s8 --lever-bed results/slab_coarser_wide/...)
"""

from __future__ import annotations

import argparse
import copy
import json
import statistics
import tempfile
import time
from pathlib import Path
from typing import Any

import yaml

from intruders.config import read_study_config, resolve_config
from intruders.kernel import lammps_input
from intruders.simulate import release

ROOT = Path(__file__).resolve().parents[1]


def _with_spin_integral(model: Any, count: int) -> list[str]:
    """The observer commands plus the per-step spin integral of the earlier 3D releases."""
    commands = lammps_input.intruder_observer_commands(model, count)
    names = " ".join(f"c_spin_{k}" for k in range(count))
    return commands + [f"fix mean_spin all ave/time 1 1 1 {names} ave running"]


def _value(text: str) -> Any:
    """A ``--set`` value: a number where it reads as one (YAML takes ``5e6`` for a string)."""
    for kind in (int, float):
        try:
            return kind(text)
        except ValueError:
            pass
    return yaml.safe_load(text)


def _model(config: dict[str, Any], name: str, changes: list[str], duration_s: float) -> Any:
    config = copy.deepcopy(config)
    entry = config["models"][name]
    for change in changes:
        key, value = change.split("=", 1)
        *path, leaf = key.split(".")
        section = entry
        for part in path:
            section = section.setdefault(part, {})
        section[leaf] = _value(value)
    entry.setdefault("release", {}).update(t_max_s=duration_s, stop_at_rest=False)
    entry["restart"] = {"interval_s": None}
    return resolve_config(config, check_engine=False), name


def _timed(study: Any, name: str, scene: str, bed: Path, spin_integral: bool) -> dict[str, float]:
    observers = release.intruder_observer_commands
    if spin_integral:
        release.intruder_observer_commands = _with_spin_integral
    try:
        with tempfile.TemporaryDirectory() as tmp:
            start = time.process_time()
            attrs = release.release_run(study.models[name], study.scenes[scene], 1, bed,
                                        Path(tmp) / "run.nc", restarts=False)
            cpu = time.process_time() - start
    finally:
        release.intruder_observer_commands = observers
    simulated = attrs["steps"] * study.models[name].time_step_s
    return {"cpu_s": cpu, "steps": attrs["steps"], "cpu_per_simulated_s": cpu / simulated}


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--model", default="slab_coarse_wide")
    parser.add_argument("--scene", default="twins")
    parser.add_argument("--bed", type=Path, required=True)
    parser.add_argument("--duration", type=float, default=0.01)
    parser.add_argument("--pairs", type=int, default=3)
    parser.add_argument("--set", action="append", default=[], dest="changes")
    parser.add_argument("--lever-model", help="the lever is this model, on --lever-bed")
    parser.add_argument("--lever-bed", type=Path)
    parser.add_argument("--spin-integral", action="store_true")
    parser.add_argument("--configfile", type=Path, default=ROOT / "config.yaml")
    args = parser.parse_args()
    if not args.changes and not args.spin_integral and not args.lever_model:
        raise SystemExit("name a lever: --set KEY=VALUE, --lever-model or --spin-integral")
    if bool(args.lever_model) != bool(args.lever_bed):
        raise SystemExit("--lever-model and --lever-bed go together")
    config = read_study_config(args.configfile, ROOT)
    base = _model(config, args.model, [], args.duration)
    lever = _model(config, args.lever_model or args.model, args.changes, args.duration)
    lever_bed = args.lever_bed or args.bed
    pairs = []
    for _ in range(args.pairs):
        a = _timed(*base, args.scene, args.bed, spin_integral=args.spin_integral)
        b = _timed(*lever, args.scene, lever_bed, spin_integral=False)
        pairs.append({"baseline": a, "lever": b,
                      "ratio": a["cpu_per_simulated_s"] / b["cpu_per_simulated_s"]})
    print(json.dumps({"model": args.model, "scene": args.scene, "bed": str(args.bed),
                      "lever": [*([f"model {args.lever_model} on {lever_bed}"]
                                  if args.lever_model else []), *args.changes]
                      or ["theta from markers, no per-step spin fix"],
                      "duration_s": args.duration,
                      "ratio_median": statistics.median(p["ratio"] for p in pairs),
                      "pairs": pairs}, indent=2))


if __name__ == "__main__":
    main()
