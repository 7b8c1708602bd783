"""The rotorcraft-mission adapter with the real rotor and engine models (Bo105, studies/police.yaml)."""

from __future__ import annotations

import shutil
from pathlib import Path

import numpy as np
import pytest
import yaml

from simulators.rotorcraft.mission_adapter import MissionAdapter
from workflows.design_space import DesignSpace
from workflows.study import load_study

ROOT = Path(__file__).resolve().parents[2]
CO2_PER_FUEL = 3.159   # kg/kg, jet fuel (public-data.md: pycontrails JetA after Lee 2021; ICAO 3.157)


def _adapter(study="police", noise=None):
    """The study's adapter; without its noise settings unless ``noise`` (a settings mapping) is given."""
    st = load_study(ROOT / "studies" / f"{study}.yaml")
    config = {k: v for k, v in st.adapter.config.items() if k != "noise"}
    if noise is not None:
        config["noise"] = noise
    a = MissionAdapter(config, base_dir=st.base_dir, source=str(st.file))
    a.setup()
    space = DesignSpace.from_study(st)
    return a, space.inputs(space.baseline_design())


@pytest.fixture(scope="module")
def police():
    a, design = _adapter("police")
    return a, design, a.evaluate(design), a.simulate(design)


def test_police_baseline_outputs(police):
    a, _, ev, _ = police
    out = ev.outputs
    assert set(out) == set(a.outputs())
    assert "epnl_db" not in out            # no noise settings: no EPNL output, never faked
    assert out["feasible"] == 1.0 and ev.reason is None
    assert 2 <= out["fuel_iterations"] <= 10
    assert out["co2_kg"] / out["fuel_kg"] == pytest.approx(CO2_PER_FUEL, rel=0.005)
    assert out["initial_mass_kg"] == pytest.approx(2000.0 + out["initial_fuel_kg"])


@pytest.fixture(scope="module")
def baselines():
    """Baseline outputs of the two chapter-7 studies (no noise: EPNL is not comparable, README)."""
    out = {}
    for name in ("police", "passenger"):
        a, design = _adapter(name)
        out[name] = a.evaluate(design).outputs
    return out


@pytest.mark.parametrize("name", ["police", "passenger"])
def test_baseline_meets_table_7_5_targets(name, baselines, thesis_tables):
    """Table 7.5 against the validation targets of docs/validation.md: range 1 %, time 2 %, NOx 30 %."""
    ref = thesis_tables["chapter7"]["baseline_outputs"][name]
    out = baselines[name]
    assert out["range_km"] == pytest.approx(ref["range_km"], rel=0.01)
    assert out["mission_time_s"] == pytest.approx(ref["mission_time_s"], rel=0.02)
    assert out["nox_kg"] == pytest.approx(ref["nox_kg"], rel=0.30)


# raises=AssertionError: only the fuel comparison may fail; a missing thesis table (the fixture's
# failure) or a broken adapter is an error, not the expected miss
@pytest.mark.xfail(strict=True, raises=AssertionError,
                   reason="known miss, docs/validation.md: our Bo105 burns 21-24 % less fuel "
                          "than the thesis (public operator data support ours); no calibration")
@pytest.mark.parametrize("name", ["police", "passenger"])
def test_baseline_fuel_meets_the_10_percent_target_of_table_7_5(name, baselines, thesis_tables):
    ref = thesis_tables["chapter7"]["baseline_outputs"][name]
    assert baselines[name]["fuel_kg"] == pytest.approx(ref["fuel_kg"], rel=0.10)


