"""What a study is to the workflow: one typed config section that says which runs it needs,
which models it derives, and what it publishes.

A study owns its section: :func:`intruders.config.resolve_config` hands each registered section
(:data:`intruders.studies.SECTIONS`) its part of the config and a :class:`Context` to resolve it
against, and keeps what comes back; the rules read runs and publications from it.  So a new study
is a section class here and its rules, not a branch in the config loader and the rules.

This module imports nothing of :mod:`intruders.config`: the checks a section needs (names, seeds,
scene geometry, model checks) come through the :class:`Context` the loader implements, which is
what keeps the loader and the studies free of an import cycle.
"""

from __future__ import annotations

from collections.abc import Callable, Iterable, Mapping
from dataclasses import dataclass, field
from typing import Any, ClassVar, Protocol

from intruders.models import Model
from intruders.scenes import Scene

#: (scene, seed) runs of each model a study releases, in the order its table reads them
Runs = dict[str, list[tuple[str, int]]]


@dataclass(frozen=True)
class Publication:
    """What ``snakemake publish`` copies of a study into ``studies/<folder>/``.

    ``name`` is the rule ``publish_<name>`` and its marker ``<results>/published/<name>.txt``;
    ``folder`` is where under ``studies/`` (default: the name); ``rename`` maps a source path to
    the file name it gets there (else it keeps its own).
    """

    name: str
    netcdf: tuple[str, ...]
    files: tuple[str, ...]
    rename: Mapping[str, str] = field(default_factory=dict)
    folder: str = ""

    @property
    def target(self) -> str:
        """The folder under ``studies/`` it is copied into."""
        return self.folder or self.name


class Context(Protocol):
    """The resolved config a section is parsed against, and the loader's checks.

    Every method raises the loader's ``ConfigError`` naming ``key`` and the value, so that a
    section's faults read like every other config fault.
    """

    #: every model of the config (sections' derived models not included)
    models: Mapping[str, Model]
    #: the config's model dicts as written (for deriving a model by changing one key)
    raw_models: Mapping[str, dict[str, Any]]
    #: every scene, expanded (``single_x0_0cm``, not ``single``)
    scenes: Mapping[str, Scene]
    #: the study's seeds: a section's default
    seeds: tuple[int, ...]

    def error(self, key: str, value: Any, reason: str) -> Exception:
        """The loader's error for ``key = value`` (raise it)."""

    def model(self, key: str, name: Any) -> Model:
        """The model ``name``, or an error that ``key`` names no model."""

    def scene_names(self, key: str, entries: list[str]) -> tuple[str, ...]:
        """Config scene entries expanded (a group stands for its scenes), each checked to exist."""

    def seeds_of(self, key: str, value: Any) -> tuple[int, ...]:
        """Seeds of a section (``N`` or a list), or the study's where ``value`` is None."""

    def check_scene(self, scene: str, model: Model) -> None:
        """Whether the scene fits the model's container (the loader's scene checks)."""

    def check_model(self, model: Model) -> None:
        """The loader's checks of one model (a derived one), engine styles included."""

    def resolved_dict(self, name: str) -> dict[str, Any]:
        """A model's config dict with its ``extends`` chain applied."""


class StudySection(Protocol):
    """One study: its config section parsed into a frozen dataclass (see the modules here)."""

    #: the config key of its section
    key: ClassVar[str]
    #: the Snakemake target that makes it (``snakemake slab``): its rule's name and the planner's
    target: ClassVar[str]
    #: how a committed dataset (``committed_datasets``) stands in for its runs: ``"whole"`` (all
    #: of a model's or none), ``"runs"`` (run by run), or None (it takes none):
    #: :func:`intruders.store.committed.stand_ins`
    committed_stand_in: ClassVar[str | None]
    #: its published table that the default study's claims report and model choice cite (read
    #: on the class where the study is not configured), or None
    table: ClassVar[str | None]

    @classmethod
    def parse(cls, section: Mapping[str, Any], context: Context) -> StudySection:
        """The section resolved and checked (a non-empty config section)."""

    def derived_models(self) -> Mapping[str, Model]:
        """Models the study makes of others (e.g. one knob changed), joined to the config's."""

    def runs(self) -> Runs:
        """Every (scene, seed) the study releases, per model: ordinary ``release`` jobs."""

    def publication(self, results: str, dataset_of: Callable[[str], str]
                    ) -> Publication | tuple[Publication, ...]:
        """What ``publish`` copies (one part, or several each published alone);
        ``dataset_of`` gives a model's aggregated dataset path."""


def publications(sections: Iterable[StudySection], results: str,
                 dataset_of: Callable[[str], str]) -> dict[str, Publication]:
    """Every part that ``publish`` copies of these sections, by its name (``publish_<name>``)."""
    out = {}
    for section in sections:
        made = section.publication(results, dataset_of)
        for publication in made if isinstance(made, tuple) else (made,):
            out[publication.name] = publication
    return out
