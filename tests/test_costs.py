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


def test_every_main_job_choice_the_readme_offers_is_priced_but_the_unrunnable(root, tmp_path):
    from intruders.schedule.costs import NOT_RUNNABLE, main_job_models  # noqa: PLC0415

    readme = (root / "README.md").read_text()
    table = (root / "docs/costs.md").read_text()
    models = main_job_models()
    assert len(models) >= 5 and models[0] == "slab_coarse_wide_E5M_s8_m0p5_kernel"
    # the rungs the README calls not runnable as the main job are left out, and only they
    for model in ("slab_coarse_wide_E1M_s8_m0p5", "slab_coarse_wide_E2M_s8_m0p5"):
        row = next(line for line in readme.splitlines() if line.startswith(f"| `{model}` |"))
        assert NOT_RUNNABLE in row and model not in models
    for model in models[1:]:
        assert f"| the main job on `{model}` |" in table
    # a row added to the README's table is read from it
    edited = readme.replace("| `slab_coarse_wide` |", "| `slab` | the paper's grains | x | y |\n"
                            "| `slab_coarse_wide` |", 1)
    (tmp_path / "README.md").write_text(edited)
    at = models.index("slab_coarse_wide")
    assert main_job_models(tmp_path / "README.md") == [*models[:at], "slab", *models[at:]]
