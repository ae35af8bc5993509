"""Snakemake script: particle snapshots of {scene} for {model} (paper Figs. 2, 6, 7)."""

from intruders.particle_figures import snapshots

snapshots(snakemake.input.run, snakemake.input.snapshots, snakemake.output.png,  # noqa: F821
          snakemake.params.width_m)  # noqa: F821
