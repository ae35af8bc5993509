"""The cluster side without a cluster: profiles, what the LAMMPS jobs ask for, when a job
re-launches itself on several MPI ranks, and the conda environments the rules name."""

from __future__ import annotations

import re
import shutil
import subprocess
import sys
from pathlib import Path
from types import SimpleNamespace

import pytest
import xarray as xr
import yaml

from intruders.config import resolve_config
from intruders.kernel import parallel
from intruders.schedule.cluster import MEASURED_MARGIN, Sizing, job_size


@pytest.fixture()
def sizing(default_config, tmp_path):
    default_config["results_dir"] = str(tmp_path)
    return Sizing.from_config(resolve_config(default_config, check_engine=False), default_config)


def test_2d_models_run_on_one_rank_and_the_3d_ones_ask_srun(sizing):
    two_d = sizing.resources("release", "2d", "twins")
    assert two_d["tasks"] == 1 and two_d["mpi"] == ""
    for model in ("slab", "paper"):
        res = sizing.resources("release", model, "twins")
        assert res["tasks"] > 1 and res["mpi"] == "srun", (model, res)
    # the paper's model is the largest: most ranks, most time and memory
    paper, slab = (sizing.resources("release", m, "twins") for m in ("paper", "slab"))
    assert paper["tasks"] > slab["tasks"]
    assert paper["mem_mb"] > slab["mem_mb"] > two_d["mem_mb"]
    # the ranks split the width: where the particles alone would ask for hundreds of ranks, the
    # slices stop at four largest grain diameters (not narrower, and not much wider: 4-8)
    many = Sizing(sizing.study, sizing.results, particles_per_task=100)
    for model in ("slab", "paper", "slab_coarse"):
        m = sizing.study.models[model]
        diameters = m.container.width_m / many.tasks(model) / (2 * m.bed.radius_max_m)
        assert 4 <= diameters < 8, (model, diameters)


def test_a_rules_resources_are_its_jobs_sizes_at_each_attempt(sizing):
    class Wildcards(dict):  # as Snakemake hands them: by attribute and by .get
        __getattr__ = dict.__getitem__

    wildcards = Wildcards(model="2d", scene="twins", seed="1")
    resources = sizing.rule_resources("release")
    assert set(resources) == {"tasks", "mpi", "runtime", "mem_mb"}
    for attempt in (1, 2):
        expected = sizing.resources("release", "2d", "twins", attempt)
        assert {key: f(wildcards, attempt) for key, f in resources.items()} == expected


def test_config_names_a_models_ranks_and_retries_ask_for_more(default_config, tmp_path):
    default_config["cluster"] = {"tasks": {"2d": "3", "paper": 16}}  # --config hands strings
    study = resolve_config(default_config, check_engine=False)
    sizing = Sizing.from_config(study, default_config)
    assert sizing.tasks("2d") == 3 and sizing.tasks("paper") == 16
    first, second = (sizing.resources("relax", "paper", attempt=a) for a in (1, 2))
    assert second["runtime"] == 2 * first["runtime"] and second["mem_mb"] == 2 * first["mem_mb"]


def test_measured_benchmarks_size_the_job(sizing, tmp_path):
    estimate = sizing.resources("release", "2d", "twins")
    bench = tmp_path / "benchmarks/2d/release/twins"
    bench.mkdir(parents=True)
    (bench / "seed1.tsv").write_text("s\th:m:s\tmax_rss\n3000.0\t0:50:00\t5000.0\n")
    measured = sizing.resources("release", "2d", "twins")
    assert measured["runtime"] == round(MEASURED_MARGIN * 3000 / 60) + 5
    assert measured["mem_mb"] == MEASURED_MARGIN * 5000
    assert measured["runtime"] > estimate["runtime"]
    # another scene of the model without files of its own takes the model's
    assert sizing.resources("release", "2d", "single_x0_0cm")["runtime"] == measured["runtime"]


def test_release_steps_follow_the_model(sizing):
    model = sizing.study.models["paper"]
    job = job_size("release", model, sizing.study.scenes["twins"])
    assert job.steps == model.steps(model.release.t_max_s)
    # the 3D twins are two clumps of thousands of 1 mm spheres on top of the grains
    assert job.particles > model.target_grain_count() + 20_000


@pytest.mark.parametrize("resources, env, serial", [
    ({"tasks": 1, "mpi": ""}, {}, True),
    ({"tasks": 4, "mpi": ""}, {}, True),
    ({"tasks": 4, "mpi": "srun"}, {}, True),  # srun outside an allocation: a laptop
    ({"tasks": 4, "mpi": "srun"}, {"SLURM_JOB_ID": "7"}, False),
    ({"tasks": 4, "mpi": "srun"}, {"SLURM_JOB_ID": "7", parallel.CHILD_ENV: "1"}, True),
    ({"tasks": 2, "mpi": "mpiexec"}, {}, False),  # the mpich wheel's, beside the interpreter
    ({"tasks": 2, "mpi": "no-such-launcher"}, {}, True),
])
def test_a_job_relaunches_itself_only_where_it_can(resources, env, serial, monkeypatch, tmp_path):
    for name in ("SLURM_JOB_ID", parallel.CHILD_ENV):
        monkeypatch.delenv(name, raising=False)
    for name, value in env.items():
        monkeypatch.setenv(name, value)
    fake_srun = tmp_path / "srun"
    fake_srun.write_text("#!/bin/sh\n")
    fake_srun.chmod(0o755)
    monkeypatch.setenv("PATH", f"{tmp_path}:/usr/bin:/bin")
    command = parallel.launch_command(SimpleNamespace(**resources), "/x/script.py")
    if serial:
        assert command is None
    else:
        assert command[1:3] == ["-n", str(resources["tasks"])] and command[-1] == "/x/script.py"
        assert Path(command[0]).name == resources["mpi"]


