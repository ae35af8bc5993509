# The sensitivity study: the base model and one-knob-changed points, each releasing the study's
# scenes on the base model's beds (a bed knob pours its own), then the table and the figure.
# Target: `snakemake --cores 2 sensitivity`.


rule sensitivity_table:
    input:
        runs=study_runs("sensitivity"),
    output:
        data=res("sensitivity/{base}/sensitivity.nc"),
        png=report(res("sensitivity/{base}/sensitivity.png"), category="sensitivity"),
        pdf=res("sensitivity/{base}/sensitivity.pdf"),
        summary=res("sensitivity/{base}/sensitivity.md"),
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
            res(f"sensitivity/{section.base_model}/sensitivity.png")
            for section in [RESOLVED_CONFIG.section("sensitivity")]
            if section
        ],
