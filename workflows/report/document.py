"""The report as a document: sections made of paragraphs, tables and figures, independent of the
output format (:mod:`workflows.report.html` and :mod:`workflows.report.markdown` render it)."""

from __future__ import annotations

from dataclasses import dataclass, field

from workflows.report.figures import Figure
from workflows.report.tables import Table


@dataclass(frozen=True)
class Text:
    """A paragraph of plain text (rendered escaped)."""

    text: str


@dataclass(frozen=True)
class Interactive:
    """A block for the HTML page only (the Pareto explorer): its markup, inlined as is, and the plain
    text that stands in for it in Markdown."""

    name: str
    html: str
    fallback: str = ""


Block = Text | Table | Figure | Interactive


@dataclass(frozen=True, eq=False)
class Section:
    """One report section: an anchor id, a title and its blocks in reading order."""

    id: str
    title: str
    blocks: list[Block] = field(default_factory=list)

    def tables(self) -> list[Table]:
        return [b for b in self.blocks if isinstance(b, Table)]

    def figures(self) -> list[Figure]:
        return [b for b in self.blocks if isinstance(b, Figure)]


@dataclass(frozen=True, eq=False)
class Document:
    """The whole report."""

    title: str
    subtitle: str
    sections: list[Section]

    def tables(self) -> list[Table]:
        return [t for s in self.sections for t in s.tables()]

    def figures(self) -> list[Figure]:
        return [f for s in self.sections for f in s.figures()]

    def section(self, id: str) -> Section | None:
        return next((s for s in self.sections if s.id == id), None)
