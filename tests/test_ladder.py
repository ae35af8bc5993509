"""Speed against accuracy: errors, the Pareto front and the choice of a model by data."""

from __future__ import annotations

import copy
import dataclasses

import numpy as np
import pytest
import xarray as xr

from intruders.config import ConfigError, resolve_config
from intruders.config.auto_models import with_auto_models
from intruders.files import netcdf_attrs
from intruders.models import same_but_intruder
from intruders.store.committed import committed_runs, stopped_models
from intruders.studies.ladder.analysis import (
    pareto_front,
    select_model,
    select_model_for_scenes,
    speed_accuracy_table,
)
from intruders.studies.stability.analysis import normalised_rmse

TIME = np.linspace(0.0, 0.5, 51)


def fake_dataset(scale: float, cpu: float, seeds: int = 3, noise: float = 0.0,
                 steps: float | None = None) -> xr.Dataset:
    """A model whose dx(t) is `scale` times the reference shape, with seed scatter `noise`; its
    runs take `steps` steps (default: 5 ms of CPU each)."""
    rng = np.random.default_rng(0)
    shape = (1, seeds, 2, TIME.size)
    base = np.tanh(TIME / 0.1)[None, None, None, :] * np.array([0.02, 0.05])[None, None, :, None]
    dx = scale * base + noise * rng.standard_normal(shape)
    ds = xr.Dataset(
        {"dx_m": (("scene", "seed", "intruder", "time"), dx),
         "dz_m": (("scene", "seed", "intruder", "time"), -3 * dx),
         "dtheta_rad": (("scene", "seed", "intruder", "time"), 2 * dx),
         "run_status": (("scene", "seed"), np.full((1, seeds), "ok")),
         "intruder_label": (("scene", "intruder"), np.array([["NearTwin", "FarTwin"]])),
         "run_cpu_s": (("scene", "seed"), np.full((1, seeds), cpu)),
         "run_benchmark_cpu_s": (("scene", "seed"), np.full((1, seeds), cpu * 1.1)),
         "run_particles": (("scene", "seed"), np.full((1, seeds), 1000.0)),
         "run_steps": (("scene", "seed"), np.full((1, seeds), steps or cpu / 5e-3))},
        coords={"scene": ["twins"], "seed": np.arange(1, seeds + 1), "intruder": [0, 1],
                "time": TIME})
    return ds


@pytest.fixture()
def table() -> xr.Dataset:
    datasets = {"ref": fake_dataset(1.0, 1000.0, noise=0.001), "good": fake_dataset(0.95, 100.0),
                "cheap_bad": fake_dataset(0.5, 10.0), "slow_bad": fake_dataset(0.8, 500.0)}
    return speed_accuracy_table(datasets, "ref", ["twins"])


def test_normalised_rmse_is_relative_to_the_reference_maximum():
    ref = np.array([0.0, 1.0, 2.0])
    assert normalised_rmse(ref + 0.2, ref) == pytest.approx(0.1)


def test_errors_scale_with_the_deviation_and_the_reference_scores_zero(table):
    err = table.error
    shape_rms = np.sqrt(np.mean(np.tanh(TIME / 0.1) ** 2))  # nRMSE of (1 - scale) * shape
    assert float(err.sel(model="ref")) == pytest.approx(0.0, abs=1e-12)
    assert float(err.sel(model="good")) == pytest.approx(0.05 * shape_rms, abs=0.01)
    assert float(err.sel(model="cheap_bad")) == pytest.approx(0.5 * shape_rms, abs=0.02)
    assert float(table.speedup.sel(model="good")) == pytest.approx(10.0)
    assert np.all(table.noise_floor > 0)


def test_the_steps_ratio_is_the_gain_no_load_changes():
    """A rung run beside other jobs costs more CPU per step; its steps ratio does not move."""
    datasets = {"ref": fake_dataset(1.0, 1000.0, noise=0.001),
                "loaded": fake_dataset(1.0, 500.0, steps=1000.0 / 5e-3 / 4)}
    table = speed_accuracy_table(datasets, "ref", ["twins"])
    assert float(table.speedup.sel(model="loaded")) == pytest.approx(2.0)
    assert float(table.step_speedup.sel(model="loaded")) == pytest.approx(4.0)
    assert float(table.cpu_ms_per_step_high.sel(model="loaded")) == pytest.approx(10.0)
    assert float(table.cpu_ms_per_step_low.sel(model="ref")) == pytest.approx(5.0)


