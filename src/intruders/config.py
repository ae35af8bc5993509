"""Study configuration: semantic checks on top of the JSON schema, and the resolved study.

``snakemake.utils.validate`` checks types and structure against ``workflow/schemas``; this module
checks what a schema cannot (geometry, engine capabilities) and raises one :class:`ConfigError`
naming the offending key and value, before any job starts.
"""

from __future__ import annotations

import hashlib
import json
import math
from dataclasses import asdict, dataclass, field, replace
from pathlib import Path
from typing import Any

from intruders.files import load_dataset
from intruders.kernel.engine import installed_styles
from intruders.kernel.lammps_input import required_styles
from intruders.models import (
    BED_METHODS,
    DAMPING_MODELS,
    NORMAL_MODELS,
    PAIR_STYLES,
    Model,
    deep_merge,
    model_from_dict,
    resolve_model_dict,
)
from intruders.safety import ENGINE_SUFFIXES, MODEL_NAME, SCENE_NAME, name_problem, path_problem
from intruders.scenes import Scene, expand_scenes, overlapping_pairs
from intruders.stability import StepRefused, check_time_step, step_bounds
from intruders.studies import SECTIONS, Runs, StudySection
from intruders.studies.ladder.analysis import select_model
from intruders.studies.ladder.section import DEFAULT_TABLE


class ConfigError(ValueError):
    """A bad configuration value: the message names the key and the value."""

    def __init__(self, key: str, value: Any, reason: str) -> None:
        self.key, self.value, self.reason = key, value, reason
        super().__init__(f"config error: {key} = {value!r}: {reason}")


class ConfigFileError(ConfigError):
    """A config file that is not a YAML mapping: the message names the file and the line."""

    def __init__(self, path: str | Path, where: str, reason: str) -> None:
        self.key, self.value, self.reason = str(path), where, reason
        ValueError.__init__(self, f"config error: {path}{', ' + where if where else ''}: {reason}")


@dataclass(frozen=True)
class Study:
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

    @property
    def models_in_use(self) -> tuple[str, ...]:
        """Study models and the models scenes chose for themselves."""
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

    @property
    def bed_owners(self) -> tuple[str, ...]:
        """Models whose beds must be prepared (the others borrow them)."""
        used = {self.models[m].bed_model for m in self.models_released}
        return tuple(sorted(used))

    def seeds_for_beds(self, model: str) -> list[int]:
        seeds = set()
        for user in self.models_released:
            if self.models[user].bed_model == model:
                seeds |= {seed for _, seed in self.runs_for(user)}
        return sorted(seeds)


def read_config_file(path: str | Path) -> dict[str, Any]:
    """A YAML config file as a dict, or :class:`ConfigError` naming the file and the line.

    Snakemake's own loader says only "not valid JSON or YAML"; the Snakefile reads its
    ``config.yaml`` through this first, so that a syntax error or an empty file is found with
    where it is.
    """
    import yaml  # noqa: PLC0415  (the package's simulation side does not need it)

    text = Path(path).read_text(encoding="utf-8")
    try:
        data = yaml.safe_load(text)
    except yaml.YAMLError as error:
        mark = getattr(error, "problem_mark", None)
        where = f"line {mark.line + 1}, column {mark.column + 1}" if mark else "somewhere"
        problem = getattr(error, "problem", None) or str(error)
        raise ConfigFileError(path, where, f"YAML syntax error: {problem}") from None
    if data is None:
        raise ConfigFileError(path, "", "the file is empty (a config maps keys to values)")
    if not isinstance(data, dict):
        raise ConfigFileError(path, "line 1", f"a config maps keys to values at its top level, "
                              f"this file holds a {type(data).__name__}")
    return data


#: the repository: where ``model_files`` paths are read from (the workflow's base directory)
REPO_ROOT = Path(__file__).resolve().parents[2]


def merge_model_files(config: dict[str, Any], root: str | Path = REPO_ROOT) -> dict[str, Any]:
    """The config with the model catalogue of ``model_files`` merged into ``models``.

    ``config.yaml`` names the catalogue (``model_files``: YAML files of ``name: model``, paths
    under ``root``) so that it says what to run in a page; models given in the config itself
    (``models``, e.g. from ``--config``) are merged over the catalogue's, key by key.  A model
    named in two files, or a file that is not a mapping, stops with the file's name.
    """
    files = config.get("model_files") or []
    if not isinstance(files, list):
        raise ConfigError("model_files", files, "must be a list of paths")
    catalogue: dict[str, Any] = {}
    where: dict[str, str] = {}
    for path in files:
        why = path_problem(path)
        if why:
            raise ConfigError("model_files", path, why)
        for name, spec in read_config_file(Path(root) / path).items():
            if name in catalogue:
                raise ConfigError(f"models.{name}", path, f"already defined in {where[name]}")
            catalogue[name], where[name] = spec, path
    for name, spec in (config.get("models") or {}).items():
        base = catalogue.get(name)
        catalogue[name] = (deep_merge(base, spec) if isinstance(base, dict)
                           and isinstance(spec, dict) else spec)
    merged = {k: v for k, v in config.items() if k != "model_files"}
    merged["models"] = catalogue
    return merged


