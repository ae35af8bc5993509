"""Markdown tables come from one helper (tabulate underneath): its two rules, cells as written,
and no table joined by hand anywhere else in the package, the rules or the benchmarks."""

from __future__ import annotations

import re

from intruders.figures.tables import markdown_table

#: a string literal opening a table row or rule, or cells joined with pipes
HAND_JOINED = re.compile(r"""["']\| |" \| "\.join|" --- \|""")


def test_the_docs_rule_is_three_dashes_per_column_whatever_the_width():
    lines = markdown_table(["key", "a long header"], [("`x`", "0.000"), ("", "a \\| b")],
                           short_rule=True)
    assert lines == ["| key | a long header |", "| --- | --- |", "| `x` | 0.000 |",
                     "|  | a \\| b |"]


def test_the_studies_rule_spans_each_column():
    assert markdown_table(["n", "value"], [(1, "2.50")])[1] == "|-----|---------|"


def test_no_table_is_joined_by_hand(root):
    files = [*(root / "src/intruders").rglob("*.py"), *(root / "benchmarks").glob("*.py"),
             *(root / "workflow").rglob("*.smk"), *(root / "workflow").rglob("*.py")]
    hand = [f"{path.relative_to(root)}:{number}"
            for path in files if path.name != "tables.py"
            for number, line in enumerate(path.read_text(encoding="utf-8").splitlines(), 1)
            if HAND_JOINED.search(line)]
    assert len(files) > 50
    assert not hand, f"tables joined by hand (use intruders.figures.tables.markdown_table): {hand}"
