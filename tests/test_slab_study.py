"""The slab study on synthetic datasets: values per seed, the paired ratio, verdicts, figure."""

from __future__ import annotations

import numpy as np
import pytest
import xarray as xr
from test_claims import scenes_dataset

from intruders.config import resolve_config
from intruders.statistics import seed_estimate
from intruders.studies.slab import analysis as slab_study
from intruders.studies.slab import comparison as slab_comparison

SEEDS = 4
OFFSET = np.array([-0.002, 0.0, 0.001, 0.003])  # each seed's bed, shared by its scenes


def rung(single4_dx: float, cm_dx: float, width_m: float = 0.25) -> object:
    finals = {
        "single_x0_0cm": {"dx": [[0.05 + b] for b in OFFSET], "dz": [[-0.14 + b] for b in OFFSET],
                          "dtheta": [[-0.1]] * SEEDS},
        "single_x0_4cm": {"dx": [[single4_dx * (1 + b * 10)] for b in OFFSET],
                          "dz": [[-0.15]] * SEEDS},
        "single_x0_11.25cm": {"dx": [[0.002 + b] for b in OFFSET], "dz": [[-0.15]] * SEEDS},
        "twins": {"dx": [[cm_dx - 0.01 + b, cm_dx + 0.01 + b] for b in OFFSET],
                  "dz": [[-0.12, -0.10]] * SEEDS, "dtheta": [[0.3, 0.6]] * SEEDS},
    }
    return scenes_dataset(finals, dict.fromkeys(finals, width_m))


def test_the_table_pairs_the_ratio_and_judges_only_the_slab(tmp_path):
    slab = rung(0.01, 0.06)
    reference = rung(0.05, 0.055)
    reference["run_stop_reason"][:] = "t_max"  # the 2D reference: capped, values at the cap
    ds = slab_study.study_dataset({"slab_coarse": slab}, ("2d_ref", reference))
    ratio = ds.value.sel(model="slab_coarse", quantity="twin_single_dx_ratio").values
    assert ratio == pytest.approx((0.06 + OFFSET) / (0.01 * (1 + OFFSET * 10)))
    assert ds.value.sel(model="2d_ref", quantity="single_x0_4cm_dx").values == \
        pytest.approx(0.05 * (1 + OFFSET * 10))
    text = slab_study.summary_markdown(ds)
    row = next(line for line in text.splitlines() if line.startswith("| twin single dx ratio"))
    cells = [c.strip() for c in row.split("|")[1:-1]]
    assert "agrees" not in cells[2] and "disagrees" not in cells[2]  # the reference: unjudged
    assert cells[3].endswith("**agrees**")  # 6.0 [..] inside 6 ± 30 %
    rotation = next(line for line in text.splitlines() if line.startswith("| FarTwin dtheta"))
    assert rotation.rstrip(" |").endswith("**> 0: agrees**")  # clockwise in every seed: a sign
    slab_study.figure(ds, tmp_path / "slab.png")
    assert (tmp_path / "slab.png").stat().st_size > 10_000 and (tmp_path / "slab.pdf").exists()


def test_a_slab_run_capped_while_moving_has_no_final():
    slab = rung(0.01, 0.06)
    slab["run_stop_reason"][:] = "t_max"
    slab["run_at_rest"] = slab.run_cell_width_m * 0  # moving at the cap
    table = slab_study.seed_table(slab)
    assert np.all(np.isnan(table["CMTwin_dx"])) and np.all(np.isnan(table["single_x0_0cm_dz"]))


