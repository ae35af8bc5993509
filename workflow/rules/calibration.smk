# The calibration: candidate reference models release the calibration scenes on their beds,
# except the runs a committed dataset holds (`committed_datasets`: they stand in run by run);
# the table measures each against the paper's numbers.  Target: `snakemake --cores 2 calibration`.
# Its folder: `calibration`, or `calibration/<label>` for a screen of its own (calibration.label).

CALIBRATION = RESOLVED_CONFIG.section("calibration")
# its paths (intruders.layout), published by its section
CALIBRATION_TABLE = LAYOUT.calibration_table(CALIBRATION.label if CALIBRATION else None)


rule calibration_table:
    input:
        runs=lambda wildcards: study_runs("calibration"),
        committed=[path for path, _ in STAND_INS["calibration"].values()],
    output:
        data=CALIBRATION_TABLE.data,
        png=report(CALIBRATION_TABLE.png, category="calibration"),
        pdf=CALIBRATION_TABLE.pdf,
        summary=CALIBRATION_TABLE.summary,
    log:
        LAYOUT.log(f"{CALIBRATION_TABLE.folder}/table"),
    conda:
        "../../envs/analysis.yaml"
    params:
        stand_ins=STAND_INS["calibration"],
    script:
        "../scripts/calibration.py"


# the study's target (`snakemake calibration`), named by its section (intruders.studies)
rule:
    name:
        STUDY_TARGETS["calibration"]
    input:
        CALIBRATION_TABLE.png,
