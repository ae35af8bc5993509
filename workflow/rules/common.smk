# Shared set-up: the resolved, checked study and path helpers.

import os
import sys
from pathlib import Path

SRC = str(Path(workflow.basedir) / "src")
sys.path.insert(0, SRC)
# scripts run in their own interpreter (a conda environment with --sdm conda has no pip install
# of this package): they find it here too (set for them, not read from the user: no envvars)
os.environ.update(PYTHONPATH=os.pathsep.join(filter(None, [SRC, os.getenv("PYTHONPATH")])))

from dataclasses import asdict  # noqa: E402
from importlib.util import find_spec  # noqa: E402

from intruders.cluster import Sizing  # noqa: E402

from intruders.committed import mismatch  # noqa: E402
from intruders.config import ConfigError, config_hash, load_study  # noqa: E402
from intruders.files import CorruptInputError  # noqa: E402
from intruders.models import describe, model_dict, model_identity  # noqa: E402

try:
    # the engine's styles are checked where it is importable: under --sdm conda it may live in
    # the jobs' environment only (envs/lammps.yaml), and a missing style stops the first job
    STUDY = load_study(config, check_engine=find_spec("lammps") is not None)
except (ConfigError, CorruptInputError) as error:
    raise SystemExit(f"\n{error}\n")

RESULTS = config.get("results_dir", "results")
SIZING = Sizing.from_config(STUDY, config)
LADDER = STUDY.ladder
SWEEP = config.get("stability", {})
SENSITIVITY_BASE = [STUDY.sensitivity["base_model"]] if STUDY.sensitivity else []
PUBLISH_HASH = config_hash(
    {
        k: config.get(k)
        for k in (
            "models",
            "scenes",
            "ladder",
            "stability",
            "sensitivity",
            "calibration",
            "slab_study",
        )
    }
)


wildcard_constraints:
    model="[A-Za-z0-9_\-]+",
    scene="[A-Za-z0-9_.\-]+",
    seed="[0-9]+",


def res(path):
    """A path under the results directory (``results_dir``), wildcards left as they are."""
    return f"{RESULTS}/{path}"


def runs_of(model):
    """Trajectory files of every (scene, seed) released with a model (study and ladder)."""
    return [
        f"{RESULTS}/{model}/runs/{scene}/seed{seed}.nc" for scene, seed in STUDY.runs_for(model)
    ]


def bed_of(wildcards, name):
    """A file of the relaxed bed a release uses: that of the model's bed model (``bed_from``)."""
    owner = STUDY.models[wildcards.model].bed_model
    return f"{RESULTS}/{owner}/beds/seed{wildcards.seed}/{name}"


def beds_for(models):
    """Relaxed beds that releases of these models use (every checkpoint is listed, so that
    all beds relax in parallel instead of one after another)."""
    owners = sorted({STUDY.models[m].bed_model for m in models})
    return [
        f"{RESULTS}/{owner}/beds/seed{seed}/relaxed.data"
        for owner in owners
        for seed in STUDY.seeds_for_beds(owner)
    ]


BED_PARTS = ("dimension", "time_step_s", "container", "bed", "contact", "relax", "engine")


def model_hash(wildcards):
    """Hash of what makes a model's bed: changing it re-runs the bed (params rerun trigger);
    release settings are left out, so changing them re-runs the releases only."""
    model = model_dict(STUDY.models[wildcards.model])
    return config_hash({part: model[part] for part in BED_PARTS})


def run_hash(wildcards):
    """Hash of the resolved model and scene of a release."""
    model = model_identity(STUDY.models[wildcards.model])
    return config_hash(model, asdict(STUDY.scenes[wildcards.scene]))


def figure_targets(model):
    """The figures a model's study can draw, given which scenes it has."""
    scenes = {scene for scene, _ in STUDY.runs_for(model) if scene in STUDY.study_scenes}
    out = [f"{RESULTS}/{model}/figures/figS1_bed.png", f"{RESULTS}/{model}/report.md"]
    if "twins" in scenes:
        out += [
            f"{RESULTS}/{model}/figures/fig{n}_{q}.png"
            for n, q in (("4", "dx"), ("5", "dz"), ("8", "dtheta"))
        ]
        out += [f"{RESULTS}/{model}/figures/fig3_trajectories.png"]
    if sum(s.startswith("single_x0_") for s in scenes) >= 2:
        out.append(f"{RESULTS}/{model}/figures/x0_sweep.png")
    for scene in ("twins", "quartet_horizontal", "quartet_vertical"):
        if scene in scenes:
            out.append(f"{RESULTS}/{model}/figures/snapshots_{scene}.png")
    return out


