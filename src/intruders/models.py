"""Model parameters: how a scene is simulated (dimension, contacts, grains, time step, stop rules).

A model is plain data from ``config.yaml``; this module turns it into a typed, validated
:class:`Model` (its sections: :mod:`intruders.model_sections`) and derives the physical
quantities the input builder needs.  All values are SI.

Physics choices made here (see also ``docs/physics.md``):

* **2D mass convention.**  A 2D run is a slice that stands for the whole Hele-Shaw cell of
  thickness ``container.thickness_m`` (5.3 cm).  The intruder disk carries the full mass of the
  cylinder (0.255 kg for the paper's intruder), and each grain disk of radius r carries
  ``rho_grain * pi r^2 * thickness * phi3d / phi2d``, so that the 2D bed weighs, per unit area of
  the plane, what the 3D bed of packing ``phi3d`` = 0.65 weighs, given the 2D packing ``phi2d`` that
  disks reach (about 0.84).  The intruder-to-bed density ratio thus matches the experiment.
  Disks rotate with the inertia of a disk (1/2 m r^2, ``fix nve/sphere disc``).
* **Contact law.**  ``pair_style granular`` with ``hertz/material`` (Young's modulus E, Poisson
  ratio nu), Mindlin tangential stiffness derived from E and nu with Coulomb friction mu, and
  ``tsuji`` damping parameterised by the coefficient of restitution e.  The paper's Kn and Kt have
  no stated units; we take its material values (E, e, nu, mu) instead, and treat E as a model knob.
  Measured in LAMMPS 22 Jul 2025: ``damping tsuji`` with e = 0.1 gives a head-on restitution of
  0.235 (velocity-independent), ``damping coeff_restitution`` gives 0.100; the models built before
  this was known keep ``tsuji`` (their identities and results), see
  :mod:`intruders.kernel.contact_law`.
"""

from __future__ import annotations

import math
from dataclasses import MISSING, Field, asdict, dataclass, field, fields, replace
from typing import Any

from intruders.model_sections import (  # noqa: F401  (re-exported: a model and its sections)
    BED_METHODS,
    DAMPING_MODELS,
    KERNELS,
    MAX_POUR_BATCHES,
    MAX_RELAX_CHUNKS,
    MAX_REST_LEAVE_OUT_FRACTION,
    MAX_SEED,
    MAX_SEED_COUNT,
    NORMAL_MODELS,
    PAIR_STYLES,
    Bed,
    Contact,
    Container,
    Engine,
    Relax,
    Release,
    Restart,
    Shell,
)

GRAVITY_M_S2 = 9.81


