"""Snakemake script: error against cost over the ladder, chart, table and summary."""

from intruders.files import load_dataset
from intruders.studies.ladder.products import write_ladder_products

params = snakemake.params
paths = snakemake.input.datasets
datasets = {m: load_dataset(p) for m, p in zip(params.models, paths, strict=True)}
write_ladder_products(datasets, params.reference, params.scenes, params.tolerance,
                      snakemake.output, params.descriptions, params.beds,
                      params.convergence, params.baselines)
