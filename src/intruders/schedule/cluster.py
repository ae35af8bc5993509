"""What each LAMMPS job asks a cluster for: MPI ranks, wall time, memory.

The LAMMPS rules (``prepare_bed``, ``relax``, ``release``) take their
``resources`` from here; the light rules take the profile's ``default-resources``.

- **tasks** (MPI ranks): one for 2D models; a 3D model gets one rank per ``particles_per_task``
  particles of its largest job (grains plus the intruders' clump spheres), at most ``max_tasks``
  and at most one per ``SLICE_DIAMETERS`` largest grain diameters of the cell's width (the ranks
  split the width only, :func:`intruders.kernel.lammps_input.preamble_commands`: a thinner slice
  is mostly ghost grains, and more ranks buy little).
  ``cluster.tasks`` in the config names a model's count outright.  More than one rank also sets
  ``mpi`` (the launcher, ``srun``), so the job runs as ``srun -n <tasks> python <script>``
  (:mod:`intruders.kernel.parallel`); off a cluster the same job runs on one rank.
- **runtime** (minutes) and **mem_mb**: measured where the workflow has measured them (the
  ``benchmark:`` files under ``<results>/benchmarks/<model>/<rule>/``, largest of the same scene
  or of the rule): ``MEASURED_MARGIN`` times the slowest wall time, and for memory the larger of
  that margin on the largest resident size and the estimate below.  Otherwise estimated:
  particle-steps of the job over the engine rate measured here (``docs/benchmarks.md``: 4.3 M
  particle-steps per CPU s for a 2D release with rolling resistance; 3D at 2 M, the dense slab of
  docs/benchmarks.md, below the paper model's 9.9 M on a small bed), on ``tasks`` ranks at
  ``MPI_EFFICIENCY``, times ``ESTIMATE_MARGIN``.  Each retry (``attempt``) asks for that much
  more again, so a job killed for time or memory comes back bigger.
"""

from __future__ import annotations

import csv
import math
from collections.abc import Callable
from dataclasses import dataclass, field
from functools import cached_property
from pathlib import Path
from typing import Any

from intruders.config import read_study_config, resolve_config
from intruders.figures.tables import markdown_table
from intruders.kernel.clumps import cylinder_clump
from intruders.layout import DEFAULT_RESULTS, Layout
from intruders.models import Model
from intruders.simulate.bed import band_capacity

RATE_2D = 4.3e6  # particle-steps per CPU s, 2D release, rolling resistance (docs/benchmarks.md)
RATE_3D = 2.0e6  # particle-steps per CPU s, a dense 3D slab (docs/benchmarks.md; paper: 9.9 M)
MPI_EFFICIENCY = 0.7  # parallel efficiency assumed per rank beyond the first
ESTIMATE_MARGIN = 3.0  # asked / estimated wall time
MEASURED_MARGIN = 2.0  # asked / slowest measured wall time and largest measured memory
STARTUP_MIN = 5  # minutes for Python, the engine and Snakemake to start a job
MIN_RUNTIME_MIN = 10
BASE_MEM_MB = 400  # one rank: Python, numpy, xarray, the engine
MEM_PER_PARTICLE_MB = 0.005  # atoms, contact history, neighbour lists (generous)
PARTICLES_PER_TASK = 20_000
MAX_TASKS = 64
#: the narrowest slice of the cell's width one rank gets, in largest grain diameters
SLICE_DIAMETERS = 4


@dataclass(frozen=True)
class Job:
    """One LAMMPS job's size: particles and time steps."""

    particles: int
    steps: int

    @property
    def particle_steps(self) -> float:
        return float(self.particles) * self.steps


def intruder_particles(model: Model, scene: Any) -> int:
    """Particles a scene's intruders add: one each in 2D, a clump of spheres each in 3D."""
    if model.dimension == 2:
        return len(scene.intruders)
    return sum(len(cylinder_clump(i.radius_m, i.length_m, model.shell.lattice_spacing_m,
                                  model.shell.filled)) for i in scene.intruders)


