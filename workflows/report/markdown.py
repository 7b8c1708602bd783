"""A :class:`~workflows.report.document.Document` as Markdown (GitHub-flavoured pipe tables) for a
README or a paper draft; figures are referenced as files (``figures/<name>.png``, SVG beside it).

Every text that reaches the page (study name and description, simulator messages, table cells,
titles) is plain text, escaped as the HTML report escapes it: ``&``, ``<`` and ``>`` become entities,
so no raw HTML (``<script>``, ``<img onerror=...>``) or autolink survives; the Markdown punctuation
that could start a link, an image, emphasis, code or a table cell is backslash-escaped (CommonMark
0.31, section 2.4, "Backslash escapes"), and so is a character that would open a block at the start
of a line (heading, list, quote)."""

from __future__ import annotations

import re

from workflows.report.document import Document, Interactive, Text
from workflows.report.figures import Figure
from workflows.report.tables import Table

_INLINE = str.maketrans({
    "&": "&amp;", "<": "&lt;", ">": "&gt;",
    "\\": "\\\\", "`": "\\`", "*": "\\*", "_": "\\_", "[": "\\[", "]": "\\]", "|": "\\|", "~": "\\~",
})
_BLOCK_START = re.compile(r"^([#+=-]|\d+(?=[.)]))")


def md_inline(text: object) -> str:
    """Plain text as Markdown text on one line (newlines become spaces)."""
    return str(text).translate(_INLINE).replace("\r", " ").replace("\n", " ")


def _escape_block_start(match: re.Match) -> str:
    """``# x`` -> ``\\# x``; ``1. x`` -> ``1\\. x`` (the digits stay, the delimiter is escaped)."""
    found = match[0]
    return found + "\\" if found[0].isdigit() else "\\" + found


def md_text(text: object) -> str:
    """A plain-text paragraph as Markdown: escaped, each line kept (hard line breaks), no line able to
    open a block (heading, list, quote, indented code)."""
    lines = [line.strip().translate(_INLINE) for line in str(text).replace("\r", "").split("\n")]
    lines = [_BLOCK_START.sub(_escape_block_start, line) for line in lines]
    return "  \n".join(lines)


def _cell(text: str) -> str:
    return md_inline(text)


def table_markdown(table: Table) -> str:
    cols = [str(c) for c in table.frame.columns]
    numeric = [table.frame[c].dtype.kind in "iuf" for c in table.frame.columns]
    lines = [f"### {md_inline(table.title)}", "", "| " + " | ".join(_cell(c) for c in cols) + " |",
             "|" + "|".join("---:" if n else "---" for n in numeric) + "|"]
    for row in table.text_rows():
        lines.append("| " + " | ".join(_cell(t) for t in row) + " |")
    if table.caption:
        lines += ["", f"*{md_inline(table.caption)}*"]
    return "\n".join(lines)


def figure_markdown(figure: Figure, folder: str) -> str:
    title = md_inline(figure.title)
    text = f"![{title}]({folder}/{figure.name}.png)"
    svg = f"[{md_inline(figure.name)}.svg]({folder}/{figure.name}.svg)"
    note = f"*{title}.* {md_inline(figure.caption)} (SVG: {svg})"
    return f"{text}\n\n{note}"


def render_markdown(document: Document, *, figure_folder: str = "figures", footer: str = "") -> str:
    """The report as Markdown text; figure files are expected under ``figure_folder``."""
    out = [f"# {md_inline(document.title)}", ""]
    if document.subtitle:
        out += [md_text(document.subtitle), ""]
    for section in document.sections:
        out += [f"## {md_inline(section.title)}", ""]
        for block in section.blocks:
            if isinstance(block, Text):
                out.append(md_text(block.text))
            elif isinstance(block, Table):
                out.append(table_markdown(block))
            elif isinstance(block, Figure):
                out.append(figure_markdown(block, figure_folder))
            elif isinstance(block, Interactive):
                out.append(f"*{md_inline(block.fallback)}*")
            out.append("")
    if footer:
        out += ["---", "", md_text(footer), ""]
    return "\n".join(out)
