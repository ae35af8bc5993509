"""Committed datasets (``committed_datasets``, intruders.store.committed) that stand in for a
study's runs one by one: combined with new run files they give what aggregating every file gives,
only runs of the current model stand in, and the slab study's DAG releases exactly the rest."""

from __future__ import annotations

import dataclasses
import shutil
import subprocess
from pathlib import Path
from types import SimpleNamespace

import numpy as np
import pytest
import xarray as xr
from test_dag import job_stats

from intruders.analysis.aggregate import aggregate_runs, combine_aggregates
from intruders.config import ConfigError, resolve_config
from intruders.schedule.plan import plan
from intruders.store.committed import held_runs
from intruders.studies.slab.products import write_slab_products

WIDE = "slab_coarse_wide"


def _kept_wide_runs(root: Path) -> list[Path]:
    runs = sorted((root / "inputs/runs" / WIDE).glob("*/seed*.nc"))
    assert len(runs) >= 4, "the repository keeps runs of the whole cell"
    return runs


def _key(path: Path) -> tuple[str, int]:
    return path.parent.name, int(path.stem[4:])


def test_a_dataset_and_run_files_combine_into_the_aggregate_of_every_file(root):
    runs = _kept_wide_runs(root)
    every = aggregate_runs(runs, WIDE)
    first = [p for p in runs if _key(p)[1] == 1]
    rest = [p for p in runs if _key(p)[1] != 1]
    # a dataset holding every run gives only the runs listed beside it; the files give the rest
    combined = combine_aggregates([(every, [_key(p) for p in first]),
                                   (aggregate_runs(rest, WIDE), [_key(p) for p in rest])])
    xr.testing.assert_identical(combined, every)
    # a shorter part (fewer samples) is padded as a shorter run is: positions held, the rest NaN
    short = aggregate_runs(first, WIDE)
    assert short.sizes["time"] < every.sizes["time"]
    combined = combine_aggregates([(short, [_key(p) for p in first]),
                                   (aggregate_runs(rest, WIDE), [_key(p) for p in rest])])
    xr.testing.assert_identical(combined, every)


def test_a_run_is_given_by_one_dataset_only(root):
    runs = _kept_wide_runs(root)
    every = aggregate_runs(runs, WIDE)
    with pytest.raises(ValueError, match="more than one dataset"):
        combine_aggregates([(every, [_key(runs[0])]), (every, [_key(runs[0])])])


def test_only_runs_of_the_current_model_stand_in(default_config):
    study = resolve_config(default_config, check_engine=False)
    path = study.committed_datasets["slab_coarse"]
    asked = study.study_runs("slab_study")["slab_coarse"]
    held = held_runs(path, study.models["slab_coarse"], study.scenes, asked)
    assert held and set(held) < set(asked)
    assert all(scene != "single_x0_11.25cm" for scene, _ in held)  # not a ladder scene
    other = study.models["slab_coarse"]
    other = dataclasses.replace(other, contact=dataclasses.replace(other.contact, friction=0.6))
    assert held_runs(path, other, study.scenes, asked) == []


def test_a_committed_dataset_of_no_model_stops_with_its_key(default_config):
    default_config["committed_datasets"]["nope"] = "inputs/ladder/slab_coarse_dataset.nc"
    with pytest.raises(ConfigError, match="committed_datasets.nope"):
        resolve_config(default_config, check_engine=False)


def test_the_slab_study_releases_what_no_committed_dataset_or_kept_run_holds(
        root, default_config, snakemake_cmd, clean_env, tmp_path):
    result = subprocess.run(snakemake_cmd + ["-n", "--cores", "2", "--config",
                                             f"results_dir={tmp_path}", "--", "slab"],
                            cwd=root, capture_output=True, text=True, env=clean_env, timeout=300)
    assert result.returncode == 0, result.stderr
    counts = job_stats(result.stdout)
    expected = plan(default_config, ["slab_study"], tmp_path, root / "inputs/runs")
    assert counts.get("release", 0) == len(expected.needed("slab_study"))
    assert counts.get("restore_run", 0) == sum(
        run in expected.committed for run in expected.wanted["slab_study"]
        if run not in expected.stand_in.get("slab_study", set()))
    assert "single_x0_11.25cm" in result.stdout
    assert "slab_coarse/runs/twins/seed1.nc" not in result.stdout  # the committed one stands in


