"""Analytic step bounds: the Hertz contact time and the refusal of a too-large step."""

from __future__ import annotations

import dataclasses

import pytest

from intruders.kernel.step_bounds import (
    StepRefused,
    check_time_step,
    hertz_contact_time_s,
    rayleigh_time_s,
    step_bounds,
)
from intruders.models import Model, model_from_dict
from intruders.safety import MODEL_NAME


def test_hertz_contact_time_scaling_laws():
    base = hertz_contact_time_s(1e-6, 1e-3, 5e7, 0.3, 1.0)
    assert hertz_contact_time_s(1e-6, 1e-3, 5e7 * 32, 0.3, 1.0) == pytest.approx(base / 4)
    assert hertz_contact_time_s(32e-6, 1e-3, 5e7, 0.3, 1.0) == pytest.approx(base * 4)
    assert hertz_contact_time_s(1e-6, 1e-3, 5e7, 0.3, 32.0) == pytest.approx(base / 2)


def test_hertz_contact_time_matches_a_hand_computation():
    # two 1 mm glass-like spheres: m* = 5e-7 kg, R* = 5e-4 m, E* = 1e9/(2*0.91) Pa, v = 1 m/s
    expected = 2.868 * ((5e-7) ** 2 / (5e-4 * (1e9 / 1.82) ** 2 * 1.0)) ** 0.2
    assert hertz_contact_time_s(1e-6, 1e-3, 1e9, 0.3, 1.0) == pytest.approx(expected)


def test_rayleigh_time_of_a_known_material():
    # R = 1 mm, rho = 2500, E = 70 GPa, nu = 0.25: G = 28 GPa
    t = rayleigh_time_s(1e-3, 2500.0, 70e9, 0.25)
    assert t == pytest.approx(3.14159 * 1e-3 * (2500 / 28e9) ** 0.5 / (0.1631 * 0.25 + 0.8766),
                              rel=1e-4)


def test_paper_step_lies_beyond_our_hard_bound_in_3d():
    paper = model_from_dict("paper", {"dimension": 3, "time_step_s": 5.6e-7,
                                      "contact": {"youngs_modulus_Pa": 5e9}})
    bounds = step_bounds(paper)
    assert bounds.steps_per_contact < 5
    assert bounds.verdict == "refused"


def test_too_large_step_is_refused_before_running():
    model = dataclasses.replace(Model(name="coarse"), time_step_s=1e-3)
    with pytest.raises(StepRefused, match="models.coarse.time_step_s"):
        check_time_step(model)


def test_default_2d_step_lies_in_the_measured_stable_region(default_config):
    """The default runs at ~12 steps per contact: past the a-priori soft bound (20, a recorded
    warning), inside the hard one, and no coarser than the 10 at which every sweep run was ok."""
    from intruders.config import resolve_config

    study = resolve_config(default_config, check_engine=False)
    bounds = step_bounds(study.models["2d"])
    assert bounds.verdict == "warn"
    assert 10 <= bounds.steps_per_contact < 20
    assert step_bounds(study.models["2dn"]).verdict == "safe"


def test_release_refuses_a_too_large_step_before_touching_the_bed(tmp_path, default_config):
    from intruders.config import resolve_config
    from intruders.simulate.release import release_run

    study = resolve_config(default_config, check_engine=False)
    model = dataclasses.replace(study.models["2d"], time_step_s=1e-3)
    with pytest.raises(StepRefused):
        release_run(model, study.scenes["twins"], 1, tmp_path / "no_such_bed.data",
                    tmp_path / "run.nc")
    assert not (tmp_path / "run.nc").exists()


def test_sweep_model_sets_the_step_from_the_contact_time(default_config):
    from intruders.config import resolve_config
    from intruders.studies.stability.analysis import point_name, sweep_model

    base = resolve_config(default_config, check_engine=False).models["2dn"]
    model = sweep_model(base, 5e8, 10, 0.2)
    assert model.contact.youngs_modulus_Pa == 5e8
    assert step_bounds(model).steps_per_contact == pytest.approx(10)
    assert model.release.t_max_s == 0.2 and not model.release.stop_at_rest
    assert point_name(5e8, 2.5) == "E5e08_k2p5" and model.name.endswith("__E5e08_k10")
    # past the bound on purpose, on the base's own beds: an ordinary model of the release rule
    assert not model.enforce_step_bound and model.bed_model == "2dn"
    assert MODEL_NAME.fullmatch(model.name), model.name


