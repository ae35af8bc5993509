"""Where results may go, what a seed and a count may be, what a config file may hold and how the
command line's config is read: each refused before any job, in one line naming the key."""

from __future__ import annotations

import copy
import subprocess
import sys
from pathlib import Path

import jsonschema
import pytest
import yaml
from conftest import TINY, config_error

from intruders.config import (
    ConfigError,
    numbers_from_command_line,
    parse_seeds,
    read_config_file,
    read_study_config,
    resolve_config,
    schema_error_line,
)
from intruders.models import (
    MAX_POUR_BATCHES,
    MAX_RELAX_CHUNKS,
    MAX_SEED,
    MAX_SEED_COUNT,
    resolve_model_dict,
)
from intruders.safety import UnsafeTextError, lammps_path, results_dir_problem

error_of = config_error


def dry_run(root: Path, snakemake_cmd: list[str], env: dict, *words: str) -> str:
    """A dry run of the smoke study with these words added; its output."""
    result = subprocess.run(snakemake_cmd + ["-n", "--configfile", TINY, *words], cwd=root,
                            capture_output=True, text=True, env=env, timeout=300)
    return f"rc={result.returncode}\n{result.stdout}{result.stderr}"


@pytest.mark.parametrize("folder", ["/", "/etc", "/usr/local/r", "/lib64/r", "/var/lib/r",
                                    "/proc/r", "/boot", "/sys/kernel"])
def test_results_dir_in_a_system_folder_is_refused_naming_it(default_config, folder):
    default_config["results_dir"] = folder
    err = error_of(default_config)
    assert err.key == "results_dir" and err.value == folder
    assert "system folder" in err.reason


@pytest.mark.parametrize("folder", ["/var/tmp/intruders", "/library/r", "/root/scratch/r"])
def test_results_dir_outside_the_checkout_is_fine(folder):
    assert results_dir_problem(folder) is None


def test_results_dir_is_resolved_through_links_and_a_dangling_one_is_refused(
        default_config, tmp_path, monkeypatch):
    (tmp_path / "to_etc").symlink_to("/etc")
    (tmp_path / "nowhere").symlink_to(tmp_path / "gone")
    (tmp_path / "scratch").mkdir()
    (tmp_path / "to_scratch").symlink_to(tmp_path / "scratch")
    default_config["results_dir"] = str(tmp_path / "to_etc" / "r")
    assert "(it resolves to /etc/r)" in error_of(default_config).reason
    default_config["results_dir"] = str(tmp_path / "nowhere" / "r")
    err = error_of(default_config)
    assert f"{tmp_path / 'nowhere'} is a link to {tmp_path / 'gone'}, which does not exist" in (
        err.reason)
    default_config["results_dir"] = str(tmp_path / "to_scratch" / "r")  # a scratch: fine
    resolve_config(default_config, check_engine=False)
    # the default results/ itself a link into a system folder
    monkeypatch.chdir(tmp_path)
    Path("results").symlink_to("/etc")
    default_config.pop("results_dir")
    err = error_of(default_config)
    assert err.key == "results_dir" and err.value == "results" and "/etc" in err.reason


def test_a_dry_run_into_a_system_folder_stops_before_any_job(root, tmp_path, snakemake_cmd,
                                                              clean_env):
    (tmp_path / "r").symlink_to("/etc")
    for value in ("/etc", str(tmp_path / "r")):
        output = dry_run(root, snakemake_cmd, clean_env, "--config", f"results_dir={value}")
        assert output.startswith("rc=1")
        assert f"config error: results_dir = '{value}': lies in the system folder /etc" in output
        assert "Traceback" not in output and "Job stats" not in output


def test_seeds_are_bounded_by_what_every_stage_takes():
    assert parse_seeds([MAX_SEED]) == (MAX_SEED,)
    with pytest.raises(ConfigError, match="fix langevin") as info:
        parse_seeds([3, MAX_SEED + 1])
    assert info.value.value == MAX_SEED + 1 and "at most 900 000 000" in str(info.value)
    with pytest.raises(ConfigError, match="a count of seeds"):
        parse_seeds(MAX_SEED_COUNT + 1)
    with pytest.raises(ConfigError, match="fix langevin"):
        parse_seeds([2 ** 64])


@pytest.mark.parametrize(("where", "most"), [("relax.max_chunks", MAX_RELAX_CHUNKS),
                                             ("bed.max_batches", MAX_POUR_BATCHES)])
def test_counts_are_bounded_by_what_a_run_can_finish(default_config, where, most):
    section, key = where.split(".")
    default_config["models"]["2d"].setdefault(section, {})[key] = most
    resolve_config(default_config, check_engine=False)
    default_config["models"]["2d"][section][key] = most + 1
    err = error_of(default_config)
    assert err.key == f"models.2d.{where}" and f"from 1 to {most}" in err.reason


def test_the_schema_bounds_are_the_packages(root):
    schema = read_config_file(root / "workflow/schemas/config.schema.yaml")
    definitions = schema["definitions"]
    assert definitions["seed"]["maximum"] == MAX_SEED
    assert definitions["seed_count"]["maximum"] == MAX_SEED_COUNT
    model = schema["properties"]["models"]["additionalProperties"]["properties"]
    assert model["relax"]["properties"]["max_chunks"]["maximum"] == MAX_RELAX_CHUNKS
    assert model["bed"]["properties"]["max_batches"]["maximum"] == MAX_POUR_BATCHES