def pour_batches(model: Model) -> int:
    """Batches pouring takes, about: grains over what one insertion band holds (as ``pour_bed``)."""
    b = model.bed
    per_batch = max(1.0, b.batch_area_fraction * band_capacity(model, b.batch_band_height_m))
    return min(b.max_batches, math.ceil(1.3 * model.target_grain_count() / per_batch))


def job_size(rule: str, model: Model, scene: Any = None) -> Job:
    """Particles and steps of a job; relax counts every chunk it may run (``max_chunks``)."""
    grains = model.target_grain_count()
    if rule == "prepare_bed":
        # the bed grows batch by batch: on average about half of it is in the box
        steps = pour_batches(model) * model.steps(model.bed.batch_settle_s)
        return Job(math.ceil(0.6 * grains), steps)
    if rule == "relax":
        return Job(grains, model.relax.max_chunks * model.steps(model.relax.chunk_s))
    if rule == "release":
        extra = intruder_particles(model, scene) if scene is not None else 0
        return Job(grains + extra, model.steps(model.release.t_max_s))
    raise ValueError(f"no size for rule {rule!r}")


def estimate_cpu_s(rule: str, model: Model, scene: Any = None) -> float:
    """CPU s of a job on one rank: its particle-steps at the engine rate measured here, no
    margin (a release counted to ``t_max``: one stopped at rest takes less)."""
    rate = RATE_2D if model.dimension == 2 else RATE_3D
    return job_size(rule, model, scene).particle_steps / rate


def largest_job(model: Model, scenes: list[Any]) -> int:
    """Particles of a model's largest job (its fullest release, or its bed)."""
    return max([model.target_grain_count()]
               + [job_size("release", model, s).particles for s in scenes])


def read_benchmarks(paths: list[Path]) -> tuple[float, float] | None:
    """Slowest wall time (s) and largest resident memory (MB) over Snakemake benchmark files."""
    seconds, rss = [], []
    for path in paths:
        try:
            with path.open() as handle:
                for row in csv.DictReader(handle, delimiter="\t"):
                    seconds.append(float(row["s"]))
                    if row.get("max_rss") not in (None, "", "NA", "-"):
                        rss.append(float(row["max_rss"]))
        except (OSError, KeyError, ValueError):
            continue
    if not seconds:
        return None
    return max(seconds), max(rss, default=0.0)


