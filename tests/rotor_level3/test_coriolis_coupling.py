"""Flap-lag Coriolis coupling of the level-3 modal equations (rotor/level3/coriolis_coupling.py) against
references that do not use it: the Newton-Euler moments of a rigid rod on a flap-lag hinge turning at
Omega (positions of its mass points in the inertial frame, accelerations by central differences in
time), the closed-form rigid-blade Coriolis moments ``2 I Omega beta beta_dot`` (lag) and
``-2 I Omega beta zeta_dot`` (flap), and the defining property of gyroscopic forces (no net work) on
the Bo105's chapter-3 elastic modes."""

from pathlib import Path

import numpy as np
import pytest

from simulators.rotorcraft.aircraft import load_aircraft
from simulators.rotorcraft.modal import blade_modes, load_blade
from simulators.rotorcraft.rotor.level3.coriolis_coupling import coriolis_coupling

ROOT = Path(__file__).resolve().parents[2]
OMEGA, RADIUS, HINGE, MASS = 44.4, 4.9, 0.3, 6.5           # rad/s, m, m, kg/m (uniform rod)
INERTIA = MASS * (RADIUS - HINGE) ** 3 / 3.0                 # about the hinge


def _rigid_coupling():
    """One rigid flap and one rigid lag mode of the rod, mass-normalised: ``X = Y = (r - e) / sqrt(I)``
    (flap coordinate ``sqrt(I) beta``, lag coordinate ``sqrt(I) zeta_aft``)."""
    root_i = np.sqrt(INERTIA)
    return coriolis_coupling(lambda r: np.full((1, r.size), 1.0 / root_i),
                             lambda r: ((r - HINGE) / root_i)[None, :],
                             lambda r: np.full(r.size, MASS), HINGE, RADIUS, OMEGA)


def _newton_euler_moments(beta, beta_dot, zeta_lead, zeta_dot, n=400, h=1e-4):
    """Moments about the hinge (N m) of the inertial forces ``-m a`` of the rod's mass points, turning at
    OMEGA about the shaft z: (lag moment about z, positive in the direction of rotation; flap moment
    about the flap hinge axis, positive flap-up), at t = 0 with constant angle rates."""
    s = (np.arange(n) + 0.5) * (RADIUS - HINGE) / n
    dm = MASS * (RADIUS - HINGE) / n

    def position(t):
        b, z, a = beta + beta_dot * t, zeta_lead + zeta_dot * t, OMEGA * t
        local = np.stack([HINGE + s * np.cos(b) * np.cos(z), s * np.cos(b) * np.sin(z),
                          s * np.sin(b)])
        rot = np.array([[np.cos(a), -np.sin(a), 0.0], [np.sin(a), np.cos(a), 0.0], [0.0, 0.0, 1.0]])
        return rot @ local

    accel = (position(h) - 2 * position(0.0) + position(-h)) / h**2
    arm = position(0.0) - np.array([[HINGE], [0.0], [0.0]])
    moment = np.sum(np.cross(arm.T, -dm * accel.T), axis=0)
    flap_axis = np.array([np.sin(zeta_lead), -np.cos(zeta_lead), 0.0])  # flap-up rotation axis
    return moment[2], moment @ flap_axis


def test_rigid_blade_closed_form_moments():
    beta, beta_dot, zeta_aft_dot = 0.06, 2.1, -0.7
    root_i = np.sqrt(INERTIA)
    q = np.array([[root_i * beta]])
    flap, lag = _rigid_coupling().generalised_forces(q, np.array([[root_i * beta_dot]]),
                                                     np.array([[root_i * zeta_aft_dot]]))
    # generalised force x sqrt(I) = moment about the hinge (aft-positive lag)
    assert root_i * lag[0, 0] == pytest.approx(-2 * INERTIA * OMEGA * beta * beta_dot, rel=1e-6)
    assert root_i * flap[0, 0] == pytest.approx(2 * INERTIA * OMEGA * beta * zeta_aft_dot, rel=1e-6)


def test_rigid_rod_newton_euler():
    """The Coriolis parts of the rod's exact moments: the lag moment at zero lag angle and rate (no
    centrifugal lag moment there) is ``2 I Omega beta_dot sin(beta) cos(beta)``; the flap moment's part
    odd in the lag rate is ``-2 I Omega zeta_dot sin(beta) cos(beta)``. The coupling's linear forms
    agree to O(beta^2)."""
    beta, beta_dot, zeta_dot = 0.05, 1.7, 0.9
    root_i = np.sqrt(INERTIA)
    coupling = _rigid_coupling()
    lag_ne, _ = _newton_euler_moments(beta, beta_dot, 0.0, 0.0)
    _, lag_q = coupling.generalised_forces(np.array([[root_i * beta]]), np.array([[root_i * beta_dot]]),
                                           np.zeros((1, 1)))
    assert -root_i * lag_q[0, 0] == pytest.approx(lag_ne, rel=3 * beta**2)   # lead-positive
    assert lag_ne == pytest.approx(2 * INERTIA * OMEGA * beta_dot * np.sin(beta) * np.cos(beta), rel=1e-4)
    _, up = _newton_euler_moments(beta, 0.0, 0.0, zeta_dot)
    _, down = _newton_euler_moments(beta, 0.0, 0.0, -zeta_dot)
    flap_ne = 0.5 * (up - down)
    flap_q, _ = coupling.generalised_forces(np.array([[root_i * beta]]), np.zeros((1, 1)),
                                            np.array([[-root_i * zeta_dot]]))  # lead rate = aft -zeta_dot
    assert root_i * flap_q[0, 0] == pytest.approx(flap_ne, rel=3 * beta**2)
    assert flap_ne == pytest.approx(-2 * INERTIA * OMEGA * zeta_dot * np.sin(beta) * np.cos(beta), rel=1e-4)


def test_elastic_coupling_does_no_work():
    """Bo105 blade, 6 flap and 4 lag chapter-3 modes, random coordinates and rates of 4 blades: the
    Coriolis generalised forces' power ``sum Q q_dot`` vanishes (gyroscopic), while each part does not."""
    aircraft = load_aircraft(ROOT / "studies/aircraft/bo105.yaml")
    blade = load_blade(aircraft.source_file)
    omega = aircraft.main_rotor.omega_rad_s
    sol = blade_modes(blade, rotor_speed_rad_s=omega, n_modes=6)
    coupling = coriolis_coupling(lambda r: sol["flap"].mode_shapes(r, derivative=1)[:6],
                                 lambda r: sol["lag"].mode_shapes(r)[:4], blade.mass_per_length_kg_m,
                                 blade.root_radius_m("flap"), blade.radius_m, omega)
    rng = np.random.default_rng(3)
    q, qd, pd = rng.normal(size=(4, 6)), rng.normal(size=(4, 6)), rng.normal(size=(4, 4))
    flap, lag = coupling.generalised_forces(q, qd, pd)
    flap_power, lag_power = np.sum(flap * qd), np.sum(lag * pd)
    assert abs(flap_power) > 1e-3 * np.sum(np.abs(flap * qd))
    assert flap_power + lag_power == pytest.approx(0.0, abs=1e-12 * np.sum(np.abs(flap * qd)))
