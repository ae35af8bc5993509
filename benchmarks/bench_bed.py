"""Benchmark (on demand, not a test): prepare and relax one bed of a model, with its statistics.

Runs the workflow's own code (:func:`intruders.simulate.bed.prepare_bed`, then
:func:`intruders.simulate.bed.relax_bed`) on one MPI rank, in-process, and reports the CPU seconds
of each stage (LAMMPS's and the whole process's), the grain count, the packing fraction, the free
surface's mean height and spread across the width, and the radius distribution.  The bed is
written where the workflow keeps it (``results/<model>/beds/seed<seed>/``, or ``--out``), so it
can be released on.

Usage: python benchmarks/bench_bed.py [--model slab_coarse] [--seed 1] [--out DIR]
       [--set bed.fall_friction=0.1 ...]   (overrides of the model's keys, for exploration)
"""

from __future__ import annotations

import argparse
import json
import time
from pathlib import Path

import yaml

from intruders.config import read_study_config, resolve_config
from intruders.simulate.bed import prepare_bed, relax_bed

ROOT = Path(__file__).resolve().parents[1]

REPORTED = ("status", "grain_count", "packing_fraction", "surface_height_m",
            "surface_height_std_m", "surface_height_min_m", "surface_height_max_m",
            "radius_mean_m", "radius_std_m", "radius_min_m", "radius_p10_m", "radius_p50_m",
            "radius_p90_m", "radius_max_m", "time_s", "steps", "chunks", "rms_speed_m_s",
            "lattice_top_m", "fall_time_step_s")


def _override(config: dict, model: str, setting: str) -> None:
    """Apply ``section.key=value`` (YAML value) to the model's config."""
    dotted, _, raw = setting.partition("=")
    section, _, key = dotted.partition(".")
    config["models"][model].setdefault(section, {})[key] = yaml.safe_load(raw)


def bed_benchmark(model_name: str, seed: int, out: Path | None,
                  settings: list[str]) -> dict:
    config = read_study_config(ROOT / "config.yaml", ROOT)
    for setting in settings:
        _override(config, model_name, setting)
    study = resolve_config(config, check_engine=False)
    model = study.models[model_name]
    out = out or ROOT / "results" / model_name / "beds" / f"seed{seed}"
    out.mkdir(parents=True, exist_ok=True)
    report: dict = {"model": model_name, "seed": seed, "method": model.bed.method,
                    "settings": settings, "time_step_s": model.time_step_s, "out": str(out)}
    start = time.process_time()
    poured = prepare_bed(model, seed, out / "poured.data", out / "poured.json",
                         log_path=out / "prepare_bed.log")
    middle = time.process_time()
    relaxed = relax_bed(model, seed, out / "poured.data", out / "relaxed.data",
                        out / "bed_state.json", out / "relax_chunks",
                        log_path=out / "relax.log", restarts=False)
    end = time.process_time()
    report["prepare"] = {"engine_cpu_s": poured.cpu_s, "process_cpu_s": middle - start,
                         **{k: getattr(poured, k) for k in REPORTED}}
    report["relax"] = {"engine_cpu_s": relaxed.cpu_s, "process_cpu_s": end - middle,
                       **{k: getattr(relaxed, k) for k in REPORTED}}
    report["total_process_cpu_s"] = end - start
    return report


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--model", default="slab_coarse")
    parser.add_argument("--seed", type=int, default=1)
    parser.add_argument("--out", type=Path, default=None)
    parser.add_argument("--set", dest="settings", action="append", default=[])
    args = parser.parse_args()
    report = bed_benchmark(args.model, args.seed, args.out, args.settings)
    print(json.dumps(report, indent=2))
    (Path(report["out"]) / "bench_bed.json").write_text(json.dumps(report, indent=2) + "\n")


if __name__ == "__main__":
    main()
