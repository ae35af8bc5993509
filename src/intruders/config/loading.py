"""Reading a config as the workflow reads it, before it is resolved: each file through the strict
reader (:func:`intruders.config.reading.read_config_file`), the model catalogue merged, the JSON
schema checked, ``model: auto`` picked.

:func:`workflow_config` is the one function the Snakefile and ``python -m intruders.config`` (and
the planner) call, so that a file the checker passes is a file the workflow takes, and each fault
is one :class:`ConfigError` line naming the key and the value (``snakemake.utils.validate`` dumps
the whole schema and config instead: 600-700 lines for an unknown key).
"""

from __future__ import annotations

import difflib
from pathlib import Path
from typing import Any

from intruders.config.auto_models import with_auto_models
from intruders.config.checks import ConfigError
from intruders.config.reading import numbers_from_command_line, read_config_file
from intruders.models import deep_merge
from intruders.safety import path_problem

#: the repository: where ``model_files`` paths are read from (the workflow's base directory)
REPO_ROOT = Path(__file__).resolve().parents[3]


def merge_model_files(config: dict[str, Any], root: str | Path = REPO_ROOT) -> dict[str, Any]:
    """The config with the model catalogue of ``model_files`` merged into ``models``.

    ``config.yaml`` names the catalogue (``model_files``: YAML files of ``name: model``, paths
    under ``root``) so that it says what to run in a page; models given in the config itself
    (``models``, e.g. from ``--config``) are merged over the catalogue's, key by key.  A model
    named in two files, or a file that is not a mapping, stops with the file's name.
    """
    files = config.get("model_files") or []
    if not isinstance(files, list):
        raise ConfigError("model_files", files, "must be a list of paths")
    catalogue: dict[str, Any] = {}
    where: dict[str, str] = {}
    for path in files:
        why = path_problem(path)
        if why:
            raise ConfigError("model_files", path, why)
        for name, spec in read_config_file(Path(root) / path).items():
            if name in catalogue:
                raise ConfigError(f"models.{name}", path, f"already defined in {where[name]}")
            catalogue[name], where[name] = spec, path
    for name, spec in (config.get("models") or {}).items():
        base = catalogue.get(name)
        catalogue[name] = (deep_merge(base, spec) if isinstance(base, dict)
                           and isinstance(spec, dict) else spec)
    merged = {k: v for k, v in config.items() if k != "model_files"}
    merged["models"] = catalogue
    return merged


#: the config schema, relative to the repository (the workflow's base directory)
SCHEMA = Path("workflow", "schemas", "config.schema.yaml")


class _Missing:
    """The value of a required key that is not there (shown as ``missing``)."""

    def __repr__(self) -> str:
        return "missing"


def _dotted(path: Any) -> str:
    """A schema error's path as the project names keys: ``stability.also[0].base_model``."""
    key = ""
    for part in path:
        key += f"[{part}]" if isinstance(part, int) else f"{'.' if key else ''}{part}"
    return key or "(the config)"


def _schema_error(error: Any) -> ConfigError:
    """One jsonschema error as a :class:`ConfigError` naming the key and the value."""
    from jsonschema.exceptions import best_match  # noqa: PLC0415

    path = list(error.absolute_path)
    if error.validator == "additionalProperties" and isinstance(error.instance, dict):
        known = list(error.schema.get("properties", {}))
        extra = next(k for k in error.instance if k not in known)
        close = difflib.get_close_matches(str(extra), known, n=1)
        hint = f" (did you mean {close[0]}?)" if close else ""
        where = _dotted(path) if path else "a config"
        return ConfigError(_dotted([*path, extra]), error.instance[extra],
                           f"unknown key{hint}: {where} takes {', '.join(known)}")
    if error.validator == "required":
        missing = next(k for k in error.validator_value if k not in error.instance)
        where = _dotted(path) if path else "a config"
        return ConfigError(_dotted([*path, missing]), _Missing(),
                           f"{where} needs it (required: {', '.join(error.validator_value)})")
    if error.validator in ("oneOf", "anyOf"):
        if "description" in error.schema:
            return ConfigError(_dotted(path), error.instance,
                               f"does not fit the schema: {error.schema['description']}")
        if error.context:
            return _schema_error(best_match(error.context))
    reason = str(error.message).splitlines()[0].removeprefix(f"{error.instance!r} ")
    description = error.schema.get("description") if isinstance(error.schema, dict) else None
    if description:  # where the schema writes why a bound is what it is
        reason += f" ({' '.join(str(description).split()).rstrip('.')})"
    return ConfigError(_dotted(path), error.instance, reason)


def schema_error_line(error: Any) -> str:
    """A JSON schema failure (``jsonschema.ValidationError``) as one :class:`ConfigError` line."""
    return str(_schema_error(error))


def check_schema(config: dict[str, Any], root: str | Path = REPO_ROOT) -> None:
    """The config against the workflow's JSON schema; raise :class:`ConfigError` on its first
    fault."""
    import yaml  # noqa: PLC0415
    from jsonschema import Draft202012Validator  # noqa: PLC0415

    schema = yaml.safe_load((Path(root) / SCHEMA).read_text(encoding="utf-8"))
    error = next(iter(Draft202012Validator(schema).iter_errors(config)), None)
    if error is not None:
        raise _schema_error(error)


def workflow_config(config: dict[str, Any], root: str | Path = REPO_ROOT) -> dict[str, Any]:
    """The config as the workflow takes it: the catalogue (``model_files``) merged, the schema
    checked, the ladder's pick for every ``model: auto`` scene; :func:`intruders.config
    .resolve_config` then runs the checks a schema cannot make."""
    merged = merge_model_files(config, root)
    check_schema(merged, root)
    return with_auto_models(merged, root)


def read_study_config(path: str | Path, root: str | Path = REPO_ROOT,
                      overrides: dict[str, Any] | None = None) -> dict[str, Any]:
    """A config file read as the workflow reads it (:func:`workflow_config`), with ``overrides``
    (as Snakemake's ``--config``) merged over the file first."""
    config = read_config_file(path)
    if overrides:
        from snakemake.utils import update_config  # noqa: PLC0415  (Snakemake's own merge)

        update_config(config, overrides)
        config = numbers_from_command_line(config, overrides)
    return workflow_config(config, root)
