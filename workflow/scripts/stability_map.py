"""Snakemake script: the stability dataset, map and summary of one base model's sweep."""

from intruders.config import resolve_config
from intruders.studies.stability.products import map_products

study = resolve_config(snakemake.config, check_engine=False)
sweep, base = study.section("stability"), snakemake.wildcards.base
map_products(snakemake.input, sweep, base, study, snakemake.output)
