"""Snakemake script: the sensitivity study's dataset, figure and summary."""

from intruders.config import load_study
from intruders.studies.sensitivity.products import write_sensitivity_products

study = load_study(snakemake.config, check_engine=False)
write_sensitivity_products(study, snakemake.input.runs, snakemake.output)
