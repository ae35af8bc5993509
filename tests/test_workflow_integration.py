"""Real LAMMPS through real Snakemake on a tiny model: the whole chain, and physics sanity."""

from __future__ import annotations

import json
import re
import subprocess

import numpy as np
import pytest
import xarray as xr

TINY = "configs/smoke.yaml"


def test_every_run_finishes_ok_with_provenance(tiny_results):
    out, _ = tiny_results
    runs = sorted(out.glob("runs/*/seed*.nc"))
    assert len(runs) == 6  # the study's five and the sinker
    for path in runs:
        ds = xr.open_dataset(path)
        assert ds.attrs["status"] == "ok", ds.attrs["status_detail"]
        for key in ("scene", "model", "seed", "lammps_version", "config_hash", "cpu_s", "steps",
                    "git_revision", "contact_time_s", "host_cpu"):
            assert key in ds.attrs
        assert ds.attrs["lammps_version"].startswith("20")
        assert ds.attrs["host_cpu"] not in ("", "unknown")  # whose seconds cpu_s counts
        # the tiny model's cell is never cut: grains pressed into the right wall stay
        assert ds.attrs["grains_cut"] == 0 and ds.attrs["cell_width_m"] == 0.20
        assert ds.attrs["steps"] > 0 and ds.attrs["cpu_s"] > 0
        for name in ("x_m", "z_m", "theta_rad", "vx_m_s", "vz_m_s", "omega_rad_s"):
            assert np.isfinite(ds[name]).all()
            assert ds[name].attrs["units"]


def test_intruders_sink_stay_in_the_box_and_leave_the_wall(tiny_results):
    out, config = tiny_results
    width = config["models"]["tiny"]["container"]["width_m"]
    radius = config["scenes"]["single"]["intruder"]["radius_m"]
    for path in out.glob("runs/*/seed1.nc"):
        ds = xr.open_dataset(path)
        dz = (ds.z_m - ds.z0_m).isel(time=-1)
        assert (dz < -0.01).all(), f"{path.parent.name} did not sink: {dz.values}"
        assert (ds.x_m > radius * 0.5).all() and (ds.x_m < width - radius * 0.5).all()
        assert (ds.z_m > 0).all()
    wall = xr.open_dataset(out / "runs/single_x0_0cm/seed1.nc")
    assert float((wall.x_m - wall.x0_m).isel(intruder=0, time=-1)) > 0.005
    twins = xr.open_dataset(out / "runs/twins/seed1.nc")
    near = twins.sel(intruder="NearTwin")
    assert float((near.x_m - near.x0_m).isel(time=-1)) > 0.0


def test_rotation_is_the_time_integral_of_angular_velocity(tiny_results):
    out, _ = tiny_results
    ds = xr.open_dataset(out / "runs/twins/seed1.nc")
    t, w = ds.time.values, ds.omega_rad_s.values
    steps = np.cumsum(0.5 * (w[:, 1:] + w[:, :-1]) * np.diff(t), axis=1)
    integral = np.concatenate([np.zeros((w.shape[0], 1)), steps], axis=1)
    scale = max(np.abs(integral).max(), 0.05)
    assert np.abs(ds.theta_rad.values - integral).max() < 0.05 * scale


def test_relax_checkpoint_records_bed_state(tiny_results):
    out, _ = tiny_results
    state = json.loads((out / "beds/seed1/bed_state.json").read_text())
    chunks = sorted((out / "beds/seed1/relax_chunks").glob("chunk_*.json"))
    assert state["chunks"] == len(chunks) >= 1
    assert state["at_rest"] and state["status"] == "ok"
    assert 0.7 < state["packing_fraction"] < 0.9  # polydisperse disks pack at ~0.8
    assert 0.10 < state["surface_height_m"] < 0.20
    history = xr.open_dataset(out / "bed_history.nc")
    assert int(history.chunk_count.sel(seed=1)) == len(chunks)


