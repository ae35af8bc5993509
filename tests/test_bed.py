"""Bed preparation with the real engine: a pour that runs out of room says so."""

from __future__ import annotations

import pytest

from intruders.models import Bed, Contact, Container, Model
from intruders.simulate.bed import pour_bed


def test_a_bed_that_overflows_the_container_stops_with_a_clear_error(tmp_path):
    # three times more grains than the 5 cm tall container holds
    model = Model(name="short", dimension=2, time_step_s=4e-6,
                  container=Container(width_m=0.06, height_m=0.05, thickness_m=0.053),
                  bed=Bed(fill_height_m=0.15, radius_min_m=0.003, radius_max_m=0.005,
                          batch_settle_s=0.02, batch_band_height_m=0.02),
                  contact=Contact(youngs_modulus_Pa=5e7))
    with pytest.raises(RuntimeError, match=r"bed of model short, seed 1: the poured grains reach"):
        pour_bed(model, 1, tmp_path / "bed.data", tmp_path / "bed.json")
    assert not (tmp_path / "bed.data").exists()  # nothing half-written
