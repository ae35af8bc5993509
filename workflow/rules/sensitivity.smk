# The sensitivity study: the base model and one-knob-changed points, each releasing the study's
# scenes on the base model's beds (a bed knob pours its own), then the table and the figure.
# Target: `snakemake --cores 2 sensitivity`.

# each base's paths (intruders.layout), published by its section
SENSITIVITY_TABLE = LAYOUT.sensitivity_table()


rule sensitivity_table:
    input:
        runs=lambda wildcards: study_runs("sensitivity"),
    output:
        data=SENSITIVITY_TABLE.data,
        png=report(SENSITIVITY_TABLE.png, category="sensitivity"),
        pdf=SENSITIVITY_TABLE.pdf,
        summary=SENSITIVITY_TABLE.summary,
    log:
        LAYOUT.log("sensitivity/{base}/table"),
    conda:
        "../../envs/analysis.yaml"
    script:
        "../scripts/sensitivity.py"


# the study's target (`snakemake sensitivity`), named by its section (intruders.studies)
rule:
    name:
        STUDY_TARGETS["sensitivity"]
    input:
        beds_for(RESOLVED_CONFIG.study_runs("sensitivity")),
        [
            LAYOUT.sensitivity_table(section.base_model).png
            for section in [RESOLVED_CONFIG.section("sensitivity")]
            if section
        ],
