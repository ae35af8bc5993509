"""What a finished workflow run cost, per rule, from its Snakemake ``benchmark:`` files.

Why: the README states what the main job costs on this machine; this reads that from the run
itself instead of an estimate.  Each job's benchmark file (``results/benchmarks/{model}/{rule}/
...tsv``) holds its wall ``s`` and its ``cpu_time``; jobs without a benchmark (aggregation,
figures, report) are counted in the end-to-end wall time the caller measured, not here.  A run
restored from ``inputs/runs/`` brings its benchmark file along (what it cost when it was made):
those, told by their restore log, are listed apart and not counted as this run's CPU.

Usage: python benchmarks/main_job_cost.py results [--wall-s 6540] [--cores 2]
"""

from __future__ import annotations

import argparse
import csv
from collections import defaultdict
from pathlib import Path

from intruders.figures.tables import markdown_table

#: the rule name under which restored runs are listed (their CPU was spent when they were made)
RESTORED = "restored (inputs/runs; CPU spent when made)"


def _restored_last(results: Path, model: str, rule: str, tail: Path) -> bool:
    """Whether the job's outputs came last from a restore: its restore log is newer than its
    own log (a run released, kept and restored again by a later invocation reads as restored;
    one restored and then released again, as released)."""
    restore = results / "logs" / model / "restore" / tail
    if not restore.exists():
        return False
    made = results / "logs" / model / rule / tail
    return not made.exists() or restore.stat().st_mtime >= made.stat().st_mtime


def job_rows(results: Path) -> list[tuple[str, str, float, float]]:
    """(model, rule, wall s, CPU s) of every job with a benchmark file under ``results``."""
    rows = []
    for path in sorted((results / "benchmarks").glob("*/*/**/*.tsv")):
        parts = path.relative_to(results / "benchmarks").parts
        model, rule = parts[:2]
        if _restored_last(results, model, rule, Path(*parts[2:]).with_suffix(".log")):
            rule = RESTORED
        with open(path) as handle:
            row = next(csv.DictReader(handle, delimiter="\t"))
        rows.append((model, rule, float(row["s"]), float(row["cpu_time"])))
    return rows


def cost_table(rows: list[tuple[str, str, float, float]], wall_s: float | None,
               cores: int) -> str:
    """Markdown: jobs, CPU s in all and per job, per (model, rule); the totals, and the share of
    the cores' time the jobs used where the end-to-end wall time is given."""
    groups: dict[tuple[str, str], list[float]] = defaultdict(list)
    for model, rule, _, cpu in rows:
        groups[(model, rule)].append(cpu)
    lines = markdown_table(
        ["model", "rule", "jobs", "CPU s", "CPU s per job (min-max)"],
        [(model, rule, len(cpus), f"{sum(cpus):.0f}",
          f"{sum(cpus) / len(cpus):.0f} ({min(cpus):.0f}-{max(cpus):.0f})")
         for (model, rule), cpus in sorted(groups.items())], short_rule=True)
    ran = [cpu for _, rule, _, cpu in rows if rule != RESTORED]
    total = sum(ran)
    lines += ["", f"LAMMPS jobs run here: {len(ran)}, {total:.0f} CPU s "
              f"({total / 3600:.2f} CPU h); runs restored: {len(rows) - len(ran)}."]
    if wall_s:
        lines.append(f"End to end: {wall_s:.0f} s wall ({wall_s / 60:.0f} min) on {cores} cores; "
                     f"the LAMMPS jobs used {total / (wall_s * cores):.0%} of the cores' time.")
    return "\n".join(lines) + "\n"


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("results", type=Path)
    parser.add_argument("--wall-s", type=float, default=None,
                        help="the run's end-to-end wall time, measured by the caller")
    parser.add_argument("--cores", type=int, default=2)
    args = parser.parse_args()
    print(cost_table(job_rows(args.results), args.wall_s, args.cores), end="")


if __name__ == "__main__":
    main()