def test_rungs_on_the_same_beds_are_compared_per_seed_against_the_first():
    base = rung(0.01, 0.06)
    same = rung(0.01, 0.06)
    same["dx_m"] = same.dx_m + 0.0001  # 0.1 mm in every seed: far inside the seed scatter
    moved = rung(0.03, 0.06)  # Single(4 cm) three times farther in every seed
    other_beds = rung(0.01, 0.06)
    reference = rung(0.05, 0.055)
    ds = slab_study.study_dataset({"slab_coarse": base, "same": same, "moved": moved,
                                   "alone": other_beds}, ("2d_ref", reference))
    ds.attrs.update(same_beds="slab_coarse", moved_beds="slab_coarse", alone_beds="alone")
    ds.attrs["moved_against"] = "same"  # compared with its parent, not the first rung
    rows = {(rung_, name): (base, estimate, judged)
            for rung_, base, name, estimate, _, judged in slab_comparison.paired_rows(ds)}
    assert {r for r, _ in rows} == {"same", "moved"}  # not the rung on its own beds
    assert rows[("same", "CMTwin_dx")][0] == "slab_coarse"
    assert rows[("moved", "CMTwin_dx")][0] == "same"
    _, estimate, judged = rows[("same", "single_x0_4cm_dx")]
    assert estimate.mean == pytest.approx(1e-4) and estimate.n == SEEDS and judged == "agrees"
    assert rows[("moved", "single_x0_4cm_dx")][2] == "disagrees"
    assert rows[("moved", "twin_single_dx_ratio")][2] == "disagrees"
    text = slab_study.summary_markdown(ds)
    assert "paired per seed" in text and "| moved | same | single x0 4cm dx | 4 |" in text


@pytest.mark.parametrize(("against", "why"), [("2d_stiff", "another rung"),
                                              ("slab_coarse_e01_hh", "another rung")])
def test_a_rung_is_compared_only_with_another_rung(default_config, against, why):
    from intruders.config import ConfigError, resolve_config

    default_config["slab_study"]["models"] = {
        "slab_coarse": 2, "slab_coarse_e01_hh": {"seeds": 2, "scenes": ["single_x0_4cm"],
                                                 "against": against}}
    with pytest.raises(ConfigError) as error:
        resolve_config(default_config, check_engine=False)
    assert "slab_study.models.slab_coarse_e01_hh.against" in str(error.value)
    assert why in str(error.value)


def test_a_rung_on_other_beds_is_compared_unpaired(default_config):
    from intruders.config import resolve_config

    models = default_config["slab_study"]["models"]
    models["slab_coarse_wide"] = {"seeds": 2, "scenes": ["single_x0_4cm"],
                                  "against": "slab_coarse"}
    section = resolve_config(default_config, check_engine=False).section("slab_study")
    assert section.compared_with["slab_coarse_wide"] == "slab_coarse"
    base = rung(0.01, 0.06)
    wide = rung(0.03, 0.06)  # its own beds: Single(4 cm) 2 cm farther
    ds = slab_study.study_dataset({"slab_coarse": base, "wide": wide},
                                  ("2d_ref", rung(0.05, 0.055)))
    ds.attrs.update(wide_beds="wide", wide_against="slab_coarse")
    assert slab_comparison.paired_rows(ds) == []  # nothing shared to pair
    rows = {name: (estimate, judged)
            for _, _, name, estimate, _, judged in slab_comparison.unpaired_rows(ds)}
    estimate, judged = rows["single_x0_4cm_dx"]
    assert estimate.mean == pytest.approx(0.02 * (1 + 10 * np.mean(OFFSET)))
    assert estimate.n == 2 * SEEDS
    assert judged == "disagrees"
    # the twins are the same in both, but unpaired, 4 seeds a side cannot show it within one
    # seed std: Welch's half-width is t(6) * sqrt(2 / 4) = 1.34 stds
    same, judged = rows["CMTwin_dx"]
    assert same.mean == pytest.approx(0.0, abs=1e-12) and judged == "inconclusive"
    assert "## Rungs on their own beds, unpaired" in slab_study.summary_markdown(ds)


def test_the_dataset_says_which_runs_were_made_and_which_ended_final():
    slab = rung(0.01, 0.06)
    capped = rung(0.01, 0.06)
    capped["run_stop_reason"].loc[dict(scene="twins")] = "t_max"
    capped["run_at_rest"] = xr.where(capped.scene == "twins", 0, 1) * (capped.run_cell_width_m * 0
                                                                       + 1)
    ds = slab_study.study_dataset({"slab_coarse": slab, "capped": capped},
                                  ("2d_ref", rung(0.05, 0.055)))
    assert (ds.run_final.sel(model="slab_coarse", scene="twins") == 1).all()
    assert (ds.run_final.sel(model="capped", scene="twins") == 0).all()
    assert (ds.run_final.sel(model="capped", scene="single_x0_4cm") == 1).all()
    assert np.isnan(ds.run_final.sel(model="2d_ref")).all()
    assert "capped twins 0/4" in slab_study.summary_markdown(ds)


