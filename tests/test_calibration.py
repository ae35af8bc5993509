"""The calibration: targets measured per seed, the verdicts, the choice, and the committed table."""

from __future__ import annotations

import copy
from dataclasses import replace

import numpy as np
import pytest
import xarray as xr

from intruders.config import ConfigError, resolve_config
from intruders.models import Model
from intruders.paper import number
from intruders.studies.calibration.analysis import (
    BY_NAME,
    best_candidate,
    calibration_dataset,
    paired_changes,
    settle_time_s,
    summary_markdown,
    target_estimate,
    verdicts,
)

TIME = np.linspace(0.0, 0.5, 11)


def _run(path, scene, seed, dx, dz, dtheta, status="ok"):
    """A run whose intruders move linearly to (dx, dz) by 0.25 s and then rest."""
    ramp = np.minimum(TIME / 0.25, 1.0)
    dx, dz, dtheta = (np.atleast_1d(v) for v in (dx, dz, dtheta))
    n = dx.size
    x0 = 0.0375 + 0.075 * np.arange(n)
    ds = xr.Dataset(
        {"x_m": (("intruder", "time"), x0[:, None] + dx[:, None] * ramp),
         "z_m": (("intruder", "time"), 0.25 + dz[:, None] * ramp),
         "theta_rad": (("intruder", "time"), dtheta[:, None] * ramp)},
        coords={"intruder": [f"I{k}" for k in range(n)], "time": TIME, "x0_m": ("intruder", x0),
                "z0_m": ("intruder", np.full(n, 0.25)), "mass_kg": ("intruder", np.ones(n))},
        attrs={"scene": scene, "seed": seed, "status": status, "cpu_s": 10.0, "stop_reason": "rest",
               "bed_packing_fraction": 0.84, "git_revision": f"rev{seed}"})
    ds.to_netcdf(path)
    return str(path)


def _candidate(tmp_path, name, single_dx, single_dz, status="ok"):
    paths = []
    for seed in (1, 2):
        e = 0.002 * seed
        paths += [
            _run(tmp_path / f"{name}_s0_{seed}.nc", "single_x0_0cm", seed, single_dx + e,
                 single_dz, 0.1, status),
            _run(tmp_path / f"{name}_s11_{seed}.nc", "single_x0_11.25cm", seed, 0.005,
                 single_dz - 0.01, 0.0),
            _run(tmp_path / f"{name}_s4_{seed}.nc", "single_x0_4cm", seed, 0.01, single_dz, 0.0),
            _run(tmp_path / f"{name}_tw_{seed}.nc", "twins", seed, [0.05, 0.07], [-0.1, -0.12],
                 [0.3, 0.5])]
    return paths


def test_targets_are_measured_per_seed_and_judged(tmp_path):
    runs = {"good": _candidate(tmp_path, "good", 0.05, -0.14),
            "deep": _candidate(tmp_path, "deep", 0.07, -0.22)}
    model = Model(name="m", dimension=2)
    ds = calibration_dataset(runs, {"good": model, "deep": model}, [1, 2])
    good = ds["mean"].sel(candidate="good")
    assert float(good.sel(target="single_x0_0cm_dx")) == pytest.approx(0.053)
    assert float(good.sel(target="twin_single_dx_ratio")) == pytest.approx(6.0)
    # the twins' centre reaches 90 % of its final depth at 0.9 * 0.25 s, the next sample 0.25 s
    assert float(good.sel(target="twins_settle_time")) == pytest.approx(0.25)
    # 2D: measured 0.84 at the assumed 0.84 is the assumed 3D packing
    assert float(good.sel(target="packing_3d_equivalent")) == pytest.approx(0.65)
    assert float(good.sel(target="rotation_order")) == 1.0
    assert ds.attrs["good_git_revision"] == "rev1; rev2"  # its runs' revisions, every one
    assert ds.attrs["good_runs_final"] == "8 of 8" and bool(ds.ran.sel(candidate="good").all())
    judged = verdicts(ds, "good")
    assert judged["single_x0_0cm_dz"] == judged["single_x0_11.25cm_dx"] == "agrees"
    # 5.2 and 5.4 cm: the mean 5.3 cm is near 5 cm, and so is the whole interval [4.67, 5.93]
    assert judged["single_x0_0cm_dx"] == "agrees"
    assert verdicts(ds, "deep")["single_x0_0cm_dz"] == "disagrees"
    # 7.2 and 7.4 cm: the whole interval [6.67, 7.93] cm lies beyond the band's edge at 6.5 cm
    assert verdicts(ds, "deep")["single_x0_0cm_dx"] == "disagrees"
    assert best_candidate(ds) == "good"
    text = summary_markdown(ds, "good")
    # each target says where it comes from: the predecessor's video, the paper's own words
    assert "| Single x0 = 0: final Δz | -14 cm ± 30% (figure) | read off the predecessor " \
           "paper's video; the paper states no number | -14.00 ± 0.00 cm [-14.00, " \
           "-14.00] ✓ | -22.00 ± 0.00 cm [-22.00, -22.00] ✗ |" in text
    assert "| Single x0 = 0: final Δx | 5 cm ± 30% (main text) | the paper's experiment, main " \
           "text | 5.30 ± 0.14 cm [4.67, 5.93] ✓ | 7.30 ± 0.14 cm [6.67, 7.93] ✗ |" in text
    assert "| CMTwin final Δx | 6 cm ± 30% (main text) | derived from the paper's words" in text
    assert "2/2 seeds; **agrees**" in text


