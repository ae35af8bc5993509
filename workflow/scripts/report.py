"""Snakemake script: the claims report of {model} (markdown, and HTML for the Snakemake report)."""

from intruders.claims import evaluate, report_html, report_markdown
from intruders.files import load_dataset, write_text

ds = load_dataset(snakemake.input[0])  # noqa: F821
markdown = report_markdown(ds, evaluate(ds))
write_text(snakemake.output.md, markdown)  # noqa: F821
write_text(snakemake.output.html, report_html(markdown))  # noqa: F821
