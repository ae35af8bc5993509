"""Snakemake script: the stability dataset, map and summary of a sweep."""

from intruders.config import load_study
from intruders.studies.stability.analysis import map_products

study = load_study(snakemake.config, check_engine=False)  # noqa: F821
map_products(snakemake.input, study.section("stability"), study, snakemake.output)  # noqa: F821
