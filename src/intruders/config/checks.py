"""The checks of a configuration's values that a JSON schema cannot make: one model's keys
against each other and the engine, a scene's geometry against a model's container, every number
finite and every name and path safe.  Each raises one :class:`ConfigError` naming the key and
the value, before any job starts (:mod:`intruders.config` runs them while resolving a study).
"""

from __future__ import annotations

import math
from dataclasses import asdict
from pathlib import Path
from typing import Any

from intruders.kernel.clumps import largest_shell_spacing_m
from intruders.kernel.engine import lammps_version
from intruders.kernel.lammps_input import required_styles
from intruders.kernel.native import KernelUnavailableError, library_path
from intruders.kernel.step_bounds import StepRefused, check_time_step
from intruders.layout import DEFAULT_RESULTS
from intruders.models import (
    BED_METHODS,
    DAMPING_MODELS,
    KERNELS,
    MAX_POUR_BATCHES,
    MAX_RELAX_CHUNKS,
    MAX_REST_LEAVE_OUT_FRACTION,
    NORMAL_MODELS,
    PAIR_STYLES,
    Model,
)
from intruders.safety import (
    ENGINE_SUFFIXES,
    MODEL_NAME,
    SCENE_NAME,
    name_problem,
    path_problem,
    results_dir_problem,
)
from intruders.scenes import Scene, overlapping_pairs
from intruders.simulate.far_field import check_margin as far_field_problem


def _short(text: str, limit: int = 120) -> str:
    """A key or value as a message shows it: a 10 000-character name would bury the reason."""
    return text if len(text) <= limit else f"{text[:limit // 2]}...({len(text)} characters)"


def _escaped(key: str) -> str:
    """A key as ``ascii()`` writes it, without the quotes: a look-alike letter (Cyrillic ``і``
    in ``twіns``) or a newline shows as its escape, not as the name it mimics."""
    return ascii(key)[1:-1]


class ConfigError(ValueError):
    """A bad configuration value: the message names the key and the value (both as ``ascii()``
    writes them)."""

    def __init__(self, key: str, value: Any, reason: str) -> None:
        self.key, self.value, self.reason = key, value, reason
        super().__init__(f"config error: {_short(_escaped(key))} = {_short(ascii(value))}: "
                         f"{reason}")


class ConfigFileError(ConfigError):
    """A config file that is not a YAML mapping: the message names the file and the line."""

    def __init__(self, path: str | Path, where: str, reason: str) -> None:
        self.key, self.value, self.reason = str(path), where, reason
        ValueError.__init__(self, f"config error: {path}{', ' + where if where else ''}: {reason}")


def number_in_range(key: str, value: Any, low: float, high: float, reason: str, *,
                    low_open: bool = False, high_open: bool = False) -> None:
    """A real number, not a bool (YAML's ``yes``), between ``low`` and ``high``; NaN fails."""
    ok = isinstance(value, (int, float)) and not isinstance(value, bool) and \
        (low < value if low_open else low <= value) and \
        (value < high if high_open else value <= high)
    if not ok:
        raise ConfigError(key, value, reason)


def positive(key: str, value: Any) -> None:
    if not isinstance(value, (int, float)) or isinstance(value, bool) or not value > 0:
        raise ConfigError(key, value, "must be a positive number")
    if not math.isfinite(value):
        raise ConfigError(key, value, "must be finite")


def _check_rolling(key: str, model: Model) -> None:
    """``rolling sds``'s torque is its spring's, capped by the coefficient times the normal
    force: a coefficient without a spring would leave every run as it was (measured: a 3D rung
    at coefficient 0.1 and no stiffness gave the base's runs to the last digit)."""
    c = model.contact
    for name in ("rolling_stiffness_N_m", "rolling_damping_N_s_m", "rolling_friction"):
        number_in_range(f"{key}.contact.{name}", getattr(c, name), 0.0, math.inf,
                        "must be a non-negative number", high_open=True)
    if c.rolling_friction > 0 and not c.rolling_stiffness_N_m > 0:
        raise ConfigError(f"{key}.contact.rolling_stiffness_N_m", c.rolling_stiffness_N_m,
                          f"must be positive where contact.rolling_friction is "
                          f"({c.rolling_friction:g}): rolling sds without a spring exerts no "
                          "torque, so the coefficient would change nothing")


