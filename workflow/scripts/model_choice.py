"""Snakemake script: which model runs each scene, why, and the ladder's error behind it."""

from intruders.files import load_dataset, write_text
from intruders.studies.report import model_choice_markdown

ladder = load_dataset(snakemake.input.ladder[0]) if snakemake.input.ladder else None
write_text(snakemake.output[0], model_choice_markdown(list(snakemake.params.rows), ladder,
                                                     dict(snakemake.params.stand_ins),
                                                     list(snakemake.params.stopped)))