def test_aggregate_and_figure(tiny_results):
    out, _ = tiny_results
    ds = xr.open_dataset(out / "dataset.nc")
    assert set(ds.dx_m.dims) == {"scene", "seed", "intruder", "time"}
    assert set(ds.scene.values) == {"single_x0_0cm", "single_x0_4cm", "twins", "triplet",
                                    "rigid_twin"}
    twins = ds.sel(scene="twins", seed=1)
    expected_cm = twins.dx_m.mean("intruder")  # equal masses
    assert np.allclose(twins.cm_dx_m, expected_cm, equal_nan=True)
    single = ds.sel(scene="single_x0_0cm", seed=1)
    assert np.isnan(single.dx_m.sel(intruder=1)).all()  # a one-intruder scene pads with NaN
    for name in ("fig4_dx", "fig5_dz", "fig8_dtheta", "fig3_trajectories", "x0_sweep",
                 "snapshots_twins", "figS1_bed"):
        assert (out / f"figures/{name}.png").stat().st_size > 10_000, name
        assert (out / f"figures/{name}.pdf").exists(), name
    assert list(out.parent.glob("benchmarks/tiny/release/*/seed1.tsv"))


def test_snapshots_are_lammps_dumps_at_the_requested_times(tiny_results):
    out, config = tiny_results
    t_end = float(xr.load_dataset(out / "runs/twins/seed1.nc").time[-1])  # at rest or bottom
    dumps = sorted((out / "snapshots/twins/seed1").glob("t*.dump"))
    assert [d.name for d in dumps] == [f"t{t:.3f}s.dump" for t in (0.0, 0.208, 0.416, 0.620)
                                       if t <= t_end + 1e-3]
    assert len(dumps) >= 2
    text = dumps[-1].read_text().splitlines()
    assert text[0] == "ITEM: TIMESTEP"
    assert text[8].split()[:6] == ["ITEM:", "ATOMS", "id", "type", "x", "y"]


def test_report_lists_all_claims(tiny_results):
    out, _ = tiny_results
    cells = [re.split(r"(?<!\\)\|", line) for line in (out / "report.md").read_text().splitlines()]
    rows = [c for c in cells if len(c) == 8 and c[1].strip().isdigit()]
    assert [int(r[1]) for r in rows] == list(range(1, 13))
    verdicts = [r[5].strip() for r in rows]
    # the tiny study has twins and singles at 0 and 4 cm: claims 2, 3, 4, 9 and 10 are measured
    assert all(verdicts[k - 1] != "**not measured**" for k in (2, 3, 4, 9, 10))
    # on one seed there is no interval: nothing measured is decided either way
    assert set(verdicts) <= {"**inconclusive**", "**not comparable**", "**not measured**"}


def test_bed_data_file_keeps_the_2d_mass_convention(tiny_results, root):
    from intruders.config import resolve_config
    from intruders.kernel.lammps_input import read_bed_commands
    from intruders.kernel.simulation import Simulation

    out, config = tiny_results
    model = resolve_config(config, check_engine=False).models["tiny"]
    with Simulation() as sim:
        sim.commands(read_bed_commands(model, str(out / "beds/seed1/relaxed.data")))
        particles = sim.particles()
    expected = np.array([model.grain_mass_kg(r) for r in particles.radii])
    assert np.allclose(particles.masses, expected, rtol=1e-6)


def test_a_run_that_blows_up_on_purpose_is_classified(tiny_results, tmp_path):
    from intruders.config import resolve_config
    from intruders.simulate.release import release_run
    from intruders.studies.stability.analysis import sweep_model

    out, config = tiny_results
    study = resolve_config(config, check_engine=False)
    model = sweep_model(study.models["tiny"], 5e7, 1.0, 0.1)  # one step per contact
    attrs = release_run(model, study.scenes["twins"], 1, out / "beds/seed1/relaxed.data",
                        tmp_path / "boom.nc", tmp_path / "boom.log", enforce_step_bound=False)
    assert attrs["status"] in ("unstable", "lost_atoms", "overlap")
    assert attrs["step_verdict"] == "refused"
    ds = xr.open_dataset(tmp_path / "boom.nc")
    assert ds.attrs["status"] == attrs["status"] and ds.attrs["status_detail"]


