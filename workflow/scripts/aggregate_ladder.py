"""Snakemake script: a model's ladder runs in one dataset, with benchmark CPU per run."""

from intruders.aggregate import aggregate_runs, attach_benchmarks
from intruders.trajectory import write_atomic

ds = aggregate_runs(snakemake.input.runs, snakemake.wildcards.model)  # noqa: F821
ds = attach_benchmarks(ds, snakemake.input.runs, snakemake.input.benchmarks)  # noqa: F821
write_atomic(ds, snakemake.output[0])  # noqa: F821
