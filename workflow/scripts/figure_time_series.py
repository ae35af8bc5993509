"""Snakemake script: paper Fig. 4, 5 or 8 (twins against singles) for {model}."""

from intruders.figures.paper_figures import twins_time_series
from intruders.files import load_dataset

twins_time_series(load_dataset(snakemake.input[0]), snakemake.wildcards.quantity,
                  snakemake.output.png)