def read_study_config(path: str | Path, root: str | Path = REPO_ROOT) -> dict[str, Any]:
    """A config file read as the workflow reads it: checked YAML, catalogue merged."""
    return merge_model_files(read_config_file(path), root)


def parse_seeds(value: Any) -> tuple[int, ...]:
    """``seeds: N`` means 1..N; a list gives the seeds themselves.  All must be positive ints."""
    if isinstance(value, bool):
        raise ConfigError("seeds", value, "must be a positive integer or a list of them")
    if isinstance(value, int):
        if value < 1:
            raise ConfigError("seeds", value, "must be a positive integer or a list of them")
        return tuple(range(1, value + 1))
    if isinstance(value, list) and value:
        for seed in value:
            if isinstance(seed, bool) or not isinstance(seed, int) or seed < 1:
                raise ConfigError("seeds", seed, "each seed must be a positive integer")
        if len(set(value)) != len(value):
            raise ConfigError("seeds", value, "seeds must be distinct")
        return tuple(value)
    raise ConfigError("seeds", value, "must be a positive integer or a list of them")


def _positive(key: str, value: Any) -> None:
    if not isinstance(value, (int, float)) or isinstance(value, bool) or not value > 0:
        raise ConfigError(key, value, "must be a positive number")
    if not math.isfinite(value):
        raise ConfigError(key, value, "must be finite")


def check_model(model: Model, installed: dict[str, frozenset[str]] | None = None,
                step_set_by: tuple[str, Any] | None = None) -> None:
    """Semantic checks of one model; ``installed`` are the engine's styles (None skips);
    ``step_set_by`` is the (key, value) that set the step, where not ``time_step_s`` itself."""
    key = f"models.{model.name}"
    if model.dimension not in (2, 3):
        raise ConfigError(f"{key}.dimension", model.dimension, "must be 2 or 3")
    _positive(f"{key}.time_step_s", model.time_step_s)
    for section in ("container", "bed", "contact", "relax", "release", "shell", "restart"):
        for name, value in asdict(getattr(model, section)).items():
            where = f"{key}.{section}.{name}"
            if isinstance(value, tuple):
                for item in value:
                    if not isinstance(item, (int, float)) or item < 0:
                        raise ConfigError(where, item, "must be a non-negative number")
            elif value is None or name.endswith("gap_m") or name == "t_min_s" or (
                    name.startswith("rolling_")):
                continue
            elif name.endswith(("_m", "_s", "_Pa", "_kg_m3", "_m_s")):
                _positive(where, value)
    b, c = model.bed, model.container
    if b.radius_min_m > b.radius_max_m:
        raise ConfigError(f"{key}.bed.radius_min_m", b.radius_min_m, "exceeds bed.radius_max_m")
    if b.radius_mode_m is not None and not b.radius_min_m <= b.radius_mode_m <= b.radius_max_m:
        raise ConfigError(f"{key}.bed.radius_mode_m", b.radius_mode_m,
                          "must lie between bed.radius_min_m and bed.radius_max_m")
    if b.fill_height_m >= c.height_m:
        raise ConfigError(f"{key}.bed.fill_height_m", b.fill_height_m,
                          f"must be below container.height_m = {c.height_m}")
    if b.method not in BED_METHODS:
        raise ConfigError(f"{key}.bed.method", b.method, f"unknown method (known: {BED_METHODS})")
    if not isinstance(b.lattice_gap_m, (int, float)) or isinstance(b.lattice_gap_m, bool) or \
            not 0.0 <= b.lattice_gap_m < math.inf:
        raise ConfigError(f"{key}.bed.lattice_gap_m", b.lattice_gap_m,
                          "must be a non-negative number")
    if b.fall_friction is not None and (
            not isinstance(b.fall_friction, (int, float)) or isinstance(b.fall_friction, bool)
            or not 0.0 <= b.fall_friction < math.inf):
        raise ConfigError(f"{key}.bed.fall_friction", b.fall_friction,
                          "must be a non-negative number, or null for contact.friction")
    if not 0.0 < model.contact.restitution <= 1.0:
        raise ConfigError(f"{key}.contact.restitution", model.contact.restitution,
                          "must lie in (0, 1]")
    if model.contact.normal_model not in NORMAL_MODELS:
        raise ConfigError(f"{key}.contact.normal_model", model.contact.normal_model,
                          f"unknown normal contact model (known: {NORMAL_MODELS})")
    _check_contact_form(key, model)
    if model.engine.suffix is not None and model.engine.suffix not in ENGINE_SUFFIXES:
        raise ConfigError(f"{key}.engine.suffix", model.engine.suffix,
                          f"must be one of {ENGINE_SUFFIXES} or null")
    _check_cross_keys(model)
    if b.method == "lattice":
        if model.dimension != 3:
            raise ConfigError(f"{key}.bed.method", b.method, "is for 3D models only")
        nx, ny = model.lattice_columns()
        if nx < 1 or ny < 1:
            raise ConfigError(f"{key}.bed.lattice_gap_m", b.lattice_gap_m,
                              "no lattice cell of the largest grain diameter plus this gap fits "
                              "between the container's walls")
        top = model.lattice_height_bound_m()
        if top > c.height_m:
            raise ConfigError(f"{key}.container.height_m", c.height_m,
                              f"too low for the loose lattice of bed.method lattice: its "
                              f"{model.target_grain_count()} grains stack up to about {top:.3f} m")
    try:
        check_time_step(model)  # the very check every job runs first: here it stops `-n` too
    except StepRefused as refused:
        where, value = step_set_by or ("time_step_s", model.time_step_s)
        raise ConfigError(f"{key}.{where}", value, str(refused).partition(": ")[2]) from None
    if installed is not None:
        for category, style in required_styles(model):
            if style not in installed.get(category, frozenset()):
                culprit = "engine.suffix" if model.engine.suffix else "dimension"
                value = model.engine.suffix or model.dimension
                raise ConfigError(f"{key}.{culprit}", value,
                                  f"needs {category} style '{style}', which the installed "
                                  "LAMMPS lacks")


