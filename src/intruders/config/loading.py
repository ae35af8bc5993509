"""Reading a config as the workflow reads it, before it is resolved: each file through a strict
YAML loader, the model catalogue merged, the JSON schema checked, ``model: auto`` picked.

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
from intruders.config.checks import ConfigError, ConfigFileError
from intruders.models import deep_merge
from intruders.safety import path_problem


def _strict_loader() -> type:
    """A YAML SafeLoader that refuses aliases and duplicate keys, each at its line.

    Aliases: nine levels of nine aliases ("billion laughs") load as shared references but
    expand to 9^9 values wherever the config is walked or printed (jsonschema's message does);
    a config has no need of them (a model reuses another with ``extends:``).  Duplicate keys:
    YAML keeps the last silently, so ``seeds: 1`` then ``seeds: 2`` would run seed 2 alone."""
    import yaml  # noqa: PLC0415

    class StrictLoader(yaml.SafeLoader):
        def compose_node(self, parent: Any, index: Any) -> Any:
            if self.check_event(yaml.AliasEvent):
                event = self.peek_event()
                error = yaml.composer.ComposerError(
                    None, None, f"an alias (*{event.anchor}): a config takes no YAML aliases "
                    "(write the value out, or let a model `extends:` another)", event.start_mark)
                error.refused = True
                raise error
            return super().compose_node(parent, index)

        def construct_mapping(self, node: Any, deep: bool = False) -> Any:
            first: dict[Any, Any] = {}
            for key_node, _ in node.value:
                key = self.construct_object(key_node, deep=True)
                try:
                    seen = first.get(key)
                except TypeError:  # an unhashable key: SafeLoader's own error names it
                    break
                if seen is not None:
                    error = yaml.constructor.ConstructorError(
                        None, None, f"duplicate key {key!r} (first at line {seen.line + 1}): "
                        "YAML would keep the last one silently", key_node.start_mark)
                    error.refused = True
                    raise error
                first[key] = key_node.start_mark
            return super().construct_mapping(node, deep)

    return StrictLoader


def read_config_file(path: str | Path) -> dict[str, Any]:
    """A YAML config file as a dict, or :class:`ConfigError` naming the file and the line.

    Snakemake's own loader says only "not valid JSON or YAML", and takes aliases and duplicate
    keys; the Snakefile reads ``config.yaml`` and every ``--configfile`` through this first
    (:func:`_strict_loader`), so that a fault is found with where it is.
    """
    import yaml  # noqa: PLC0415  (the package's simulation side does not need it)

    try:
        text = Path(path).read_text(encoding="utf-8")
    except (OSError, UnicodeDecodeError) as error:
        raise ConfigFileError(path, "", f"cannot be read as a text file ({error.__class__.__name__}"
                              f": {getattr(error, 'strerror', None) or error})") from None
    try:
        data = yaml.load(text, Loader=_strict_loader())  # noqa: S506  (a SafeLoader)
    except yaml.YAMLError as error:
        mark = getattr(error, "problem_mark", None)
        where = f"line {mark.line + 1}, column {mark.column + 1}" if mark else "somewhere"
        problem = getattr(error, "problem", None) or str(error)
        kind = "refused" if getattr(error, "refused", False) else "YAML syntax error"
        raise ConfigFileError(path, where, f"{kind}: {problem}") from None
    if data is None:
        raise ConfigFileError(path, "", "the file is empty (a config maps keys to values)")
    if not isinstance(data, dict):
        raise ConfigFileError(path, "line 1", f"a config maps keys to values at its top level, "
                              f"this file holds a {type(data).__name__}")
    return data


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
    reason = error.message.removeprefix(f"{error.instance!r} ")
    return ConfigError(_dotted(path), error.instance, reason)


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
    return workflow_config(config, root)