def test_pareto_front_drops_dominated_models(table):
    front = [str(table.model.values[i]) for i in pareto_front(table.cpu_s_per_run.values,
                                                             table.error.values)]
    assert front == ["cheap_bad", "good", "ref"]  # slow_bad is worse and dearer than good


def test_selection_picks_the_cheapest_model_within_tolerance(table):
    assert select_model(table, 0.1)[0] == "good"
    assert select_model(table, 0.6)[0] == "cheap_bad"
    pick, why = select_model(table, 1e-6)
    assert pick == "ref" and "no model cheaper than the reference" in why


def test_a_model_with_failed_runs_never_qualifies(table):
    table["ok_fraction"] = table.ok_fraction.where(table.model != "good", 0.5)
    assert select_model(table, 0.1)[0] == "ref"


def test_a_rung_at_another_intruder_is_measured_against_its_own_baseline():
    """The ladder measures numerics: a rung at the heavier intruder is compared with the
    reference's numerics at that intruder, not with the lighter reference, and is never chosen
    (it is not the reference's physics)."""
    datasets = {"light_ref": fake_dataset(0.7, 1000.0, noise=0.001),
                "heavy_ref": fake_dataset(1.0, 1000.0, noise=0.001),
                "heavy_fast": fake_dataset(1.0, 100.0, noise=0.001, steps=1000.0 / 5e-3 / 8),
                "light_fast": fake_dataset(0.5, 200.0)}
    table = speed_accuracy_table(datasets, "light_ref", ["twins"],
                                 baselines={"heavy_fast": "heavy_ref"})
    assert table.baseline.sel(model="heavy_fast").item() == "heavy_ref"
    assert table.baseline.sel(model="heavy_ref").item() == "light_ref"
    assert float(table.error.sel(model="heavy_fast")) == pytest.approx(0.0, abs=1e-12)
    assert float(table.error.sel(model="heavy_ref")) > 0.1  # the intruder's change itself
    assert float(table.step_speedup.sel(model="heavy_fast")) == pytest.approx(8.0)
    pick, why = select_model(table, 0.1)
    assert pick == "light_ref" and "no model cheaper" in why  # heavy_fast: not the physics
    assert select_model(table, 0.5)[0] == "light_fast"
    # without baselines the heavier rung would be the cheapest within a loose tolerance
    mislabelled = speed_accuracy_table(datasets, "light_ref", ["twins"])
    assert select_model(mislabelled, 0.5)[0] == "heavy_fast"


def test_the_summary_says_what_each_rung_is_measured_against(tmp_path):
    from types import SimpleNamespace

    from intruders.studies.ladder.products import write_ladder_products

    datasets = {"light_ref": fake_dataset(0.7, 1000.0, noise=0.001),
                "heavy_ref": fake_dataset(1.0, 1000.0, noise=0.001),
                "heavy_fast": fake_dataset(1.0, 100.0, noise=0.001)}
    out = SimpleNamespace(table=tmp_path / "t.nc", png=tmp_path / "t.png",
                          summary=tmp_path / "t.md")
    table = write_ladder_products(datasets, "light_ref", ["twins"], 0.2, out,
                                  beds={m: "heavy_ref" for m in datasets},
                                  convergence=["heavy_fast"],
                                  baselines={"heavy_fast": "heavy_ref"})
    text = out.summary.read_text()
    assert "At `heavy_ref`'s intruder" in text and "**heavy_fast**: cheapest model" in text
    assert table.attrs["chosen_model"] == "light_ref"
    assert "| model | against | CPU s per run |" in text
    assert "| heavy_fast | heavy_ref | 100 |" in text
    assert table.baseline.sel(model="heavy_ref").item() == "light_ref"