@dataclass(frozen=True)
class Model:
    """A complete simulation model; see the module docstring for the physics conventions."""

    name: str
    dimension: int = 2
    time_step_s: float = 2.0e-6
    #: name of the model whose relaxed beds this one releases on (same grains and container)
    bed_from: str | None = None
    #: refuse to run beyond the analytic hard bound on the step (``intruders.kernel.step_bounds``);
    #: the paper's model sets it false to run as written, and records its verdict
    enforce_step_bound: bool = True
    container: Container = field(default_factory=Container)
    bed: Bed = field(default_factory=Bed)
    contact: Contact = field(default_factory=Contact)
    relax: Relax = field(default_factory=Relax)
    release: Release = field(default_factory=Release)
    shell: Shell = field(default_factory=Shell)
    engine: Engine = field(default_factory=Engine)
    restart: Restart = field(default_factory=Restart)

    @property
    def vertical_axis(self) -> int:
        """Index of the vertical coordinate in LAMMPS: y in 2D (its 2D plane is x-y), z in 3D."""
        return 1 if self.dimension == 2 else 2

    def intruder_mass_kg(self, cylinder_mass_kg: float) -> float:
        """An intruder's mass as modelled: the scene's cylinder scaled by ``shell.mass_factor``
        in 3D (2D disks carry the cylinder's mass, the 2D mass convention)."""
        factor = self.shell.mass_factor if self.dimension == 3 else 1.0
        return cylinder_mass_kg * factor

    @property
    def disk_mass_thickness_m(self) -> float:
        """Thickness of material a 2D grain disk stands for (the 2D mass convention)."""
        b = self.bed
        return self.container.thickness_m * b.packing_fraction_3d / b.packing_fraction_2d

    def grain_mass_kg(self, radius_m: float) -> float:
        """Mass of a grain of the given radius under this model's convention."""
        rho = self.bed.density_kg_m3
        if self.dimension == 2:
            return rho * math.pi * radius_m**2 * self.disk_mass_thickness_m
        return rho * 4.0 / 3.0 * math.pi * radius_m**3

    @property
    def grain_areal_density_kg_m2(self) -> float:
        """``density/disc`` value for LAMMPS in 2D: mass per unit disk area (kg/m^2)."""
        return self.bed.density_kg_m3 * self.disk_mass_thickness_m

    def target_grain_count(self) -> int:
        """Grains needed to fill the container to ``bed.fill_height_m`` at the expected packing."""
        b, c = self.bed, self.container
        a, r = b.radius_min_m, b.radius_max_m
        if self.dimension == 2:
            mean_area = (math.pi * (a * a + a * r + r * r) / 3.0 if b.radius_mode_m is None
                         else math.pi * b.radius_moment(2))
            return math.ceil(b.packing_fraction_2d * c.width_m * b.fill_height_m / mean_area)
        mean_volume = (4.0 / 3.0 * math.pi * (a + r) * (a * a + r * r) / 4.0
                       if b.radius_mode_m is None else 4.0 / 3.0 * math.pi * b.radius_moment(3))
        volume = c.width_m * c.thickness_m * b.fill_height_m
        return math.ceil(b.packing_fraction_3d * volume / mean_volume)

    def lattice_columns(self) -> tuple[int, int]:
        """Columns of a lattice bed along the width (x) and the thickness (y).

        The pitch is at least the largest grain diameter plus ``bed.lattice_gap_m``, so grains in
        different columns cannot touch whatever their jitter
        (:func:`intruders.simulate.bed.plan_lattice`).
        """
        b, c = self.bed, self.container
        cell = 2 * b.radius_max_m + b.lattice_gap_m
        return (max(0, math.floor(c.width_m / cell)), max(0, math.floor(c.thickness_m / cell)))

    def lattice_height_bound_m(self) -> float:
        """Top (m) of a lattice bed's highest column, bounded from above: a column of n grains
        stacked without gain from the jitter (each adds its diameter and the gap: a grain beside
        the one below it sits lower) has mean height n (2 <r> + gap) and standard deviation
        2 sigma_r sqrt(n); the bound adds four of them (the highest of a few hundred columns
        lies about three above the mean).  A container this high holds the lattice."""
        b = self.bed
        nx, ny = self.lattice_columns()
        per_column = math.ceil(self.target_grain_count() / max(1, nx * ny))
        sigma_r = math.sqrt(max(0.0, b.radius_moment(2) - b.radius_moment(1) ** 2))
        return (per_column * (2 * b.radius_moment(1) + b.lattice_gap_m) + b.lattice_gap_m
                + 4 * 2 * sigma_r * math.sqrt(per_column))

    @property
    def bed_model(self) -> str:
        """The model whose beds this model uses: itself unless ``bed_from`` says otherwise."""
        return self.bed_from or self.name

    def steps(self, duration_s: float) -> int:
        """Number of steps covering ``duration_s`` (at least one)."""
        return max(1, round(duration_s / self.time_step_s))


_SECTIONS = {
    "container": Container,
    "bed": Bed,
    "contact": Contact,
    "relax": Relax,
    "release": Release,
    "shell": Shell,
    "engine": Engine,
    "restart": Restart,
}

#: sections that control how a run is carried out but never what it computes
RUN_CONTROL = ("restart",)


