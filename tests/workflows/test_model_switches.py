"""The rotor model and the fuselage interference of a mission: aircraft file < study
(``adapter.config.numerics``) < command (``--rotor``, ``--fuselage-interference``); the campaign key
follows the choice; bad input is one line with exit 2 naming the key."""

import argparse
import subprocess
import sys
from pathlib import Path

import pytest

from simulators.errors import InputError
from simulators.rotorcraft.aircraft import load_aircraft
from simulators.rotorcraft.mission_adapter import MissionAdapter
from simulators.rotorcraft.model_selection import ModelChoice, select_models
from workflows.model_switches import apply_model_switches
from workflows.study import load_study

ROOT = Path(__file__).resolve().parents[2]
STUDIES = ROOT / "studies"
GEOMETRY = STUDIES / "aircraft" / "bo105-fuselage.yaml"


def _adapter(numerics=None, **extra):
    config = {"aircraft": "aircraft/bo105.yaml", "mission": "missions/police.yaml", **extra}
    if numerics is not None:
        config["numerics"] = numerics
    return MissionAdapter(config, base_dir=STUDIES, source="study.yaml")


def test_later_levels_win_and_none_keeps_the_earlier_choice():
    aircraft = load_aircraft(STUDIES / "aircraft" / "bo105.yaml")
    assert aircraft.rotor_model == "level1" and not aircraft.fuselage_interference   # the file's defaults
    study = ModelChoice(rotor_model="level3", fuselage_interference=True, fuselage_geometry_file=GEOMETRY)
    assert select_models(aircraft, study).rotor_model == "level3"
    command = ModelChoice(rotor_model="level1")
    chosen = select_models(aircraft, study, command)
    assert chosen.rotor_model == "level1" and chosen.fuselage_interference  # the study's interference kept
    assert not select_models(aircraft, study, ModelChoice(fuselage_interference=False)).fuselage_interference
    assert select_models(aircraft, ModelChoice(), ModelChoice()) == aircraft


def test_the_study_numerics_choose_the_adapters_aircraft():
    assert _adapter()._load_aircraft().rotor_model == "level1"
    level3 = _adapter({"rotor_model": "level3"})._load_aircraft()
    assert level3.rotor_model == "level3" and not level3.fuselage_interference
    on = _adapter({"fuselage_interference": True}, fuselage_geometry="aircraft/bo105-fuselage.yaml")
    on = on._load_aircraft()
    assert on.fuselage_interference and on.fuselage_geometry.body == "robin"
    # the campaign key changes with the choice (a level-3 campaign keeps its own results)
    assert _adapter().fingerprint() != _adapter({"rotor_model": "level3"}).fingerprint()


def test_the_command_line_overrides_the_study():
    study = load_study(STUDIES / "police.yaml")
    args = argparse.Namespace(rotor="level3", fuselage_interference="off", fuselage_geometry=None)
    chosen = apply_model_switches(study, args)
    assert chosen.adapter.config["numerics"]["rotor_model"] == "level3"
    assert chosen.adapter.config["numerics"]["fuselage_interference"] is False
    assert chosen.adapter.config["numerics"]["time_step_s"] == 5      # the study's other numerics kept
    none = argparse.Namespace(rotor=None, fuselage_interference=None, fuselage_geometry=None)
    assert apply_model_switches(study, none) is study
    analytic = load_study(STUDIES / "analytic-demo.yaml")
    with pytest.raises(InputError, match="--rotor"):
        apply_model_switches(analytic, args)


def test_interference_without_a_geometry_is_bad_input():
    with pytest.raises(InputError, match="fuselage_geometry"):
        _adapter({"fuselage_interference": True})._load_aircraft()


@pytest.mark.parametrize("argv, key", [
    (["simulate", "studies/police.yaml", "--fuselage-interference", "on"], "fuselage_geometry"),
    (["simulate", "studies/police.yaml", "--rotor", "level4"], "--rotor"),
    (["trim", "studies/aircraft/bo105.yaml", "--mass-kg", "2200", "--airspeed-kt", "80",
      "--fuselage-interference", "on"], "fuselage_geometry"),
    (["trim", "studies/aircraft/bo105.yaml", "--mass-kg", "2200", "--airspeed-kt", "80",
      "--fuselage-geometry", "studies/aircraft/bo105.yaml", "--fuselage-interference", "on"],
     "fuselage_geometry"),
])
def test_bad_switches_are_one_line_exit_2(argv, key):
    proc = subprocess.run([sys.executable, "-m", "workflows", *argv], cwd=ROOT, capture_output=True,
                          text=True, timeout=240)
    assert proc.returncode == 2, proc.stderr
    lines = proc.stderr.strip().splitlines()
    assert len(lines) == 1 and key in lines[0] and "Traceback" not in proc.stderr
