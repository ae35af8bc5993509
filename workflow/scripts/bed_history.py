"""Snakemake script: relaxation history of every bed of {model} (chunk count is data-dependent)."""

from intruders.bed_state import bed_history_dataset
from intruders.trajectory import write_atomic

ds = bed_history_dataset(snakemake.input.chunks, snakemake.input.states)  # noqa: F821
write_atomic(ds, snakemake.output[0])  # noqa: F821