def describe(model: Model) -> str:
    """One line of what sets a model apart on a chart: physics first, then numerics (SI)."""
    c, b = model.contact, model.bed
    cell = f"{model.container.width_m * 100:g} cm cell"
    if model.release.cut_beyond_m is not None:
        cell += f" cut {model.release.cut_beyond_m * 100:g} cm beyond"
    if model.release.freeze_beyond_m is not None:
        cell += f", grains frozen {model.release.freeze_beyond_m * 100:g} cm from the intruders"
    if model.release.air_drag_Pa_s:
        cell += f", air drag {model.release.air_drag_Pa_s:.2g} Pa s"
    body = ""
    if model.dimension == 3:  # the intruder's clump and mass (2D ignores the shell)
        body = f", clump spheres {model.shell.lattice_spacing_m * 1e3:g} mm"
        if model.shell.mass_factor != 1.0:
            body += f", intruder mass x{model.shell.mass_factor:g}"
    engine = ", compiled kernel" if model.engine.kernel == "compiled" else ""
    return (f"{model.dimension}D, mu {c.friction:g}, rolling {c.rolling_friction:g}, "
            f"E {c.youngs_modulus_Pa:.2g} Pa, dt {model.time_step_s * 1e6:.2g} us, grains "
            f"{b.radius_min_m * 1e3:g}-{b.radius_max_m * 1e3:g} mm, {cell}{body}{engine}")


#: bed keys that only a lattice bed reads: a pour's identity leaves them out, so that models
#: poured before they existed keep their hashes (and their beds and runs)
LATTICE_KEYS = ("method", "lattice_gap_m", "fall_youngs_modulus_Pa", "fall_friction",
                "fall_damping_time_s", "fall_rest_rms_speed_m_s", "fall_max_s")


def same_but_intruder(model: Model, other: Model) -> bool:
    """Whether ``model`` is ``other`` in everything but its name and the intruder's body
    (``shell``: mass factor, clump spheres): the same grains, beds, contacts and step, so that
    what the ladder measured of ``other``'s numerics speaks for ``model``'s.  The same beds: one
    may release on the other's (``bed_from``)."""
    return (replace(model, name=other.name, shell=other.shell, bed_from=other.bed_from) == other
            and model.bed_model == other.bed_model)


#: the keys every identity held when identities took their present rule (2026-12-25): these, and
#: any other key only where the model sets it off its default.  A key added since (a new knob)
#: therefore moves no existing identity, so no committed run or bed is planned again.
BASELINE_IDENTITY_KEYS = frozenset({
    "name", "dimension", "time_step_s", "bed_from", "enforce_step_bound",
    "container.width_m", "container.height_m", "container.thickness_m",
    "bed.fill_height_m", "bed.radius_min_m", "bed.radius_max_m", "bed.density_kg_m3",
    "bed.packing_fraction_3d", "bed.packing_fraction_2d", "bed.radius_mode_m",
    "bed.batch_band_height_m", "bed.batch_area_fraction", "bed.batch_gap_m", "bed.batch_settle_s",
    "bed.max_batches", "bed.method", "bed.lattice_gap_m", "bed.fall_youngs_modulus_Pa",
    "bed.fall_friction", "bed.fall_damping_time_s", "bed.fall_rest_rms_speed_m_s",
    "bed.fall_max_s",
    "contact.youngs_modulus_Pa", "contact.poisson_ratio", "contact.restitution",
    "contact.friction", "contact.wall_friction", "contact.normal_model",
    "contact.rolling_stiffness_N_m", "contact.rolling_damping_N_s_m", "contact.rolling_friction",
    "contact.intruder_friction",
    "relax.chunk_s", "relax.rest_rms_speed_m_s", "relax.max_chunks",
    "release.t_max_s", "release.sample_interval_s", "release.stop_at_rest",
    "release.rest_displacement_m", "release.rest_hold_s", "release.t_min_s",
    "release.max_overlap_fraction", "release.snapshot_times_s", "release.movie_interval_s",
    "release.max_cpu_s", "release.cut_beyond_m", "release.bottom_gap_m",
    "shell.lattice_spacing_m", "shell.filled",
    "engine.neighbor_skin_m", "engine.suffix",
})


