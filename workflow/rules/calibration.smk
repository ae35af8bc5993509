# The calibration: candidate reference models release the calibration scenes on their beds,
# except the runs a committed dataset holds (`committed_datasets`: they stand in run by run);
# the table measures each against the paper's numbers.  Target: `snakemake --cores 2 calibration`.
# Its folder: `calibration`, or `calibration/<label>` for a screen of its own (calibration.label).

CALIBRATION = RESOLVED_CONFIG.section("calibration")
CALIBRATION_DIR = CALIBRATION.folder if CALIBRATION else "calibration"


rule calibration_table:
    input:
        runs=study_runs("calibration"),
        committed=[path for path, _ in STAND_INS["calibration"].values()],
    output:
        data=res(f"{CALIBRATION_DIR}/calibration.nc"),
        png=report(res(f"{CALIBRATION_DIR}/calibration.png"), category="calibration"),
        pdf=res(f"{CALIBRATION_DIR}/calibration.pdf"),
        summary=res(f"{CALIBRATION_DIR}/calibration.md"),
    log:
        LAYOUT.log(f"{CALIBRATION_DIR}/table"),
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
        res(f"{CALIBRATION_DIR}/calibration.png"),
