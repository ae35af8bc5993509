"""No config string reaches LAMMPS or a path unchecked; bad values stop before the first job.

One test per class of bad input (names, paths, newlines, NaN/inf, cross-key rules, the step bound
in a dry run, YAML syntax and empty files), each asserting the message and that nothing was
written; and a check of every LAMMPS command the smoke and default configs produce.
"""

from __future__ import annotations

import copy
import dataclasses
import shutil
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest
import yaml
from conftest import TINY, config_error

from intruders.config import (
    ConfigFileError,
    read_config_file,
    read_study_config,
    resolve_config,
)
from intruders.kernel import lammps_input as li
from intruders.kernel.simulation import Simulation
from intruders.safety import UnsafeTextError, check_command, lammps_path
from intruders.scenes import expand_scenes
from intruders.simulate.placement import scene_cell_width_m
from intruders.simulate.release import release_run

error_of = config_error


@pytest.mark.parametrize("name", ["a;b", "a/b", "a b", "a\nshell touch x", "..", ".", "-x", ""])
def test_model_names_must_be_names(default_config, name):
    default_config["models"][name] = copy.deepcopy(default_config["models"]["2d"])
    err = error_of(default_config)
    assert err.key == f"models.{name}" and err.value == name and "must match" in str(err)


@pytest.mark.parametrize("name", [".", "..", "a/b", "x;y", "tw ins", "t\nwins"])
def test_scene_names_must_be_names(default_config, name):
    default_config["scenes"][name] = copy.deepcopy(default_config["scenes"]["twins"])
    err = error_of(default_config)
    assert err.key == f"scenes.{name}" and err.value == name


def test_labels_must_be_names_and_distinct(default_config):
    default_config["scenes"]["twins"]["labels"] = ["Near", "Near"]
    err = error_of(default_config)
    assert err.key == "scenes.twins.labels" and "distinct" in str(err)
    default_config["scenes"]["twins"]["labels"] = ["Near", "Far\nshell touch x"]
    err = error_of(default_config)
    assert err.key == "scenes.twins.labels" and err.value == "Far\nshell touch x"


@pytest.mark.parametrize("path", ["results\nshell touch pwned", "res ults", "res$x", "a#b",
                                  "it's", '"q"', "../outside", "results/../../x", ""])
@pytest.mark.parametrize("key", ["results_dir", "committed_runs"])
def test_folders_must_be_safe_paths(default_config, key, path):
    default_config[key] = path
    err = error_of(default_config)
    assert err.key == key and err.value == path


def test_engine_suffix_is_one_lammps_knows(default_config):
    default_config["models"]["2d"]["engine"] = {"suffix": "omp\nshell touch x"}
    err = error_of(default_config)
    assert err.key == "models.2d.engine.suffix"


@pytest.mark.parametrize("where", [
    ("scenes", "single", "x0_m", [0.0, float("nan")]),
    ("scenes", "drop_1x", "height_m", float("nan")),
    ("models", "2d", "contact", {"friction": float("nan")}),
    ("models", "2d", "contact", {"rolling_friction": float("inf")}),
    ("models", "2d", "bed", {"fill_height_m": float("-inf")}),
])
def test_nan_and_inf_are_refused_naming_their_key(default_config, where):
    section, name, key, value = where
    default_config[section][name][key] = value
    err = error_of(default_config)
    assert err.key.startswith(f"{section}.{name}.{key}")
    assert "finite" in str(err) and not np.isfinite(err.value)


@pytest.mark.parametrize("release, key", [
    ({"sample_interval_s": 1.0}, "sample_interval_s"),
    ({"t_min_s": 0.7}, "t_min_s"),
    ({"snapshot_times_s": [0.0, 0.9]}, "snapshot_times_s"),
    ({"max_overlap_fraction": 1.5}, "max_overlap_fraction"),
])
def test_cross_key_rules_of_the_release(default_config, release, key):
    default_config["models"]["2d"]["release"].update(release)
    err = error_of(default_config)
    assert err.key == f"models.2d.release.{key}"


def test_grains_must_fit_between_the_plates(default_config):
    default_config["models"]["slab"]["bed"]["radius_max_m"] = 0.03
    err = error_of(default_config)
    assert err.key == "models.slab.bed.radius_max_m" and "plates" in str(err)


@pytest.mark.parametrize("setting, key", [({"time_step_s": 1e-3}, "time_step_s"),
                                          ({"steps_per_contact": 0.5}, "steps_per_contact")])
def test_step_beyond_the_hard_bound_stops_the_config(default_config, setting, key):
    default_config["models"]["2d"].update(setting)
    err = error_of(default_config)
    assert err.key == f"models.2d.{key}" and "hard bound" in str(err)


