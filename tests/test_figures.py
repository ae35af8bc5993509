"""The figures a reader trusts: drawn from the committed studies and small synthetic data, and
checked on what a reader would notice (markers from intruders.paper, labels apart, the reference
where it is, held values not drawn as measured, grains coloured by size)."""

from __future__ import annotations

import itertools

import numpy as np
import pytest
import xarray as xr
from matplotlib.backends.backend_agg import FigureCanvasAgg
from mpl_toolkits.axes_grid1.anchored_artists import AnchoredSizeBar

from intruders import paper
from intruders.figures.charts import place_labels, speed_accuracy_chart, stability_map
from intruders.figures.paper_figures import _band, plt, run_ends, twins_time_series, x0_sweep
from intruders.figures.particles import bed_render, cm_axes
from intruders.files import load_dataset


def _legend_texts(fig: plt.Figure) -> list[str]:
    return [t.get_text() for ax in fig.axes if ax.get_legend() for t in ax.get_legend().texts]


def _renderer(fig: plt.Figure):  # noqa: ANN202
    """A renderer of a figure already closed (closing leaves it without its canvas)."""
    canvas = FigureCanvasAgg(fig)
    canvas.draw()
    return canvas.get_renderer()


def _overlaps(boxes: list) -> list[tuple[int, int]]:
    return [(i, j) for (i, a), (j, b) in itertools.combinations(enumerate(boxes), 2)
            if a.overlaps(b)]


@pytest.fixture(scope="module")
def study(root) -> xr.Dataset:
    return load_dataset(root / "studies/archive/default_2d_2026-12-13/2d/dataset.nc")


def test_labels_of_crowded_points_do_not_overlap():
    fig, ax = plt.subplots(figsize=(5, 4))
    xs = [1.0, 1.05, 1.1, 2.0, 2.02, 3.0, 3.0, 1.02]
    ys = [1.0, 1.02, 0.98, 2.0, 2.05, 1.0, 1.04, 1.06]
    ax.scatter(xs, ys)
    ax.set(xlim=(0, 4), ylim=(0, 3))
    fig.canvas.draw()
    labels = place_labels(ax, xs, ys, [f"model_number_{k}" for k in range(len(xs))])
    boxes = [t.get_window_extent(fig.canvas.get_renderer()) for t in labels]
    assert len(labels) == len(xs)
    assert _overlaps(boxes) == []
    plt.close(fig)


def test_speed_accuracy_chart_puts_the_reference_at_zero_error_and_cost_one(root, tmp_path):
    table = load_dataset(root / "studies/ladder/speed_accuracy.nc")
    front = list(np.nonzero(table.on_pareto_front.values)[0])
    fig = speed_accuracy_chart(table, front, tmp_path / "chart.png")
    main, zero = fig.axes
    reference = table.attrs["reference"]
    # the reference is the only marker of the zero strip, at relative cost 1
    (offsets,) = [c.get_offsets() for c in zero.collections]
    assert offsets.tolist() == [[1.0, 0.0]]
    assert any(reference in t.get_text() and "error 0" in t.get_text() for t in zero.texts)
    # the reference's label lies inside the figure (it ran off its right edge)
    renderer = _renderer(fig)
    figure_box = fig.bbox
    for text in zero.texts:
        box = text.get_window_extent(renderer)
        assert box.x0 >= figure_box.x0 and box.x1 <= figure_box.x1, text.get_text()
    # no marker of the log axes sits at the reference's cost (it used to, inside the noise band)
    drawn = np.concatenate([c.get_offsets() for c in main.collections if len(c.get_offsets())])
    assert not np.any(np.isclose(drawn[:, 0], 1.0))
    labels = [t for t in main.texts if t.get_text()]
    assert len(labels) == table.sizes["model"] - 1
    assert _overlaps([t.get_window_extent(renderer) for t in labels]) == []
    # the committed table predates the intervals: the caption says none are drawn
    assert "error_low" in table or any("no intervals" in t.get_text() for t in fig.texts)
    assert (tmp_path / "chart.png").stat().st_size > 0 and (tmp_path / "chart.pdf").exists()


