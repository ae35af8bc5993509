# Shared set-up: the resolved, checked study and path helpers.

import sys
from pathlib import Path

sys.path.insert(0, str(Path(workflow.basedir) / "src"))

from dataclasses import asdict  # noqa: E402

from intruders.config import ConfigError, config_hash, load_study  # noqa: E402

try:
    STUDY = load_study(config)
except ConfigError as error:
    raise SystemExit(f"\n{error}\n")

RESULTS = config.get("results_dir", "results")


wildcard_constraints:
    model="[A-Za-z0-9_\-]+",
    scene="[A-Za-z0-9_.\-]+",
    seed="[0-9]+",


def runs_of(model):
    """Trajectory files of every (scene, seed) of a model in the study."""
    return expand(RESULTS + "/{model}/runs/{scene}/seed{seed}.nc", model=model,
                  scene=STUDY.study_scenes, seed=STUDY.seeds)


def model_hash(wildcards):
    """Hash of the resolved model: a changed model re-runs its jobs (params rerun trigger)."""
    return config_hash(asdict(STUDY.models[wildcards.model]))


def run_hash(wildcards):
    """Hash of the resolved model and scene of a release."""
    return config_hash(asdict(STUDY.models[wildcards.model]), asdict(STUDY.scenes[wildcards.scene]))