def dry_run(root: Path, config: dict, tmp_path: Path, snakemake_cmd, env) -> str:
    bad = tmp_path / "bad.yaml"
    bad.write_text(yaml.safe_dump(config))
    result = subprocess.run(snakemake_cmd + ["-n", "--configfile", str(bad)], cwd=root,
                            capture_output=True, text=True, env=env, timeout=300)
    assert result.returncode != 0
    return result.stdout + result.stderr


def test_dry_run_stops_on_a_step_beyond_the_bound(root, tmp_path, default_config,
                                                  snakemake_cmd, clean_env):
    default_config["models"]["2d"]["steps_per_contact"] = 0.5
    output = dry_run(root, default_config, tmp_path, snakemake_cmd, clean_env)
    assert "models.2d.steps_per_contact = 0.5" in output and "hard bound" in output
    assert "Traceback" not in output and "Job stats" not in output


def test_dry_run_stops_on_a_results_dir_that_would_run_a_command(root, tmp_path,
                                                                 default_config,
                                                                 snakemake_cmd, clean_env):
    canary = tmp_path / "pwned"
    default_config["results_dir"] = f"{tmp_path}/r\nshell touch {canary}"
    output = dry_run(root, default_config, tmp_path, snakemake_cmd, clean_env)
    assert "config error: results_dir = " in output
    assert not canary.exists() and not (tmp_path / "r").exists()


def test_a_note_is_one_line_of_the_log_as_written_and_runs_nothing(tmp_path):
    """A note (progress, a resume) is a comment LAMMPS echoes once; a ``print`` was echoed, then
    printed: each line twice.  Quotes, ``$`` and ``#`` in it are text, not input."""
    log = tmp_path / "note.log"
    text = 'progress release "twins": 0.1 of 1 s ($x # not a variable)'
    with Simulation(log) as sim:
        sim.note(text)
    lines = log.read_text().splitlines()
    assert lines.count(f"# {text}") == 1 and sum(text in line for line in lines) == 1
    assert not any(line.startswith("print") for line in lines)
    assert log.with_suffix(".in").read_text() == f"# {text}\n"


def test_the_engine_refuses_two_commands_in_one(tmp_path):
    canary = tmp_path / "pwned"
    with Simulation(None) as sim, pytest.raises(UnsafeTextError):
        sim.commands([f"print hello\nshell touch {canary}"])
    assert not canary.exists()
    with pytest.raises(UnsafeTextError):
        li.read_bed_commands(li_model(), f"{tmp_path}/bed $x.data")
    for bad in ("a b", "a#b", "a$b", "a'b", "a;b", "a|b", "../x"):
        with pytest.raises(UnsafeTextError):
            lammps_path(bad)


def li_model():
    study = resolve_config(yaml.safe_load(Path(TINY).read_text()), check_engine=False)
    return study.models["tiny"]


@pytest.mark.parametrize("text, where", [("seeds: [1\nstudy: {", "line 2"),
                                         ("- a\n- b\n", "line 1"),
                                         ("", "")])
def test_yaml_errors_name_the_file_and_the_line(tmp_path, text, where):
    path = tmp_path / "config.yaml"
    path.write_text(text)
    with pytest.raises(ConfigFileError) as info:
        read_config_file(path)
    message = str(info.value)
    assert str(path) in message and where in message
    assert ("empty" in message) if not text else True


def test_snakemake_names_the_line_of_a_broken_config_yaml(root, tmp_path, snakemake_cmd,
                                                         clean_env):
    copy_root = tmp_path / "checkout"
    copy_root.mkdir()
    for part in ("Snakefile", "workflow", "src", "profiles"):
        source = root / part
        if source.is_dir():
            shutil.copytree(source, copy_root / part, ignore=shutil.ignore_patterns("__pycache__"))
        else:
            shutil.copy(source, copy_root / part)
    (copy_root / "config.yaml").write_text("seeds: 3\nstudy: {models: [2d]\n")
    result = subprocess.run(snakemake_cmd + ["-n"], cwd=copy_root, capture_output=True,
                            text=True, env=clean_env, timeout=300)
    output = result.stdout + result.stderr
    assert result.returncode != 0
    assert "config.yaml, line 3" in output and "YAML syntax error" in output
    assert not (copy_root / "results").exists()


