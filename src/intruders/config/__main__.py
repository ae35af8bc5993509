"""``python -m intruders.config FILE...``: check config files as the workflow would, naming the
file, line and column of a fault.

Snakemake parses every ``--configfile`` itself before this workflow runs, and says of a broken
one only "Config file is not valid JSON or YAML", naming neither the file nor the line; this
reads each file through the project's strict loader and resolves it as a study (a file given
alone stands alone, as with ``--configfile``)."""

from __future__ import annotations

import sys

from intruders.config import ConfigError, read_study_config, resolve_config


def main(paths: list[str]) -> int:
    if not paths:
        print(__doc__.splitlines()[0], file=sys.stderr)
        return 2
    status = 0
    for path in paths:
        try:
            resolve_config(read_study_config(path), check_engine=False)
        except ConfigError as error:
            print(error, file=sys.stderr)
            status = 1
        else:
            print(f"{path}: ok")
    return status


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
