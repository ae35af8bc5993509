"""Snakemake script: the slab study's dataset, figure and table."""

from intruders.config import load_study
from intruders.studies.slab.products import write_slab_products

study = load_study(snakemake.config, check_engine=False)
write_slab_products(study, snakemake.input.runs, snakemake.input.reference,
                    snakemake.output, snakemake.params.stand_ins)