def test_a_rung_is_compared_only_on_the_scenes_it_ran():
    base = rung(0.01, 0.06)
    twins_only = rung(0.01, 0.06).drop_sel(scene=["single_x0_4cm", "single_x0_0cm",
                                                  "single_x0_11.25cm"])
    ds = slab_study.study_dataset({"slab_coarse": base, "twins_only": twins_only},
                                  ("2d_ref", rung(0.05, 0.055)))
    ds.attrs["twins_only_beds"] = "slab_coarse"
    names = {name for _, _, name, *_ in slab_comparison.paired_rows(ds)}
    assert "CMTwin_dx" in names and "single_x0_4cm_dx" not in names
    assert "twin_single_dx_ratio" not in names


def test_the_rung_closer_to_the_paper_is_decided_by_intervals():
    from intruders.studies.slab import decision

    # paper: Single(4 cm) 1 cm, ratio 6.  The 2D reference: Single(4 cm) 5 cm, ratio ~1.2
    reference = rung(0.05, 0.06)
    reference["run_stop_reason"][:] = "t_max"
    near = rung(0.012, 0.06)  # Single(4 cm) 1.2 cm: ratio ~5
    ds = slab_study.study_dataset({"near": near, "same": rung(0.05, 0.06)},
                                  ("2d_ref", reference))
    chosen, outcomes = decision.decide(ds)
    assert chosen == "near"
    assert outcomes["near"]["single_x0_4cm_dx"] == "near"
    assert outcomes["near"]["twin_single_dx_ratio"] == "near"
    assert outcomes["same"]["single_x0_4cm_dx"] == "inconclusive"  # the same numbers
    assert "Closer to the paper: **near**" in slab_study.summary_markdown(ds)
    alone = slab_study.study_dataset({"same": rung(0.05, 0.06)}, ("2d_ref", reference))
    assert decision.decide(alone)[0] == ""
    assert decision.distance_interval(seed_estimate([0.9, 1.1]), 1.0)[0] == 0.0
    # of two rungs that come closer, the one in the paper's 47.5 cm cell, whatever the order
    wide = slab_study.study_dataset({"near": near, "near_wide": rung(0.012, 0.06, 0.475),
                                     "far_wide": rung(0.05, 0.06, 0.475)}, ("2d_ref", reference))
    assert decision.decide(wide)[0] == "near_wide"
    # a rung that never ran Single(0) and Single(11.25 cm) cannot come closer on what it lacks
    partial = rung(0.012, 0.06).drop_sel(scene=["single_x0_0cm", "single_x0_11.25cm"])
    both = slab_study.study_dataset({"partial": partial}, ("2d_ref", reference))
    chosen, outcomes = decision.decide(both)
    assert outcomes["partial"]["single_x0_4cm_dx"] == "partial"
    assert outcomes["partial"]["single_x0_0cm_dx"] == "not measured" and chosen == ""


def test_the_figure_draws_as_many_rungs_as_the_study_names(tmp_path):
    rungs = {f"rung{i}": rung(0.01 * (i + 1), 0.06) for i in range(7)}
    ds = slab_study.study_dataset(rungs, ("2d_ref", rung(0.05, 0.055)))
    slab_study.figure(ds, tmp_path / "slab.png")  # eight models: more than one marker cycle
    assert (tmp_path / "slab.png").stat().st_size > 0


