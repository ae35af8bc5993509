"""Lattice beds: placement without overlaps inside the container, the drawn sizes kept, a real
fall that records the bed's statistics."""

from __future__ import annotations

import json
from dataclasses import replace

import numpy as np
import pytest

from intruders.kernel.step_bounds import fall_model, step_bounds
from intruders.models import Bed, Contact, Container, Model
from intruders.simulate.bed import lattice_bed, plan_lattice
from intruders.simulate.bed_state import bed_history_dataset

SLAB_GRAINS = Bed(fill_height_m=0.31, radius_min_m=0.001, radius_max_m=0.00325,
                  density_kg_m3=14.0, method="lattice")


def lattice_model(**bed) -> Model:
    return Model(name="lattice", dimension=3, time_step_s=1e-6,
                 container=Container(width_m=0.1, height_m=0.9, thickness_m=0.053),
                 bed=replace(SLAB_GRAINS, **bed), contact=Contact(youngs_modulus_Pa=5e7))


def placed(model: Model, seed: int = 3) -> tuple[np.ndarray, np.ndarray]:
    rng = np.random.default_rng(seed)
    radii = model.bed.draw_radii(rng, model.target_grain_count())
    rows = plan_lattice(rng, radii, model.container.width_m, model.container.thickness_m,
                        model.lattice_columns(), model.bed.lattice_gap_m)
    return radii, rows


@pytest.mark.parametrize("gap_m", [0.0, 1e-4])
def test_lattice_has_no_overlaps_and_stays_in_the_container(gap_m):
    model = lattice_model(lattice_gap_m=gap_m)
    _, rows = placed(model)
    centres, r = rows[:, :3], rows[:, 3]
    assert len(rows) == model.target_grain_count() > 10_000
    # every pair, block by block: the smallest clearance between surfaces, less the gap
    worst, near = np.inf, 0
    for start in range(0, len(rows), 256):
        block = slice(start, start + 256)
        distance = np.linalg.norm(centres[block, None, :] - centres[None, :, :], axis=2)
        clearance = distance - r[block, None] - r[None, :]
        np.fill_diagonal(clearance[:, start:start + 256], np.inf)
        worst = min(worst, float(clearance.min()))
        near += int(np.sum(clearance < 2 * gap_m + 1e-3))
    assert near > len(rows)  # grains do sit close: the check is not of a sparse cloud
    assert worst >= gap_m - 1e-12
    c = model.container
    for axis, size in ((0, c.width_m), (1, c.thickness_m)):
        assert np.all(centres[:, axis] - r >= gap_m / 2 - 1e-12)
        assert np.all(centres[:, axis] + r <= size - gap_m / 2 + 1e-12)
    assert np.all(centres[:, 2] - r >= gap_m / 2 - 1e-12)
    assert np.max(centres[:, 2] + r) <= model.lattice_height_bound_m() <= c.height_m


def test_lattice_keeps_the_drawn_radii_in_their_order_and_mixes_sizes_with_height():
    model = lattice_model()
    radii, rows = placed(model)
    assert np.array_equal(rows[:, 3], radii)  # every drawn grain, in its drawn order
    # no sorting by height: the lower and the upper half hold the same sizes
    order = np.argsort(rows[:, 2])
    low, high = radii[order[: len(order) // 2]], radii[order[len(order) // 2:]]
    assert abs(low.mean() - high.mean()) < 0.03 * radii.mean()
    assert abs(radii.mean() - model.bed.radius_moment(1)) < 0.01 * radii.mean()


def test_fall_step_keeps_the_models_steps_per_contact_at_the_soft_modulus():
    model = lattice_model(fall_youngs_modulus_Pa=5e6)
    soft = fall_model(model)
    assert soft.contact.youngs_modulus_Pa == 5e6
    assert soft.time_step_s > model.time_step_s  # softer contacts last longer
    own = step_bounds(model).steps_per_contact
    assert soft.time_step_s == pytest.approx(
        step_bounds(soft, impact_speed=np.sqrt(2 * 9.81 * 0.9)).limiting_time_s / own)


def test_small_lattice_bed_falls_to_rest_and_records_its_statistics(tmp_path):
    model = Model(name="tiny", dimension=3, time_step_s=2e-6,
                  container=Container(width_m=0.04, height_m=0.3, thickness_m=0.03),
                  bed=Bed(fill_height_m=0.04, radius_min_m=0.002, radius_max_m=0.0065,
                          method="lattice", fall_youngs_modulus_Pa=5e6, fall_max_s=1.0),
                  contact=Contact(youngs_modulus_Pa=5e7))
    state = lattice_bed(model, 1, tmp_path / "bed.data", tmp_path / "bed.json")
    saved = json.loads((tmp_path / "bed.json").read_text())
    assert state.status == "ok" and saved["status"] == "ok"
    assert saved["grain_count"] == model.target_grain_count()
    assert saved["method"] == "lattice"
    assert saved["surface_height_m"] < 0.6 * saved["lattice_top_m"]  # it fell
    assert 0.3 < saved["packing_fraction"] < 0.75
    assert saved["surface_height_min_m"] <= saved["surface_height_m"] <= \
        saved["surface_height_max_m"]
    assert saved["surface_height_std_m"] >= 0
    assert 0.002 <= saved["radius_min_m"] <= saved["radius_p50_m"] <= saved["radius_max_m"]
    assert saved["radius_max_m"] <= 0.0065
    assert saved["fall_time_step_s"] > model.time_step_s
    chunk = tmp_path / "seed1" / "relax_chunks"
    chunk.mkdir(parents=True)
    (chunk / "chunk_001.json").write_text(json.dumps({"chunk": 1, "rms_speed_m_s": 1e-3}))
    ds = bed_history_dataset([str(chunk / "chunk_001.json")], [str(tmp_path / "bed.json")])
    assert float(ds["surface_height_std_m"][0]) == pytest.approx(saved["surface_height_std_m"])
    assert float(ds["radius_p90_m"][0]) == pytest.approx(saved["radius_p90_m"])