def relax_chunk_records(wildcards):
    """Every chunk record of every bed of the model: known only once each relax has run."""
    records = []
    for seed in STUDY.seeds_for_beds(wildcards.model):
        chunk_dir = checkpoints.relax.get(model=wildcards.model, seed=seed).output.chunks
        records += sorted(str(p) for p in Path(chunk_dir).glob("chunk_*.json"))
    return records


def ladder_runs(model):
    return [
        f"{RESULTS}/{model}/runs/{scene}/seed{seed}.nc"
        for scene in LADDER["scenes"]
        for seed in LADDER["seeds"]
    ]


def ladder_benchmarks(model):
    return [
        f"{RESULTS}/benchmarks/{model}/release/{scene}/seed{seed}.tsv"
        for scene in LADDER["scenes"]
        for seed in LADDER["seeds"]
    ]


def ladder_dataset(model):
    """A model's ladder dataset; a committed copy stands in when present (the reference's,
    and those of rungs whose runs are costly: ``ladder.committed_datasets``)."""
    section = config.get("ladder", {})
    committed = dict(section.get("committed_datasets") or {})
    if section.get("reference_dataset"):
        committed[LADDER["reference"]] = section["reference_dataset"]
    path = committed.get(model)
    if path and Path(path).exists():
        why = mismatch(path, STUDY.models[model], STUDY.scenes)
        if why is None:
            return path
        if model not in STALE_INPUTS:  # said once: its runs are planned instead
            STALE_INPUTS.add(model)
            print(f"committed dataset not used for {model}: {why}", file=sys.stderr)
    return f"{RESULTS}/ladder/{model}/dataset.nc"


STALE_INPUTS = set()


def sweep_points():
    from intruders.stability_sweep import point_name

    return [
        point_name(e, k)
        for e in SWEEP.get("youngs_modulus_Pa", [])
        for k in SWEEP.get("steps_per_contact", [])
    ]


COMMITTED_TABLES = {
    "calibration": "studies/calibration/calibration.nc",
    "ladder": (config.get("ladder") or {}).get("table", "studies/ladder/speed_accuracy.nc"),
}


def committed_table(name):
    """A committed study table the claims report cites: [path], or [] where the checkout has
    none."""
    path = COMMITTED_TABLES[name]
    return [path] if Path(path).exists() else []


def calibration_runs():
    """Trajectory files of the calibration: every candidate's scenes and seeds."""
    section = STUDY.calibration
    return [
        res(f"{model}/runs/{scene}/seed{seed}.nc")
        for model, scenes in section.get("candidates", {}).items()
        for scene in scenes
        for seed in section.get("seeds", [])
    ]


def slab_runs():
    """Trajectory files of the slab study: every model's scenes and its own seeds."""
    section = STUDY.slab_study
    return [
        res(f"{model}/runs/{scene}/seed{seed}.nc")
        for model, seeds in section.get("models", {}).items()
        for scene in section.get("scenes", [])
        for seed in seeds
    ]


SLAB_REFERENCE = (STUDY.slab_study.get("reference_2d") or {}).get("dataset", [])


def sensitivity_runs():
    """Trajectory files of the sensitivity study: every point, scene and seed."""
    section = STUDY.sensitivity
    return [
        res(f"{point}/runs/{scene}/seed{seed}.nc")
        for point in section.get("points", {})
        for scene in section.get("scenes", [])
        for seed in section.get("seeds", [])
    ]


def lammps_resources(rule_name):
    """Resources of a LAMMPS job (``intruders.cluster``): MPI ranks ``tasks`` and launcher
    ``mpi`` (``srun`` when more than one rank), ``runtime`` (min) and ``mem_mb``, measured or
    estimated per model (and scene), growing with each retry's ``attempt``."""

    def size(wildcards, attempt):
        if rule_name == "stability_run":
            from intruders.stability_sweep import parse_point, sweep_model

            e, k = parse_point(wildcards.point)
            model = sweep_model(STUDY.models[wildcards.base], e, k, float(SWEEP["t_max_s"]))
            return SIZING.resources(
                rule_name,
                wildcards.base,
                SWEEP["scene"],
                attempt,
                model=model,
                point=wildcards.point,
            )
        return SIZING.resources(rule_name, wildcards.model, wildcards.get("scene"), attempt)

    def resource(key):
        return lambda wildcards, attempt: size(wildcards, attempt)[key]

    return {key: resource(key) for key in ("tasks", "mpi", "runtime", "mem_mb")}