def _default(spec: Field) -> Any:
    """A dataclass field's default (MISSING where it has none)."""
    if spec.default_factory is not MISSING:
        return asdict(spec.default_factory())
    return spec.default


def model_dict(model: Model) -> dict[str, Any]:
    """The model as a dict: the :data:`BASELINE_IDENTITY_KEYS`, every other key the model sets
    off its default, less the keys its choices do not read (a pour's lattice keys,
    ``damping_match_speed_m_s`` but under ``hertz/history``)."""
    data = asdict(model)
    for spec in fields(Model):
        section = _SECTIONS.get(spec.name)
        if section is None:
            if spec.name not in BASELINE_IDENTITY_KEYS and data[spec.name] == _default(spec):
                data.pop(spec.name)
            continue
        for key in fields(section):
            path = f"{spec.name}.{key.name}"
            if path not in BASELINE_IDENTITY_KEYS and data[spec.name][key.name] == _default(key):
                data[spec.name].pop(key.name)
    # hertz/history reads its match speed: it enters with the style, even at its default
    if model.contact.pair_style == "granular":
        data["contact"].pop("damping_match_speed_m_s", None)
    else:
        data["contact"]["damping_match_speed_m_s"] = model.contact.damping_match_speed_m_s
    if model.bed.method == "pour":
        for key in LATTICE_KEYS:
            data["bed"].pop(key, None)
    return data


def model_identity(model: Model) -> dict[str, Any]:
    """The model as a dict without its run-control sections (nor the bed keys its preparation
    does not read): what config hashes are taken of, so that e.g. a new restart interval
    neither re-runs nor re-labels anything."""
    data = model_dict(model)
    for key in RUN_CONTROL:
        data.pop(key, None)
    return data


def deep_merge(base: dict[str, Any], override: dict[str, Any]) -> dict[str, Any]:
    """Recursively merge ``override`` into a copy of ``base`` (override wins)."""
    merged = dict(base)
    for key, value in override.items():
        if isinstance(value, dict) and isinstance(merged.get(key), dict):
            merged[key] = deep_merge(merged[key], value)
        else:
            merged[key] = value
    return merged


def resolve_model_dict(name: str, models: dict[str, dict[str, Any]],
                       resolved: dict[str, dict[str, Any]] | None = None) -> dict[str, Any]:
    """The model's config with its ``extends`` chain applied (parents first).

    ``resolved`` keeps every model resolved so far (pass the same dict for every model of a
    catalogue): a chain is then walked only down to its first model already resolved, and each
    model is merged once, so resolving a whole catalogue costs its total size, not the square of
    its deepest chain's length (a 5 000-deep chain took minutes).  KeyError names a missing
    parent; ValueError, a cycle.
    """
    memo: dict[str, dict[str, Any]] = {} if resolved is None else resolved
    chain: list[str] = []
    seen: set[str] = set()
    current: str | None = name
    while current is not None and current not in memo:
        if current in seen:
            raise ValueError(f"models.{name}.extends: cycle through {' -> '.join(chain)}")
        chain.append(current)
        seen.add(current)
        if current not in models:
            raise KeyError(current)
        current = models[current].get("extends")
    merged: dict[str, Any] = memo[current] if current is not None else {}
    for link in reversed(chain):
        merged = deep_merge(merged, {k: v for k, v in models[link].items() if k != "extends"})
        memo[link] = merged
    return merged


def model_from_dict(name: str, data: dict[str, Any]) -> Model:
    """Build a :class:`Model` from a resolved config dict (unknown keys are schema errors)."""
    kwargs: dict[str, Any] = {"name": name}
    for key, value in data.items():
        if key in _SECTIONS:
            section = _SECTIONS[key]
            allowed = {f.name for f in fields(section)}
            values = {k: tuple(v) if isinstance(v, list) else v
                      for k, v in value.items() if k in allowed}
            kwargs[key] = section(**values)
        elif key in ("dimension", "time_step_s", "bed_from", "enforce_step_bound"):
            kwargs[key] = value
    return Model(**kwargs)
