"""The reports' Markdown tables, by ``tabulate`` (GitHub's pipe format): one helper, so every
study, generated doc and benchmark writes its tables alike.  Cells are taken as written: no
number parsing ("0.000" stays "0.000") and no padding (a claim's cell runs to hundreds of
characters: padding every row to it would triple a report for no reader); a cell that may hold a
pipe is escaped by its caller."""

from __future__ import annotations

from collections.abc import Iterable, Sequence

from tabulate import DataRow, TableFormat, tabulate


def _short_rule(widths: list[int], _aligns: list[str]) -> str:
    return "|" + " --- |" * len(widths)


#: GitHub's format with the header's rule ``| --- |`` per column, whatever the column's width:
#: the generated docs' and the benchmarks' tables, committed with that rule, whose diffs then
#: show only the rows that changed
_SHORT_RULE = TableFormat(lineabove=None, linebelowheader=_short_rule, linebetweenrows=None,
                          linebelow=None, headerrow=DataRow("|", "|", "|"),
                          datarow=DataRow("|", "|", "|"), padding=1, with_header_hide=None)


def markdown_table(header: Sequence[str], rows: Iterable[Sequence[object]], *,
                   short_rule: bool = False) -> list[str]:
    """The table's lines: the header, its rule, one line per row.  ``short_rule`` writes the
    rule as ``| --- |`` per column (the docs' and benchmarks' tables); without it the rule spans
    each column (the studies' published tables, as they were published)."""
    text = tabulate([[str(cell) for cell in row] for row in rows], headers=list(header),
                    tablefmt=_SHORT_RULE if short_rule else "github", disable_numparse=True,
                    stralign=None)
    return text.splitlines()
