"""Snakemake script: the calibration's dataset, figure and table."""

from intruders.config import resolve_config
from intruders.studies.calibration.products import write_calibration_products

study = resolve_config(snakemake.config, check_engine=False)
write_calibration_products(study, snakemake.input.runs, snakemake.output,
                           snakemake.params.stand_ins)
