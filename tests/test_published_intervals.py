"""Every interval the published reports print is what the statistics (scipy.stats) give again
from the published data, to the printed digit: the claims of the default study, the ladder's
table (recomputed from the committed datasets it was made of), and the calibration, sensitivity
and slab tables (recomputed from their published datasets)."""

from __future__ import annotations

import re
from collections import Counter
from pathlib import Path
from types import SimpleNamespace

import pytest

from intruders.analysis import claims
from intruders.config import resolve_config
from intruders.files import load_dataset
from intruders.models import describe
from intruders.studies import report
from intruders.studies.calibration import analysis as calibration
from intruders.studies.ladder.products import write_ladder_products
from intruders.studies.sensitivity import analysis as sensitivity
from intruders.studies.slab import analysis as slab

#: "[low, high]" as every report prints an interval (a number, a comma, a number)
INTERVAL = re.compile(r"\[-?\d+(?:\.\d+)?(?:e[-+]?\d+)?, -?\d+(?:\.\d+)?(?:e[-+]?\d+)?\]")


def intervals(text: str) -> Counter[str]:
    return Counter(INTERVAL.findall(text))


def test_intervals_are_found_as_printed():
    assert intervals("a 3.20 ± 0.51 cm [2.34, 4.06]; b 0.051 [0.027, 0.085]; [x, y]") == Counter(
        {"[2.34, 4.06]": 1, "[0.027, 0.085]": 1})


def test_the_default_studys_claims_print_the_published_intervals(root):
    """The claims report made again from the published dataset, with the published calibration
    and ladder tables' note, holds every interval of the published report (the report has gained
    readings since: it may hold more)."""
    (path,) = sorted((root / "studies/default").glob("*/dataset.nc"))
    ds = load_dataset(path)
    note = report.fidelity_note(path.parent.name,
                                load_dataset(root / "studies/calibration/calibration.nc"),
                                load_dataset(root / "studies/ladder/speed_accuracy.nc"))
    made = report.report_markdown(ds, claims.evaluate(ds), note, claims.last_frame_claims(ds))
    published = intervals((path.parent / "report.md").read_text())
    assert len(published) > 10
    assert not published - intervals(made)


@pytest.mark.parametrize("folder", ["calibration", "calibration/half_mass_reference",
                                    "calibration/overshoot_screen", "calibration/paper_constants",
                                    "calibration/air_screen", "calibration/grain_screen"])
def test_the_calibration_tables_print_the_published_intervals(root, folder):
    ds = load_dataset(root / "studies" / folder / "calibration.nc")
    published = intervals((root / "studies" / folder / "calibration.md").read_text())
    assert published
    assert intervals(calibration.summary_markdown(ds, ds.attrs.get("chosen", ""))) == published


def test_the_sensitivity_and_slab_tables_print_the_published_intervals(root):
    ds = load_dataset(root / "studies/sensitivity/sensitivity.nc")
    published = intervals((root / "studies/sensitivity/sensitivity.md").read_text())
    assert published
    assert intervals(sensitivity.summary_markdown(ds, ds.attrs["base_model"])) == published
    ds = load_dataset(root / "studies/slab/slab.nc")
    published = intervals((root / "studies/slab/slab.md").read_text())
    assert published
    assert intervals(slab.summary_markdown(ds)) == published


def test_the_ladder_table_prints_the_published_intervals(root, default_config, tmp_path):
    """The bootstrap intervals of every rung, from the committed datasets the ladder was made of
    (scipy.stats.bootstrap draws the resamples; the same seeded draws as before it)."""
    study = resolve_config(default_config, check_engine=False)
    ladder = study.section("ladder")
    datasets = {m: load_dataset(root / study.committed_datasets[m]) for m in ladder.rungs}
    out = SimpleNamespace(**{k: tmp_path / f"ladder.{k}" for k in ("table", "png", "pdf")},
                          summary=tmp_path / "ladder.md")
    write_ladder_products(datasets, ladder.reference, ladder.scenes, ladder.default_tolerance,
                          out, {m: describe(study.models[m]) for m in ladder.rungs},
                          {m: study.models[m].bed_model for m in ladder.rungs},
                          ladder.convergence, dict(ladder.baselines))
    published = intervals(Path(root / "studies/ladder/speed_accuracy.md").read_text())
    assert sum(published.values()) >= len(ladder.rungs) - 1
    assert intervals(out.summary.read_text()) == published
