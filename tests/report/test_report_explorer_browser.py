"""The report's summary and Pareto explorer in a real browser, driven through ChromeDriver's W3C
WebDriver HTTP interface (plain ``urllib``, no client library): the page is loaded from disk with
every host name unresolvable; the summary comes before any metadata table; pointing at a front point
shows that point's values (checked against the campaign's own numbers); moving the accepted-trade
slider changes the shown design to the one the selection rule
(:func:`workflows.search.selection.select_accepted_increase`) returns for the shown increase; the
page logs nothing to the console and requests nothing but its own file and data URIs.

Skipped with a message where Chromium or ChromeDriver is absent (Debian packages ``chromium``,
``chromium-driver``; ``.ci/run`` installs both)."""

from __future__ import annotations

import json
import os

import pytest

from tests.report.conftest import VARS, Campaign, explorable
from tests.report.webdriver import CHROMIUM, DRIVER, chromedriver_session
from workflows.report.tables import format_value

pytestmark = pytest.mark.browser

ARROW_RIGHT = "\ue014"


@pytest.fixture(scope="module")
def browser(tmp_path_factory):
    if CHROMIUM is None or DRIVER is None:
        # the browser tests are part of the suite: a machine without the browser fails them, unless the
        # user opts out explicitly (ROTORSTUDY_NO_BROWSER=1, reported as a skip)
        if os.environ.get("ROTORSTUDY_NO_BROWSER") == "1":
            pytest.skip("ROTORSTUDY_NO_BROWSER=1: browser tests not run")
        pytest.fail("headless Chromium or ChromeDriver not found (Debian packages chromium, "
                    "chromium-driver); set ROTORSTUDY_NO_BROWSER=1 to skip the browser tests")
    with chromedriver_session(tmp_path_factory.mktemp("driver")) as driver:
        yield driver


class Explored:
    """A synthetic campaign whose simulated front points have stored records with ground tracks,
    reported with a Pareto model fitted on its front (:func:`tests.report.conftest.explorable`)."""

    def __init__(self, root):
        from workflows.report.assemble import build_document
        from workflows.report.collect import collect_from_records, load_study_info
        from workflows.report.export import write_report

        c = self.campaign = Campaign(root)
        self.model = explorable(c)
        self.points = c.summary["steps"]["front"]["points"]
        self.names = list(VARS)
        data = collect_from_records(load_study_info(c.study_file), c.summary, c.records, c.results)
        self.doc = build_document(data, pareto_models={"front_model": self.model})
        self.files = write_report(self.doc, data, root / "report", formats=("html",))


@pytest.fixture(scope="module")
def explored(tmp_path_factory, browser):
    page = Explored(tmp_path_factory.mktemp("explored"))
    browser.s("POST", "/url", {"url": page.files.html.as_uri()})
    return page


def test_the_summary_comes_before_any_metadata_table(browser, explored):
    order = browser.run("""
        var ids = Array.from(document.querySelectorAll('section')).map(function (s) { return s.id; });
        var summary = document.getElementById('summary');
        var meta = ['table-study', 'table-design_variables', 'table-pipeline', 'table-step_timings']
          .map(function (id) { return document.getElementById(id); });
        return {ids: ids, present: meta.map(function (m) { return m !== null; }),
                before: meta.map(function (m) { return m !== null &&
                  Boolean(summary.compareDocumentPosition(m) & Node.DOCUMENT_POSITION_FOLLOWING); })};""")
    assert order["ids"][0] == "summary" and order["ids"][-1] == "study"
    assert all(order["present"]) and all(order["before"])
    text = browser.run("return document.getElementById('summary').innerText;")
    assert "Headline results" in text and "Pareto explorer" in text


def test_pointing_at_a_front_point_shows_its_values_track_and_profile(browser, explored):
    shown = browser.run("return document.getElementById('explorer-point').innerText;")
    target = next(p for p in explored.points
                  if p.get("simulated") and f"Front point {p['index']} " not in shown)
    browser.hover(browser.element(f'.explorer-pt[data-index="{target["index"]}"]'))
    text = browser.run("return document.getElementById('explorer-point').innerText;")
    assert f"Front point {target['index']} (simulated)" in text
    for name in ("fuel_kg", "epnl_db"):  # the campaign's values, as the report formats numbers
        assert format_value(target["simulated"][name]) in text
        assert format_value(target["predicted"][name]) in text
    for name in explored.names:
        assert format_value(target["design"][name]) in text
    highlighted = browser.run("""return ['explorer-map', 'explorer-profile'].map(function (id) {
        return document.querySelectorAll('#' + id + ' path.explorer-highlight').length; });""")
    assert highlighted == [1, 1]


def test_the_accepted_trade_control_shows_the_design_study_select_returns(browser, explored):
    from workflows.search.selection import select_accepted_increase

    slider = browser.element("#explorer-slider")
    before = browser.run("return document.getElementById('explorer-choice').innerText;")
    start = float(browser.run("return document.getElementById('explorer-increase').dataset.increase;"))
    browser.s("POST", f"/element/{next(iter(slider.values()))}/value", {"text": ARROW_RIGHT * 30})
    after = browser.run("return document.getElementById('explorer-choice').innerText;")
    increase = float(browser.run("return document.getElementById('explorer-increase').dataset.increase;"))
    assert increase > start and after != before
    expected = select_accepted_increase(explored.model, 0, increase, relative=True)
    for name, value in zip(explored.names, expected.design, strict=True):
        assert format_value(float(value)) in after, name
    assert format_value(float(expected.objectives[1])) in after      # the predicted EPNL at that design


def test_the_page_logs_nothing_and_requests_nothing_from_the_network(browser, explored):
    browser.s("POST", "/url", {"url": explored.files.html.as_uri()})
    urls = []
    for entry in browser.log("performance"):
        message = json.loads(entry["message"])["message"]
        if message.get("method") == "Network.requestWillBeSent":
            urls.append(message["params"]["request"]["url"])
    assert urls                                            # the log holds the page's own requests
    assert [u for u in urls if not u.startswith(("file:", "data:"))] == []
    resources = browser.run(
        "return performance.getEntriesByType('resource').map(function (r) { return r.name; });")
    assert [r for r in resources if not r.startswith("data:")] == []
    console = [e for e in browser.log("browser") if e.get("level") in ("SEVERE", "WARNING")]
    assert console == []
