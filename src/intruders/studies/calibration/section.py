"""The calibration's section: candidate references released on their scenes, measured against the
paper's numbers (the computation: :mod:`intruders.studies.calibration.analysis`; the rules:
``calibration.smk``)."""

from __future__ import annotations

from collections.abc import Callable, Mapping
from dataclasses import dataclass
from typing import Any, ClassVar

from intruders.models import Model
from intruders.studies.base import Context, Publication, Runs


@dataclass(frozen=True)
class CalibrationSection:
    """``calibration``: each candidate's scenes (its own or the section's), the seeds, the pick."""

    key: ClassVar[str] = "calibration"
    candidates: Mapping[str, tuple[str, ...]]
    chosen: str
    seeds: tuple[int, ...]

    @classmethod
    def parse(cls, section: Mapping[str, Any], context: Context) -> CalibrationSection:
        wanted = list(section.get("scenes", []))
        candidates: dict[str, tuple[str, ...]] = {}
        for entry in section.get("candidates", []):
            name = entry.get("model")
            model = context.model("calibration.candidates.model", name)
            candidates[name] = context.scene_names("calibration.scenes",
                                                   entry.get("scenes", wanted))
            for scene in candidates[name]:
                context.check_scene(scene, model)
        if section.get("chosen") not in candidates:
            raise context.error("calibration.chosen", section.get("chosen"), "names no candidate")
        return cls(candidates, section["chosen"],
                   context.seeds_of("calibration.seeds", section.get("seeds")))

    def derived_models(self) -> Mapping[str, Model]:
        return {}

    def runs(self) -> Runs:
        return {model: [(scene, seed) for scene in scenes for seed in self.seeds]
                for model, scenes in self.candidates.items()}

    def publication(self, results: str, dataset_of: Callable[[str], str]) -> Publication:
        return Publication("calibration", (f"{results}/calibration/calibration.nc",),
                           tuple(f"{results}/calibration/calibration.{ext}"
                                 for ext in ("png", "pdf", "md")))
