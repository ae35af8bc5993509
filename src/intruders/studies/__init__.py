"""The studies: one subpackage per study, its config section (``<study>.section``, a
:class:`intruders.studies.base.StudySection`) beside its computation (``<study>.analysis``) and
the writer of its products and figures (``<study>.products``, drawing with the shared helpers of
:mod:`intruders.figures`); ``report`` is the default study's claims report.

:data:`SECTIONS` is the one list that names them: the config loader resolves every section in
this order, and a model's runs are listed in it too (so the order is part of the DAG).
"""

from __future__ import annotations

from intruders.studies.base import Publication, Runs, StudySection, publications
from intruders.studies.calibration.section import CalibrationSection
from intruders.studies.ladder.section import LadderSection
from intruders.studies.sensitivity.section import SensitivitySection
from intruders.studies.slab.section import SlabSection
from intruders.studies.stability.section import StabilitySection

SECTIONS: tuple[type[StudySection], ...] = (LadderSection, SensitivitySection,
                                            CalibrationSection, SlabSection, StabilitySection)
#: config section -> the Snakemake target that makes it (the rules take their names from it)
TARGETS: dict[str, str] = {kind.key: kind.target for kind in SECTIONS}
#: config section -> its section class (what a study says of itself where it is not configured)
KINDS: dict[str, type[StudySection]] = {kind.key: kind for kind in SECTIONS}

__all__ = ["KINDS", "SECTIONS", "TARGETS", "Publication", "Runs", "StudySection", "publications"]
