"""Snakemake script: render of a relaxed bed of {model}."""

from intruders.figures.particles import bed_render

bed_render(snakemake.input[0], snakemake.output.png, snakemake.params.width_m)