def test_sweep_points_are_models_made_at_config_load(default_config):
    """Every (E, k) of the sweep is a model of the study, released like any other; the points
    beyond the hard bound are not refused at load (they opt out of the bound)."""
    from intruders.config import resolve_config

    default_config["stability"]["steps_per_contact"] = [20, 1]
    study = resolve_config(default_config, check_engine=False)
    section = study.section("stability")
    assert set(section.points_of("2dn")) == {"2dn__E5e06_k20", "2dn__E5e06_k1", "2dn__E5e07_k20",
                                            "2dn__E5e07_k1", "2dn__E5e08_k20", "2dn__E5e08_k1"}
    for name, (e, k) in section.points_of("2dn").items():
        model = study.models[name]
        assert model.contact.youngs_modulus_Pa == e
        assert step_bounds(model).steps_per_contact == pytest.approx(k)
        assert study.runs_for(name) == [("twins", seed) for seed in section.seeds]
    assert step_bounds(study.models["2dn__E5e07_k1"]).verdict == "refused"
    assert set(section.points) <= set(study.models_released)


def _fake_run(path, status: str, dt: float, seed: int, shift: float = 0.0) -> None:
    """A run file as the release rule writes it, as far as the sweep reads it."""
    import numpy as np
    import xarray as xr

    t = np.linspace(0.0, 0.1, 11)
    x = np.stack([t * 0.1 + shift, t * 0.2 + shift], axis=1)
    ds = xr.Dataset({"x_m": (("time", "intruder"), x), "z_m": (("time", "intruder"), -x),
                     "x0_m": ("intruder", [0.0, 0.0]), "z0_m": ("intruder", [0.0, 0.0])},
                    coords={"time": t},
                    attrs={"status": status, "time_step_s": dt, "cpu_s": 1.0, "seed": seed,
                           "scene": "twins"})
    path.parent.mkdir(parents=True, exist_ok=True)
    ds.to_netcdf(path)


def test_the_sweep_reads_each_runs_point_from_its_model(tmp_path):
    """Ordinary runs carry no sweep attributes: a run's point is its model's (its path)."""
    from intruders.studies.stability.analysis import last_stable, sweep_dataset

    points = {"b__E5e07_k20": (5e7, 20.0), "b__E5e07_k1": (5e7, 1.0)}
    fine = tmp_path / "b__E5e07_k20/runs/twins/seed1.nc"
    coarse = tmp_path / "b__E5e07_k1/runs/twins/seed1.nc"
    _fake_run(fine, "ok", 1e-6, 1)
    _fake_run(coarse, "lost_atoms", 2e-5, 1)
    ds = sweep_dataset([coarse, fine], points, "b")
    assert list(ds.steps_per_contact.values) == [20.0, 1.0]
    assert ds.status.sel(steps_per_contact=1.0).item() == "lost_atoms"
    assert bool(ds.stable.sel(steps_per_contact=20.0)) and not bool(
        ds.stable.sel(steps_per_contact=1.0))
    assert ds.bias_dx.sel(steps_per_contact=20.0).item() == 0.0
    assert last_stable(ds) == {5e7: 1e-6} and ds.attrs["base_model"] == "b"


def test_a_second_model_is_swept_on_the_same_scene_and_published_in_its_own_folder(
        default_config):
    """`stability.also` sweeps another model (e.g. the 3D slab) on the same scene, seeds and
    duration: its points are models of their own, each base gets its own map and publishes
    alone into `studies/stability/<base>/`; a base swept twice is one clear error."""
    from intruders.config import ConfigError, resolve_config

    default_config["stability"]["also"] = [
        {"base_model": "slab_coarse", "youngs_modulus_Pa": [5e7], "steps_per_contact": [12, 3]}]
    study = resolve_config(default_config, check_engine=False)
    section = study.section("stability")
    assert section.base_models == ("2dn", "slab_coarse")
    slab = section.points_of("slab_coarse")
    assert set(slab) == {"slab_coarse__E5e07_k12", "slab_coarse__E5e07_k3"}
    assert set(section.points_of("2dn")).isdisjoint(slab)
    for name, (_, k) in slab.items():
        model = study.models[name]
        assert model.dimension == 3 and model.bed_model == "slab_coarse"
        assert step_bounds(model).steps_per_contact == pytest.approx(k)
        assert study.runs_for(name) == [("twins", seed) for seed in section.seeds]
    main, extra = section.publication("results", lambda m: m)
    assert (main.name, main.target) == ("stability", "stability")
    assert (extra.name, extra.target) == ("stability_slab_coarse", "stability/slab_coarse")
    assert extra.netcdf == ("results/stability/slab_coarse/stability.nc",)
    default_config["stability"]["also"].append(dict(default_config["stability"]["also"][0]))
    with pytest.raises(ConfigError, match=r"stability\.also\[1\]\.base_model.*slab_coarse"):
        resolve_config(default_config, check_engine=False)
