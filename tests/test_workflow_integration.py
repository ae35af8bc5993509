"""Real LAMMPS through real Snakemake on a tiny model: the whole chain, and physics sanity."""

from __future__ import annotations

import json
import subprocess

import numpy as np
import pytest
import xarray as xr
import yaml

TINY = "tests/configs/tiny.yaml"


@pytest.fixture(scope="module")
def tiny_results(root, tmp_path_factory, snakemake_cmd, clean_env):
    out = tmp_path_factory.mktemp("tiny")
    result = subprocess.run(
        snakemake_cmd + ["--cores", "2", "--configfile", TINY, "--config", f"results_dir={out}"],
        cwd=root, capture_output=True, text=True, env=clean_env, timeout=900)
    assert result.returncode == 0, result.stderr[-4000:]
    config = yaml.safe_load((root / TINY).read_text())
    return out / "tiny", config


def test_every_run_finishes_ok_with_provenance(tiny_results):
    out, _ = tiny_results
    runs = sorted(out.glob("runs/*/seed*.nc"))
    assert len(runs) == 3
    for path in runs:
        ds = xr.open_dataset(path)
        assert ds.attrs["status"] == "ok", ds.attrs["status_detail"]
        for key in ("scene", "model", "seed", "lammps_version", "config_hash", "cpu_s", "steps",
                    "git_revision", "contact_time_s"):
            assert key in ds.attrs
        assert ds.attrs["lammps_version"].startswith("20")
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
    assert set(ds.scene.values) == {"single_x0_0cm", "single_x0_4cm", "twins"}
    twins = ds.sel(scene="twins", seed=1)
    expected_cm = twins.dx_m.mean("intruder")  # equal masses
    assert np.allclose(twins.cm_dx_m, expected_cm, equal_nan=True)
    single = ds.sel(scene="single_x0_0cm", seed=1)
    assert np.isnan(single.dx_m.sel(intruder=1)).all()  # a one-intruder scene pads with NaN
    assert (out / "figures/twins_dx.png").stat().st_size > 10_000
    assert (out / "figures/twins_dx.pdf").exists()
    assert list(out.parent.glob("benchmarks/tiny/release/*/seed1.tsv"))
