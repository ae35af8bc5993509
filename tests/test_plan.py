"""The study planner (intruders.schedule.plan): what is made, kept or still to make, and its CPU."""

from __future__ import annotations

import json
from datetime import datetime

import pytest
import xarray as xr

from intruders.config import read_study_config, resolve_config
from intruders.schedule.plan import plan
from intruders.store.engines import current_engine
from intruders.store.provenance import bed_hash, run_config_hash


@pytest.fixture()
def smoke(root):
    config = read_study_config(root / "configs/smoke.yaml", root)
    config["seeds"] = 2
    return config


def _run_file(path, config, scene, seed, cpu_s, lammps_version=None):
    """A committed or made run's file as the release writes its attributes (by default made by
    the LAMMPS that runs here)."""
    study = resolve_config(config, check_engine=False)
    path.parent.mkdir(parents=True, exist_ok=True)
    attrs = {"model": "tiny", "scene": scene, "seed": seed, "cpu_s": cpu_s,
             "config_hash": run_config_hash(study.models["tiny"], study.scenes[scene], seed),
             "lammps_version": lammps_version or current_engine().lammps_version}
    xr.Dataset(attrs=attrs).to_netcdf(path)
    path.with_suffix(".tsv").write_text("s\tcpu_time\n1\t1\n")


def _data_header(version=None) -> str:
    """The first line ``write_data`` gives a data file (LAMMPS's release, as it writes it)."""
    day = datetime.strptime(version or current_engine().lammps_version, "%Y%m%d")
    return (f"LAMMPS data file via write_data, version {day.day} {day:%b %Y}, timestep = 0, "
            "units = si\n")


def test_nothing_made_everything_to_make_at_the_estimate(smoke, tmp_path):
    out = plan(smoke, ["study"], tmp_path / "results", tmp_path / "kept")
    assert len(out.to_make()) == 10  # five scenes, two seeds
    assert all(source.startswith("estimate") and cpu > 0
               for cpu, source in out.release_cpu.values())
    # no bed of a 2D model measured anywhere (the repository's committed beds are 3D)
    assert set(out.beds) == {("tiny", 1), ("tiny", 2)}
    assert all(source.startswith("estimate") and cpu > 0 for cpu, source in out.beds.values())
    assert "Releases to make: 10" in out.markdown()


def test_made_and_kept_runs_are_not_made_again_and_price_the_rest(smoke, tmp_path):
    results, kept = tmp_path / "results", tmp_path / "kept"
    _run_file(results / "tiny/runs/twins/seed1.nc", smoke, "twins", 1, 50.0)
    _run_file(kept / "tiny/single_x0_0cm/seed1.nc", smoke, "single_x0_0cm", 1, 30.0)
    bed = results / "tiny/beds/seed1"
    bed.mkdir(parents=True)
    (bed / "relaxed.data").write_text("")
    (bed / "poured.json").write_text(json.dumps({"cpu_s": 10.0}))
    (bed / "bed_state.json").write_text(json.dumps({"cpu_s": 5.0}))
    restart = results / "tiny/runs/rigid_twin/restart/seed2/key/step000000001000"
    restart.mkdir(parents=True)
    (restart / "state.json").write_text("{}")
    out = plan(smoke, ["study"], results, kept)
    todo = out.to_make()
    assert out.in_flight == {("tiny", "rigid_twin", 2): pytest.approx(1000 * 4.0e-6)}
    assert ("tiny", "twins", 1) not in todo and ("tiny", "single_x0_0cm", 1) not in todo
    assert len(todo) == 8
    assert out.release_cpu[("tiny", "twins", 2)] == (50.0, "measured (mean of 1)")
    assert out.release_cpu[("tiny", "single_x0_0cm", 2)] == (30.0, "measured (mean of 1)")
    assert out.release_cpu[("tiny", "triplet", 1)] == (40.0, "measured (other scenes)")
    # bed 1 is made; bed 2 is priced at bed 1's prepare + relax
    assert out.beds == {("tiny", 2): (15.0, "measured (mean of 1)")}
    row = next(line for line in out.markdown().splitlines() if line.startswith("| study | tiny"))
    assert row.split(" | ")[2:7] == ["10", "1", "1", "8", "1"]
    assert "1 of them resume from a restart (at 0.004 s simulated)" in out.markdown()


def test_a_kept_bed_is_not_made_again_and_prices_the_beds_to_make(smoke, tmp_path):
    kept_bed = tmp_path / "beds/tiny/seed1"
    (kept_bed / "relax_chunks").mkdir(parents=True)
    (kept_bed / "relaxed.data").write_text(_data_header())
    (kept_bed / "poured.json").write_text(json.dumps({"cpu_s": 12.0}))
    model = resolve_config(smoke, check_engine=False).models["tiny"]
    (kept_bed / "bed_state.json").write_text(json.dumps(
        {"model": "tiny", "seed": 1, "status": "ok", "bed_hash": bed_hash(model), "cpu_s": 6.0}))
    out = plan({**smoke, "committed_beds": str(tmp_path / "beds")}, ["study"],
               tmp_path / "results", tmp_path / "kept")
    assert out.beds == {("tiny", 2): (18.0, "measured (mean of 1)")}


