"""Snakemake script: the sensitivity study's dataset, figure and summary."""

from intruders.config import resolve_config
from intruders.studies.sensitivity.products import write_sensitivity_products

study = resolve_config(snakemake.config, check_engine=False)
write_sensitivity_products(study, snakemake.input.runs, snakemake.output)
