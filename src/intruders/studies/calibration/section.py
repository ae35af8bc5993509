"""The calibration's section: candidate references released on their scenes, measured against the
paper's numbers (the computation: :mod:`intruders.studies.calibration.analysis`; the rules:
``calibration.smk``)."""

from __future__ import annotations

from collections.abc import Callable, Mapping
from dataclasses import dataclass, field
from typing import Any, ClassVar

from intruders.layout import Layout
from intruders.models import Model
from intruders.safety import SCENE_NAME
from intruders.studies.base import Context, Publication, Runs


@dataclass(frozen=True)
class CalibrationSection:
    """``calibration``: each candidate's scenes and seeds (its own or the section's), the pick.

    A candidate may have its own seeds: a cheap or decisive one more, one whose runs cost more
    fewer; every target's interval is then over that candidate's own seeds."""

    key: ClassVar[str] = "calibration"
    target: ClassVar[str] = "calibration"
    #: run by run: a committed dataset's run is read back as the candidate's run
    committed_stand_in: ClassVar[str | None] = "runs"
    #: the reference's calibration, published (a labelled screen publishes beside it)
    table: ClassVar[str | None] = Layout().calibration_table().published()
    candidates: Mapping[str, tuple[str, ...]]
    chosen: str
    seeds: tuple[int, ...]
    candidate_seeds: Mapping[str, tuple[int, ...]] = field(default_factory=dict)
    #: {candidate: the candidate whose beds it shares}: compared with it seed by seed
    paired_with: Mapping[str, str] = field(default_factory=dict)
    #: a calibration of its own (a screen beside the reference's): its results and its
    #: published folder are ``calibration/<label>`` (None: ``calibration``)
    label: str | None = None

    @property
    def folder(self) -> str:
        """Where its products live under the results and under ``studies/`` (the layout's)."""
        return Layout().calibration_table(self.label).folder

    @classmethod
    def parse(cls, section: Mapping[str, Any], context: Context) -> CalibrationSection:
        wanted = list(section.get("scenes", []))
        candidates: dict[str, tuple[str, ...]] = {}
        own_seeds: dict[str, tuple[int, ...]] = {}
        for entry in section.get("candidates", []):
            name = entry.get("model")
            model = context.model("calibration.candidates.model", name)
            candidates[name] = context.scene_names("calibration.scenes",
                                                   entry.get("scenes", wanted))
            for scene in candidates[name]:
                context.check_scene(scene, model)
            if "seeds" in entry:
                own_seeds[name] = context.seeds_of(f"calibration.candidates.{name}.seeds",
                                                   entry["seeds"])
        pairs: dict[str, str] = {}
        for entry in section.get("candidates", []):
            base = entry.get("paired_with")
            if base is None:
                continue
            key = f"calibration.candidates.{entry['model']}.paired_with"
            if base not in candidates or base == entry["model"]:
                raise context.error(key, base, "names no other candidate")
            if context.model(key, base).bed_model != context.model(key, entry["model"]).bed_model:
                raise context.error(key, base, "releases on other beds: nothing to pair")
            pairs[entry["model"]] = base
        if section.get("chosen") not in candidates:
            raise context.error("calibration.chosen", section.get("chosen"), "names no candidate")
        label = section.get("label")
        if label is not None and (not isinstance(label, str) or not SCENE_NAME.fullmatch(label)):
            raise context.error("calibration.label", label,
                                "must be a plain name (letters, digits, _ . -)")
        return cls(candidates, section["chosen"],
                   context.seeds_of("calibration.seeds", section.get("seeds")), own_seeds, pairs,
                   label)

    def seeds_of(self, candidate: str) -> tuple[int, ...]:
        """The seeds a candidate releases at (its own, or the section's)."""
        return self.candidate_seeds.get(candidate, self.seeds)

    @property
    def all_seeds(self) -> tuple[int, ...]:
        """Every seed any candidate releases at, in order (the dataset's seed axis)."""
        return tuple(sorted({s for c in self.candidates for s in self.seeds_of(c)}))

    def derived_models(self) -> Mapping[str, Model]:
        return {}

    def runs(self) -> Runs:
        return {model: [(scene, seed) for scene in scenes for seed in self.seeds_of(model)]
                for model, scenes in self.candidates.items()}

    def publication(self, results: str, dataset_of: Callable[[str], str]) -> Publication:
        table = Layout(results).calibration_table(self.label)
        return Publication("calibration", (table.data,), table.shown, folder=table.folder)
