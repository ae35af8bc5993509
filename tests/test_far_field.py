"""The far field held still (``release.freeze_beyond_m``; :mod:`intruders.simulate.far_field`), in
real LAMMPS: held grains do not move, contacts between two apart grains exert no force while a
moving grain still feels its held neighbour (2D and 3D); a reach beyond the cell gives the run
without the knob bit for bit; a release with the knob ends classified, holds grains, and resumes
from a restart with the same far field; too short a reach is refused by name; no identity moves."""

from __future__ import annotations

from dataclasses import replace

import numpy as np
import pytest
import xarray as xr
from conftest import config_error

from intruders.config import read_study_config, resolve_config
from intruders.kernel import lammps_input as li
from intruders.kernel.simulation import Simulation
from intruders.models import GRAVITY_M_S2, Model, model_identity
from intruders.simulate import far_field

TINY = "configs/smoke.yaml"
RADIUS_M = 0.004


@pytest.fixture(scope="module")
def study():
    return resolve_config(read_study_config(TINY), check_engine=False)


def _with_reach(model: Model, reach_m: float | None, **release) -> Model:
    return replace(model, release=replace(model.release, freeze_beyond_m=reach_m, **release))


def _row(model: Model, reach_m: float) -> tuple[list[tuple[float, float]], list[float]]:
    """Three touching grains in a row along x, in the air: the nearest one 1 mm inside the
    reach of a (virtual) intruder of radius 1 cm to their left, the others beyond the margin."""
    pitch = 2 * RADIUS_M - 2e-4  # 0.2 mm overlaps
    near_x = 0.10
    center = (near_x - 0.01 - (reach_m - 1e-3), 0.05)
    xs = [near_x, near_x + pitch, near_x + 2 * pitch]
    assert xs[1] - center[0] - 0.01 > reach_m + far_field.margin_m(_with_reach(model, reach_m))
    return [center], xs


@pytest.mark.parametrize("name", ["tiny", "tiny_slab"])
def test_held_grains_stay_and_apart_pairs_exert_nothing(study, name):
    reach = 0.05
    model = _with_reach(study.models[name], reach)
    centers, xs = _row(model, reach)
    heights = [centers[0][1]] * 3

    def run(freeze: bool, steps: int) -> tuple[np.ndarray, ...]:
        with Simulation(None) as sim:
            sim.commands(li.box_commands(model) + li.interaction_commands(model)
                         + li.grain_commands(model, 1, xs, heights, [RADIUS_M] * 3)
                         + ["group intruders empty"])
            if freeze:
                sim.commands(li.freeze_setup_commands(model, "all", resumed=False)
                             + li.freeze_commands(model, centers, [0.01], "all",
                                                  far_field.margin_m(model)))
                assert list(sim.variables(["n_frozen", "n_apart", "n_grains"])) == [2, 2, 3]
            start = sim.particles().positions
            sim.run(steps)
            p = sim.particles()
            forces = np.array(sim.lmp.numpy.extract_atom("f")[:3], copy=True)
            ids = np.array(sim.lmp.numpy.extract_atom("id")[:3], copy=True)
            return start, p.positions, p.velocities, forces[np.argsort(ids)], p.masses[2]

    start, end, velocity, force, mass = run(freeze=True, steps=200)
    near, middle, last = 0, 1, 2
    assert np.array_equal(start[[middle, last]], end[[middle, last]])  # held: not a bit moved
    assert not np.any(velocity[[middle, last]])
    # the outer grain touches only the middle one, and both are apart: gravity alone
    axis = 1 if model.dimension == 2 else 2
    expected = np.zeros(3)
    expected[axis] = -mass * GRAVITY_M_S2
    assert force[last] == pytest.approx(expected, rel=1e-12, abs=1e-18)
    # the near grain moves, pushed off its held neighbour
    assert velocity[near][0] < -1e-3
    # unheld, the same contact pushes the outer grain off at once
    _, _, free_velocity, free_force, _ = run(freeze=False, steps=1)
    assert free_force[last][0] > mass * GRAVITY_M_S2
    assert free_velocity[last][0] > 0