def test_fig4_carries_the_papers_numbers_from_the_paper_module(study, tmp_path):
    fig = twins_time_series(study, "dx", tmp_path / "fig4_dx.png")
    legend = " ".join(_legend_texts(fig))
    single = paper.number("single_x0_0cm_dx")
    assert f"paper: {single.description}, {single.text()}" in legend
    # the paper's finals stand in the strip beside the time axis, at no invented time
    curves, strip = fig.axes[1], fig.axes[2]
    assert not [line for line in curves.lines if line.get_marker() in ("D", "s")]
    markers = [line for line in strip.lines if line.get_marker() == "D"]
    assert any(np.isclose(m.get_ydata()[0], single.value * 100) for m in markers)
    # CMTwin's and Single(4 cm)'s numbers are the paper's words combined (6 cm, 1 cm): drawn as
    # such, squares labelled derived, never as 6 times the model's own Single(4 cm)
    derived = [line for line in strip.lines if line.get_marker() == "s"]
    for name in ("cmtwin_dx", "single_x0_4cm_dx"):
        number = paper.number(name)
        assert f"paper (derived): {number.description}" in legend
        assert any(np.isclose(m.get_ydata()[0], number.value * 100) for m in derived)
    assert "our Single" not in legend
    caption = " ".join(t.get_text() for t in fig.texts)
    assert single.where[:30] in caption.replace("\n", " ")
    # every curve says how many runs it averages, and CMTwin is not Single(0)'s colour
    assert all("(n = 3)" in t for t in _legend_texts(fig) if not t.startswith("paper"))
    colors = {line.get_label().split(" (n")[0]: line.get_color() for line in fig.axes[1].lines}
    assert colors["CMTwin"] != colors["Single x0=0cm"]


def test_the_band_is_the_verdicts_interval_and_the_legends_lie_below_the_curves(study, tmp_path):
    """The band of a curve is its mean's 90 % t interval, the one the claims judge by (at the
    last sample it is the final's seed_estimate), and every legend sits under its panel."""
    from intruders.statistics import seed_estimate

    fig = twins_time_series(study, "dx", tmp_path / "fig4_dx.png")
    near = study.dx_m.sel(scene="twins").isel(intruder=0).where(
        study.run_status.sel(scene="twins") == "ok")
    near = near.sel(time=slice(None, run_ends(study, "twins")[1])).values
    upper = [seed_estimate(near[:, k]).high for k in range(near.shape[1])]
    lower = [seed_estimate(near[:, k]).low for k in range(near.shape[1])]
    band = fig.axes[0].collections[0].get_paths()[0].vertices[:, 1] / 100
    assert band.max() == pytest.approx(max(upper), rel=1e-6, abs=1e-9)
    assert band.min() == pytest.approx(min(lower), rel=1e-6, abs=1e-9)
    renderer = _renderer(fig)
    for ax in fig.axes[:2]:
        legend, box = ax.get_legend(), ax.get_window_extent(renderer)
        assert legend.get_window_extent(renderer).y1 < box.y0


def test_a_curve_whose_runs_were_capped_while_moving_says_so(root, tmp_path):
    """The former main job's 2D runs mostly end at their cap still moving: their curves end in an
    open triangle and their legends count them, unlike finals."""
    from intruders.figures.paper_figures import moving_at_cap

    ds = load_dataset(root / "studies/archive/default_2d_stiff_deep_2026-12-16/2d_stiff_deep"
                      / "dataset.nc")
    capped = moving_at_cap(ds, "twins")
    assert capped > 0
    fig = twins_time_series(ds, "dz", tmp_path / "fig5.png")
    legend = " ".join(_legend_texts(fig))
    assert f"CMTwin (n = {int((ds.run_status.sel(scene='twins') == 'ok').sum())}) — {capped} " \
           "moving at the cap" in legend
    assert any(line.get_marker() == ">" for line in fig.axes[1].lines)


def test_fig5_marks_single_zero_depth_and_derived_numbers_stay_off(study, tmp_path):
    fig = twins_time_series(study, "dz", tmp_path / "fig5_dz.png")
    legend = " ".join(_legend_texts(fig))
    assert paper.number("single_x0_0cm_dz").text() in legend
    assert "single_x0_4cm" not in legend and paper.number("single_x0_4cm_dx").text() not in legend


