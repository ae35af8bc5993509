# Shared set-up: the resolved, checked study and path helpers.

import glob
import json
import os
import shlex
import sys
from pathlib import Path

SRC = str(Path(workflow.basedir) / "src")
sys.path.insert(0, SRC)
# scripts run in their own interpreter (a conda environment with --sdm conda has no pip install
# of this package): they find it here too (set for them, not read from the user: no envvars)
os.environ.update(PYTHONPATH=os.pathsep.join(filter(None, [SRC, os.getenv("PYTHONPATH")])))

from dataclasses import asdict  # noqa: E402

from intruders.schedule.cluster import Sizing  # noqa: E402

from intruders.store.committed import (  # noqa: E402
    STANDS_IN,
    mismatch,
    restored,
    stand_ins,
    stopped_models,
)
from intruders.config import ConfigError, config_hash, resolve_config  # noqa: E402
from intruders.files import CorruptInputError, netcdf_problem  # noqa: E402
from intruders.layout import PUBLISHED_DIR, Layout, parse_run  # noqa: E402
from intruders.models import describe, model_dict, model_identity  # noqa: E402
from intruders.scenes import SNAPSHOT_SCENES  # noqa: E402
from intruders.store.provenance import bed_hash  # noqa: E402
from intruders.studies import SECTIONS, TARGETS as STUDY_TARGETS  # noqa: E402

try:
    # the engine's styles are checked where it is importable: under --sdm conda it may live in
    # the jobs' environment only (envs/lammps.yaml), and a missing style stops the first job
    RESOLVED_CONFIG = resolve_config(config)
except (ConfigError, CorruptInputError) as error:
    raise SystemExit(f"\n{error}\n")

LAYOUT = Layout.of(config)  # where every product lives (intruders.layout)
RESULTS = LAYOUT.root
if Path(RESULTS).exists() and not Path(RESULTS).is_dir():
    raise SystemExit(
        f"\n{ConfigError('results_dir', RESULTS, 'names a file: it must be a folder')}\n"
    )


def builds_on(path, kind):
    """The targets whose products are built from a run file or dataset (``kind``: run, dataset,
    ladder): ``all`` for the default study's, each study's own rule for its runs."""
    if kind == "run":
        model, scene, seed = parse_run(path)
        wanted = (scene, seed)
        targets = ["all"] if wanted in RESOLVED_CONFIG.default_runs(model) else []
        return targets + [
            section.target
            for key, section in RESOLVED_CONFIG.sections.items()
            if wanted in RESOLVED_CONFIG.study_runs(key).get(model, [])
        ]
    model = Path(path).parent.name
    if kind == "dataset":
        return ["all"] if model in RESOLVED_CONFIG.models_in_use else []
    return ["ladder"] if model in RESOLVED_CONFIG.study_runs("ladder") else []


def remake_advice(path, kind):
    """What remakes a damaged file and everything built from it, as a command to paste: the file
    removed, then this run's config with the file forced (``--forcerun``: Snakemake skips a
    missing file whose products are up to date, so a plain run again would keep the dataset built
    from the damaged one) and the targets built from it."""
    targets = builds_on(path, kind)
    if not targets:
        return f"remove it (rm {shlex.quote(path)}): no configured study builds on it"
    words = [sys.argv[0] if Path(sys.argv[0]).name == "snakemake" else "snakemake"]
    for configfile in workflow.config_settings.configfiles:
        words += ["--configfile", str(configfile)]
    overrides = workflow.config_settings.config
    if overrides:
        words += ["--config"] + [
            f"{key}={value if isinstance(value, str) else json.dumps(value)}"
            for key, value in overrides.items()
        ]
    words += [f"--forcerun={path}", "--", *targets]
    command = " ".join(shlex.quote(word) for word in words)
    return f"remake it and what is built from it: rm {shlex.quote(path)} && {command}"


# a run file or dataset that exists but cannot be read would be taken for done: found here,
# before any job, each named with what remakes it
_UNREADABLE = [
    f"{path}: {why}: {remake_advice(path, kind)}"
    for kind, pattern in (
        ("run", LAYOUT.run("*", "*", "*")),
        ("dataset", LAYOUT.dataset("*")),
        ("ladder", LAYOUT.ladder_dataset("*")),
    )
    for path in sorted(glob.glob(pattern))
    if (why := netcdf_problem(path))
]
if _UNREADABLE:
    raise SystemExit("\n" + "\n".join(_UNREADABLE) + "\n")
SIZING = Sizing.from_config(RESOLVED_CONFIG, config)
LADDER = RESOLVED_CONFIG.section("ladder")
PUBLISH_HASH = config_hash(
    {k: config.get(k) for k in ("models", "scenes", *(kind.key for kind in SECTIONS))}
)


