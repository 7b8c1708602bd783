"""Reading a campaign into ReportData: study header facts, counts, baseline, verified runs, series."""

import hashlib

import numpy as np
import pandas as pd
import pytest

from simulators.errors import InputError
from workflows.report.collect import collect_from_records, load_series, load_study_info
from workflows.steps.base import Record


def test_study_info_hash_variables_and_data_files(campaign):
    info = load_study_info(campaign.study_file)
    assert info.sha256 == hashlib.sha256(campaign.study_file.read_bytes()).hexdigest()
    assert [v.name for v in info.variables] == ["cruise_speed_kt", "cruise_alt_ft", "loiter_speed_kt"]
    assert info.variables[1].lower == 1000 and info.variables[1].baseline == 1500
    assert info.output_units("epnl_db") == "dB"
    assert [d[1] for d in info.data_files] == ["aircraft.yaml"]
    assert [p.kind for p in info.pipeline][:3] == ["doe", "surrogate", "optimise"]


def test_study_info_bad_files(tmp_path):
    with pytest.raises(InputError, match="existing study file"):
        load_study_info(tmp_path / "missing.yaml")
    bad = tmp_path / "bad.yaml"
    bad.write_text("name: [unclosed\n")
    with pytest.raises(InputError, match="valid YAML"):
        load_study_info(bad)


def test_study_info_is_the_validated_study_read_without_its_adapter(campaign, monkeypatch):
    """The report's study is the validated :class:`Study` (``read_study``: the objects ``load_study``
    builds before the adapter; step options parsed by their models), read with no adapter built: this
    campaign's adapter configuration names no mission, so the adapter could not be built at all."""
    import yaml

    import workflows.study as study_module

    def no_adapter(*_a, **_k):
        raise AssertionError("the report built the adapter")

    monkeypatch.setattr(study_module, "checked_adapter", no_adapter)
    info = load_study_info(campaign.study_file)
    assert isinstance(info.study, study_module.Study) and info.study.checked is None
    written = yaml.safe_load(campaign.study_file.read_text())["pipeline"][0]
    doe = info.pipeline[0]
    assert doe.raw == {k: v for k, v in written.items() if k not in ("name", "step")}
    assert type(doe.options).__name__ == "DoeOptions" and doe.options.samples == written["samples"]
    with pytest.raises(InputError, match="adapter.config.mission"):
        monkeypatch.undo()
        study_module.load_study(campaign.study_file)     # what building the adapter would have said


def test_study_info_refuses_a_bad_step_option(campaign, tmp_path):
    """A step option the pipeline would refuse is refused by the report too (one schema, one message)."""
    import yaml

    study = yaml.safe_load(campaign.study_file.read_text())
    study["pipeline"][0]["samples"] = -3
    bad = campaign.study_file.parent / "bad_option.yaml"
    bad.write_text(yaml.safe_dump(study, sort_keys=False))
    with pytest.raises(InputError, match=r"pipeline\.doe\.samples"):
        load_study_info(bad)


def test_counts_baseline_and_verified_runs(campaign):
    data = collect_from_records(load_study_info(campaign.study_file), campaign.summary, campaign.records,
                                campaign.results)
    statuses = [r.status for r in campaign.records]
    assert data.counts.ok == statuses.count("ok")
    assert data.counts.failed == statuses.count("failed") == 3
    assert data.counts.infeasible == statuses.count("infeasible") == 3
    assert data.counts.cached == 1 and data.counts.step_wall_time_s == 12.5
    assert data.baseline is not None and data.baseline.design["cruise_speed_kt"] == 100.0
    assert data.baseline.series["time_s"].shape == (200,)
    assert set(data.runs) == {"baseline", "fuel_opt", "epnl_opt", "pick"}
    assert data.runs["fuel_opt"].design["cruise_alt_ft"] == 2000.0
    assert [a.name for a in data.areas] == ["City"]
    assert len(data.evaluations) == len(campaign.records)


def test_an_evaluation_asked_for_by_two_steps_is_one_row(campaign):
    info = load_study_info(campaign.study_file)
    again = [*campaign.records, Record(**{**campaign.records[0].__dict__, "step": "fuel_opt"})]
    data = collect_from_records(info, campaign.summary, again, campaign.results)
    assert len(data.evaluations) == len(campaign.records)
    assert data.evaluations.loc[0, "steps"] == "doe,fuel_opt"
    assert data.counts.total == len(campaign.records)
    said = []
    collect_from_records(info, campaign.summary, again, campaign.results, log=said.append)
    assert f"report: {len(campaign.records)} evaluations, " in "\n".join(said)   # not one more


def test_partial_campaign_without_summary(campaign):
    info = load_study_info(campaign.study_file)
    data = collect_from_records(info, {}, campaign.records[:10], campaign.results)
    assert not any(s.has_run for s in data.steps)
    assert data.baseline is not None and set(data.runs) == {"baseline"}


