"""Snakemake script: all runs of {model} into one dataset."""

from intruders.analysis.aggregate import aggregate_runs
from intruders.simulate.trajectory import write_atomic

ds = aggregate_runs(snakemake.input.runs, snakemake.wildcards.model)
write_atomic(ds, snakemake.output[0])
