"""Snakemake script: paper Fig. 3 (trajectories) for {model}."""

import xarray as xr

from intruders.figures import trajectories

trajectories(xr.load_dataset(snakemake.input[0]), snakemake.output.png)  # noqa: F821
