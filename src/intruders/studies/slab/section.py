"""The slab study's section: 3D slab rungs beside the committed 2D reference and the paper (the
computation: :mod:`intruders.studies.slab.analysis`; the rules: ``workflow/rules/slab.smk``)."""

from __future__ import annotations

from collections.abc import Callable, Mapping
from dataclasses import dataclass, field
from typing import Any, ClassVar

from intruders.layout import Layout
from intruders.models import Model
from intruders.safety import path_problem
from intruders.studies.base import Context, Publication, Runs


@dataclass(frozen=True)
class SlabSection:
    """``slab_study``: each rung's own seeds (and, where given, its own scenes among the
    section's, and the rung it is compared with: seed by seed on the same beds, unpaired on its
    own), the scenes, the committed 2D reference dataset."""

    key: ClassVar[str] = "slab_study"
    target: ClassVar[str] = "slab"
    #: run by run: a committed dataset's runs join the rung's released ones
    committed_stand_in: ClassVar[str | None] = "runs"
    table: ClassVar[str | None] = None
    models: Mapping[str, tuple[int, ...]]
    scenes: tuple[str, ...]
    reference_model: str
    reference_dataset: str
    model_scenes: Mapping[str, tuple[str, ...]] = field(default_factory=dict)
    #: rung -> the rung it is compared with (default: the first rung, when on its beds)
    compared_with: Mapping[str, str] = field(default_factory=dict)

    @classmethod
    def parse(cls, section: Mapping[str, Any], context: Context) -> SlabSection:
        scenes = context.scene_names("slab_study.scenes", list(section.get("scenes", [])))
        chosen: dict[str, tuple[int, ...]] = {}
        own_scenes: dict[str, tuple[str, ...]] = {}
        against: dict[str, str] = {}
        for name, entry in section.get("models", {}).items():
            model = context.model("slab_study.models", name)
            key = f"slab_study.models.{name}"
            seeds = entry.get("seeds") if isinstance(entry, Mapping) else entry
            chosen[name] = context.seeds_of(f"{key}.seeds" if isinstance(entry, Mapping)
                                            else key, seeds)
            if isinstance(entry, Mapping) and "scenes" in entry:
                own = context.scene_names(f"{key}.scenes", list(entry["scenes"]))
                outside = [scene for scene in own if scene not in scenes]
                if outside:
                    raise context.error(f"{key}.scenes", outside[0],
                                        "is not among slab_study.scenes")
                own_scenes[name] = own
            if isinstance(entry, Mapping) and "against" in entry:
                other = entry["against"]
                if other not in section.get("models", {}) or other == name:
                    raise context.error(f"{key}.against", other,
                                        "must name another rung of slab_study.models")
                context.model(f"{key}.against", other)
                # on the same beds: compared seed by seed; on other beds: unpaired (Welch)
                against[name] = other
            for scene in own_scenes.get(name, scenes):
                context.check_scene(scene, model)
        reference = dict(section.get("reference_2d") or {})
        context.model("slab_study.reference_2d.model", reference.get("model"))
        why = path_problem(reference.get("dataset"))
        if why:
            raise context.error("slab_study.reference_2d.dataset", reference.get("dataset"), why)
        return cls(chosen, scenes, reference["model"], reference["dataset"], own_scenes, against)

    def derived_models(self) -> Mapping[str, Model]:
        return {}

    def runs(self) -> Runs:
        return {model: [(scene, seed) for scene in self.model_scenes.get(model, self.scenes)
                        for seed in seeds]
                for model, seeds in self.models.items()}

    def publication(self, results: str, dataset_of: Callable[[str], str]) -> Publication:
        layout = Layout(results)
        table = layout.slab_table()
        return Publication("slab", (table.data,), (*table.shown, layout.slab_claims()))
