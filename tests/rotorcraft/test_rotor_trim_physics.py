"""Trim against physical references: momentum theory + profile power in hover, the power bucket, the
thesis' Puma statement (sec. 6.3.4), the AUM trend (sec. 6.3.5), ground effect."""

from pathlib import Path

import numpy as np
import pytest

from simulators.rotorcraft.aircraft import load_aircraft
from simulators.rotorcraft.atmosphere import RHO0_KG_M3
from simulators.rotorcraft.performance import PowerModel
from simulators.rotorcraft.units import KT_TO_M_S

DATA = Path(__file__).resolve().parents[2] / "studies" / "aircraft"


@pytest.fixture(scope="module")
def models():
    return {name: PowerModel(load_aircraft(DATA / f"{name}.yaml"), decks=False) for name in ("bo105", "puma")}


@pytest.mark.parametrize("name,mass", [("bo105", 2300.0), ("puma", 5805.0)])
def test_hover_power_momentum_plus_profile(models, name, mass):
    model = models[name]
    mr = model.aircraft.main_rotor
    out = model.power_required(mass, 0.0, 0.0, 0.0)
    assert out["feasible"]
    thrust = float(out["main_rotor_thrust_N"])
    area, vt, sigma = mr.area_m2, mr.tip_speed_m_s, mr.solidity
    p_ideal = thrust**1.5 / np.sqrt(2 * RHO0_KG_M3 * area)
    # Leishman (2006) eq. 2.43 / 3.62: P = kappa T v_h + rho A Vt^3 sigma Cd_mean / 8, with the mean
    # section incidence 6 C_T / (sigma a) + 3/2 lambda (blade element momentum, ideal twist) for Cd_mean.
    ct = thrust / (RHO0_KG_M3 * area * vt**2)
    lam = mr.induced_power_factor * np.sqrt(ct / 2)
    alpha = 6 * ct / (sigma * mr.section.lift_slope_per_rad)
    cd_mean = mr.section.cd0 + mr.section.cd2 * alpha**2
    kappa_tip = mr.induced_power_factor / mr.tip_loss_factor   # tip loss: effective disc B^2 A
    p_ref = kappa_tip * p_ideal + RHO0_KG_M3 * area * vt**3 * sigma * cd_mean / 8
    assert float(out["main_rotor_power_W"]) == pytest.approx(p_ref, rel=0.06)
    figure_of_merit = p_ideal / float(out["main_rotor_power_W"])
    assert 0.6 < figure_of_merit < 0.8
    # the trimmed inflow itself is momentum theory's hover inflow, kappa sqrt(C_T / 2) (Leishman 2006,
    # eq. 2.16 with the induced power factor): the power check above is too loose to see a few per cent
    assert float(out["thrust_coefficient"]) == pytest.approx(ct, rel=1e-6)
    assert float(out["inflow_ratio"]) == pytest.approx(lam, rel=1e-6)


def test_bo105_power_bucket(models):
    speeds = np.arange(20, 121, 5) * KT_TO_M_S
    power = models["bo105"].power_required(2300.0, speeds, 0.0, 0.0)["power_required_W"]
    i = int(np.argmin(power))
    coef = np.polyfit(speeds[i - 2:i + 3], power[i - 2:i + 3], 2)
    v_min_kt = -coef[1] / (2 * coef[0]) / KT_TO_M_S
    assert 50 <= v_min_kt <= 75
    assert power[0] > power[i] and power[-1] > power[i]


def test_puma_engine_power_hover_and_mu_032(models):
    # thesis sec. 6.3.4: shaft power of each engine roughly 500 kW in hover and at mu ~ 0.32, 5805 kg.
    # Tolerance +-15 %: "roughly" in the text, our airframe drag is a trend estimate (docs).
    model = models["puma"]
    mr = model.aircraft.main_rotor
    out = model.power_required(5805.0, np.array([0.0, 0.32 * mr.tip_speed_m_s]), 0.0, 0.0)
    per_engine = out["power_required_W"] / model.aircraft.n_engines
    assert out["feasible"].all()
    assert per_engine == pytest.approx([500e3, 500e3], rel=0.15)


def test_heavier_aum_raises_hover_power_more_than_forward_flight(models):
    # thesis sec. 6.3.5: AUM penalty largest in hover (induced losses dominate)
    masses = np.array([[2000.0], [2500.0]])
    out = models["bo105"].power_required(masses, np.array([0.0, 100 * KT_TO_M_S]), 0.0, 0.0)
    p = out["power_required_W"]
    assert p[1, 0] - p[0, 0] > p[1, 1] - p[0, 1] > 0


