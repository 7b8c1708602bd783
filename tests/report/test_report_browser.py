"""The HTML report in a real browser: headless Chromium loads it from disk with networking off,
takes a screenshot, and a check script (injected into a copy of the page) reports whether every image
decoded and whether any error was raised; the page itself must log nothing to the console.

Skipped with a message where Chromium is absent (Debian packages ``chromium``, ``chromium-driver``;
``.ci/run`` installs them)."""

import json
import os
import re
import shutil
import subprocess
from pathlib import Path

import numpy as np
import pytest

pytestmark = pytest.mark.browser

CHROMIUM = shutil.which("chromium") or shutil.which("chromium-browser") or shutil.which("google-chrome")
FLAGS = ["--headless", "--no-sandbox", "--disable-gpu", "--no-first-run", "--disable-background-networking",
         "--disable-component-update", "--disable-sync", "--disable-quic", "--disable-extensions",
         "--hide-scrollbars", "--enable-logging=stderr", "--v=0"]

CHECK = """<script>
window.__errors = [];
window.addEventListener("error", function (e) {
  var t = e.target;
  window.__errors.push(t && t.tagName ? "failed to load " + t.tagName : "script error: " + e.message);
}, true);
["error", "warn"].forEach(function (level) {
  var original = console[level];
  console[level] = function () { window.__errors.push(level + ": " + Array.from(arguments).join(" "));
                                 original.apply(console, arguments); };
});
window.addEventListener("load", function () {
  // At the load event every image has finished loading; a loaded image with a natural size decoded.
  var images = Array.from(document.images);
  var bad = images.filter(function (i) {
    return !(i.complete && i.naturalWidth > 0 && i.naturalHeight > 0); });
  var out = document.createElement("pre");
  out.id = "__check";
  out.textContent = JSON.stringify({images: images.length, undecoded: bad.length, errors: window.__errors,
    title: document.title, sections: document.querySelectorAll("section").length,
    // elements the page's markup made (the explorer's script draws inside its [data-live] boxes)
    elements: Array.from(document.getElementsByTagName("*")).filter(function (e) {
      return !(e.parentElement && e.parentElement.closest("[data-live]")); }).length,
    width: document.documentElement.scrollWidth});
  document.body.appendChild(out);
});
</script>"""


def _chromium(args, profile: Path, timeout=90):
    if CHROMIUM is None:
        # the browser tests are part of the suite: a machine without the browser fails them, unless the
        # user opts out explicitly (ROTORSTUDY_NO_BROWSER=1, reported as a skip)
        if os.environ.get("ROTORSTUDY_NO_BROWSER") == "1":
            pytest.skip("ROTORSTUDY_NO_BROWSER=1: browser tests not run")
        pytest.fail("headless Chromium not found (Debian packages chromium, chromium-driver); "
                    "set ROTORSTUDY_NO_BROWSER=1 to skip the browser tests")
    cmd = [CHROMIUM, *FLAGS, f"--user-data-dir={profile}", *args]
    return subprocess.run(cmd, capture_output=True, text=True, timeout=timeout)


def _page_check(html: Path, tmp_path: Path) -> dict:
    """Load a copy of the page with the check script first in <head>; return what it found."""
    copy = tmp_path / f"checked-{html.name}"
    text = html.read_text(encoding="utf-8").replace("<head>", "<head>\n" + CHECK, 1)
    copy.write_text(text, encoding="utf-8")
    done = _chromium(["--virtual-time-budget=10000", "--dump-dom", copy.as_uri()], tmp_path / "profile-check")
    found = re.search(r'<pre id="__check">(.*?)</pre>', done.stdout, re.S)
    assert found, f"the check script did not run; chromium said: {done.stderr[-2000:]}"
    return json.loads(found.group(1).replace("&quot;", '"').replace("&amp;", "&"))


def _start_tags(text: str) -> int:
    from html.parser import HTMLParser

    class Count(HTMLParser):
        n = 0

        def handle_starttag(self, tag, attrs):
            self.n += 1

    counter = Count()
    counter.feed(text)
    return counter.n


def _console_lines(stderr: str) -> list[str]:
    return [line for line in stderr.splitlines() if ":CONSOLE" in line]


def test_report_opens_in_chromium_with_all_images_and_no_errors(built, tmp_path):
    html = built.files.html
    shot = tmp_path / "report.png"
    done = _chromium(["--window-size=1280,8000", f"--screenshot={shot}", html.as_uri()], tmp_path / "profile")
    assert shot.is_file(), done.stderr[-2000:]
    assert _console_lines(done.stderr) == []
    import matplotlib.image

    pixels = matplotlib.image.imread(shot)
    assert pixels.shape[0] == 8000 and pixels.shape[1] == 1280
    assert np.std(pixels[..., :3]) > 0.05                       # not a blank page
    keep = Path(__file__).resolve().parents[2] / "results" / "report-browser-screenshot.png"
    if keep.parent.is_dir():                                     # for a human to look at (git-ignored)
        shutil.copy(shot, keep)

    result = _page_check(html, tmp_path)
    assert result["errors"] == []
    assert result["images"] == len(built.doc.figures()) > 5
    assert result["undecoded"] == 0
    assert result["sections"] == len(built.doc.sections)
    assert result["title"] == built.doc.title
    assert result["width"] <= 1280                                # no horizontal overflow at desktop width
    # The browser's HTML5 parser built exactly the elements the page writes (a mis-nested or unclosed
    # tag makes it add or move elements): the start tags, plus the check script (what the explorer's
    # script draws inside its [data-live] boxes is not counted).
    assert result["elements"] == _start_tags(html.read_text(encoding="utf-8")) + 1


def test_the_check_catches_a_broken_image_and_a_console_error(tmp_path):
    page = tmp_path / "broken.html"
    page.write_text('<!DOCTYPE html><html lang="en"><head><title>b</title></head><body>'
                    '<img src="missing.png" alt="x"><script>console.error("boom")</script></body></html>')
    result = _page_check(page, tmp_path)
    assert result["undecoded"] == 1
    assert any("boom" in e for e in result["errors"])
    assert any("failed to load IMG" in e for e in result["errors"])
    done = _chromium(["--dump-dom", page.as_uri()], tmp_path / "profile-2")
    assert _console_lines(done.stderr)


def test_report_prints_to_pdf_on_several_a4_pages(built, tmp_path):
    pdf = tmp_path / "report.pdf"
    done = _chromium(["--no-pdf-header-footer", f"--print-to-pdf={pdf}", built.files.html.as_uri()],
                     tmp_path / "profile-pdf")
    assert pdf.is_file(), done.stderr[-2000:]
    data = pdf.read_bytes()
    assert data.startswith(b"%PDF-")
    pages = max(int(n) for n in re.findall(rb"/Count (\d+)", data))
    assert pages >= 3                                     # the page breaks into several printed pages
    # A4 portrait (the print stylesheet's @page): 595 x 842 pt
    box = re.search(rb"/MediaBox\s*\[\s*0 0 ([\d.]+) ([\d.]+)\s*\]", data)
    assert box and abs(float(box.group(1)) - 595.3) < 2 and abs(float(box.group(2)) - 841.9) < 2