@pytest.fixture(scope="module")
def lattice_bed(study, tmp_path_factory):
    """A small 2D bed at rest: a triangular lattice of equal grains across the tiny container."""
    model = study.models["tiny"]
    pitch = 2 * RADIUS_M
    xs, zs = [], []
    for row in range(6):
        offset = RADIUS_M if row % 2 else 2 * RADIUS_M
        z = RADIUS_M + row * pitch * np.sqrt(3) / 2
        for x in np.arange(offset, model.container.width_m - RADIUS_M, pitch):
            xs.append(float(x))
            zs.append(float(z))
    path = tmp_path_factory.mktemp("far_field") / "bed.data"
    with Simulation(None) as sim:
        sim.commands(li.box_commands(model) + li.interaction_commands(model)
                     + li.grain_commands(model, 1, xs, zs, [RADIUS_M] * len(xs))
                     + li.write_bed_commands(str(path)))
    return path


def _release(study, lattice_bed, path, model, **kwargs):
    """Single(4 cm) dropped from 5 mm onto the lattice (laid on it, it would hardly move)."""
    from intruders.simulate.release import release_run

    scene = study.scenes["single_x0_4cm"]
    scene = replace(scene, intruders=(replace(scene.intruders[0], height_m=0.005),))
    attrs = release_run(model, scene, 1, lattice_bed, path, **kwargs)
    return attrs, xr.load_dataset(path)


def test_a_reach_beyond_the_cell_is_the_run_without_it(study, lattice_bed, tmp_path):
    base = _with_reach(study.models["tiny"], None, t_max_s=0.03, stop_at_rest=False)
    _, plain = _release(study, lattice_bed, tmp_path / "plain.nc", base, restarts=False)
    attrs, far = _release(study, lattice_bed, tmp_path / "far.nc",
                          _with_reach(base, 10.0), restarts=False)
    assert attrs["far_field_held_fraction"] == 0.0 and attrs["far_field_redefinitions"] >= 1
    for name in plain.data_vars:
        assert np.array_equal(plain[name].values, far[name].values), name


def test_a_release_holding_the_far_field_ends_classified_and_resumes_alike(
        study, lattice_bed, tmp_path, monkeypatch):
    from intruders.kernel.restart import RestartStore

    model = _with_reach(study.models["tiny"], 0.03, t_max_s=0.1, stop_at_rest=False)
    model = replace(model, restart=replace(model.restart, interval_s=0.05))
    attrs, whole = _release(study, lattice_bed, tmp_path / "whole.nc", model, restarts=False)
    assert attrs["status"] == "ok", attrs["status_detail"]
    assert 0.1 < attrs["far_field_held_fraction"] < 0.9
    assert attrs["far_field_redefinitions"] >= 2  # it followed the intruder past the margin
    saved = RestartStore.save

    class Crash(Exception):
        pass

    def save_then_crash(self, *args, **kwargs):
        saved(self, *args, **kwargs)
        raise Crash

    monkeypatch.setattr(RestartStore, "save", save_then_crash)
    with pytest.raises(Crash):
        _release(study, lattice_bed, tmp_path / "resumed.nc", model)
    monkeypatch.setattr(RestartStore, "save", saved)
    resumed_attrs, resumed = _release(study, lattice_bed, tmp_path / "resumed.nc", model)
    assert resumed_attrs["resumed_at_s"]
    # the groups come back from the restart, the last definition's centres from the state: the
    # same redefinitions, and the intruder within rounding of the uninterrupted run soon after
    assert resumed_attrs["far_field_redefinitions"] == attrs["far_field_redefinitions"]
    at = float(resumed_attrs["resumed_at_s"].split()[0])
    soon = whole.time.values <= at + 0.004
    for name in ("x_m", "z_m"):
        assert np.abs(whole[name].values - resumed[name].values)[:, soon].max() < 1e-8, name


def test_too_short_a_reach_is_refused_by_name(default_config):
    default_config["models"]["2d"].setdefault("release", {})["freeze_beyond_m"] = 0.01
    error = config_error(default_config)
    assert error.key == "models.2d.release.freeze_beyond_m" and error.value == 0.01
    assert "neighbour skins" in str(error)


def test_the_far_field_rung_moves_no_identity(default_config):
    models = resolve_config(default_config, check_engine=False).models
    base = models["slab_coarse_wide_E5M_s8_m0p5_kernel"]
    far = models["slab_coarse_wide_E5M_s8_m0p5_kernel_far"]
    assert li.freeze_setup_commands(base, "free", resumed=False) == []
    assert far.release.freeze_beyond_m == 0.12
    assert model_identity(far) != model_identity(base)
    assert model_identity(replace(far, name=base.name, release=base.release)) == (
        model_identity(base))
