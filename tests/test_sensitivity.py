"""The sensitivity study: points as models, their steps and beds, the table and the figure."""

from __future__ import annotations

from types import SimpleNamespace

import numpy as np
import pytest
import xarray as xr

from intruders.config import ConfigError, resolve_config
from intruders.kernel.lammps_input import interaction_commands
from intruders.kernel.step_bounds import step_bounds
from intruders.models import Bed
from intruders.paper import number
from intruders.studies.sensitivity.analysis import (
    base_value,
    effects,
    point_name,
    sensitivity_dataset,
    summary_markdown,
    target_verdict,
)


def test_point_names_are_wildcard_safe():
    assert point_name("2d", "contact.friction", 0.3) == "2d__friction_0p3"
    assert point_name("2d", "contact.youngs_modulus_Pa", 5.0e8) == "2d__youngs_modulus_Pa_5e08"
    assert point_name("2d", "bed.radius_mode_m", 0.0029) == "2d__radius_mode_m_0p0029"


def _around_2d(config, knobs):
    """The study's mechanics on the cheap 2D model, whatever base the committed config names."""
    config["sensitivity"].update(base_model="2d", knobs=knobs)
    return config


def test_points_keep_the_base_steps_per_contact_and_beds(default_config):
    _around_2d(default_config, [
        {"key": "contact.friction", "values": [0.3]},
        {"key": "contact.youngs_modulus_Pa", "values": [5.0e8]},
        {"key": "bed.radius_mode_m", "values": [0.0029]}])
    study = resolve_config(default_config, check_engine=False)
    base = study.models["2d"]
    k_base = step_bounds(base).limiting_time_s / base.time_step_s
    friction = study.models["2d__friction_0p3"]
    assert friction.contact.friction == 0.3 and friction.time_step_s == base.time_step_s
    assert friction.bed_model == "2d"
    stiff = study.models["2d__youngs_modulus_Pa_5e08"]
    assert stiff.time_step_s < base.time_step_s / 2
    assert step_bounds(stiff).limiting_time_s / stiff.time_step_s == pytest.approx(k_base)
    peaked = study.models["2d__radius_mode_m_0p0029"]
    assert peaked.bed_model == peaked.name  # another size distribution pours its own beds
    assert peaked.name in {study.models[m].bed_model for m in study.models_released}
    assert ("single_x0_11.25cm", 2) in study.runs_for("2d__friction_0p3")


def test_a_knob_that_names_nothing_is_refused(default_config):
    default_config["sensitivity"]["knobs"].append({"key": "contact.frction", "values": [0.3]})
    with pytest.raises(ConfigError) as info:
        resolve_config(default_config, check_engine=False)
    assert info.value.key == "sensitivity.knobs.contact.frction"
    assert "no parameter 'frction'" in str(info.value)


def test_a_bad_knob_value_is_refused_by_the_model_checks(default_config):
    _around_2d(default_config, [{"key": "contact.restitution", "values": [1.5]}])
    with pytest.raises(ConfigError) as info:
        resolve_config(default_config, check_engine=False)
    assert info.value.key == "models.2d__restitution_1p5.contact.restitution"


def test_peaked_radii_follow_their_distribution():
    bed = Bed(radius_min_m=0.001, radius_max_m=0.00325, radius_mode_m=0.0029)
    radii = bed.draw_radii(np.random.default_rng(3), 100_000)
    assert radii.min() >= 0.001 and radii.max() <= 0.00325
    assert radii.mean() == pytest.approx(bed.radius_moment(1), rel=5e-3)
    assert (radii**3).mean() == pytest.approx(bed.radius_moment(3), rel=1e-2)
    histogram, edges = np.histogram(radii, bins=9, range=(0.001, 0.00325))
    assert edges[np.argmax(histogram)] <= 0.0029 <= edges[np.argmax(histogram) + 1]
    uniform = Bed(radius_min_m=0.001, radius_max_m=0.003)
    assert uniform.radius_moment(2) == pytest.approx((0.001**2 + 0.001 * 0.003 + 0.003**2) / 3)


