"""Committed runs and beds (intruders.store.committed): a finished run copied into the
repository comes back into a fresh results folder instead of being released, and a committed bed
is released on instead of prepared again, only while they belong to the current model."""

from __future__ import annotations

import filecmp
import json
import shutil
import subprocess

import numpy as np
import xarray as xr
from conftest import TINY

from intruders.config import resolve_config
from intruders.files import write_netcdf
from intruders.store.committed import committed_runs, keep_beds, keep_runs

RUN = "tiny/runs/single_x0_0cm/seed1.nc"


def _snakemake(cmd, root, env, results, kept, *extra, run=RUN):
    return subprocess.run(
        cmd + [*extra, "--configfile", TINY, "--config", f"results_dir={results}",
               f"committed_runs={kept}", "--", f"{results}/{run}"],
        cwd=root, capture_output=True, text=True, env=env, timeout=300)


def _jobs(plan) -> set[str]:
    """The rules a dry run would run (its job stats table)."""
    table = plan.stdout.split("Job stats:")[1].split("total")[0]
    return {line.split()[0] for line in table.splitlines()[3:] if line.strip()}


def test_a_kept_run_is_copied_back_not_released(tiny_results, tmp_path, root, snakemake_cmd,
                                                 clean_env):
    out, _ = tiny_results
    kept = tmp_path / "kept"
    written = keep_runs(out.parent, ["tiny"], kept)
    assert kept / "tiny/single_x0_0cm/seed1.nc" in written
    assert (kept / "tiny/single_x0_0cm/seed1.tsv").exists()
    fresh = tmp_path / "fresh"
    plan = _snakemake(snakemake_cmd, root, clean_env, fresh, kept, "-n")
    assert plan.returncode == 0, plan.stderr[-3000:]
    assert _jobs(plan) == {"restore_run"}
    made = _snakemake(snakemake_cmd, root, clean_env, fresh, kept, "--cores", "1")
    assert made.returncode == 0, made.stderr[-3000:]
    assert filecmp.cmp(fresh / RUN, out / "runs/single_x0_0cm/seed1.nc", shallow=False)
    assert filecmp.cmp(fresh / "benchmarks/tiny/release/single_x0_0cm/seed1.tsv",
                       kept / "tiny/single_x0_0cm/seed1.tsv", shallow=False)


def test_a_kept_run_of_another_model_is_released_and_said(tiny_results, tmp_path, root,
                                                           snakemake_cmd, clean_env):
    out, _ = tiny_results
    kept = tmp_path / "kept"
    keep_runs(out.parent, ["tiny"], kept)
    stale = kept / "tiny/single_x0_0cm/seed1.nc"
    with xr.open_dataset(stale) as ds:
        other = ds.load().assign_attrs(config_hash="0123456789abcdef")  # made by another tiny
    write_netcdf(other, stale)
    plan = _snakemake(snakemake_cmd, root, clean_env, tmp_path / "fresh", kept, "-n")
    assert plan.returncode == 0, plan.stderr[-3000:]
    jobs = _jobs(plan)
    assert "release" in jobs and "prepare_bed" in jobs and "restore_run" not in jobs
    assert f"committed run not used: {stale} was made by another tiny" in plan.stderr


def test_a_kept_run_whose_particles_the_study_draws_is_released(tiny_results, tmp_path, root,
                                                                 snakemake_cmd, clean_env):
    """A committed run has no snapshots: the default study's first seed of twins is drawn from them,
    so that run is released (else two rules would make it)."""
    out, _ = tiny_results
    kept = tmp_path / "kept"
    keep_runs(out.parent, ["tiny"], kept)
    plan = _snakemake(snakemake_cmd, root, clean_env, tmp_path / "fresh", kept, "-n",
                      run="tiny/figures/snapshots_twins.png")
    assert plan.returncode == 0, plan.stderr[-3000:]
    assert "restore_run" not in _jobs(plan) and "release" in _jobs(plan)
    assert (f"committed run not used: {kept / 'tiny/twins/seed1.nc'}: the default study draws "
            "its particles") in plan.stderr