def test_an_intruder_reaching_the_floor_stops_the_run_ok(tiny_results):
    out, config = tiny_results
    ds = xr.open_dataset(out / "runs/sinker/seed1.nc")
    assert ds.attrs["status"] == "ok" and ds.attrs["stop_reason"] == "bottom"
    lowest = float((ds.z_m - ds.radius_m).isel(time=-1, intruder=0))
    assert lowest < config["models"]["tiny"]["release"]["bottom_gap_m"]
    assert float(ds.time[-1]) < config["models"]["tiny"]["release"]["t_max_s"]


def test_a_scene_declared_only_in_config_runs(tiny_results):
    out, _ = tiny_results
    ds = xr.open_dataset(out / "runs/triplet/seed1.nc")
    assert list(ds.intruder.values) == ["T1", "T2", "T3"]
    assert ds.attrs["status"] == "ok"
    assert np.allclose(np.diff(ds.x0_m.values), 0.04)  # touching, radius 2 cm


def test_rigid_twin_moves_as_one_body(tiny_results):
    out, _ = tiny_results
    ds = xr.open_dataset(out / "runs/rigid_twin/seed1.nc")
    assert ds.attrs["status"] == "ok" and ds.attrs["rigid"] == 1
    gap = np.hypot(ds.x_m[1] - ds.x_m[0], ds.z_m[1] - ds.z_m[0])
    assert np.allclose(gap, 0.04, atol=1e-9)  # the two disks stay glued
    angle = -np.unwrap(np.arctan2(ds.z_m[1] - ds.z_m[0], ds.x_m[1] - ds.x_m[0]))
    assert np.allclose(angle - angle[0], ds.theta_rad[0], atol=1e-3)  # one rotation, clockwise +
    assert np.allclose(ds.theta_rad[0], ds.theta_rad[1])


def test_sensitivity_point_changes_one_knob_and_is_tabled(tiny_results):
    out, _ = tiny_results
    ds = xr.open_dataset(out.parent / "sensitivity/tiny/sensitivity.nc")
    assert list(ds.knob.values) == ["base", "contact.intruder_friction"]
    assert (ds.status == "ok").all()
    point = xr.open_dataset(out.parent / "tiny__intruder_friction_1/runs/single_x0_0cm/seed1.nc")
    base = xr.open_dataset(out / "runs/single_x0_0cm/seed1.nc")
    assert point.attrs["time_step_s"] == base.attrs["time_step_s"]  # friction: same step
    assert point.attrs["bed_grain_count"] == base.attrs["bed_grain_count"]  # same bed
    n = min(point.sizes["time"], base.sizes["time"])
    assert not np.allclose(point.x_m[:, :n], base.x_m[:, :n])  # rougher intruders move otherwise
    final = ds.final_dx_m.sel(scene="single_x0_0cm", seed=1)
    assert float(final.sel(point="tiny")) == pytest.approx(
        float(base.x_m[0, -1] - base.x0_m[0]))
    assert (out.parent / "sensitivity/tiny/sensitivity.png").stat().st_size > 10_000
    assert "| contact.intruder_friction | 1 |" in (
        out.parent / "sensitivity/tiny/sensitivity.md").read_text()


