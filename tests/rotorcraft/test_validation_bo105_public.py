"""Bo105 / 250-C20B model against independent public numbers (docs/validation.md, "Independent checks").

Each reference is a published figure that no part of the model was fitted to:
- [NRW] Landesamt fuer Zentrale Polizeiliche Dienste NRW, "Bo 105 CBS" (police fleet 1978-2004),
  https://lzpd.polizei.nrw/medien/bo-105-cbs : "Verbrauch ca. 200 l/h", cruise 210 km/h, MTOW 2 500 kg.
- [TMK] Technik-Museum Kassel, "Rettungshubschrauber BO 105 C" (D-HDFK, ADAC Christoph 7),
  https://www.tmkkassel.de/index.php/sammlungsgebiete/feuer-loesch-und-rettungswesen/83-rettungshubschrauber :
  fuel 460 kg, "Kraftstoffverbrauch 220 kg/h", cruise 242 km/h, take-off mass 2 300 kg.
- [FLM] Eurocopter Flight Manual BO 105 CB-5/CBS-5, 5.2.1 Power Assurance Check (LBA approved):
  "maintain level flight with 60 KIAS (VY)", https://www.easymanua.ls/eads/eurocopter-bo-105-cbs-5/manual?p=143
- [AEHS] Aircraft Engine Historical Society, Allison/Rolls-Royce 250-B17F (Series II family engine):
  SFC 0.613 lb/shp-hr at take-off to 0.673 lb/shp-hr at 75 % cruise,
  http://enginehistory.org/GasTurbines/Allison/allison1.shtml
- [CR3144] Heffley et al., "A compilation and analysis of helicopter handling qualities data",
  NASA CR-3144 (1979), Table III-1 (BO-105C), as quoted in a public repository's aircraft definition
  (a secondary quotation: no original copy was reachable): main rotor R 4.91 m, c 0.27 m, 4 blades,
  twist -8 deg, shaft tilt 3 deg forward, 424 rpm, blade flap inertia 219.50 kg m^2; tail rotor 2
  blades, R 0.95 m, c 0.18 m, gear ratio 5.24; tail arm 5.99 m (FS 335 - CG FS 99.15).
"""

from pathlib import Path

import numpy as np
import pytest

from simulators.rotorcraft.aircraft import load_aircraft
from simulators.rotorcraft.atmosphere import isa
from simulators.rotorcraft.engine import Powerplant, load_engine
from simulators.rotorcraft.performance import PowerModel
from simulators.rotorcraft.units import KT_TO_M_S

STUDIES = Path(__file__).resolve().parents[2] / "studies"
JET_A1_DENSITY_KG_PER_L = (0.775, 0.840)   # ASTM D1655 / DEF STAN 91-091 limits at 15 C


@pytest.fixture(scope="module")
def bo105():
    aircraft = load_aircraft(STUDIES / "aircraft" / "bo105.yaml")
    power = PowerModel(aircraft, decks=False)
    plant = Powerplant(load_engine(aircraft.engine_file), aircraft.n_engines, decks=False)
    return aircraft, power, plant


def _fuel_flow_kg_h(bo105, mass_kg, airspeed_kt, altitude_m):
    _, power, plant = bo105
    v = np.asarray(airspeed_kt, dtype=float) * KT_TO_M_S
    out = power.power_required(mass_kg, v, 0.0, altitude_m)
    op = plant.operating_point(out["power_required_W"], altitude_m, v / isa(altitude_m).speed_of_sound_m_s)
    assert np.all(out["feasible"]) and np.all(op["feasible"])
    return out["power_required_W"], op["fuel_flow_kg_s"] * 3600.0


