"""Reading a configuration and resolving it: every model, scene, seed and study section, checked.

:func:`workflow_config` (:mod:`intruders.config.loading`) checks types and structure against
``workflow/schemas``; while resolving, this module runs the checks a schema cannot make
(:mod:`intruders.config.checks`: geometry, engine capabilities).  Each fault raises one
:class:`ConfigError` naming the offending key and value, before any job starts.
"""

from __future__ import annotations

from dataclasses import dataclass, field, replace
from importlib.util import find_spec
from typing import Any

from intruders.config.auto_models import RESOLVED_KEY
from intruders.config.checks import (
    ConfigError,
    ConfigFileError,  # noqa: F401  (the tools catch it here)
    check_config_values,
    check_kernel_built,
    check_model,
    check_name,
    check_scene,
    check_snapshot_times,
    positive,
)
from intruders.config.loading import (  # noqa: F401  (read here by the workflow and the tools)
    REPO_ROOT,
    SCHEMA,
    check_schema,
    merge_model_files,
    read_study_config,
    schema_error_line,
    workflow_config,
)
from intruders.config.reading import (  # noqa: F401  (read here by the workflow and the tools)
    numbers_from_command_line,
    read_config_file,
)
from intruders.hashing import config_hash  # noqa: F401  (the workflow's rules import it here)
from intruders.kernel.engine import installed_styles
from intruders.kernel.step_bounds import step_for
from intruders.models import (
    MAX_SEED,
    MAX_SEED_COUNT,
    Model,
    model_from_dict,
    resolve_model_dict,
)
from intruders.safety import SCENE_NAME
from intruders.scenes import SNAPSHOT_SCENES, Scene, expand_scenes
from intruders.studies import SECTIONS, Runs, StudySection


@dataclass(frozen=True)
class ResolvedConfig:
    """What the workflow runs: models, scenes (expanded), seeds, and the studies' sections."""

    models: dict[str, Model]
    scenes: dict[str, Scene]
    seeds: tuple[int, ...]
    study_models: tuple[str, ...]
    study_scenes: tuple[str, ...]
    #: scenes that run with one model of their own (``model:`` in the scene, or ``auto``):
    #: scene -> (model, why)
    scene_models: dict[str, tuple[str, str]] = field(default_factory=dict)
    #: the configured studies by config key (:data:`intruders.studies.SECTIONS`), each a typed
    #: section that owns its runs, its derived models and what it publishes
    sections: dict[str, StudySection] = field(default_factory=dict)
    #: committed aggregated datasets that stand in for a model's costly runs (model -> path),
    #: each run only while it is the current model's (:mod:`intruders.store.committed`)
    committed_datasets: dict[str, str] = field(default_factory=dict)
    #: ``from_scratch``: no committed run or bed stands in for a release or a bed
    from_scratch: bool = False

    @property
    def models_in_use(self) -> tuple[str, ...]:
        """The default study's models and the models scenes chose for themselves."""
        chosen = [m for m, _ in self.scene_models.values() if m not in self.study_models]
        return (*self.study_models, *dict.fromkeys(chosen))

    def section(self, key: str) -> Any:
        """The section of a study (``ladder``, ``slab_study``, ...), or None where not configured.

        Typed ``Any``: each caller knows which section class its key gives."""
        return self.sections.get(key)

    def study_runs(self, key: str) -> Runs:
        """The (scene, seed) runs of each model of a study ({} where not configured)."""
        section = self.sections.get(key)
        return section.runs() if section is not None else {}

    def default_runs(self, model: str) -> list[tuple[str, int]]:
        """The (scene, seed) runs of the default study (``study:``) made with ``model``."""
        runs: list[tuple[str, int]] = []
        for scene in self.study_scenes:
            owner = self.scene_models.get(scene, (None, ""))[0]
            if (owner is None and model in self.study_models) or owner == model:
                runs += [(scene, seed) for seed in self.seeds]
        return runs

    @property
    def snapshot_runs(self) -> set[tuple[str, str, int]]:
        """(model, scene, seed) whose particles the default study draws: its snapshot scenes at
        its first seed.  A committed run has no snapshots, so these are always released."""
        return {(model, scene, self.seeds[0]) for model in self.models_in_use
                for scene, seed in self.default_runs(model)
                if scene in SNAPSHOT_SCENES and seed == self.seeds[0]}

    def runs_for(self, model: str) -> list[tuple[str, int]]:
        """Every (scene, seed) the workflow releases with ``model``: the study's, then each
        section's (in :data:`intruders.studies.SECTIONS` order), each run once."""
        runs = self.default_runs(model)
        for section in self.sections.values():
            runs += [run for run in section.runs().get(model, []) if run not in runs]
        return runs

    @property
    def models_released(self) -> tuple[str, ...]:
        """Every model that releases something: the study's, scenes' own, every section's."""
        return tuple(dict.fromkeys(
            (*self.models_in_use,
             *(model for section in self.sections.values() for model in section.runs()))))

    def bed_history_seeds(self, model: str) -> list[int]:
        """The seeds whose beds of bed model ``model`` the default study's bed history reads:
        those the default study releases on it.  Not every seed another section releases on the
        same beds: a three-seed job from scratch makes three beds, not the calibration's ten."""
        return sorted({seed for user in self.models_in_use
                       if self.models[user].bed_model == model
                       for _, seed in self.default_runs(user)})


