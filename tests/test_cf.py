"""Every dataset kind the project writes is CF-1.10 (intruders.simulate.cf), checked on the file
as stored: run files, the aggregated dataset, the ladder table, the calibration, sensitivity,
slab and stability datasets and the bed history, each written through its real builder from
synthetic runs; and an aggregated dataset in the older encoding (float flags and counts, string
resume times) reads back with the same values as the new one."""

from __future__ import annotations

import json
from pathlib import Path
from types import SimpleNamespace

import numpy as np
import pytest
import xarray as xr

from intruders.analysis.aggregate import (
    aggregate_runs,
    combine_aggregates,
    resumed_at,
    run_of,
)
from intruders.files import load_dataset, write_json
from intruders.models import Model
from intruders.simulate import cf
from intruders.simulate.bed_state import bed_history_dataset
from intruders.simulate.trajectory import run_dataset, write_atomic
from intruders.studies.calibration import products as calibration_products
from intruders.studies.calibration.analysis import calibration_dataset
from intruders.studies.ladder.products import write_ladder_products
from intruders.studies.sensitivity.analysis import sensitivity_dataset
from intruders.studies.slab.analysis import study_dataset
from intruders.studies.stability.analysis import sweep_dataset

LABELS = {"single_x0_0cm": ["Single"], "single_x0_4cm": ["Single"],
          "single_x0_11.25cm": ["Single"], "twins": ["NearTwin", "FarTwin"]}
SEEDS = (1, 2, 3)
COMMITTED = "inputs/ladder/slab_coarse_wide_m0p5_dataset.nc"


def run_file(path: Path, model: str, scene: str, seed: int, scale: float = 1.0,
             resumed: str = "") -> Path:
    """A run as the release writes it (run_dataset): its intruders move to a final and rest."""
    t = np.linspace(0.0, 0.5, 26)
    ramp = np.minimum(t / 0.25, 1.0)[:, None]
    n = len(LABELS[scene])
    x0, z0 = 0.04 + 0.08 * np.arange(n), np.full(n, 0.3)
    x = x0 + scale * 0.01 * (np.arange(n) + 1 + 0.1 * seed) * ramp
    z = z0 - scale * 0.1 * (1 + 0.05 * seed) * ramp
    theta = 0.2 * (1 + 0.1 * seed) * ramp * np.ones(n)
    samples = {"x_m": x, "z_m": z, "theta_rad": theta, **{
        name: np.gradient(v, t, axis=0) for name, v in
        (("vx_m_s", x), ("vz_m_s", z), ("omega_rad_s", theta))}}
    attrs = {"model": model, "scene": scene, "seed": seed, "status": "ok", "stop_reason": "rest",
             "steps": 5000 + seed, "particles": 900 + seed, "at_rest": 1, "cpu_s": 10.0 + seed,
             "engine_cpu_s": 9.0 + seed, "config_hash": f"h{seed}", "surface_height_m": 0.3,
             "cell_width_m": 0.25, "step_verdict": "ok", "trailing_motion_m": 1e-5,
             "git_revision": "rev", "resumed_at_s": resumed, "host_cpu": "cpu",
             "time_step_s": 1e-4, "bed_packing_fraction": 0.84}
    ds = run_dataset(t, LABELS[scene], samples, x0, z0, np.full(n, 0.25), attrs,
                     radius_m=np.full(n, 0.0375))
    write_atomic(ds, path)
    return path


def model_runs(root: Path, model: str, scale: float = 1.0, skip: tuple = ()) -> list[Path]:
    return [run_file(root / model / "runs" / scene / f"seed{seed}.nc", model, scene, seed, scale,
                     "0.2 0.4" if (scene, seed) == ("twins", 2) else "")
            for scene in LABELS for seed in SEEDS if (scene, seed) not in skip]


def stored(path: Path) -> xr.Dataset:
    """The file as stored: types and attributes undecoded."""
    with xr.open_dataset(path, decode_cf=False) as ds:
        return ds.load()


def test_the_check_names_what_a_cf_reader_would_miss(root):
    """The committed datasets predate these rules: the check finds their gaps."""
    found = cf.problems(stored(root / COMMITTED))
    assert "scene: no long_name" in found and "time: no axis T" in found
    assert "run_engine_cpu_s: a float without units" in found
    assert any("cf_role=trajectory_id" in line for line in found)