def test_the_slab_study_from_a_committed_dataset_and_kept_runs_is_the_published_one(
        root, default_config, tmp_path):
    """The whole cell's seeds 1 and 3: the ladder scenes from its committed dataset, Single(11.25
    cm) from the committed runs; every per-seed value is the published study's (the same runs)."""
    default_config["slab_study"]["models"] = {WIDE: {"seeds": [1, 3]}}
    study = resolve_config(default_config, check_engine=False)
    section = study.section("slab_study")
    asked = section.runs()[WIDE]
    committed = str(root / study.committed_datasets[WIDE])
    held = held_runs(committed, study.models[WIDE], study.scenes, asked)
    files = []
    for scene, seed in (run for run in asked if run not in held):
        target = tmp_path / WIDE / "runs" / scene / f"seed{seed}.nc"
        target.parent.mkdir(parents=True, exist_ok=True)
        shutil.copy(root / "inputs/runs" / WIDE / scene / f"seed{seed}.nc", target)
        files.append(str(target))
    assert held and files
    out = SimpleNamespace(data=tmp_path / "slab.nc", png=tmp_path / "slab.png",
                          pdf=tmp_path / "slab.pdf", summary=tmp_path / "slab.md",
                          claims=tmp_path / "claims.md")
    ds = write_slab_products(study, files, root / section.reference_dataset, out,
                             {WIDE: (committed, [list(run) for run in held])})
    with xr.open_dataset(root / "studies/slab/slab.nc") as published:
        expected = published.value.sel(model=WIDE, seed=[1, 3], quantity=ds.quantity).load()
    np.testing.assert_array_equal(ds.value.sel(model=WIDE, seed=[1, 3]).values, expected.values)
    assert f"{WIDE} ({committed}: {len(held)} runs)" in out.summary.read_text()


def test_a_run_read_back_from_a_dataset_is_its_file(root):
    """What the calibration reads of a run a dataset holds: samples to its end (the dataset pads
    a shorter run to the longest), its intruders, the run's attributes; the final values and
    the settle time of the file itself."""
    from intruders.analysis.aggregate import run_of
    from intruders.simulate.trajectory import final_values, is_final
    from intruders.studies.calibration.analysis import settle_time_s

    files = _kept_wide_runs(root)
    dataset = aggregate_runs(files, WIDE)
    assert len({xr.open_dataset(p).sizes["time"] for p in files}) > 1, "runs of several lengths"
    for path in files:
        with xr.open_dataset(path) as file:
            file = file.load()
        run = run_of(dataset, *_key(path))
        assert run.sizes == file.sizes and list(run.intruder.values) == list(file.intruder.values)
        np.testing.assert_array_equal(run.time.values, file.time.values)
        np.testing.assert_array_equal(run.x_m.values, file.x_m.values)
        for key in ("status", "stop_reason", "config_hash", "at_rest", "cpu_s", "seed", "scene"):
            assert run.attrs[key] == file.attrs[key], key
        assert is_final(run) == is_final(file)
        for k in range(file.sizes["intruder"]):
            assert final_values(run, k) == final_values(file, k)
        if _key(path)[0] == "twins":
            assert settle_time_s(run) == settle_time_s(file)


def test_the_calibration_from_a_committed_dataset_is_the_one_from_its_files(root, default_config,
                                                                            tmp_path):
    """The whole cell's seed 3, once from its kept run files alone and once with the ladder
    scenes read back from its committed dataset (whose runs the kept files made again, bit for
    bit): every value the same."""
    from intruders.studies.calibration.products import write_calibration_products

    default_config["calibration"].update(candidates=[{"model": WIDE}], seeds=[3], chosen=WIDE)
    study = resolve_config(default_config, check_engine=False)
    asked = study.section("calibration").runs()[WIDE]
    committed = str(root / study.committed_datasets[WIDE])
    held = held_runs(committed, study.models[WIDE], study.scenes, asked)
    kept = {}
    for path in _kept_wide_runs(root):
        target = tmp_path / WIDE / "runs" / path.parent.name / path.name
        target.parent.mkdir(parents=True, exist_ok=True)
        shutil.copy(path, target)
        kept[_key(path)] = str(target)
    assert held and all(run in kept for run in asked), "seed 3 keeps every run"

    def table(name: str, paths: list[str], stand_ins: dict | None) -> xr.Dataset:
        out = SimpleNamespace(**{k: tmp_path / f"{name}.{k}" for k in ("data", "png", "pdf")},
                              summary=tmp_path / f"{name}.md")
        return write_calibration_products(study, paths, out, stand_ins)

    every = table("files", [kept[run] for run in asked], None)
    mixed = table("mixed", [kept[run] for run in asked if run not in held],
                  {WIDE: (committed, [list(run) for run in held])})
    assert np.isfinite(every.value).sum() > 10
    xr.testing.assert_identical(mixed.value, every.value)
    assert mixed.attrs[f"{WIDE}_committed"] == f"{committed}: {len(held)} runs"


def test_how_a_study_takes_committed_datasets_is_its_sections_word():
    from intruders.store.committed import STANDS_IN
    from intruders.studies import SECTIONS

    assert STANDS_IN == {"ladder": "whole", "calibration": "runs", "slab_study": "runs"}
    assert {kind.committed_stand_in for kind in SECTIONS} <= {"whole", "runs", None}
