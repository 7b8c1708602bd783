"""The summary that opens the report: sentences and headline tables generated from the results (the
references below are worked by hand from the synthetic campaign's model, ``conftest.outputs_of``:
baseline (100 kt, 1500 ft, 60 kt): fuel 293 kg, EPNL 74.5 dB; fuel_opt (110 kt, 2000 ft, 70 kt): fuel
280 kg, EPNL 72.2 dB; pick (98 kt, 2000 ft, 64 kt): fuel 283.24 kg), studies without some steps, the
explorer's accepted-trade candidates against the selection rule, and the metadata in the appendix."""

from __future__ import annotations

import json
import re

import numpy as np
import pytest

from tests.report.conftest import explorable
from workflows.report.assemble import build_document
from workflows.report.collect import collect_from_records, load_study_info
from workflows.report.markdown import render_markdown


def _doc(c, **kwargs):
    data = collect_from_records(load_study_info(c.study_file), c.summary, c.records, c.results)
    return data, build_document(data, **kwargs)


def _texts(section):
    return [b.text for b in section.blocks if hasattr(b, "text") and not hasattr(b, "frame")]


def _table(doc, name):
    return next(t for t in doc.tables() if t.name == name)


def test_sentences_say_what_each_result_changes(make_campaign, fast_figures):
    _, doc = _doc(make_campaign())
    summary = doc.sections[0]
    assert summary.id == "summary"
    text = " ".join(_texts(summary))
    assert "The baseline design, simulated: fuel 293 kg" in text and "EPNL 74.50 dB" in text
    fuel_opt = next(t for t in _texts(summary) if t.startswith("fuel_opt"))
    # 100 (280 - 293) / 293 = -4.44 %; 72.2 - 74.5 = -2.3 dB; alt moved 500/1000 of its range, loiter 10/40
    assert "the search for the least fuel" in fuel_opt
    assert "4.4 % less fuel (280 kg)" in fuel_opt and "EPNL 2.3 dB lower (72.20 dB)" in fuel_opt
    assert ("cruise_alt_ft at 2000 ft (baseline 1500 ft) and loiter_speed_kt at 70 kt (baseline 60 kt)"
            in fuel_opt)
    assert "(1 other variable moved" in fuel_opt
    assert "response surfaces predicted these outputs within 1 %" in fuel_opt   # predicted = 1.01 sim
    pick = next(t for t in _texts(summary) if t.startswith("pick"))
    # 100 (283.24 - 280) / 280 = 1.16 %: the cost of the accepted trade against the fuel optimum
    assert "by accepting 3 % more fuel than at the front's fuel end" in pick
    assert "that is 1.2 % more fuel than the fuel optimum (fuel_opt)" in pick
    assert "3.3 % less fuel (283.2 kg)" in pick                           # 100 (283.24 - 293) / 293


def test_headline_tables_hold_the_simulated_values_and_changes(make_campaign, fast_figures):
    _, doc = _doc(make_campaign())
    values = _table(doc, "headline").frame.set_index("Result")
    assert list(values.index) == ["Baseline", "fuel_opt", "epnl_opt", "pick"]
    assert values.loc["Baseline", "fuel_kg [kg]"] == pytest.approx(293.0)
    assert values.loc["fuel_opt", "fuel_kg [kg]"] == pytest.approx(280.0)
    assert values.loc["pick", "fuel_kg [kg]"] == pytest.approx(283.24)
    assert values.loc["fuel_opt", "What"] == "least fuel_kg"
    change = _table(doc, "headline_change").frame.set_index("Result")
    assert change.loc["fuel_opt", "fuel_kg [%]"] == pytest.approx(100 * (280 - 293) / 293)
    assert change.loc["fuel_opt", "epnl_db [dB]"] == pytest.approx(72.2 - 74.5)
    assert change.loc["fuel_opt", "Largest model error [%]"] == pytest.approx(1.0)
    # the select entry's own Pareto-model errors (0.59, -1.63, 1.13 %): the largest in magnitude
    assert change.loc["pick", "Largest model error [%]"] == pytest.approx(1.63)
    assert change.loc["pick", "Model"] == "Pareto model"


