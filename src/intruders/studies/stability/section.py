"""The stability study's section: the base model (and each model of ``also``) at every
(stiffness, steps per contact) point, each point an ordinary model derived at config load that
runs past the step bound on purpose
(the computation: :mod:`intruders.studies.stability.analysis`; the rules: ``stability.smk``)."""

from __future__ import annotations

from collections.abc import Callable, Mapping
from dataclasses import dataclass
from typing import Any, ClassVar

from intruders.layout import Layout
from intruders.models import Model
from intruders.studies.base import Context, Publication, Runs
from intruders.studies.stability.analysis import sweep_model


@dataclass(frozen=True)
class StabilitySection:
    """``stability``: the sweep's scene released by every point model at every seed."""

    key: ClassVar[str] = "stability"
    target: ClassVar[str] = "stability"
    #: none: its points are derived models no committed dataset holds
    committed_stand_in: ClassVar[str | None] = None
    table: ClassVar[str | None] = None
    base_model: str
    scene: str
    seeds: tuple[int, ...]
    t_max_s: float
    #: {point model name: (Young's modulus in Pa, steps per contact)}, E-major as configured,
    #: every base model's
    points: Mapping[str, tuple[float, float]]
    point_models: Mapping[str, Model]
    #: {point model name: the model it sweeps}
    point_bases: Mapping[str, str]

    @classmethod
    def parse(cls, section: Mapping[str, Any], context: Context) -> StabilitySection:
        base = context.model("stability.base_model", section.get("base_model"))
        scene = section.get("scene")
        if scene not in context.scenes:
            raise context.error("stability.scene", scene, "names no scene in scenes")
        t_max_s = float(section["t_max_s"])
        points: dict[str, tuple[float, float]] = {}
        made: dict[str, Model] = {}
        bases: dict[str, str] = {}
        # the main sweep, then each further base's (``also``: e.g. the 3D slab's points)
        sweeps = [("stability", base, section)]
        for i, more in enumerate(section.get("also", [])):
            key = f"stability.also[{i}]"
            other = context.model(f"{key}.base_model", more.get("base_model"))
            if other.name in (swept.name for _, swept, _ in sweeps):
                raise context.error(f"{key}.base_model", other.name, "is swept twice")
            sweeps.append((key, other, more))
        for key, model_base, values in sweeps:
            context.check_scene(scene, model_base)
            sample = model_base.release.sample_interval_s
            if sample > t_max_s:  # checked here, on the keys the user wrote, not a point's
                raise context.error("stability.t_max_s", t_max_s, f"shorter than models."
                                    f"{model_base.name}.release.sample_interval_s = {sample}: "
                                    "the sweep's runs would end before their first sample")
            for e in values.get("youngs_modulus_Pa", []):
                for k in values.get("steps_per_contact", []):
                    model = sweep_model(model_base, float(e), float(k), t_max_s)
                    if model.name in context.models or model.name in made:
                        raise context.error(f"{key}.steps_per_contact", k,
                                            f"its point's name {model.name} is already a model")
                    context.check_model(model)  # the step bound is the one check it opts out of
                    made[model.name] = model
                    points[model.name] = (float(e), float(k))
                    bases[model.name] = model_base.name
        # the sweep's own default is one seed, not the study's: each point is a costly edge case
        seeds = context.seeds_of("stability.seeds", section.get("seeds", [1]))
        return cls(base.name, scene, seeds, t_max_s, points, made, bases)

    @property
    def base_models(self) -> tuple[str, ...]:
        """The swept models: ``base_model`` first, then those of ``also``."""
        return tuple(dict.fromkeys(self.point_bases.values()))

    def points_of(self, base_model: str) -> dict[str, tuple[float, float]]:
        """The (E, k) of each point of one base model's sweep."""
        return {name: ek for name, ek in self.points.items()
                if self.point_bases[name] == base_model}

    def derived_models(self) -> Mapping[str, Model]:
        return self.point_models

    def runs(self) -> Runs:
        return {point: [(self.scene, seed) for seed in self.seeds] for point in self.points}

    def publication(self, results: str, dataset_of: Callable[[str], str]
                    ) -> tuple[Publication, ...]:
        """The main sweep's products in ``studies/stability/``; each further base's, published
        alone (``publish_stability_<base>``), in ``studies/stability/<base>/``."""
        parts = []
        for i, base in enumerate(self.base_models):
            table = Layout(results).stability_map(base)
            parts.append(Publication(
                "stability" if i == 0 else f"stability_{base}", (table.data,), table.shown,
                folder="stability" if i == 0 else f"stability/{base}"))
        return tuple(parts)
