"""Snakemake script: a model's ladder runs in one dataset, with benchmark CPU per run."""

from intruders.analysis.aggregate import aggregate_runs, attach_benchmarks
from intruders.simulate.trajectory import write_atomic

ds = aggregate_runs(snakemake.input.runs, snakemake.wildcards.model)
ds = attach_benchmarks(ds, snakemake.input.runs, snakemake.input.benchmarks)
write_atomic(ds, snakemake.output[0])
