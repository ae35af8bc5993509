"""Bad input stops the study before any job, with one error naming the key and the value."""

from __future__ import annotations

import subprocess
from pathlib import Path

import pytest
import yaml
from conftest import config_error

from intruders.config import ConfigError, parse_seeds, resolve_config

error_of = config_error


def test_default_config_is_valid(default_config):
    study = resolve_config(default_config)
    assert "2d" in study.models
    assert {"single_x0_0cm", "single_x0_4cm", "single_x0_11.25cm", "twins", "rigid_twin",
            "quartet_horizontal", "quartet_vertical", "drop_1x", "drop_4x"} <= set(
        study.study_scenes)
    assert study.seeds == tuple(range(1, default_config["seeds"] + 1))


def test_unknown_scene_kind(default_config):
    default_config["scenes"]["twins"]["kind"] = "triangle"
    err = error_of(default_config)
    assert err.key == "scenes.twins.kind" and err.value == "triangle"
    assert "unknown scene kind" in str(err)


def test_intruders_overlapping_each_other(default_config):
    default_config["scenes"]["pair"] = {"kind": "custom", "intruders": [
        {"label": "A", "x0_m": 0.0}, {"label": "B", "x0_m": 0.03}]}
    default_config["study"]["scenes"].append("pair")
    err = error_of(default_config)
    assert err.key == "scenes.pair" and "A and B overlap" in str(err)


def test_intruder_crossing_the_wall(default_config):
    default_config["scenes"]["single"]["x0_m"] = [-0.01]
    err = error_of(default_config)
    assert err.key == "scenes.single_x0_-1cm.x0_m" and err.value == -0.01
    assert "cross the wall" in str(err)


def test_intruder_outside_the_container(default_config):
    default_config["scenes"]["single"]["x0_m"] = [0.45]
    err = error_of(default_config)
    assert err.value == 0.45 and "outside" in str(err)


def test_intruder_above_the_container(default_config):
    default_config["scenes"]["single"]["height_m"] = 0.5
    err = error_of(default_config)
    assert err.key.endswith("height_m") and err.value == 0.5


@pytest.mark.parametrize("key", ["radius_m", "mass_kg"])
def test_non_positive_intruder_property(default_config, key):
    default_config["scenes"]["twins"]["intruder"] = {key: 0.0}
    err = error_of(default_config)
    assert err.key == f"scenes.twins.intruder.{key}" and err.value == 0.0


@pytest.mark.parametrize(("section", "key"), [("bed", "density_kg_m3"), ("bed", "radius_min_m"),
                                              (None, "time_step_s"),
                                              ("contact", "youngs_modulus_Pa")])
def test_non_positive_model_value(default_config, section, key):
    target = default_config["models"]["2d"]
    if section:
        target = target.setdefault(section, {})
    target[key] = -1.0
    err = error_of(default_config)
    assert err.key == f"models.2d.{section + '.' if section else ''}{key}" and err.value == -1.0


def test_a_rolling_coefficient_without_its_spring_is_refused(default_config):
    """`rolling sds` with no stiffness exerts no torque: the coefficient would change nothing
    (a 3D rung so configured gave its base's runs to the last digit)."""
    contact = default_config["models"]["2d"].setdefault("contact", {})
    contact.update(rolling_friction=0.1, rolling_stiffness_N_m=0.0)
    err = error_of(default_config)
    assert err.key == "models.2d.contact.rolling_stiffness_N_m" and err.value == 0.0
    assert "no torque" in str(err)
    contact.update(rolling_stiffness_N_m=-5.0)
    assert error_of(default_config).key == "models.2d.contact.rolling_stiffness_N_m"


@pytest.mark.parametrize("seeds", [0, -3, [1, 0], [1, 1.5], "three", [2, 2], True])
def test_seeds_must_be_positive_integers(seeds):
    with pytest.raises(ConfigError) as info:
        parse_seeds(seeds)
    assert info.value.key == "seeds"


def test_seed_count_gives_seeds_one_to_n():
    assert parse_seeds(3) == (1, 2, 3)
    assert parse_seeds([7, 2]) == (7, 2)