def _check_cross_keys(model: Model) -> None:
    """Rules between keys of one model: the run's times, the grains against the container."""
    key = f"models.{model.name}"
    r, b, c = model.release, model.bed, model.container
    # the rest rule's times matter only where the rule is on
    timed = ("sample_interval_s", "t_min_s", "rest_hold_s") if r.stop_at_rest else (
        "sample_interval_s",)
    for name in timed:
        if getattr(r, name) > r.t_max_s:
            raise ConfigError(f"{key}.release.{name}", getattr(r, name),
                              f"exceeds release.t_max_s = {r.t_max_s}")
    if r.movie_interval_s is not None and r.movie_interval_s > r.t_max_s:
        raise ConfigError(f"{key}.release.movie_interval_s", r.movie_interval_s,
                          f"exceeds release.t_max_s = {r.t_max_s}")
    if not 0.0 < r.max_overlap_fraction <= 1.0:
        raise ConfigError(f"{key}.release.max_overlap_fraction", r.max_overlap_fraction,
                          "must lie in (0, 1]")
    if 2 * b.radius_max_m >= c.width_m:
        raise ConfigError(f"{key}.bed.radius_max_m", b.radius_max_m,
                          f"a grain must fit in the container's width ({c.width_m} m)")
    if model.dimension == 3 and 2 * b.radius_max_m >= c.thickness_m:
        raise ConfigError(f"{key}.bed.radius_max_m", b.radius_max_m,
                          f"a grain must fit between the plates ({c.thickness_m} m apart)")


def check_snapshot_times(name: str, data: dict[str, Any], model: Model) -> None:
    """Snapshot times a model sets itself must lie within its run (the defaults, the paper's
    0-0.62 s, are taken where the run reaches them)."""
    times = (data.get("release") or {}).get("snapshot_times_s")
    for t in times or ():
        if not 0.0 <= t <= model.release.t_max_s:
            raise ConfigError(f"models.{name}.release.snapshot_times_s", t,
                              f"must lie within the run, 0 to release.t_max_s = "
                              f"{model.release.t_max_s}")


