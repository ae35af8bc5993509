"""Snakemake script: supplement figure, a ladder model's curves against the reference's."""

from intruders.figures.charts import reference_comparison
from intruders.files import load_dataset

inp = snakemake.input
reference_comparison(load_dataset(inp.model), load_dataset(inp.reference),
                     load_dataset(inp.table), snakemake.wildcards.model,
                     snakemake.output.png)
