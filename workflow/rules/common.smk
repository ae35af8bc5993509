# Shared set-up: the resolved config, the layout, the committed runs and beds, and the getters
# more than one rule file reads; a stage's own helpers are in the package or lambdas in its .smk.

import os
import sys
from pathlib import Path

SRC = str(Path(workflow.basedir) / "src")
sys.path.insert(0, SRC)
# scripts run in their own interpreter (a conda environment with --sdm conda has no pip install
# of this package): they find it here too (set for them, not read from the user: no envvars)
os.environ.update(PYTHONPATH=os.pathsep.join(filter(None, [SRC, os.getenv("PYTHONPATH")])))

from intruders.config import ConfigError, resolve_config  # noqa: E402
from intruders.figures.choice import scene_figures  # noqa: E402
from intruders.files import CorruptInputError  # noqa: E402
from intruders.layout import Layout  # noqa: E402
from intruders.schedule.cluster import Sizing  # noqa: E402
from intruders.schedule.remake import damaged, this_command  # noqa: E402
from intruders.store.committed import restored, run_stand_ins  # noqa: E402
from intruders.studies import KINDS, TARGETS as STUDY_TARGETS  # noqa: E402

try:
    # the engine's styles are checked where it is importable: under --sdm conda it may live in
    # the jobs' environment only (envs/lammps.yaml), and a missing style stops the first job
    RESOLVED_CONFIG = resolve_config(config)
except (ConfigError, CorruptInputError) as error:
    raise SystemExit(f"\n{error}\n")

LAYOUT = Layout.of(config)  # where every product lives (intruders.layout)
if Path(LAYOUT.root).exists() and not Path(LAYOUT.root).is_dir():
    raise SystemExit(
        f"\n{ConfigError('results_dir', LAYOUT.root, 'names a file: it must be a folder')}\n"
    )
SIZING = Sizing.from_config(RESOLVED_CONFIG, config)  # the LAMMPS jobs' resources


wildcard_constraints:
    model="[A-Za-z0-9_\-]+",
    scene="[A-Za-z0-9_.\-]+",
    seed="[0-9]+",


# Committed runs and beds (intruders.store.committed), scanned here, at parse time, because they
# decide the DAG: a committed run is restored, not released (ruleorder), and a committed bed is
# read in place, so no prepare_bed or relax job exists for it.  Each only while its hash is the
# current model's; a run whose particles the default study draws is released; the others are
# said once (one line per model for those another engine made: intruders.store.engines).
(COMMITTED_RUNS, _STALE_RUNS, _ELSEWHERE), (COMMITTED_BEDS, _STALE_BEDS, _ELSEWHERE_BEDS) = (
    restored(config, RESOLVED_CONFIG)
)
for _line in _STALE_RUNS:
    print(f"committed run not used: {_line}", file=sys.stderr)
for _line in _ELSEWHERE + _ELSEWHERE_BEDS:
    print(f"not used: {_line}", file=sys.stderr)
for _line in _STALE_BEDS:
    print(f"committed bed not used: {_line}", file=sys.stderr)


def bed_file(owner, seed, name):
    """A file of a relaxed bed: the committed one (``COMMITTED_BEDS``) or the workflow's."""
    committed = COMMITTED_BEDS.get((owner, int(seed)))
    return str(committed / name) if committed else LAYOUT.bed(owner, seed, name)


def beds_for(runs):
    """Relaxed beds that these runs ({model: [(scene, seed)]}) release on (every checkpoint is
    listed, so that all beds relax in parallel instead of one after another); only their seeds."""
    beds = {(RESOLVED_CONFIG.models[m].bed_model, s) for m, pairs in runs.items() for _, s in pairs}
    return [bed_file(owner, seed, "relaxed.data") for owner, seed in sorted(beds)]


_SETTINGS = workflow.config_settings  # this run's config, repeated in a remake's command
REMAKE = this_command(sys.argv[0], _SETTINGS.configfiles, _SETTINGS.config)


def readable(paths, kind):
    """``paths`` (run files or datasets, or one: ``kind`` run, dataset or ladder), each that exists
    checked to open as it is read: Snakemake takes a file cut short for done, so a damaged one
    stops the workflow before any job, with what remakes it (intruders.schedule.remake)."""
    lines = damaged([paths] if isinstance(paths, str) else paths, kind, RESOLVED_CONFIG, REMAKE)
    if lines:
        raise SystemExit("\n" + "\n".join(lines) + "\n")
    return paths


# {study: {model: (dataset, [[scene, seed], ...])}}: the runs of each study that takes committed
# datasets run by run (its section's ``committed_stand_in``) that a dataset holds as the current
# model makes them; read at parse time, as they decide which of the study's runs are released
STAND_INS = run_stand_ins(RESOLVED_CONFIG)


def study_runs(name, model=None):
    """Trajectory files of a study (its config key), or of one of its models, in the order its
    section lists them; not those a committed dataset stands in for (``STAND_INS``)."""
    held = STAND_INS.get(name, {})
    runs = [
        LAYOUT.run(owner, scene, seed)
        for owner, pairs in RESOLVED_CONFIG.study_runs(name).items()
        if model in (None, owner)
        for scene, seed in pairs
        if [scene, seed] not in held.get(owner, ("", []))[1]
    ]
    return readable(runs, "run")


def committed_table(key):
    """A study's published table that the claims report and the model choice cite (its section's
    ``table``, the class's where it is not configured): [path], or [] where the checkout has none.
    """
    path = (RESOLVED_CONFIG.section(key) or KINDS[key]).table
    return [path] if Path(path).exists() else []


def figure_targets(model):
    """The bed figure, the claims report and the figures of a model's default study: each figure
    chooses its scenes by name (intruders.figures.choice)."""
    scenes = {scene for scene, _ in RESOLVED_CONFIG.default_runs(model)}
    named = [LAYOUT.figure(model, name) for name in scene_figures(scenes)]
    return [LAYOUT.figure(model, "figS1_bed.png"), LAYOUT.report(model), *named]