#: why a seed is bounded, as a message says it
SEED_BOUND = (f"at most {MAX_SEED:_}".replace("_", " ") + ": LAMMPS's fix langevin (a lattice "
              "fall's damping) refuses larger seeds, and every stage takes the same seed")


def parse_seeds(value: Any) -> tuple[int, ...]:
    """``seeds: N`` means 1..N; a list gives the seeds themselves.  All must be positive ints,
    at most :data:`intruders.models.MAX_SEED` (a count at most ``MAX_SEED_COUNT``)."""
    if isinstance(value, bool):
        raise ConfigError("seeds", value, "must be a positive integer or a list of them")
    if isinstance(value, int):
        if value < 1:
            raise ConfigError("seeds", value, "must be a positive integer or a list of them")
        if value > MAX_SEED_COUNT:
            raise ConfigError("seeds", value, f"a count of seeds (1..N) is at most "
                              f"{MAX_SEED_COUNT}: each seed is a bed and a release per scene "
                              "(list the seeds to run others)")
        return tuple(range(1, value + 1))
    if isinstance(value, list) and value:
        for seed in value:
            if isinstance(seed, bool) or not isinstance(seed, int) or seed < 1:
                raise ConfigError("seeds", seed, "each seed must be a positive integer")
            if seed > MAX_SEED:
                raise ConfigError("seeds", seed, f"each seed is {SEED_BOUND}")
        if len(set(value)) != len(value):
            raise ConfigError("seeds", value, "seeds must be distinct")
        return tuple(value)
    raise ConfigError("seeds", value, "must be a positive integer or a list of them")


def resolve_config(config: dict[str, Any], check_engine: bool | None = None) -> ResolvedConfig:
    """Resolve and check the whole configuration; raise :class:`ConfigError` on the first fault.

    ``check_engine``: check the engine's styles and the compiled kernel; None, wherever LAMMPS is
    importable (under ``--sdm conda`` it may live in the jobs' environment only, and a missing
    style then stops the first job): what the workflow and ``python -m intruders.config`` do."""
    if check_engine is None:
        check_engine = find_spec("lammps") is not None
    check_config_values(config)
    seeds = parse_seeds(config.get("seeds", 1))
    raw_models: dict[str, dict[str, Any]] = config.get("models", {})
    models: dict[str, Model] = {}
    installed = None
    if check_engine:
        installed = installed_styles()
    resolved_dicts: dict[str, dict[str, Any]] = {}  # each model merged once (extends chains)
    for name in raw_models:
        try:
            data = resolve_model_dict(name, raw_models, resolved_dicts)
        except KeyError as missing:
            raise ConfigError(f"models.{name}.extends", str(missing.args[0]),
                              "names no model") from None
        except ValueError as cycle:
            raise ConfigError(f"models.{name}.extends", raw_models[name].get("extends"),
                              str(cycle)) from None
        models[name] = model_from_dict(name, data)
        if "steps_per_contact" in data:
            positive(f"models.{name}.steps_per_contact", data["steps_per_contact"])
            models[name] = replace(models[name], time_step_s=step_for(
                models[name], data["steps_per_contact"]))
        check_model(models[name], installed, ("steps_per_contact", data["steps_per_contact"])
                    if "steps_per_contact" in data else None)
        check_snapshot_times(name, data, models[name])
    _check_bed_sharing(models)
    scenes: dict[str, Scene] = {}
    groups: dict[str, list[str]] = {}  # a config entry -> the scenes it expands to
    for name, spec in config.get("scenes", {}).items():
        try:
            expanded = expand_scenes(name, spec)
        except ValueError as err:
            raise ConfigError(f"scenes.{name}.kind", spec.get("kind"), str(err)) from None
        groups[name] = [scene.name for scene in expanded]
        for scene in expanded:
            check_name(f"scenes.{name}", scene.name, SCENE_NAME)
            if scene.name in scenes:
                raise ConfigError(f"scenes.{name}", scene.name,
                                  "this scene name is made by another scene entry too")
            scenes[scene.name] = scene
    study = config.get("study", {})
    study_models = tuple(study.get("models", list(models)))
    for name in study_models:
        if name not in models:
            raise ConfigError("study.models", name, "names no model in models")
    study_scenes: list[str] = []
    for entry in study.get("scenes", list(groups)):
        if entry not in groups and entry not in scenes:
            raise ConfigError("study.scenes", entry, "names no scene in scenes")
        study_scenes.extend(s for s in groups.get(entry, [entry]) if s not in study_scenes)
    scene_models = _scene_models(config, groups, study_scenes, models)
    for scene_name in study_scenes:
        owner = scene_models.get(scene_name, (None, ""))[0]
        for model_name in [owner] if owner else study_models:
            check_scene(scenes[scene_name], models[model_name])
    resolver = _Resolver(models, raw_models, scenes, groups, seeds, installed, resolved_dicts)
    sections: dict[str, StudySection] = {}
    for kind in SECTIONS:
        raw = config.get(kind.key)
        if raw:
            sections[kind.key] = kind.parse(raw, resolver)
    derived: dict[str, Model] = {}
    for section in sections.values():
        for name, model in section.derived_models().items():
            if name in models or name in derived:
                raise ConfigError(f"{section.key}", name, "derives a model whose name is taken")
            derived[name] = model
    models.update(derived)
    _check_bed_sharing(models)  # the derived models' borrowing too
    committed = {str(k): str(v) for k, v in (config.get("committed_datasets") or {}).items()}
    for name in committed:
        if name not in models:
            raise ConfigError(f"committed_datasets.{name}", committed[name], "names no model")
    from_scratch = config.get("from_scratch", False) in (True, "true")
    resolved = ResolvedConfig(models, scenes, seeds, study_models, tuple(study_scenes),
                              scene_models, sections, committed, from_scratch)
    if installed is not None:
        for name in resolved.models_released:
            check_kernel_built(models[name])
    return resolved


