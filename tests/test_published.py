"""The published record agrees with the config that claims to have produced it: every run the
slab study's section (or the default study) names is in its published dataset (made, whether or
not it ended final), and the dataset was published from a clean revision."""

from __future__ import annotations

from dataclasses import asdict

import numpy as np
import pytest
import xarray as xr

from intruders.config import config_hash, resolve_config
from intruders.models import model_identity
from intruders.paper import REPETITIONS


def test_the_published_slab_study_is_the_configured_one(default_config, root):
    section = resolve_config(default_config, check_engine=False).section("slab_study")
    with xr.open_dataset(root / "studies/slab/slab.nc") as ds:
        published = ds.load()
    assert "dirty" not in published.attrs["publish_git_revision"]
    assert set(published.model.values) == {*section.models, section.reference_model}
    for model, runs in section.runs().items():
        for scene, seed in runs:
            made = published.run_final.sel(model=model, scene=scene, seed=seed)
            assert np.isfinite(float(made)), f"{model} {scene} seed {seed} is not published"


def test_the_published_default_study_is_the_configured_one(default_config, root):
    """`studies/default/` is the default study of config.yaml: each model `study.models` (or a
    scene) names has its dataset there, holding every (scene, seed) the study releases with it,
    made by that model's current configuration and published from a clean revision."""
    study = resolve_config(default_config, check_engine=False)
    published = sorted(p.name for p in (root / "studies/default").iterdir() if p.is_dir())
    assert published == sorted(study.models_in_use)
    for model in study.models_in_use:
        with xr.open_dataset(root / "studies/default" / model / "dataset.nc") as ds:
            assert "dirty" not in ds.attrs["publish_git_revision"]
            assert ds.attrs["model"] == model
            identity = model_identity(study.models[model])
            for scene, seed in study.default_runs(model):
                run = ds.sel(scene=scene, seed=seed)
                assert str(run.run_status.values) not in ("", "nan"), f"{model} {scene} {seed}"
                expected = config_hash(identity, asdict(study.scenes[scene]), seed)
                assert str(run.run_config_hash.values) == expected, (
                    f"{model} {scene} seed {seed} was made by another configuration")


def test_each_published_stability_map_is_the_configured_sweep(default_config, root):
    """Every swept model's published map (`studies/stability/` for the first,
    `studies/stability/<base>/` for each of `stability.also`) holds exactly its configured
    (E, steps per contact) points and seeds, each run made, from a clean revision."""
    section = resolve_config(default_config, check_engine=False).section("stability")
    for i, base in enumerate(section.base_models):
        folder = root / "studies/stability" / ("" if i == 0 else base)
        with xr.open_dataset(folder / "stability.nc") as ds:
            published = ds.load()
        assert published.attrs["base_model"] == base
        assert "dirty" not in published.attrs.get("publish_git_revision", "dirty")
        points = section.points_of(base).values()
        assert {(float(e), float(k)) for e, k in points} == {
            (float(e), float(k)) for e in published.youngs_modulus.values
            for k in published.steps_per_contact.values}
        assert sorted(published.seed.values.tolist()) == sorted(section.seeds)
        assert not (published.status == "").any(), f"{base}: a point's run is missing"


def test_no_committed_dataset_carries_a_dirty_revision(root):
    """Every netCDF under studies/ and inputs/ (published studies, committed inputs, the archive):
    no revision it records, its own or any of its runs', is one of a modified tree."""
    paths = sorted([*(root / "studies").rglob("*.nc"), *(root / "inputs").rglob("*.nc")])
    assert paths
    for path in paths:
        with xr.open_dataset(path) as ds:
            recorded = [str(v) for k, v in ds.attrs.items() if "revision" in k]
            if "run_git_revision" in ds:
                recorded += [str(v) for v in ds.run_git_revision.values.ravel()]
        assert not [r for r in recorded if "dirty" in r], path


def test_the_published_ladder_holds_its_rungs_and_nothing_else(default_config, root):
    """studies/ladder is the configured ladder's publication: one comparison figure per rung,
    the table, the reference's dataset, and no figure of a rung no longer on the ladder."""
    ladder = default_config["ladder"]
    expected = {f"speed_accuracy.{ext}" for ext in ("nc", "md", "png", "pdf")}
    expected |= {f"{ladder['reference']}_dataset.nc"}
    expected |= {f"compare_{m}.{ext}" for m in ladder["models"] for ext in ("png", "pdf")}
    assert {p.name for p in (root / "studies/ladder").iterdir()} == expected


def _published_calibration(config: dict, root) -> tuple[object, xr.Dataset]:
    """(the config's calibration section, its published table), checked to be the configured
    one: its candidates, its pairings, every candidate's seeds, from a clean revision."""
    section = resolve_config(config, check_engine=False).section("calibration")
    with xr.open_dataset(root / "studies" / section.folder / "calibration.nc") as ds:
        published = ds.load()
    assert "dirty" not in published.attrs["publish_git_revision"]
    assert list(published.candidate.values) == list(section.candidates)
    assert published.attrs["chosen"] == section.chosen
    for candidate, base in section.paired_with.items():
        assert published.attrs[f"{candidate}_paired_with"] == base
    for candidate in section.candidates:
        ran = published.ran.sel(candidate=candidate)
        assert [int(s) for s in published.seed.values[ran.values]] == list(
            section.seeds_of(candidate)), candidate
    return section, published


@pytest.mark.parametrize("name", ["overshoot_screen", "overshoot_screen2", "half_mass_reference",
                                  "paper_constants"])
def test_a_published_calibration_screen_is_the_configured_one(root, name):
    """`studies/calibration/<label>/` is what `configs/<name>.yaml` asks."""
    from intruders.config import read_study_config

    _published_calibration(read_study_config(root / f"configs/{name}.yaml", root), root)


def test_the_published_calibration_is_the_configured_one_with_the_papers_repetitions(
        default_config, root):
    """`studies/calibration/` is what config.yaml asks, and the chosen reference has every
    target measured at as many seeds as the paper repeated each configuration."""
    section, published = _published_calibration(default_config, root)
    measured = np.isfinite(published.value.sel(candidate=section.chosen)).sum("seed")
    assert int(measured.min()) >= REPETITIONS, measured.to_series().to_dict()


def test_one_published_value_per_model_scene_and_seed(root):
    """Where the calibration and the slab study publish the same quantity of the same model and
    seed, they publish one value: both read the same run (a committed dataset's where it holds
    it, else the kept file), never two makings of one seed."""
    with xr.open_dataset(root / "studies/calibration/calibration.nc") as calibration, \
            xr.open_dataset(root / "studies/slab/slab.nc") as slab:
        calibration, slab = calibration.load(), slab.load()
    models = sorted(set(calibration.candidate.values) & set(slab.model.values))
    quantities = sorted(set(calibration.target.values) & set(slab.quantity.values))
    seeds = sorted(set(calibration.seed.values) & set(slab.seed.values))
    assert models and len(quantities) >= 5 and seeds
    for model in models:
        ours = calibration.value.sel(candidate=model, target=quantities, seed=seeds)
        theirs = slab.value.sel(model=model, quantity=quantities, seed=seeds)
        both = np.isfinite(ours.values) & np.isfinite(theirs.values)
        # the same run to the last bits (the two compute the twins' ratio in different orders:
        # 1e-15 apart; two makings of one seed differ from the fifth digit)
        np.testing.assert_allclose(ours.values[both], theirs.values[both], rtol=1e-12,
                                   atol=0, err_msg=model)