def test_a_run_file_is_one_trajectory(tmp_path):
    raw = stored(run_file(tmp_path / "seed1.nc", "m", "twins", 1))
    assert cf.problems(raw) == []
    assert raw["run_id"].ndim == 0 and str(raw["run_id"].values) == "m/twins/seed1"
    assert raw["run_id"].attrs["cf_role"] == "trajectory_id"
    assert raw["time"].attrs["axis"] == "T" and raw.attrs["featureType"] == "trajectory"


def test_the_aggregated_dataset_stores_flags_and_counts_as_integers(tmp_path):
    paths = model_runs(tmp_path, "m", skip=(("twins", 3),))  # one run missing
    made = aggregate_runs(paths, "m")
    write_atomic(made, tmp_path / "dataset.nc")
    raw = stored(tmp_path / "dataset.nc")
    assert cf.problems(raw) == []
    assert raw["run_id"].dims == ("scene", "seed")
    assert str(raw["run_id"].sel(scene="twins", seed=2).values) == "m/twins/seed2"
    for name in ("run_steps", "run_particles", "run_at_rest"):
        assert raw[name].dtype == np.int32 and raw[name].attrs["_FillValue"] == -1
        assert int(raw[name].sel(scene="twins", seed=3)) == -1  # the missing run
    assert raw["run_steps"].sel(scene="twins", seed=2) == 5002
    assert list(raw["run_at_rest"].attrs["flag_values"]) == [0, 1]
    resumed = raw["run_resumed_at_s"]
    assert resumed.dtype == np.float64 and resumed.attrs["units"] == "s"
    assert float(resumed.sel(scene="twins", seed=2)) == 0.2  # the first of its resumes
    assert np.isnan(resumed.sel(scene="twins", seed=1))
    assert raw["dx_m_mean"].attrs["cell_methods"].startswith("seed: mean")
    assert raw["cm_dz_m_std"].attrs["cell_methods"].startswith(
        "intruder: mean (weighted by mass_kg) seed: standard_deviation")
    # read back, a count is the float it always was in memory: NaN for the missing run
    back = load_dataset(tmp_path / "dataset.nc")
    assert back["run_steps"].dtype == np.float64
    assert np.isnan(back["run_steps"].sel(scene="twins", seed=3))
    xr.testing.assert_identical(back, made)
    assert run_of(back, "twins", 2).attrs["resumed_at_s"] == "0.2"


def test_an_older_dataset_reads_as_the_new_encoding_with_every_value_kept(root, tmp_path):
    """A committed dataset (float at_rest, steps and particles; resume times as strings) taken
    run by run and written anew: every variable it had keeps its name and values; the resume
    time becomes the number its string says."""
    old = load_dataset(root / COMMITTED)
    assert old["run_resumed_at_s"].dtype.kind == "U" and old["run_at_rest"].dtype.kind == "f"
    runs = [(str(sc), int(se)) for sc in old.scene.values for se in old.seed.values]
    write_atomic(combine_aggregates([(old, runs)]), tmp_path / "new.nc")
    assert cf.problems(stored(tmp_path / "new.nc")) == []
    new = load_dataset(tmp_path / "new.nc")
    assert set(old.variables) <= set(new.variables)
    for name in old.variables:
        if name != "run_resumed_at_s":
            xr.testing.assert_equal(new[name], old[name])
    times = np.vectorize(resumed_at, otypes=[float])(old["run_resumed_at_s"].values)
    assert np.isfinite(times).any()  # the committed dataset has resumed runs
    np.testing.assert_array_equal(new["run_resumed_at_s"].values, times)
    for scene, seed in runs:
        assert run_of(new, scene, seed).attrs == run_of(old, scene, seed).attrs