def test_one_process_is_rank_0_of_1():
    assert parallel.is_root() and parallel.size() == 1
    assert parallel.any_rank(True) and not parallel.any_rank(False)
    assert parallel.total(2.5) == 2.5


def test_profiles_check_status_without_accounting_and_keep_going(root):
    slurm = yaml.safe_load((root / "profiles/slurm/config.yaml").read_text())
    assert slurm["executor"] == "slurm"
    assert slurm["slurm-status-command"] == "squeue" and slurm["slurm-no-account"] is True
    assert slurm["retries"] >= 1 and slurm["keep-going"] is True
    assert {"runtime", "mem_mb", "cpus_per_task"} <= set(slurm["default-resources"])
    # the workflow profile is applied on top of any --profile: it must not undo the cluster's
    default = yaml.safe_load((root / "profiles/default/config.yaml").read_text())
    clash = {k for k in default if k in slurm and default[k] != slurm[k]}
    assert not clash and "default-resources" not in default and "executor" not in default


def test_every_rule_with_a_script_names_a_conda_environment(root):
    for path in (root / "workflow/rules").glob("*.smk"):
        for block in re.split(r"(?m)^(?=(?:rule|checkpoint) )", path.read_text())[1:]:
            name = block.split(":")[0].split()[1]
            if "    script:" in block:
                env = re.search(r'    conda:\n\s+"([^"]+)"', block)
                assert env, f"{path.name}: {name} has no conda: directive"
                spec = yaml.safe_load((path.parent / env.group(1)).read_text())
                assert spec["channels"][0] == "conda-forge"
                assert not any(isinstance(d, dict) for d in spec["dependencies"]), "no pip"
    lammps = yaml.safe_load((root / "envs/lammps.yaml").read_text())["dependencies"]
    assert any(str(d).startswith("lammps") for d in lammps)


def test_snakemake_lint_finds_no_rule_without_an_environment(root, snakemake_cmd, clean_env):
    """No conda here, so `--sdm conda` itself cannot run (its dry run already calls conda): the
    linter checks that every rule that runs code names an environment."""
    result = subprocess.run(snakemake_cmd + ["--lint"], cwd=root, capture_output=True, text=True,
                            env=clean_env, timeout=300)
    lints = result.stdout + result.stderr
    assert "Specify a conda environment or container" not in lints
    assert result.returncode == 0, lints[-3000:]


def test_a_release_on_two_ranks_writes_once_from_rank_0(tiny_results, tmp_path, clean_env):
    """The MPI path without SLURM: mpiexec (the mpich wheel's) runs a short tiny release on two
    ranks; rank 0 alone writes the netCDF and the LAMMPS input, the run records both ranks."""
    out, config = tiny_results
    mpiexec = shutil.which("mpiexec", path=str(Path(sys.executable).parent))
    if mpiexec is None:
        pytest.skip("no mpiexec beside this interpreter")
    config_file = tmp_path / "config.yaml"
    config_file.write_text(yaml.safe_dump(config))
    code = f"""
import dataclasses, yaml
from intruders.config import resolve_config
from intruders.simulate.release import release_run
study = resolve_config(yaml.safe_load(open({str(config_file)!r})), check_engine=False)
model = study.models["tiny"]
model = dataclasses.replace(model, release=dataclasses.replace(model.release, t_max_s=0.02))
release_run(model, study.scenes["twins"], 1, {str(out / "beds/seed1/relaxed.data")!r},
            {str(tmp_path / "run.nc")!r}, log_path={str(tmp_path / "run.log")!r})
"""
    result = subprocess.run([mpiexec, "-n", "2", sys.executable, "-c", code], cwd=tmp_path,
                            capture_output=True, text=True, env=clean_env, timeout=300)
    assert result.returncode == 0, result.stderr[-3000:]
    ds = xr.open_dataset(tmp_path / "run.nc")
    assert ds.attrs["status"] == "ok" and ds.attrs["mpi_tasks"] == 2
    assert re.search(r"(1 by 2|2 by 1) by 1 MPI processor grid", (tmp_path / "run.log").read_text())
    # one of each, no temporary left over by either rank
    assert sorted(p.name for p in tmp_path.iterdir()) == ["config.yaml", "run.in", "run.log",
                                                          "run.nc"]
