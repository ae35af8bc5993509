"""A damaged run file is named before any job with a command that remakes it and what is built
from it; followed literally, on the smoke study through real Snakemake, the dataset then holds
the remade run (a plain run again after removing the file would keep the dataset as it was:
Snakemake skips a missing file whose products are up to date)."""

from __future__ import annotations

import shutil
import subprocess

import numpy as np
import xarray as xr
from conftest import TINY

from intruders.config import resolve_config
from intruders.files import write_netcdf
from intruders.schedule.remake import built_from, damaged, remake_advice, this_command

SCENE, SEED = "single_x0_0cm", 1


def _snakemake(cmd, root, env, results, *extra):
    return subprocess.run(cmd + [*extra, "--configfile", TINY, "--config",
                                 f"results_dir={results}"],
                          cwd=root, capture_output=True, text=True, env=env, timeout=900)


def test_the_advice_for_a_damaged_run_remakes_it_and_its_dataset(tiny_results, tmp_path, root,
                                                                 snakemake_cmd, clean_env):
    out, _ = tiny_results
    results = tmp_path / "r"
    shutil.copytree(out.parent, results, symlinks=True)  # mtimes kept: all up to date
    run, dataset = results / f"tiny/runs/{SCENE}/seed{SEED}.nc", results / "tiny/dataset.nc"
    # the dataset as if built from an earlier file of that run: what remaking must replace
    with xr.open_dataset(dataset) as ds:
        planted = ds.load()
    planted["x_m"].loc[{"scene": SCENE, "seed": SEED}] = -1.0
    write_netcdf(planted, dataset)
    run.write_bytes(run.read_bytes()[:1000])  # cut: a damaged file

    named = _snakemake(snakemake_cmd, root, clean_env, results, "-n")
    assert named.returncode == 1 and "Job stats" not in named.stdout
    line = next(line for line in named.stderr.splitlines() if line.startswith(f"{run}: "))
    advice = line.split("remake it and what is built from it: ", 1)[1]
    assert advice.startswith(f"rm {run} && ") and f"--forcerun={run}" in advice

    # the old advice, rm and run again, leaves the dataset as it was (nothing makes the run)
    run.unlink()
    plain = _snakemake(snakemake_cmd, root, clean_env, results, "-n")
    assert plain.returncode == 0, plain.stderr[-3000:]
    assert "rule aggregate:" not in plain.stdout and "rule release:" not in plain.stdout
    run.write_bytes(b"damaged again")

    followed = subprocess.run(["bash", "-c", advice], cwd=root, capture_output=True, text=True,
                              env=clean_env, timeout=900)
    assert followed.returncode == 0, followed.stderr[-4000:]
    with xr.open_dataset(run) as remade, xr.open_dataset(dataset) as ds:
        x = remade["x_m"].values  # (intruder, time)
        held = ds["x_m"].sel(scene=SCENE, seed=SEED).values[: x.shape[0], : x.shape[1]]
        np.testing.assert_array_equal(held, x)  # the remade run's, not the planted -1
    with xr.open_dataset(out / f"runs/{SCENE}/seed{SEED}.nc") as first, \
            xr.open_dataset(run) as remade:
        np.testing.assert_array_equal(remade["x_m"].values, first["x_m"].values)  # same seed


def test_the_targets_built_from_a_file_are_the_studies_that_read_it(tmp_path):
    import yaml

    study = resolve_config(yaml.safe_load(open(TINY)), check_engine=False)
    assert built_from(study, "r/tiny/runs/single_x0_0cm/seed1.nc", "run") == [
        "all", "sensitivity", "calibration"]
    assert built_from(study, "r/tiny_ref/runs/twins/seed1.nc", "run") == ["ladder", "calibration"]
    assert built_from(study, "r/tiny/dataset.nc", "dataset") == ["all"]
    assert built_from(study, "r/ladder/tiny_soft/dataset.nc", "ladder") == ["ladder"]
    assert built_from(study, "r/ladder/elsewhere/dataset.nc", "ladder") == []
    cut, whole = tmp_path / "cut.nc", tmp_path / "whole.nc"
    xr.Dataset({"x": ("t", np.arange(3.0))}).to_netcdf(whole)
    cut.write_bytes(whole.read_bytes()[:100])
    lines = damaged([str(cut), str(whole), str(tmp_path / "absent.nc")], "dataset", study,
                    ["snakemake"])
    assert len(lines) == 1 and lines[0].startswith(f"{cut}: not a readable netCDF file")


def test_the_advice_repeats_this_runs_config_and_forces_the_file():
    command = this_command("/venv/bin/snakemake", ["c.yaml"], {"results_dir": "r", "seeds": [1]})
    assert command == ["/venv/bin/snakemake", "--configfile", "c.yaml", "--config",
                       "results_dir=r", "seeds=[1]"]
    assert this_command("python", [], {}) == ["snakemake"]
    assert remake_advice("r/a b.nc", ["all"], ["snakemake"]) == (
        "remake it and what is built from it: rm 'r/a b.nc' && snakemake "
        "'--forcerun=r/a b.nc' -- all")
    assert remake_advice("r/x.nc", [], ["snakemake"]).startswith("remove it (rm r/x.nc)")
