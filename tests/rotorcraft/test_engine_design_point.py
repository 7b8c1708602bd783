"""Design points against the thesis' engine tables (Goulos 2012, Table 6.2 Turmo IVC, Table 7.2 250-C20B).

Calibration and consistency checks, not independent ones: the component efficiencies and the NGV
cooling fraction of the engine files were calibrated to these tables (``design_point.calibrate``) so
that power, SFC and the combustor FAR come out as tabulated, and OPR (the compressors' pressure
ratios), SOT and the air mass flow are inputs of the engine files (``design_point``, ``compressors``)
read back through the cycle. They fail when the cycle, the files or the calibration drift apart. The
independent checks of the engine model are the off-design trends against the thesis' sections 6.3.4
and 6.3.5 (``test_engine_off_design.py``) and the gas properties (``test_engine_gas_properties.py``)."""

from pathlib import Path

import pytest

from simulators.rotorcraft.engine import Powerplant, load_engine
from simulators.rotorcraft.engine.design_point import design_point

ENGINES = Path(__file__).resolve().parents[2] / "studies" / "engines"


@pytest.fixture(scope="module")
def turmo():
    return load_engine(ENGINES / "turmo-ivc.yaml")


@pytest.fixture(scope="module")
def allison():
    return load_engine(ENGINES / "allison-250-c20b.yaml")


def test_calibration_check_turmo_design_point_matches_table_6_2(turmo):
    d = design_point(turmo)
    assert d.shaft_power_W == pytest.approx(1163e3, rel=0.005)        # max contingency power
    assert d.sfc_kg_per_J == pytest.approx(107.06e-9, rel=0.005)      # the 0.5 % (thesis: 0.3 %)
    assert d.opr == pytest.approx(5.8, rel=0.005)
    assert d.air_mass_flow_kg_s == pytest.approx(5.9, rel=1e-9)
    assert d.sot_K == pytest.approx(1308.0, abs=0.5)
    assert d.far_combustor == pytest.approx(0.022, rel=0.01)
    lpc_pr = turmo.compressors[0].pressure_ratio
    hpc_pr = turmo.compressors[1].pressure_ratio
    assert (lpc_pr, hpc_pr) == (1.2, 4.83)


def test_calibration_check_allison_design_point_matches_table_7_2(allison):
    d = design_point(allison)
    assert d.opr == pytest.approx(7.2, rel=1e-6)
    assert d.air_mass_flow_kg_s == pytest.approx(1.814, rel=1e-9)
    assert d.far_combustor == pytest.approx(0.024, rel=0.01)
    assert d.sot_K == pytest.approx(1547.96, abs=0.5)
    assert d.shaft_power_W == pytest.approx(313e3, rel=0.005)          # public take-off rating, 420 shp


@pytest.mark.parametrize("name, power_W, sfc", [("turmo-ivc.yaml", 1163e3, 107.06e-9)])
def test_off_design_solver_returns_the_design_point(name, power_W, sfc):
    plant = Powerplant(load_engine(ENGINES / name), n_engines=1, decks=False)
    op = plant.operating_point(power_W, 0.0, 0.0)
    assert op["feasible"]
    assert op["sfc_kg_per_J"] == pytest.approx(sfc, rel=0.005)
    assert op["sot_K"] == pytest.approx(1308.0, abs=1.0)
    assert op["opr"] == pytest.approx(5.8, rel=0.005)
    assert op["ngg_rel"] == pytest.approx(1.0, abs=1e-3)


def test_calibrated_fields_are_what_the_calibration_gives(turmo, allison):
    # the CALIBRATED fields of the data files reproduce the published figures they were solved for
    from simulators.rotorcraft.engine.design_point import calibrate

    t = calibrate(turmo, far_combustor=0.022, shaft_power_W=1163e3, sfc_kg_per_J=107.06e-9)
    hpc = turmo.compressors[1].isentropic_efficiency
    assert t["last_compressor_isentropic_efficiency"] == pytest.approx(hpc, abs=1e-4)
    assert t["pt_isentropic_efficiency"] == pytest.approx(turmo.pt_isentropic_efficiency, abs=1e-4)
    assert t["ngv_cooling_fraction"] == pytest.approx(turmo.ngv_cooling_fraction, abs=1e-4)
    a = calibrate(allison, far_combustor=0.024, shaft_power_W=313e3)
    comp = allison.compressors[0].isentropic_efficiency
    assert a["last_compressor_isentropic_efficiency"] == pytest.approx(comp, abs=1e-4)
    assert a["pt_isentropic_efficiency"] == pytest.approx(allison.pt_isentropic_efficiency, abs=1e-4)