def test_ground_effect_lowers_hover_power_and_inflow(models):
    model = models["puma"]
    ac = model.aircraft
    # rotor at 0.8 R above ground (thesis sec. 6.3.5)
    h = 0.8 * ac.main_rotor.radius_m - ac.main_rotor.height_above_ground_m
    oge = model.power_required(5805.0, 0.0, 0.0, 0.0)
    ige = model.power_required(5805.0, 0.0, 0.0, 0.0, height_agl_m=h)
    assert float(ige["power_required_W"]) < float(oge["power_required_W"])
    ratio = float(ige["inflow_ratio"] / oge["inflow_ratio"])
    # ~11 % less mean inflow (thesis), 9.8 % Cheeseman-Bennett
    assert ratio == pytest.approx(0.89, abs=0.025)


def test_climb_power_follows_momentum_theory(models):
    model = models["bo105"]
    ac = model.aircraft
    mr = ac.main_rotor
    weight = 2300.0 * 9.80665
    # vertical climb from hover: induced + climb power per unit thrust rises from kappa v_h to
    # Vc + kappa (-Vc/2 + sqrt(Vc^2/4 + v_h^2)) (momentum theory, Johnson 1980 eq. 2.22; kappa on v_i)
    vc = 5.08   # 1 000 fpm
    out = model.power_required(2300.0, 0.0, np.array([0.0, vc]), 0.0)
    dp = float(np.diff(out["main_rotor_power_W"])[0])
    thrust = float(out["main_rotor_thrust_N"][1])
    v_h = np.sqrt(thrust / (2 * RHO0_KG_M3 * mr.area_m2))
    k = mr.induced_power_factor / mr.tip_loss_factor
    expected = thrust * (vc + k * (-vc / 2 + np.sqrt(vc**2 / 4 + v_h**2)) - k * v_h)
    assert dp == pytest.approx(expected, rel=0.08)
    # forward-flight climb at 80 kt: the extra power is about W Vc (potential energy rate; Leishman 2006,
    # sec. 5.6). Measured 1.06 W Vc in climb, 1.02 W Vc saved in descent: the thrust rises ~2 % in the
    # climb (drag now has a downward component, more stabiliser download), which outweighs the small
    # fall of the induced velocity as the disc takes more flow
    out = model.power_required(2300.0, 80 * KT_TO_M_S, np.array([0.0, vc, -vc]), 0.0)
    p = out["main_rotor_power_W"]
    assert float(p[1] - p[0]) == pytest.approx(weight * vc, rel=0.15)
    assert float(p[0] - p[2]) == pytest.approx(weight * vc, rel=0.15)


@pytest.mark.parametrize("name,mass", [("bo105", 2300.0), ("puma", 5805.0)])
def test_tip_path_plane_angle_of_attack_from_the_force_balance(models, name, mass):
    # Steady flight (Leishman 2006, sec. 5.2; Johnson 1980, sec. 5.1): the tip-path plane tilts forward
    # to balance the parasite drag, alpha_TPP = -atan(D / W) - gamma with gamma the flight-path angle;
    # the rotor's own H-force tilts it a little further forward. Sign as agreed for the noise model:
    # positive when the air flows up through the disc (descent).
    from simulators.rotorcraft.units import FPM_TO_M_S, G0_M_S2

    model = models[name]
    v = np.array([60.0, 60.0, 60.0, 100.0, 100.0, 100.0]) * KT_TO_M_S
    vc = np.array([-1000.0, 0.0, 1000.0, -1000.0, 0.0, 1000.0]) * FPM_TO_M_S
    out = model.power_required(mass, v, vc, 0.0)
    assert out["feasible"].all()
    drag = 0.5 * RHO0_KG_M3 * (v**2 + vc**2) * model.aircraft.fuselage.flat_plate_area_m2
    reference = -np.arctan(drag / (mass * G0_M_S2)) - np.arctan2(vc, v)
    difference = np.degrees(out["tpp_aoa_rad"] - reference)
    assert np.all((difference > -1.0) & (difference < 0.05)), difference
    assert out["tpp_aoa_rad"][0] > 0 > out["tpp_aoa_rad"][1] > out["tpp_aoa_rad"][2]
