"""``model: auto``: the ladder's pick for a scene, read from its table before a study loads.

Loading a study (:func:`intruders.config.resolve_config`) reads no file; the ladder's published
table (with the committed runs' statuses: a rung stopped on a guard in a scene is not picked for
it) is the one input a config takes from disk, so it is read here and its picks handed over in
the config as ``resolved_scene_models`` (the workflow's Snakefile and
:func:`intruders.config.read_study_config` call :func:`with_auto_models`).
"""

from __future__ import annotations

from collections.abc import Iterable
from pathlib import Path
from typing import Any

from intruders.config.checks import ConfigError
from intruders.files import load_dataset, netcdf_attrs
from intruders.layout import COMMITTED_RUNS_DIR
from intruders.models import resolve_model_dict
from intruders.scenes import expand_scenes
from intruders.studies.ladder.analysis import select_model_for_scenes
from intruders.studies.ladder.section import DEFAULT_TABLE

#: the config key the picks are handed over in: {scene: {"model": name, "reason": text}}
RESOLVED_KEY = "resolved_scene_models"


def with_auto_models(config: dict[str, Any], root: str | Path = ".") -> dict[str, Any]:
    """The config with the ladder's pick for every scene whose entry says ``model: auto``
    (at the entry's ``tolerance``), under :data:`RESOLVED_KEY`; the config itself when none does."""
    wanted = {entry: spec for entry, spec in (config.get("scenes") or {}).items()
              if isinstance(spec, dict) and spec.get("model") == "auto"}
    if not wanted:
        return config
    table_path = Path(root) / str((config.get("ladder") or {}).get("table", DEFAULT_TABLE))
    if not table_path.exists():
        raise ConfigError(f"scenes.{next(iter(wanted))}.model", "auto",
                          f"needs the ladder's table {table_path}: run `snakemake ladder`")
    table = load_dataset(table_path)
    runs_dir = str(config.get("committed_runs", COMMITTED_RUNS_DIR))
    twins = engine_twins(config.get("models") or {}, map(str, table.model.values))
    picks: dict[str, dict[str, str]] = {}
    for entry, spec in wanted.items():
        tolerance = spec.get("tolerance")
        if tolerance is None:
            raise ConfigError(f"scenes.{entry}.tolerance", None, "model: auto needs one")
        for scene in expand_scenes(entry, spec):
            stopped = stopped_rungs(Path(root) / runs_dir, table, scene.name, twins)
            pick, why = select_model_for_scenes(table, float(tolerance), stopped, scene.name)
            if pick is None:
                raise ConfigError(f"scenes.{entry}.tolerance", tolerance, why)
            picks[scene.name] = {"model": pick,
                                 "reason": f"auto at tolerance {float(tolerance):g}: {why}"}
    return {**config, RESOLVED_KEY: picks}


#: a model's keys that do not change what its runs compute: the compiled kernel gives
#: ``pair granular``'s forces and torques to round-off (tests/test_contact_kernel.py)
ENGINE_KEYS = ("engine", "description")


def engine_twins(models: dict[str, dict[str, Any]], names: Iterable[str]) -> dict[str, set[str]]:
    """For each of ``names``, the catalogue's models that differ from it in the engine only (the
    name among them): the same physics and numerics, so a guard one of them trips is evidence
    for all.  Each model of the catalogue is resolved once."""
    resolved: dict[str, dict[str, Any]] = {}
    physics = {model: {k: v for k, v in resolve_model_dict(model, models, resolved).items()
                       if k not in ENGINE_KEYS} for model in models}
    return {name: {name} | ({other for other, data in physics.items() if data == physics[name]}
                            if name in physics else set()) for name in names}


def stopped_rungs(runs_dir: Path, table: Any, scene: str,
                  twins: dict[str, set[str]] | None = None) -> set[str]:
    """The ladder's rungs that a committed run of ``scene`` shows stopped on a guard (its status
    not ``ok``): ``auto`` passes them over for that scene, since the ladder measures its own
    scenes only and a softer rung may overlap past the guard in a heavier one.  A run of a rung's
    engine twin (``twins``, from :func:`engine_twins`) counts as the rung's.  Read before the
    models load, so a run made by an earlier version of the rung counts too (the cautious side)."""
    twins = twins or {}
    return {rung for rung in map(str, table.model.values)
            for model in sorted(twins.get(rung, {rung}))
            for path in sorted((runs_dir / model / scene).glob("seed*.nc"))
            if str(netcdf_attrs(path).get("status", "")) != "ok"}
