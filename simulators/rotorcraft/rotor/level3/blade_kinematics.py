"""The full rotation chain of an elastic blade element (Goulos 2012, Eqs. 4.1-4.23), vectorised over
any leading shape (blades, stations, instants).

Frames: the hub-wind axes, the non-rotating shaft frame O (x aft, y starboard, z up the shaft;
``[HW] = diag(-1, 1, -1)``, Eq. 4.2), the rotating root frame ``A_i`` of blade ``i`` at the root/hinge
``e R`` (Eq. 4.4) reached by ``[A_i] = [Theta_0][B_pre][Z_pre][Psi_i]`` (Eqs. 4.5-4.6: collective,
pre-cone, pre-lag, azimuth), and the local element frame ``b`` of the deformed elastic axis,
``[T_i^b] = [theta_c][beta][zeta][theta_tw][lambda][A_i]`` (Eqs. 4.22-4.23; ``x`` along the deformed
axis, ``y`` towards the trailing edge). Element position in ``A_i`` from the equivalent flap and lag
angles ``beta = asin(w_flap / (r - eR))``, ``zeta = asin(w_lag / (r - eR))`` (Eqs. 4.9-4.10), their rates
(4.11-4.12), the element angular rates of a hingeless (pitch inboard, 4.13) or articulated (pitch
outboard of the hinge, 4.14) blade, relative velocity and acceleration (4.18), their transformation to
O (4.19) and the absolute ones with the hub's motion (4.3, 4.7-4.8, 4.20), then in the local frame
(4.21).

Choices where the thesis is silent or loose:

- Eq. 4.7b writes the root frame's angular acceleration as ``[p_dot, q_dot, r_dot + Omega_dot]``; the
  inertial derivative of ``omega_o + Omega e_z`` with the shaft axis ``e_z`` turning with the body also
  has the gyroscopic part ``Omega omega_o x e_z``, which is included here (the finite-difference check
  of ``tests/rotor_level3/test_blade_kinematics.py`` fails without it when the body rotates).
- The local frame's flap and lag rotations take the angles of the deformed axis' *tangent*
  (:func:`axis_angles`, passed as ``axis_flap_rad``, ``axis_lag_rad``), so that ``e_x^b`` is tangent
  to the deformed elastic axis as the thesis states; with the equivalent (secant) angles of Eq. 4.10
  given instead, the frame follows the chord from the root (identical for a rigid blade).
- Eq. 4.18a's relative velocity ``omega_p x r_p`` is the exact derivative of Eq. 4.9 for flap-only or
  lag-only motion; with both it departs from it at third order in the angles (tested, stated).
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

HUB_WIND = np.diag([-1.0, 1.0, -1.0])   # Eq. 4.2: O <-> hub-wind axes ([HW] = [HW]^-1)


def _rotation(a, axis: int, sign: float) -> np.ndarray:
    """Elementary rotation about ``axis`` for angles ``a`` (any shape -> shape + (3, 3)): cosines on
    the other two diagonal places, ``sign * sin`` above the diagonal's pair and ``-sign * sin`` below."""
    a = np.asarray(a, dtype=float)
    out = np.zeros(a.shape + (3, 3))
    i, j = [k for k in range(3) if k != axis]
    c, s = np.cos(a), np.sin(a)
    out[..., axis, axis] = 1.0
    out[..., i, i] = c
    out[..., j, j] = c
    out[..., i, j] = sign * s
    out[..., j, i] = -sign * s
    return out


def _rot_x(a):
    """``[[1, 0, 0], [0, c, s], [0, -s, c]]`` (Eqs. 4.6a, 4.23b)."""
    return _rotation(a, 0, 1.0)


def _rot_y(a):
    """``[[c, 0, s], [0, 1, 0], [-s, 0, c]]`` (Eqs. 4.6b, 4.23d)."""
    return _rotation(a, 1, 1.0)


def _rot_z(a):
    """``[[c, -s, 0], [s, c, 0], [0, 0, 1]]`` (Eqs. 4.6c, 4.23a, 4.23c)."""
    return _rotation(a, 2, -1.0)


