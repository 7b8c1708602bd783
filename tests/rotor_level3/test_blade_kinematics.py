"""The rotation chain of Goulos (2012) Eqs. 4.1-4.23 (`blade_kinematics.py`) and the time stencils
4.15-4.17 (`time_stencils.py`) against independent references: orthonormal frames; velocities and
accelerations against finite differences of the inertial position vector of the element (a rotating,
translating, accelerating hub; pre-cone, pre-lag, collective, offset); the local frame's x axis
against the finite-difference tangent of the deformed elastic axis; the blade-element velocities of
the small-deflection march at zero deflection; the stencils' second order on a known function."""

import numpy as np
import pytest
from scipy.linalg import expm

from simulators.rotorcraft.rotor.level3 import blade_kinematics as bk
from simulators.rotorcraft.rotor.level3 import time_stencils as ts

OMEGA = 44.4          # rad/s (Bo105)
RADIUS = 4.91         # m
ROOT = 0.075 * RADIUS  # root / hinge radius e R
GEOM = dict(collective_rad=0.14, precone_rad=0.045, prelag_rad=0.03)


def _skew(w):
    return np.array([[0.0, -w[2], w[1]], [w[2], 0.0, -w[0]], [-w[1], w[0], 0.0]])


def _deflections(t, length, flap=True, lag=True, scale=1.0):
    """A prescribed flap and lag history at one element: w, w_dot, w_ddot (m, m/s, m/s^2)."""
    a_f, a_l = (0.06 * scale * length if flap else 0.0), (0.025 * scale * length if lag else 0.0)
    ph_f, ph_l = OMEGA * t + 0.3, 1.7 * OMEGA * t - 0.4
    w_f = (a_f * (1.0 + 0.4 * np.sin(ph_f)), a_f * 0.4 * OMEGA * np.cos(ph_f),
           -a_f * 0.4 * OMEGA**2 * np.sin(ph_f))
    w_l = (a_l * (1.0 + 0.5 * np.cos(ph_l)), -a_l * 0.5 * 1.7 * OMEGA * np.sin(ph_l),
           -a_l * 0.5 * (1.7 * OMEGA) ** 2 * np.cos(ph_l))
    return w_f, w_l


def _hub(rotating=True):
    w_o = np.array([0.12, -0.07, 0.05]) if rotating else np.zeros(3)
    return bk.HubMotion(OMEGA, velocity_m_s=np.array([-45.0, 3.0, -2.0]),
                        acceleration_m_s2=np.array([0.8, -0.3, 1.1]), angular_velocity_rad_s=w_o)


def _inertial_position(t, hub, length, psi0, **kw):
    """The element's position in an inertial frame equal to O at t = 0: hub path X0 + V t + A t^2 / 2,
    O turning at the constant omega_o, the root frame at psi0 + Omega t, the deflections of Eq. 4.9."""
    w_f, w_l = _deflections(t, length, **kw)
    beta, zeta = np.arcsin(w_f[0] / length), np.arcsin(w_l[0] / length)
    psi = psi0 + OMEGA * t
    root = bk.root_frame(psi, **GEOM)
    r_rel = bk.element_position(length, beta, zeta)
    r_o = ROOT * np.array([np.cos(psi), np.sin(psi), 0.0]) + root.T @ r_rel
    body = expm(_skew(hub.angular_velocity_rad_s) * t)
    return hub.velocity_m_s * t + 0.5 * hub.acceleration_m_s2 * t * t + body @ r_o


def _chain(hub, length, psi0, **kw):
    """Eqs. 4.4-4.20 at t = 0 (hingeless element rates, no cyclic pitch rate: the position of Eq. 4.9
    does not turn with the cyclic pitch)."""
    (w, wd, wdd), (v, vd, vdd) = _deflections(0.0, length, **kw)
    beta, b_rate, b_acc = bk.equivalent_angle(w, wd, wdd, length)
    zeta, z_rate, z_acc = bk.equivalent_angle(v, vd, vdd, length)
    root = bk.root_frame(psi0, **GEOM)
    frame = bk.local_frame(root, beta, zeta)
    return bk.element_kinematics(hub, psi0, ROOT, length, beta, zeta, bk.element_rates(b_rate, z_rate),
                                 bk.element_rates(b_acc, z_acc), root, frame)


def _finite_differences(hub, length, psi0, h=2e-4, **kw):
    """Velocity and acceleration at t = 0 by the sixth-order central differences of the position."""
    x = np.array([_inertial_position(k * h, hub, length, psi0, **kw) for k in range(-3, 4)])
    d1 = (-x[0] + 9 * x[1] - 45 * x[2] + 45 * x[4] - 9 * x[5] + x[6]) / (60 * h)
    d2 = (2 * x[0] - 27 * x[1] + 270 * x[2] - 490 * x[3] + 270 * x[4] - 27 * x[5] + 2 * x[6]) / (180 * h * h)
    return x[3], d1, d2