def test_the_ladder_gives_each_intruder_its_own_baseline(default_config):
    """With the half mass as the reference, the experiment's-mass rungs are measured against
    the reference's numerics at the experiment's mass, the half-mass rung against the reference."""
    from intruders.studies.ladder.section import intruder_baselines

    models = resolve_config(copy.deepcopy(default_config)).models
    rungs = ["slab_coarse_wide", "slab_coarse_wide_E5M_s8", "slab_coarse_wide_E5M_s8_m0p5",
             "slab_coarse", "slab_coarse_shell6"]
    baselines = intruder_baselines("slab_coarse_wide_m0p5", rungs, models)
    # the coarser clump is a numerics lever at the experiment's mass: measured at that mass
    assert baselines == {"slab_coarse_wide_E5M_s8": "slab_coarse_wide",
                         "slab_coarse": "slab_coarse_wide",
                         "slab_coarse_shell6": "slab_coarse_wide"}
    # no rung of the reference's numerics at the half mass: the half-mass rung has no baseline
    # but the reference
    assert intruder_baselines("slab_coarse_wide", rungs, models) == {}


def test_selection_says_when_nothing_qualifies(table):
    table = table.drop_sel(model="ref")
    pick, why = select_model(table, 0.01)
    assert pick is None and "no model" in why and "good" in why


def test_scene_with_model_auto_takes_the_ladder_choice(default_config, table, tmp_path):
    path = tmp_path / "table.nc"
    renamed = table.assign_coords(model=["2dn_ref", "2dn", "2dn_soft", "2dn_coarse_step"])
    renamed.attrs["reference"] = "2dn_ref"
    renamed["baseline"] = ("model", ["2dn_ref"] * 4)
    renamed.to_netcdf(path)
    default_config["ladder"]["table"] = str(path)
    default_config["scenes"]["twins"].update(model="auto", tolerance=0.1)
    with pytest.raises(ConfigError, match="the ladder's pick, read before the study loads"):
        resolve_config(default_config, check_engine=False)  # loading reads no table
    study = resolve_config(with_auto_models(default_config), check_engine=False)
    model, why = study.scene_models["twins"]
    assert model == "2dn" and "tolerance 0.1" in why
    assert ("twins", 3) in study.runs_for("2dn")
    # seed 3 is a study seed only (the ladder's are 1 and 2, and 2d is also a ladder rung)
    assert ("twins", 3) not in study.runs_for("2d")
    default_config["scenes"]["twins"]["tolerance"] = 1e-9
    model, why = resolve_config(with_auto_models(default_config),
                            check_engine=False).scene_models["twins"]
    assert model == "2dn_ref" and "no model cheaper" in why


def _auto_table(table, tmp_path):
    """The fake table under 2D rung names, saved, and the rung auto picks for the twins."""
    path = tmp_path / "table.nc"
    renamed = table.assign_coords(model=["2dn_ref", "2dn", "2dn_soft", "2dn_coarse_step"])
    renamed.attrs["reference"] = "2dn_ref"
    renamed["baseline"] = ("model", ["2dn_ref"] * 4)
    renamed.to_netcdf(path)
    return path, str(select_model(renamed, 0.2, "twins")[0])


def _stopped_run(runs, model, scene):
    """A committed run of ``model`` in ``scene`` that stopped on the overlap guard."""
    path = runs / model / scene / "seed1.nc"
    path.parent.mkdir(parents=True)
    xr.Dataset(attrs={"status": "overlap", "model": model}).to_netcdf(path)


def _auto_picks(default_config, table_path, runs):
    """The study's model per scene with twins and rigid_twin on ``model: auto``."""
    default_config.update(committed_runs=str(runs))
    default_config["ladder"]["table"] = str(table_path)
    for scene in ("twins", "rigid_twin"):
        default_config["scenes"][scene].update(model="auto", tolerance=0.2)
    return resolve_config(with_auto_models(default_config), check_engine=False).scene_models


def test_model_auto_passes_over_a_rung_a_committed_run_shows_stopped_in_that_scene(
        default_config, table, tmp_path):
    """A committed run of the scene that stopped on a guard (``overlap``) rules its rung out for
    that scene only: auto takes the next qualified rung there, and says why."""
    path, pick = _auto_table(table, tmp_path)
    _stopped_run(tmp_path / "runs", pick, "twins")
    picks = _auto_picks(default_config, path, tmp_path / "runs")
    twins, why = picks["twins"]
    assert twins != pick and f"not {pick}" in why and "stopped on a guard" in why
    assert picks["rigid_twin"][0] == pick