def test_stability_points_run_through_the_release_rule_and_are_mapped(tiny_results):
    """The sweep's points are ordinary models: their runs lie where every release's does, the
    one past the bound records its verdict and fails, and the map classifies both."""
    out, _ = tiny_results
    fine = xr.open_dataset(out.parent / "tiny__E5e07_k20/runs/twins/seed1.nc")
    coarse = xr.open_dataset(out.parent / "tiny__E5e07_k1/runs/twins/seed1.nc")
    assert fine.attrs["status"] == "ok" and fine.attrs["step_verdict"] != "refused"
    assert coarse.attrs["step_verdict"] == "refused"
    assert coarse.attrs["status"] in ("unstable", "lost_atoms", "overlap")
    ds = xr.open_dataset(out.parent / "stability/tiny/stability.nc")
    assert list(ds.steps_per_contact.values) == [20.0, 1.0]
    assert [str(s) for s in ds.status.sel(youngs_modulus=5e7, seed=1).values] == [
        "ok", coarse.attrs["status"]]
    assert ds.attrs["base_model"] == "tiny"
    assert "k=20: ok; k=1: " in (out.parent / "stability/tiny/stability.md").read_text()


def test_calibration_tables_the_candidates_runs(tiny_results):
    out, _ = tiny_results
    ds = xr.open_dataset(out.parent / "calibration/calibration.nc")
    assert list(ds.candidate.values) == ["tiny", "tiny_ref"]
    base = xr.open_dataset(out / "runs/single_x0_0cm/seed1.nc")
    dz = float(ds["mean"].sel(candidate="tiny", target="single_x0_0cm_dz"))
    assert dz == pytest.approx(float(base.z_m[0, -1] - base.z0_m[0]))
    # tiny_ref ran only the twins: its single targets are not measured, its twins' settling is
    assert np.isnan(ds["mean"].sel(candidate="tiny_ref", target="single_x0_0cm_dz"))
    assert np.isfinite(ds["mean"].sel(candidate="tiny_ref", target="twins_settle_time"))
    assert ds.attrs["chosen"] == "tiny"
    text = (out.parent / "calibration/calibration.md").read_text()
    assert "Chosen reference: `tiny`" in text
    assert (out.parent / "calibration/calibration.png").stat().st_size > 10_000


@pytest.fixture(scope="module")
def slab_results(root, tmp_path_factory, snakemake_cmd, clean_env):
    """The 3D path: a tiny slab (spheres between plates), twins and the rigid twin as clumps."""
    out = tmp_path_factory.mktemp("slab")
    targets = [f"{out}/tiny_slab/runs/{scene}/seed1.nc" for scene in ("twins", "rigid_twin")]
    targets.append(f"{out}/tiny_slab_filled/runs/twins/seed1.nc")
    targets.append(f"{out}/tiny_slab_kernel/runs/twins/seed1.nc")
    result = subprocess.run(
        snakemake_cmd + ["--cores", "2", "--configfile", TINY, "--config", f"results_dir={out}",
                         "--", *targets],
        cwd=root, capture_output=True, text=True, env=clean_env, timeout=900)
    assert result.returncode == 0, result.stderr[-4000:]
    return out


def test_slab_twins_are_rigid_clumps_that_sink_and_turn(slab_results):
    ds = xr.open_dataset(slab_results / "tiny_slab/runs/twins/seed1.nc")
    assert ds.attrs["status"] == "ok", ds.attrs["status_detail"]
    # each intruder is hundreds of spheres, not one atom: more particles than the bed lost
    assert ds.attrs["particles"] > 1000
    assert ((ds.z_m - ds.z0_m).isel(time=-1) < -0.005).all()
    near = ds.sel(intruder="NearTwin")
    assert float((near.x_m - near.x0_m).isel(time=-1)) > 0.0
    # theta is the integral of the sampled spin (trapezoid on 2 ms samples vs every step)
    omega = ds.omega_rad_s.values
    dt = np.diff(ds.time.values)
    trapezoid = np.concatenate([np.zeros((2, 1)),
                                np.cumsum(0.5 * (omega[:, 1:] + omega[:, :-1]) * dt, axis=1)],
                               axis=1)
    assert np.abs(ds.theta_rad.values).max() > 0.01
    assert np.allclose(ds.theta_rad.values, trapezoid, atol=0.1 * np.abs(trapezoid).max())