def test_cruise_fuel_flow_lies_in_the_band_of_published_operator_figures(bo105):
    # [NRW] 200 l/h = 155-168 kg/h (Jet A-1 density limits); [TMK] 220 kg/h. The two operators'
    # figures differ by ~35 %, so the test band is their envelope with 10 % either side:
    # [0.9 x 155, 1.1 x 220] kg/h, at their cruise speeds (113 kt [NRW], 131 kt [TMK]), 2 300 kg
    # ([TMK] take-off mass), 1 500 ft ISA (the police and passenger cruise altitude).
    low = 0.9 * 200.0 * JET_A1_DENSITY_KG_PER_L[0]
    high = 1.1 * 220.0
    _, fuel = _fuel_flow_kg_h(bo105, 2300.0, [113.0, 131.0], 1500.0 * 0.3048)
    print("cruise fuel flow at 113 / 131 kt:", np.round(fuel, 1), "kg/h; band", round(low, 1), round(high, 1))
    assert np.all((fuel >= low) & (fuel <= high)), fuel


def test_minimum_power_speed_is_near_the_flight_manual_vy(bo105):
    # [FLM] Vy = 60 KIAS. Best rate of climb is where the excess power is largest, i.e. at the
    # minimum of the level-flight power-required curve (Leishman 2006, sec. 5.4). Sea level ISA,
    # 2 300 kg; the curve is sampled every 2 kt; tolerance +-10 kt (the bucket is flat: ~1 % of power).
    speeds = np.arange(30.0, 100.0 + 1e-9, 2.0)
    power, _ = _fuel_flow_kg_h(bo105, 2300.0, speeds, 0.0)
    v_min = speeds[int(np.argmin(power))]
    print(f"minimum-power speed {v_min:.0f} kt (flight manual Vy 60 KIAS)")
    assert 50.0 <= v_min <= 70.0, v_min


def test_part_power_sfc_rise_matches_the_model_250_series_trend(bo105):
    # [AEHS] 250-B17F: SFC(75 %) / SFC(take-off) = 0.673 / 0.613 = 1.098. The 250-B17F is a
    # turboprop of the same Model 250 family, so only the trend is compared (+-0.05), not the level.
    _, _, plant = bo105
    p_to = plant.engine.ratings["take_off"].power_W
    op = plant.operating_point(plant.n_engines * np.array([1.0, 0.75]) * p_to, 0.0, 0.0)
    ratio = op["sfc_kg_per_J"][1] / op["sfc_kg_per_J"][0]
    print(f"SFC(75 %) / SFC(100 %) = {ratio:.3f} (250-B17F: {0.673 / 0.613:.3f})")
    assert abs(ratio - 0.673 / 0.613) <= 0.05, ratio


def test_geometry_matches_nasa_cr3144(bo105):
    """The rotor geometry of studies/aircraft/bo105.yaml (thesis Table 7.1 and values recalled from
    Padfield, marked [PAD]) against NASA CR-3144 Table III-1 [CR3144]. Not compared: the blade flap
    inertia, ours 231.7 kg m^2 [PAD], is 5.6 % above CR-3144's 219.5 (docs/validation.md)."""
    aircraft, _, _ = bo105
    m, t = aircraft.main_rotor, aircraft.tail_rotor
    assert (m.n_blades, t.n_blades) == (4, 2)
    assert m.radius_m == pytest.approx(4.91, rel=1e-3) and m.chord_m == pytest.approx(0.27, rel=1e-3)
    assert m.omega_rad_s == pytest.approx(424 * 2 * np.pi / 60, rel=1e-3)
    assert np.degrees(m.twist_rad) == pytest.approx(-8.0, abs=0.01)
    assert np.degrees(m.shaft_tilt_rad) == pytest.approx(3.0, abs=0.01)
    assert t.radius_m == pytest.approx(0.95, rel=1e-3) and t.chord_m == pytest.approx(0.18, rel=0.01)
    assert t.omega_rad_s == pytest.approx(5.24 * m.omega_rad_s, rel=0.005)   # gear ratio 5.24
    assert t.arm_m == pytest.approx(335 * 0.0254 - 99.15 * 0.0254, rel=0.005)  # 5.99 m