def test_police_series(police):
    _, _, ev, (_, path, perf, _) = police
    s = ev.series
    n = path.n_steps
    for key in ("time_s", "lat_deg", "lon_deg", "height_m", "airspeed_m_s", "heading_rad", "bank_rad",
                "flight_path_angle_rad", "mass_kg", "main_rotor_thrust_N", "tail_rotor_thrust_N",
                "main_rotor_power_W", "tail_rotor_power_W", "collective_rad", "cyclic_lateral_rad",
                "cyclic_longitudinal_rad", "tail_collective_rad", "pitch_rad", "roll_rad", "engine_power_W",
                "fuel_flow_kg_s", "sfc_kg_per_J", "sot_K", "opr", "ei_nox_g_per_kg", "ei_co2_g_per_kg"):
        assert s[key].shape == (n,), key
        assert np.all(np.isfinite(s[key])), key
    # fuel burnt = initial - final fuel; mass decreases monotonically (no payload stops in this mission)
    assert np.sum(s["fuel_flow_kg_s"] * s["dt_s"]) == pytest.approx(ev.outputs["fuel_kg"], rel=1e-9)
    assert s["fuel_on_board_kg"][0] - s["fuel_on_board_kg"][-1] == pytest.approx(
        ev.outputs["fuel_kg"] - 0.5 * (s["fuel_flow_kg_s"][0] * s["dt_s"][0]
                                       + s["fuel_flow_kg_s"][-1] * s["dt_s"][-1]), rel=1e-9)
    assert np.all(np.diff(s["mass_kg"]) < 0)
    # the main rotor carries the weight in level unaccelerated flight (cruise 1, away from its turns)
    k = path.element_ids.index("cruise1")
    level = (path.element_index == k) & (np.abs(path.bank_rad) < 1e-6)
    weight = s["mass_kg"][level] * 9.80665
    assert np.median(s["main_rotor_thrust_N"][level] / weight) == pytest.approx(1.0, abs=0.05)


def test_interpolated_chain_matches_direct_evaluation(police):
    """The mass interpolation of trims and engine points against direct evaluation at the final masses."""
    a, _, _, (_, path, perf, _) = police
    s = perf.series
    air = ~path.idle
    vh = s["horizontal_airspeed_m_s"][air]
    sel = np.flatnonzero(air)[::7]
    pr = a._power_model.power_required(s["mass_kg"][sel], s["horizontal_airspeed_m_s"][sel],
                                       s["climb_rate_m_s"][sel], s["altitude_m"][sel],
                                       bank_rad=s["bank_rad"][sel], height_agl_m=s["height_m"][sel])
    assert vh.size > 0
    assert np.max(np.abs(pr["power_required_W"] / s["power_required_W"][sel] - 1)) < 1e-3
    op = a._powerplant.operating_point(pr["power_required_W"], s["altitude_m"][sel], s["mach"][sel])
    assert np.max(np.abs(op["fuel_flow_kg_s"] / s["fuel_flow_kg_s"][sel] - 1)) < 1e-3


@pytest.mark.parametrize("factor", [0.0, 2.0])
def test_fuel_iteration_converges_from_bad_guesses(police, factor):
    a, design, ev, _ = police
    guess = factor * ev.outputs["fuel_kg"]
    other = a.evaluate({**design, "fuel.initial_guess_kg": guess})
    assert other.outputs["fuel_kg"] == pytest.approx(ev.outputs["fuel_kg"], rel=3e-4)


def test_climb_beyond_power_available_is_infeasible(police):
    a, design, _, _ = police
    ev = a.evaluate({**design, "climb1.climb_rate_fpm": 4000.0, "climb1.altitude_ft": 2000.0,
                     "cruise1.altitude_ft": 2000.0})
    assert ev.outputs["feasible"] == 0.0
    assert "element climb1" in ev.reason and "available" in ev.reason


def test_route_that_cannot_be_flown_is_infeasible(tmp_path):
    (tmp_path / "short.yaml").write_text(
        "origin: {lat_deg: 59.30, lon_deg: 18.40}\n"
        "elements:\n"
        "  - {id: to, mte: take-off, airspeed_kt: 65, altitude_ft: 1000}\n"
        "  - {id: c, mte: cruise, airspeed_kt: 120}\n"
        "  - {id: land, mte: landing, airspeed_kt: 35, site: {lat_deg: 59.31, lon_deg: 18.40}}\n")
    aircraft = str(ROOT / "studies" / "aircraft" / "bo105.yaml")
    a = MissionAdapter({"aircraft": aircraft, "mission": "short.yaml", "numerics": {"decks": False}},
                       base_dir=tmp_path)
    a.setup()
    ev = a.evaluate({})
    assert ev.outputs["feasible"] == 0.0 and ev.reason.startswith("route:")
    assert "more ground distance" in ev.reason