def test_model_auto_counts_a_guard_tripped_by_the_rungs_engine_twin(default_config, table,
                                                                      tmp_path):
    """A rung and a model that differs from it in the engine only (the compiled kernel, the
    neighbour skin) compute the same law: a run of the twin stopped on a guard rules the rung
    out for that scene too."""
    path, pick = _auto_table(table, tmp_path)
    twin, other = f"{pick}_skin", f"{pick}_stiffer"  # the 2D rungs roll: no compiled kernel
    default_config["models"][twin] = {"extends": pick, "engine": {"neighbor_skin_m": 0.002},
                                      "description": "the pick with another neighbour skin"}
    default_config["models"][other] = {"extends": pick, "steps_per_contact": 30}
    _stopped_run(tmp_path / "runs", twin, "twins")
    _stopped_run(tmp_path / "runs", other, "rigid_twin")
    picks = _auto_picks(default_config, path, tmp_path / "runs")
    twins, why = picks["twins"]
    assert twins != pick and f"not {pick}" in why
    assert picks["rigid_twin"][0] == pick  # another numerics' stop is not evidence


def test_model_auto_without_a_ladder_table_is_a_clear_error(default_config, tmp_path):
    default_config["ladder"]["table"] = str(tmp_path / "missing.nc")
    default_config["scenes"]["twins"].update(model="auto", tolerance=0.1)
    with pytest.raises(ConfigError, match="run `snakemake ladder`"):
        with_auto_models(default_config)


def test_reference_comparison_figure_is_drawn_as_png_and_pdf(table, tmp_path):
    from intruders.figures.charts import reference_comparison

    reference_comparison(fake_dataset(0.5, 10.0), fake_dataset(1.0, 1000.0, noise=0.001),
                         table, "cheap_bad", tmp_path / "compare.png")
    assert (tmp_path / "compare.png").stat().st_size > 10_000
    assert (tmp_path / "compare.pdf").exists()


def test_a_rung_stopped_on_a_guard_in_a_scene_gives_way_to_the_next_qualified(table):
    """The cheapest qualified rung, stopped on a guard in a scene the ladder does not measure,
    is passed over for the next qualified one (or the reference), and the reason says so."""
    pick, _ = select_model(table, 0.2)
    assert pick is not None and pick != table.attrs["reference"]
    after, why = select_model_for_scenes(table, 0.2, {pick})
    assert after != pick and after is not None
    assert f"not {pick}" in why and "stopped on a guard" in why
    assert select_model_for_scenes(table, 0.2) == select_model(table, 0.2)


def test_the_committed_ladder_measures_against_the_model_the_data_chose(default_config, root):
    """The ladder's reference is the one the committed calibration table picks (the candidate
    with most of the paper's targets met at rest), the committed ladder table was made against
    it, and the default study runs 3D in the whole cell on the ladder's numerics: its pick among
    the rungs that hold every scene of the main job (no committed run of one stopped on a
    guard), or where the data cannot decide yet (inconclusive: more seeds decide) the rung
    within the tolerance by its point; the intruder's mass is the one the published
    confirmation at the reference's numerics picks (``studies/calibration/half_mass_reference``).
    Re-publish the ladder and the calibration after changing either."""
    ladder = default_config["ladder"]
    with xr.open_dataset(root / "studies/calibration/calibration.nc") as calibration:
        assert calibration.attrs["chosen"] == ladder["reference"]
    path = root / ladder.get("table", "studies/ladder/speed_accuracy.nc")
    with xr.open_dataset(path) as table:
        table = table.load()
    assert "dirty" not in table.attrs["publish_git_revision"]
    assert table.attrs["reference"] == ladder["reference"]
    assert set(table.model.values) == {ladder["reference"], *ladder["models"]}
    assert "error_high" in table  # decided by intervals
    study = resolve_config(default_config, check_engine=False)
    (default,) = default_config["study"]["models"]
    # a rung that a committed run of one of the main job's scenes shows stopped on a guard
    # (the 2 MPa rung's 4x drop and vertical quartet: overlap) cannot be the main job's model
    scenes = {scene for scene, _ in study.default_runs(default)}
    runs, _, _ = committed_runs(root / "inputs/runs", study.models, study.scenes)  # as workflow
    stopped = stopped_models(runs, scenes) & {str(m) for m in table.model.values}
    assert stopped == {str(m) for m in table.model.values for scene in scenes
                       for run in (root / "inputs/runs" / str(m) / scene).glob("seed*.nc")
                       if str(netcdf_attrs(run).get("status", "")) != "ok"}
    pick, why = select_model_for_scenes(table, ladder["default_tolerance"], stopped)
    if pick is None:
        assert why.startswith("inconclusive") and "more seeds decide" in why, why
        (pick,) = [m for m in table.model.values if f"{m} (" in why]
    rung, model = study.models[str(pick)], study.models[default]
    reference = study.models[ladder["reference"]]
    assert model.dimension == 3 and model.container == reference.container, default
    confirmation = root / "studies/calibration/half_mass_reference/calibration.nc"
    with xr.open_dataset(confirmation) as mass:
        assert "dirty" not in mass.attrs["publish_git_revision"]
        shell = study.models[mass.attrs["chosen"]].shell
    assert model.shell == shell
    assert same_but_intruder(model, rung), default
    # where the ladder measures the default at its own intruder, the same rule picks it there
    if default in table.model.values and str(table.baseline.sel(model=default).item()) != \
            ladder["reference"]:
        base = str(table.baseline.sel(model=default).item())
        assert f"{base}: {default} (cheapest model" in table.attrs["baseline_choices"]