def test_the_ladder_table(tmp_path):
    datasets = {"ref": aggregate_runs(model_runs(tmp_path, "ref"), "ref"),
                "fast": aggregate_runs(model_runs(tmp_path, "fast", 1.05), "fast")}
    out = SimpleNamespace(**{k: tmp_path / f"ladder.{k}" for k in ("table", "png", "pdf")},
                          summary=tmp_path / "ladder.md")
    write_ladder_products(datasets, "ref", ["single_x0_0cm", "twins"], 0.1, out,
                          {"ref": "the reference", "fast": "faster"})
    raw = stored(out.table)
    assert cf.problems(raw) == []
    assert raw["speedup"].attrs["units"] == "1" and raw["nrmse"].attrs["units"] == "1"


def test_the_calibration_dataset(tmp_path):
    runs = {c: [str(p) for p in model_runs(tmp_path, c, scale)]
            for c, scale in (("good", 1.0), ("deep", 1.5))}
    model = Model(name="m", dimension=2)
    ds = calibration_products.describe(
        calibration_dataset(runs, {"good": model, "deep": model}, list(SEEDS)))
    write_atomic(ds, tmp_path / "calibration.nc")
    raw = stored(tmp_path / "calibration.nc")
    assert cf.problems(raw) == []
    assert raw["value"].attrs["ancillary_variables"] == "unit"
    assert raw["mean"].attrs["cell_methods"] == "seed: mean"


def test_the_sensitivity_dataset(tmp_path):
    runs = {p: model_runs(tmp_path, p, scale) for p, scale in (("base", 1.0), ("mu", 1.2))}
    ds = sensitivity_dataset(runs, {"base": ("base", None), "mu": ("contact.friction", 0.6)},
                             list(LABELS), list(SEEDS))
    write_atomic(ds, tmp_path / "sensitivity.nc")
    raw = stored(tmp_path / "sensitivity.nc")
    assert cf.problems(raw) == []
    assert raw["final_dx_m_std"].attrs["cell_methods"] == "seed: standard_deviation (ddof 1)"


def test_the_slab_dataset(tmp_path):
    slab = aggregate_runs(model_runs(tmp_path, "slab"), "slab")
    reference = aggregate_runs(model_runs(tmp_path, "2d", 1.3), "2d")
    write_atomic(study_dataset({"slab": slab}, ("2d", reference)), tmp_path / "slab.nc")
    raw = stored(tmp_path / "slab.nc")
    assert cf.problems(raw) == []
    assert raw["run_final"].dtype == np.int32
    assert str(raw["unit"].sel(quantity="single_x0_0cm_dtheta").values) == "rad"


def test_the_stability_dataset(tmp_path):
    points = {"b__E5e07_k20": (5e7, 20.0), "b__E5e07_k1": (5e7, 1.0)}
    paths = [run_file(tmp_path / p / "runs/twins/seed1.nc", p, "twins", 1) for p in points]
    write_atomic(sweep_dataset(paths, points, "b"), tmp_path / "stability.nc")
    assert cf.problems(stored(tmp_path / "stability.nc")) == []


def test_the_bed_history(tmp_path):
    states, chunks = [], []
    for seed in (1, 2):
        state = {"seed": seed, "model": "m", "grain_count": 1000 + seed, "chunks": 2,
                 "surface_height_m": 0.3, "packing_fraction": 0.84, "cpu_s": 5.0, "status": "ok"}
        states.append(tmp_path / f"seed{seed}/bed_state.json")
        write_json(states[-1], state)
        for k in (1, 2):
            chunks.append(tmp_path / f"seed{seed}/relax_chunks/chunk{k}.json")
            chunks[-1].parent.mkdir(parents=True, exist_ok=True)
            chunks[-1].write_text(json.dumps({"chunk": k, "rms_speed_m_s": 0.1 / k}))
    ds = bed_history_dataset([str(p) for p in chunks], [str(p) for p in states])
    write_atomic(ds, tmp_path / "history.nc")
    raw = stored(tmp_path / "history.nc")
    assert cf.problems(raw) == []
    assert raw["grain_count"].dtype == np.int32


@pytest.mark.parametrize("name", ["x", "x_mean"])
def test_a_float_without_units_or_a_mean_without_its_method_is_named(name):
    ds = xr.Dataset({name: ("n", [1.0], {"long_name": "a number"})},
                    attrs={"Conventions": cf.CONVENTIONS})
    assert cf.problems(ds) == [f"{name}: a float without units"] + (
        [f"{name}: a mean or std without cell_methods"] if name.endswith("_mean") else [])