#: the first words a command of this project may start with: a config string can never start one
COMMAND_WORDS = {
    "units", "dimension", "atom_style", "boundary", "newton", "region", "create_box",
    "read_data", "read_restart", "write_data", "pair_style", "pair_coeff", "neighbor",
    "neigh_modify", "comm_modify", "fix", "unfix", "compute", "variable", "timestep",
    "create_atoms", "set", "group", "delete_atoms", "run", "dump", "dump_modify", "write_dump",
    "thermo", "thermo_style", "thermo_modify", "velocity", "atom_modify", "suffix",
    "partition", "processors", "special_bonds", "print",
    "plugin",  # only ever `plugin load <the package's own kernel>` (engine.kernel: compiled)
}


@pytest.mark.parametrize("config_path", ["config.yaml", TINY])
def test_every_lammps_command_of_the_configs_is_one_safe_line(root, config_path):
    config = read_study_config(root / config_path, root)
    study = resolve_config(config, check_engine=False)
    results = root / "results"
    for name, model in study.models.items():
        path = str(results / name / "beds" / "seed1" / "relaxed.data")
        commands = (li.box_commands(model) + li.interaction_commands(model)
                    + li.read_bed_commands(model, path) + li.write_bed_commands(path)
                    + li.read_restart_commands(model, path) + li.snapshot_commands(path)
                    + li.dump_commands(path, 10)
                    + li.grain_commands(model, 1, np.array([0.01]), np.array([0.02]),
                                        np.array([0.002]),
                                        depths=None if model.dimension == 2 else
                                        np.array([0.02])))
        for scene_name in study.study_scenes[:3]:
            scene = study.scenes[scene_name]
            width = scene_cell_width_m(model, scene)
            centers = [(i.center_x_m, i.center_z_m(0.2)) for i in scene.intruders]
            radii = [i.radius_m for i in scene.intruders]
            commands += li.intruder_commands(model, 100, centers, radii,
                                             [i.mass_kg for i in scene.intruders],
                                             [i.length_m for i in scene.intruders])
            commands += li.guard_commands(model, radii, width)
        for command in commands:
            assert isinstance(command, str)
            check_command(command)
            assert "$" not in command and "#" not in command, command
            assert command.split()[0] in COMMAND_WORDS, command


def test_the_guard_stops_at_the_floor_between_samples(tiny_results, tmp_path):
    """Samples 0.1 s apart, a dense intruder dropped from high: between two samples it reaches
    the floor; the guard stops the run there, not a sample later inside the floor."""
    results, config = tiny_results
    study = resolve_config(config, check_engine=False)
    model = study.models["tiny"]
    model = dataclasses.replace(model, release=dataclasses.replace(
        model.release, sample_interval_s=0.1, t_max_s=0.3, bottom_gap_m=0.01))
    spec = {"kind": "single", "x0_m": 0.06, "height_m": 0.1, "density_factor": 30.0,
            "labels": ["Heavy"], "intruder": {"radius_m": 0.02, "mass_kg": 0.03}}
    scene = expand_scenes("heavy", spec)[0]
    out = tmp_path / "heavy.nc"
    attrs = release_run(model, scene, 1, results / "beds" / "seed1" / "relaxed.data", out,
                        log_path=tmp_path / "heavy.log", restarts=False)
    assert attrs["status"] == "ok" and attrs["stop_reason"] == "bottom"
    import xarray as xr

    with xr.open_dataset(out) as ds:
        t_end = float(ds.time[-1])
        lowest = float(ds.z_m.isel(time=-1).min()) - 0.02  # centre minus radius
    off_grid = t_end - 0.1 * round(t_end / 0.1)
    assert abs(off_grid) > 1e-4, t_end  # stopped between samples (without a guard: at one)
    assert 0.01 - 0.002 < lowest < 0.01  # within 2 mm of the gap, not deeper


#: nine levels of nine aliases: 9^9 values once expanded ("billion laughs")
ALIAS_BOMB = "a0: &a0 [1, 1, 1, 1, 1, 1, 1, 1, 1]\n" + "".join(
    f"a{k}: &a{k} [{', '.join([f'*a{k - 1}'] * 9)}]\n" for k in range(1, 9))


@pytest.mark.parametrize("text, line, words", [
    (ALIAS_BOMB, "line 2", "alias (*a0)"),
    ("seeds: 1\nstudy: {models: [2d]}\nseeds: 2\n", "line 3", "duplicate key 'seeds'"),
    ("scenes:\n  twins: {kind: row, kind: single}\n", "line 2", "duplicate key 'kind'"),
])
def test_aliases_and_duplicate_keys_are_refused_at_their_line(tmp_path, text, line, words):
    path = tmp_path / "config.yaml"
    path.write_text(text)
    with pytest.raises(ConfigFileError) as info:
        read_config_file(path)
    assert str(path) in str(info.value) and line in str(info.value)
    assert words in str(info.value)


