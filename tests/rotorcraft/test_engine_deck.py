"""The cached engine deck against the direct matching solve (issue 3: within 0.5 % over the mission
envelope 0-3000 m, Mach 0-0.25, ISA-20..+30 K, idle .. maximum contingency), cache behaviour."""

import dataclasses
from pathlib import Path

import numpy as np
import pytest

from simulators.rotorcraft.engine import Powerplant, load_engine
from simulators.rotorcraft.engine.engine_deck import EngineDeck
from simulators.rotorcraft.engine.off_design import inlet_state

ENGINES = Path(__file__).resolve().parents[2] / "studies" / "engines"
KEYS = ("fuel_flow_kg_s", "sfc_kg_per_J", "sot_K", "tet_K", "egt_K", "opr", "p3_Pa", "t3_K",
        "air_mass_flow_kg_s", "ngg_rel", "ei_nox_g_per_kg", "ei_co_g_per_kg", "ei_uhc_g_per_kg")


@pytest.fixture(scope="module", params=["allison-250-c20b.yaml", "turmo-ivc.yaml"])
def plants(request):
    engine = load_engine(ENGINES / request.param)
    return Powerplant(engine, 2, decks=True), Powerplant(engine, 2, decks=False)


def test_deck_agrees_with_direct_solve_within_half_a_percent(plants):
    deck, direct = plants
    rng = np.random.default_rng(12345)
    n = 60
    h, mach, dev = rng.uniform(0, 3000, n), rng.uniform(0, 0.25, n), rng.uniform(-20, 30, n)
    avail = direct.power_available_W("max_contingency", h, mach, dev)
    frac = rng.uniform(0.0, 1.0, n)
    power = direct.idle_power_W + frac * (0.999 * avail - direct.idle_power_W)
    a = deck.operating_point(power, h, mach, dev)
    b = direct.operating_point(power, h, mach, dev)
    assert np.all(a["feasible"]) and np.all(b["feasible"])
    for key in KEYS:
        err = np.abs(a[key] / b[key] - 1.0)
        assert np.max(err) < 0.005, (key, float(np.max(err)))
    assert deck.solver.direct_points == 0          # every mission-envelope point came from the table
    avail_deck = deck.power_available_W("max_contingency", h, mach, dev)
    assert np.max(np.abs(avail_deck / avail - 1.0)) < 0.005


def test_deck_is_smooth_along_power(plants):
    deck, _ = plants
    p_mc = deck.engine.ratings["max_contingency"].power_W
    power = np.linspace(0.25, 0.8, 400) * 2 * p_mc          # below the power available at 500 m ISA+5
    wf = deck.operating_point(power, 500.0, 0.1, 5.0)["fuel_flow_kg_s"]
    slope = np.diff(wf) / np.diff(power)
    # C1 interpolation: the slope changes gradually (no jumps at the deck nodes)
    assert np.max(np.abs(np.diff(slope))) < 0.02 * np.mean(np.abs(slope))
    assert np.all(slope > 0)


def test_deck_rebuilt_when_the_definition_changes(tmp_path, monkeypatch):
    # a cache of its own: in a shared one (ROTORSTUDY_CACHE_DIR kept between runs) the changed engine's
    # deck is already there from an earlier run and nothing is rebuilt
    cache = tmp_path / "decks"
    monkeypatch.setenv("ROTORSTUDY_CACHE_DIR", str(cache))
    engine = load_engine(ENGINES / "turmo-ivc.yaml")          # the Turmo deck builds fastest
    EngineDeck.for_engine(engine)
    before = set(cache.glob("engine-*.npz"))
    again = EngineDeck.for_engine(engine)                    # unchanged: loaded, no new file
    assert set(cache.glob("engine-*.npz")) == before
    changed = dataclasses.replace(engine, exhaust_pressure_loss=engine.exhaust_pressure_loss + 0.005)
    other = EngineDeck.for_engine(changed)
    assert len(set(cache.glob("engine-*.npz")) - before) == 1
    # the rebuilt deck describes the changed engine: more exhaust loss, less power at the same SOT
    inlet = inlet_state(engine, 0.0, 0.0, 0.0)
    assert other.at_sot(inlet, 1250.0)["shaft_power_W"] < again.at_sot(inlet, 1250.0)["shaft_power_W"]


def test_outputs_stay_finite_far_outside_the_envelope(plants):
    deck, direct = plants
    p_mc = deck.engine.ratings["max_contingency"].power_W
    powers = np.array([0.0, 1.0, 3.0]) * 2 * p_mc
    grids = np.meshgrid([-300.0, 3000.0, 6000.0], [0.0, 0.5], [-40.0, 45.0], powers, indexing="ij")
    h, m, d, p = (g.ravel() for g in grids)
    for plant in (deck, direct):
        op = plant.operating_point(p, h, m, d)
        for key, value in op.items():
            if key != "reason":
                assert np.all(np.isfinite(np.asarray(value, dtype=float))), key
        assert np.all(op["feasible"] == (op["reason"] == ""))
        assert not np.any(op["feasible"][p == 3.0 * 2 * p_mc])
