"""The configuration reference (``docs/configuration.md``), generated from where defaults live.

A model's keys and defaults live in one place, the frozen dataclasses of :mod:`intruders.models`
(their ``#:`` comments say what a key means); the top-level sections and their meanings in the
JSON schema (``workflow/schemas/config.schema.yaml``).  This renders both into one page, and a
test checks that the committed page is current: ``python -m intruders.config.reference`` rewrites
it, ``--check`` fails when it is stale.
"""

from __future__ import annotations

import argparse
import dataclasses
import inspect
import re
import sys
from pathlib import Path
from typing import Any

from intruders.config import REPO_ROOT, SCHEMA, read_config_file
from intruders.figures.tables import markdown_table
from intruders.models import _SECTIONS, Model
from intruders.safety import NAME_MAX_CHARS

PAGE = REPO_ROOT / "docs" / "configuration.md"
#: unit of a key, read off its name's suffix (SI)
UNITS = (("_kg_m3", "kg/m^3"), ("_N_s_m", "N s/m"), ("_N_m", "N/m"), ("_m_s", "m/s"),
         ("_Pa", "Pa"), ("_m", "m"), ("_s", "s"))
#: keys of a model outside its sections, and what they mean
MODEL_KEYS = {
    "description": "one line: what the model is (documentation only)",
    "extends": "a model this one starts from (its keys are merged, this one's win)",
    "bed_from": "a model whose beds this one releases on (same dimension, container and bed)",
    "dimension": "2 (disks in a plane, the 2D mass convention) or 3 (spheres)",
    "time_step_s": "the integration step",
    "steps_per_contact": "instead of time_step_s: the step as the Hertz contact time of the "
                         "smallest grains over this number",
    "enforce_step_bound": "refuse a step beyond the hard bound (false: run and record it)",
}


#: what the page says of trust, the command line and where results may go (prose, not generated)
TRUST_AND_COMMAND_LINE = """## A config file is code to Snakemake

A config file given to Snakemake (`config.yaml`, each `--configfile`) is trusted like the
Snakefile itself: Snakemake reads it before this workflow runs, and a file with a top-level
`__use_yte__: true` it renders as a YTE template, whose `?` expressions are Python, run as you.
So run a config file only as you would run a script from the same hand.  The project's own
readers (`python -m intruders.config FILE`, `read_study_config`, the planner, and the workflow's
check of every config file) refuse a file holding `__use_yte__`, naming it; in the workflow that
refusal comes after Snakemake has rendered the file, so check a file from elsewhere with
`python -m intruders.config FILE` before giving it to Snakemake.  The model catalogue
(`model_files`) is read by the project alone, never rendered.

## The command line (`--config`)

`--config key=value` sets top-level keys; Snakemake reads a value as an int or a float, else as
YAML, keeping a list's items as text, and the workflow reads those that are numbers as numbers,
as a config file would (`--config 'seeds=[3, 7]'`).  Two mistakes stop in Snakemake's own
argument parsing, before this workflow can say anything, with a Python traceback whose last line
is the reason: a word without `=` (`--config seeds`: "Config entries have to be defined as
name=value pairs") and a key that is not a plain name (`--config study.models=x`: "Config entry
must start with a valid identifier"; set a nested key as `--config 'study={models: [x]}'`).

## Where results go, what a seed may be

`results_dir` is resolved, every link followed, before any job: it may not be or lie in a system
folder (`/`, `/etc`, `/usr`, `/bin`, `/sbin`, `/lib`, `/lib32`, `/lib64`, `/libx32`, `/boot`,
`/dev`, `/proc`, `/sys`, `/var` but for `/var/tmp`: the jobs may run as root), nor be a link
that leads nowhere; a folder outside the checkout (a cluster's scratch, `/tmp`) is fine, and no
path from config may hold a `..` component.  A seed is 1 to 900 000 000 (LAMMPS's `fix langevin`,
a lattice fall's damping, refuses larger seeds, and every stage takes the same seed); a count
`seeds: N` is at most 1 000.  A schema fault is said in one line naming the key, with the bound's
reason where the schema writes one.
"""


def unit_of(name: str) -> str:
    return next((unit for suffix, unit in UNITS if name.endswith(suffix)), "")