@pytest.mark.parametrize("direction", ["flap", "lag"])
@pytest.mark.parametrize("psi0", [0.3, 2.2, 4.6])
def test_velocity_and_acceleration_against_finite_differences(direction, psi0):
    """Flap-only or lag-only motion (where Eq. 4.18's element rates are the exact derivative of Eq. 4.9)
    of an element at 0.7 R on a pre-coned, pre-lagged, pitched blade of a translating, accelerating and
    rotating hub: position exact, velocity and acceleration within 1e-7 of their size."""
    hub, length = _hub(), 0.7 * RADIUS - ROOT
    kw = dict(flap=direction == "flap", lag=direction == "lag")
    kin = _chain(hub, length, psi0, **kw)
    x, v, a = _finite_differences(hub, length, psi0, **kw)
    assert np.allclose(kin.position_m, x, atol=1e-12)
    assert np.max(np.abs(kin.velocity_m_s - v)) < 1e-7 * np.linalg.norm(v)
    assert np.max(np.abs(kin.acceleration_m_s2 - a)) < 1e-7 * np.linalg.norm(a)


def test_literal_eq_4_7b_misses_the_gyroscopic_acceleration():
    """Without ``Omega omega_o x e_z`` in the root frame's angular acceleration (the literal Eq. 4.7b)
    the acceleration of a rotating hub's element is off by exactly ``|Omega (omega_o x e_z) x r_p|``
    (2.7 m/s^2 here): shown necessary (the same check passes with it, above)."""
    hub, length, psi0 = _hub(), 0.7 * RADIUS - ROOT, 1.0
    literal = bk.HubMotion(OMEGA, hub.velocity_m_s, hub.acceleration_m_s2, hub.angular_velocity_rad_s,
                           -OMEGA * np.cross(hub.angular_velocity_rad_s, [0.0, 0.0, 1.0]))
    _, _, a = _finite_differences(hub, length, psi0, flap=True, lag=False)
    kin = _chain(literal, length, psi0, flap=True, lag=False)
    error = np.linalg.norm(kin.acceleration_m_s2 - a)
    gyro = OMEGA * np.cross(hub.angular_velocity_rad_s, [0.0, 0.0, 1.0])
    expected = np.linalg.norm(np.cross(gyro, kin.position_m))
    assert expected > 1.0
    assert abs(error - expected) < 1e-6 * np.linalg.norm(a)


def test_combined_flap_and_lag_departs_at_third_order():
    """With both deflections Eq. 4.18a (rotation of Eq. 4.9's vector by the element rates) departs
    from the exact derivative of Eq. 4.9 at third order in the angles: within
    ``L (|beta'| + |zeta'|)(beta^2 + zeta^2)``, and halving the deflections divides it by about 8."""
    hub, length, psi0 = _hub(rotating=False), 0.7 * RADIUS - ROOT, 0.8
    errors = []
    for scale in (1.0, 0.5):
        kin = _chain(hub, length, psi0, scale=scale)
        _, v, _ = _finite_differences(hub, length, psi0, scale=scale)
        (w, wd, _), (u, ud, _) = _deflections(0.0, length, scale=scale)
        bound = (abs(wd) + abs(ud)) * ((w / length) ** 2 + (u / length) ** 2)
        errors.append(np.linalg.norm(kin.velocity_m_s - v))
        assert errors[-1] < bound
    assert 6.0 < errors[0] / errors[1] < 10.0


def test_frames_are_rotations():
    """[A_i] (Eqs. 4.5-4.6), [T_i^b] (Eqs. 4.22-4.23) and [HW] (Eq. 4.2): orthonormal, determinant +1,
    for random angles over every azimuth; [HW] is its own inverse (the thesis' note under Eq. 4.30)."""
    rng = np.random.default_rng(3)
    psi = np.linspace(0.0, 2 * np.pi, 13)
    root = bk.root_frame(psi, collective_rad=0.2, precone_rad=0.04, prelag_rad=-0.02)
    frame = bk.local_frame(root, *rng.uniform(-0.3, 0.3, (5, psi.size)))
    for m in (root, frame, bk.HUB_WIND[None]):
        assert np.allclose(m @ np.swapaxes(m, -1, -2), np.eye(3), atol=1e-14)
        assert np.allclose(np.linalg.det(m), 1.0, atol=1e-14)
    assert np.allclose(bk.HUB_WIND @ bk.HUB_WIND, np.eye(3))


