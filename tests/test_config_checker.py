"""``python -m intruders.config``: the workflow's own schema and checks, one line per fault.

The checker and the Snakefile go through one function (:func:`intruders.config.workflow_config`),
so a file it passes is one the workflow takes; these feed it the schema faults it once passed."""

from __future__ import annotations

import subprocess
import sys
from pathlib import Path

import pytest
import yaml

from intruders.config import ConfigError, check_schema, read_study_config

SMOKE = Path(__file__).resolve().parents[1] / "configs" / "smoke.yaml"


def _faulty(tmp_path: Path) -> dict[str, Path]:
    """The smoke config with an unknown top-level key, and without its scenes."""
    typo = tmp_path / "typo.yaml"
    typo.write_text(SMOKE.read_text() + "seedz: 2\n")
    config = yaml.safe_load(SMOKE.read_text())
    del config["scenes"]
    no_scenes = tmp_path / "no_scenes.yaml"
    no_scenes.write_text(yaml.safe_dump(config))
    return {"typo": typo, "no_scenes": no_scenes}


def _check(*args: str | Path) -> subprocess.CompletedProcess:
    return subprocess.run([sys.executable, "-m", "intruders.config", *map(str, args)],
                          capture_output=True, text=True, timeout=120)


def test_each_schema_fault_fails_with_one_line_naming_the_key(tmp_path):
    files = _faulty(tmp_path)
    result = _check(files["typo"], files["no_scenes"], SMOKE)
    assert result.returncode == 1
    lines = result.stderr.splitlines()
    assert len(lines) == 2, result.stderr
    assert lines[0].startswith(f"{files['typo']}: config error: seedz = 2: unknown key")
    assert "did you mean seeds?" in lines[0]
    assert lines[1].startswith(f"{files['no_scenes']}: config error: scenes = missing:")
    assert result.stdout == f"{SMOKE}: ok\n"


def test_the_workflow_stops_on_the_line_the_checker_prints(root, tmp_path, snakemake_cmd,
                                                          clean_env):
    """The same function behind both: ``snakemake -n`` names the fault in the checker's words
    (not the hundreds of lines of schema ``snakemake.utils.validate`` printed)."""
    typo = _faulty(tmp_path)["typo"]
    line = _check(typo).stderr.strip().removeprefix(f"{typo}: ")
    result = subprocess.run(snakemake_cmd + ["-n", "--configfile", str(typo)], cwd=root,
                            capture_output=True, text=True, env=clean_env, timeout=300)
    output = result.stdout + result.stderr
    assert result.returncode != 0 and line in output.splitlines()
    assert "Failed validating" not in output and "Job stats" not in output


def test_help_is_help_not_a_file_name():
    result = _check("--help")
    assert result.returncode == 0 and result.stdout.startswith("usage: python -m intruders.config")
    assert "--help: ok" not in result.stdout and not result.stderr


@pytest.mark.parametrize(("edit", "key", "value", "reason"), [
    (lambda c: c["stability"].update(also=[{"base_model": "tiny", "youngs_modulus_Pa": [1.0],
                                            "steps_per_contact": [1, 2], "oops": 1}]),
     "stability.also[0].oops", 1, "unknown key"),
    (lambda c: c.update(seeds="three"), "seeds", "three",
     "N (seeds 1..N, N at most 1 000) or a list of distinct seeds"),
    (lambda c: c["stability"].update(t_max_s="often"), "stability.t_max_s", "often",
     "is not of type 'number'"),
    (lambda c: c["ladder"].pop("reference"), "ladder.reference", None, "ladder needs it"),
])
def test_a_fault_deep_in_the_config_is_named_by_its_dotted_key(root, edit, key, value, reason):
    config = read_study_config(SMOKE, root)
    edit(config)
    with pytest.raises(ConfigError) as info:
        check_schema(config, root)
    assert info.value.key == key and reason in info.value.reason
    if value is not None:
        assert info.value.value == value
