"""Consistency of the level-3 time march with level 1 (issue 13): one rigid flap mode, uniform inflow
and quasi-steady aerodynamics reproduce level 1's harmonic-balance rotor (power within 1 %, controls
within 0.2 deg) in wind-tunnel trim. Level 1 (rotor/level1/blade_element.py with the flap equations of
rotor/level1/trim.py) is solved here by its own harmonic balance."""

import dataclasses

import numpy as np
import pytest
from scipy.optimize import fsolve

from simulators.rotorcraft.rotor.level1.blade_element import rotor_grid
from simulators.rotorcraft.rotor.level3.rotor_march import Controls, initial_state, march
from simulators.rotorcraft.rotor.level3.wind_tunnel_trim import TrimTargets, wind_tunnel_trim
from tests.rotor_level3.bo105_rotor import BO105, flow, level1, level1_trim, rigid_model

GRID = rotor_grid(BO105, n_radial=12, n_azimuth=72)
MODEL = rigid_model(BO105, GRID)


@pytest.mark.parametrize("kinematics", ["small_deflection", "rotation_chain"])
def test_march_at_fixed_controls_matches_level1_flapping_and_loads(kinematics):
    """Same controls: the periodic time-marched flapping equals the harmonic balance (first harmonics
    within 0.02 deg) and thrust and torque agree within 0.5 %, with the small-deflection element
    velocities and with those of the full rotation chain (`chain_velocities.py`; measured 0.014 deg,
    -0.13 % thrust, -0.16 % torque: second-order terms of the 3-4 deg flap angles)."""
    model = dataclasses.replace(MODEL, kinematics=kinematics)
    f = flow(0.2, -5.0, 0.02)
    th = (np.radians(8.0), np.radians(1.0), np.radians(-4.0))
    beta = fsolve(lambda b: level1(GRID, (*th, *b), f)[0], [0.05, 0.0, 0.0], xtol=1e-12)
    _, loads = level1(GRID, (*th, *beta), f)
    res = march(model, Controls(*th), f, initial_state(model), n_revs=8)
    assert res.periodicity < 1e-4
    assert np.degrees([res.beta0_rad, res.beta1c_rad, res.beta1s_rad]) == pytest.approx(
        np.degrees(beta), abs=0.02)
    assert res.thrust_N == pytest.approx(loads.thrust_N[0], rel=0.005)
    assert res.torque_N_m == pytest.approx(loads.torque_N_m[0], rel=0.005)


CASES = [(0.1, -2.0, 0.03, 25000.0), (0.25, -3.0, 0.015, 30000.0)]


@pytest.mark.parametrize("mu,shaft_deg,lam,thrust", CASES)
def test_wind_tunnel_trim_reproduces_level1(mu, shaft_deg, lam, thrust):
    """Trimmed to the same thrust with the tip-path plane normal to the shaft: collective and cyclics
    within 0.2 deg and power within 1 % of level 1 (conditions far from autorotation, where 1 % of a
    near-zero power would not be a meaningful tolerance)."""
    f = flow(mu, shaft_deg, lam)

    x = level1_trim(GRID, thrust, f)
    power_1 = level1(GRID, x, f)[1].torque_N_m[0] * BO105.omega_rad_s
    sol = wind_tunnel_trim(MODEL, f, TrimTargets(thrust), Controls(0.12, 0.0, 0.0), initial_state(MODEL))
    controls = np.degrees([sol.controls.theta0_rad, sol.controls.theta1c_rad, sol.controls.theta1s_rad])
    assert controls == pytest.approx(np.degrees(x[:3]), abs=0.2)
    assert sol.result.power_W == pytest.approx(power_1, rel=0.01)
    assert sol.result.thrust_N == pytest.approx(thrust, rel=1e-5)


def test_hub_moments_match_level1_and_can_be_prescribed():
    """Rigid mode: the hub moments summed from the blade root moments equal level 1's hub stiffness
    relation M_x = -k_hub beta_1s, M_y = -k_hub beta_1c (k_hub = N_b I Omega^2 (nu^2 - 1) / 2) within
    0.5 %, and a trim to those hub moments (the thesis' wind-tunnel mode) returns the flapping within
    0.01 deg."""
    f = flow(0.2, -4.0, 0.015)
    k_hub = BO105.n_blades * BO105.blade_flap_inertia_kg_m2 * BO105.omega_rad_s**2 * (
        BO105.flap_frequency_sq - 1) / 2
    b1c, b1s = np.radians(0.5), np.radians(-0.8)
    tilt = wind_tunnel_trim(MODEL, f, TrimTargets(25000.0, b1c, b1s), Controls(0.12, 0.0, 0.0),
                            initial_state(MODEL))
    assert tilt.result.hub_roll_N_m == pytest.approx(-k_hub * b1s, rel=0.005)
    assert tilt.result.hub_pitch_N_m == pytest.approx(-k_hub * b1c, rel=0.005)
    moments = wind_tunnel_trim(MODEL, f, TrimTargets(25000.0, hub_roll_N_m=-k_hub * b1s,
                                                     hub_pitch_N_m=-k_hub * b1c),
                               Controls(0.12, 0.0, 0.0), initial_state(MODEL))
    assert np.degrees([moments.result.beta1c_rad, moments.result.beta1s_rad]) == pytest.approx(
        np.degrees([b1c, b1s]), abs=0.01)
