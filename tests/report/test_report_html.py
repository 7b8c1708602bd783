"""The HTML page: well-formed HTML5 (checked with the standard library's html.parser), self-contained
(every image a data URI, no external reference), printable (a print stylesheet); the Markdown's
figure references resolve; CSV/Parquet/PNG/SVG exports exist."""

import base64
import re
from html.parser import HTMLParser

import pandas as pd

VOID = {"area", "base", "br", "col", "embed", "hr", "img", "input", "link", "meta", "source", "track", "wbr"}
# The HTML5 elements the report may use (WHATWG HTML, section 4); anything else is a defect.
HTML5 = VOID | {"html", "head", "title", "style", "body", "header", "nav", "main", "section", "footer",
                "h1", "h2", "h3", "p", "a", "div", "figure", "figcaption", "table", "thead", "tbody", "tr",
                "th", "td", "pre", "span", "strong", "em", "ul", "li", "code", "script"}


class Checker(HTMLParser):
    """Tag balance, unique ids, alt text, external references."""

    def __init__(self):
        super().__init__(convert_charrefs=True)
        self.stack, self.problems, self.ids, self.images, self.doctype = [], [], set(), [], None
        self.external = []

    def handle_decl(self, decl):
        self.doctype = decl

    def handle_starttag(self, tag, attrs):
        attrs = dict(attrs)
        if tag not in HTML5:
            self.problems.append(f"not an HTML5 element the report should use: {tag}")
        if "id" in attrs:
            if attrs["id"] in self.ids:
                self.problems.append(f"duplicate id {attrs['id']}")
            self.ids.add(attrs["id"])
        for name in ("src", "href"):
            value = attrs.get(name)
            if value and re.match(r"^(https?:)?//", value):
                self.external.append(value)
        if tag == "img":
            self.images.append(attrs)
            if not attrs.get("alt"):
                self.problems.append("img without alt")
        if tag == "link" or (tag == "script" and "src" in attrs):  # inline scripts only (the explorer)
            self.external.append(f"<{tag}>")
        if tag not in VOID:
            self.stack.append((tag, self.getpos()))

    def handle_startendtag(self, tag, attrs):
        self.handle_starttag(tag, attrs)
        if tag not in VOID:
            self.stack.pop()

    def handle_endtag(self, tag):
        if tag in VOID:
            self.problems.append(f"end tag for void element {tag}")
            return
        if not self.stack or self.stack[-1][0] != tag:
            self.problems.append(f"unexpected </{tag}> at {self.getpos()}, open: {self.stack[-1:]}")
            return
        self.stack.pop()


def _check(text):
    checker = Checker()
    checker.feed(text)
    checker.close()
    return checker


def test_html_is_well_formed_and_self_contained(built):
    text = built.files.html.read_text(encoding="utf-8")
    checker = _check(text)
    assert checker.doctype.lower() == "doctype html"
    assert checker.problems == []
    assert checker.stack == []
    assert checker.external == []
    assert '<html lang="en">' in text and '<meta charset="utf-8">' in text
    assert len(checker.images) == len(built.doc.figures())
    for img in checker.images:
        assert img["src"].startswith("data:image/png;base64,")
        png = base64.b64decode(img["src"].split(",", 1)[1])
        assert png[:8] == b"\x89PNG\r\n\x1a\n"
        assert int(img["width"]) > 100 and int(img["height"]) > 100


def test_html_has_print_stylesheet_and_section_anchors(built):
    text = built.files.html.read_text(encoding="utf-8")
    assert "@media print" in text and "break-inside: avoid" in text
    for section in built.doc.sections:
        assert f'href="#{section.id}"' in text and f'<section id="{section.id}">' in text


def test_checker_catches_broken_markup():
    assert _check("<div><p>x</div>").problems
    assert _check('<img src="a.png">').problems == ["img without alt"]
    assert _check('<img alt="a" src="https://example.org/a.png">').external
    assert _check('<script src="explorer.js"></script>').external


def test_text_is_escaped():
    from workflows.report.document import Document, Section, Text
    from workflows.report.html import render_html

    html = render_html(Document("a <b> & c", "", [Section("s", "S", [Text("<script>x</script>")])]))
    assert "<script>" not in html and "&lt;script&gt;" in html
    assert _check(html).problems == []


def test_markdown_references_existing_figures(built):
    md = built.files.markdown.read_text(encoding="utf-8")
    refs = re.findall(r"!\[[^\]]*\]\(([^)]+)\)", md)
    assert len(refs) == len(built.doc.figures())
    for ref in refs:
        assert (built.files.folder / ref).is_file()
        assert (built.files.folder / ref).with_suffix(".svg").is_file()
    assert "| Output | Units | Baseline |" in md


def test_every_table_as_csv_and_evaluations_as_csv_and_parquet(built):
    names = {p.stem for p in built.files.tables}
    assert names == {t.name for t in built.doc.tables()}
    csv = pd.read_csv(built.files.folder / "evaluations.csv")
    parquet = pd.read_parquet(built.files.folder / "evaluations.parquet")
    assert len(csv) == len(parquet) == len(built.campaign.records)
    assert {"key", "status", "cruise_speed_kt", "fuel_kg"} <= set(parquet.columns)
    ok = parquet[parquet["status"] == "ok"]
    assert ok["fuel_kg"].notna().all()