def test_style_missing_from_the_installed_engine(default_config):
    default_config["models"]["2d"]["engine"] = {"suffix": "gpu"}
    err = error_of(default_config, check_engine=True)
    assert err.key == "models.2d.engine.suffix" and err.value == "gpu"
    assert "granular/gpu" in str(err)


def test_extends_unknown_model(default_config):
    default_config["models"]["2dn_truncated"]["extends"] = "nope"
    err = error_of(default_config)
    assert err.key == "models.2dn_truncated.extends" and err.value == "nope"


def test_extends_merges_parent_values(default_config):
    study = resolve_config(default_config, check_engine=False)
    narrow = study.models["2dn"]
    assert narrow.container.width_m == 0.25
    assert narrow.container.height_m == study.models["2d"].container.height_m


def failed_dry_run(root, tmp_path, config: dict, snakemake_cmd, env) -> str:
    """`snakemake -n` on ``config`` written to a file: it must fail; its output."""
    bad = tmp_path / "bad.yaml"
    bad.write_text(yaml.safe_dump(config))
    result = subprocess.run(
        snakemake_cmd + ["-n", "--configfile", str(bad), "--config", f"results_dir={tmp_path}"],
        cwd=root, capture_output=True, text=True, env=env, timeout=300)
    assert result.returncode != 0
    return result.stdout + result.stderr


def test_bad_config_stops_snakemake_before_any_job(root, tmp_path, default_config, snakemake_cmd,
                                                    clean_env):
    default_config["scenes"]["twins"]["x0_m"] = -0.02
    output = failed_dry_run(root, tmp_path, default_config, snakemake_cmd, clean_env)
    assert "scenes.twins.x0_m = -0.02" in output
    assert "Job stats" not in output


def test_schema_rejects_unknown_keys_naming_them(root, tmp_path, default_config, snakemake_cmd,
                                                 clean_env):
    default_config["models"]["2d"]["time_stp_s"] = 1e-6
    bad = tmp_path / "bad.yaml"
    bad.write_text(yaml.safe_dump(default_config))
    result = subprocess.run(snakemake_cmd + ["-n", "--configfile", str(bad)], cwd=root,
                            capture_output=True, text=True, env=clean_env, timeout=300)
    assert result.returncode != 0
    assert "time_stp_s" in result.stdout + result.stderr


def test_restart_interval_is_checked_and_kept_out_of_every_hash(root, default_config):
    import dataclasses

    import jsonschema

    from intruders.models import model_identity

    name = next(iter(default_config["models"]))
    study = resolve_config(default_config, check_engine=False)
    assert study.models[name].restart.interval_s == 0.05  # the default
    other = dataclasses.replace(study.models[name], restart=dataclasses.replace(
        study.models[name].restart, interval_s=None))
    assert model_identity(other) == model_identity(study.models[name])
    default_config["models"][name]["restart"] = {"interval_s": -1.0}
    err = error_of(default_config)
    assert err.key == f"models.{name}.restart.interval_s" and err.value == -1.0
    schema = yaml.safe_load((root / "workflow/schemas/config.schema.yaml").read_text())
    default_config["models"][name]["restart"] = {"interval_s": "often"}
    with pytest.raises(jsonschema.ValidationError):
        jsonschema.validate(default_config, schema)


@pytest.mark.parametrize(("key", "value"), [
    ("method", "rain"), ("fall_youngs_modulus_Pa", -5.0e6), ("fall_youngs_modulus_Pa", 0.0),
    ("fall_friction", -0.1), ("fall_damping_time_s", -0.1), ("fall_damping_time_s", 0.0),
    ("fall_max_s", 0.0), ("fall_rest_rms_speed_m_s", -0.02), ("lattice_gap_m", -1.0e-4)])
def test_bad_lattice_bed_key_is_named(default_config, key, value):
    default_config["models"]["slab"]["bed"][key] = value
    err = error_of(default_config)
    # slab_coarse extends slab: the first model checked that carries the value is named
    assert err.key == f"models.slab.bed.{key}" and err.value == value


def test_lattice_bed_is_3d_only(default_config):
    default_config["models"]["2d"]["bed"]["method"] = "lattice"
    err = error_of(default_config)
    assert err.key == "models.2d.bed.method" and err.value == "lattice"


def test_container_too_low_for_the_loose_lattice(default_config):
    default_config["models"]["slab"]["container"]["height_m"] = 0.6
    err = error_of(default_config)
    assert err.key == "models.slab.container.height_m" and "loose lattice" in err.reason


