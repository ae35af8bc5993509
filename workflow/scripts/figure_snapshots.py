"""Snakemake script: particle snapshots of {scene} for {model} (paper Figs. 2, 6, 7)."""

from intruders.figures.particles import snapshots

snapshots(snakemake.input.run, snakemake.input.snapshots, snakemake.output.png,
          snakemake.params.width_m)