wildcard_constraints:
    model="[A-Za-z0-9_\-]+",
    scene="[A-Za-z0-9_.\-]+",
    seed="[0-9]+",


def study_scenes_of(model):
    """The default study's scenes released with a model."""
    return {scene for scene, _ in RESOLVED_CONFIG.default_runs(model)}


# committed runs (intruders.store.committed) copied back instead of released: each only while its hash
# is the current model's, and not where the default study draws its particles (a committed run has no
# snapshots); the others are said once and released
# (none with ``from_scratch``: every run and bed is made again)
# (nor those another engine made: another LAMMPS, another build of the compiled kernel; one line
# per model, intruders.store.engines)
(COMMITTED_RUNS, STALE_RUNS, _OTHER_ENGINE_RUNS), (
    COMMITTED_BEDS,
    STALE_BEDS,
    _OTHER_ENGINE_BEDS,
) = restored(config, RESOLVED_CONFIG)
for _line in STALE_RUNS:
    print(f"committed run not used: {_line}", file=sys.stderr)
for _line in _OTHER_ENGINE_RUNS + _OTHER_ENGINE_BEDS:
    print(f"not used: {_line}", file=sys.stderr)

# committed beds (intruders.store.committed) read instead of prepared again (by the releases, the bed
# history and figure): each only while its bed hash is the current model's; the others are said
# once and prepared
for _line in STALE_BEDS:
    print(f"committed bed not used: {_line}", file=sys.stderr)

# a model off the ladder that equals a rung but for the intruder's body: that rung's measured
# error speaks for its numerics (the model choice table and the reports say so)
_LADDER = RESOLVED_CONFIG.section("ladder")
LADDER_STAND_INS = {
    model: rung
    for model in RESOLVED_CONFIG.models_in_use
    if _LADDER is not None
    and (rung := _LADDER.stand_in(model, RESOLVED_CONFIG.models)) not in (None, model)
}


def committed_run(wildcards, suffix):
    """The committed run's file (``.nc``) or benchmark (``.tsv``); for a run that is not committed, a
    path no rule makes, so that ``release`` makes the run instead (``ruleorder``)."""
    key = (wildcards.model, wildcards.scene, int(wildcards.seed))
    if key in COMMITTED_RUNS:
        return str(COMMITTED_RUNS[key].with_suffix(suffix))
    return f"not-committed:{wildcards.model}/{wildcards.scene}/seed{wildcards.seed}{suffix}"


def runs_of(model):
    """Trajectory files of the default study's runs made with a model: its dataset holds those
    only (another study's runs of the same model are that study's, not the main job's)."""
    return [LAYOUT.run(model, scene, seed) for scene, seed in RESOLVED_CONFIG.default_runs(model)]


def bed_file(owner, seed, name):
    """A file of a relaxed bed: the committed one (``COMMITTED_BEDS``) or the workflow's."""
    committed = COMMITTED_BEDS.get((owner, int(seed)))
    return str(committed / name) if committed else LAYOUT.bed(owner, seed, name)


def bed_of(wildcards, name):
    """A file of the relaxed bed a release uses: that of the model's bed model (``bed_from``)."""
    return bed_file(RESOLVED_CONFIG.models[wildcards.model].bed_model, wildcards.seed, name)


def beds_for(runs):
    """Relaxed beds that these runs ({model: [(scene, seed)]}) release on (every checkpoint is
    listed, so that all beds relax in parallel instead of one after another); only their seeds."""
    beds = {
        (RESOLVED_CONFIG.models[model].bed_model, seed)
        for model, pairs in runs.items()
        for _, seed in pairs
    }
    return [bed_file(owner, seed, "relaxed.data") for owner, seed in sorted(beds)]


def model_hash(wildcards):
    """Hash of what makes a model's bed (``intruders.store.provenance.bed_hash``): changing it
    re-runs the bed (params rerun trigger); release settings are left out, so changing them
    re-runs the releases only."""
    return bed_hash(RESOLVED_CONFIG.models[wildcards.model])


def run_hash(wildcards):
    """Hash of the resolved model and scene of a release."""
    model = model_identity(RESOLVED_CONFIG.models[wildcards.model])
    return config_hash(model, asdict(RESOLVED_CONFIG.scenes[wildcards.scene]))


