"""Data-file parameters of the mission adapter: the aircraft and engine files' numeric keys, overridable
per evaluation. Physics direction (parasite power = 1/2 rho V^3 f, Leishman 2006 ch. 5; shaft power =
rotor power / transmission efficiency): a larger flat-plate area or a lower transmission efficiency
burns more fuel; the file's own value reproduces the unmodified model exactly."""

from __future__ import annotations

from pathlib import Path

import pytest

from tests.sensitivity.police_adapter import police_adapter
from workflows.cli import main

STUDIES = Path(__file__).resolve().parents[2] / "studies"
FLAT_PLATE = "aircraft:fuselage.flat_plate_area_m2"
ETA = "aircraft:powerplant.transmission_efficiency"


@pytest.fixture(scope="module")
def adapter():
    return police_adapter()


def test_parameters_are_the_data_files_numeric_keys(adapter):
    params = adapter.parameters()
    assert {FLAT_PLATE, ETA} <= set(params)
    assert "1.2" in params[FLAT_PLATE].description  # the file's value (studies/aircraft/bo105.yaml)
    assert any(name.startswith("engine:") for name in params)


def test_overrides_move_fuel_the_physical_way(adapter):
    base = adapter.evaluate({}).outputs["fuel_kg"]
    same = adapter.evaluate({FLAT_PLATE: 1.2}).outputs["fuel_kg"]
    draggy = adapter.evaluate({FLAT_PLATE: 1.5}).outputs["fuel_kg"]
    lossy = adapter.evaluate({ETA: 0.93}).outputs["fuel_kg"]
    assert same == pytest.approx(base, rel=1e-12)
    assert draggy > base * 1.005 and lossy > base * 1.01
    # fuel rises by less than the shaft-power ratio 0.97 / 0.93 (idle and fixed fuel flow parts)
    assert lossy < base * 0.97 / 0.93
    with pytest.raises(KeyError):
        adapter.evaluate({"aircraft:fuselage.no_such_key": 1.0})


def test_a_study_naming_no_data_file_key_exits_2(tmp_path, capsys):
    import yaml

    raw = yaml.safe_load((STUDIES / "police.yaml").read_text())
    config = raw["adapter"]["config"]
    for key in ("aircraft", "mission", "noise"):
        config[key] = str(STUDIES / config[key])
    raw["uncertain"] = {"drag": {"parameter": "aircraft:fuselage.flat_plate_m2", "distribution": "uniform",
                                 "lower": 1.0, "upper": 1.4}}
    path = tmp_path / "police-uncertain.yaml"
    path.write_text(yaml.safe_dump(raw))
    assert main(["validate", str(path)]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and "police-uncertain.yaml" in err[0] and "uncertain.drag.parameter" in err[0]
