"""Determinism: the same config and seed give the same products, bit for bit, in a second results
directory (beds poured and relaxed again, the twins released again); only timing differs."""

from __future__ import annotations

import subprocess

import numpy as np

from intruders.analysis.aggregate import aggregate_runs
from intruders.files import load_dataset, read_json

TINY = "configs/smoke.yaml"
#: provenance fields (and the dataset's per-run copies) that measure the machine, not the result
TIMING = {"cpu_s", "engine_cpu_s"}
TIMING_VARIABLES = {f"run_{key}" for key in TIMING}


def _same_dataset(a, b) -> None:
    assert set(a.variables) == set(b.variables)
    for name in set(a.variables) - TIMING_VARIABLES:
        left, right = a[name].values, b[name].values
        if left.dtype.kind in "fc":
            assert np.array_equal(left, right, equal_nan=True), name
        else:
            assert np.array_equal(left, right), name
    assert {k for k in a.attrs if k not in TIMING} == {k for k in b.attrs if k not in TIMING}
    for key, value in a.attrs.items():
        if key not in TIMING:
            assert np.all(value == b.attrs[key]), key


def test_a_second_run_elsewhere_gives_identical_products(tiny_results, tmp_path, root,
                                                         snakemake_cmd, clean_env):
    first, _ = tiny_results
    second = tmp_path / "tiny"
    target = f"{second}/runs/twins/seed1.nc"
    result = subprocess.run(
        snakemake_cmd + ["--cores", "2", "--configfile", TINY, "--config",
                         f"results_dir={tmp_path}", "--", target],
        cwd=root, capture_output=True, text=True, env=clean_env, timeout=600)
    assert result.returncode == 0, result.stderr[-4000:]
    beds = "beds/seed1"
    for name in ("poured.data", "relaxed.data"):
        assert (first / beds / name).read_bytes() == (second / beds / name).read_bytes(), name
    for name in ("poured.json", "bed_state.json"):
        a, b = read_json(first / beds / name), read_json(second / beds / name)
        assert {k: v for k, v in a.items() if k not in TIMING} == \
            {k: v for k, v in b.items() if k not in TIMING}, name
    chunks = sorted(p.name for p in (first / beds / "relax_chunks").glob("*.json"))
    assert chunks
    assert chunks == sorted(p.name for p in (second / beds / "relax_chunks").glob("*.json"))
    for name in chunks:
        assert read_json(first / beds / "relax_chunks" / name) == \
            read_json(second / beds / "relax_chunks" / name)
    run_a, run_b = first / "runs/twins/seed1.nc", second / "runs/twins/seed1.nc"
    _same_dataset(load_dataset(run_a), load_dataset(run_b))
    # and the dataset the workflow aggregates from them
    _same_dataset(aggregate_runs([run_a], "tiny"), aggregate_runs([run_b], "tiny"))
    snapshots = sorted((first / "snapshots/twins/seed1").iterdir())
    assert snapshots
    for path in snapshots:
        assert path.read_bytes() == (second / "snapshots/twins/seed1" / path.name).read_bytes()
