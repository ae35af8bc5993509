"""Tooling stays clean: Snakemake's linter and snakefmt accept the workflow, and its HTML
report holds the figures and the claims table (seconds each)."""

from __future__ import annotations

import base64
import subprocess
import sys
from pathlib import Path


def test_snakemake_lint_is_clean(root, snakemake_cmd, clean_env):
    for extra in ([], ["--configfile", "configs/smoke.yaml"]):
        result = subprocess.run(snakemake_cmd + ["--lint", *extra], cwd=root, capture_output=True,
                                text=True, env=clean_env, timeout=120)
        assert result.returncode == 0, result.stdout[-3000:] + result.stderr[-3000:]


def test_rule_files_are_snakefmt_formatted(root):
    snakefmt = Path(sys.executable).with_name("snakefmt")
    result = subprocess.run([str(snakefmt), "--check", "Snakefile", "workflow/rules"], cwd=root,
                            capture_output=True, text=True, timeout=120)
    assert result.returncode == 0, result.stderr[-3000:]


def test_snakemake_report_holds_the_figures_and_the_claims_table(smoke_report):
    html = smoke_report.read_text()
    for name in ("fig3_trajectories.png", "fig4_dx.png", "fig5_dz.png", "fig8_dtheta.png",
                 "x0_sweep.png", "snapshots_twins.png", "figS1_bed.png"):
        assert name in html, name
    start = html.index("data:text/html;charset=utf8;filename=claims.html;base64,")
    encoded = html[start:].split(",", 1)[1].split('"', 1)[0]
    claims = base64.b64decode(encoded).decode()
    # a header and twelve claims; the smoke study's one seed decides none of them
    assert claims.count("<tr>") == 13 and "<strong>inconclusive</strong>" in claims


def test_main_job_cost_tells_restored_runs_from_made_ones(root, tmp_path):
    """The README's cost table counts only the CPU spent by the run itself: a job whose outputs
    came last from a restore is listed apart, one released after a restore is counted."""
    import importlib.util
    import os

    spec = importlib.util.spec_from_file_location("main_job_cost",
                                                  root / "benchmarks/main_job_cost.py")
    cost = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(cost)
    histories = ((1, ("restore",)), (2, ("release", "restore")), (3, ("restore", "release")))
    for seed, order in histories:
        bench = tmp_path / f"benchmarks/m/release/twins/seed{seed}.tsv"
        bench.parent.mkdir(parents=True, exist_ok=True)
        bench.write_text("s\tcpu_time\n10\t100\n")
        for k, rule in enumerate(order):
            log = tmp_path / f"logs/m/{rule}/twins/seed{seed}.log"
            log.parent.mkdir(parents=True, exist_ok=True)
            log.write_text(rule)
            os.utime(log, (1_000_000 + k, 1_000_000 + k))
    rows = cost.job_rows(tmp_path)
    assert [r[1] for r in rows] == [cost.RESTORED, cost.RESTORED, "release"]
    assert "LAMMPS jobs run here: 1, 100 CPU s" in cost.cost_table(rows, None, 2)


def test_the_environments_pin_the_lammps_that_pyproject_pins(root):
    """pip's environment (pyproject's lammps[mpi]) and the jobs' conda environment
    (envs/lammps.yaml) run one LAMMPS release, the one the workflow matches committed runs
    against where its own process has no LAMMPS (intruders.kernel.engine)."""
    import re
    from datetime import datetime, timedelta

    from intruders.kernel.engine import PINNED_LAMMPS_VERSION

    def date(year: str, month: str, day: str) -> str:
        return f"{int(year):04d}{int(month):02d}{int(day):02d}"

    pyproject = (root / "pyproject.toml").read_text()
    pins = set(re.findall(r'lammps\[mpi\]==(\d{4})\.(\d{1,2})\.(\d{1,2})\.', pyproject))
    assert len(pins) == 1, pins
    assert date(*pins.pop()) == PINNED_LAMMPS_VERSION
    for env in sorted((root / "envs").glob("*.yaml")):
        for spec in re.findall(r"^\s*-\s*lammps\b.*$", env.read_text(), re.M):
            low = re.search(r">=(\d{4})\.(\d{1,2})\.(\d{1,2})", spec)
            high = re.search(r"<(\d{4})\.(\d{1,2})\.(\d{1,2})", spec)
            assert low and high, f"{env.name}: {spec} pins no release"
            assert date(*low.groups()) == PINNED_LAMMPS_VERSION, spec
            after = datetime.strptime(date(*high.groups()), "%Y%m%d") - datetime.strptime(
                PINNED_LAMMPS_VERSION, "%Y%m%d")
            assert after == timedelta(days=1), f"{spec}: admits other releases"