def test_the_compiled_kernel_releases_as_pair_granular_does(slab_results):
    """A paired release on one bed: the kernel's forces equal pair granular's to round-off
    (tests/test_contact_kernel.py), so its trajectory may differ only as the packing's chaos
    amplifies round-off, within the limits docs/restarts.md sets for a resumed run: 1e-8 m for
    4 ms, 2.5 cm to the end."""
    granular = xr.open_dataset(slab_results / "tiny_slab/runs/twins/seed1.nc")
    kernel = xr.open_dataset(slab_results / "tiny_slab_kernel/runs/twins/seed1.nc")
    assert kernel.attrs["status"] == "ok", kernel.attrs["status_detail"]
    assert "pair_style intruders/granular" in (
        slab_results / "logs/tiny_slab_kernel/release/twins/seed1.in").read_text()
    assert np.array_equal(granular.time.values, kernel.time.values)
    early = granular.time.values <= 0.004
    for name in ("x_m", "z_m"):
        difference = np.abs(granular[name].values - kernel[name].values)
        assert difference[:, early].max() < 1e-8, name
        assert difference.max() < 0.025, name


class _Crash(Exception):
    """Stands for a kill right after the first restart was written."""


@pytest.mark.parametrize("model_name", ["tiny_slab", "tiny_slab_kernel"])
def test_slab_release_resumed_from_a_restart_continues_theta(slab_results, tmp_path,
                                                             monkeypatch, model_name):
    """3D theta comes from marker atoms and the unwrapped angle saved with each restart: a run
    stopped after its first restart and run again resumes the angle where it stood.  On the
    compiled kernel its contact and wall history are in the restart too: its intruders go on
    within 1e-8 m for 4 ms, the bound docs/restarts.md sets for a resumed 2D run (pair granular's
    own 3D resume drifts by 1.3e-7 m in 2 ms here, its setup's rescaling of the history)."""
    from intruders.config import read_study_config, resolve_config
    from intruders.kernel.restart import RestartStore
    from intruders.simulate.release import release_run

    study = resolve_config(read_study_config(TINY), check_engine=False)
    model, scene = study.models[model_name], study.scenes["twins"]
    bed = slab_results / "tiny_slab/beds/seed1/relaxed.data"
    release_run(model, scene, 1, bed, tmp_path / "whole.nc", restarts=False)
    saved = RestartStore.save

    def save_then_crash(self, *args, **kwargs):
        saved(self, *args, **kwargs)
        raise _Crash

    monkeypatch.setattr(RestartStore, "save", save_then_crash)
    with pytest.raises(_Crash):
        release_run(model, scene, 1, bed, tmp_path / "resumed.nc")
    monkeypatch.setattr(RestartStore, "save", saved)
    attrs = release_run(model, scene, 1, bed, tmp_path / "resumed.nc")
    assert attrs["resumed_at_s"], "the second call did not resume"
    whole, resumed = (xr.open_dataset(tmp_path / f"{n}.nc") for n in ("whole", "resumed"))
    at = int(np.searchsorted(whole.time.values, float(attrs["resumed_at_s"].split()[0]) - 1e-9))
    assert np.array_equal(whole.theta_rad[:, :at + 1], resumed.theta_rad[:, :at + 1])
    # the sample after the restart: no jump.  A lost angle would jump by theta itself or a whole
    # turn; the resumed trajectory drifts by chaos from the restart on (setup re-sorts atoms:
    # measured 1.3e-7 m in x and 4.5e-6 rad at this sample, 2 ms on), so the bound is 1e-4 rad
    assert np.allclose(whole.theta_rad[:, at + 1], resumed.theta_rad[:, at + 1], atol=1e-4)
    assert np.abs(whole.theta_rad.values).max() > 0.01
    if model.engine.kernel == "compiled":
        soon = whole.time.values <= whole.time.values[at] + 0.004
        for name in ("x_m", "z_m"):
            drift = np.abs(whole[name].values - resumed[name].values)[:, soon].max()
            assert drift < 1e-8, (name, drift)


