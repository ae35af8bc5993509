"""The published record agrees with the config that claims to have produced it: every run the
slab study's section names is in its published dataset (made, whether or not it ended final),
and the dataset was published from a clean revision."""

from __future__ import annotations

import numpy as np
import xarray as xr

from intruders.config import load_study


def test_the_published_slab_study_is_the_configured_one(default_config, root):
    section = load_study(default_config, check_engine=False).section("slab_study")
    with xr.open_dataset(root / "studies/slab/slab.nc") as ds:
        published = ds.load()
    assert "dirty" not in published.attrs["publish_git_revision"]
    assert set(published.model.values) == {*section.models, section.reference_model}
    for model, runs in section.runs().items():
        for scene, seed in runs:
            made = published.run_final.sel(model=model, scene=scene, seed=seed)
            assert np.isfinite(float(made)), f"{model} {scene} seed {seed} is not published"
