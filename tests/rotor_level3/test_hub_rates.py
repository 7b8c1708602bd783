"""Steady hub angular rates in the level-3 march (rotor/level3/rotor_march.py ``hub_rate_forces`` and
the rates' element velocity): the gyroscopic flap response of a rigid articulated blade (no offset, no
spring: nu = 1) in hover against the closed form of the linear flap equation (Johnson, *Helicopter
Theory*, 1980, section 11.5; Padfield, *Helicopter Flight Dynamics*, 2007, section 3.2.1)::

    beta'' + (gamma / 8) beta' + beta = (gamma / 8)(p sin psi + q cos psi) / Omega
                                        + 2 (p cos psi - q sin psi) / Omega

(``psi`` from downstream, roll rate ``p`` starboard-down, pitch rate ``q`` nose-up), whose periodic
solution is ``beta_1c = (16 q / gamma - p) / Omega``, ``beta_1s = (16 p / gamma + q) / Omega``: the disc
lags the shaft by ``16 / gamma`` rates per rev in the plane of the rotation and precesses by one rate per
rev across it. ``gamma / 8`` is the Lock number's flap damping on the march's own radial quadrature
(lifting stations, linear lift slope of the section). The flapping is taken as the change from the same
march without rates."""

import dataclasses

import numpy as np
import pytest

from simulators.rotorcraft.rotor.level1.blade_element import rotor_grid
from simulators.rotorcraft.rotor.level3.rotor_march import Controls, WindTunnelCondition, initial_state, march
from tests.rotor_level3.bo105_rotor import BO105, rigid_model

ROTOR = dataclasses.replace(BO105, hinge_offset=0.0, flap_spring_N_m_per_rad=0.0)
GRID = rotor_grid(ROTOR, n_radial=16, n_azimuth=72)
MODEL = rigid_model(ROTOR, GRID)
DENSITY = 1.225


def _flapping(p, q):
    flow = WindTunnelCondition(0.0, 0.0, 0.0, 0.05, DENSITY, 340.3, roll_rate_rad_s=p, pitch_rate_rad_s=q)
    res = march(MODEL, Controls(np.radians(8.0), 0.0, 0.0), flow, initial_state(MODEL), n_revs=12)
    return np.array([res.beta1c_rad, res.beta1s_rad])


def _lock_damping():
    """gamma / 8 = rho a c R^4 / (2 I) sum(w r^3) over the lifting stations."""
    a = ROTOR.section.lift_slope_per_rad
    integral = np.sum(GRID.weight * GRID.lifting * GRID.r**3)
    return DENSITY * a * ROTOR.chord_m * ROTOR.radius_m**4 * integral / (2 * ROTOR.blade_flap_inertia_kg_m2)


@pytest.mark.parametrize("p, q", [(0.0, 0.1), (0.1, 0.0), (-0.06, 0.08)])
def test_gyroscopic_flap_response_to_steady_rates(p, q):
    omega = ROTOR.omega_rad_s
    sixteen_over_gamma = 2.0 / _lock_damping()
    expected = np.array([(sixteen_over_gamma * q - p) / omega, (sixteen_over_gamma * p + q) / omega])
    got = _flapping(p, q) - _flapping(0.0, 0.0)
    assert got == pytest.approx(expected, abs=0.03 * np.max(np.abs(expected)))


def test_without_the_gyroscopic_term_the_response_is_wrong():
    """The inertial (gyroscopic) part is necessary: with the aerodynamic part alone (the hub rotation's
    velocity at the elements) a pitch rate leaves only the precession ``beta_1s = q / Omega`` and not the
    lag ``beta_1c = 16 q / (gamma Omega)`` of the disc behind the shaft (a guard that the test above can
    fail)."""
    omega = ROTOR.omega_rad_s
    flow = WindTunnelCondition(0.0, 0.0, 0.0, 0.05, DENSITY, 340.3, pitch_rate_rad_s=0.1)
    no_gyro = dataclasses.replace(MODEL, modes=dataclasses.replace(MODEL.modes,
                                                                  first_moment=np.zeros(1)))
    res = march(no_gyro, Controls(np.radians(8.0), 0.0, 0.0), flow, initial_state(no_gyro), n_revs=12)
    got = np.array([res.beta1c_rad, res.beta1s_rad]) - _flapping(0.0, 0.0)
    assert got[1] == pytest.approx(0.1 / omega, rel=0.05)      # q / Omega
    assert abs(got[0]) < 0.05 * 2.0 / _lock_damping() * 0.1 / omega