def test_intruder_friction_has_its_own_pair_coefficients(default_config):
    _around_2d(default_config, [{"key": "contact.intruder_friction", "values": [1.0]}])
    study = resolve_config(default_config, check_engine=False)
    plain = interaction_commands(study.models["2d"])
    rough = interaction_commands(study.models["2d__intruder_friction_1"])
    assert not any(c.startswith("pair_coeff * 2") for c in plain)
    extra = [c for c in rough if c.startswith("pair_coeff * 2")]
    assert len(extra) == 1 and "mindlin NULL 1.0 1 " in extra[0]


def _run(path, scene, seed, dx, dz, status="ok"):
    time = np.linspace(0.0, 0.5, 6)
    ds = xr.Dataset(
        {"x_m": (("intruder", "time"), [0.0375 + dx * time / 0.5]),
         "z_m": (("intruder", "time"), [0.25 + dz * time / 0.5]),
         "theta_rad": (("intruder", "time"), [0.1 * time])},
        coords={"intruder": ["Single"], "time": time, "x0_m": ("intruder", [0.0375]),
                "z0_m": ("intruder", [0.25])},
        attrs={"scene": scene, "seed": seed, "status": status, "cpu_s": 10.0, "stop_reason": "rest",
               "bed_packing_fraction": 0.8})
    ds.to_netcdf(path)
    return str(path)


def test_table_marks_the_paper_targets_and_ranks_knobs(tmp_path):
    scenes, seeds = ["single_x0_0cm", "single_x0_11.25cm"], [1, 2]
    runs = {"2d": [], "2d__friction_0p3": []}
    for point, dx0 in (("2d", 0.03), ("2d__friction_0p3", 0.05)):
        for scene in scenes:
            for seed in seeds:
                dx = dx0 + 0.002 * seed if scene == "single_x0_0cm" else 0.002 * seed
                status = "overlap" if (point, scene, seed) == ("2d", "single_x0_11.25cm", 2) \
                    else "ok"
                runs[point].append(_run(tmp_path / f"{point}_{scene}_{seed}.nc", scene, seed,
                                        dx, -0.14, status))
    knobs = {"2d": ("base", None), "2d__friction_0p3": ("contact.friction", 0.3)}
    ds = sensitivity_dataset(runs, knobs, scenes, seeds)
    assert ds.final_dx_m_mean.sel(point="2d", scene="single_x0_0cm") == pytest.approx(0.033)
    assert np.isnan(ds.final_dx_m.sel(point="2d", scene="single_x0_11.25cm", seed=2))
    assert str(ds.status.sel(point="2d", scene="single_x0_11.25cm", seed=2).values) == "overlap"
    assert ds.final_dtheta_rad.sel(point="2d", scene="single_x0_0cm", seed=1) == pytest.approx(0.05)
    text = summary_markdown(ds, "2d")
    # 5.2 and 5.4 cm: the two seeds' interval [4.67, 5.93] cm lies inside 5 cm ± 30 %
    assert "| contact.friction | 0.3 | 4/4 | 5.30 ± 0.14 [4.67, 5.93] ✓ |" in text
    # 3.2 and 3.4 cm: the mean is outside the band, but the interval [2.67, 3.93] reaches into it
    assert "| base | nan | 3/4 | 3.30 ± 0.14 [2.67, 3.93] ? |" in text
    # paired on the shared beds: +2 cm in both seeds is a change far outside the base's ± 0.14 cm
    assert ("| contact.friction | 0.3 | single_x0_0cm | dx | 2 | 2.00 ± 0.00 cm [2.00, 2.00] | "
            "± 0.14 cm | **changes** |") in text