def test_the_sink_race_is_read_at_0p2s_and_the_ratio_is_a_ratio_of_means(tmp_path):
    """The twins' centre and Single(4 cm) both sink to their depth by 0.25 s on a ramp, so at
    0.2 s the centre is 80 % of -11 cm down and the single 80 % of -14 cm: a 2.4 cm gap, beyond
    'little difference' (±1 cm).  The ratio is mean CMTwin Δx over mean Single(4 cm) Δx, which
    differs from the mean of per-seed ratios when the seeds differ."""
    runs = {"good": _candidate(tmp_path, "good", 0.05, -0.14)}
    model = Model(name="m", dimension=2)
    ds = calibration_dataset(runs, {"good": model}, [1, 2])
    race = ds.value.sel(candidate="good", target="sink_race_0p2s").values
    assert race == pytest.approx([0.8 * (-0.11 + 0.14)] * 2)
    assert verdicts(ds, "good")["sink_race_0p2s"] == "disagrees"
    # seeds whose ratios are 2 and 8 (mean 5) but whose means give 0.10 / 0.03
    ds["value"].loc[{"candidate": "good", "target": "cmtwin_dx"}] = [0.04, 0.16]
    ds["value"].loc[{"candidate": "good", "target": "single_x0_4cm_dx"}] = [0.02, 0.04]
    ds["value"].loc[{"candidate": "good", "target": "twin_single_dx_ratio"}] = [2.0, 4.0]
    estimate = target_estimate(ds, "good", "twin_single_dx_ratio")
    assert estimate.mean == pytest.approx(0.20 / 0.06)
    assert estimate.low <= estimate.mean <= estimate.high
    assert "3.33 [" in summary_markdown(ds, "good")


def test_a_failed_run_is_not_measured(tmp_path):
    runs = {"bad": _candidate(tmp_path, "bad", 0.05, -0.14, status="overlap")}
    ds = calibration_dataset(runs, {"bad": Model(name="m", dimension=2)}, [1, 2])
    assert np.isnan(ds["mean"].sel(candidate="bad", target="single_x0_0cm_dx"))
    assert verdicts(ds, "bad")["single_x0_0cm_dx"] == "not measured"
    assert "overlap" in ds.attrs["bad_runs_not_ok"]


def test_targets_are_the_papers_numbers_with_their_bands():
    assert BY_NAME["single_x0_0cm_dz"].band == pytest.approx((-0.182, -0.098))
    assert BY_NAME["single_x0_11.25cm_dx"].band == pytest.approx((-0.01, 0.01))
    assert BY_NAME["packing_3d_equivalent"].band == pytest.approx((0.64, 0.66))
    assert BY_NAME["twins_settle_time"].band == pytest.approx((0.14, 0.26))
    assert all(BY_NAME[t] is number(t) for t in BY_NAME)  # the paper's, not a copy


def test_settle_time_of_a_rising_centre_is_not_defined(tmp_path):
    run = xr.open_dataset(_run(tmp_path / "up.nc", "twins", 1, [0.0, 0.0], [0.02, 0.02],
                               [0.0, 0.0]))
    assert np.isnan(settle_time_s(run))


def test_the_calibration_figure_is_drawn(tmp_path):
    from intruders.studies.calibration.products import calibration_figure

    runs = {"a": _candidate(tmp_path, "a", 0.05, -0.14)}
    ds = calibration_dataset(runs, {"a": Model(name="m", dimension=2)}, [1, 2])
    calibration_figure(ds, tmp_path / "c.png")
    assert (tmp_path / "c.png").stat().st_size > 10_000


def test_bad_calibration_config_names_the_key(default_config):
    config = copy.deepcopy(default_config)
    config["calibration"]["chosen"] = "nonesuch"
    with pytest.raises(ConfigError, match="calibration.chosen"):
        resolve_config(config, check_engine=False)
    config = copy.deepcopy(default_config)
    config["calibration"]["candidates"].append({"model": "2d_reff"})
    with pytest.raises(ConfigError, match="calibration.candidates.model = '2d_reff'"):
        resolve_config(config, check_engine=False)


def test_candidates_release_their_own_scenes(default_config):
    study = resolve_config(default_config, check_engine=False)
    section = study.section("calibration")
    for model, scenes in section.candidates.items():
        runs = study.runs_for(model)
        assert all((scene, seed) in runs for scene in scenes
                   for seed in section.seeds_of(model))
    assert set(section.candidates) <= set(study.models_released)


