"""Snakemake script: the claims report of {model}."""

from pathlib import Path

import xarray as xr

from intruders.claims import evaluate, report_markdown

ds = xr.load_dataset(snakemake.input[0])  # noqa: F821
Path(snakemake.output[0]).write_text(report_markdown(ds, evaluate(ds)))  # noqa: F821
