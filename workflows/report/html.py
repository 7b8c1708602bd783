"""A :class:`~workflows.report.document.Document` as one self-contained HTML5 page: figures embedded as
PNG data URIs, CSS inline (with a print stylesheet), no external resource, so that it reads the same
offline, in a browser and on paper. The only script is the Pareto explorer's
(:mod:`workflows.report.explorer`), inlined with its data; the static figures stay for print."""

from __future__ import annotations

import base64
import struct
from html import escape

from workflows.report.document import Document, Interactive, Text
from workflows.report.figures import Figure
from workflows.report.tables import Table

CSS = """
:root { --ink: #1d232a; --muted: #5b6570; --rule: #d5dbe1; --band: #f4f6f8; --accent: #1f5f99; }
* { box-sizing: border-box; }
body { font: 15px/1.5 system-ui, -apple-system, "Segoe UI", Roboto, "DejaVu Sans", sans-serif;
       color: var(--ink); margin: 0; background: #fff; }
header.top { background: var(--accent); color: #fff; padding: 1.2rem 2rem; }
header.top h1 { margin: 0; font-size: 1.6rem; }
header.top p { margin: .3rem 0 0; opacity: .9; }
nav.toc { padding: .6rem 2rem; border-bottom: 1px solid var(--rule); background: var(--band); }
nav.toc a { margin-right: 1.2rem; color: var(--accent); text-decoration: none; white-space: nowrap; }
main { max-width: 1100px; margin: 0 auto; padding: 1rem 2rem 3rem; }
section { margin-top: 1.5rem; }
h2 { border-bottom: 2px solid var(--accent); padding-bottom: .2rem; font-size: 1.3rem; }
h3 { font-size: 1.05rem; margin: 1.2rem 0 .4rem; }
p.caption, figcaption { color: var(--muted); font-size: .88rem; margin: .3rem 0 0; }
.table-wrap { overflow-x: auto; margin: .4rem 0 1rem; }
table { border-collapse: collapse; font-size: .88rem; }
th, td { border: 1px solid var(--rule); padding: .25rem .55rem; vertical-align: top; }
thead th { background: var(--band); text-align: left; }
td.num { text-align: right; font-variant-numeric: tabular-nums; white-space: nowrap; }
tbody tr:nth-child(even) td { background: #fafbfc; }
figure { margin: 1rem 0 1.5rem; }
figure img { max-width: 100%; height: auto; border: 1px solid var(--rule); }
footer { color: var(--muted); font-size: .8rem; border-top: 1px solid var(--rule); padding: .8rem 2rem; }
.explorer { border: 1px solid var(--rule); padding: .2rem 1rem 1rem; margin: 1rem 0; }
.explorer-grid { display: grid; grid-template-columns: repeat(auto-fit, minmax(460px, 1fr)); gap: .6rem; }
.explorer-plot svg { max-width: 100%; height: auto; font-family: inherit; }
.explorer-pt { cursor: pointer; }
.explorer-pt.explorer-on { stroke: #d62728; stroke-width: 3; }
.explorer-panel table { font-size: .8rem; margin-bottom: .4rem; }
.explorer-panel h4 { margin: .3rem 0; font-size: .95rem; }
.explorer-design td { padding: .1rem .4rem; }
.explorer-bar { display: inline-block; position: relative; width: 120px; height: 8px; background: var(--band);
                border: 1px solid var(--rule); }
.explorer-bar b, .explorer-bar i { position: absolute; top: -3px; height: 12px; }
.explorer-bar b { width: 4px; margin-left: -2px; background: #d62728; }
.explorer-bar i { width: 2px; margin-left: -1px; background: #888; }
.explorer-bounds { color: var(--muted); }
.explorer-trade { margin: .8rem 0 .3rem; }
.explorer-trade input { width: min(420px, 90%); vertical-align: middle; }
.explorer-legend { font-size: .8rem; color: var(--muted); margin: 0; }
@media print {
  .explorer { display: none; }
  @page { size: A4; margin: 15mm; }
  body { font-size: 10.5pt; }
  header.top { background: none; color: var(--ink); padding: 0 0 .5rem; border-bottom: 2px solid #000; }
  nav.toc { display: none; }
  main { max-width: none; padding: 0; }
  section { break-before: auto; }
  h2, h3 { break-after: avoid; }
  figure, table, .table-wrap { break-inside: avoid; }
  .table-wrap { overflow: visible; }
  figure img { max-height: 230mm; border: none; }
  tbody tr:nth-child(even) td { background: none; }
}
"""