def test_the_stiffness_is_extrapolated_per_seed_from_a_pair_that_differs_only_in_e(
        default_config):
    from intruders.studies.slab import stiffness

    study = resolve_config(default_config, check_engine=False)
    models = study.models
    assert stiffness.differs_only_in_stiffness(models["slab_coarse_E500M"], models["slab_coarse"])
    assert not stiffness.differs_only_in_stiffness(models["slab_coarse_step24"],
                                                   models["slab_coarse"])  # same E, other step
    assert not stiffness.differs_only_in_stiffness(models["slab_coarse_wide"],
                                                   models["slab_coarse"])
    # overlap linear in 1/E (exponent 1): 10x and 100x E leave 1/10 and 1/100 of it
    assert stiffness.extrapolation_factor(1.0, 10.0, 100.0, 1.0) == pytest.approx(1.1)
    # Single(4 cm) sinks 19 cm at 50 MPa and 18 cm at 500 MPa (per seed): at 5 GPa ~17.8 cm
    soft, stiff = rung(0.01, 0.06), rung(0.01, 0.06)
    ramp = (soft.time / soft.time[-1]) * (soft.scene == "single_x0_4cm")
    soft["dz_m"], stiff["dz_m"] = soft.dz_m - 0.04 * ramp, stiff.dz_m - 0.03 * ramp
    ds = slab_study.study_dataset({"soft": soft, "stiff": stiff}, ("2d_ref", rung(0.05, 0.055)))
    ds.attrs.update(soft_youngs_modulus_Pa=5e7, stiff_youngs_modulus_Pa=5e8,
                    stiff_stiffness_of="soft")
    text = "\n".join(stiffness.stiffness_markdown(ds))
    row = next(line for line in text.splitlines() if "| single x0 4cm dz |" in line)
    f = stiffness.extrapolation_factor(5e7, 5e8, 5e9, 2 / 3)
    base = float(ds.value.sel(model="soft", quantity="single_x0_4cm_dz").mean())
    assert f"{(base + f * 0.01) * 100:.2f}" in row  # the k = 2/3 column: 1.22 x the change
    assert "## The stiffness, extrapolated to the paper's E (5 GPa)" in text
    del ds.attrs["stiff_stiffness_of"]
    assert stiffness.stiffness_markdown(ds) == []


def test_the_claims_are_those_of_the_reference_where_it_is_a_rung(default_config):
    import copy

    from intruders.studies.slab.products import claims_subject

    study = resolve_config(default_config, check_engine=False)
    section = study.section("slab_study")
    assert claims_subject(study, section) == default_config["ladder"]["reference"]
    config = copy.deepcopy(default_config)  # the other of the two 3D cells as the reference
    other = next(m for m in ("slab_coarse", "slab_coarse_wide")
                 if m != config["ladder"]["reference"])
    config["ladder"]["models"] = [config["ladder"]["reference"]] + [
        m for m in config["ladder"]["models"] if m != other]
    config["ladder"]["reference"] = other
    study = resolve_config(config, check_engine=False)
    assert claims_subject(study, study.section("slab_study")) == other
    del config["ladder"]  # no reference: the study's first rung
    study = resolve_config(config, check_engine=False)
    assert claims_subject(study, study.section("slab_study")) == next(iter(section.models))


def test_the_slab_publishes_the_claims_of_a_rung():
    from intruders.studies.slab.products import claims_markdown

    text = claims_markdown("slab_coarse", rung(0.01, 0.06))
    assert text.startswith("# Claims of Espinosa et al. (2022), model `slab_coarse`")
    row = next(line for line in text.splitlines() if line.startswith("| 2 |"))
    assert "**agrees**" in row  # CMTwin 6 cm against Single(4 cm) 1 cm, paired per seed
    quartet = next(line for line in text.splitlines() if line.startswith("| 6 |"))
    assert "**not measured**" in quartet  # a scene the slab did not run
    assert "| # | claim | paper | measured | verdict |" in text.splitlines()  # no figures here
    assert "No runs" in claims_markdown("slab", None)


def test_the_slab_figure_shows_depths_and_settling_and_clips_wide_intervals(root, monkeypatch,
                                                                           tmp_path):
    """Four panels: Δx and Δz against x0 as points, the ratio on a fixed span (an interval past
    it ends in an arrow), the settle time; a rung without a value gets no tick."""
    import xarray as xr

    from intruders.figures import paper_figures
    from intruders.studies.slab import analysis

    drawn = {}
    monkeypatch.setattr(paper_figures, "save", lambda fig, path: drawn.update(fig=fig))
    ds = xr.open_dataset(root / "studies/slab/slab.nc")
    analysis.figure(ds, tmp_path / "slab.png")
    ax_x, ax_z, ax_ratio, ax_settle = drawn["fig"].axes
    assert "sink" in ax_z.get_title() and "stop sinking" in ax_settle.get_title()
    assert ax_ratio.get_ylim() == analysis.RATIO_AXIS
    with_ratio = [str(m) for m in ds.model.values
                  if np.isfinite(ds.value.sel(model=str(m), quantity="twin_single_dx_ratio")).any()]
    assert [t.get_text().split("\n")[0] for t in ax_ratio.get_xticklabels()] == with_ratio
    for ax in (ax_x, ax_z):  # points, not lines joining them
        assert all(line.get_linestyle() in ("None", "") for line in ax.lines
                   if line.get_marker() not in ("None", None, ""))