def test_pareto_figure_moves_to_the_summary_and_metadata_to_the_appendix(make_campaign, fast_figures):
    _, doc = _doc(make_campaign())
    summary, pareto = doc.sections[0], doc.section("pareto")
    assert [f.name for f in summary.figures()] == ["pareto_front", "summary_map"]
    assert not [f for f in pareto.figures() if f.name.startswith("pareto_")]
    assert doc.sections[-1].id == "study" and doc.sections[-1].title.startswith("Appendix")
    names = {t.name for t in doc.sections[-1].tables()}
    assert {"study", "design_variables", "pipeline", "step_timings", "study_timings"} <= names
    md = render_markdown(doc)
    assert md.index("## Summary") < md.index("### Headline results") < md.index("## Appendix")
    assert md.index("## Appendix") < md.index("### Design variables\n")


def test_a_doe_only_study_gets_a_summary_of_its_baseline(make_campaign, fast_figures):
    _, doc = _doc(make_campaign(with_search=False))
    summary = doc.sections[0]
    assert _texts(summary)[0].startswith("The baseline design, simulated: fuel 293 kg")
    assert list(_table(doc, "headline").frame["Result"]) == ["Baseline"]
    assert summary.figures() == []                              # no front, no selection to map
    assert not any(type(b).__name__ == "Interactive" for b in summary.blocks)


def test_a_study_without_selection_or_noise_outputs(make_campaign, fast_figures):
    c = make_campaign()
    steps = c.summary["steps"]
    del steps["pick"]
    c.study["outputs"] = {"fuel_kg": {"units": "kg", "sense": "minimise"}, "mission_time_s": {"units": "s"}}
    # the study file must validate (the report reads it through read_study): no step names epnl_db;
    # the run's entries of epnl_opt and the front stay in summary.json (steps it no longer declares)
    c.study["pipeline"] = [p for p in c.study["pipeline"] if p["step"] in ("doe", "surrogate")
                           or p["name"] == "fuel_opt"]
    import yaml

    c.study_file.write_text(yaml.safe_dump(c.study, sort_keys=False))
    _, doc = _doc(c)
    summary = doc.sections[0]
    text = " ".join(_texts(summary))
    assert "pick" not in text
    fuel_opt = next(t for t in _texts(summary) if t.startswith("fuel_opt"))
    assert "dB" not in fuel_opt and "NOx" not in fuel_opt              # only the headline outputs
    # 6000 * 100 / 110 s = 90.91 min; 100 (90.91 - 100) / 100 = -9.1 %
    assert "mission time 9.1 % shorter (90.91 min)" in fuel_opt
    assert [f.name for f in summary.figures()] == ["pareto_front"]       # no selected route to map


def test_explorer_candidates_are_the_selection_rule_at_each_increase(make_campaign, fast_figures):
    from workflows.search.selection import select_accepted_increase

    c = make_campaign()
    model = explorable(c)
    _, doc = _doc(c, pareto_models={"front_model": model})
    block = next(b for b in doc.sections[0].blocks if type(b).__name__ == "Interactive")
    data = json.loads(re.search(r'id="explorer-data">(.*?)</script>', block.html, re.S).group(1))
    trade = data["trade"]
    assert trade["objective"] == "fuel_kg" and trade["relative"] is True and trade["chosen"] == 3
    increases = [cand["increase"] for cand in trade["candidates"]]
    assert 3 in increases and increases == sorted(increases) and len(increases) >= 100
    for cand in trade["candidates"][::10]:
        increase = min(cand["increase"], trade["max"] * (1 - 1e-9))
        sel = select_accepted_increase(model, 0, increase, relative=True)
        np.testing.assert_allclose([cand["design"][n] for n in ("cruise_speed_kt", "cruise_alt_ft",
                                                                 "loiter_speed_kt")], sel.design, rtol=1e-12)
        assert cand["limit"] == pytest.approx(sel.limit, rel=1e-12)
    simulated = [p for p in data["points"] if p["simulated"]]
    assert {f"p{p['index']}" for p in simulated} <= set(data["tracks"]) | {"baseline", "selection"}
    assert "baseline" in data["tracks"] and "selection" in data["profiles"]


def test_explorer_without_a_pareto_model_says_so(make_campaign, fast_figures):
    _, doc = _doc(make_campaign())
    block = next(b for b in doc.sections[0].blocks if type(b).__name__ == "Interactive")
    assert '"trade":null' in block.html
    assert "No Pareto model of this front could be read" in block.html   # the script's message
