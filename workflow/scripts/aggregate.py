"""Snakemake script: all runs of {model} into one dataset."""

from intruders.aggregate import aggregate_runs
from intruders.trajectory import write_atomic

ds = aggregate_runs(snakemake.input.runs, snakemake.wildcards.model)  # noqa: F821
write_atomic(ds, snakemake.output[0])  # noqa: F821
