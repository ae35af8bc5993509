"""Dry run of the full default DAG: jobs per rule follow the scene x model x seed axes."""

from __future__ import annotations

import re
import subprocess

import pytest

from intruders.config import read_study_config, resolve_config
from intruders.store.committed import committed_beds, committed_runs


def job_stats(output: str) -> dict[str, int]:
    block = output.split("Job stats:")[1]
    counts = {}
    for line in block.splitlines()[3:]:
        match = re.match(r"^(\w+)\s+(\d+)$", line.strip())
        if not match:
            break
        counts[match.group(1)] = int(match.group(2))
    return counts


@pytest.mark.parametrize("seeds", [None, 3])
def test_dry_run_lists_every_stage_of_the_default_study(root, default_config, snakemake_cmd,
                                                        clean_env, tmp_path, seeds):
    extra = ["--config", f"results_dir={tmp_path}"] + ([f"seeds={seeds}"] if seeds else [])
    result = subprocess.run(snakemake_cmd + ["-n", "--cores", "2"] + extra, cwd=root,
                            capture_output=True, text=True, env=clean_env, timeout=300)
    assert result.returncode == 0, result.stderr
    if seeds:
        default_config["seeds"] = seeds
    study = resolve_config(default_config, check_engine=False)
    n_models, n_seeds = len(study.study_models), len(study.seeds)
    n_scenes = len(study.study_scenes)
    # scenes may name a model of their own (drop_4x names the study model)
    in_use = study.models_in_use
    n_bed_owners = len({study.models[m].bed_model for m in in_use})
    counts = job_stats(result.stdout)
    # committed beds and runs (inputs/) stand in for preparing and releasing them
    beds, _, _ = committed_beds(root / "inputs/beds", study.models)
    n_beds = len({(study.models[m].bed_model, seed) for m in in_use for seed in study.seeds}
                 - set(beds))
    runs, _, _ = committed_runs(root / "inputs/runs", study.models, study.scenes,
                             study.snapshot_runs)
    asked = {(m, scene, seed) for m in in_use for scene, seed in study.default_runs(m)}
    n_restored = len(asked & set(runs))
    assert counts.get("prepare_bed", 0) == n_beds
    assert counts.get("relax", 0) == n_beds
    assert counts.get("restore_run", 0) == n_restored
    # each scene runs once, released or restored
    assert counts.get("release", 0) + n_restored == n_models * n_scenes * n_seeds
    assert counts["aggregate"] == len(in_use)
    assert counts["figure_time_series"] == 3 * n_models  # paper Figs. 4, 5, 8 (twins' model)
    assert counts["figure_trajectories"] == n_models
    assert counts["report"] == len(in_use)
    assert counts["figure_snapshots"] == n_models * sum(
        s in study.study_scenes for s in ("twins", "quartet_horizontal", "quartet_vertical"))
    # the sweep's points are ordinary models, released by `stability` only
    assert not any("__E" in m for m in in_use)
    assert counts["bed_history"] == n_bed_owners
    # relax is a checkpoint: its jobs are announced as such, and snakemake says the DAG may grow
    assert result.stdout.count("checkpoint relax:") == n_beds
    assert ("involves checkpoint jobs" in result.stdout) == (n_beds > 0)


def test_paper_model_dry_runs_through_the_slurm_profile(root, snakemake_cmd, clean_env, tmp_path):
    result = subprocess.run(
        snakemake_cmd + ["-n", "--profile", "profiles/slurm", "--config",
                         "study={models: [paper], scenes: [twins]}", f"results_dir={tmp_path}"],
        cwd=root, capture_output=True, text=True, env=clean_env, timeout=300)
    assert result.returncode == 0, result.stderr[-3000:]
    counts = job_stats(result.stdout)
    seeds = resolve_config(read_study_config(root / "config.yaml", root), check_engine=False).seeds
    assert counts["prepare_bed"] == counts["relax"] == len(seeds)
    assert "paper/beds/seed1/poured.data" in result.stdout


def test_publish_parts_run_alone_and_publish_needs_all(root, snakemake_cmd, clean_env,
                                                      tmp_path):
    """Each part of `publish` is its own job (one rule, a part per study), so the ladder can be
    published without re-running the stability sweep; `publish` itself lists them all (in a
    results folder of its own: a checkout's own publications would leave nothing to list)."""
    result = subprocess.run(snakemake_cmd + ["-n", "publish", "--config",
                                             f"results_dir={tmp_path}"],
                            cwd=root, capture_output=True, text=True, env=clean_env, timeout=300)
    assert result.returncode == 0, result.stderr[-3000:]
    for part in ("ladder", "stability", "stability_slab_coarse", "sensitivity", "calibration",
                 "slab", "study"):
        assert f"rule publish_{part}:" in result.stdout


def test_the_main_jobs_dataset_holds_its_own_runs_only(root, snakemake_cmd, clean_env, tmp_path):
    """A study model that the ladder releases at six seeds: the main job (one seed) makes or
    restores its one run, not the ladder's six (those are the ladder's, in its own dataset)."""
    result = subprocess.run(
        snakemake_cmd + ["-n", "--cores", "2", "--config",
                         "study={models: [slab_coarse_wide_E5M_s8], scenes: [twins]}", "seeds=1",
                         f"results_dir={tmp_path}"],
        cwd=root, capture_output=True, text=True, env=clean_env, timeout=300)
    assert result.returncode == 0, result.stderr
    runs = re.findall(r"wildcards: model=slab_coarse_wide_E5M_s8, scene=(\w+), seed=(\d+)",
                      result.stdout)
    assert sorted(set(runs)) == [("twins", "1")]
