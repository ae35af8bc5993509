"""The sensitivity study's section: the base model and its one-knob points, derived at config
load (the computation: :mod:`intruders.studies.sensitivity.analysis`; the rules:
``sensitivity.smk``)."""

from __future__ import annotations

from collections.abc import Callable, Mapping
from dataclasses import dataclass, replace
from typing import Any, ClassVar

from intruders.kernel.step_bounds import step_like
from intruders.layout import Layout
from intruders.models import _SECTIONS, Model, deep_merge, model_from_dict
from intruders.studies.base import Context, Publication, Runs
from intruders.studies.sensitivity.analysis import check_knob, knob_points


@dataclass(frozen=True)
class SensitivitySection:
    """``sensitivity``: every point releases every scene at every seed on the base's beds."""

    key: ClassVar[str] = "sensitivity"
    target: ClassVar[str] = "sensitivity"
    #: none: it reads each run's bed packing, which an aggregated dataset does not keep
    committed_stand_in: ClassVar[str | None] = None
    table: ClassVar[str | None] = None
    base_model: str
    scenes: tuple[str, ...]
    seeds: tuple[int, ...]
    #: {model name: (dotted key, value)}, the base first as (``base``, None)
    points: Mapping[str, tuple[str, Any]]
    #: the points' models (the base not included: it is a config model)
    point_models: Mapping[str, Model]

    @classmethod
    def parse(cls, section: Mapping[str, Any], context: Context) -> SensitivitySection:
        base_name = section.get("base_model")
        base = context.model("sensitivity.base_model", base_name)
        base_data = context.resolved_dict(base_name)
        points: dict[str, tuple[str, Any]] = {base_name: ("base", None)}
        made: dict[str, Model] = {}
        for name, key, value in knob_points(section):
            why = check_knob(key, _SECTIONS)
            if why:
                raise context.error(f"sensitivity.knobs.{key}", value, why)
            group, _, parameter = key.partition(".")
            data = deep_merge(base_data, {group: {parameter: value}})
            data.pop("steps_per_contact", None)
            if group == "bed":
                data.pop("bed_from", None)  # another bed: the point pours its own
            else:
                data["bed_from"] = base.bed_model
            model = model_from_dict(name, data)
            # the base's steps per contact: the step follows the contact time
            model = replace(model, time_step_s=step_like(model, base))
            context.check_model(model)
            if name in context.models:
                raise context.error(f"sensitivity.knobs.{key}", value,
                                    f"its point's name {name} is already a model")
            made[name] = model
            points[name] = (key, value)
        scenes = context.scene_names("sensitivity.scenes", list(section.get("scenes", [])))
        for scene in scenes:
            for name in points:
                context.check_scene(scene, made.get(name) or base)
        return cls(base_name, scenes, context.seeds_of("sensitivity.seeds", section.get("seeds")),
                   points, made)

    def derived_models(self) -> Mapping[str, Model]:
        return self.point_models

    def runs(self) -> Runs:
        return {point: [(scene, seed) for scene in self.scenes for seed in self.seeds]
                for point in self.points}

    def publication(self, results: str, dataset_of: Callable[[str], str]) -> Publication:
        table = Layout(results).sensitivity_table(self.base_model)
        return Publication("sensitivity", (table.data,), table.shown)