def check_config_values(config: dict[str, Any]) -> None:
    """Before anything is resolved: every number finite, every name a name, every path safe.

    JSON-schema bounds let NaN through (every comparison with NaN is false), and a name or path
    from config reaches folder names and LAMMPS commands (:mod:`intruders.safety`).
    """
    _check_finite("", config)
    for name, spec in (config.get("models") or {}).items():
        _check_name(f"models.{name}", name, MODEL_NAME)
        for ref in ("extends", "bed_from"):
            if isinstance(spec, dict) and spec.get(ref) is not None:
                _check_name(f"models.{name}.{ref}", spec[ref], MODEL_NAME)
    for name, spec in (config.get("scenes") or {}).items():
        _check_name(f"scenes.{name}", name, SCENE_NAME)
        labels = spec.get("labels") if isinstance(spec, dict) else None
        for label in labels or []:
            _check_name(f"scenes.{name}.labels", label, SCENE_NAME)
        if labels and len(set(labels)) != len(labels):
            raise ConfigError(f"scenes.{name}.labels", labels, "labels must be distinct")
        for k, member in enumerate((spec or {}).get("intruders") or []):
            if isinstance(member, dict) and "label" in member:
                _check_name(f"scenes.{name}.intruders[{k}].label", member["label"], SCENE_NAME)
    if "results_dir" in config:
        why = path_problem(config["results_dir"])
        if why:
            raise ConfigError("results_dir", config["results_dir"], why)
    ladder = config.get("ladder") or {}
    paths = {f"ladder.{k}": ladder[k] for k in ("reference_dataset", "table") if k in ladder}
    paths |= {f"ladder.committed_datasets.{m}": v
              for m, v in (ladder.get("committed_datasets") or {}).items()}
    for where, value in paths.items():
        why = path_problem(value)
        if why:
            raise ConfigError(where, value, why)


def _check_name(key: str, value: Any, pattern: Any) -> None:
    why = name_problem(value, pattern)
    if why:
        raise ConfigError(key, value, why)


def _check_finite(key: str, value: Any) -> None:
    """NaN or infinity anywhere in the config stops it, with the dotted key."""
    if isinstance(value, float) and not math.isfinite(value):
        raise ConfigError(key or "config", value, "must be a finite number")
    if isinstance(value, dict):
        for name, item in value.items():
            _check_finite(f"{key}.{name}" if key else str(name), item)
    elif isinstance(value, list):
        for index, item in enumerate(value):
            _check_finite(f"{key}[{index}]", item)


def check_scene(scene: Scene, model: Model) -> None:
    """Geometry checks of a scene against a model's container."""
    key = f"scenes.{scene.name}"
    if not scene.intruders:
        raise ConfigError(f"{key}.intruders", [], "a scene needs at least one intruder")
    for member in scene.intruders:
        _positive(f"{key}.intruder.radius_m", member.radius_m)
        _positive(f"{key}.intruder.length_m", member.length_m)
        _positive(f"{key}.intruder.mass_kg", member.mass_kg)
        if member.x0_m < 0:
            raise ConfigError(f"{key}.x0_m", member.x0_m,
                              f"intruder {member.label} would cross the wall (x0 < 0)")
        if member.height_m < 0:
            raise ConfigError(f"{key}.height_m", member.height_m,
                              f"intruder {member.label} would start inside the bed")
        far_edge = member.x0_m + 2 * member.radius_m
        if far_edge > model.container.width_m:
            raise ConfigError(f"{key}.x0_m", member.x0_m,
                              f"intruder {member.label} reaches x = {far_edge:.4g} m, outside "
                              f"model {model.name}'s container (width {model.container.width_m} m)")
        if model.dimension == 3 and member.length_m >= model.container.thickness_m:
            raise ConfigError(f"{key}.intruder.length_m", member.length_m,
                              f"a 3D intruder must fit between model {model.name}'s plates "
                              f"(thickness {model.container.thickness_m} m)")
        if model.dimension == 3 and model.shell.lattice_spacing_m >= 2 * model.bed.radius_min_m:
            raise ConfigError(f"models.{model.name}.shell.lattice_spacing_m",
                              model.shell.lattice_spacing_m,
                              "must be below the smallest grain diameter "
                              f"({2 * model.bed.radius_min_m} m), or grains slip into the shell")
        top = model.bed.fill_height_m + member.height_m + 2 * member.radius_m
        if top > model.container.height_m:
            raise ConfigError(f"{key}.height_m", member.height_m,
                              f"intruder {member.label} tops at {top:.4g} m, above model "
                              f"{model.name}'s container (height {model.container.height_m} m)")
    for a, b, depth in overlapping_pairs(scene):
        raise ConfigError(f"{key}", scene.name,
                          f"intruders {a} and {b} overlap by {depth * 1000:.3g} mm")