def figure_targets(model):
    """The figures a model's study can draw, given which scenes it has."""
    scenes = study_scenes_of(model)
    out = [LAYOUT.figure(model, "figS1_bed.png"), LAYOUT.report(model)]
    if "twins" in scenes:
        out += [
            LAYOUT.figure(model, f"fig{n}_{q}.png")
            for n, q in (("4", "dx"), ("5", "dz"), ("8", "dtheta"))
        ]
        out += [LAYOUT.figure(model, "fig3_trajectories.png")]
    if sum(s.startswith("single_x0_") for s in scenes) >= 2:
        out.append(LAYOUT.figure(model, "x0_sweep.png"))
    for scene in SNAPSHOT_SCENES:
        if scene in scenes:
            out.append(LAYOUT.figure(model, f"snapshots_{scene}.png"))
    return out


def relax_chunk_records(wildcards):
    """Every chunk record of every bed of the model: known only once each relax has run."""
    records = []
    for seed in RESOLVED_CONFIG.seeds_for_beds(wildcards.model):
        committed = COMMITTED_BEDS.get((wildcards.model, int(seed)))
        chunk_dir = (
            committed / "relax_chunks"
            if committed
            else checkpoints.relax.get(model=wildcards.model, seed=seed).output.chunks
        )
        records += sorted(str(p) for p in Path(chunk_dir).glob("chunk_*.json"))
    return records


# {study: {model: (dataset, [[scene, seed], ...])}}: the runs of each study that takes committed
# datasets run by run (intruders.store.committed.stand_ins) which a dataset holds as the current
# model makes them: they are not released (the ladder takes whole datasets: ladder_dataset)
STAND_INS = {
    name: {
        m: (p, [list(run) for run in held])
        for m, (p, held) in stand_ins(RESOLVED_CONFIG, name).items()
    }
    for name, mode in STANDS_IN.items()
    if mode == "runs"
}


def study_runs(name, model=None):
    """Trajectory files of a study (its config key), or of one of its models: the ordinary
    release's, in the order the study's section lists them; not those a committed dataset
    stands in for (``STAND_INS``)."""
    held = STAND_INS.get(name, {})
    return [
        LAYOUT.run(owner, scene, seed)
        for owner, runs in RESOLVED_CONFIG.study_runs(name).items()
        if model in (None, owner)
        for scene, seed in runs
        if [scene, seed] not in held.get(owner, ("", []))[1]
    ]


def ladder_benchmarks(model):
    return [
        LAYOUT.run_benchmark(model, scene, seed)
        for scene, seed in RESOLVED_CONFIG.study_runs("ladder").get(model, [])
    ]


def ladder_dataset(model):
    """A model's ladder dataset; a committed copy stands in when it holds every ladder run of
    the current model (``committed_datasets``: the reference's, and costly rungs')."""
    path = RESOLVED_CONFIG.committed_datasets.get(model)
    if path and Path(path).exists():
        why = mismatch(
            path,
            RESOLVED_CONFIG.models[model],
            RESOLVED_CONFIG.scenes,
            RESOLVED_CONFIG.study_runs("ladder").get(model, []),
        )
        if why is None:
            return path
        if model not in STALE_INPUTS:  # said once: its runs are planned instead
            STALE_INPUTS.add(model)
            print(f"committed dataset not used for {model}: {why}", file=sys.stderr)
    return LAYOUT.ladder_dataset(model)


STALE_INPUTS = set()


# each study's published table that the claims report and the model choice cite (its section's)
COMMITTED_TABLES = {
    kind.key: (RESOLVED_CONFIG.section(kind.key) or kind).table for kind in SECTIONS if kind.table
}


def committed_table(name):
    """A committed study table the claims report cites: [path], or [] where the checkout has
    none."""
    path = COMMITTED_TABLES[name]
    return [path] if Path(path).exists() else []


def publications():
    """What `publish` copies of each configured study, by its name (its section says)."""
    out = {}
    for section in RESOLVED_CONFIG.sections.values():
        made = section.publication(RESULTS, ladder_dataset)
        for publication in made if isinstance(made, tuple) else (made,):
            out[publication.name] = publication
    return out


PUBLICATIONS = publications()


def lammps_resources(rule_name):
    """Resources of a LAMMPS job (``intruders.schedule.cluster``): MPI ranks ``tasks`` and launcher
    ``mpi`` (``srun`` when more than one rank), ``runtime`` (min) and ``mem_mb``, measured or
    estimated per model (and scene), growing with each retry's ``attempt``."""

    def size(wildcards, attempt):
        return SIZING.resources(rule_name, wildcards.model, wildcards.get("scene"), attempt)

    def resource(key):
        return lambda wildcards, attempt: size(wildcards, attempt)[key]

    return {key: resource(key) for key in ("tasks", "mpi", "runtime", "mem_mb")}
