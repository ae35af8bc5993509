"""The intruder's mass as a model choice (``shell.mass_factor``): what a 3D release places and
records, and what it leaves alone (2D, and every existing model's identity)."""

from __future__ import annotations

from dataclasses import replace

import pytest

from intruders.config import ConfigError, resolve_config
from intruders.config.checks import check_model
from intruders.kernel.lammps_input import rigid_body_infile
from intruders.models import Shell, model_identity
from intruders.scenes import expand_scenes
from intruders.simulate.placement import modelled_scene
from intruders.store.provenance import run_config_hash


@pytest.fixture()
def models(default_config):
    return resolve_config(default_config, check_engine=False).models


def test_half_mass_halves_the_3d_bodies_and_leaves_2d_alone(models):
    twins = expand_scenes("twins", {"kind": "row", "count": 2, "x0_m": 0.0})[0]
    slab = models["slab_coarse_wide"]
    half = replace(slab, name="half", shell=replace(slab.shell, mass_factor=0.5))
    placed = modelled_scene(half, twins)
    assert [i.mass_kg for i in placed.intruders] == pytest.approx([0.1275, 0.1275])
    assert modelled_scene(slab, twins) == twins
    flat = models["2d_stiff_deep"]
    assert modelled_scene(replace(flat, shell=half.shell), twins) == twins
    # the body LAMMPS reads carries the modelled mass (first body line: id, mass, ...)
    text = rigid_body_infile(half, [[0], [1]], [(0.0375, 0.3), (0.1125, 0.3)], [0.0375] * 2,
                             [i.mass_kg for i in placed.intruders], [0.052] * 2)
    assert float(text.splitlines()[2].split()[1]) == pytest.approx(0.1275)


def test_the_default_factor_keeps_every_identity_and_another_changes_it(models):
    scene = expand_scenes("single", {"kind": "single", "x0_m": 0.0})[0]
    slab = models["slab_coarse_wide"]
    assert "mass_factor" not in model_identity(slab)["shell"]
    half = replace(slab, shell=replace(slab.shell, mass_factor=0.5))
    assert run_config_hash(half, scene, 1) != run_config_hash(slab, scene, 1)


def test_a_factor_that_is_not_positive_is_refused_by_name(models):
    bad = replace(models["slab_coarse_wide"], shell=Shell(mass_factor=0.0))
    with pytest.raises(ConfigError, match="shell.mass_factor"):
        check_model(bad)