def _cross(a, b) -> np.ndarray:
    """``a x b`` over the last axis, broadcast (numpy's ``cross`` without its axis shuffling)."""
    a, b = np.asarray(a, dtype=float), np.asarray(b, dtype=float)
    out = np.empty(np.broadcast_shapes(a.shape, b.shape))
    out[..., 0] = a[..., 1] * b[..., 2] - a[..., 2] * b[..., 1]
    out[..., 1] = a[..., 2] * b[..., 0] - a[..., 0] * b[..., 2]
    out[..., 2] = a[..., 0] * b[..., 1] - a[..., 1] * b[..., 0]
    return out


def root_frame(psi_rad, collective_rad=0.0, precone_rad=0.0, prelag_rad=0.0) -> np.ndarray:
    """``[A_i] = [Theta_0][B_pre][Z_pre][Psi_i]`` (Eqs. 4.5-4.6), O -> A_i, shape ``psi.shape + (3, 3)``;
    ``[Psi_i]`` is the transpose of ``_rot_z(psi)`` (Eq. 4.6d)."""
    psi = np.asarray(psi_rad, dtype=float)
    full = np.broadcast_shapes(psi.shape, np.shape(collective_rad), np.shape(precone_rad),
                               np.shape(prelag_rad))
    psi_m = np.swapaxes(_rot_z(np.broadcast_to(psi, full)), -1, -2)
    return (_rot_x(np.broadcast_to(collective_rad, full)) @ _rot_y(np.broadcast_to(precone_rad, full))
            @ _rot_z(np.broadcast_to(prelag_rad, full)) @ psi_m)


def local_frame(root, axis_flap_rad, axis_lag_rad, twist_rad=0.0, sweep_rad=0.0,
                cyclic_rad=0.0) -> np.ndarray:
    """``[T_i^b] = [theta_c][beta][zeta][theta_tw][lambda][A_i]`` (Eqs. 4.22-4.23), O -> b, for root
    frames ``root`` (``... x 3 x 3``) and the element angles (broadcast against ``root[..., 0, 0]``);
    ``[theta_c] = -[[-1, 0, 0], [0, c, s], [0, -s, c]]`` (Eq. 4.23e)."""
    shape = np.broadcast_shapes(root.shape[:-2], np.shape(axis_flap_rad), np.shape(axis_lag_rad),
                                np.shape(twist_rad), np.shape(sweep_rad), np.shape(cyclic_rad))

    def b(a):
        return np.broadcast_to(np.asarray(a, dtype=float), shape)

    theta_c = _rot_x(b(cyclic_rad)) * np.array([1.0, -1.0, -1.0])[:, None]
    return (theta_c @ _rot_y(b(axis_flap_rad)) @ _rot_z(b(axis_lag_rad)) @ _rot_x(b(twist_rad))
            @ _rot_z(b(sweep_rad)) @ np.broadcast_to(root, shape + (3, 3)))


def equivalent_angle(w, w_dot, w_ddot, length):
    """Equivalent angle ``asin(w / L)`` (Eq. 4.10) and its first and second time derivatives
    (Eqs. 4.11-4.12) for a deflection ``w`` at the distance ``L = r - eR`` from the root/hinge."""
    x = np.asarray(w, dtype=float) / length
    c = 1.0 - x * x
    rate = w_dot / length / np.sqrt(c)
    accel = c**-1.5 * (w_dot / length) ** 2 * x + c**-0.5 * w_ddot / length
    return np.arcsin(x), rate, accel


