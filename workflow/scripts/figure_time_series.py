"""Snakemake script: paper Fig. 4, 5 or 8 (twins against singles) for {model}."""

import xarray as xr

from intruders.figures import twins_time_series

twins_time_series(xr.load_dataset(snakemake.input[0]), snakemake.wildcards.quantity,  # noqa: F821
                  snakemake.output.png)  # noqa: F821
