# intruders: DEM study of cylindrical intruders released near a wall into a granular bed.
# DAG: prepare_bed -> relax (checkpoint) -> release -> aggregate -> figures.
# Wildcards are exactly {model}, {scene}, {seed}; a bed depends on (model, seed) only.

import sys

from snakemake.utils import min_version

min_version("9.0")
sys.path.insert(0, f"{workflow.basedir}/src")
from intruders.config import (  # noqa: E402
    ConfigError,
    numbers_from_command_line,
    read_config_file,
    workflow_config,
)

# Every config file through the project's own loader first: a YAML alias (a "billion laughs"
# would hang the schema's message), a duplicate key, a file that is not text, each named with its
# file and line.  (A file Snakemake itself cannot parse stops before this Snakefile runs.)
for _path in workflow.overwrite_configfiles or []:
    try:
        read_config_file(_path)
    except ConfigError as error:
        raise SystemExit(f"\n{error}\n")

# A config given with --configfile stands alone (test configs are not overlays of config.yaml).
if not workflow.overwrite_configfiles:
    try:  # a YAML error or an empty file, named with its file and line (Snakemake's says neither)
        read_config_file(f"{workflow.basedir}/config.yaml")
    except ConfigError as error:
        raise SystemExit(f"\n{error}\n")

    configfile: "config.yaml"


# `--config 'seeds=[3, 7]'`: Snakemake hands a list's items over as text; read as a config file
# would read them (its top-level values Snakemake already reads as numbers where they are)
_read = numbers_from_command_line(config, workflow.config_settings.config)
config.clear()
config.update(_read)

# The model catalogue that config.yaml names (model_files) merged, the schema checked (one line
# naming the key and the value), the ladder's pick for every `model: auto` scene: the function
# `python -m intruders.config FILE` checks a file with (the rules' common.smk then resolves it)
try:
    _prepared = workflow_config(config, workflow.basedir)
except ConfigError as error:
    raise SystemExit(f"\n{error}\n")
config.clear()
config.update(_prepared)


report: "workflow/report/workflow.rst"


include: "workflow/rules/common.smk"
include: "workflow/rules/bed.smk"
include: "workflow/rules/release.smk"
# the ladder before the default study's aggregate: its model choice and claims report name the
# rung that stands in for a model (ladder.smk)
include: "workflow/rules/ladder.smk"
include: "workflow/rules/aggregate.smk"
include: "workflow/rules/figures.smk"
include: "workflow/rules/stability.smk"
include: "workflow/rules/sensitivity.smk"
include: "workflow/rules/calibration.smk"
include: "workflow/rules/slab.smk"
include: "workflow/rules/publish.smk"


# On a cluster these run where Snakemake runs (trivial, or writing into the repository's studies/;
# each study's publish_<name> says so itself: `localrule: True`)
localrules:
    model_choice,
    publish_study,


rule all:
    default_target: True
    input:
        # Every relax checkpoint is listed here too, so that all beds relax in parallel
        # instead of one after another (checkpoint .get() in a loop stops at the first).
        beds_for(
            {model: RESOLVED_CONFIG.default_runs(model) for model in RESOLVED_CONFIG.models_in_use}
        ),
        expand(LAYOUT.dataset(), model=RESOLVED_CONFIG.models_in_use),
        expand(
            LAYOUT.bed_history(),
            model=sorted(
                {RESOLVED_CONFIG.models[m].bed_model for m in RESOLVED_CONFIG.models_in_use}
            ),
        ),
        [figure_targets(model) for model in RESOLVED_CONFIG.models_in_use],
        LAYOUT.model_choice(),