def test_slab_rigid_twin_keeps_its_shape_and_turns_as_one(slab_results):
    ds = xr.open_dataset(slab_results / "tiny_slab/runs/rigid_twin/seed1.nc")
    assert ds.attrs["status"] == "ok", ds.attrs["status_detail"]
    gap = np.hypot(ds.x_m[1] - ds.x_m[0], ds.z_m[1] - ds.z_m[0])
    # the centres stay 4 cm apart; seen in the x-z plane the distance can only shrink by the
    # body's tilt out of the plane, which the plates bound: 0.5 mm of play at each end of a body
    # 8 cm across gives a tilt <= 0.0125 rad, a projected shortening <= 1 - cos = 7.8e-5
    assert float(gap.max()) <= 0.04 + 1e-9
    assert float(gap.min()) >= 0.04 * (1 - 8e-5)
    # 3D: x right, z up; clockwise positive as seen with the wall on the left
    angle = -np.unwrap(np.arctan2(ds.z_m[1] - ds.z_m[0], ds.x_m[1] - ds.x_m[0]))
    assert np.allclose(angle - angle[0], ds.theta_rad[0], atol=2e-3)
    assert np.allclose(ds.theta_rad[0], ds.theta_rad[1])


def test_slab_shell_clump_moves_like_the_filled_one(slab_results):
    """The shell is enough: filling the clumps (more spheres, same body mass and inertia) moves
    the twins by the same amount, within the ~1 mm that a roundoff-level change (a 20 % larger
    neighbour skin) already makes in these chaotic packings (docs/physics.md)."""
    shell = xr.open_dataset(slab_results / "tiny_slab/runs/twins/seed1.nc")
    filled = xr.open_dataset(slab_results / "tiny_slab_filled/runs/twins/seed1.nc")
    assert filled.attrs["status"] == "ok"
    assert filled.attrs["particles"] > shell.attrs["particles"] + 300
    for name in ("x_m", "z_m"):
        assert float(np.abs(shell[name] - filled[name]).max()) < 0.002
    assert float(np.abs(shell.z_m - shell.z0_m).max()) > 0.01  # larger than the tolerance


def test_slab_release_records_the_plates_force_the_centre_y_and_the_tilt(slab_results,
                                                                          tmp_path):
    """``release.plate_forces``: the plates' pull on each clump, where it sits across the gap and
    how far its axis tilts, sampled with the trajectory; the trajectory itself is unchanged."""
    from dataclasses import replace

    from intruders.config import read_study_config, resolve_config
    from intruders.simulate.release import release_run
    from intruders.simulate.trajectory import PLATE_VARIABLES

    study = resolve_config(read_study_config(TINY), check_engine=False)
    model, scene = study.models["tiny_slab"], study.scenes["twins"]
    short = replace(model, release=replace(model.release, t_max_s=0.06, stop_at_rest=False))
    probed = replace(short, release=replace(short.release, plate_forces=True))
    bed = slab_results / "tiny_slab/beds/seed1/relaxed.data"
    release_run(short, scene, 1, bed, tmp_path / "plain.nc", restarts=False)
    release_run(probed, scene, 1, bed, tmp_path / "probed.nc", restarts=False)
    plain, probe = (xr.open_dataset(tmp_path / f"{n}.nc") for n in ("plain", "probed"))
    assert set(PLATE_VARIABLES) <= set(probe.data_vars)
    assert not set(PLATE_VARIABLES) & set(plain.data_vars)
    assert np.array_equal(plain.x_m.values, probe.x_m.values)  # a diagnosis only
    gap = model.container.thickness_m
    assert ((probe.y_m > 0) & (probe.y_m < gap)).all()
    assert (probe.plate_squeeze_N >= 0).all() and (probe.tilt_rad >= 0).all()  # no NaN
    assert float(probe.tilt_rad.max()) < 0.2  # it stays between the plates