def test_a_schema_failure_is_one_line_naming_the_key_and_the_reason(root, default_config):
    schema = yaml.safe_load((root / "workflow/schemas/config.schema.yaml").read_text())
    default_config["models"]["2d"]["relax"]["max_chunks"] = 10 ** 9
    error = next(jsonschema.Draft202012Validator(schema).iter_errors(default_config))
    line = schema_error_line(error)
    assert "\n" not in line
    assert line.startswith("config error: models.2d.relax.max_chunks = 1000000000: is greater "
                           "than the maximum of 1000 (at most 1 000: past what one job can ")


def test_a_dry_run_with_a_seed_past_the_engine_stops_in_one_line(root, snakemake_cmd,
                                                                 clean_env):
    output = dry_run(root, snakemake_cmd, clean_env, "--config", f"seeds={2 ** 64}")
    assert output.startswith("rc=1")
    assert f"config error: seeds = {2 ** 64}: does not fit the schema: N (seeds 1..N" in output
    assert "900 000 000 (LAMMPS's fix langevin refuses larger seeds" in output
    assert "Traceback" not in output and "Failed validating" not in output


def test_command_line_lists_of_numbers_are_numbers():
    config = {"seeds": ["3", "7"], "models": {"tiny": {"relax": {"chunk_s": 0.05,
                                                                 "max_chunks": "5"}}},
              "study": {"models": ["2d"]}}
    given = {"seeds": ["3", "7"], "models": {"tiny": {"relax": {"max_chunks": "5"}}},
             "study": {"models": ["2d"]}}
    read = numbers_from_command_line(config, given)
    assert read["seeds"] == [3, 7]
    assert read["models"]["tiny"]["relax"] == {"chunk_s": 0.05, "max_chunks": 5}
    assert read["study"] == {"models": ["2d"]}  # a name stays a name


def test_a_dry_run_takes_the_seed_list_config_yaml_documents(root, snakemake_cmd, clean_env,
                                                              tmp_path):
    output = dry_run(root, snakemake_cmd, clean_env, "--config", "seeds=[3, 7]",
                     f"results_dir={tmp_path}")
    assert output.startswith("rc=0"), output[-2000:]
    assert f"{tmp_path}/tiny/runs/twins/seed7.nc" in output
    assert f"{tmp_path}/tiny/runs/twins/seed1.nc" not in output


def test_a_config_file_that_is_a_yte_template_is_refused_by_the_projects_readers(tmp_path):
    canary = tmp_path / "ran"
    template = tmp_path / "template.yaml"
    template.write_text(f"__use_yte__: true\nseeds: ?__import__('os').system('touch {canary}')"
                        "+1\n" + Path(TINY).read_text().replace("seeds: 1\n", ""))
    with pytest.raises(ConfigError, match="__use_yte__ makes Snakemake render the file"):
        read_study_config(template)
    checked = subprocess.run([sys.executable, "-m", "intruders.config", str(template)],
                             capture_output=True, text=True, timeout=120)
    assert checked.returncode == 1
    assert f"config error: {template}: refused: __use_yte__" in checked.stderr
    assert not canary.exists()


def test_snakemake_runs_a_template_before_the_workflow_which_then_refuses_it(
        root, tmp_path, snakemake_cmd, clean_env):
    """The trust model docs/configuration.md states: Snakemake renders a config file's YTE
    template (its Python runs) before the Snakefile, which can only refuse it afterwards."""
    canary = tmp_path / "ran"
    template = tmp_path / "template.yaml"
    template.write_text(f"__use_yte__: true\nseeds: ?__import__('os').system('touch {canary}')"
                        "+1\n" + Path(TINY).read_text().replace("seeds: 1\n", ""))
    output = dry_run(root, snakemake_cmd, clean_env, "--configfile", str(template))
    assert output.startswith("rc=1") and "Job stats" not in output
    assert f"config error: {template}: refused: __use_yte__" in output
    assert canary.exists()  # what no reader of the project can prevent: the docs say so


def test_a_refused_name_is_printed_as_ascii_writes_it(default_config):
    look_alike = "tw\u0456ns"  # a Cyrillic i: reads as "twins"
    default_config["models"][look_alike + ";"] = copy.deepcopy(default_config["models"]["2d"])
    message = str(error_of(default_config))
    assert "tw\\u0456ns;" in message and look_alike not in message
    with pytest.raises(UnsafeTextError, match=r"tw\\u0456ns"):
        lammps_path(f"/tmp/{look_alike} x")


def test_an_extends_chain_merges_each_model_once(monkeypatch):
    """Resolving a catalogue costs its size: a 5 000-deep chain took minutes when every model
    walked and merged its whole chain again."""
    import intruders.models as models_module

    depth = 5000
    catalogue = {"m0": {"dimension": 2, "relax": {"chunk_s": 0.05}}}
    catalogue |= {f"m{i}": {"extends": f"m{i - 1}", "relax": {"max_chunks": i}}
                  for i in range(1, depth)}
    merges = []
    merge = models_module.deep_merge
    monkeypatch.setattr(models_module, "deep_merge", lambda a, b: merges.append(1) or merge(a, b))
    resolved: dict = {}
    for name in catalogue:
        resolve_model_dict(name, catalogue, resolved)
    assert len(merges) <= 2 * depth  # a model and its one nested section; was ~depth**2
    assert resolved[f"m{depth - 1}"] == {"dimension": 2, "relax": {"chunk_s": 0.05,
                                                                  "max_chunks": depth - 1}}
    with pytest.raises(ValueError, match="cycle"):
        resolve_model_dict("a", {"a": {"extends": "b"}, "b": {"extends": "a"}})