def test_bad_lattice_key_stops_snakemake_before_any_job(root, tmp_path, default_config,
                                                        snakemake_cmd, clean_env):
    default_config["models"]["slab"]["bed"]["fall_youngs_modulus_Pa"] = -1.0
    output = failed_dry_run(root, tmp_path, default_config, snakemake_cmd, clean_env)
    assert "fall_youngs_modulus_Pa" in output and "-1" in output
    assert "Job stats" not in output


def test_the_model_catalogue_is_merged_and_each_model_says_what_it_is(root, tmp_path):
    from intruders.config import merge_model_files, read_config_file, read_study_config

    config = read_config_file(root / "config.yaml")
    assert "models" not in config and config["model_files"]  # config.yaml says what to run
    merged = read_study_config(root / "config.yaml", root)
    assert "model_files" not in merged and {"2d", "2dn", "slab", "paper"} <= set(merged["models"])
    for name, spec in merged["models"].items():
        assert isinstance(spec.get("description"), str) and spec["description"], name
    (tmp_path / "a.yaml").write_text("m1: {dimension: 2}\n")
    (tmp_path / "b.yaml").write_text("m1: {dimension: 3}\n")
    with pytest.raises(ConfigError) as info:
        merge_model_files({"model_files": ["a.yaml", "b.yaml"]}, tmp_path)
    assert info.value.key == "models.m1" and "already defined in a.yaml" in str(info.value)
    # a model of the config itself is merged over the catalogue's, key by key
    over = merge_model_files({"model_files": ["a.yaml"], "models": {"m1": {"time_step_s": 1e-6}}},
                             tmp_path)
    assert over["models"]["m1"] == {"dimension": 2, "time_step_s": 1e-6}


def test_a_test_config_stands_alone(root, snakemake_cmd, clean_env, tmp_path):
    """The smoke study is not an overlay of config.yaml: its ladder measures its rungs against
    its own reference, never the committed 2D reference dataset."""
    result = subprocess.run(
        snakemake_cmd + ["-n", "--configfile", "configs/smoke.yaml", "--config",
                         f"results_dir={tmp_path}", "--", "ladder"],
        cwd=root, capture_output=True, text=True, env=clean_env, timeout=300)
    assert result.returncode == 0, result.stderr[-3000:]
    assert "2d_ref_roll2_mu0p8" not in result.stdout + result.stderr
    assert "tiny_ref" in result.stdout


def test_the_configuration_reference_is_current_and_says_what_every_key_means():
    from intruders.config import reference as config_reference

    text = config_reference.render()
    assert config_reference.PAGE.read_text() == text, \
        "docs/configuration.md is stale: run python -m intruders.config.reference"
    assert config_reference.main(["--check"]) == 0
    rows = [line for line in text.splitlines() if line.startswith("| `") and line.count("|") == 5]
    assert rows and all(line.rstrip(" |").split("|")[-1].strip() for line in rows), \
        "a model key without a meaning: give its field a #: comment in intruders.models"


def test_a_shell_the_smallest_grains_slip_through_is_named(default_config):
    from intruders.kernel.clumps import largest_shell_spacing_m

    widest = largest_shell_spacing_m(default_config["models"]["slab"]["bed"]["radius_min_m"])
    default_config["models"]["slab"]["shell"]["lattice_spacing_m"] = widest * 1.01
    err = error_of(default_config)
    assert err.key == "models.slab.shell.lattice_spacing_m" and "slip through" in err.reason
    default_config["models"]["slab"]["shell"]["lattice_spacing_m"] = widest * 0.99
    resolve_config(default_config)  # rougher than the paper's shell, but it holds every grain


@pytest.mark.parametrize("name", sorted(
    p.name for p in (Path(__file__).resolve().parents[1] / "configs").glob("*.yaml")))
def test_every_shipped_config_resolves(root, name):
    """Each standalone config in configs/ (the smoke study, the screens) loads and checks as the
    workflow would: a typo in one is caught here, not after its runs were planned."""
    from intruders.config import read_study_config

    study = resolve_config(read_study_config(root / "configs" / name, root), check_engine=False)
    assert study.models and study.scenes