@pytest.mark.parametrize("text, words", [(ALIAS_BOMB, "alias (*a0)"),
                                         ("seeds: 1\nseeds: 2\n", "duplicate key 'seeds'")])
def test_a_configfile_with_an_alias_bomb_or_a_duplicate_stops_the_dry_run_at_once(
        root, tmp_path, snakemake_cmd, clean_env, text, words):
    bad = tmp_path / "bad.yaml"
    bad.write_text(text)
    result = subprocess.run(snakemake_cmd + ["-n", "--configfile", str(bad), "--config",
                                             f"results_dir={tmp_path}/r"], cwd=root,
                            capture_output=True, text=True, env=clean_env, timeout=60)
    output = result.stdout + result.stderr
    assert result.returncode != 0
    assert f"{bad}, line " in output and words in output
    assert "Traceback" not in output and not (tmp_path / "r").exists()


@pytest.mark.parametrize("length", [65, 300, 10_000])
def test_names_are_bounded_in_length_naming_the_key(default_config, length):
    name = "x" * length
    default_config["scenes"][name] = copy.deepcopy(default_config["scenes"]["twins"])
    err = error_of(default_config)
    assert err.key == f"scenes.{name}" and f"{length} characters long" in str(err)
    assert len(str(err)) < 400  # the message shows the start of the name, not all of it
    default_config["scenes"].pop(name)
    default_config["models"][name] = copy.deepcopy(default_config["models"]["2d"])
    assert error_of(default_config).key == f"models.{name}"
    default_config["models"].pop(name)
    default_config["scenes"]["twins"]["labels"] = ["Near", name]
    assert error_of(default_config).key == "scenes.twins.labels"


def test_an_intruder_too_large_for_the_cell_is_blamed_on_its_radius(default_config):
    default_config["scenes"]["twins"].setdefault("intruder", {})["radius_m"] = 0.3
    err = error_of(default_config)
    assert err.key == "scenes.twins.intruder.radius_m" and err.value == 0.3


def test_a_sweep_shorter_than_a_sample_names_the_keys_written(default_config):
    base = default_config["stability"]["base_model"]
    default_config["models"][base].setdefault("release", {})["sample_interval_s"] = 0.2
    err = error_of(default_config)
    assert err.key == "stability.t_max_s"
    assert f"models.{base}.release.sample_interval_s = 0.2" in str(err)


def test_a_results_dir_that_is_a_file_stops_with_one_line(root, tmp_path, default_config,
                                                          snakemake_cmd, clean_env):
    a_file = tmp_path / "results"
    a_file.write_text("not a folder")
    default_config["results_dir"] = str(a_file)
    output = dry_run(root, default_config, tmp_path, snakemake_cmd, clean_env)
    assert f"config error: results_dir = '{a_file}': names a file" in output
    assert "Traceback" not in output and "NotADirectoryError" not in output


def test_a_truncated_run_file_is_named_with_what_remakes_it(root, tmp_path, snakemake_cmd,
                                                           clean_env):
    import numpy as np
    import xarray as xr

    run = tmp_path / "r/tiny/runs/twins/seed1.nc"
    run.parent.mkdir(parents=True)
    xr.Dataset({"x_m": ("time", np.arange(1000.0))}).to_netcdf(run)
    whole = run.read_bytes()
    run.write_bytes(whole[: len(whole) // 2])
    result = subprocess.run(snakemake_cmd + ["-n", "--configfile", TINY, "--config",
                                             f"results_dir={tmp_path}/r"], cwd=root,
                            capture_output=True, text=True, env=clean_env, timeout=120)
    output = result.stdout + result.stderr
    assert result.returncode != 0
    assert f"{run}: not a readable netCDF file" in output and f"rm {run}" in output
    assert "Job stats" not in output and run.stat().st_size == len(whole) // 2


def test_the_config_checker_names_the_file_and_line_snakemake_cannot(tmp_path):
    """Snakemake parses a --configfile before the workflow runs and names no line; the project's
    checker does."""
    broken, good = tmp_path / "broken.yaml", tmp_path / "good.yaml"
    broken.write_text("seeds: [1\nstudy: {\n")
    good.write_text(Path(TINY).read_text())
    result = subprocess.run([sys.executable, "-m", "intruders.config", str(broken), str(good)],
                            capture_output=True, text=True, timeout=120)
    assert result.returncode == 1
    assert f"{broken}, line 2" in result.stderr and "YAML syntax error" in result.stderr
    assert f"{good}: ok" in result.stdout
