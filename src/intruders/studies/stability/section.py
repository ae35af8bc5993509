"""The stability study's section: the base model at every (stiffness, steps per contact) point,
each point an ordinary model derived at config load that runs past the step bound on purpose
(the computation: :mod:`intruders.studies.stability.analysis`; the rules: ``stability.smk``)."""

from __future__ import annotations

from collections.abc import Callable, Mapping
from dataclasses import dataclass
from typing import Any, ClassVar

from intruders.models import Model
from intruders.studies.base import Context, Publication, Runs
from intruders.studies.stability.analysis import sweep_model


@dataclass(frozen=True)
class StabilitySection:
    """``stability``: the sweep's scene released by every point model at every seed."""

    key: ClassVar[str] = "stability"
    base_model: str
    scene: str
    seeds: tuple[int, ...]
    t_max_s: float
    #: {point model name: (Young's modulus in Pa, steps per contact)}, E-major as configured
    points: Mapping[str, tuple[float, float]]
    point_models: Mapping[str, Model]

    @classmethod
    def parse(cls, section: Mapping[str, Any], context: Context) -> StabilitySection:
        base = context.model("stability.base_model", section.get("base_model"))
        scene = section.get("scene")
        if scene not in context.scenes:
            raise context.error("stability.scene", scene, "names no scene in scenes")
        context.check_scene(scene, base)
        t_max_s = float(section["t_max_s"])
        points: dict[str, tuple[float, float]] = {}
        made: dict[str, Model] = {}
        for e in section.get("youngs_modulus_Pa", []):
            for k in section.get("steps_per_contact", []):
                model = sweep_model(base, float(e), float(k), t_max_s)
                if model.name in context.models or model.name in made:
                    raise context.error("stability.steps_per_contact", k,
                                        f"its point's name {model.name} is already a model")
                context.check_model(model)  # the step bound is the one check it opts out of
                made[model.name] = model
                points[model.name] = (float(e), float(k))
        # the sweep's own default is one seed, not the study's: each point is a costly edge case
        seeds = context.seeds_of("stability.seeds", section.get("seeds", [1]))
        return cls(base.name, scene, seeds, t_max_s, points, made)

    def derived_models(self) -> Mapping[str, Model]:
        return self.point_models

    def runs(self) -> Runs:
        return {point: [(self.scene, seed) for seed in self.seeds] for point in self.points}

    def publication(self, results: str, dataset_of: Callable[[str], str]) -> Publication:
        where = f"{results}/stability/{self.base_model}"
        return Publication("stability", (f"{where}/stability.nc",),
                           tuple(f"{where}/{name}" for name in
                                 ("stability_map.png", "stability_map.pdf", "stability.md")))