def test_a_run_capped_while_moving_has_no_final_value(tmp_path):
    scenes, seeds = ["single_x0_0cm"], [1, 2]
    runs = {"b": [_run(tmp_path / f"b{k}.nc", scenes[0], k, 0.03, -0.14) for k in seeds]}
    capped = xr.load_dataset(runs["b"][1])
    capped.attrs.update(stop_reason="t_max", at_rest=0)
    capped.to_netcdf(tmp_path / "capped.nc")
    runs["b"][1] = str(tmp_path / "capped.nc")
    ds = sensitivity_dataset(runs, {"b": ("base", None)}, scenes, seeds)
    capped_run = ds.sel(point="b", scene=scenes[0], seed=2)
    assert str(capped_run.status.values) == "ok" and int(capped_run.final) == 0
    assert np.isnan(capped_run.final_dx_m)
    assert ds.final_dx_m.sel(point="b", scene=scenes[0], seed=1) == pytest.approx(0.03)


def test_targets_are_judged_by_the_seeds_interval():
    deep = number("single_x0_0cm_dz")  # -14 cm ± 30 %: [-18.2, -9.8] cm
    assert target_verdict(np.array([-0.13, -0.14, -0.15]), deep) == "agrees"
    assert target_verdict(np.array([-0.22, -0.23, -0.24]), deep) == "disagrees"
    assert target_verdict(np.array([-0.09, -0.11, -0.13]), deep) == "inconclusive"
    assert target_verdict(np.array([-0.14, np.nan]), deep) == "inconclusive"  # one seed
    barely = number("single_x0_11.25cm_dx")  # 0 ± 1 cm
    assert target_verdict(np.array([0.004, 0.005, 0.006]), barely) == "agrees"
    assert target_verdict(np.array([0.014, 0.015, 0.016]), barely) == "disagrees"


def test_figure_is_drawn(tmp_path):
    from intruders.studies.sensitivity.products import sensitivity_figure

    scenes, seeds = ["single_x0_0cm"], [1]
    runs = {"b": [_run(tmp_path / "b.nc", scenes[0], 1, 0.03, -0.1)],
            "p": [_run(tmp_path / "p.nc", scenes[0], 1, 0.04, -0.12)]}
    ds = sensitivity_dataset(runs, {"b": ("base", None), "p": ("contact.friction", 0.3)},
                             scenes, seeds)
    out = SimpleNamespace(png=tmp_path / "fig.png")
    sensitivity_figure(ds, {"contact.friction": 0.5}, out.png)
    assert out.png.stat().st_size > 10_000 and out.png.with_suffix(".pdf").exists()


def test_an_unset_intruder_friction_is_the_grain_friction(default_config):
    study = resolve_config(default_config, check_engine=False)
    assert base_value(study.models["2d"], "contact.intruder_friction") == 0.5
    assert base_value(study.models["2d"], "contact.rolling_friction") == 1.0


def test_a_bed_knob_is_compared_unpaired(tmp_path):
    scenes, seeds = ["single_x0_0cm"], [1, 2, 3]
    runs = {p: [_run(tmp_path / f"{p}{k}.nc", scenes[0], k, dx + 0.001 * k, -0.14) for k in seeds]
            for p, dx in (("b", 0.03), ("b__radius_mode_m_0p0029", 0.04))}
    knobs = {"b": ("base", None), "b__radius_mode_m_0p0029": ("bed.radius_mode_m", 0.0029)}
    ds = sensitivity_dataset(runs, knobs, scenes, seeds)
    (row,) = [e for e in effects(ds) if e[4] == "dx"]
    # the same per-seed spread on both sides: paired it would be 1.00 ± 0.00 cm; unpaired, the
    # standard error of the means' difference is sqrt(2/3) x 0.1 cm and the interval is wider
    assert row[5].mean == pytest.approx(0.01)
    assert row[5].std == pytest.approx(0.001 * np.sqrt(2 / 3))
    assert row[5].n == 6
