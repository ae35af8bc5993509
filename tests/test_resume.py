"""Nothing lost: a release killed with SIGKILL (the whole Snakemake process group) once its first
restart exists resumes from it when Snakemake reruns, and matches the uninterrupted run of the
smoke study: bit for bit up to the restart, to rounding just after it, and within the packing's
own chaos at the end (docs/restarts.md).  Also a relaxation killed in-process resumes."""

from __future__ import annotations

import os
import re
import shutil
import signal
import subprocess
import time

import numpy as np
import pytest

from intruders.files import load_dataset, read_json

TINY = "configs/smoke.yaml"
VARIABLES = ("x_m", "z_m", "theta_rad", "vx_m_s", "vz_m_s", "omega_rad_s")
#: measured: a 1e-15 relative change of one grain's velocity at 0.04 s moves the smoke twins by
#: up to 1.1 cm by 0.3 s; resuming moved them by 0.4 cm (x) and 0.9 cm (z)
CHAOS_M = 0.025


def _wait_for(pattern, root, proc, timeout_s=180.0):
    start = time.monotonic()
    while time.monotonic() - start < timeout_s:
        found = list(root.glob(pattern))
        if found:
            return found
        assert proc.poll() is None, "the run ended before writing a restart"
        time.sleep(0.05)
    raise AssertionError(f"no {pattern} under {root} after {timeout_s} s")


def test_a_killed_release_resumes_from_its_restart(tiny_results, tmp_path, root, snakemake_cmd,
                                                   clean_env):
    reference_dir, config = tiny_results
    beds = tmp_path / "tiny/beds/seed1"
    beds.mkdir(parents=True)
    for name in ("poured.data", "poured.json", "relaxed.data", "bed_state.json"):
        shutil.copy(reference_dir / "beds/seed1" / name, beds / name)
    target = tmp_path / "tiny/runs/twins/seed1.nc"
    command = snakemake_cmd + ["--cores", "1", "--configfile", TINY, "--config",
                               f"results_dir={tmp_path}"]
    proc = subprocess.Popen(command + ["--", str(target)], cwd=root, env=clean_env,
                            stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL,
                            start_new_session=True)
    try:
        restarts = tmp_path / "tiny/runs/twins/restart/seed1"
        _wait_for("*/step*/state.json", restarts, proc)
    finally:
        os.killpg(proc.pid, signal.SIGKILL)
        proc.wait()
    assert not target.exists()
    # a killed Snakemake leaves its lock: unlock, then rerun the incomplete job
    for extra in (["--unlock"], ["--rerun-incomplete"]):
        result = subprocess.run(command + extra + ["--", str(target)], cwd=root, env=clean_env,
                                capture_output=True, text=True, timeout=600)
        assert result.returncode == 0, result.stderr[-4000:]
    assert not (tmp_path / "tiny/runs/twins/restart").exists()  # removed once complete
    log = (tmp_path / "logs/tiny/release/twins/seed1.log").read_text()
    resumed_at = float(re.search(r"resumed from a restart at (\S+) of", log).group(1))
    assert resumed_at > 0
    assert re.search(r"progress release twins: .* steps/s, about \d+:\d\d:\d\d left", log)

    reference = load_dataset(reference_dir / "runs/twins/seed1.nc")
    resumed = load_dataset(target)
    # the twins stop at the floor (the guard): where exactly is set by the trajectory, which
    # after the resume drifts by chaos (below CHAOS_M, checked below), so the time axes agree
    # up to the earlier end (its last, guard-stopped sample aside)
    n = min(reference.sizes["time"], resumed.sizes["time"]) - 1
    assert np.array_equal(reference.time[:n], resumed.time[:n])
    assert abs(float(reference.time[-1]) - float(resumed.time[-1])) < 0.05
    for key, value in reference.attrs.items():
        # the deepest overlap, the last 0.1 s of motion and the step count of the end are
        # measured on that trajectory too
        if key not in ("cpu_s", "engine_cpu_s", "max_overlap_fraction", "trailing_motion_m",
                       "steps", "resumed_at_s"):
            assert np.all(resumed.attrs[key] == value), key
    # the file says it was resumed, and when: the time the log gave
    assert reference.attrs["resumed_at_s"] == ""
    assert [float(t) for t in resumed.attrs["resumed_at_s"].split()] == [resumed_at]
    reference, resumed = reference.isel(time=slice(0, n)), resumed.isel(time=slice(0, n))
    t = reference.time.values
    before = t <= resumed_at + 1e-9
    just_after = (t > resumed_at + 1e-9) & (t <= resumed_at + 0.004)
    for name in VARIABLES:
        assert np.array_equal(reference[name][:, before], resumed[name][:, before]), name
    for name in ("x_m", "z_m"):
        assert float(np.abs(reference[name] - resumed[name])[:, just_after].max()) < 1e-8, name
        assert float(np.abs(reference[name] - resumed[name]).max()) < CHAOS_M, name
    snapshots = sorted(p.name for p in (tmp_path / "tiny/snapshots/twins/seed1").iterdir())
    assert snapshots == sorted(p.name for p in (reference_dir / "snapshots/twins/seed1").iterdir())


def test_a_killed_relaxation_resumes(tiny_results, tmp_path, monkeypatch):
    from intruders.config import resolve_config
    from intruders.kernel import restart
    from intruders.simulate.bed import relax_bed

    reference_dir, config = tiny_results
    model = resolve_config(config, check_engine=False).models["tiny"]
    save = restart.RestartStore.save

    class Killed(Exception):
        pass

    def save_then_die(self, sim, step, state):
        save(self, sim, step, state)
        sim.run(2000)  # die a little after the restart, as a kill would
        raise Killed

    args = (model, 1, reference_dir / "beds/seed1/poured.data", tmp_path / "relaxed.data",
            tmp_path / "bed_state.json", tmp_path / "chunks", tmp_path / "relax.log")
    monkeypatch.setattr(restart.RestartStore, "save", save_then_die)
    with pytest.raises(Killed):
        relax_bed(*args)
    shutil.rmtree(tmp_path / "chunks")  # Snakemake deletes a killed job's outputs
    monkeypatch.setattr(restart.RestartStore, "save", save)
    state = relax_bed(*args)
    assert "resumed from a restart" in (tmp_path / "relax.log").read_text()
    assert not (tmp_path / "restart").exists()
    expected = read_json(reference_dir / "beds/seed1/bed_state.json")
    assert state.status == "ok" and state.steps == expected["steps"]
    records = sorted((tmp_path / "chunks").glob("chunk_*.json"))
    assert len(records) == state.chunks
    first = read_json(records[0])
    assert first == read_json(reference_dir / "beds/seed1/relax_chunks" / records[0].name)