def test_a_point_within_the_tolerance_but_not_its_interval_is_inconclusive(table):
    assert select_model(table, 0.1)[0] == "good"
    table["error_high"] = table.error_high.where(table.model != "good", 0.5)
    pick, why = select_model(table, 0.1)
    assert pick is None and why.startswith("inconclusive") and "good" in why


def test_products_name_each_rung_physics(tmp_path):
    from types import SimpleNamespace

    from intruders.model_sections import Release
    from intruders.models import Contact, Model, describe
    from intruders.studies.ladder.products import write_ladder_products

    datasets = {"ref": fake_dataset(1.0, 1000.0, noise=0.001), "good": fake_dataset(0.95, 100.0)}
    model = Model(name="m", dimension=2, time_step_s=4e-6, contact=Contact(rolling_friction=2.0))
    line = describe(model)
    assert "rolling 2" in line and "dt 4 us" in line and "mu 0.5" in line
    assert "frozen" not in line and "air" not in line
    # a rung that changes only how the release treats the grains says so (else two rows read alike)
    far = describe(dataclasses.replace(model, release=Release(freeze_beyond_m=0.12,
                                                              air_drag_Pa_s=5.3e-3)))
    assert "grains frozen 12 cm from the intruders" in far and "air drag 0.0053 Pa s" in far
    out = SimpleNamespace(table=tmp_path / "t.nc", png=tmp_path / "t.png",
                          summary=tmp_path / "t.md")
    table = write_ladder_products(datasets, "ref", ["twins"], 0.15, out,
                                  {"ref": "the reference", "good": line})
    assert str(table.description.sel(model="good").values) == line
    assert f"| good | {line} |" in out.summary.read_text()


def test_a_committed_dataset_stands_in_only_for_the_model_that_made_it(tmp_path, default_config):
    from dataclasses import asdict

    import numpy as np
    import xarray as xr

    from intruders.config import config_hash, resolve_config
    from intruders.models import model_identity
    from intruders.store.committed import mismatch

    study = resolve_config(default_config, check_engine=False)
    model, scenes = study.models["2dn"], ["twins", "single_x0_0cm"]
    hashes = [[config_hash(model_identity(model), asdict(study.scenes[s]), seed)
               for seed in (1, 2)] for s in scenes]
    ds = xr.Dataset({"run_config_hash": (("scene", "seed"), np.array(hashes))},
                    coords={"scene": scenes, "seed": [1, 2]})
    ds.to_netcdf(tmp_path / "made_by_2dn.nc")
    assert mismatch(tmp_path / "made_by_2dn.nc", model, study.scenes) is None
    changed = dataclasses.replace(model, release=dataclasses.replace(model.release,
                                                                     rest_hold_s=0.2))
    why = mismatch(tmp_path / "made_by_2dn.nc", changed, study.scenes)
    assert why is not None and "made by another 2dn" in why
    # the study asks for a third seed: two committed seeds do not stand in for three
    asked = [(s, seed) for s in scenes for seed in (1, 2, 3)]
    why = mismatch(tmp_path / "made_by_2dn.nc", model, study.scenes, asked)
    assert why is not None and "lacks 2 of the runs" in why and "seed 3" in why
    assert mismatch(tmp_path / "made_by_2dn.nc", model, study.scenes, asked[:2]) is None


