"""Reading config files and the command line's config: strictly, each fault named where it is.

A config file goes through :func:`read_config_file` (no aliases, no duplicate keys, no YTE
template); a value of ``--config`` through :func:`numbers_from_command_line` (Snakemake hands a
list's items over as text).
"""

from __future__ import annotations

import re
from collections.abc import Mapping
from pathlib import Path
from typing import Any

from intruders.config.checks import ConfigFileError
from intruders.models import deep_merge

#: the key that makes Snakemake render a config file as a YTE template (``yte.process_yaml(...,
#: require_use_yte=True)``): its ``?`` expressions are Python, run before the Snakefile
YTE_SWITCH = "__use_yte__"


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
    (:func:`_strict_loader`), so that a fault is found with where it is.  A file holding
    :data:`YTE_SWITCH` is refused: to Snakemake it is a template whose Python runs on loading.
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
    if YTE_SWITCH in data:
        raise ConfigFileError(path, "", f"refused: {YTE_SWITCH} makes Snakemake render the file "
                              "as a YTE template, running the Python in it before this workflow "
                              "starts; a config here is plain YAML (docs/configuration.md: a "
                              "config file is trusted like code)")
    return data


#: a YAML 1.1 int or float as PyYAML's SafeLoader reads a plain scalar (what a config file's
#: ``seeds: [3, 7]`` gives)
_INT = re.compile(r"[-+]?(0|[1-9][0-9_]*)")
_FLOAT = re.compile(r"[-+]?([0-9][0-9_]*)?\.[0-9_]*([eE][-+][0-9]+)?")


def _as_number(text: str) -> Any:
    """``text`` as the number a config file's plain scalar would be, else ``text`` itself."""
    if _INT.fullmatch(text):
        return int(text.replace("_", ""))
    if _FLOAT.fullmatch(text) and any(ch.isdigit() for ch in text):
        return float(text.replace("_", ""))
    return text


def numbers_from_command_line(config: Mapping[str, Any],
                              overrides: Mapping[str, Any]) -> dict[str, Any]:
    """``config`` with the numbers inside the lists and mappings of ``--config`` (``overrides``,
    already merged into it by Snakemake) as numbers.

    Snakemake reads a ``--config`` value as an int or a float, else as YAML with its BaseLoader,
    which keeps every item of ``seeds=[3, 7]`` as text; this reads those items as a config file
    would (YAML's int and float), so that the form config.yaml documents works on the command line
    too.  Top-level values are left as Snakemake made them."""
    def walk(value: Any) -> Any:
        if isinstance(value, str):
            return _as_number(value)
        if isinstance(value, list):
            return [walk(item) for item in value]
        if isinstance(value, Mapping):
            return {key: walk(item) for key, item in value.items()}
        return value

    out = dict(config)
    for key, value in overrides.items():
        if isinstance(value, (list, Mapping)) and key in out:
            read = walk(value)
            out[key] = (deep_merge(out[key], read) if isinstance(read, dict)
                        and isinstance(out[key], dict) else read)
    return out
