"""The reports' Markdown tables, by ``tabulate`` (GitHub's pipe format): one helper, so every
study writes its tables alike.  Cells are taken as written: no number parsing ("0.000" stays
"0.000") and no padding (a claim's cell runs to hundreds of characters: padding every row to it
would triple a report for no reader); a cell that may hold a pipe is escaped by its caller."""

from __future__ import annotations

from collections.abc import Iterable, Sequence

from tabulate import tabulate


def markdown_table(header: Sequence[str], rows: Iterable[Sequence[object]]) -> list[str]:
    """The table's lines: the header, its rule, one line per row."""
    text = tabulate([[str(cell) for cell in row] for row in rows], headers=list(header),
                    tablefmt="github", disable_numparse=True, stralign=None)
    return text.splitlines()