def test_a_damaged_or_misplaced_kept_run_is_refused_and_said(tiny_results, tmp_path):
    out, config = tiny_results
    study = resolve_config(config, check_engine=False)
    kept = tmp_path / "kept"
    keep_runs(out.parent, ["tiny"], kept)
    good = kept / "tiny/single_x0_0cm/seed1.nc"
    (kept / "tiny/twins/seed1.nc").write_text("not netCDF")             # damaged
    shutil.copy(good, kept / "tiny/twins/seed2.nc")                       # another run's file
    shutil.copy(good.with_suffix(".tsv"), kept / "tiny/twins/seed2.tsv")
    (kept / "tiny/single_x0_4cm/seed1.tsv").unlink()                      # no benchmark
    usable, said, _ = committed_runs(kept, study.models, study.scenes)
    assert usable[("tiny", "single_x0_0cm", 1)] == good
    assert not {("tiny", "twins", 1), ("tiny", "twins", 2),
                ("tiny", "single_x0_4cm", 1)} & set(usable)
    text = "\n".join(said)
    assert f"{kept / 'tiny/twins/seed1.nc'} cannot be read" in text
    assert "tiny/twins/seed2.nc: it holds run ('tiny', 'single_x0_0cm', 1)" in text
    assert "tiny/single_x0_4cm/seed1.nc: its benchmark seed1.tsv is missing" in text


def _with_beds(cmd, root, env, results, beds, *extra, run="tiny_ref/runs/twins/seed1.nc"):
    return subprocess.run(
        cmd + [*extra, "--configfile", TINY, "--config", f"results_dir={results}",
               f"committed_beds={beds}", f"committed_runs={results}-no-kept-runs", "--",
               f"{results}/{run}"],
        cwd=root, capture_output=True, text=True, env=env, timeout=300)


def test_a_kept_bed_is_released_on_instead_of_prepared_again(tiny_results, tmp_path, root,
                                                               snakemake_cmd, clean_env):
    """A relaxed bed kept in the repository: the release reads it, no bed job runs, and the run
    is the one made on the bed where it was prepared."""
    out, _ = tiny_results
    beds = tmp_path / "beds"
    written = keep_beds(out.parent, ["tiny"], beds)
    assert beds / "tiny/seed1" in written and (beds / "tiny/seed1/relax_chunks").is_dir()
    assert (beds / "tiny/seed1/poured.json").is_file()  # what preparing it cost
    fresh = tmp_path / "fresh"
    plan = _with_beds(snakemake_cmd, root, clean_env, fresh, beds, "-n")
    assert plan.returncode == 0, plan.stderr[-3000:]
    assert _jobs(plan) == {"release"}  # tiny_ref releases on tiny's beds: the kept one
    made = _with_beds(snakemake_cmd, root, clean_env, fresh, beds, "--cores", "1")
    assert made.returncode == 0, made.stderr[-3000:]
    with xr.open_dataset(fresh / "tiny_ref/runs/twins/seed1.nc") as new, \
            xr.open_dataset(out.parent / "tiny_ref/runs/twins/seed1.nc") as old:
        for name in ("x_m", "z_m", "theta_rad"):
            np.testing.assert_array_equal(new[name].values, old[name].values)


def test_a_bed_kept_again_holds_only_its_own_relaxation_records(tiny_results, tmp_path):
    """Keeping a bed over an earlier one of the same seed (one made again) leaves no chunk
    record of the earlier bed behind."""
    out, _ = tiny_results
    beds = tmp_path / "beds"
    keep_beds(out.parent, ["tiny"], beds)
    chunks = beds / "tiny/seed1/relax_chunks"
    made = sorted(p.name for p in chunks.glob("chunk_*.json"))
    (chunks / "chunk_999.json").write_text("{}")  # a record of a longer, earlier relaxation
    keep_beds(out.parent, ["tiny"], beds)
    assert sorted(p.name for p in chunks.glob("chunk_*.json")) == made


def test_a_kept_bed_of_another_model_is_prepared_again_and_said(tiny_results, tmp_path, root,
                                                                snakemake_cmd, clean_env):
    out, _ = tiny_results
    beds = tmp_path / "beds"
    keep_beds(out.parent, ["tiny"], beds)
    state_file = beds / "tiny/seed1/bed_state.json"
    state = json.loads(state_file.read_text())
    state_file.write_text(json.dumps({**state, "bed_hash": "0123456789abcdef"}))
    plan = _with_beds(snakemake_cmd, root, clean_env, tmp_path / "fresh", beds, "-n")
    assert plan.returncode == 0, plan.stderr[-3000:]
    assert {"prepare_bed", "relax", "release"} <= _jobs(plan)
    assert f"committed bed not used: {beds / 'tiny/seed1'} was made by another tiny" in plan.stderr


KERNEL = "slab_coarse_wide_E5M_s8_m0p5_kernel"


def _kept_copy(root, tmp_path, scene="drop_4x", seed=2, **attrs):
    """A copy of a committed run of the main job, its attributes changed, in a committed folder
    of its own."""
    import netCDF4

    source = root / "inputs/runs" / KERNEL / scene / f"seed{seed}.nc"
    kept = tmp_path / "kept"
    target = kept / KERNEL / scene / source.name
    target.parent.mkdir(parents=True)
    shutil.copy(source, target)
    shutil.copy(source.with_suffix(".tsv"), target.with_suffix(".tsv"))
    with netCDF4.Dataset(target, "a") as ds:
        for name, value in attrs.items():
            ds.setncattr(name, value)
    return kept, target


