"""Snakemake script: supplement figure, a ladder model's curves against the reference's."""

from intruders.chart_figures import reference_comparison
from intruders.files import load_dataset

inp = snakemake.input  # noqa: F821
reference_comparison(load_dataset(inp.model), load_dataset(inp.reference),
                     load_dataset(inp.table), snakemake.wildcards.model,  # noqa: F821
                     snakemake.output.png)  # noqa: F821