def test_a_rung_may_release_at_its_own_seeds(default_config):
    ladder = dict(default_config["ladder"], seeds=[1, 2])
    rung = ladder["models"][0]
    ladder["model_seeds"] = {rung: 6, ladder["reference"]: [1, 2, 3]}
    section = resolve_config({**default_config, "ladder": ladder},
                         check_engine=False).section("ladder")
    runs = section.runs()
    assert {seed for _, seed in runs[rung]} == set(range(1, 7))
    assert {seed for _, seed in runs[ladder["reference"]]} == {1, 2, 3}
    assert {seed for _, seed in runs[ladder["models"][1]]} == {1, 2}
    with pytest.raises(ConfigError, match="ladder.model_seeds"):
        resolve_config({**default_config, "ladder": dict(ladder, model_seeds={"slab": 3})},
                   check_engine=False)


def test_each_rung_carries_an_interval_on_its_worst_error_and_the_chart_draws_it(table,
                                                                                  tmp_path):
    from intruders.figures.charts import speed_accuracy_chart

    rungs = table.drop_sel(model="ref")
    assert np.isfinite(rungs.error_low).all() and np.isfinite(rungs.error_high).all()
    assert (rungs.error_low <= rungs.error_high).all()
    assert np.isnan(float(table.error_low.sel(model="ref")))  # zero error, by definition
    fig = speed_accuracy_chart(table, [0, 1], tmp_path / "chart.png")
    bars = [c for c in fig.axes[0].collections if type(c).__name__ == "LineCollection"]
    assert len(bars) == table.sizes["model"] - 1
    assert "90 % bootstrap interval" in " ".join(t.get_text() for t in fig.texts)


def test_error_intervals_are_paired_only_on_the_references_beds():
    """A rung that follows the reference seed by seed (its own scatter is the reference's, each
    seed's bed shared) errs by nearly the same amount in every resample when paired (only the
    reference's own scale, its largest |value|, moves with the draw); the same numbers on other
    beds (equal seed numbers, nothing shared) are resampled independently."""
    reference = fake_dataset(1.0, 1000.0, noise=0.002)
    follows = reference.copy(deep=True)
    follows["dx_m"] = reference.dx_m + 0.003  # the reference's own seeds, shifted by 3 mm
    shared = speed_accuracy_table({"ref": reference, "rung": follows}, "ref", ["twins"],
                                  beds={"ref": "ref", "rung": "ref"})
    apart = speed_accuracy_table({"ref": reference, "rung": follows}, "ref", ["twins"],
                                 beds={"ref": "ref", "rung": "rung"})
    width = {name: float(t.error_high.sel(model="rung") - t.error_low.sel(model="rung"))
             for name, t in (("shared", shared), ("apart", apart))}
    assert width["shared"] < 0.5 * width["apart"]
    unknown = speed_accuracy_table({"ref": reference, "rung": follows}, "ref", ["twins"])
    assert float(unknown.error_low.sel(model="rung")) == float(apart.error_low.sel(model="rung"))
    # a fourth seed of the rung's own (ladder.model_seeds): the three shared beds stay paired
    more = xr.concat([follows, follows.isel(seed=[0]).assign_coords(seed=[4])], "seed",
                     data_vars="minimal")
    widths = [float(t.error_high.sel(model="rung") - t.error_low.sel(model="rung"))
              for t in (speed_accuracy_table({"ref": reference, "rung": more}, "ref", ["twins"],
                                             beds={"ref": "ref", "rung": b})
                        for b in ("ref", "rung"))]
    assert widths[0] < 0.5 * widths[1]


