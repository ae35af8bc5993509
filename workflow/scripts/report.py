"""Snakemake script: the claims report of {model} (markdown, and HTML for the Snakemake report),
with the committed calibration and ladder tables' word on how far to trust it, and the claims
read at the paper's last frame beside the finals at rest."""

from intruders.analysis import claims
from intruders.files import load_dataset, write_text
from intruders.studies import report as claims_report

ds = load_dataset(snakemake.input.dataset)
tables = {key: load_dataset(paths[0]) if len(paths) else None
          for key, paths in (("calibration", snakemake.input.calibration),
                             ("ladder", snakemake.input.ladder))}
note = claims_report.fidelity_note(snakemake.wildcards.model, tables["calibration"],
                                   tables["ladder"], snakemake.params.stand_in)
markdown = claims_report.report_markdown(ds, claims.evaluate(ds), note,
                                         claims.last_frame_claims(ds))
write_text(snakemake.output.md, markdown)
write_text(snakemake.output.html, claims_report.report_html(markdown))