def test_a_candidate_may_release_at_its_own_seeds(default_config):
    config = copy.deepcopy(default_config)
    config["calibration"]["seeds"] = [1, 2]
    for candidate in config["calibration"]["candidates"][1:]:
        candidate.pop("seeds", None)
    config["calibration"]["candidates"][0]["seeds"] = 4
    study = resolve_config(config, check_engine=False)
    section = study.section("calibration")
    first, second = list(section.candidates)[:2]
    assert section.seeds_of(first) == (1, 2, 3, 4) and section.seeds_of(second) == (1, 2)
    assert section.all_seeds == (1, 2, 3, 4)
    assert (section.candidates[first][0], 4) in study.runs_for(first)
    config["calibration"]["candidates"][0]["seeds"] = [0]
    with pytest.raises(ConfigError, match="seeds"):
        resolve_config(config, check_engine=False)

def test_the_chosen_reference_is_the_one_the_committed_table_picks(default_config, root):
    """The committed calibration table picks the configured reference, and the ladder measures
    against it (re-publish both after changing either)."""
    with xr.open_dataset(root / "studies/calibration/calibration.nc") as table:
        table = table.load()
    chosen = default_config["calibration"]["chosen"]
    assert best_candidate(table) == chosen
    assert table.attrs["chosen"] == chosen
    assert default_config["ladder"]["reference"] == chosen
    assert set(table.candidate.values) == {c["model"] for c in
                                           default_config["calibration"]["candidates"]}




def test_a_paired_candidate_is_compared_seed_by_seed_and_the_early_depth_is_reported(tmp_path):
    runs = {"good": _candidate(tmp_path, "good", 0.05, -0.14),
            "deep": _candidate(tmp_path, "deep", 0.07, -0.22)}
    model = Model(name="m", dimension=2)
    ds = calibration_dataset(runs, {"good": model, "deep": model}, [1, 2])
    good = ds["mean"].sel(candidate="good")
    assert float(good.sel(target="cmtwin_dx")) == pytest.approx(0.06)
    assert float(good.sel(target="single_x0_4cm_dx")) == pytest.approx(0.01)
    # the twins sink linearly until 0.25 s: at 0.2 s, 80 % of the final depth
    assert float(good.sel(target="twins_dz_fraction_at_0p2s")) == pytest.approx(0.8)
    ds.attrs["deep_paired_with"] = "good"
    changes = {name: (change, judged) for name, change, _, judged in
               paired_changes(ds, "deep", "good")}
    change, judged = changes["single_x0_0cm_dx"]
    # +2 cm on both seeds against the base's 0.14 cm spread: a change
    assert change.n == 2 and change.mean == pytest.approx(0.02) and judged == "disagrees"
    assert changes["cmtwin_dx"][1] == "agrees"  # the twins are the same in both
    text = summary_markdown(ds, "good")
    assert "## Paired on shared beds" in text
    assert "| `deep` | `good` | Single x0 = 0: final Δx | 2 | 2.00 ± 0.00 cm [2.00, 2.00] " \
           "| ± 0.14 cm | **changes** |" in text
    assert "| CMTwin Δz(0.2 s) / final Δz | 0.80 ± 0.00 [0.80, 0.80] |" in text
    assert "| Single(0)'s sense (its interval against 0; the paper implies clockwise) | " \
           "0.10 ± 0.00 rad [0.10, 0.10]: clockwise |" in text


def test_a_pairing_on_other_beds_is_refused_by_name(default_config):
    config = copy.deepcopy(default_config)
    config["calibration"]["candidates"][1]["paired_with"] = "slab_coarse"
    with pytest.raises(ConfigError, match="paired_with.*other beds"):
        resolve_config(config, check_engine=False)


def test_a_labelled_calibration_has_its_own_folder_and_a_bad_label_is_refused(default_config):
    config = copy.deepcopy(default_config)
    config["calibration"]["label"] = "screen"
    section = resolve_config(config, check_engine=False).section("calibration")
    publication = section.publication("results", str)
    assert publication.netcdf == ("results/calibration/screen/calibration.nc",)
    assert publication.target == "calibration/screen"
    config["calibration"]["label"] = "../escape"
    with pytest.raises(ConfigError, match="calibration.label"):
        resolve_config(config, check_engine=False)


def test_the_grain_screen_changes_only_the_grains(default_config):
    """The grain size's screen has one lever: its model is the main job's rung but for the
    grains' radii and the floor's gap (one largest grain diameter), and it pours its own beds."""
    models = resolve_config(default_config, check_engine=False).models
    fine, base = (models[name] for name in ("slab_fine_wide_E5M_s8_m0p5_kernel",
                                            "slab_coarse_wide_E5M_s8_m0p5_kernel"))
    assert fine.bed_model == fine.name and base.bed_model != base.name
    assert fine.bed.radius_max_m == pytest.approx(0.75 * base.bed.radius_max_m)
    assert fine.bed.radius_min_m == pytest.approx(0.75 * base.bed.radius_min_m)
    assert fine.release.bottom_gap_m == pytest.approx(2 * fine.bed.radius_max_m)
    assert fine.time_step_s == pytest.approx(0.75 * base.time_step_s)
    same = replace(fine, name=base.name, bed=base.bed, release=base.release,
                   bed_from=base.bed_from, time_step_s=base.time_step_s)
    assert same == base
