"""The report survives campaigns that hold little or odd data: every evaluation failed, summary
entries of unexpected shape or missing parts (one line each, "rerun the step")."""

from dataclasses import replace

from workflows.report.assemble import build_document
from workflows.report.collect import collect_from_records, load_study_info
from workflows.report.document import Text
from workflows.report.html import render_html


def _build(c, summary, records):
    data = collect_from_records(load_study_info(c.study_file), summary, records, c.results)
    doc = build_document(data)
    return data, doc, render_html(doc)


def test_every_evaluation_failed(make_campaign):
    c = make_campaign(with_search=False, n_doe=8)
    failed = [replace(r, status="failed", outputs={}, error="RuntimeError: boom", series_path=None)
              for r in c.records]
    data, doc, html = _build(c, c.summary, failed)
    assert data.counts.failed == len(failed) and data.counts.ok == 0
    doe = doc.section("doe")
    assert doe is not None and not doe.figures()                 # nothing to scatter
    listed = next(t for t in doe.tables() if t.name == "doe_failed").frame
    assert len(listed) == len(failed) and set(listed["Reason"]) == {"RuntimeError: boom"}
    assert "<img" not in html


def _text(section) -> str:
    return "\n".join(b.text for b in section.blocks if isinstance(b, Text))


def test_odd_summary_entries_are_each_one_line_saying_to_rerun_the_step(make_campaign, fast_figures):
    c = make_campaign(with_search=True, n_doe=8)
    summary = {"steps": {**c.summary["steps"],
                         "rsm": {"kind": "surrogate", "outputs": ["not", "a", "mapping"], "correlation": 3},
                         "fuel_opt": {"kind": "optimise", "objective": "fuel_kg"},   # nothing else
                         "epnl_opt": None,
                         "front": {"kind": "pareto", "objectives": ["fuel_kg", "epnl_db"], "points": []},
                         "stray": [1, 2, 3]}}
    data, doc, html = _build(c, summary, c.records)
    ids = [s.id for s in doc.sections]
    assert "surfaces" in ids and "optima" in ids and "pareto" in ids
    problems = {s.name: s.problem for s in data.steps if s.problem is not None}
    assert set(problems) == {"rsm", "fuel_opt", "front"}
    assert problems["fuel_opt"].startswith("summary.json: steps.fuel_opt.sense: expected a string (missing)")
    for name, line in problems.items():
        assert "\n" not in line and len(line) < 300 and "(rerun the step)" in line
        section = doc.section({"rsm": "surfaces", "fuel_opt": "optima", "front": "pareto"}[name])
        assert f"Step {name}: {line}." in _text(section)
    assert "epnl_opt" not in data.runs and "fuel_opt" not in data.runs
    assert "pick" in data.runs                                  # the readable entries are still used


def test_a_selection_missing_a_field_is_one_line_and_the_front_is_still_shown(make_campaign, fast_figures):
    c = make_campaign(with_search=True, n_doe=8)
    pick = {k: v for k, v in c.summary["steps"]["pick"].items() if k != "trade_parameter"}
    data, doc, html = _build(c, {"steps": {**c.summary["steps"], "pick": pick}}, c.records)
    pareto = doc.section("pareto")
    assert "steps.pick.trade_parameter: expected a number (missing) (rerun the step)" in _text(pareto)
    assert not any(t.name == "selection_pick" for t in pareto.tables())
    summary = doc.sections[0]                                   # the front figure is in the summary
    assert any(f.name.startswith("pareto_") for f in summary.figures())
    assert "pick: not summarised: summary.json: steps.pick.trade_parameter" in _text(summary)
    assert "pick, picked on the Pareto front" not in _text(summary)