def test_from_scratch_restores_no_committed_run_nor_bed(smoke, tmp_path):
    """``from_scratch``: what a study costs from nothing (the committed run and bed of the two
    tests above are there, and ignored; a run already in the results still counts as made)."""
    results, kept = tmp_path / "results", tmp_path / "kept"
    _run_file(kept / "tiny/single_x0_0cm/seed1.nc", smoke, "single_x0_0cm", 1, 30.0)
    kept_bed = tmp_path / "beds/tiny/seed1"
    (kept_bed / "relax_chunks").mkdir(parents=True)
    (kept_bed / "relaxed.data").write_text(_data_header())
    model = resolve_config(smoke, check_engine=False).models["tiny"]
    (kept_bed / "bed_state.json").write_text(json.dumps(
        {"model": "tiny", "seed": 1, "status": "ok", "bed_hash": bed_hash(model), "cpu_s": 6.0}))
    config = {**smoke, "committed_beds": str(tmp_path / "beds")}
    assert len(plan(config, ["study"], results, kept).to_make()) == 9
    assert len(plan(config, ["study"], results, kept).beds) == 1
    for switch in (True, "true"):  # "true": as Snakemake's --config hands it over
        out = plan({**config, "from_scratch": switch}, ["study"], results, kept)
        assert len(out.to_make()) == 10
        assert set(out.beds) == {("tiny", 1), ("tiny", 2)}


def test_a_study_the_config_lacks_is_named(smoke, tmp_path):
    with pytest.raises(SystemExit, match="no study 'slab_study'"):
        plan(smoke, ["slab_study"], tmp_path, tmp_path)


def test_committed_datasets_stand_in_where_a_study_takes_them(default_config, tmp_path):
    """The repository's committed datasets cover the ladder's runs whole and the slab study's and
    the calibration's run by run (those they hold; the others are released)."""
    out = plan(default_config, ["ladder", "calibration", "slab_study"], tmp_path / "results",
               tmp_path / "kept")
    assert out.wanted["ladder"] and not out.needed("ladder")
    for study in ("slab_study", "calibration"):
        needed = set(out.needed(study))
        assert ("slab_coarse", "twins", 1) not in needed, study  # held by the committed dataset
        assert ("slab_coarse", "single_x0_11.25cm", 1) in needed, study  # not a ladder scene
    # priced from the runs behind the committed datasets, which recorded their CPU
    assert all(out.release_cpu[run][1].startswith("measured")
               for run in set(out.needed("calibration")) if run[0] == "slab_coarse")


def test_a_model_never_run_is_priced_at_a_run_of_the_same_numerics(smoke, tmp_path):
    """A physics lever (here grain friction) on another model's beds, step, cell and engine costs
    what that model's runs cost, not the cluster-rate estimate; another step or engine does not."""
    smoke["models"]["tiny_mu"] = {"extends": "tiny", "bed_from": "tiny",
                                  "contact": {"friction": 0.8}}
    smoke["study"]["models"] = ["tiny", "tiny_mu"]
    results = tmp_path / "results"
    _run_file(results / "tiny/runs/twins/seed1.nc", smoke, "twins", 1, 50.0)
    out = plan(smoke, ["study"], results, tmp_path / "kept")
    assert out.release_cpu[("tiny_mu", "twins", 1)] == (
        50.0, "measured on tiny (same step, cell, beds and engine; mean of 1)")
    # another engine (the compiled kernel: about half the CPU per step) is not the same numerics
    smoke["models"]["tiny_mu"]["engine"] = {"kernel": "compiled"}
    out = plan(smoke, ["study"], results, tmp_path / "kept")
    assert out.release_cpu[("tiny_mu", "twins", 1)][1].startswith("estimate")
    del smoke["models"]["tiny_mu"]["engine"]
    smoke["models"]["tiny_mu"]["time_step_s"] = 2.0e-6
    out = plan(smoke, ["study"], results, tmp_path / "kept")
    assert out.release_cpu[("tiny_mu", "twins", 1)][1].startswith("estimate")


