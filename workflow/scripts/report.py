"""Snakemake script: the claims report of {model} (markdown, and HTML for the Snakemake report),
with the committed calibration and ladder tables' word on how far to trust it, and the claims
read at the paper's last frame beside the finals at rest."""

from intruders import claims, claims_report
from intruders.files import load_dataset, write_text

ds = load_dataset(snakemake.input.dataset)  # noqa: F821
tables = {key: load_dataset(paths[0]) if len(paths) else None
          for key, paths in (("calibration", snakemake.input.calibration),  # noqa: F821
                             ("ladder", snakemake.input.ladder))}  # noqa: F821
note = claims_report.fidelity_note(snakemake.wildcards.model, tables["calibration"],  # noqa: F821
                                   tables["ladder"])
markdown = claims_report.report_markdown(ds, claims.evaluate(ds), note,
                                         claims.last_frame_claims(ds))
write_text(snakemake.output.md, markdown)  # noqa: F821
write_text(snakemake.output.html, claims_report.report_html(markdown))  # noqa: F821
