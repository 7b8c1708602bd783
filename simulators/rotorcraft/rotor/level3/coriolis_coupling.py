"""Flap-lag Coriolis coupling of the elastic blade's modal equations (the Coriolis terms of the element
acceleration, Goulos 2012 Eqs. 4.18-4.20 and the inertial loads of Eq. 4.24, to second order in the
deflections, as in the moderate-deflection blade equations of Hodges & Dowell, NASA TN D-7818, 1974).

In the blade frame turning at ``Omega`` a point of the elastic axis moves radially by the flap
foreshortening ``u(r) = -1/2 int_e^r w'^2 d(rho)`` and in-plane by the lag deflection ``v(r)`` (positive
aft, against rotation). The Coriolis acceleration ``2 Omega x v_rel`` gives two inertial loads per span:

* in-plane, from the radial velocity ``u_dot = -int_e^r w' w_dot' d(rho)``: ``f_aft = 2 m Omega u_dot``
  (flapping up pulls mass inward, the blade leads: for a rigid blade the lead moment ``2 I Omega beta
  beta_dot``);
* radial, from the lag velocity: ``f_r = -2 m Omega v_dot``, acting through the flap foreshortening; its
  virtual work ``int f_r delta u dr`` gives the flap generalised force ``-int w' X_i' T_c d(rho)`` with
  the Coriolis tension ``T_c(rho) = int_rho^R f_r dr`` (rigid blade: ``-2 I Omega beta zeta_dot`` for a
  lead rate ``zeta_dot``).

With mass-normalised flap modes ``X_a`` and lag modes ``Y_j`` both are bilinear in the coordinates through
one tensor ``G[j, a, b] = int_e^R m Y_j(r) int_e^r X_a' X_b' d(rho) dr``::

    Q_flap_i = 2 Omega sum_{a, j} q_a p_dot_j G[j, a, i],
    Q_lag_j  = -2 Omega sum_{a, b} q_a q_dot_b G[j, a, b]

(``q``: flap, ``p``: lag coordinates); the two do no work together (``sum Q q_dot = 0``: gyroscopic), for
any quadrature of ``G``. The radial integrals use the trapezoidal rule on ``n_points`` radii from the root.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass

import numpy as np
from scipy.integrate import cumulative_trapezoid, trapezoid


@dataclass(frozen=True, eq=False)
class CoriolisCoupling:
    """The coupling tensor ``G`` (n_lag x n_flap x n_flap, per unit generalised masses), the rotor speed
    (rad/s) and ``G`` arranged for the two products (built by :func:`coriolis_coupling`)."""

    tensor: np.ndarray
    omega_rad_s: float
    flap_matrix: np.ndarray   # (n_flap * n_lag) x n_flap: [a, j] -> i
    lag_matrix: np.ndarray    # (n_flap * n_flap) x n_lag: [a, b] -> j

    def generalised_forces(self, q_flap: np.ndarray, qdot_flap: np.ndarray,
                           qdot_lag: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """Coriolis generalised forces (flap, lag) of every blade (n_blades x n_flap, n_blades x n_lag)
        for the coordinates and rates (n_blades x n_modes)."""
        nb = q_flap.shape[0]
        two_omega = 2.0 * self.omega_rad_s
        flap = two_omega * ((q_flap[:, :, None] * qdot_lag[:, None, :]).reshape(nb, -1) @ self.flap_matrix)
        lag = -two_omega * ((q_flap[:, :, None] * qdot_flap[:, None, :]).reshape(nb, -1) @ self.lag_matrix)
        return flap, lag


def coriolis_coupling(flap_slope: Callable[[np.ndarray], np.ndarray],
                      lag_shape: Callable[[np.ndarray], np.ndarray],
                      mass_per_length: Callable[[np.ndarray], np.ndarray], root_m: float, radius_m: float,
                      omega_rad_s: float, n_points: int = 2001) -> CoriolisCoupling:
    """The coupling of flap modes of slopes ``flap_slope(r_m)`` (n_flap x n_r, per metre) and lag modes
    of deflections ``lag_shape(r_m)`` (n_lag x n_r, metres) on a blade of mass per length
    ``mass_per_length(r_m)`` (kg/m) from ``root_m`` (hinge or clamp) to the tip ``radius_m``."""
    r = np.linspace(root_m, radius_m, n_points)
    slope = np.atleast_2d(flap_slope(r))
    lag = np.atleast_2d(lag_shape(r))
    products = slope[:, None, :] * slope[None, :, :]                    # X_a' X_b'
    inner = cumulative_trapezoid(products, r, axis=-1, initial=0.0)    # int_root^r X_a' X_b'
    weighted = mass_per_length(r)[None, :] * lag                        # m Y_j
    tensor = trapezoid(weighted[:, None, None, :] * inner[None], r, axis=-1)
    n_lag, n_flap = tensor.shape[0], tensor.shape[1]
    flap_matrix = np.transpose(tensor, (1, 0, 2)).reshape(n_flap * n_lag, n_flap)
    lag_matrix = np.transpose(tensor, (1, 2, 0)).reshape(n_flap * n_flap, n_lag)
    return CoriolisCoupling(tensor, float(omega_rad_s), flap_matrix, lag_matrix)
