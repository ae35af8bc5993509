"""The studies: one section class per study (:class:`intruders.studies.base.StudySection`).

:data:`SECTIONS` is the one list that names them: the config loader resolves every section in
this order, and a model's runs are listed in it too (so the order is part of the DAG).
"""

from __future__ import annotations

from intruders.studies.base import Publication, Runs, StudySection
from intruders.studies.calibration import CalibrationSection
from intruders.studies.ladder import LadderSection
from intruders.studies.sensitivity import SensitivitySection
from intruders.studies.slab import SlabSection
from intruders.studies.stability import StabilitySection

SECTIONS: tuple[type[StudySection], ...] = (LadderSection, SensitivitySection,
                                            CalibrationSection, SlabSection, StabilitySection)

__all__ = ["SECTIONS", "Publication", "Runs", "StudySection"]
