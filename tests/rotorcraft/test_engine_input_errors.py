"""Bad engine files and command-line values give InputError naming file and key (CLI: exit 2)."""

from pathlib import Path

import numpy as np
import pytest
import yaml

from simulators.errors import InputError
from simulators.rotorcraft.engine import load_engine
from workflows.cli import main

ENGINES = Path(__file__).resolve().parents[2] / "studies" / "engines"


def _write(tmp_path, mutate):
    data = yaml.safe_load((ENGINES / "turmo-ivc.yaml").read_text())
    mutate(data)
    path = tmp_path / "engine.yaml"
    path.write_text(yaml.safe_dump(data))
    return path


@pytest.mark.parametrize("mutate, key", [
    (lambda d: d["design_point"].pop("sot_K"), "design_point.sot_K"),
    (lambda d: d.update(unknown_key=1), "unknown_key"),
    (lambda d: d["compressors"][1].update(pressure_ratio="high"), "compressors[1].pressure_ratio"),
    (lambda d: d["compressors"][0].update(map="radial-ish"), "compressors[0].map"),
    (lambda d: d["ratings"].pop("max_contingency"), "ratings.max_contingency"),
    (lambda d: d["combustor"].update(efficiency=1.5), "combustor.efficiency"),
    (lambda d: d["emissions"].update(reference_mode_for_fuel_ratio="cruise"),
     "emissions.reference_mode_for_fuel_ratio"),
])
def test_bad_engine_file_names_file_and_key(tmp_path, mutate, key):
    path = _write(tmp_path, mutate)
    with pytest.raises(InputError) as err:
        load_engine(path)
    assert err.value.key == key
    assert str(path) in str(err.value)


def test_not_yaml_and_missing_file(tmp_path):
    bad = tmp_path / "bad.yaml"
    bad.write_text("name: [unclosed")
    with pytest.raises(InputError):
        load_engine(bad)
    with pytest.raises(InputError):
        load_engine(tmp_path / "absent.yaml")


def test_cli_bad_input_exits_2(tmp_path, capsys):
    path = _write(tmp_path, lambda d: d["design_point"].pop("air_mass_flow_kg_s"))
    assert main(["engine", str(path), "--power-kW", "500"]) == 2
    err = capsys.readouterr().err
    assert "design_point.air_mass_flow_kg_s" in err and len(err.strip().splitlines()) == 1
    assert main(["engine", str(ENGINES / "turmo-ivc.yaml"), "--power-kW", "-3"]) == 2


def test_cli_json_has_unit_named_keys(capsys):
    import json

    assert main(["engine", str(ENGINES / "turmo-ivc.yaml"), "--power-kW", "700", "--altitude-ft", "1000",
                 "--mach", "0.1", "--json"]) == 0
    out = json.loads(capsys.readouterr().out)
    for key in ("fuel_flow_kg_s", "sfc_kg_per_J", "sot_K", "opr", "ei_nox_g_per_kg", "feasible"):
        assert key in out
    assert out["engine_power_kW"] == pytest.approx(700.0)


def test_cli_deck_option_agrees_with_direct(capsys):
    import json

    args = ["engine", str(ENGINES / "turmo-ivc.yaml"), "--power-kW", "650", "--altitude-ft", "3000", "--json"]
    assert main(args) == 0
    direct = json.loads(capsys.readouterr().out)
    assert main(args + ["--deck"]) == 0
    deck = json.loads(capsys.readouterr().out)
    assert deck["fuel_flow_kg_s"] == pytest.approx(direct["fuel_flow_kg_s"], rel=0.005)


def test_cli_reports_infeasible_power_as_a_result_with_exit_0_like_trim(capsys):
    """One rule for study engine and study trim (docs/reliability.md): an infeasible point is computed
    (exit 0) and says so with its reason; only bad input exits 2."""
    import json

    assert main(["engine", str(ENGINES / "turmo-ivc.yaml"), "--power-kW", "2000"]) == 0
    assert "exceeds the maximum-contingency power available" in capsys.readouterr().out
    assert main(["engine", str(ENGINES / "turmo-ivc.yaml"), "--power-kW", "2000", "--json"]) == 0
    out = json.loads(capsys.readouterr().out)
    assert out["feasible"] is False and "maximum-contingency" in out["reason"]


def test_non_finite_operating_point_arguments_raise_input_error():
    from simulators.rotorcraft.engine import Powerplant

    plant = Powerplant(load_engine(ENGINES / "turmo-ivc.yaml"), n_engines=2, decks=False)
    with pytest.raises(InputError) as err:
        plant.operating_point([500e3, float("nan")], 0.0, 0.0)
    assert err.value.key == "total_shaft_power_W"
    with pytest.raises(InputError) as err:
        plant.operating_point(500e3, 0.0, 0.1, isa_dev_K=float("inf"))
    assert err.value.key == "isa_dev_K"
    with pytest.raises(InputError) as err:        # outside the ISA model: named, not a bare ValueError
        plant.power_available_W("take_off", [0.0, 25000.0], 0.0)
    assert err.value.key == "altitude_m" and err.value.got == 25000.0


def test_a_non_finite_engine_output_is_flagged_not_zeroed_silently(monkeypatch):
    from simulators.rotorcraft.engine import Powerplant
    from simulators.rotorcraft.engine.emissions import EmissionsModel

    plant = Powerplant(load_engine(ENGINES / "turmo-ivc.yaml"), n_engines=1, decks=False)
    indices = EmissionsModel.indices

    def broken(self, t3_K, p3_Pa):      # an emission model returning NaN at the second point
        out = indices(self, t3_K, p3_Pa)
        out["ei_nox_g_per_kg"] = np.where(np.arange(np.size(t3_K)) == 1, np.nan, out["ei_nox_g_per_kg"])
        return out

    monkeypatch.setattr(EmissionsModel, "indices", broken)
    op = plant.operating_point([500e3, 600e3], 0.0, 0.0)
    assert op["feasible"].tolist() == [True, False] and op["reason"][1] == "non-finite engine output"
    assert np.all(np.isfinite(op["ei_nox_g_per_kg"]))


def test_emission_modes_off_the_running_line_are_one_line_exit_2(tmp_path, capsys):
    # the 250-C20B file without its approach mode: its ground-idle modes lie below the model's idle
    # fuel flow, so one mode is left to fit the P3-T3 curves on (was a ValueError and a traceback)
    data = yaml.safe_load((ENGINES / "allison-250-c20b.yaml").read_text())
    modes = data["emissions"]["reference_modes"]
    data["emissions"]["reference_modes"] = [m for m in modes if m["name"] != "approach"]
    path = tmp_path / "engine.yaml"
    path.write_text(yaml.safe_dump(data))
    assert main(["engine", str(path), "--power-kW", "200"]) == 2
    err = capsys.readouterr().err.strip()
    assert len(err.splitlines()) == 1 and "Traceback" not in err
    assert str(path) in err and "emissions.reference_modes" in err and "running line" in err
