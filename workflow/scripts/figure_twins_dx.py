"""Snakemake script: paper Fig. 4 (twins' dx against single intruders) for {model}."""

import xarray as xr

from intruders.figures import twins_dx_figure

twins_dx_figure(xr.load_dataset(snakemake.input[0]), snakemake.output.png)  # noqa: F821
