"""Snakemake script: paper Fig. 3 (trajectories) for {model}."""

from intruders.figures.paper_figures import trajectories
from intruders.files import load_dataset

trajectories(load_dataset(snakemake.input[0]), snakemake.output.png)
