"""The costs the README points to are the planner's, regenerated: a stale table fails."""

from __future__ import annotations

from intruders.schedule.costs import costs_markdown


def test_the_cost_table_is_the_planners_output_now(root, monkeypatch):
    monkeypatch.chdir(root)
    table = (root / "docs/costs.md").read_text()
    assert costs_markdown(root / "config.yaml") == table, (
        "docs/costs.md is stale: python -m intruders.schedule.costs > docs/costs.md")
    # the main job's row is there, and the README sends its readers to the table
    assert "| the main job | `snakemake --cores 2` |" in table
    assert "docs/costs.md" in (root / "README.md").read_text()
