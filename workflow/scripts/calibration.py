"""Snakemake script: the calibration's dataset, figure and table."""

from intruders.config import load_study
from intruders.studies.calibration.products import write_calibration_products

study = load_study(snakemake.config, check_engine=False)
write_calibration_products(study, snakemake.input.runs, snakemake.output)