def test_series_files_npz_and_parquet(tmp_path):
    np.savez(tmp_path / "a.npz", time_s=np.arange(3.0), grid=np.ones((2, 3)))
    got = load_series(tmp_path / "a.npz")
    assert got["grid"].shape == (2, 3) and got["time_s"].tolist() == [0.0, 1.0, 2.0]
    pd.DataFrame({"time_s": [0.0, 5.0], "fuel_flow_kg_s": [0.1, 0.2]}).to_parquet(tmp_path / "b.parquet")
    got = load_series(tmp_path / "b.parquet")
    assert got["fuel_flow_kg_s"].tolist() == [0.1, 0.2]
    with pytest.raises(InputError):
        load_series(tmp_path / "c.csv")


def test_units_from_names():
    from workflows.report.collect import units_from_name

    assert units_from_name("initial_fuel_kg") == "kg"
    assert units_from_name("epnl_city_db") == "dB"
    assert units_from_name("fuel_flow_kg_s") == "kg/s"
    assert units_from_name("max_power_kW") == "kW"
    assert units_from_name("fuel_iterations") == ""


def test_files_named_by_data_files_are_listed(tmp_path):
    (tmp_path / "engines").mkdir()
    (tmp_path / "engines" / "e.yaml").write_text("name: e\n")
    (tmp_path / "aircraft").mkdir()
    (tmp_path / "aircraft" / "a.yaml").write_text("name: a\npowerplant:\n  engine_file: ../engines/e.yaml\n")
    (tmp_path / "s.yaml").write_text("name: s\nadapter: {name: x, config: {aircraft: aircraft/a.yaml}}\n"
                                     "variables: {v: {bounds: [0, 1]}}\n")
    info = load_study_info(tmp_path / "s.yaml")
    assert [(k, f) for k, f, _ in info.data_files] == [
        ("adapter.config.aircraft", "aircraft/a.yaml"),
        ("adapter.config.aircraft.powerplant.engine_file", "engines/e.yaml")]
    assert info.data_files[1][2] == hashlib.sha256(b"name: e\n").hexdigest()[:12]


def test_route_corridors_from_the_mission_file(tmp_path):
    from workflows.report.collect import route_corridors

    (tmp_path / "m.yaml").write_text(
        "origin: {lat_deg: 59.29, lon_deg: 18.43}\n"
        "elements:\n"
        "  - {id: takeoff, mte: take-off, airspeed_kt: 65, altitude_ft: 1000}\n"
        "  - id: cruise1\n    mte: cruise\n    airspeed_kt: 100\n    waypoints:\n"
        "      - {lat_deg: 59.30, lon_deg: 18.37}\n      - {lat_deg: 59.31, lon_deg: 18.30}\n"
        "  - id: loiter1\n    mte: loiter\n    airspeed_kt: 60\n    turns: 2\n"
        "    centre: {lat_deg: 59.33, lon_deg: 18.10}\n")
    (tmp_path / "s.yaml").write_text(
        "name: s\nadapter: {name: rotorcraft-mission, config: {mission: m.yaml}}\n"
        "variables:\n"
        "  wp2_lat: {bounds: [59.27, 59.35], baseline: 59.31, drives: ['cruise1.waypoints[1].lat_deg']}\n"
        "  c_lat: {bounds: [59.32, 59.34], baseline: 59.33, drives: [loiter1.centre.lat_deg]}\n"
        "  c_lon: {bounds: [18.05, 18.15], baseline: 18.10, drives: [loiter1.centre.lon_deg]}\n"
        "  speed: {bounds: [80, 140], baseline: 100, drives: [cruise1.airspeed_kt]}\n")
    corridors = {c.point: c for c in route_corridors(load_study_info(tmp_path / "s.yaml"))}
    assert set(corridors) == {"cruise1.waypoints[1]", "loiter1.centre"}
    wp = corridors["cruise1.waypoints[1]"]
    assert wp.lat_deg == (59.27, 59.35) and wp.lon_deg == (18.30, 18.30) and wp.variables == ("wp2_lat",)
    box = corridors["loiter1.centre"]
    assert box.lat_deg == (59.32, 59.34) and box.lon_deg == (18.05, 18.15)
    assert box.variables == ("c_lat", "c_lon")


def test_corridors_of_a_missing_mission_are_an_input_error_not_silently_empty(tmp_path):
    from workflows.report.collect import route_corridors

    tie = "drives: ['cruise1.waypoints[0].lat_deg']"
    (tmp_path / "s.yaml").write_text("name: s\nadapter: {name: x, config: {mission: missing.yaml}}\n"
                                     f"variables:\n  lat: {{bounds: [59, 60], {tie}}}\n")
    with pytest.raises(InputError, match="missing.yaml"):
        route_corridors(load_study_info(tmp_path / "s.yaml"))
    (tmp_path / "s.yaml").write_text("name: s\nadapter: {name: x, config: {mission: missing.yaml}}\n"
                                     "variables: {v: {bounds: [0, 1]}}\n")
    assert route_corridors(load_study_info(tmp_path / "s.yaml")) == ()   # no route variable
