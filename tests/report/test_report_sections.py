"""Which sections a campaign gets, and the numbers in their tables (checked against the synthetic
campaign's construction: e.g. an RSM prediction 1 % above the simulation is a +1.00 % error, Eq. 7.3)."""

import numpy as np
import pandas as pd
import pytest

from workflows.report.assemble import build_document
from workflows.report.collect import collect_from_records, load_study_info
from workflows.report.sections import correlation_table


def _doc(c, **kwargs):
    data = collect_from_records(load_study_info(c.study_file), c.summary, c.records, c.results)
    return data, build_document(data, **kwargs)


def _table(doc, name):
    return next(t for t in doc.tables() if t.name == name)


def test_full_campaign_has_every_section(built):
    doc = built.doc
    assert [s.id for s in doc.sections] == [
        "summary", "baseline", "map", "doe", "surfaces", "optima", "pareto", "study"]
    names = {f.name for f in doc.figures()}
    assert {"mission_profile", "engine_profile", "map_overview", "doe_scatter_matrix", "convergence_fuel_opt",
            "pareto_front"} <= names


def test_doe_only_campaign_shows_only_its_sections(make_campaign, fast_figures):
    c = make_campaign(with_search=False)
    _, doc = _doc(c)
    assert [s.id for s in doc.sections] == ["summary", "baseline", "map", "doe", "study"]


def test_analytic_adapter_has_no_map(make_campaign, fast_figures):
    c = make_campaign(with_search=False, adapter="analytic")
    for rec in c.records:  # an analytic adapter returns no series
        object.__setattr__(rec, "series_path", None)
    _, doc = _doc(c)
    assert [s.id for s in doc.sections] == ["summary", "baseline", "doe", "study"]


def test_header_counts(built):
    campaign, doc = built.campaign, built.doc
    rows = dict(_table(doc, "study").frame.itertuples(index=False, name=None))
    n = len(campaign.records)
    assert rows["Simulations stored"] == f"{n} (ok {n - 6}, failed 3, infeasible 3)"
    assert rows["Adapter"] == "rotorcraft-mission"
    assert rows["Study file SHA-256"] == load_study_info(campaign.study_file).sha256


def test_failed_points_listed_with_reasons(built):
    doc = built.doc
    failed = _table(doc, "doe_failed").frame
    assert len(failed) == 6
    assert set(failed["Reason"]) == {"RuntimeError: trim failed", "climb needs more power than available"}


def test_failed_listing_is_cut_in_the_page_but_complete_in_csv(built, fast_figures):
    from workflows.report.sections import ReportOptions, doe_section

    section = doe_section(built.data, ReportOptions(max_listed=2), lambda _m: None)
    tables = {t.name: t for t in section.tables()}
    assert len(tables["doe_failed"].frame) == 2
    assert len(tables["doe_failed_all"].frame) == 6


def test_correlation_of_linear_relations():
    x = np.linspace(0, 1, 50)
    frame = pd.DataFrame({"a": x, "b": 3 * x + 2, "c": -x, "d": np.cos(40 * x)})
    table = correlation_table(frame, ["a", "b", "c", "d"], "c", "C").frame.set_index("Output")
    assert table.loc["a", "b"] == pytest.approx(1.0)
    assert table.loc["a", "c"] == pytest.approx(-1.0)
    assert table.loc["b", "b"] == pytest.approx(1.0)


def test_rsm_error_and_tradeoff_follow_eqs_7_3_and_7_4(built):
    data, doc = built.data, built.doc
    err = _table(doc, "optima_rsm_error").frame.set_index("Output")
    assert err.loc["fuel_kg", "fuel_opt"] == pytest.approx(1.0)   # predicted = 1.01 x simulated
    assert err.loc["RMS", "epnl_opt"] == pytest.approx(1.0)
    trade = _table(doc, "optima_tradeoff").frame.set_index("Output")
    base, opt = data.baseline.outputs["fuel_kg"], data.runs["fuel_opt"].outputs["fuel_kg"]
    assert trade.loc["fuel_kg", "fuel_opt vs baseline [%]"] == pytest.approx(100 * (opt - base) / base)
    design = _table(doc, "optima_design").frame.set_index("Variable")
    assert design.loc["cruise_alt_ft", "epnl_opt"] == 2000.0


def test_selection_table(built):
    data, doc = built.data, built.doc
    sel = _table(doc, "selection_pick").frame.set_index("Output")
    assert sel.loc["epnl_db", "Pareto-model relative error [%]"] == pytest.approx(1.13)
    base = data.baseline.outputs["nox_kg"]
    picked = data.runs["pick"].outputs["nox_kg"]
    assert sel.loc["nox_kg", "Relative to baseline [%]"] == pytest.approx(100 * (picked - base) / base)
    points = _table(doc, "pareto_points_front").frame
    assert len(points) == 11 and points["fuel_kg simulated [kg]"].notna().sum() == 3


def test_surface_contour_with_a_predictor(built):
    from workflows.report.search_sections import surfaces_section
    from workflows.report.sections import ContourSpec, ReportOptions

    seen = {}

    def predict(x):
        seen["x"] = x
        return {"fuel_kg": x[:, 0] + x[:, 1]}

    spec = ContourSpec("fuel_kg", "cruise_speed_kt", "cruise_alt_ft", 20)
    section = surfaces_section(built.data, ReportOptions(spec), {"rsm": predict}, lambda _m: None)
    fig = next(f for f in section.figures() if f.name == "surface_rsm_fuel_kg")
    # the grid spans the bounds; the third variable sits at its baseline
    assert seen["x"].shape == (400, 3)
    assert seen["x"][:, 0].min() == 80 and seen["x"][:, 0].max() == 140
    assert seen["x"][:, 1].min() == 1000 and seen["x"][:, 1].max() == 2000
    assert np.all(seen["x"][:, 2] == 60.0)
    svg = fig.svg.decode()
    assert "cruise_speed_kt [kt]" in svg and "cruise_alt_ft [ft]" in svg and "fuel_kg [kg]" in svg


def test_without_loadable_surfaces_the_report_says_so(built):
    doc = built.doc
    texts = [b.text for b in doc.section("surfaces").blocks if hasattr(b, "text")]
    assert any("could not be loaded" in t for t in texts)


def test_strongly_correlated_outputs_are_named(built):
    texts = [b.text for b in built.doc.section("surfaces").blocks if hasattr(b, "text")]
    assert any("fuel_kg / nox_kg (r = 0.921)" in t and "|r| >= 0.9" in t for t in texts)
    # the correlation table is in the DOE section, not repeated under the surfaces
    assert not [t for t in built.doc.section("surfaces").tables() if t.name.startswith("correlation")]
