"""Snakemake script: the slab study's dataset, figure and table."""

from intruders.config import resolve_config
from intruders.studies.slab.products import write_slab_products

study = resolve_config(snakemake.config, check_engine=False)
write_slab_products(study, snakemake.input.runs, snakemake.input.reference,
                    snakemake.output, snakemake.params.stand_ins)