def load_study(config: dict[str, Any], check_engine: bool = True) -> Study:
    """Resolve and check the whole configuration; raise :class:`ConfigError` on the first fault."""
    check_config_values(config)
    seeds = parse_seeds(config.get("seeds", 1))
    raw_models: dict[str, dict[str, Any]] = config.get("models", {})
    models: dict[str, Model] = {}
    installed = None
    if check_engine:
        installed = installed_styles()
    for name in raw_models:
        try:
            data = resolve_model_dict(name, raw_models)
        except KeyError as missing:
            raise ConfigError(f"models.{name}.extends", str(missing.args[0]),
                              "names no model") from None
        except ValueError as cycle:
            raise ConfigError(f"models.{name}.extends", raw_models[name].get("extends"),
                              str(cycle)) from None
        models[name] = model_from_dict(name, data)
        if "steps_per_contact" in data:
            _positive(f"models.{name}.steps_per_contact", data["steps_per_contact"])
            models[name] = replace(models[name], time_step_s=step_bounds(
                models[name]).limiting_time_s / float(data["steps_per_contact"]))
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
            _check_name(f"scenes.{name}", scene.name, SCENE_NAME)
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
    resolver = _Resolver(models, raw_models, scenes, groups, seeds, installed)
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
    return Study(models, scenes, seeds, study_models, tuple(study_scenes), scene_models,
                 sections)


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
        return resolve_model_dict(name, self.raw_models)


def expand_entries(entries: list[str], groups: dict[str, list[str]]) -> list[str]:
    """Scene names of config entries: a scene group (``single``) stands for its scenes."""
    return [scene for entry in entries for scene in groups.get(entry, [entry])]


def _scene_models(config: dict[str, Any], groups: dict[str, list[str]], study_scenes: list[str],
                  models: dict[str, Model]) -> dict[str, tuple[str, str]]:
    """Models that scenes ask for: a named one, or ``auto`` (the ladder's data decides)."""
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
            tolerance = spec.get("tolerance")
            if tolerance is None:
                raise ConfigError(f"scenes.{entry}.tolerance", None, "model: auto needs one")
            table_path = Path((config.get("ladder") or {}).get("table", DEFAULT_TABLE))
            if not table_path.exists():
                raise ConfigError(f"scenes.{entry}.model", "auto",
                                  f"needs the ladder's table {table_path}: run `snakemake ladder`")
            pick, why = select_model(load_dataset(table_path), float(tolerance), scene)
            if pick is None:
                raise ConfigError(f"scenes.{entry}.tolerance", tolerance, why)
            if pick not in models:
                raise ConfigError(f"scenes.{entry}.model", "auto",
                                  f"the ladder picked {pick}, which config.yaml no longer has")
            chosen[scene] = (pick, f"auto at tolerance {tolerance:g}: {why}")
    return chosen


def _check_contact_form(key: str, model: Model) -> None:
    """The damping and pair style exist, and ``hertz/history`` gets only what it can express."""
    c = model.contact
    if c.damping not in DAMPING_MODELS:
        raise ConfigError(f"{key}.contact.damping", c.damping, f"must be one of {DAMPING_MODELS}")
    if c.pair_style not in PAIR_STYLES:
        raise ConfigError(f"{key}.contact.pair_style", c.pair_style,
                          f"must be one of {PAIR_STYLES}")
    speed = c.damping_match_speed_m_s
    if speed is not None and (isinstance(speed, bool) or not isinstance(speed, (int, float))
                              or not 0.0 < speed < math.inf):
        raise ConfigError(f"{key}.contact.damping_match_speed_m_s", speed,
                          "must be a positive speed (m/s), or null")
    if c.pair_style != "hertz/history":
        return
    why = "gran/hertz/history cannot express it"
    if c.damping != "coeff_restitution":
        raise ConfigError(f"{key}.contact.damping", c.damping,
                          "must be coeff_restitution with pair_style hertz/history (its damping "
                          "is matched to the true restitution)")
    if c.normal_model != "hertz/material":
        raise ConfigError(f"{key}.contact.normal_model", c.normal_model, f"is not Hertz: {why}")
    if c.rolling_friction > 0:
        raise ConfigError(f"{key}.contact.rolling_friction", c.rolling_friction,
                          f"must be 0 with pair_style hertz/history: {why}")
    if c.intruder_friction is not None:
        raise ConfigError(f"{key}.contact.intruder_friction", c.intruder_friction,
                          f"must be null with pair_style hertz/history: {why}")
    if not c.restitution < 1.0:
        raise ConfigError(f"{key}.contact.restitution", c.restitution,
                          "must be below 1 with pair_style hertz/history")


def config_hash(*parts: Any) -> str:
    """Short stable hash of config fragments (canonical JSON), for provenance attributes."""
    text = json.dumps(parts, sort_keys=True, default=str)
    return hashlib.sha256(text.encode()).hexdigest()[:16]
