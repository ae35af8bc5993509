# The calibration: candidate reference models release the calibration scenes on their beds; the
# table measures each against the paper's numbers.  Target: `snakemake --cores 2 calibration`.


rule calibration_table:
    input:
        runs=study_runs("calibration"),
    output:
        data=res("calibration/calibration.nc"),
        png=report(res("calibration/calibration.png"), category="calibration"),
        pdf=res("calibration/calibration.pdf"),
        summary=res("calibration/calibration.md"),
    log:
        res("logs/calibration/table.log"),
    conda:
        "../../envs/analysis.yaml"
    script:
        "../scripts/calibration.py"


rule calibration:
    input:
        res("calibration/calibration.png"),
