"""``python -m intruders.config FILE...``: check config files as the workflow would, naming the
key and value of a fault (or the file, line and column of a YAML one).

Snakemake parses every ``--configfile`` itself before this workflow runs, and says of a broken
one only "Config file is not valid JSON or YAML", naming neither the file nor the line.  This
reads each file as the Snakefile does (:func:`intruders.config.read_study_config`: the strict
loader, the model catalogue, the schema, ``model: auto``) and resolves it as the workflow's rules
do (:func:`intruders.config.resolve_config`); a file given alone stands alone, as with
``--configfile`` (it is not merged over config.yaml).  Exit status: 0 when every file passes.
"""

from __future__ import annotations

import argparse
import sys

from intruders.config import ConfigError, ConfigFileError, read_study_config, resolve_config


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(
        prog="python -m intruders.config", description=__doc__,
        formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("files", nargs="+", metavar="FILE", help="a config file (YAML)")
    args = parser.parse_args(argv)
    status = 0
    for path in args.files:
        try:
            resolve_config(read_study_config(path))
        except ConfigError as error:
            # the file's name once: a YAML fault of this file names it already
            named = isinstance(error, ConfigFileError) and error.key == str(path)
            print(error if named else f"{path}: {error}", file=sys.stderr)
            status = 1
        else:
            print(f"{path}: ok")
    return status


if __name__ == "__main__":
    sys.exit(main())