def png_size(png: bytes) -> tuple[int, int]:
    """Width and height in pixels from a PNG's IHDR chunk (PNG spec, sec. 11.2.2)."""
    width, height = struct.unpack(">II", png[16:24])
    return width, height


def _is_number(value: object) -> bool:
    import numbers

    return isinstance(value, numbers.Number) and not isinstance(value, bool)


def table_html(table: Table) -> str:
    head = "".join(f'<th scope="col">{escape(str(c))}</th>' for c in table.frame.columns)
    body = []
    raw_rows = list(table.frame.itertuples(index=False, name=None))
    for raw, text in zip(raw_rows, table.text_rows(), strict=True):
        cells = "".join(
            f'<td class="num">{escape(t)}</td>' if _is_number(v) else f"<td>{escape(t)}</td>"
            for v, t in zip(raw, text, strict=True)
        )
        body.append(f"<tr>{cells}</tr>")
    caption = f'<p class="caption">{escape(table.caption)}</p>' if table.caption else ""
    return (f'<h3 id="table-{escape(table.name)}">{escape(table.title)}</h3>\n'
            f'<div class="table-wrap"><table><thead><tr>{head}</tr></thead>'
            f'<tbody>{"".join(body)}</tbody></table></div>{caption}')


def figure_html(figure: Figure) -> str:
    width, height = png_size(figure.png)
    data = base64.b64encode(figure.png).decode("ascii")
    caption = escape(figure.title + (". " + figure.caption if figure.caption else ""))
    return (f'<figure id="figure-{escape(figure.name)}"><img src="data:image/png;base64,{data}" '
            f'width="{width}" height="{height}" alt="{escape(figure.title)}">'
            f"<figcaption>{caption}</figcaption></figure>")


def render_html(document: Document, *, footer: str = "") -> str:
    """The whole page as text."""
    toc = "".join(f'<a href="#{escape(s.id)}">{escape(s.title)}</a>' for s in document.sections)
    parts = []
    for section in document.sections:
        blocks = []
        for block in section.blocks:
            if isinstance(block, Text):
                blocks.append(f"<p>{escape(block.text)}</p>")
            elif isinstance(block, Table):
                blocks.append(table_html(block))
            elif isinstance(block, Figure):
                blocks.append(figure_html(block))
            elif isinstance(block, Interactive):
                blocks.append(block.html)
        parts.append(f'<section id="{escape(section.id)}">\n<h2>{escape(section.title)}</h2>\n'
                     + "\n".join(blocks) + "\n</section>")
    subtitle = f"<p>{escape(document.subtitle)}</p>" if document.subtitle else ""
    foot = f"<footer>{escape(footer)}</footer>" if footer else ""
    return (
        "<!DOCTYPE html>\n"
        '<html lang="en">\n<head>\n<meta charset="utf-8">\n'
        '<meta name="viewport" content="width=device-width, initial-scale=1">\n'
        f"<title>{escape(document.title)}</title>\n<style>{CSS}</style>\n</head>\n<body>\n"
        f'<header class="top"><h1>{escape(document.title)}</h1>{subtitle}</header>\n'
        f'<nav class="toc" aria-label="Sections">{toc}</nav>\n<main>\n'
        + "\n".join(parts)
        + f"\n</main>\n{foot}\n</body>\n</html>\n"
    )