def test_a_committed_run_whose_particles_the_study_draws_is_still_to_make(smoke, tmp_path):
    """The default study draws its first seed's twins (snapshots), which a committed run lacks:
    the planner counts that run to make, as the workflow releases it; seed 2's is restored."""
    results, kept = tmp_path / "results", tmp_path / "kept"
    for seed in (1, 2):
        _run_file(kept / f"tiny/twins/seed{seed}.nc", smoke, "twins", seed, 50.0)
    out = plan(smoke, ["study"], results, kept)
    todo = out.to_make()
    assert ("tiny", "twins", 1) in todo and ("tiny", "twins", 2) not in todo
    assert out.release_cpu[("tiny", "twins", 1)] == (50.0, "measured (mean of 1)")


def _bed(folder, grains, cpu_s):
    folder.mkdir(parents=True)
    (folder / "relaxed.data").write_text("")
    (folder / "poured.json").write_text(json.dumps({"cpu_s": cpu_s / 3}))
    (folder / "bed_state.json").write_text(json.dumps({"grain_count": grains,
                                                      "cpu_s": 2 * cpu_s / 3}))


def test_a_bed_of_a_model_never_measured_is_priced_per_grain_from_other_models(smoke, tmp_path):
    """A model with beds of its own and none measured: the CPU per grain of other models' beds
    of its dimension times its grains, said so; a 3D bed does not price a 2D one."""
    smoke["models"]["tiny_wide"] = {"extends": "tiny",
                                    "container": {"width_m": 0.30, "height_m": 0.40}}
    smoke["study"] = {"models": ["tiny_wide"], "scenes": ["twins"]}
    results = tmp_path / "results"
    _bed(results / "tiny_slab/beds/seed1", 2000, 9000.0)  # 3D: not the kin of a 2D bed
    out = plan(smoke, [], results, tmp_path / "kept")
    assert all(source.startswith("estimate (") for _, source in out.beds.values())
    _bed(results / "tiny/beds/seed1", 500, 30.0)
    _bed(results / "tiny/beds/seed2", 500, 10.0)
    out = plan(smoke, [], results, tmp_path / "kept")
    grains = resolve_config(smoke, check_engine=False).models["tiny_wide"].target_grain_count()
    assert grains > 500  # the wider cell holds more grains than tiny's, and costs more
    for seed in (1, 2):
        cpu, source = out.beds[("tiny_wide", seed)]
        assert cpu == pytest.approx(20.0 / 500 * grains)
        assert source == ("estimated from 2 measured beds of other models "
                          f"(tiny's mean CPU per grain x {grains} grains)")
    assert ("tiny_wide seed 1, tiny_wide seed 2: estimated from 2 measured beds of other models"
            in out.markdown())
    assert "unmeasured" not in out.markdown()


def test_the_planner_takes_snakemakes_targets(default_config, tmp_path):
    """``slab`` makes the ``slab_study`` section; no target is the default study (``all``);
    ``publish``, it and every study; a section's name still works."""
    def keys(*targets):
        return list(plan(default_config, list(targets), tmp_path, tmp_path).wanted)

    sections = list(resolve_config(default_config, check_engine=False).sections)
    assert keys("slab") == keys("slab_study") == ["slab_study"]
    assert keys() == keys("all") == keys("study") == ["study"]
    assert keys("publish") == ["study", *sections] and len(sections) == 5
    with pytest.raises(SystemExit, match="no target 'slabs': the planner takes all, publish"):
        keys("slabs")


def test_every_target_the_planner_takes_is_a_rule_of_the_workflow(root, snakemake_cmd,
                                                                  clean_env):
    import subprocess

    from intruders.schedule.plan import DEFAULT_TARGET, PUBLISH_TARGET
    from intruders.studies import TARGETS

    result = subprocess.run(snakemake_cmd + ["--list-rules"], cwd=root, capture_output=True,
                            text=True, env=clean_env, timeout=300)
    assert result.returncode == 0, result.stderr[-2000:]
    rules = set(result.stdout.split())
    assert {DEFAULT_TARGET, PUBLISH_TARGET, *TARGETS.values()} <= rules


def test_config_on_the_command_line_is_merged_as_snakemakes(root, tmp_path, capsys):
    """``--config seeds=2`` prices what a config file with ``seeds: 2`` prices; a bad key is one
    line naming it; ``--help`` is the whole description."""
    from intruders.schedule.plan import main

    where = ["--results", str(tmp_path / "r"), "--committed", str(tmp_path / "k")]
    smoke = str(root / "configs/smoke.yaml")
    assert main(["--configfile", smoke, *where]) == 0
    one_seed = capsys.readouterr().out
    assert main(["--configfile", smoke, *where, "--config", "seeds=2", "study={scenes: [twins]}"]
                ) == 0
    overridden = capsys.readouterr().out
    edited = tmp_path / "two.yaml"
    edited.write_text((root / "configs/smoke.yaml").read_text().replace(
        "seeds: 1", "seeds: 2").replace("scenes: [single, twins, triplet, rigid_twin]",
                                        "scenes: [twins]"))
    assert main(["--configfile", str(edited), *where]) == 0
    assert overridden == capsys.readouterr().out != one_seed
    assert "Releases to make: 2," in overridden and "Releases to make: 5," in one_seed
    assert main(["--configfile", smoke, *where, "--config", "seedz=2"]) == 1
    assert capsys.readouterr().err.startswith("config error: seedz = 2: unknown key")
    with pytest.raises(SystemExit) as done:
        main(["--help"])
    assert done.value.code == 0
    shown = " ".join(capsys.readouterr().out.split())
    assert "an estimate to plan with, not a benchmark." in shown  # the docstring's last line
    assert "TARGET Snakemake targets: all (the default), publish, ladder," in shown


