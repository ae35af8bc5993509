"""What each README command costs on a fresh clone, as the planner prices it: ``docs/costs.md``.

The README quotes no cost of its own: it links this table, which
``python -m intruders.schedule.costs > docs/costs.md`` writes from :func:`intruders.schedule.plan.
plan` with an empty results folder (what a fresh clone has) and the committed runs and beds of
``inputs/``; a test regenerates it and fails while the file is stale, so a run committed or a
model changed moves the table with it.  The hours are the CPU seconds over two cores, ideal (two
single-rank jobs side by side; a bed and its releases cannot overlap, so a real job is longer).
"""

from __future__ import annotations

import argparse
import re
import tempfile
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from intruders.config import REPO_ROOT, read_study_config
from intruders.figures.tables import markdown_table
from intruders.models import deep_merge
from intruders.schedule.plan import plan
from intruders.studies import SECTIONS

#: the cores a laptop here has (the README's `--cores 2`)
CORES = 2
#: the table's columns
HEADER = ("what", "command", "runs asked", "restored", "releases", "release CPU s", "beds",
          "bed CPU s", f"hours on {CORES} cores")


@dataclass(frozen=True)
class Quote:
    """One command the README names: the studies it makes and the ``--config`` it passes."""

    what: str
    command: str
    keys: tuple[str, ...]
    overrides: dict[str, Any] = field(default_factory=dict)


#: the README's table of the main job's choices: its header line opens with this cell
CHOICES_HEADER = re.compile(r"\|\s*`study\.models`\s*\|")
#: the README's words in a row of that table whose model cannot be the main job (its heavy scenes
#: stop on the overlap guard): a price for it would invite a job that fails
NOT_RUNNABLE = "not runnable as the main job"


def main_job_models(readme: Path = REPO_ROOT / "README.md") -> list[str]:
    """The models the README's ``study.models`` table offers, in its order, but those it calls
    not runnable as the main job.  Read off the README, not listed here: a row added there is
    priced at the next regeneration (which the staleness test asks for), so the table and the
    prices cannot drift apart."""
    lines = readme.read_text(encoding="utf-8").splitlines()
    start = next((k for k, line in enumerate(lines) if CHOICES_HEADER.match(line)), None)
    if start is None:
        raise ValueError(f"{readme}: no table whose header opens with `study.models`")
    models = []
    for line in lines[start + 2:]:  # past the header and its rule
        if not line.startswith("|"):
            break
        match = re.match(r"\| `([^`]+)`", line)
        if match is None:
            raise ValueError(f"{readme}: a row of the study.models table names no model: {line}")
        if NOT_RUNNABLE not in line:
            models.append(match.group(1))
    return models


def quotes(config: dict[str, Any]) -> list[Quote]:
    """The README's commands: the main job (as configured, at the other of ten and three seeds,
    from scratch, on each other model of the README's choices that the config's catalogue holds),
    each study, and ``publish`` (every part)."""
    studies = [kind for kind in SECTIONS if kind.key in config]  # in the one list's order
    seeds = config.get("seeds")
    out = [Quote("the main job", "snakemake --cores 2", ("study",))]
    # the other of the two seed counts the README names: the paper's ten, three for a quick look
    out += [Quote(what, f"snakemake --cores 2 --config seeds={n}", ("study",), {"seeds": n})
            for n, what in ((3, "the main job at three seeds (a changed model's quick run)"),
                            (10, "the main job at the paper's ten seeds")) if seeds != n]
    out.append(Quote("the main job from scratch (no committed run or bed)",
                     "snakemake --cores 2 --config from_scratch=true", ("study",),
                     {"from_scratch": True}))
    if seeds != 3:
        out.append(Quote("the main job from scratch at three seeds",
                         "snakemake --cores 2 --config from_scratch=true seeds=3", ("study",),
                         {"from_scratch": True, "seeds": 3}))
    configured = config.get("study", {}).get("models", [])
    out += [Quote(f"the main job on `{model}`", f"study.models: [{model}]",
                  ("study",), {"study": {"models": [model]}})
            for model in main_job_models()
            if model in config.get("models", {}) and model not in configured]
    out += [Quote(f"the {kind.target} study", f"snakemake --cores 2 {kind.target}", (kind.key,))
            for kind in studies]
    out.append(Quote("every publication", "snakemake --cores 2 publish",
                     ("study", *(kind.key for kind in studies))))
    return out


def cost_row(config: dict[str, Any], quote: Quote, results: Path) -> tuple[str, ...]:
    """The table row of one quote: releases and beds to make, their CPU s, the ideal hours."""
    priced = plan(deep_merge(config, quote.overrides), quote.keys, results)
    to_make = priced.to_make()
    release_s = sum(priced.release_cpu[run][0] for run in to_make)
    bed_s = sum(cpu for cpu, _ in priced.beds.values() if cpu is not None)
    unpriced = sum(cpu is None for cpu, _ in priced.beds.values())
    beds = f"{len(priced.beds)}" + (f" ({unpriced} unpriced)" if unpriced else "")
    asked = len({run for runs in priced.wanted.values() for run in runs})
    hours = (release_s + bed_s) / CORES / 3600
    return (quote.what, f"`{quote.command}`", str(asked), str(asked - len(to_make)),
            str(len(to_make)), f"{release_s:,.0f}", beds, f"{bed_s:,.0f}", f"{hours:.1f}")


def costs_markdown(config_path: str | Path = "config.yaml") -> str:
    """``docs/costs.md``: every quote of :func:`quotes` priced on an empty results folder."""
    config = read_study_config(config_path)
    lines = ["# What each command costs on a fresh clone", "",
             "Generated by `python -m intruders.schedule.costs > docs/costs.md` from the planner "
             "(`intruders.schedule.plan`) with no results and the committed runs and beds of "
             "`inputs/`; a test fails while it is stale.  CPU s are the planner's (each release "
             "priced by the measured runs of its model and scene); hours are CPU over "
             f"{CORES} cores, ideal.", ""]
    with tempfile.TemporaryDirectory() as empty:
        rows = [cost_row(config, quote, Path(empty) / "results") for quote in quotes(config)]
    lines += markdown_table(HEADER, rows, short_rule=True)
    return "\n".join(lines) + "\n"


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(
        prog="python -m intruders.schedule.costs",
        description="Print docs/costs.md: what each README command costs on a fresh clone.")
    parser.add_argument("--configfile", default="config.yaml")
    args = parser.parse_args(argv)
    print(costs_markdown(args.configfile), end="")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
