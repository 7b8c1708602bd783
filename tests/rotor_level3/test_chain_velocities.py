"""The march with the element velocities of the full rotation chain (``kinematics: rotation_chain``,
`chain_velocities.py`, thesis Eqs. 4.4-4.23) against independent references: the gyroscopic flap
response to steady hub rates in hover (Johnson 1980 s. 11.5, as test_hub_rates.py) and the
small-deflection march with a pre-cone. Level 1's harmonic balance at fixed controls:
test_level1_consistency.py, parametrised over the kinematics."""

import dataclasses

import numpy as np
import pytest

from simulators.rotorcraft.rotor.level1.blade_element import rotor_grid
from simulators.rotorcraft.rotor.level3.rotor_march import Controls, WindTunnelCondition, initial_state, march
from tests.rotor_level3.bo105_rotor import BO105, flow, rigid_model

GRID = rotor_grid(BO105, n_radial=12, n_azimuth=72)
SMALL = rigid_model(BO105, GRID)
CHAIN = dataclasses.replace(SMALL, kinematics="rotation_chain")


def test_chain_gyroscopic_response_to_hub_rates():
    """Rigid articulated blade (no offset or spring), hover, pitch rate 0.1 rad/s: the flapping change
    against ``beta_1c = 16 q / (gamma Omega)``, ``beta_1s = q / Omega`` within 3 % of the larger."""
    rotor = dataclasses.replace(BO105, hinge_offset=0.0, flap_spring_N_m_per_rad=0.0)
    grid = rotor_grid(rotor, n_radial=16, n_azimuth=72)
    model = dataclasses.replace(rigid_model(rotor, grid), kinematics="rotation_chain")

    def flapping(q_rate):
        f = WindTunnelCondition(0.0, 0.0, 0.0, 0.05, 1.225, 340.3, pitch_rate_rad_s=q_rate)
        res = march(model, Controls(np.radians(8.0), 0.0, 0.0), f, initial_state(model), n_revs=12)
        return np.array([res.beta1c_rad, res.beta1s_rad])

    a = rotor.section.lift_slope_per_rad
    integral = np.sum(grid.weight * grid.lifting * grid.r**3)
    gamma = 8 * 1.225 * a * rotor.chord_m * rotor.radius_m**4 * integral / (
        2 * rotor.blade_flap_inertia_kg_m2)
    q_rate = 0.1
    closed = np.array([16 * q_rate / gamma, q_rate]) / rotor.omega_rad_s
    change = flapping(q_rate) - flapping(0.0)
    assert np.max(np.abs(change - closed)) < 0.03 * np.max(np.abs(closed))


def test_chain_with_precone_matches_small_deflection_to_second_order():
    """Pre-cone 3 deg, mu = 0.2: the chain and the small-deflection march agree on the flapping within
    0.05 deg and on thrust and torque within 1 % (second-order terms of 3-5 deg angles)."""
    f = flow(0.2, -5.0, 0.02)
    th = Controls(np.radians(8.0), np.radians(1.0), np.radians(-4.0))
    out = []
    for model in (SMALL, CHAIN):
        coned = dataclasses.replace(model, precone_rad=np.radians(3.0))
        out.append(march(coned, th, f, initial_state(coned), n_revs=8))
    small, chain = out
    assert np.degrees([chain.beta0_rad, chain.beta1c_rad, chain.beta1s_rad]) == pytest.approx(
        np.degrees([small.beta0_rad, small.beta1c_rad, small.beta1s_rad]), abs=0.05)
    assert chain.thrust_N == pytest.approx(small.thrust_N, rel=0.01)
    assert chain.torque_N_m == pytest.approx(small.torque_N_m, rel=0.01)
    assert chain.thrust_N != small.thrust_N   # the chain is really used
