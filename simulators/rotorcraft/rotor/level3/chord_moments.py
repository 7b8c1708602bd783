"""Chord (lag) bending moments of blade 0 over the last revolution of a march, by force summation and by
modal curvature (Goulos 2012 section 4.3: chordwise bending moments against azimuth; Bielawa 2006
section 4.6 for the force summation).

The in-plane load per span (positive aft, along the lag deflection ``v``) is the element drag of the
march, the lag inertial and centrifugal loads ``-m v_ddot + m Omega^2 v`` (:mod:`.force_summation`) and
the Coriolis load of the flap motion ``2 m Omega u_dot`` with the radial foreshortening velocity
``u_dot(r) = -int_root^r w' w_dot' d(rho)`` (:mod:`.coriolis_coupling`). Time derivatives of the
periodic modal response are spectral (exact for a band-limited periodic response). The moment is
positive when it bends the blade aft (``EI v''``, ``v`` aft).
"""

from __future__ import annotations

from collections.abc import Callable

import numpy as np
from scipy.integrate import cumulative_trapezoid

from .bending_moments import flap_moment_coefficients
from .force_summation import force_summation_moments, periodic_acceleration


def periodic_rate(q_history: np.ndarray, omega_rad_s: float) -> np.ndarray:
    """First time derivative of a response sampled uniformly over one revolution (steps x modes), by
    spectral differentiation (the Nyquist term dropped)."""
    n = q_history.shape[0]
    k = np.fft.rfftfreq(n, d=1.0 / n) * omega_rad_s
    spectrum = np.fft.rfft(q_history, axis=0)
    if n % 2 == 0:
        spectrum[-1] = 0.0
    return np.fft.irfft(1j * k[:, None] * spectrum, n=n, axis=0)


def foreshortening_rate(flap_slope: Callable[[np.ndarray], np.ndarray], q_flap: np.ndarray,
                        qdot_flap: np.ndarray, r_m: np.ndarray) -> np.ndarray:
    """Radial velocity ``u_dot(r) = -int_{r_0}^r w' w_dot' d(rho)`` (m/s; steps x n_r) of the flap
    motion at increasing radii ``r_m`` (``r_m[0]``: the flap root), modal slopes ``flap_slope(r_m)``."""
    slope = flap_slope(r_m)
    return -cumulative_trapezoid((q_flap @ slope) * (qdot_flap @ slope), r_m, axis=-1, initial=0.0)


def march_chord_moments(blade, lag_solution, n_lag: int, flap_slope, flap_root_m: float, n_flap: int,
                        stations_r_over_R, result, r_stations, root_cutout: float,
                        rotor_speed_rad_s: float, n_grid: int = 400) -> tuple[np.ndarray, np.ndarray]:
    """``(force summation, modal curvature)`` chord moments (steps x stations, N m) of blade 0 over the
    last revolution of a :class:`~.rotor_march.MarchResult` whose modal coordinates are ``n_flap`` flap
    modes (slopes ``flap_slope(r_m)``, root ``flap_root_m``) then ``n_lag`` lag modes of
    ``lag_solution``; the element in-plane forces interpolated linearly between the aerodynamic stations
    ``r_stations`` (r/R), constant from the first station in to the root cut-out, zero inboard."""
    omega = rotor_speed_rad_s
    q_flap = result.q_blade0[:, :n_flap]
    q_lag = result.q_blade0[:, n_flap:n_flap + n_lag]
    qdd_lag = periodic_acceleration(q_lag, omega)
    grid = np.linspace(flap_root_m, blade.radius_m, n_grid)
    coriolis = (2.0 * omega * blade.mass_per_length_kg_m(grid)[None, :]
                * foreshortening_rate(flap_slope, q_flap, periodic_rate(q_flap, omega), grid))
    xs = np.concatenate([[root_cutout], r_stations]) * blade.radius_m
    out = np.empty((q_lag.shape[0], len(stations_r_over_R)))
    for k in range(q_lag.shape[0]):  # per output instant (not a march loop)
        f_k = np.concatenate([[result.f_x_blade0[k, 0]], result.f_x_blade0[k]])

        def applied(r, f_k=f_k, c_k=coriolis[k]):
            drag = np.where(r >= xs[0], np.interp(r, xs, f_k), 0.0)
            return drag + np.interp(r, grid, c_k, left=0.0)

        out[k] = force_summation_moments(blade, lag_solution, stations_r_over_R, q_lag[k], qdd_lag[k],
                                         applied, omega)
    curvature = q_lag @ flap_moment_coefficients(lag_solution, blade, stations_r_over_R, n_lag)
    return out, curvature