def test_x0_sweep_marks_the_paper_and_names_each_points_cell(study, tmp_path):
    fig = x0_sweep(study, tmp_path / "x0.png")
    ax_x, ax_z = fig.axes
    ticks = [t.get_text() for t in ax_x.get_xticklabels()]
    assert any("25 cm" in t for t in ticks) and any("36.25 cm" in t for t in ticks)
    far = paper.number("single_x0_11.25cm_dz")
    markers = [line for line in ax_z.lines if line.get_marker() == "D"]
    assert any(np.isclose(m.get_ydata()[0], far.value * 100) for m in markers)
    # the paper's 1 cm at x0 = 4 cm (derived from its words) is there, as a square
    near = paper.number("single_x0_4cm_dx")
    squares = [line for line in ax_x.lines if line.get_marker() == "s"]
    assert any(np.isclose(m.get_ydata()[0], near.value * 100) for m in squares)
    # each x0 is its own ensemble: points, no line joining them
    assert all(line.get_linestyle() in ("None", "") for line in ax_x.lines
               if line.get_marker() == "o")


def test_held_stretch_is_dashed_and_nothing_is_drawn_after_the_last_run():
    fig, ax = plt.subplots()
    t = np.arange(101) / 100
    _band(ax, t, t.copy(), np.full_like(t, 0.1), "curve", "black", 1.0, ends=(0.4, 0.7))
    solid, held = ax.lines
    assert solid.get_linestyle() == "-" and solid.get_xdata().max() == pytest.approx(0.4)
    assert held.get_linestyle() == "--"
    assert held.get_xdata().min() == pytest.approx(0.4)
    assert held.get_xdata().max() == pytest.approx(0.7)
    band = ax.collections[0].get_paths()[0].vertices
    assert band[:, 0].max() <= 0.7 + 1e-12
    plt.close(fig)


def test_stability_map_names_the_papers_point_once(root, tmp_path):
    ds = load_dataset(root / "studies/stability/stability.nc")
    grid = np.logspace(6, 10, 5)
    bounds = {"E": grid, "soft_dt": 1e-6 * np.ones(5), "hard_dt": 4e-6 * np.ones(5),
              "rayleigh": 1e-5 * np.ones(5)}
    k = float(ds.attrs["paper_steps_per_contact"])
    fig = stability_map(ds, bounds, k, tmp_path / "map.png")
    stars = [c for ax in fig.axes for c in ax.collections
             if len(c.get_offsets()) and c.get_paths()[0].vertices.shape[0] == 11]
    assert len(stars) == 1  # one five-pointed star (11 vertices), in no legend
    assert stars[0].get_offsets().tolist() == [[5e9, pytest.approx(k)]]
    assert not any("paper" in t for t in _legend_texts(fig))


def test_bed_render_colours_grains_by_radius_and_shows_their_distribution(tmp_path):
    rng = np.random.default_rng(1)
    n = 60
    radius = rng.uniform(0.003, 0.005, n)
    lines = ["LAMMPS data file", "", f"{n} atoms", "", "Atoms # sphere", ""]
    lines += [f"{i + 1} 1 {2 * r} 2500 {0.01 + 0.02 * (i % 9)} {0.01 + 0.02 * (i // 9)} 0"
              for i, r in enumerate(radius)]
    path = tmp_path / "seed1" / "relaxed.data"
    path.parent.mkdir()
    path.write_text("\n".join(lines) + "\n\nVelocities\n")
    fig = bed_render(path, tmp_path / "bed.png", 0.2)
    bed_ax, hist_ax = fig.axes[:2]
    grains = bed_ax.collections[0]
    assert np.allclose(np.sort(grains.get_array()), np.sort(radius * 1000))
    assert sum(p.get_height() for p in hist_ax.patches) == n
    assert any(ax.get_ylabel() == "grain radius (mm)" for ax in fig.axes[2:])  # the colour bar
    assert "cell width 20 cm" in bed_ax.get_xlabel()


def test_cm_axes_label_in_cm_with_a_scale_bar():
    fig, ax = plt.subplots()
    ax.set_xlim(0, 0.3)
    cm_axes(ax, 0.3)
    fig.canvas.draw()
    assert ax.xaxis.get_major_formatter()(0.25, 0) == "25"
    bars = [a for a in ax.artists if isinstance(a, AnchoredSizeBar)]
    assert [bar.txt_label.get_text() for bar in bars] == ["5 cm"]
    assert [line.get_xdata()[0] for line in ax.lines] == [0.0, 0.3]  # the cell's walls
    plt.close(fig)


def test_a_study_draws_the_figures_whose_scenes_it_released():
    from intruders.figures.choice import TWINS_FIGURES, scene_figures

    assert scene_figures({"single_x0_0cm"}) == []
    assert scene_figures({"twins", "single_x0_0cm", "single_x0_4cm", "quartet_vertical"}) == [
        *TWINS_FIGURES, "x0_sweep.png", "snapshots_twins.png", "snapshots_quartet_vertical.png"]
