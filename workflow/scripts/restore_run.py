"""Snakemake script: a committed run (and its benchmark) copied back into the results."""

from intruders.files import copy_file, write_text

copy_file(snakemake.input.run, snakemake.output.run)
copy_file(snakemake.input.benchmark, snakemake.output.benchmark)
write_text(snakemake.log[0], f"restored from {snakemake.input.run}\n")
