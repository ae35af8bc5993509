"""Snakemake script: final displacement against x0 for {model}."""

from intruders.figures.paper_figures import x0_sweep
from intruders.files import load_dataset

x0_sweep(load_dataset(snakemake.input[0]), snakemake.output.png)
