"""A real SLURM: the smoke study submitted through profiles/slurm to a single-node SLURM started
here (munge, slurmctld, slurmd from Debian's packages), compared with the local run.

The smallest target that still runs every stage: one bed (prepare_bed -> the relax checkpoint),
the twins released on it, the model's dataset.  A second model, ``tiny_mpi`` (tiny's physics on
tiny's beds), releases the same twins on two MPI ranks: ``srun -n 2`` inside its SLURM job.
Skipped, with the reason, where SLURM cannot be started (not root, no apt-get, a SLURM of
somebody else's already here); the daemons it started are stopped by their PIDs.
"""

from __future__ import annotations

import re
import subprocess
import time

import local_slurm
import numpy as np
import pytest
import xarray as xr
import yaml

TINY = "configs/smoke.yaml"
EXTRA = {
    "models": {"tiny_mpi": {"extends": "tiny", "bed_from": "tiny",
                            "release": {"t_max_s": 0.02, "stop_at_rest": False}}},
    "study": {"models": ["tiny", "tiny_mpi"], "scenes": ["twins"]},
    "cluster": {"tasks": {"tiny_mpi": 2}},
    # tiny is the smoke sensitivity study's base and a calibration candidate too: its dataset
    # would gather their scenes as well
    "sensitivity": {"scenes": ["twins"]},
    "calibration": {"scenes": ["twins"]},
}
# attributes that depend on the process, not on the physics
TIMING = {"cpu_s", "engine_cpu_s"}


@pytest.fixture(scope="module")
def slurm(tmp_path_factory):
    reason = local_slurm.unavailable_reason()
    if reason:
        pytest.skip(f"no local SLURM: {reason}")
    try:
        local_slurm.install()
    except (local_slurm.SlurmUnavailable, OSError, subprocess.TimeoutExpired) as error:
        pytest.skip(f"no local SLURM: installing {' '.join(local_slurm.PACKAGES)} failed: {error}")
    cluster = local_slurm.LocalSlurm(tmp_path_factory.mktemp("slurm"))
    with cluster:
        yield cluster
    # every daemon it started is gone
    for name in ("slurmd", "slurmctld", "munged"):
        assert name not in cluster.started
    assert not local_slurm.SLURM_CONF.exists()


@pytest.fixture(scope="module")
def slurm_run(slurm, root, tmp_path_factory, snakemake_cmd, clean_env):
    out = tmp_path_factory.mktemp("slurm_results")
    extra = out / "extra.yaml"
    extra.write_text(yaml.safe_dump(EXTRA))
    logs = out / "slurm_logs"
    start = time.monotonic()
    result = subprocess.run(
        snakemake_cmd + ["--profile", "profiles/slurm", "--configfile", TINY, str(extra),
                         "--config", f"results_dir={out}",
                         "--slurm-init-seconds-before-status-checks", "2",
                         "--slurm-logdir", str(logs), "--retries", "0",
                         "--", f"{out}/tiny/dataset.nc", f"{out}/tiny_mpi/runs/twins/seed1.nc"],
        cwd=root, capture_output=True, text=True, env=clean_env, timeout=600)
    wall = time.monotonic() - start
    assert result.returncode == 0, (result.stdout + result.stderr)[-6000:]
    return out, logs, result.stdout + result.stderr, wall


def submitted_jobs(output: str) -> dict[str, str]:
    """SLURM job id -> rule, from Snakemake's log of the run."""
    ids = re.findall(r"Job (\d+) has been submitted with SLURM jobid (\d+)", output)
    names = {}
    for block in re.split(r"\n(?=\[)", output):
        rule = re.search(r"(?m)^(?:rule|checkpoint|localrule) (\w+):", block)
        jobid = re.search(r"(?m)^\s*jobid: (\d+)", block)
        if rule and jobid:
            names[jobid.group(1)] = rule.group(1)
    return {slurm_id: names.get(job, "?") for job, slurm_id in ids}


def show_job(slurm_id: str) -> dict[str, str]:
    text = subprocess.run(["scontrol", "show", "job", slurm_id], capture_output=True, text=True,
                          timeout=30).stdout
    return dict(re.findall(r"(\w+)=(\S*)", text))