def test_a_rung_on_the_references_beds_is_measured_on_the_seeds_both_have():
    """More seeds of the reference (beds the rung has not run) change neither the rung's error
    nor its interval: they would add the beds' scatter to a numerics error.  On other beds every
    seed of each side counts, so there the extra seed does move the error."""
    reference = fake_dataset(1.0, 1000.0, noise=0.002)
    follows = reference.copy(deep=True)
    follows["dx_m"] = reference.dx_m + 0.003
    odd_bed = reference.isel(seed=[0]).assign_coords(seed=[4])
    odd_bed["dx_m"] = odd_bed.dx_m * 3.0  # a fourth bed that pushes three times as far
    more = xr.concat([reference, odd_bed], "seed", data_vars="minimal")

    def row(ref, beds):
        table = speed_accuracy_table({"ref": ref, "rung": follows}, "ref", ["twins"], beds=beds)
        return [float(table[v].sel(model="rung")) for v in ("error", "error_low", "error_high")]

    shared = {"ref": "ref", "rung": "ref"}
    assert row(more, shared) == pytest.approx(row(reference, shared))
    apart = {"ref": "ref", "rung": "rung"}
    assert row(more, apart)[0] > 1.5 * row(reference, apart)[0]


def test_the_convergence_verdict_is_the_interval_against_the_tolerance():
    from intruders.studies.ladder.analysis import convergence_verdict

    assert convergence_verdict(0.01, 0.05, 0.2) == "converged"
    assert convergence_verdict(0.25, 0.40, 0.2) == "not converged"
    assert convergence_verdict(0.10, 0.30, 0.2) == "inconclusive"  # straddles the tolerance
    assert convergence_verdict(float("nan"), float("nan"), 0.2) == "inconclusive"


def test_the_report_holds_the_convergence_table_each_rung_against_its_base(tmp_path):
    """A convergence rung is measured against the rung whose beds it shares: the reference, or
    another rung (the narrow cell's step check when the reference is the whole cell)."""
    from types import SimpleNamespace

    from intruders.studies.ladder.products import write_ladder_products

    datasets = {"ref": fake_dataset(1.0, 1000.0, noise=0.001),
                "finer": fake_dataset(1.0, 2000.0, noise=0.001),  # the same motion: converged
                "stiffer": fake_dataset(0.4, 3000.0, noise=0.001),  # moves 60 % less: not
                "narrow": fake_dataset(0.5, 500.0, noise=0.001),  # far from the reference
                "narrow_finer": fake_dataset(0.5, 900.0, noise=0.001)}  # but like its base
    out = SimpleNamespace(table=tmp_path / "t.nc", png=tmp_path / "t.png",
                          summary=tmp_path / "t.md")
    beds = {"ref": "ref", "finer": "ref", "stiffer": "ref", "narrow": "narrow",
            "narrow_finer": "narrow"}
    table = write_ladder_products(datasets, "ref", ["twins"], 0.2, out, {"ref": "the reference"},
                                  beds, ["finer", "stiffer", "narrow_finer"])
    verdicts = dict(zip(table.model.values, table.convergence_verdict.values, strict=True))
    assert verdicts == {"ref": "", "finer": "converged", "stiffer": "not converged",
                        "narrow": "", "narrow_finer": "converged"}
    assert str(table.convergence_against.sel(model="narrow_finer").values) == "narrow"
    assert float(table.error.sel(model="narrow_finer")) > 0.2  # against the reference: far
    text = out.summary.read_text()
    assert "## Convergence in the numerical knobs" in text
    assert "| finer | ref |" in text and "| narrow_finer | narrow |" in text
    assert "**converged**" in text and "**not converged**" in text


def test_a_convergence_rung_must_be_a_rung_on_another_rungs_beds(default_config):
    config = copy.deepcopy(default_config)
    config["ladder"]["models"] = [m for m in config["ladder"]["models"]
                                  if m != "slab_coarse_step24"]
    config["ladder"]["model_seeds"].pop("slab_coarse_step24", None)
    config["ladder"]["convergence"] = ["slab_coarse_step24"]
    with pytest.raises(ConfigError, match="ladder.convergence = 'slab_coarse_step24'.*not a rung"):
        resolve_config(config, check_engine=False)
    config["ladder"]["models"].append("slab_coarse_step24")
    resolve_config(config, check_engine=False)
    own = next(m for m in ("slab_coarse", "slab_coarse_wide") if m in config["ladder"]["models"])
    config["ladder"]["convergence"] = [own]  # a rung on its own beds: nothing to pair with
    with pytest.raises(ConfigError, match=f"ladder.convergence = '{own}'.*beds"):
        resolve_config(config, check_engine=False)