def test_a_committed_run_of_another_lammps_is_released_and_said(root, tmp_path, default_config,
                                                                snakemake_cmd, clean_env):
    """The start of a run names, one line per model, the committed runs another LAMMPS made,
    and releases them."""
    kept, target = _kept_copy(root, tmp_path, lammps_version="20230802")
    plan = subprocess.run(
        snakemake_cmd + ["-n", "--config", f"committed_runs={kept}",
                         f"results_dir={tmp_path / 'r'}"],
        cwd=root, capture_output=True, text=True, env=clean_env, timeout=300)
    assert plan.returncode == 0, plan.stderr[-3000:]
    assert (f"not used: 1 committed runs of {KERNEL} (first {target}): made by LAMMPS 20230802, "
            "this is LAMMPS 20250722") in plan.stderr
    made = tmp_path / "r" / KERNEL / "runs/drop_4x/seed2.nc"
    release = plan.stdout.split(f"output: {made}")[0].rsplit("rule ", 1)[1]
    assert release.startswith("release:")


def test_kernel_runs_are_matched_on_the_kernels_sources(root, tmp_path, default_config):
    """A run on the compiled kernel records its sources' digest and stands in only while the
    kernel is built from them; the committed ones, made before the record, stand for the
    sources that began it (intruders.store.engines); runs on pair granular ignore the kernel."""
    from intruders.kernel.native.build import sources_digest
    from intruders.store.engines import UNRECORDED_KERNEL_SOURCES, Engine, current_engine
    from intruders.store.provenance import kernel_provenance

    study = resolve_config(default_config, check_engine=False)
    here = current_engine()
    assert here.kernel_sources_sha256 == sources_digest()
    on_disk = len(list((root / "inputs/runs" / KERNEL).glob("*/seed*.nc")))
    usable, _, other = committed_runs(root / "inputs/runs", study.models, study.scenes)
    assert sum(model == KERNEL for model, _, _ in usable) == on_disk >= 33 and other == []
    rebuilt = Engine(here.lammps_version, "0" * 64)  # the kernel's sources changed since
    usable, _, other = committed_runs(root / "inputs/runs", study.models, study.scenes,
                                      engine=rebuilt)
    assert not any(model == KERNEL for model, _, _ in usable)
    assert any(model == "slab_coarse_wide_E5M_s8_m0p5" for model, _, _ in usable)
    # one line per kernel model with committed runs (the main job's rung's, then the others')
    on_kernel = {m for m, model in study.models.items() if model.engine.kernel == "compiled"
                 and (root / "inputs/runs" / m).is_dir()}
    assert len(other) == len(on_kernel) and all(
        "made by the compiled kernel from other sources" in line for line in other)
    assert f"{on_disk} committed runs of {KERNEL} (first {root}/inputs/runs/{KERNEL}/drop_1x/" \
           f"seed1.nc): made by the compiled kernel from other sources (sha256 " \
           f"{UNRECORDED_KERNEL_SOURCES[:12]}, the present 000000000000)" in other
    kept, _ = _kept_copy(root, tmp_path, kernel_sources_sha256="0" * 64)
    assert set(committed_runs(kept, study.models, study.scenes, engine=rebuilt)[0]) == {
        (KERNEL, "drop_4x", 2)}
    assert kernel_provenance(study.models[KERNEL]) == {"kernel_sources_sha256": sources_digest()}
    assert kernel_provenance(study.models["slab_coarse_wide_E5M_s8_m0p5"]) == {}


def test_a_run_not_committed_names_a_file_no_rule_makes(tmp_path):
    from intruders.store.committed import committed_file

    runs = {("tiny", "twins", 1): tmp_path / "tiny/twins/seed1.nc"}
    assert committed_file(runs, "tiny", "twins", "1", ".tsv") == str(
        tmp_path / "tiny/twins/seed1.tsv")
    assert committed_file(runs, "tiny", "twins", "2", ".nc") == "not-committed:tiny/twins/seed2.nc"


def test_a_committed_beds_chunk_records_are_its_own_and_the_others_the_relax_jobs(tmp_path):
    from intruders.store.committed import relax_records

    kept, made = tmp_path / "kept", tmp_path / "made"
    for folder in (kept / "relax_chunks", made):
        folder.mkdir(parents=True)
        (folder / "chunk_0001.json").write_text("{}")
    records = relax_records({("tiny", 1): kept}, "tiny", [1, 2], lambda seed: str(made))
    assert records == [str(kept / "relax_chunks/chunk_0001.json"), str(made / "chunk_0001.json")]
