"""A relaxation's rest criterion may leave out its fastest few grains (the flyers a 3D bed's jolt
throws up, which carry most of its kinetic energy while the packing is at rest): the rms it reads,
the key's bounds, and that the key at its default leaves every model's identity alone."""

from __future__ import annotations

import dataclasses

import numpy as np
import pytest

from intruders.config import resolve_config
from intruders.config.checks import ConfigError
from intruders.files import read_json
from intruders.kernel.lammps_input import GRAIN_TYPE
from intruders.kernel.simulation import Particles
from intruders.models import MAX_REST_LEAVE_OUT_FRACTION, Bed, Contact, Container, Model, Relax
from intruders.simulate.bed import lattice_bed, relax_bed
from intruders.simulate.bed_state import LEAVE_OUT_FRACTIONS, rms_speed_m_s, rms_speeds_leaving_out
from intruders.store.provenance import bed_hash

SLOW_M_S = 1.0e-6
FLYER_M_S = 1.0


def bed(grains: int, flyers: int) -> Particles:
    """``grains`` grains of unit mass, the first ``flyers`` of them flying up at 1 m/s."""
    velocities = np.zeros((grains, 3))
    velocities[:, 0] = SLOW_M_S
    velocities[:flyers, 2] = FLYER_M_S
    return Particles(ids=np.arange(1, grains + 1), types=np.full(grains, GRAIN_TYPE),
                     positions=np.zeros((grains, 3)), velocities=velocities,
                     omegas=np.zeros((grains, 3)), radii=np.full(grains, 1e-3),
                     masses=np.ones(grains))


def test_leaving_out_the_flyers_reads_the_packing():
    particles = bed(10_000, flyers=5)
    everything = rms_speed_m_s(particles)
    assert everything == pytest.approx(np.sqrt(5 / 10_000), rel=1e-3)  # the flyers' rms
    assert everything > 2.0e-3  # the default criterion would wait for them
    # 1e-3 of 10 000 grains is 10: the 5 flyers and 5 of the packing are left out
    assert rms_speed_m_s(particles, 1.0e-3) == pytest.approx(SLOW_M_S)
    # 1e-4 leaves out one: four flyers still count
    assert rms_speed_m_s(particles, 1.0e-4) == pytest.approx(np.sqrt(4 / 9_999), rel=1e-3)
    assert list(rms_speeds_leaving_out(particles)) == [f"{f:.0e}" for f in LEAVE_OUT_FRACTIONS]


def test_zero_leaves_nothing_out_and_a_fraction_rounds_up():
    particles = bed(100, flyers=1)
    assert rms_speed_m_s(particles, 0.0) == rms_speed_m_s(particles)
    assert rms_speed_m_s(particles, 1.0e-4) == pytest.approx(SLOW_M_S)  # ceil(0.01) = 1 grain


def test_the_key_at_its_default_keeps_the_bed_hash_and_a_value_makes_a_new_bed(default_config):
    model = resolve_config(default_config, check_engine=False).models["slab"]
    assert model.relax.rest_leave_out_fastest_fraction == 0.0
    # the kept full-slab bed (inputs/beds/slab/seed2) was made before the key existed
    assert bed_hash(model) == "ccc408d76c2340d3"
    other = dataclasses.replace(model, relax=dataclasses.replace(
        model.relax, rest_leave_out_fastest_fraction=1.0e-3))
    assert bed_hash(other) != bed_hash(model)


@pytest.mark.parametrize("value", [-1.0e-3, 0.02, 1.0, "some", True])
def test_a_bad_fraction_is_named(default_config, value):
    default_config["models"]["slab"].setdefault("relax", {})[
        "rest_leave_out_fastest_fraction"] = value
    with pytest.raises(ConfigError) as info:
        resolve_config(default_config, check_engine=False)
    assert info.value.key == "models.slab.relax.rest_leave_out_fastest_fraction"
    assert info.value.value == value


def test_a_relaxation_reads_its_criterion_and_records_what_it_left_out(tmp_path):
    """Real LAMMPS: a small lattice bed relaxed with the criterion leaving out 1 % (one grain)."""
    model = Model(name="tiny", dimension=3, time_step_s=2e-6,
                  container=Container(width_m=0.04, height_m=0.3, thickness_m=0.03),
                  bed=Bed(fill_height_m=0.04, radius_min_m=0.002, radius_max_m=0.0065,
                          method="lattice", fall_youngs_modulus_Pa=5e6, fall_max_s=1.0),
                  contact=Contact(youngs_modulus_Pa=5e7),
                  relax=Relax(chunk_s=0.01, max_chunks=3,
                              rest_leave_out_fastest_fraction=MAX_REST_LEAVE_OUT_FRACTION))
    lattice_bed(model, 1, tmp_path / "poured.data", tmp_path / "poured.json")
    state = relax_bed(model, 1, tmp_path / "poured.data", tmp_path / "relaxed.data",
                      tmp_path / "bed.json", tmp_path / "chunks", restarts=False)
    records = [read_json(p) for p in sorted((tmp_path / "chunks").glob("chunk_*.json"))]
    assert len(records) == state.chunks >= 1
    for record in records:
        assert record["rest_speed_m_s"] <= record["rms_speed_m_s"]
        assert set(record["rms_speed_without_fastest_m_s"]) == {
            f"{f:.0e}" for f in LEAVE_OUT_FRACTIONS}
        assert 0.3 < record["packing_fraction"] < 0.75 and record["airborne_grains"] >= 0
    last = records[-1]
    assert state.rest_speed_m_s == last["rest_speed_m_s"]
    # the 1e-2 diagnostic is this model's own criterion
    assert last["rms_speed_without_fastest_m_s"]["1e-02"] == last["rest_speed_m_s"]
    assert state.at_rest == (last["rest_speed_m_s"] < model.relax.rest_rms_speed_m_s)
    saved = read_json(tmp_path / "bed.json")
    assert saved["rest_speed_m_s"] == state.rest_speed_m_s
    # the last chunk's bed is the relaxed bed, up to the zeroed velocities
    assert last["surface_height_m"] == pytest.approx(saved["surface_height_m"], abs=1e-4)
    assert last["packing_fraction"] == pytest.approx(saved["packing_fraction"], abs=1e-3)