def check_model(model: Model, installed: dict[str, frozenset[str]] | None = None,
                step_set_by: tuple[str, Any] | None = None) -> None:
    """Semantic checks of one model; ``installed`` are the engine's styles (None skips);
    ``step_set_by`` is the (key, value) that set the step, where not ``time_step_s`` itself."""
    key = f"models.{model.name}"
    if model.dimension not in (2, 3):
        raise ConfigError(f"{key}.dimension", model.dimension, "must be 2 or 3")
    positive(f"{key}.time_step_s", model.time_step_s)
    for section in ("container", "bed", "contact", "relax", "release", "shell", "restart"):
        for name, value in asdict(getattr(model, section)).items():
            where = f"{key}.{section}.{name}"
            if isinstance(value, tuple):
                for item in value:
                    if not isinstance(item, (int, float)) or item < 0:
                        raise ConfigError(where, item, "must be a non-negative number")
            elif name == "air_drag_Pa_s":  # 0: no air
                number_in_range(where, value, 0.0, 1.0, "must be a number in [0, 1] Pa s")
            elif value is None or name.endswith("gap_m") or name == "t_min_s" or (
                    name.startswith("rolling_")):
                continue
            elif name.endswith(("_m", "_s", "_Pa", "_kg_m3", "_m_s")):
                positive(where, value)
    positive(f"{key}.shell.mass_factor", model.shell.mass_factor)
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
    number_in_range(f"{key}.bed.lattice_gap_m", b.lattice_gap_m, 0.0, math.inf,
                    "must be a non-negative number", high_open=True)
    if b.fall_friction is not None:
        number_in_range(f"{key}.bed.fall_friction", b.fall_friction, 0.0, math.inf,
                        "must be a non-negative number, or null for contact.friction",
                        high_open=True)
    for where, count, most, why in (
            ("relax.max_chunks", model.relax.max_chunks, MAX_RELAX_CHUNKS,
             "past what one job can finish (a chunk of the full slab costs ~150 CPU s)"),
            ("bed.max_batches", b.max_batches, MAX_POUR_BATCHES,
             "a bed far deeper than any cell would fill long before")):
        number_in_range(f"{key}.{where}", count, 1, most,
                        f"must be a whole number from 1 to {most}: {why}")
        if not isinstance(count, int):
            raise ConfigError(f"{key}.{where}", count, "must be a whole number")
    number_in_range(f"{key}.relax.rest_leave_out_fastest_fraction",
                    model.relax.rest_leave_out_fastest_fraction, 0.0, MAX_REST_LEAVE_OUT_FRACTION,
                    f"must lie in [0, {MAX_REST_LEAVE_OUT_FRACTION}]: beyond a few flyers it "
                    "would hide a packing still on the move")
    if not 0.0 < model.contact.restitution <= 1.0:
        raise ConfigError(f"{key}.contact.restitution", model.contact.restitution,
                          "must lie in (0, 1]")
    if model.contact.normal_model not in NORMAL_MODELS:
        raise ConfigError(f"{key}.contact.normal_model", model.contact.normal_model,
                          f"unknown normal contact model (known: {NORMAL_MODELS})")
    _check_contact_form(key, model)
    _check_rolling(key, model)
    if model.engine.suffix is not None and model.engine.suffix not in ENGINE_SUFFIXES:
        raise ConfigError(f"{key}.engine.suffix", model.engine.suffix,
                          f"must be one of {ENGINE_SUFFIXES} or null")
    _check_kernel(key, model)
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


def check_kernel_built(model: Model) -> None:
    """A model released on the compiled kernel needs it built for the installed LAMMPS from the
    present sources (checked for the models a config releases: a catalogue's kernel models cost
    nothing where none runs)."""
    if model.engine.kernel != "compiled":
        return
    try:
        library_path(lammps_version())
    except KernelUnavailableError as missing:
        raise ConfigError(f"models.{model.name}.engine.kernel", model.engine.kernel,
                          str(missing)) from None


