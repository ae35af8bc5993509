"""The layout (intruders.layout) spells every product's path once: the studies' tables, which
their rules make and their sections publish, and the published copies other products cite."""

from __future__ import annotations

from intruders.layout import Layout
from intruders.studies.ladder.section import DEFAULT_TABLE


def test_a_study_table_is_its_data_chart_and_summary_in_one_folder():
    table = Layout("r").stability_map("tiny")
    assert (table.data, table.png, table.pdf, table.summary) == (
        "r/stability/tiny/stability.nc", "r/stability/tiny/stability_map.png",
        "r/stability/tiny/stability_map.pdf", "r/stability/tiny/stability.md")
    assert table.shown == (table.png, table.pdf, table.summary)
    assert Layout("r").slab_claims() == "r/slab/claims.md"


def test_the_published_tables_are_where_publish_copies_them():
    assert DEFAULT_TABLE == "studies/ladder/speed_accuracy.nc"
    assert Layout().calibration_table().published() == "studies/calibration/calibration.nc"
    assert Layout("r").calibration_table("screen").folder == "calibration/screen"


def test_a_rule_pattern_keeps_its_wildcards():
    assert Layout("r").sensitivity_table().data == "r/sensitivity/{base}/sensitivity.nc"
    assert Layout("r").ladder_comparison(ext="pdf") == "r/ladder/compare_{model}.pdf"
