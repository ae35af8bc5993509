"""Snakemake script: final displacement against x0 for {model}."""

import xarray as xr

from intruders.figures import x0_sweep

x0_sweep(xr.load_dataset(snakemake.input[0]), snakemake.output.png)  # noqa: F821