def axis_angles(length, w, w_slope, v, v_slope, twist_rad=0.0, sweep_rad=0.0):
    """Flap and lag angles of the deformed elastic axis' tangent for :func:`local_frame` (so that its
    ``e_x`` is the unit tangent): the span derivative of Eq. 4.9's position ``(sqrt((L^2 - w^2)(L^2 -
    v^2)) / L, -v, w)`` for deflections ``w``, ``v`` and slopes ``dw/dr``, ``dv/dr`` at ``L = r - eR``,
    taken into the twisted and swept axes that [beta][zeta] act in (Eq. 4.22's order)."""
    length = np.asarray(length, dtype=float)
    a, b = length**2 - np.square(w), length**2 - np.square(v)
    root_ab = np.sqrt(a * b)
    dx = ((2 * length - 2 * w * w_slope) * b + a * (2 * length - 2 * v * v_slope)) / (2 * root_ab * length) \
        - root_ab / length**2
    t = np.stack(np.broadcast_arrays(dx, -np.asarray(v_slope, float), np.asarray(w_slope, float)), -1)
    t = np.einsum("...ij,...j->...i", _rot_x(np.broadcast_to(twist_rad, t.shape[:-1]))
                  @ _rot_z(np.broadcast_to(sweep_rad, t.shape[:-1])), t)
    t = t / np.linalg.norm(t, axis=-1, keepdims=True)
    return np.arcsin(t[..., 2]), np.arctan2(-t[..., 1], t[..., 0])


def element_position(length, beta, zeta) -> np.ndarray:
    """``r_p/A_i`` in ``A_i`` (Eq. 4.9): ``L (cos b cos z, -sin z, sin b)``, shape ``... x 3``."""
    length = np.asarray(length, dtype=float)
    return length[..., None] * np.stack([np.cos(beta) * np.cos(zeta), -np.sin(zeta), np.sin(beta)], -1)


def element_rates(beta_rate, zeta_rate, cyclic_rate=0.0, hinged: bool = False, root_flap=0.0,
                  root_lag=0.0) -> np.ndarray:
    """Element angular rate (or acceleration: pass the second derivatives) in ``A_i``: hingeless,
    pitch inboard of the root (Eq. 4.13) ``(theta_c', -beta', -zeta')``; articulated, pitch outboard of
    the hinge (Eq. 4.14) with the hinge's flap and lag angles ``root_flap``, ``root_lag``:
    ``(cb cz theta_c', -sz cb theta_c' - beta', sb theta_c' - zeta')``."""
    shape = np.broadcast_shapes(np.shape(beta_rate), np.shape(zeta_rate), np.shape(cyclic_rate),
                                np.shape(root_flap), np.shape(root_lag))
    tc = np.broadcast_to(cyclic_rate, shape)
    if not hinged:
        return np.stack([tc, -np.broadcast_to(beta_rate, shape), -np.broadcast_to(zeta_rate, shape)], -1)
    cb, sb, cz, sz = np.cos(root_flap), np.sin(root_flap), np.cos(root_lag), np.sin(root_lag)
    return np.stack([np.broadcast_to(cb * cz * tc, shape), np.broadcast_to(-sz * cb * tc - beta_rate, shape),
                     np.broadcast_to(sb * tc - zeta_rate, shape)], -1)


@dataclass(frozen=True)
class HubMotion:
    """Motion of the hub (Eq. 4.3) in O: velocity (m/s), acceleration (m/s^2), angular velocity
    ``(p, q, r)`` (rad/s) and angular acceleration (rad/s^2), all inertial, expressed in O; the rotor
    speed ``Omega`` (rad/s) and its rate."""

    omega_rad_s: float
    velocity_m_s: np.ndarray = field(default_factory=lambda: np.zeros(3))
    acceleration_m_s2: np.ndarray = field(default_factory=lambda: np.zeros(3))
    angular_velocity_rad_s: np.ndarray = field(default_factory=lambda: np.zeros(3))
    angular_acceleration_rad_s2: np.ndarray = field(default_factory=lambda: np.zeros(3))
    omega_dot_rad_s2: float = 0.0

    def root_rates(self) -> tuple[np.ndarray, np.ndarray]:
        """The root frame's absolute angular velocity ``omega_o + Omega e_z`` (Eq. 4.7a) and its
        inertial derivative ``omega_o_dot + Omega_dot e_z + Omega omega_o x e_z`` (Eq. 4.7b with the
        gyroscopic part, see the module docstring)."""
        e_z = np.array([0.0, 0.0, 1.0])
        w_o = np.asarray(self.angular_velocity_rad_s, dtype=float)
        w = w_o + self.omega_rad_s * e_z
        w_dot = (np.asarray(self.angular_acceleration_rad_s2, dtype=float) + self.omega_dot_rad_s2 * e_z
                 + self.omega_rad_s * _cross(w_o, e_z))
        return w, w_dot