def test_a_committed_run_or_bed_of_another_lammps_is_planned_and_said(smoke, tmp_path,
                                                                     monkeypatch):
    """Runs and beds are matched on the engine too: one made by another LAMMPS release (as
    recorded, or as this process reports its own) is made again, and the plan says why, one line
    per model."""
    results, kept, beds = tmp_path / "results", tmp_path / "kept", tmp_path / "beds"
    _run_file(kept / "tiny/twins/seed2.nc", smoke, "twins", 2, 50.0, lammps_version="20230802")
    _run_file(kept / "tiny/triplet/seed2.nc", smoke, "triplet", 2, 50.0)
    bed = beds / "tiny/seed1"
    (bed / "relax_chunks").mkdir(parents=True)
    (bed / "relaxed.data").write_text(_data_header("20230802"))
    model = resolve_config(smoke, check_engine=False).models["tiny"]
    (bed / "bed_state.json").write_text(json.dumps(
        {"model": "tiny", "seed": 1, "status": "ok", "bed_hash": bed_hash(model), "cpu_s": 6.0}))
    config = {**smoke, "committed_beds": str(beds)}
    out = plan(config, ["study"], results, kept)
    assert ("tiny", "twins", 2) in out.to_make() and ("tiny", "triplet", 2) not in out.to_make()
    assert ("tiny", 1) in out.beds
    this = current_engine().lammps_version
    assert out.other_engine == [
        f"1 committed runs of tiny (first {kept}/tiny/twins/seed2.nc): made by LAMMPS 20230802, "
        f"this is LAMMPS {this}",
        f"1 committed beds of tiny (first {bed}): made by LAMMPS 20230802, this is LAMMPS {this}"]
    assert f"Not restored: {out.other_engine[0]}" in out.markdown()
    # this process on another release: the run made here is not served to it either
    monkeypatch.setattr("intruders.store.engines.running_lammps_version", lambda: "20991231")
    out = plan(config, ["study"], results, kept)
    assert ("tiny", "triplet", 2) in out.to_make() and not out.committed
    assert len(out.other_engine) == 3  # tiny's runs of two releases, its bed


def test_the_default_study_restores_its_committed_runs_on_this_engine(default_config, tmp_path):
    """Every committed run of the main job that a fresh clone may restore is restored here (all
    but the three it draws, which are released), the kernel's too: the engine match keeps them."""
    out = plan(default_config, ["study"], tmp_path / "results")
    runs = out.wanted["study"]
    study = resolve_config(default_config, check_engine=False)
    assert len(runs) == len(study.study_scenes) * len(study.seeds) == len(set(runs))
    assert sum(run in out.committed for run in runs) == len(runs) - len(study.snapshot_runs)
    assert out.other_engine == []


def test_the_default_study_prices_the_beds_its_bed_history_reads(default_config, tmp_path):
    """``--config from_scratch=true``: Snakemake makes the beds the bed history reads, the
    default study's seeds' (a three-seed job's three, though other sections release ten seeds on
    the same beds); the planner prices the same beds, and none while the committed beds hold
    them."""
    default_config = {**default_config, "seeds": 3}  # the quick run: fewer seeds than calibration
    study = resolve_config(default_config, check_engine=False)
    owner = study.models[study.models_in_use[0]].bed_model
    history = study.bed_history_seeds(owner)
    assert history == list(study.seeds)
    others = {seed for model in study.models_released if study.models[model].bed_model == owner
              for _, seed in study.runs_for(model)}
    assert len(others) > len(history)  # other sections release more seeds on these beds
    scratch = plan({**default_config, "from_scratch": True}, (), tmp_path / "results")
    assert sorted(seed for m, seed in scratch.beds if m == owner) == history
    assert plan(default_config, (), tmp_path / "results").beds == {}
    # a study that reads no bed history prices only the beds its runs need
    assert plan({**default_config, "from_scratch": True}, ("stability",),
                tmp_path / "results").beds.keys() == plan(
        default_config, ("stability",), tmp_path / "results").beds.keys()
