"""Benchmark (on demand, not a test): release throughput beside a granular reference run.

Reports, in one invocation and on one core each:
* the release of a scene on a relaxed bed of a model: particle-steps per second of CPU, and the
  share of the process's CPU spent outside LAMMPS (Python sampling, checks, I/O);
* a granular chute flow in the spirit of LAMMPS's bench/in.chute (Hookean contacts with history,
  about 32k monodisperse spheres on an inclined rough floor, LJ units): the anchor of what a
  well-tuned granular run reaches on this machine.

With ``--timer``, every sampling chunk ends with LAMMPS's timer breakdown (each ``run`` keeps
its ``post`` output, otherwise identical) and the report sums it per section: where the
release's time goes (Pair, Neigh, Comm, Output, Modify, Other).

On MPI ranks (``mpirun -n 2 python benchmarks/bench_release.py ...``) LAMMPS splits the
particles among them; the report (rank 0's) adds the wall time, the number to compare between
rank counts; the CPU figures are summed over the ranks.

Usage: python benchmarks/bench_release.py [--model 2d] [--scene twins] [--duration 0.05]
       [--bed results/2d/beds/seed1/relaxed.data] [--timer]
"""

from __future__ import annotations

import argparse
import json
import re
import tempfile
import time
from pathlib import Path

from intruders.config import read_study_config, resolve_config
from intruders.kernel import parallel, simulation
from intruders.kernel.simulation import Simulation
from intruders.simulate.release import release_run

#: a row of LAMMPS's timer breakdown: section, min, avg, max, %varavg, %total
TIMER_ROW = re.compile(r"^(Pair|Neigh|Comm|Output|Modify|Other)\s*\|\s*(\S*)\s*\|\s*(\S+)")

ROOT = Path(__file__).resolve().parents[1]


def chute_reference(steps: int = 1000) -> dict[str, float]:
    """A chute-like reference: fcc-packed spheres flowing down a 26 degree incline."""
    commands = [
        "units lj", "atom_style sphere", "boundary p p fm", "newton off",
        "comm_modify vel yes",
        "lattice fcc 1.0", "region box block 0 20 0 20 0 30", "create_box 1 box",
        "region fill block 0 20 0 20 0 20", "create_atoms 1 region fill",
        "set type 1 diameter 1.0 density 1.9099",
        "velocity all create 0.1 4928459 loop geom",
        "pair_style gran/hooke/history 2000.0 NULL 50.0 NULL 0.5 0",
        "pair_coeff * *",
        "neighbor 0.2 bin", "neigh_modify delay 0 every 1 check yes",
        "timestep 0.0001",
        "fix integrate all nve/sphere",
        "fix gravity all gravity 1.0 chute 26.0",
        "fix floor all wall/gran hooke/history 2000.0 NULL 50.0 NULL 0.5 0 zplane 0.0 NULL",
        "thermo 1000",
        f"run {steps // 2}",
    ]
    with Simulation() as sim:
        sim.commands(commands)
        atoms = sim.natoms
        before = sim.engine_cpu_s
        sim.commands([f"run {steps} pre no post no"])
        cpu = sim.engine_cpu_s - before
    return {"atoms": atoms, "steps": steps, "cpu_s": cpu,
            "particle_steps_per_s": atoms * steps / cpu}


def timer_shares(log_text: str) -> dict[str, float]:
    """Each timer section's share of the summed breakdowns in a LAMMPS log."""
    totals: dict[str, float] = {}
    for line in log_text.splitlines():
        match = TIMER_ROW.match(line)
        if match:
            totals[match[1]] = totals.get(match[1], 0.0) + float(match[3])
    whole = sum(totals.values()) or 1.0
    return {section: seconds / whole for section, seconds in totals.items()}


def release_benchmark(model_name: str, scene_name: str, duration_s: float,
                      bed: Path | None, timer: bool = False) -> dict[str, float]:
    """Time a short release (real workflow code) on a relaxed bed."""
    config = read_study_config(ROOT / "config.yaml", ROOT)
    config["models"][model_name].setdefault("release", {}).update(
        t_max_s=duration_s, stop_at_rest=False)
    study = resolve_config(config, check_engine=False)
    model, scene = study.models[model_name], study.scenes[scene_name]
    if bed is None or not bed.exists():
        raise SystemExit(f"no relaxed bed at {bed}: run `snakemake --cores 2` first, or pass --bed")
    if timer:  # every chunk a full ``run``: its timer breakdown goes to the log
        simulation.run_command = lambda steps, first: f"run {steps}"
    with tempfile.TemporaryDirectory() as tmp:
        start, wall = time.process_time(), time.perf_counter()
        attrs = release_run(model, scene, 1, bed, Path(tmp) / "run.nc", Path(tmp) / "run.log")
        total, wall = time.process_time() - start, time.perf_counter() - wall
        total = parallel.total(total)  # every rank's CPU, as the engine's own figure
        shares = timer_shares((Path(tmp) / "run.log").read_text()) if timer else {}
    engine = attrs["engine_cpu_s"]
    return {**{f"share_{k.lower()}": round(v, 4) for k, v in shares.items()},
        "model": model_name, "scene": scene_name, "particles": attrs["particles"],
        "steps": attrs["steps"], "ranks": parallel.size(), "wall_s": wall,
        "engine_cpu_s": engine, "process_cpu_s": total,
        "particle_steps_per_s": attrs["particles"] * attrs["steps"] / engine,
        "share_outside_lammps": 1.0 - engine / total,
    }


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--model", default="2d")
    parser.add_argument("--scene", default="twins")
    parser.add_argument("--duration", type=float, default=0.05)
    parser.add_argument("--bed", type=Path, default=None)
    parser.add_argument("--chute-steps", type=int, default=1000)
    parser.add_argument("--timer", action="store_true",
                        help="sum LAMMPS's timer breakdown over the release's chunks")
    args = parser.parse_args()
    bed = args.bed or ROOT / f"results/{args.model}/beds/seed1/relaxed.data"
    report = {
        "release": release_benchmark(args.model, args.scene, args.duration, bed,
                                     args.timer),
        "chute_reference": chute_reference(args.chute_steps),
    }
    report["release_over_reference"] = (report["release"]["particle_steps_per_s"]
                                        / report["chute_reference"]["particle_steps_per_s"])
    if parallel.is_root():
        print(json.dumps(report, indent=2))


if __name__ == "__main__":
    main()
