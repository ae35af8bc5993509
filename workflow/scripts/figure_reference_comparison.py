"""Snakemake script: supplement figure, a ladder model's curves against the reference's."""

import xarray as xr

from intruders.figures import reference_comparison

inp = snakemake.input  # noqa: F821
reference_comparison(xr.load_dataset(inp.model), xr.load_dataset(inp.reference),
                     xr.load_dataset(inp.table), snakemake.wildcards.model,  # noqa: F821
                     snakemake.output.png)  # noqa: F821
