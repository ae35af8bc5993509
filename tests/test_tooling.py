"""Tooling stays clean: Snakemake's linter and snakefmt accept the workflow (seconds)."""

from __future__ import annotations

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
