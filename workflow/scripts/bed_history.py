"""Snakemake script: relaxation history of every bed of {model} (chunk count is data-dependent)."""

from intruders.simulate.bed_state import bed_history_dataset
from intruders.simulate.trajectory import write_atomic

ds = bed_history_dataset(snakemake.input.chunks, snakemake.input.states)
write_atomic(ds, snakemake.output[0])
