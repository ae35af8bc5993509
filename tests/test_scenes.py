"""Scene geometry: touching distances, no overlaps, expansion of x0 sweeps, grain removal."""

from __future__ import annotations

import math

import numpy as np
import pytest

from intruders.scenes import PAPER_INTRUDER, Scene, expand_scenes, overlapping_pairs
from intruders.simulate.bed import plan_batch
from intruders.simulate.bed_state import surface_profile
from intruders.simulate.placement import overlapping_grains

R = PAPER_INTRUDER["radius_m"]


def touching_pairs(scene: Scene) -> list[tuple[str, str]]:
    """Pairs whose surfaces touch (centres two radii apart, to 0.1 um)."""
    members = scene.intruders
    return [(a.label, b.label) for k, a in enumerate(members) for b in members[k + 1:]
            if abs(math.dist((a.center_x_m, a.height_m), (b.center_x_m, b.height_m))
                   - a.radius_m - b.radius_m) <= 1e-7]


def centre_of_mass_x0_m(scene: Scene) -> float:
    """The common centre of mass as a wall-to-centre distance (m)."""
    total = sum(i.mass_kg for i in scene.intruders)
    return sum(i.mass_kg * i.center_x_m for i in scene.intruders) / total


def test_single_sweep_expands_to_one_scene_per_x0_with_readable_names():
    scenes = expand_scenes("single", {"kind": "single", "x0_m": [0.0, 0.04, 0.1125]})
    assert [s.name for s in scenes] == ["single_x0_0cm", "single_x0_4cm", "single_x0_11.25cm"]
    assert scenes[1].intruders[0].center_x_m == pytest.approx(0.04 + R)


def test_twins_touch_each_other_and_the_wall():
    spec = {"kind": "row", "count": 2, "labels": ["NearTwin", "FarTwin"]}
    (twins,) = expand_scenes("twins", spec)
    near, far = twins.intruders
    assert near.x0_m == 0.0  # touches the wall
    assert far.x0_m == pytest.approx(0.075)  # the paper's FarTwin x0 = 7.5 cm
    assert touching_pairs(twins) == [("NearTwin", "FarTwin")]
    assert overlapping_pairs(twins) == []
    assert centre_of_mass_x0_m(twins) == pytest.approx(0.075)


def test_vertical_quartet_is_a_touching_column_at_the_paper_heights():
    (column,) = expand_scenes("qv", {"kind": "column", "count": 4})
    heights = [i.height_m for i in column.intruders]
    assert heights == pytest.approx([0.0, 0.075, 0.15, 0.225])
    assert len(touching_pairs(column)) == 3
    assert all(i.x0_m == 0.0 for i in column.intruders)


def test_custom_overlap_is_detected_with_its_depth():
    (scene,) = expand_scenes("bad", {"kind": "custom", "intruders": [
        {"label": "A", "x0_m": 0.0}, {"label": "B", "x0_m": 0.05}]})
    ((a, b, depth),) = overlapping_pairs(scene)
    assert (a, b) == ("A", "B")
    assert depth == pytest.approx(2 * R - 0.05)


def test_density_factor_scales_mass_only():
    (heavy,) = expand_scenes("drop", {"kind": "single", "x0_m": 0.0, "density_factor": 4.0,
                                      "height_m": 0.1125})
    assert heavy.intruders[0].mass_kg == pytest.approx(4 * PAPER_INTRUDER["mass_kg"])
    assert heavy.intruders[0].radius_m == R
    assert heavy.intruders[0].center_z_m(0.3) == pytest.approx(0.3 + 0.1125 + R)


def test_overlapping_grains_selects_exactly_the_grains_an_intruder_cuts():
    positions = np.array([[0.10, 0.10], [0.10 + R + 0.0009, 0.10], [0.10 + R + 0.0011, 0.10]])
    radii = np.array([0.001, 0.001, 0.001])
    doomed = overlapping_grains(positions, radii, [(0.10, 0.10)], [R])
    assert doomed.tolist() == [0, 1]


def test_plan_batch_places_non_overlapping_grains_inside_the_band():
    rng = np.random.default_rng(3)
    radii = rng.uniform(0.001, 0.00325, 2000)
    rows, left = plan_batch(rng, radii, (0.0, 0.2), (0.1, 0.15))
    x, z, r = rows.T
    assert len(rows) > 100 and len(rows) + len(left) == 2000
    # placed in drawn order: the bed keeps the drawn size distribution
    assert np.array_equal(np.concatenate([r, left]), radii)
    assert np.all(r >= 0.001) and np.all(r <= 0.00325)
    assert np.all(x - r >= 0) and np.all(x + r <= 0.2)
    assert np.all(z - r >= 0.1) and np.all(z + r <= 0.15)
    d = np.hypot(x[:, None] - x[None, :], z[:, None] - z[None, :])
    gap = d - r[:, None] - r[None, :]
    np.fill_diagonal(gap, 1.0)
    assert gap.min() >= 0


def test_plan_batch_3d_stays_between_the_plates():
    rng = np.random.default_rng(4)
    rows, _ = plan_batch(rng, rng.uniform(0.001, 0.002, 100), (0.0, 0.1), (0.0, 0.05),
                         y_range=(0.0, 0.02))
    x, y, z, r = rows.T
    assert np.all(y - r >= 0) and np.all(y + r <= 0.02)
    d = np.sqrt(sum((c[:, None] - c[None, :]) ** 2 for c in (x, y, z)))
    gap = d - r[:, None] - r[None, :]
    np.fill_diagonal(gap, 1.0)
    assert gap.min() >= 0


def test_surface_profile_takes_the_highest_grain_top_per_bin():
    x = np.array([0.005, 0.006, 0.015])
    tops = np.array([0.10, 0.12, 0.08])
    centres, heights = surface_profile(x, tops, 0.03, bin_m=0.01)
    assert centres.tolist() == pytest.approx([0.005, 0.015, 0.025])
    assert heights[0] == 0.12 and heights[1] == 0.08 and math.isnan(heights[2])


def test_cut_cell_keeps_the_region_beyond_the_farthest_intruder_only():
    from dataclasses import replace

    from intruders.models import Model, Release
    from intruders.simulate.placement import grains_beyond, scene_cell_width_m

    model = replace(Model(name="m"), release=Release(cut_beyond_m=0.175))
    single = expand_scenes("s", {"kind": "single", "x0_m": 0.0})[0]
    quartet = expand_scenes("q", {"kind": "row", "count": 4, "x0_m": 0.0})[0]
    assert scene_cell_width_m(model, single) == pytest.approx(0.075 + 0.175)
    # a scene reaching past the container keeps the container's width
    assert scene_cell_width_m(model, quartet) == pytest.approx(model.container.width_m)
    assert scene_cell_width_m(Model(name="full"), single) == model.container.width_m
    x = np.array([0.10, 0.248, 0.2475, 0.30])
    radii = np.full(4, 0.0025)
    assert list(grains_beyond(x, radii, 0.25)) == [1, 3]