@dataclass
class Sizing:
    """Cluster resources of the LAMMPS jobs of a resolved config
    (``intruders.config.ResolvedConfig``)."""

    study: Any
    results: Path = Path(DEFAULT_RESULTS)
    tasks_by_model: dict[str, int] = field(default_factory=dict)
    particles_per_task: int = PARTICLES_PER_TASK
    max_tasks: int = MAX_TASKS

    @classmethod
    def from_config(cls, study: Any, config: dict[str, Any]) -> Sizing:
        section = config.get("cluster") or {}
        return cls(study, Path(Layout.of(config).root),
                   dict(section.get("tasks") or {}),
                   int(section.get("particles_per_task", PARTICLES_PER_TASK)),
                   int(section.get("max_tasks", MAX_TASKS)))

    @cached_property
    def _scenes(self) -> list[Any]:
        return list(self.study.scenes.values())

    def tasks(self, model_name: str) -> int:
        """MPI ranks of every LAMMPS job of a model."""
        if model_name in self.tasks_by_model:
            return int(self.tasks_by_model[model_name])
        model = self.study.models[model_name]
        if model.dimension == 2:
            return 1
        particles = largest_job(model, self._scenes)
        slices = math.floor(model.container.width_m
                            / (SLICE_DIAMETERS * 2 * model.bed.radius_max_m))
        return max(1, min(self.max_tasks, slices, math.ceil(particles / self.particles_per_task)))

    def estimate_minutes(self, rule: str, model: Model, scene: Any, tasks: int) -> float:
        speedup = 1 + MPI_EFFICIENCY * (tasks - 1)
        return ESTIMATE_MARGIN * estimate_cpu_s(rule, model, scene) / speedup / 60

    def estimate_mem_mb(self, rule: str, model: Model, scene: Any, tasks: int) -> float:
        return BASE_MEM_MB * tasks + MEM_PER_PARTICLE_MB * job_size(rule, model, scene).particles

    def measured(self, rule: str, model_name: str, scene: str | None) -> tuple[float, float] | None:
        """From ``<results>/benchmarks/<model>/<rule>/``: the same scene's files, else all of
        them."""
        root = Layout(str(self.results)).benchmarks_dir(model_name, rule)
        if scene is not None and (root / scene).is_dir():
            found = read_benchmarks(sorted((root / scene).glob("*.tsv")))
            if found:
                return found
        return read_benchmarks(sorted(root.rglob("*.tsv"))) if root.is_dir() else None

    def resources(self, rule: str, model_name: str, scene_name: str | None = None,
                  attempt: int = 1) -> dict[str, Any]:
        """``tasks``, ``mpi``, ``runtime`` (min) and ``mem_mb`` of one job (a stability or
        sensitivity point is a model like any other)."""
        model = self.study.models[model_name]
        scene = self.study.scenes.get(scene_name) if scene_name else None
        tasks = self.tasks(model_name)
        minutes = self.estimate_minutes(rule, model, scene, tasks)
        mem = self.estimate_mem_mb(rule, model, scene, tasks)
        measured = self.measured(rule, model_name, scene_name)
        if measured is not None:
            seconds, rss = measured
            minutes = MEASURED_MARGIN * seconds / 60
            mem = max(mem, MEASURED_MARGIN * rss)
        runtime = max(MIN_RUNTIME_MIN, math.ceil(minutes) + STARTUP_MIN) * attempt
        return {"tasks": tasks, "mpi": "srun" if tasks > 1 else "",
                "runtime": int(runtime), "mem_mb": int(math.ceil(mem / 100) * 100 * attempt)}

    def rule_resources(self, rule: str) -> dict[str, Callable[[Any, int], Any]]:
        """A LAMMPS rule's ``resources:``, each called by Snakemake with a job's wildcards and its
        ``attempt``: :meth:`resources` of that job, growing with each retry."""

        def resource(key: str) -> Callable[[Any, int], Any]:
            return lambda wildcards, attempt: self.resources(
                rule, wildcards.model, wildcards.get("scene"), attempt)[key]

        return {key: resource(key) for key in ("tasks", "mpi", "runtime", "mem_mb")}


def table(config: dict[str, Any], models: list[str] | None = None) -> str:
    """Markdown: what each LAMMPS job of each model asks for (first attempt), and why."""
    study = resolve_config(config, check_engine=False)
    sizing = Sizing.from_config(study, config)
    rows = []
    scene = next(iter(study.scenes.values()), None)
    for name in models or list(study.models_in_use):
        model = study.models[name]
        for rule in ("prepare_bed", "relax", "release"):
            job_scene = scene.name if rule == "release" and scene else None
            size = job_size(rule, model, study.scenes.get(job_scene) if job_scene else None)
            res = sizing.resources(rule, name, job_scene)
            source = "measured" if sizing.measured(rule, name, job_scene) else "estimate"
            label = f"release ({job_scene})" if job_scene else rule
            rows.append((name, label, size.particles, size.steps, res["tasks"], res["runtime"],
                         res["mem_mb"], source))
    header = ["model", "rule", "particles", "steps", "tasks", "runtime (min)", "mem_mb", "from"]
    return "\n".join(markdown_table(header, rows, short_rule=True)) + "\n"


def main(argv: list[str] | None = None) -> int:
    import argparse  # noqa: PLC0415  (the command line only)


    parser = argparse.ArgumentParser(description="What the LAMMPS jobs ask a cluster for.")
    parser.add_argument("--configfile", default="config.yaml")
    parser.add_argument("models", nargs="*", help="models (default: the study's)")
    args = parser.parse_args(argv)
    config = read_study_config(args.configfile)
    print(table(config, args.models or None), end="")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
