"""What remakes a damaged product: the targets built from it, and the command to paste.

Snakemake takes a file that exists for done, however short it was cut (a full disk, an
interrupted copy).  The rules check each run file and dataset they read (``readable`` in
``workflow/rules/common.smk``) and stop on a damaged one, before any job, with this advice.
"""

from __future__ import annotations

import json
import shlex
from collections.abc import Iterable, Mapping
from pathlib import Path
from typing import Any

from intruders.config import ResolvedConfig
from intruders.files import netcdf_problem
from intruders.layout import parse_run


def built_from(study: ResolvedConfig, path: str, kind: str) -> list[str]:
    """The targets whose products are built from a run file or dataset (``kind``: run, dataset,
    ladder): ``all`` for the default study's, each study's own target for its runs."""
    if kind == "run":
        model, scene, seed = parse_run(path)
        wanted = (scene, seed)
        targets = ["all"] if wanted in study.default_runs(model) else []
        return targets + [section.target for key, section in study.sections.items()
                          if wanted in study.study_runs(key).get(model, [])]
    model = Path(path).parent.name
    if kind == "dataset":
        return ["all"] if model in study.models_in_use else []
    return ["ladder"] if model in study.study_runs("ladder") else []


def this_command(program: str, configfiles: Iterable[Any], overrides: Mapping[str, Any]
                 ) -> list[str]:
    """This invocation's command with its config (its config files, its ``--config`` values),
    without its targets: ``program`` is ``sys.argv[0]``, kept where it is Snakemake's."""
    words = [program if Path(program).name == "snakemake" else "snakemake"]
    for configfile in configfiles:
        words += ["--configfile", str(configfile)]
    if overrides:
        words += ["--config"] + [
            f"{key}={value if isinstance(value, str) else json.dumps(value)}"
            for key, value in overrides.items()]
    return words


def damaged(paths: Iterable[str], kind: str, study: ResolvedConfig, command: list[str]
            ) -> list[str]:
    """A line for each of ``paths`` that exists but cannot be opened: the file, why, and what
    remakes it and what is built from it (``kind`` as :func:`built_from` takes it)."""
    return [f"{path}: {why}: {remake_advice(path, built_from(study, path, kind), command)}"
            for path in paths if Path(path).exists() and (why := netcdf_problem(path))]


def remake_advice(path: str, targets: list[str], command: list[str]) -> str:
    """What remakes a damaged file and everything built from it (``targets``), as a command to
    paste: the file removed, then ``command`` with the file forced (``--forcerun``: Snakemake
    skips a missing file whose products are up to date, so a plain run again would keep the
    dataset built from the damaged one)."""
    if not targets:
        return f"remove it (rm {shlex.quote(path)}): no configured study builds on it"
    words = [*command, f"--forcerun={path}", "--", *targets]
    return (f"remake it and what is built from it: rm {shlex.quote(path)} && "
            + " ".join(shlex.quote(word) for word in words))