def test_the_model_choice_table_gives_the_ladder_error_behind_each_choice(table):
    from intruders.studies.report import model_choice_markdown

    table.attrs["default_tolerance"] = 0.2
    table.attrs["choice_reason"] = "good: within 0.2 by its interval"
    text = model_choice_markdown([("twins", "good", "the study's models"),
                                  ("drop_4x", "other", "scenes.drop_4x.model names it"),
                                  ("single_x0_0cm", "ref", "the study's models")], table)
    good = table.sel(model="good")
    assert (f"| twins | good | the study's models | `good`: {float(good.error):.3f} "
            f"[{float(good.error_low):.3f}, {float(good.error_high):.3f}] | "
            f"{float(good.cpu_s_per_run):.0f} |") in text
    assert "`other`: not on the ladder | — |" in text
    assert "`ref`: the reference itself" in text
    assert "The ladder's tolerance: 0.2" in text
    assert "not on the ladder" in model_choice_markdown([("twins", "good", "x")], None)
    assert "Among the rungs that hold every scene" not in text
    pick, _ = select_model(table, 0.2)
    text = model_choice_markdown([("twins", "good", "the study's models")], table,
                                 stopped=[pick, "not_a_rung"])
    after, why = select_model_for_scenes(table, 0.2, [pick])
    assert (f"Among the rungs that hold every scene of this study (a committed run of one of "
            f"its scenes stopped on a guard in {pick}): `{after}`, {why}.") in text
    table["baseline"] = table.baseline.where(table.model != "good", "slow_bad")
    text = model_choice_markdown([("twins", "good", "the study's models")], table)
    assert "against `slow_bad` (the reference's numerics at its intruder)" in text


def test_a_model_that_is_a_rung_but_for_its_intruder_reads_that_rungs_error(table,
                                                                             default_config):
    """The main job's half-mass model is not on the ladder, but it is the fast rung in all but
    the intruder's mass: the table and the report give that rung's measured error, said as
    such; a model differing in anything else (the contacts) gets none."""
    from intruders.studies.report import fidelity_note, model_choice_markdown

    study = resolve_config(default_config, check_engine=False)
    ladder = study.section("ladder")
    # the half-mass rung is on the ladder itself (measured against the reference's numerics at
    # the half mass); off it, the fast rung would speak for it
    assert ladder.stand_in("slab_coarse_wide_E5M_s8_m0p5", study.models) == \
        "slab_coarse_wide_E5M_s8_m0p5"
    off = dataclasses.replace(ladder, models=tuple(
        m for m in ladder.models if m != "slab_coarse_wide_E5M_s8_m0p5"))
    assert off.stand_in("slab_coarse_wide_E5M_s8_m0p5", study.models) == \
        "slab_coarse_wide_E5M_s8"
    assert ladder.stand_in("slab_coarse_wide_E5M_s8", study.models) == "slab_coarse_wide_E5M_s8"
    assert ladder.stand_in("slab_coarse_wide_E5M_s8_m0p5_mu0p8", study.models) is None
    # each measured against the reference's numerics at its own intruder, whichever is the reference
    assert ladder.baseline_of("slab_coarse_wide_E5M_s8_m0p5") == "slab_coarse_wide_m0p5"
    assert ladder.baseline_of("slab_coarse_wide_E5M_s8") == "slab_coarse_wide"
    text = model_choice_markdown([("twins", "half", "the study's models")], table,
                                 {"half": "good"})
    good = table.sel(model="good")
    assert (f"`half` (its numerics: `good`, the same but for the intruder's body): "
            f"{float(good.error):.3f} [{float(good.error_low):.3f}, "
            f"{float(good.error_high):.3f}]") in text
    note = fidelity_note("half", None, table, "good")
    assert "it is `good` but for the intruder's body" in note and f"{float(good.error):.3f}" in note
    assert "not on the ladder: its error against the reference is not measured" in \
        fidelity_note("half", None, table, None)
