# Publishing: copy small products the charts need into studies/ (committed).  Each netCDF gains
# the revision and the config hash that produced it; figures and tables are copied beside it.
# `snakemake publish` runs every study's part and the default study's; each part also runs alone,
# from its own results (`snakemake publish_ladder`, ...).  A part refuses a modified checkout,
# except for the files an earlier part wrote from the same commit, unchanged since (each marker,
# results/published/<part>.txt, lists its commit and every file it wrote with its SHA-256).
# The destinations are in the source tree and deliberately not outputs (Snakemake would delete
# committed files before a run); they are Paths, not path strings, for that reason.

from intruders.config import config_hash
from intruders.layout import PUBLISHED_DIR
from intruders.studies import SECTIONS, publications

# what publish records as the config that made it: the models, scenes and every study's section
PUBLISH_HASH = config_hash(
    {k: config.get(k) for k in ("models", "scenes", *(kind.key for kind in SECTIONS))}
)

# what `publish` copies of each configured study, by part (its section says); the ladder's
# reference dataset: its committed copy where that stands in (ladder.smk)
PUBLICATIONS = publications(RESOLVED_CONFIG.sections.values(), LAYOUT.root, LADDER_DATASETS.get)


# One rule per configured study, `publish_<name>` (e.g. `snakemake publish_ladder`), all of the
# same pattern: what each copies is what its section in intruders.studies publishes.
for part, publication in PUBLICATIONS.items():

    rule:
        name:
            f"publish_{part}"
        input:
            netcdf=list(publication.netcdf),
            files=list(publication.files),
        output:
            LAYOUT.published_marker(part),
        log:
            LAYOUT.log(f"publish/{part}"),
        localrule: True
        conda:
            "../../envs/analysis.yaml"
        params:
            config_hash=PUBLISH_HASH,
            target=Path(PUBLISHED_DIR, publication.target),
            rename=dict(publication.rename),
        script:
            "../scripts/publish.py"


rule publish_study:
    """The default study's dataset, report and figures (PNG; the PDFs are regenerated from the
    dataset by `snakemake`), per model in use."""
    input:
        netcdf=expand(LAYOUT.dataset(), model=RESOLVED_CONFIG.models_in_use),
        files=[path for model in RESOLVED_CONFIG.models_in_use for path in figure_targets(model)]
        + [LAYOUT.model_choice()],
    output:
        LAYOUT.published_marker("study"),
    log:
        LAYOUT.log("publish/study"),
    conda:
        "../../envs/analysis.yaml"
    params:
        config_hash=PUBLISH_HASH,
        target=Path(PUBLISHED_DIR, "default"),
        rename={},
        mirror=True,
        pdf=False,
    script:
        "../scripts/publish.py"


rule publish:
    input:
        expand(LAYOUT.published_marker(), part=[*PUBLICATIONS, "study"]),