@dataclass(frozen=True)
class ElementKinematics:
    """Absolute position (from the hub centre), velocity and acceleration of the elements in O
    (``... x 3``), the local frames ``[T_i^b]`` (``... x 3 x 3``) and the velocity and acceleration in
    the local frames (Eq. 4.21)."""

    position_m: np.ndarray
    velocity_m_s: np.ndarray
    acceleration_m_s2: np.ndarray
    frame: np.ndarray
    velocity_local_m_s: np.ndarray
    acceleration_local_m_s2: np.ndarray


def _apply(matrix, vec):
    return np.einsum("...ij,...j->...i", matrix, vec)


def _velocity_terms(hub: HubMotion, psi_rad, root_radius_m, length_m, beta, zeta, rate, root):
    """Root position and velocity in O (Eqs. 4.4, 4.8a), the element's position relative to the root
    and its relative velocity in O (Eqs. 4.9, 4.18a, 4.19) and its absolute velocity (Eq. 4.20a)."""
    w_a, _ = hub.root_rates()
    psi = np.asarray(psi_rad, dtype=float)
    r_a = root_radius_m * np.stack([np.cos(psi), np.sin(psi), np.zeros_like(psi)], -1)      # Eq. 4.4
    u_a = hub.velocity_m_s + _cross(w_a, r_a)                                                # Eq. 4.8a
    r_rel = element_position(length_m, beta, zeta)                                           # Eq. 4.9
    back = np.swapaxes(root, -1, -2)                                                         # [A_i]^-1
    r_o, u_o = _apply(back, r_rel), _apply(back, _cross(rate, r_rel))                        # 4.18a, 4.19
    return r_a, r_rel, r_o, u_o, u_a + u_o + _cross(w_a, r_o)                                # Eq. 4.20a


def element_velocity(hub: HubMotion, psi_rad, root_radius_m, length_m, beta, zeta, rate, root):
    """The absolute element velocity in O alone (Eq. 4.20a; arguments as :func:`element_kinematics`)."""
    return _velocity_terms(hub, psi_rad, root_radius_m, length_m, beta, zeta, rate, root)[-1]


def element_kinematics(hub: HubMotion, psi_rad, root_radius_m, length_m, beta, zeta, rate, accel,
                       root, frame) -> ElementKinematics:
    """Eqs. 4.4, 4.8, 4.9, 4.18-4.21 for elements at ``length_m`` outboard of the root radius
    ``root_radius_m`` (``e R``) at root azimuths ``psi_rad``, equivalent angles ``beta``, ``zeta``,
    element angular rates ``rate`` and accelerations ``accel`` in ``A_i`` (``... x 3``, from
    :func:`element_rates`), root frames ``root`` (:func:`root_frame`) and local frames ``frame``
    (:func:`local_frame`); all broadcast together."""
    w_a, w_a_dot = hub.root_rates()
    r_a, r_rel, r_o, u_o, vel = _velocity_terms(hub, psi_rad, root_radius_m, length_m, beta, zeta, rate,
                                                root)
    a_a = hub.acceleration_m_s2 + _cross(w_a, _cross(w_a, r_a)) + _cross(w_a_dot, r_a)       # Eq. 4.8b
    a_rel = _cross(accel, r_rel) + _cross(rate, _cross(rate, r_rel))                         # Eq. 4.18b
    a_o = _apply(np.swapaxes(root, -1, -2), a_rel)                                           # Eq. 4.19c
    acc = (a_a + a_o + 2.0 * _cross(w_a, u_o) + _cross(w_a_dot, r_o)
           + _cross(w_a, _cross(w_a, r_o)))                                                  # Eq. 4.20b
    return ElementKinematics(r_a + r_o, vel, acc, frame, _apply(frame, vel), _apply(frame, acc))
