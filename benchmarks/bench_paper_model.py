"""Benchmark (on demand): cost per particle-step of the paper's model, and the full-run estimate.

The paper's model: 3D spheres (radius 1-3.25 mm, 14 kg/m^3) in the 47.5 x 5.3 cm cell, ~1e5
grains, Hertz contacts with E = 5 GPa, e = 0.1, nu = 2/7, mu = 0.5, dt = 5.6e-7 s; intruders are
rigid bodies of 1 mm spheres on a 1 mm lattice.  A full run cannot be afforded here, so this pours a
small dense 3D bed with the same grains and contact law, times a segment at the paper's step (the
bed alone, and a release of one intruder as a rigid shell of 1 mm spheres through the workflow's
own ``release_run``), and extrapolates linearly in particles and steps (the engine's cost per
particle-step is flat once the bed is dense).
Usage: python benchmarks/bench_paper_model.py [--steps 2000]
"""

from __future__ import annotations

import argparse
import json
import tempfile
import time
from pathlib import Path

from intruders.kernel.clumps import cylinder_clump
from intruders.kernel.lammps_input import interaction_commands, read_bed_commands
from intruders.kernel.simulation import Simulation
from intruders.kernel.step_bounds import step_bounds
from intruders.models import model_from_dict
from intruders.scenes import expand_scenes
from intruders.simulate.bed import pour_bed
from intruders.simulate.release import release_run

PAPER = {"dimension": 3, "time_step_s": 5.6e-7,
         "contact": {"youngs_modulus_Pa": 5.0e9, "restitution": 0.1,
                     "poisson_ratio": 2.0 / 7.0, "friction": 0.5}}


def paper_grain_count(fill_height_m: float = 0.31) -> int:
    model = model_from_dict("paper", {**PAPER, "bed": {"fill_height_m": fill_height_m}})
    return model.target_grain_count()


def shell_atoms_per_intruder(radius_m: float = 0.0375, length_m: float = 0.052,
                             spacing_m: float = 0.001) -> int:
    """Spheres of the shell clump (:mod:`intruders.kernel.clumps`) of the paper's cylinder."""
    return len(cylinder_clump(radius_m, length_m, spacing_m))


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--steps", type=int, default=2000)
    args = parser.parse_args()
    # a small bed of the paper's grains, poured with a stable step, then timed at the paper's
    small = model_from_dict("paper_small", {
        "dimension": 3, "time_step_s": 5.0e-7,
        "container": {"width_m": 0.10, "height_m": 0.2, "thickness_m": 0.053},
        "bed": {"fill_height_m": 0.05, "batch_band_height_m": 0.05, "batch_settle_s": 0.15},
        "contact": {"youngs_modulus_Pa": 5.0e7}})
    with tempfile.TemporaryDirectory() as tmp:
        bed = Path(tmp) / "bed.data"
        state = pour_bed(small, 1, bed, Path(tmp) / "bed.json", Path(tmp) / "pour.log")
        paper_small = model_from_dict("paper_small", {**PAPER, "container": {
            "width_m": 0.10, "height_m": 0.2, "thickness_m": 0.053}})
        with Simulation(Path(tmp) / "segment.log") as sim:
            sim.commands(read_bed_commands(paper_small, str(bed))
                         + interaction_commands(paper_small))
            sim.run(100)
            start = time.process_time()
            sim.run(args.steps)
            cpu = time.process_time() - start
            atoms = sim.natoms
        # the release path: one intruder (a 1 mm shell) at the wall, for the same steps
        releasing = model_from_dict("paper_small", {
            **PAPER, "enforce_step_bound": False,
            "container": {"width_m": 0.10, "height_m": 0.2, "thickness_m": 0.053},
            "release": {"t_max_s": args.steps * 5.6e-7, "sample_interval_s": 100 * 5.6e-7,
                        "stop_at_rest": False, "snapshot_times_s": []},
            "shell": {"lattice_spacing_m": 0.001}})
        single = expand_scenes("single", {"kind": "single", "x0_m": 0.0})[0]
        attrs = release_run(releasing, single, 1, bed, Path(tmp) / "release.nc",
                            Path(tmp) / "release.log", enforce_step_bound=False)
    rate = atoms * args.steps / cpu
    release_rate = attrs["particles"] * attrs["steps"] / attrs["engine_cpu_s"]
    grains = paper_grain_count()
    intruder_atoms = 2 * shell_atoms_per_intruder()
    release_steps = round(0.62 / 5.6e-7)
    particles = grains + intruder_atoms
    release_cpu_s = particles * release_steps / min(rate, release_rate)
    pour_steps = round(1.5 / 5.6e-7)  # about 1.5 s of pouring and settling, as here
    bed_cpu_s = grains / 2 * pour_steps / rate  # the bed grows from empty: half on average
    runs_per_study = 11 * 10  # the paper's scenes x 10 seeds; beds are shared by scenes
    report = {
        "measured": {"atoms": atoms, "steps": args.steps, "cpu_s": cpu,
                     "particle_steps_per_cpu_s": rate, "pour_state": state.status,
                     "release_particles": attrs["particles"], "release_steps": attrs["steps"],
                     "release_engine_cpu_s": attrs["engine_cpu_s"],
                     "release_cpu_s": attrs["cpu_s"], "release_status": attrs["status"],
                     "release_particle_steps_per_cpu_s": release_rate},
        "paper_model": {
            "grains": grains, "intruder_shell_atoms_twins": intruder_atoms,
            "release_steps": release_steps, "step_verdict": step_bounds(
                model_from_dict("paper", PAPER)).verdict,
            "release_cpu_hours": release_cpu_s / 3600, "bed_cpu_hours": bed_cpu_s / 3600,
            "study_cpu_hours": (runs_per_study * release_cpu_s + 10 * bed_cpu_s) / 3600,
        },
    }
    print(json.dumps(report, indent=2))


if __name__ == "__main__":
    main()