def field_comments(cls: type) -> dict[str, str]:
    """The ``#:`` comment above each field of a dataclass, joined into one line; a comment
    above several fields with no blank line between them speaks for each."""
    comments: dict[str, str] = {}
    pending: list[str] = []
    fresh = False  # the comment lines belong to the fields that follow them
    for line in inspect.getsource(cls).splitlines():
        stripped = line.strip()
        if stripped.startswith("#:"):
            pending = pending if fresh else []
            pending.append(stripped[2:].strip())
            fresh = True
            continue
        match = re.match(r"([a-z][A-Za-z_0-9]*): ", stripped)
        if match and not stripped.startswith(("def ", "return")):
            if pending:
                comments[match.group(1)] = " ".join(pending)
            fresh = False
        elif not stripped.startswith("#"):
            pending, fresh = [], False
    return comments


def _cell(text: str) -> str:
    return text.replace("|", "\\|").replace("\n", " ")


def _table(header: list[str], rows: list[tuple[str, ...]]) -> list[str]:
    """A table of the page, as the docs write them (``| --- |`` rules)."""
    return markdown_table(header, rows, short_rule=True)


def _default(value: Any) -> str:
    if value is None:
        return "null"
    if isinstance(value, bool):
        return str(value).lower()
    if isinstance(value, float):
        return f"{value:g}"
    return str(value)


def render() -> str:
    """The whole reference page, as markdown."""
    schema = read_config_file(REPO_ROOT / SCHEMA)
    lines = ["# Configuration reference", "",
             "Generated by `python -m intruders.config.reference` from the model dataclasses "
             "(`intruders.models`, where every default lives) and the schema "
             "(`workflow/schemas/config.schema.yaml`); a test checks it is current.  Units are "
             "SI, read off each key's suffix.", "",
             "Every config file (`config.yaml`, each `--configfile`, the model catalogue) is "
             "read strictly before anything else: no YAML aliases, no duplicate keys, each "
             "refused at its file and line.  Names (models, scenes, labels) are letters, digits, "
             f"`_`, `-` (and `.` for scenes and labels), at most {NAME_MAX_CHARS} characters.",
             "", *TRUST_AND_COMMAND_LINE.splitlines(), "", "## Top-level keys", ""]
    lines += _table(["key", "meaning"], [
        (f"`{key}`", _cell(spec.get("description", "") if isinstance(spec, dict) else "")
         or "see its section in config.yaml") for key, spec in schema["properties"].items()])
    lines += ["", "## A model", "", "A model is a mapping in a file of the catalogue "
              "(`model_files`, e.g. `models/2d.yaml`) or under `models:`.", ""]
    lines += _table(["key", "meaning"], [(f"`{k}`", _cell(v)) for k, v in MODEL_KEYS.items()])
    defaults = {f.name: f.default for f in dataclasses.fields(Model)
                if f.default is not dataclasses.MISSING}
    lines += ["", f"Defaults: dimension {defaults.get('dimension', '')}, "
              f"time_step_s {_default(defaults.get('time_step_s'))}.", ""]
    for section, cls in _SECTIONS.items():
        doc = (inspect.getdoc(cls) or "").split("\n\n")[0].replace("\n", " ")
        comments = field_comments(cls)
        rows = []
        for f in dataclasses.fields(cls):
            default = f.default if f.default is not dataclasses.MISSING else (
                f.default_factory() if f.default_factory is not dataclasses.MISSING else "")
            rows.append((f"`{section}.{f.name}`", unit_of(f.name), f"`{_default(default)}`",
                         _cell(comments.get(f.name, ""))))
        lines += [f"### `{section}`", "", doc, ""]
        lines += _table(["key", "unit", "default", "meaning"], rows)
        lines.append("")
    return "\n".join(lines).rstrip("\n") + "\n"


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(
        prog="python -m intruders.config.reference",
        description=f"Write the configuration reference ({PAGE.relative_to(REPO_ROOT)}) from the "
                    "model dataclasses and the config schema.")
    parser.add_argument("--check", action="store_true",
                        help="write nothing; exit 1 when the committed page is stale")
    args = parser.parse_args(argv)
    text = render()
    if args.check:
        if not PAGE.exists() or PAGE.read_text() != text:
            print(f"{PAGE} is stale: run python -m intruders.config.reference", file=sys.stderr)
            return 1
        return 0
    Path(PAGE).write_text(text)
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
