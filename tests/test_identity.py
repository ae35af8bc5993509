"""A model's identity (what names its runs and beds) is the baseline keys and any other key set off
its default: every committed run and bed is still the current one, and a new knob moves none."""

from __future__ import annotations

import glob
import json
from dataclasses import asdict, field, make_dataclass, replace
from pathlib import Path

import pytest

from intruders.config import read_study_config, resolve_config
from intruders.files import netcdf_attrs
from intruders.hashing import config_hash
from intruders.model_sections import Contact
from intruders.models import _SECTIONS, BASELINE_IDENTITY_KEYS, Model, model_identity
from intruders.store.provenance import bed_hash, run_config_hash


@pytest.fixture(scope="module")
def catalogue(root):
    return resolve_config(read_study_config(root / "config.yaml"), check_engine=False)


def test_every_committed_run_and_bed_carries_its_models_current_identity(root, catalogue):
    runs = sorted(glob.glob(str(root / "inputs/runs/*/*/seed*.nc")))
    beds = sorted(glob.glob(str(root / "inputs/beds/*/seed*/bed_state.json")))
    assert len(runs) > 100 and beds
    for path in runs:
        model, scene, seed = Path(path).parts[-3], Path(path).parts[-2], Path(path).stem
        expected = run_config_hash(catalogue.models[model], catalogue.scenes[scene],
                                   int(seed.removeprefix("seed")))
        assert netcdf_attrs(path)["config_hash"] == expected, path
    for path in beds:
        state = json.loads(Path(path).read_text())
        assert state["bed_hash"] == bed_hash(catalogue.models[Path(path).parts[-3]]), path


def test_a_new_knob_at_its_default_moves_no_identity_and_set_off_it_moves_its_models(catalogue):
    """The knob is added as a real field of the contact section (a subclass with one more key):
    no hand list names it, yet no identity of the catalogue changes until a model sets it."""
    widened = make_dataclass("Contact", [("grain_cohesion_Pa", float, field(default=0.0))],
                             bases=(Contact,), frozen=True)
    sections = {**_SECTIONS, "contact": widened}

    def with_knob(model: Model, value: float) -> Model:
        return replace(model, contact=widened(**asdict(model.contact), grain_cohesion_Pa=value))

    import intruders.models as models_module

    before = {name: config_hash(model_identity(m)) for name, m in catalogue.models.items()}
    beds = {name: bed_hash(m) for name, m in catalogue.models.items()}
    saved = models_module._SECTIONS
    models_module._SECTIONS = sections
    try:
        at_default = {name: config_hash(model_identity(with_knob(m, 0.0)))
                      for name, m in catalogue.models.items()}
        assert at_default == before
        assert {name: bed_hash(with_knob(m, 0.0)) for name, m in catalogue.models.items()} == beds
        name, model = next(iter(catalogue.models.items()))
        assert config_hash(model_identity(with_knob(model, 10.0))) != before[name]
    finally:
        models_module._SECTIONS = saved


def test_the_baseline_names_only_keys_that_exist():
    """A misspelt baseline key would silently leave a real key out at its default."""
    known = {spec for spec in Model.__dataclass_fields__ if spec not in _SECTIONS}
    known |= {f"{section}.{key}" for section, cls in _SECTIONS.items()
              for key in cls.__dataclass_fields__}
    assert BASELINE_IDENTITY_KEYS <= known