def _check_bed_sharing(models: dict[str, Model]) -> None:
    """A model borrows beds (``bed_from``) only of a model that pours the same beds."""
    for name, model in models.items():
        if model.bed_from is None:
            continue
        owner = models.get(model.bed_from)
        if owner is None:
            raise ConfigError(f"models.{name}.bed_from", model.bed_from, "names no model")
        for part in ("dimension", "container", "bed"):
            if getattr(owner, part) != getattr(model, part):
                raise ConfigError(f"models.{name}.bed_from", model.bed_from,
                                  f"its {part} differs from this model's: it cannot share beds")


@dataclass(frozen=True)
class _Resolver:
    """The :class:`intruders.studies.base.Context` sections are parsed against: the resolved
    models and scenes, and this module's checks (so that the studies import nothing of it)."""

    models: dict[str, Model]
    raw_models: dict[str, dict[str, Any]]
    scenes: dict[str, Scene]
    groups: dict[str, list[str]]
    seeds: tuple[int, ...]
    installed: dict[str, frozenset[str]] | None
    resolved_dicts: dict[str, dict[str, Any]] = field(default_factory=dict)

    def error(self, key: str, value: Any, reason: str) -> ConfigError:
        return ConfigError(key, value, reason)

    def model(self, key: str, name: Any) -> Model:
        if name not in self.models:
            raise ConfigError(key, name, "names no model in models")
        return self.models[name]

    def scene_names(self, key: str, entries: list[str]) -> tuple[str, ...]:
        names = expand_entries(entries, self.groups)
        for name in names:
            if name not in self.scenes:
                raise ConfigError(key, name, "names no scene in scenes")
        return tuple(names)

    def seeds_of(self, key: str, value: Any) -> tuple[int, ...]:
        if value is None:
            return self.seeds
        try:
            return parse_seeds(value)
        except ConfigError as error:
            raise ConfigError(key, value, error.reason) from None

    def check_scene(self, scene: str, model: Model) -> None:
        check_scene(self.scenes[scene], model)

    def check_model(self, model: Model) -> None:
        check_model(model, self.installed)

    def resolved_dict(self, name: str) -> dict[str, Any]:
        return resolve_model_dict(name, self.raw_models, self.resolved_dicts)


def expand_entries(entries: list[str], groups: dict[str, list[str]]) -> list[str]:
    """Scene names of config entries: a scene group (``single``) stands for its scenes."""
    return [scene for entry in entries for scene in groups.get(entry, [entry])]


def _scene_models(config: dict[str, Any], groups: dict[str, list[str]], study_scenes: list[str],
                  models: dict[str, Model]) -> dict[str, tuple[str, str]]:
    """Models that scenes ask for: a named one, or ``auto`` (the ladder's pick, resolved before
    loading: :mod:`intruders.config.auto_models`)."""
    chosen: dict[str, tuple[str, str]] = {}
    for entry, spec in config.get("scenes", {}).items():
        wanted = spec.get("model")
        if wanted is None:
            continue
        for scene in groups[entry]:
            if scene not in study_scenes:
                continue
            if wanted != "auto":
                if wanted not in models:
                    raise ConfigError(f"scenes.{entry}.model", wanted, "names no model")
                chosen[scene] = (wanted, f"scenes.{entry}.model names it")
                continue
            resolved = (config.get(RESOLVED_KEY) or {}).get(scene)
            if resolved is None:
                raise ConfigError(f"scenes.{entry}.model", "auto",
                                  "is the ladder's pick, read before the study loads "
                                  "(read_study_config or the workflow: "
                                  "intruders.config.auto_models.with_auto_models)")
            if resolved["model"] not in models:
                raise ConfigError(f"scenes.{entry}.model", "auto",
                                  f"the ladder picked {resolved['model']}, which config.yaml "
                                  "no longer has")
            chosen[scene] = (resolved["model"], resolved["reason"])
    return chosen
