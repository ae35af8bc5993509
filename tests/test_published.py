"""The published record agrees with the config that claims to have produced it: every model and
seed the slab study's section names is in its published dataset, each with a value for every
scene it runs, and the dataset was published from a clean revision."""

from __future__ import annotations

import numpy as np
import xarray as xr

from intruders.config import load_study
from intruders.studies.slab.analysis import QUANTITIES


def test_the_published_slab_study_is_the_configured_one(default_config, root):
    section = load_study(default_config, check_engine=False).section("slab_study")
    with xr.open_dataset(root / "studies/slab/slab.nc") as ds:
        published = ds.load()
    assert "dirty" not in published.attrs["publish_git_revision"]
    assert set(published.model.values) == {*section.models, section.reference_model}
    for model, seeds in section.models.items():
        scenes = section.model_scenes.get(model, section.scenes)
        for name, scene, _, _ in QUANTITIES:
            if scene not in scenes or not name.endswith("_dx"):
                continue
            values = published.value.sel(model=model, quantity=name).sel(seed=list(seeds))
            assert np.isfinite(values.values).all(), f"{model} {name}: a seed has no final"
