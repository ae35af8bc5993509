# The slab study: 3D slab rungs release the singles and the twins on their own beds (the
# ordinary release rule), except the runs a committed dataset holds (`committed_datasets`: they
# stand in run by run); the table sets them beside the committed 2D reference and the paper's
# numbers.  Target: `snakemake --cores 2 slab`.

SLAB_TABLE = LAYOUT.slab_table()  # its paths (intruders.layout), published by its section


rule slab_table:
    input:
        runs=lambda wildcards: study_runs("slab_study"),
        reference=(
            RESOLVED_CONFIG.section("slab_study").reference_dataset
            if RESOLVED_CONFIG.section("slab_study")
            else []
        ),
        committed=[path for path, _ in STAND_INS["slab_study"].values()],
    output:
        data=SLAB_TABLE.data,
        png=report(SLAB_TABLE.png, category="slab"),
        pdf=SLAB_TABLE.pdf,
        summary=SLAB_TABLE.summary,
        claims=LAYOUT.slab_claims(),
    log:
        LAYOUT.log("slab/table"),
    conda:
        "../../envs/analysis.yaml"
    params:
        stand_ins=STAND_INS["slab_study"],
    script:
        "../scripts/slab_study.py"


# the study's target (`snakemake slab`), named by its section (intruders.studies)
rule:
    name:
        STUDY_TARGETS["slab_study"]
    input:
        SLAB_TABLE.png,
