"""Snakemake script: the claims report of {model} (markdown, and HTML for the Snakemake report),
with the committed calibration and ladder tables' word on how far to trust it."""

from intruders.claims import evaluate, fidelity_note, report_html, report_markdown
from intruders.files import load_dataset, write_text

ds = load_dataset(snakemake.input.dataset)  # noqa: F821
tables = {key: load_dataset(paths[0]) if len(paths) else None
          for key, paths in (("calibration", snakemake.input.calibration),  # noqa: F821
                             ("ladder", snakemake.input.ladder))}  # noqa: F821
note = fidelity_note(snakemake.wildcards.model, tables["calibration"], tables["ladder"])  # noqa: F821
markdown = report_markdown(ds, evaluate(ds), note)
write_text(snakemake.output.md, markdown)  # noqa: F821
write_text(snakemake.output.html, report_html(markdown))  # noqa: F821
