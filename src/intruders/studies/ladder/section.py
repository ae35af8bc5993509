"""The model ladder's section: rungs released on the ladder scenes, measured against a reference
(the computation: :mod:`intruders.studies.ladder.analysis`; the rules:
``workflow/rules/ladder.smk``)."""

from __future__ import annotations

from collections.abc import Callable, Iterable, Mapping
from dataclasses import dataclass, field, replace
from typing import Any, ClassVar

from intruders.layout import Layout
from intruders.models import Model, same_but_intruder
from intruders.studies.base import Context, Publication, Runs

#: where ``model: auto`` scenes read the ladder's table when the section names none: its
#: published copy
DEFAULT_TABLE = Layout().ladder_table().published()


@dataclass(frozen=True)
class LadderSection:
    """``ladder``: the reference and the rungs, each releasing every scene at the ladder's seeds
    or at its own (``model_seeds``: more where a rung decides something or costs little)."""

    key: ClassVar[str] = "ladder"
    target: ClassVar[str] = "ladder"
    #: a rung's whole committed dataset, or none of it: its table pairs every run of a rung
    committed_stand_in: ClassVar[str | None] = "whole"
    reference: str
    models: tuple[str, ...]
    scenes: tuple[str, ...]
    seeds: tuple[int, ...]
    #: nRMSE a cheaper rung may err by, where a scene asks for none
    default_tolerance: float = 0.1
    #: its published table (``ladder.table``): ``model: auto`` reads it, the reports cite it
    table: str = DEFAULT_TABLE
    #: a rung's (or the reference's) own seeds, where not the ladder's
    model_seeds: Mapping[str, tuple[int, ...]] = field(default_factory=dict)
    #: rungs that are another rung (their base: the one whose beds they share) with one numerical
    #: knob changed (the report's convergence table: is the base converged in its step and E?)
    convergence: tuple[str, ...] = ()
    #: rung -> the model it is measured against, where not the reference (:meth:`baseline_of`)
    baselines: Mapping[str, str] = field(default_factory=dict)

    @classmethod
    def parse(cls, section: Mapping[str, Any], context: Context) -> LadderSection:
        reference = section.get("reference")
        models = list(section.get("models", []))
        scenes = list(section.get("scenes", []))
        for key, names, pool in (("reference", [reference], context.models),
                                 ("models", models, context.models),
                                 ("scenes", scenes, context.scenes)):
            for item in names:
                if item not in pool:
                    raise context.error(f"ladder.{key}", item, f"names nothing in {key}")
        for scene in scenes:
            for name in (reference, *models):
                context.check_scene(scene, context.models[name])
        model_seeds = {}
        for name, seeds in (section.get("model_seeds") or {}).items():
            if name not in (reference, *models):
                raise context.error("ladder.model_seeds", name,
                                    "names neither the reference nor a rung of the ladder")
            model_seeds[name] = context.seeds_of(f"ladder.model_seeds.{name}", seeds)
        convergence = list(section.get("convergence") or [])
        beds_of = {name: context.models[name].bed_model for name in (reference, *models)}
        for name in convergence:
            if name not in models:
                raise context.error("ladder.convergence", name, "is not a rung of ladder.models")
            if beds_of[name] == name or beds_of[name] not in (reference, *models):
                raise context.error("ladder.convergence", name,
                                    f"releases on {beds_of[name]}'s beds, which are not another "
                                    "rung's: a convergence check is paired with the rung whose "
                                    "beds it shares")
        return cls(reference, tuple(models), tuple(scenes),
                   context.seeds_of("ladder.seeds", section.get("seeds")),
                   float(section.get("default_tolerance", 0.1)),
                   str(section.get("table", DEFAULT_TABLE)), model_seeds,
                   tuple(convergence), intruder_baselines(reference, models, context.models))

    @property
    def rungs(self) -> tuple[str, ...]:
        """The reference first, then the rungs: every model the ladder measures."""
        return (self.reference, *self.models)

    def derived_models(self) -> Mapping[str, Model]:
        return {}

    def baseline_of(self, rung: str) -> str:
        """The model a rung's error and speed-up are measured against (see
        :func:`intruder_baselines`)."""
        return self.baselines.get(rung, self.reference)

    def stand_in(self, model: str, models: Mapping[str, Model]) -> str | None:
        """The rung whose measured error speaks for ``model``: itself where on the ladder, else
        the one rung it equals in everything but the intruder's body (the same grains, beds,
        contacts and step: a calibration of the intruder on a measured rung), else None."""
        if model in self.rungs:
            return model
        same = [r for r in self.rungs
                if r in models and model in models and same_but_intruder(models[model], models[r])]
        return same[0] if len(same) == 1 else None

    def stand_ins(self, wanted: Iterable[str], models: Mapping[str, Model]) -> dict[str, str]:
        """Each of ``wanted`` off the ladder whose numerics a rung measured: that rung
        (:meth:`stand_in`)."""
        return {model: rung for model in wanted
                if (rung := self.stand_in(model, models)) not in (None, model)}

    def seeds_of(self, model: str) -> tuple[int, ...]:
        """The seeds a rung (or the reference) releases at."""
        return self.model_seeds.get(model, self.seeds)

    def runs(self) -> Runs:
        return {model: [(scene, seed) for scene in self.scenes for seed in self.seeds_of(model)]
                for model in self.rungs}

    def publication(self, results: str, dataset_of: Callable[[str], str]) -> Publication:
        """The reference's dataset (its committed copy where it stands in), the table, the chart
        and each rung's comparison figure."""
        reference, layout = dataset_of(self.reference), Layout(results)
        table = layout.ladder_table()
        return Publication(
            "ladder",
            (reference, table.data),
            (*table.shown, *(layout.ladder_comparison(m) for m in self.models)),
            {reference: f"{self.reference}_dataset.nc"})


def intruder_baselines(reference: str, rungs: Iterable[str],
                       models: Mapping[str, Model]) -> dict[str, str]:
    """Rung -> its baseline, for the rungs whose intruder mass is not the reference's: the rung
    of the reference's numerics (grains, beds, contacts, step, clump) at that rung's mass, where
    the ladder has one.  The ladder measures numerics: a rung at the experiment's intruder mass is
    compared with the reference's numerics at that mass, not with a lighter reference, so that
    its error is its numerics' (a coarser clump's included) and not the mass's.  A rung with no
    such baseline (the reference's numerics at another mass themselves, say) is measured against
    the reference."""
    rungs = list(rungs)
    ref = models[reference]
    out = {}
    for rung in rungs:
        mass = models[rung].shell.mass_factor
        if mass == ref.shell.mass_factor:
            continue
        shell = replace(ref.shell, mass_factor=mass)
        same = [b for b in rungs if b != rung and models[b].shell == shell
                and same_but_intruder(models[b], ref)]
        if len(same) == 1:
            out[rung] = same[0]
    return out
