"""``study trim --rotor level3`` and ``--loads``: level-3 output against level 1's at the same condition
(rigid flap mode: the consistency target, power within 1 %, controls within 0.2 deg), the flap
bending moments against azimuth (JSON, CSV), ``rotor_model`` in the aircraft file, and bad input (exit
2, one line naming the file or option and the key)."""

import csv
import json
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest
import yaml

ROOT = Path(__file__).resolve().parents[2]
BO105 = ROOT / "studies" / "aircraft" / "bo105.yaml"


def study(*args):
    return subprocess.run([sys.executable, "-m", "workflows", *map(str, args)], cwd=ROOT, capture_output=True,
                          text=True, timeout=300)


def level3_file(tmp_path, extra: str) -> Path:
    """The Bo105 file with absolute engine path and ``extra`` top-level keys (replacing the file's own,
    e.g. its ``rotor_level3`` block)."""
    doc = yaml.safe_load(BO105.read_text())
    engine = Path(doc["powerplant"]["engine_file"]).name
    doc["powerplant"]["engine_file"] = str(ROOT / "studies" / "engines" / engine)
    doc.update(yaml.safe_load(extra))
    path = tmp_path / "bo105_level3.yaml"
    path.write_text(yaml.safe_dump(doc, sort_keys=False))
    return path


#: level 3 in the configuration that must reproduce level 1 (rigid flap mode, uniform momentum inflow)
CONSISTENCY = "rotor_level3:\n  flap_modes: 0\n  inflow: uniform\n"


def one_line_error(run, *words):
    assert run.returncode == 2
    lines = run.stderr.strip().splitlines()
    assert len(lines) == 1, run.stderr
    for word in words:
        assert word in lines[0], lines[0]


def test_level3_json_matches_level1_and_adds_flap_harmonics(tmp_path):
    args = ("trim", level3_file(tmp_path, CONSISTENCY), "--mass-kg", 2300, "--airspeed-kt", 80, "--json")
    one, three = study(*args), study(*args, "--rotor", "level3")
    assert one.returncode == 0 and three.returncode == 0, three.stderr
    a, b = json.loads(one.stdout), json.loads(three.stdout)
    assert (a["rotor_model"], b["rotor_model"]) == ("level1", "level3")
    assert b["feasible"] and b["power_required_kW"] == pytest.approx(a["power_required_kW"], rel=0.01)
    for key in ("collective_deg", "cyclic_longitudinal_deg", "cyclic_lateral_deg", "tail_collective_deg",
                "pitch_deg", "roll_deg"):
        assert b[key] == pytest.approx(a[key], abs=0.2), key
    assert {"flap_2c_deg", "flap_2s_deg", "flap_3c_deg", "flap_3s_deg", "periodicity"} <= set(b)
    assert b["periodicity"] < 1e-5
    hub = ("hub_h_force_N", "hub_y_force_N", "hub_force_x_N", "hub_force_y_N", "hub_vibratory_z_N",
           "hub_vibratory_roll_N_m", "hub_vibratory_pitch_N_m")
    assert all(np.isfinite(b[k]) for k in hub)
    assert abs(b["hub_h_force_N"]) < 0.1 * b["main_rotor_thrust_N"]  # an in-plane force, not the thrust