def _check_kernel(key: str, model: Model) -> None:
    """The compiled kernel is asked only for the law it holds (:mod:`intruders.kernel.native`)."""
    e, c = model.engine, model.contact
    if e.kernel not in KERNELS:
        raise ConfigError(f"{key}.engine.kernel", e.kernel, f"must be one of {KERNELS}")
    if e.kernel != "compiled":
        return
    why = "the compiled kernel holds hertz/material, tsuji or coeff_restitution, mindlin only"
    if c.pair_style != "granular":
        raise ConfigError(f"{key}.contact.pair_style", c.pair_style,
                          "must be granular with engine.kernel compiled (it stands in for pair "
                          "granular)")
    if c.normal_model != "hertz/material":
        raise ConfigError(f"{key}.contact.normal_model", c.normal_model, f"not compiled: {why}")
    if c.rolling_friction > 0:
        raise ConfigError(f"{key}.contact.rolling_friction", c.rolling_friction,
                          f"must be 0 with engine.kernel compiled: {why}")
    if e.suffix is not None:
        raise ConfigError(f"{key}.engine.suffix", e.suffix,
                          "must be null with engine.kernel compiled (the kernel has no variant)")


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
    if (why := far_field_problem(model)) is not None:
        raise ConfigError(f"{key}.release.freeze_beyond_m", r.freeze_beyond_m, why)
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
        check_name(f"models.{name}", name, MODEL_NAME)
        for ref in ("extends", "bed_from"):
            if isinstance(spec, dict) and spec.get(ref) is not None:
                check_name(f"models.{name}.{ref}", spec[ref], MODEL_NAME)
    for name, spec in (config.get("scenes") or {}).items():
        check_name(f"scenes.{name}", name, SCENE_NAME)
        labels = spec.get("labels") if isinstance(spec, dict) else None
        for label in labels or []:
            check_name(f"scenes.{name}.labels", label, SCENE_NAME)
        if labels and len(set(labels)) != len(labels):
            raise ConfigError(f"scenes.{name}.labels", labels, "labels must be distinct")
        for k, member in enumerate((spec or {}).get("intruders") or []):
            if isinstance(member, dict) and "label" in member:
                check_name(f"scenes.{name}.intruders[{k}].label", member["label"], SCENE_NAME)
    for key in ("results_dir", "committed_runs", "committed_beds"):
        if key in config:
            why = path_problem(config[key])
            if why:
                raise ConfigError(key, config[key], why)
    results = config.get("results_dir", DEFAULT_RESULTS)
    why = results_dir_problem(results)
    if why:
        raise ConfigError("results_dir", results, why)
    ladder = config.get("ladder") or {}
    paths = {f"ladder.{k}": ladder[k] for k in ("table",) if k in ladder}
    paths |= {f"committed_datasets.{m}": v
              for m, v in (config.get("committed_datasets") or {}).items()}
    for where, value in paths.items():
        why = path_problem(value)
        if why:
            raise ConfigError(where, value, why)


def check_name(key: str, value: Any, pattern: Any) -> None:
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
        positive(f"{key}.intruder.radius_m", member.radius_m)
        positive(f"{key}.intruder.length_m", member.length_m)
        positive(f"{key}.intruder.mass_kg", member.mass_kg)
        if member.x0_m < 0:
            raise ConfigError(f"{key}.x0_m", member.x0_m,
                              f"intruder {member.label} would cross the wall (x0 < 0)")
        if member.height_m < 0:
            raise ConfigError(f"{key}.height_m", member.height_m,
                              f"intruder {member.label} would start inside the bed")
        far_edge = member.x0_m + 2 * member.radius_m
        if 2 * member.radius_m > model.container.width_m:  # too big anywhere: not where it is
            raise ConfigError(f"{key}.intruder.radius_m", member.radius_m,
                              f"intruder {member.label} is {2 * member.radius_m:.4g} m across, "
                              f"wider than model {model.name}'s container "
                              f"(width {model.container.width_m} m)")
        if far_edge > model.container.width_m:
            raise ConfigError(f"{key}.x0_m", member.x0_m,
                              f"intruder {member.label} reaches x = {far_edge:.4g} m, outside "
                              f"model {model.name}'s container (width {model.container.width_m} m)")
        if model.dimension == 3 and member.length_m >= model.container.thickness_m:
            raise ConfigError(f"{key}.intruder.length_m", member.length_m,
                              f"a 3D intruder must fit between model {model.name}'s plates "
                              f"(thickness {model.container.thickness_m} m)")
        widest = largest_shell_spacing_m(model.bed.radius_min_m)
        if model.dimension == 3 and model.shell.lattice_spacing_m >= widest:
            raise ConfigError(f"models.{model.name}.shell.lattice_spacing_m",
                              model.shell.lattice_spacing_m,
                              f"must be below {widest:.4g} m, the smallest grain diameter / "
                              "(sqrt 2 - 1), or the smallest grains slip through the shell")
        top = model.bed.fill_height_m + member.height_m + 2 * member.radius_m
        if top > model.container.height_m:
            raise ConfigError(f"{key}.height_m", member.height_m,
                              f"intruder {member.label} tops at {top:.4g} m, above model "
                              f"{model.name}'s container (height {model.container.height_m} m)")
    for a, b, depth in overlapping_pairs(scene):
        raise ConfigError(f"{key}", scene.name,
                          f"intruders {a} and {b} overlap by {depth * 1000:.3g} mm")


def _check_contact_form(key: str, model: Model) -> None:
    """The damping and pair style exist, and ``hertz/history`` gets only what it can express."""
    c = model.contact
    if c.damping not in DAMPING_MODELS:
        raise ConfigError(f"{key}.contact.damping", c.damping, f"must be one of {DAMPING_MODELS}")
    if c.pair_style not in PAIR_STYLES:
        raise ConfigError(f"{key}.contact.pair_style", c.pair_style,
                          f"must be one of {PAIR_STYLES}")
    if c.damping_match_speed_m_s is not None:
        number_in_range(f"{key}.contact.damping_match_speed_m_s", c.damping_match_speed_m_s,
                        0.0, math.inf, "must be a positive speed (m/s), or null",
                        low_open=True, high_open=True)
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