def test_inputs_and_fingerprint(tmp_path):
    src = ROOT / "studies"
    shutil.copytree(src / "aircraft", tmp_path / "aircraft")
    shutil.copytree(src / "engines", tmp_path / "engines")
    shutil.copytree(src / "missions", tmp_path / "missions")
    config = {"aircraft": "aircraft/bo105.yaml", "mission": "missions/police.yaml"}
    a = MissionAdapter(config, base_dir=tmp_path)
    a.check()
    ins = a.inputs()
    for name in ("cruise1.waypoints[2].lat_deg", "climb1.altitude_ft", "climb1.altitude_m",
                 "loiter2.centre.lon_deg", "cruise3.airspeed_kt", "payload_kg"):
        assert name in ins
    fp1 = a.fingerprint()
    mission = tmp_path / "missions" / "police.yaml"
    mission.write_text(mission.read_text().replace("turns: 12", "turns: 11"))
    assert MissionAdapter(config, base_dir=tmp_path).fingerprint() != fp1
    engine = tmp_path / "engines" / "allison-250-c20b.yaml"
    fp2 = MissionAdapter(config, base_dir=tmp_path).fingerprint()
    engine.write_text(engine.read_text() + "\n# a comment changes no result: the campaign is kept\n")
    assert MissionAdapter(config, base_dir=tmp_path).fingerprint() == fp2
    aircraft = tmp_path / "aircraft" / "bo105.yaml"
    aircraft.write_text(aircraft.read_text().replace("chord_m: 0.27 ", "chord_m: 0.28 "))
    assert MissionAdapter(config, base_dir=tmp_path).fingerprint() != fp2


def test_a_hemisphere_file_is_part_of_the_fingerprint(tmp_path):
    """Noise settings that name a hemisphere file: editing the file changes the campaign key."""
    src = ROOT / "studies"
    for folder in ("aircraft", "engines", "missions", "noise"):
        shutil.copytree(src / folder, tmp_path / folder)
    example = next((tmp_path / "noise").glob("*.csv"))
    settings = tmp_path / "noise" / "with-file.yaml"
    settings.write_text(
        "areas:\n  - {name: boo, lat_deg: 59.3130, lon_deg: 18.2700, radius_m: 2000}\n"
        f"source: {{hemispheres: {example.name}}}\n"
    )
    config = {"aircraft": "aircraft/bo105.yaml", "mission": "missions/police.yaml",
              "noise": "noise/with-file.yaml"}
    fp = MissionAdapter(config, base_dir=tmp_path).fingerprint()
    example.write_text(example.read_text() + "\n")
    assert MissionAdapter(config, base_dir=tmp_path).fingerprint() != fp


@pytest.mark.slow
def test_noise_outputs_with_the_noise_model():
    """With noise settings the adapter outputs the area's EPNL from the noise model (a coarse source
    grid here to keep the test short; the study uses the noise model's default grid)."""
    noise = yaml.safe_load((ROOT / "studies" / "noise" / "passenger.yaml").read_text())
    noise["source"] = {"airspeeds_kt": [0, 60, 120], "flight_path_angles_deg": [-6, 0, 6]}
    a, design = _adapter("passenger", noise=noise)
    assert {"epnl_db", "epnl_hannover_db"} <= set(a.outputs())
    ev = a.evaluate(design)
    assert ev.outputs["feasible"] == 1.0
    assert ev.outputs["epnl_db"] == ev.outputs["epnl_hannover_db"]
    assert 40.0 < ev.outputs["epnl_db"] < 110.0


_TABLE_ROWS = {"mission time (s)": "mission_time_s", "range (km)": "range_km", "fuel (kg)": "fuel_kg",
               "CO2 (kg)": "co2_kg", "NOx (kg)": "nox_kg"}


def _printed_baselines(text: str) -> dict[str, dict[str, str]]:
    """{output: {"police": printed value, "passenger": ...}} of a "| output | thesis | ours | ... |" table."""
    found: dict[str, dict[str, str]] = {}
    for line in text.splitlines():
        cells = [c.strip() for c in line.strip().strip("|").split("|")]
        if len(cells) == 7 and cells[0] in _TABLE_ROWS:
            found[_TABLE_ROWS[cells[0]]] = {"police": cells[2], "passenger": cells[5]}
    return found


@pytest.mark.parametrize("page", ["README.md", "docs/validation.md"])
def test_the_baseline_tables_of_the_docs_are_what_the_model_simulates(page, baselines):
    """The README's and docs/validation.md's Table 7.5 comparison ("ours" columns, EPNL aside: it needs
    the noise settings) to the digits they print: a figure left behind by a model change fails here."""
    printed = _printed_baselines((ROOT / page).read_text(encoding="utf-8"))
    assert set(printed) == set(_TABLE_ROWS.values()), page
    for output, by_study in printed.items():
        for study, text in by_study.items():
            digits = len(text.split(".")[1]) if "." in text else 0
            simulated = baselines[study][output]
            assert abs(simulated - float(text)) <= 0.5 * 10.0**-digits + 1e-9 * abs(simulated), \
                (page, study, output, text, simulated)