def test_every_lammps_job_went_through_sbatch(slurm_run):
    out, logs, output, wall = slurm_run
    jobs = submitted_jobs(output)
    rules = sorted(jobs.values())
    assert rules == ["aggregate", "prepare_bed", "relax", "release", "release"], jobs
    for slurm_id, rule in jobs.items():
        info = show_job(slurm_id)  # MinJobAge keeps finished jobs in slurmctld for 10 min
        assert info.get("JobState") == "COMPLETED", (rule, info)
        assert info.get("Partition") == local_slurm.PARTITION
        assert f"rule_{rule}" in info.get("Comment", ""), info
        # the plugin's log of that job, kept on success by the profile
        assert list(logs.glob(f"rule_{rule}/**/{slurm_id}.log")), (rule, slurm_id)
    print(f"SLURM run: {len(jobs)} jobs, {wall:.0f} s wall")


def test_the_mpi_model_ran_on_two_ranks_under_srun(slurm_run):
    out, _, output, _ = slurm_run
    jobs = submitted_jobs(output)
    infos = [show_job(i) for i, rule in jobs.items() if rule == "release"]
    mpi = [info for info in infos if "tiny_mpi" in info.get("Comment", "")]
    assert len(mpi) == 1 and mpi[0].get("NumTasks") == "2", infos
    assert [info.get("NumTasks") for info in infos if info not in mpi] == ["1"]
    log = (out / "logs/tiny_mpi/release/twins/seed1.log").read_text()
    assert re.search(r"(1 by 2|2 by 1) by 1 MPI processor grid", log), log[:3000]
    ds = xr.open_dataset(out / "tiny_mpi/runs/twins/seed1.nc")
    assert ds.attrs["status"] == "ok" and ds.attrs["mpi_tasks"] == 2
    # rank 0 alone wrote: one netCDF, one replayable input, the snapshots once each
    assert not list((out / "tiny_mpi/runs/twins").glob(".*tmp"))
    dumps = [p.name for p in (out / "tiny_mpi/snapshots/twins/seed1").glob("*.dump")]
    assert dumps == ["t0.000s.dump"]
    # two ranks sum in another order: the same physics, not the same bits (chaotic packing)
    one = xr.open_dataset(out / "tiny/runs/twins/seed1.nc").sel(time=ds.time)
    for name in ("x_m", "z_m"):
        assert float(np.abs(ds[name] - one[name]).max()) < 0.01


def test_results_equal_the_local_run(slurm_run, tiny_results):
    out, _, _, _ = slurm_run
    local, _ = tiny_results
    for name in ("poured.data", "relaxed.data"):
        assert (out / "tiny/beds/seed1" / name).read_bytes() == \
            (local / "beds/seed1" / name).read_bytes(), name
    ours = xr.open_dataset(out / "tiny/runs/twins/seed1.nc")
    theirs = xr.open_dataset(local / "runs/twins/seed1.nc")
    assert set(ours.data_vars) == set(theirs.data_vars)
    for name in ours.variables:
        assert np.array_equal(ours[name].values, theirs[name].values), name
    differ = {k for k in ours.attrs if k not in TIMING and ours.attrs[k] != theirs.attrs.get(k)}
    assert not differ, {k: (ours.attrs[k], theirs.attrs.get(k)) for k in differ}
    # the local study's dataset also pads for its triplet and for its longer runs (runs end at
    # rest or at the floor): compare the twins' two intruders over the twins' own time axis
    dataset = xr.open_dataset(out / "tiny/dataset.nc")
    reference = xr.open_dataset(local / "dataset.nc").sel(scene=["twins"]).isel(
        intruder=slice(0, dataset.sizes["intruder"]), time=slice(0, dataset.sizes["time"]))
    for name, ours in dataset.data_vars.items():
        if name in ("run_cpu_s", "run_engine_cpu_s"):
            continue
        numeric = np.issubdtype(ours.dtype, np.number)
        assert np.array_equal(ours.values, reference[name].values, equal_nan=numeric), name