def test_local_x_axis_is_tangent_to_the_deformed_elastic_axis():
    """The local frame of the tangent angles of :func:`axis_angles` (its e_x, row 0 of [T_i^b]) is the
    unit tangent of the deformed elastic axis, the finite-difference derivative along the span of the
    positions of Eq. 4.9 for a curved flap and lag deflection (pre-cone and pre-lag included)."""
    r = np.linspace(0.2, 1.0, 9) * RADIUS
    length = r - ROOT

    def w(x):
        return 0.02 * x**2 / RADIUS, 0.04 * x / RADIUS

    def v(x):
        return -0.01 * x**2 / RADIUS + 0.01 * x, -0.02 * x / RADIUS + 0.01

    psi = 1.3
    root = bk.root_frame(psi, **GEOM)

    def position(x):
        beta, zeta = np.arcsin(w(x)[0] / x), np.arcsin(v(x)[0] / x)
        return (root.T @ bk.element_position(x, beta, zeta)[..., None])[..., 0]

    h = 1e-5
    tangent = (position(length + h) - position(length - h)) / (2 * h)
    tangent /= np.linalg.norm(tangent, axis=-1, keepdims=True)
    flap, lag = bk.axis_angles(length, *w(length), *v(length), twist_rad=-0.12)
    frame = bk.local_frame(root, flap, lag, twist_rad=-0.12)
    assert np.max(np.abs(frame[:, 0, :] - tangent)) < 1e-9


def test_zero_deflection_gives_the_march_blade_element_velocities():
    """No deflection, pitch, pre-cone or pre-lag: the air velocity at the element in the local frame
    is the small-deflection march's (`rotor_march.RotorModel.element_loads`, Johnson 1980 ch. 5):
    ``u_T = r + mu_x sin psi + mu_y cos psi``, ``u_P = lambda - mu_z - r (p sin psi + q cos psi) / Omega``
    (hub rates: roll starboard-down, pitch nose-up), to 1e-12; with a pre-cone ``beta_p`` ``u_P`` gains
    ``beta_p (mu_x cos psi - mu_y sin psi)`` (the march's slope term) to second order in ``beta_p``."""
    v_t = OMEGA * RADIUS
    mu_x, mu_y, mu_z, lam, p, q = 0.22, 0.03, 0.02, 0.045, 0.11, -0.07
    psi = np.linspace(0.0, 2 * np.pi, 25)[:, None]
    r = np.linspace(0.2, 1.0, 5)[None, :]
    hub = bk.HubMotion(OMEGA, velocity_m_s=v_t * np.array([-mu_x, mu_y, -mu_z]),
                       angular_velocity_rad_s=np.array([-p, q, 0.0]))

    def air(precone):
        root = bk.root_frame(psi, precone_rad=precone)
        frame = bk.local_frame(root, 0.0, 0.0)
        zero = np.zeros(np.broadcast_shapes(psi.shape, r.shape))
        rates = bk.element_rates(zero, zero)
        kin = bk.element_kinematics(hub, psi, 0.0, r * RADIUS, zero, zero, rates, rates, root, frame)
        rel = -kin.velocity_m_s - np.array([0.0, 0.0, lam * v_t])
        return np.einsum("...ij,...j->...i", frame, rel) / v_t

    u = air(0.0)
    assert np.allclose(u[..., 1], r + mu_x * np.sin(psi) + mu_y * np.cos(psi), atol=1e-12, rtol=0)
    assert np.allclose(u[..., 2], lam - mu_z - r * (p * np.sin(psi) + q * np.cos(psi)) / OMEGA,
                       atol=1e-12, rtol=0)
    beta_p = 0.04
    gain = air(beta_p)[..., 2] - u[..., 2]
    assert np.max(np.abs(gain - beta_p * (mu_x * np.cos(psi) - mu_y * np.sin(psi)))) < 2 * beta_p**2


def test_articulated_rates_reduce_to_hingeless_at_zero_hinge_angles():
    """Eq. 4.14 with zero hinge flap and lag angles is Eq. 4.13; with hinge angles the cyclic pitch
    rate acts about the feathering axis flapped and lagged with the hinge (its components as written
    in Eq. 4.14)."""
    args = (0.3, -0.2, 0.5)
    assert np.allclose(bk.element_rates(*args, hinged=True), bk.element_rates(*args))
    axis = bk.element_rates(0.0, 0.0, 1.0, hinged=True, root_flap=0.1, root_lag=0.05)
    exact = np.array([np.cos(0.1) * np.cos(0.05), -np.sin(0.05) * np.cos(0.1), np.sin(0.1)])
    assert np.allclose(axis, exact, atol=1e-15)


def test_time_stencils_second_order():
    """Eqs. 4.15-4.17 on w = sin(omega t): errors against the exact derivatives fall by about 4 when
    the step halves (second order), and 4.15 is the rate half a step before its newest sample."""
    omega, t_end = 3.0, 1.2
    errors = []
    for n in (40, 80, 160):
        t = np.linspace(0.0, t_end, n + 1)
        dt = t[1] - t[0]
        w = np.sin(omega * t)
        e1 = np.max(np.abs(ts.half_step_rate(w, dt) - omega * np.cos(omega * (t[2:-1] + dt / 2))))
        e2 = np.max(np.abs(ts.rate(w, dt) - omega * np.cos(omega * t[3:-1])))
        e3 = np.max(np.abs(ts.second_derivative(w, dt) + omega**2 * np.sin(omega * t[5:-1])))
        errors.append((e1, e2, e3))
    errors = np.array(errors)
    ratios = errors[:-1] / errors[1:]
    assert np.all((ratios > 3.5) & (ratios < 4.6)), ratios