def test_loads_from_elastic_modes_in_json_and_csv(tmp_path):
    """``rotor_model: level3`` in the file selects level 3 without --rotor; flap moments at two stations
    over one revolution (72 steps), written to JSON and CSV alike."""
    path = level3_file(tmp_path, "rotor_model: level3\nrotor_level3:\n  flap_modes: 3\n")
    out_csv = tmp_path / "loads.csv"
    run = study("trim", path, "--mass-kg", 2300, "--airspeed-kt", 100, "--json", "--loads", "0.144,0.57",
                "--loads-csv", out_csv)
    assert run.returncode == 0, run.stderr
    out = json.loads(run.stdout)
    loads = out["loads"]
    assert out["rotor_model"] == "level3" and loads["stations_r_over_R"] == [0.144, 0.57]
    assert len(loads["psi_deg"]) == 72 and all(len(row) == 2 for row in loads["flap_moment_N_m"])
    with open(out_csv) as handle:
        rows = list(csv.reader(handle))
    assert len(rows) == 73
    assert float(rows[1][1]) == pytest.approx(loads["flap_moment_N_m"][0][0], abs=0.01)
    # force summation (reported) against modal curvature at 0.57 R, where the stiffness is smooth:
    # oscillatory rms within 15 % (measured 7 %) and means within 20 % of the rms (measured 5 %)
    fs = np.array(loads["flap_moment_N_m"])[:, 1]
    mc = np.array(loads["flap_moment_modal_curvature_N_m"])[:, 1]
    rms = np.std(fs)
    assert np.std(mc) == pytest.approx(rms, rel=0.15)
    assert abs(np.mean(mc) - np.mean(fs)) < 0.2 * rms


def test_chord_moments_beside_flap_in_text_csv_and_plot(tmp_path):
    """With lag modes the chord bending moments come beside the flap moments: printed, in the CSV (a
    column per station after the flap columns) and in a second plot panel; without them the text says
    what they need."""
    path = level3_file(tmp_path, "rotor_model: level3\nrotor_level3:\n  flap_modes: 2\n  lag_modes: 1\n"
                                 "  inflow: uniform\n")
    out_csv, out_png = tmp_path / "loads.csv", tmp_path / "loads.png"
    run = study("trim", path, "--mass-kg", 2300, "--airspeed-kt", 80, "--loads", "0.144,0.45",
                "--loads-csv", out_csv, "--plot", out_png)
    assert run.returncode == 0, run.stderr
    assert "chord bending moment [N m, aft positive] (force summation, 1 elastic lag modes" in run.stdout
    with open(out_csv) as handle:
        rows = list(csv.reader(handle))
    assert rows[0] == ["psi_deg", "flap_moment_N_m_r0.144", "flap_moment_N_m_r0.45",
                       "chord_moment_N_m_r0.144", "chord_moment_N_m_r0.45"]
    assert len(rows) == 73 and all(len(row) == 5 for row in rows)
    chord_root = np.array([float(row[3]) for row in rows[1:]])
    assert np.std(chord_root) > 0.0 and out_png.stat().st_size > 0


def test_bad_input_is_one_line_exit_2(tmp_path):
    one_line_error(study("trim", BO105, "--mass-kg", 2300, "--airspeed-kt", 80, "--loads", "0.5"),
                   "--loads", "level3")
    one_line_error(study("trim", level3_file(tmp_path, CONSISTENCY), "--mass-kg", 2300, "--airspeed-kt", 80,
                         "--rotor", "level3", "--loads", "0.5"), "rotor_level3.flap_modes")
    one_line_error(study("trim", BO105, "--mass-kg", 2300, "--airspeed-kt", 80, "--rotor", "level3",
                         "--loads", "1.5"), "--loads")


@pytest.mark.parametrize(("text", "key"), [
    ("rotor_level3:\n  sections: leishman_beddoes\n", "rotor_level3.aerofoil"),
    ("rotor_level3:\n  peters_he_harmonics: 8\n  peters_he_max_power: 6\n", "peters_he_max_power"),
    ("rotor_level3:\n  flap_modes: 11\n", "flap_modes"),
    ("rotor_level3:\n  precone_deg: 25\n", "rotor_level3.precone_deg"),      # outside -5..10 deg
    ("rotor_level3:\n  kinematics: exact\n", "rotor_level3.kinematics"),
])
def test_bad_level3_options_of_the_aircraft_file_are_one_line_exit_2(tmp_path, text, key):
    """A bad level-3 option of the aircraft file: exit 2, one line naming the file and the key."""
    path = level3_file(tmp_path, text)
    one_line_error(study("trim", path, "--mass-kg", 2300, "--airspeed-kt", 80, "--rotor", "level3"),
                   key, path.name)
