"""Emission indices against the FOCA / Open-ALAQS 250-C20B modes and the fixed CO2/H2O indices.

The P3-T3 curves are fitted through these very FOCA modes (the engine file's ``reference_modes``; of
its four, only take-off and approach lie on the model's running line, so none can be left out), so
the take-off and approach figures are consistency checks of that anchoring, not independent ones; the
trends with power and altitude (P3-T3 method, ICAO Doc 9889) are the independent part."""

from pathlib import Path

import numpy as np
import pytest
from scipy.optimize import brentq

from simulators.rotorcraft.engine import Powerplant, load_engine

ENGINES = Path(__file__).resolve().parents[2] / "studies" / "engines"

# FOCA-derived 250-C20B data as tabulated by Open-ALAQS (default_helicopter_engine_ei.csv), per engine
FOCA_TAKE_OFF = {"fuel_flow_kg_s": 0.0308, "ei_nox": 5.661}
FOCA_APPROACH = {"fuel_flow_kg_s": 0.0234, "ei_nox": 3.763}


@pytest.fixture(scope="module")
def allison():
    return Powerplant(load_engine(ENGINES / "allison-250-c20b.yaml"), n_engines=1, decks=False)


def test_nox_at_take_off_and_approach_close_to_foca(allison):
    # Take-off: the 313 kW rating at sea level static ISA. Approach: the FOCA mode sits at
    # 0.0234/0.0308 of the take-off fuel flow; the model's point at that fuel-flow fraction.
    to = allison.operating_point(313e3, 0.0, 0.0)
    assert to["ei_nox_g_per_kg"] == pytest.approx(FOCA_TAKE_OFF["ei_nox"], rel=0.05)
    target = FOCA_APPROACH["fuel_flow_kg_s"] / FOCA_TAKE_OFF["fuel_flow_kg_s"] * float(to["fuel_flow_kg_s"])
    p_ap = brentq(lambda p: float(allison.operating_point(p, 0.0, 0.0)["fuel_flow_kg_s"]) - target,
                  0.3 * 313e3, 313e3, xtol=10.0)
    ap = allison.operating_point(p_ap, 0.0, 0.0)
    assert ap["ei_nox_g_per_kg"] == pytest.approx(FOCA_APPROACH["ei_nox"], rel=0.05)


def test_nox_rises_with_power_and_falls_with_altitude(allison):
    op = allison.operating_point(np.array([100e3, 200e3, 300e3]), 0.0, 0.0)
    assert np.all(np.diff(op["ei_nox_g_per_kg"]) > 0)
    assert np.all(np.diff(op["ei_co_g_per_kg"]) < 0)
    hi = allison.operating_point(200e3, np.array([0.0, 1000.0, 2000.0, 3000.0]), 0.0)
    # at equal power the engine runs at a higher referred point aloft with about the same T3 but a lower
    # P3: by the P3-T3 method (EI ~ P3^0.4 at fixed T3; ICAO Doc 9889) EI NOx falls with altitude
    assert np.all(np.diff(hi["ei_nox_g_per_kg"]) < 0)
    assert np.all((hi["ei_nox_g_per_kg"] > 1.0) & (hi["ei_nox_g_per_kg"] < 10.0))


def test_co2_and_h2o_are_fixed_indices_times_fuel(allison):
    op = allison.operating_point(np.array([80e3, 250e3]), 500.0, 0.1)
    # CO2 3.16 kg per kg fuel (issue 3; 3.159 in pycontrails' JetA, Lee et al. 2021); H2O 1.23 kg/kg
    assert np.allclose(op["ei_co2_g_per_kg"] * op["fuel_flow_kg_s"] / 1000.0, 3.16 * op["fuel_flow_kg_s"])
    assert np.allclose(op["ei_h2o_g_per_kg"], 1230.0)


def test_turmo_nox_uses_its_own_combustor_state():
    plant = Powerplant(load_engine(ENGINES / "turmo-ivc.yaml"), n_engines=1, decks=False)
    op = plant.operating_point(np.array([300e3, 1163e3]), 0.0, 0.0)
    assert np.all(np.diff(op["ei_nox_g_per_kg"]) > 0)
    # the FOCA 250-C20B modes are applied at the same take-off fuel fraction: take-off within 10 %
    assert op["ei_nox_g_per_kg"][1] == pytest.approx(FOCA_TAKE_OFF["ei_nox"], rel=0.10)
