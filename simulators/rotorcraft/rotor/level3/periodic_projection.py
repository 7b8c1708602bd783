"""Periodic projection of lightly damped modes between marches: the lag modes of a hingeless blade
(about 0.7/rev with 1-2 % structural damping) need hundreds of revolutions for their start-up transient to
decay, far beyond the trim's revolution cap. For a linear modal equation ``q'' + 2 zeta w q' + w^2 q =
Q(t)`` with a forcing periodic in the revolution, the periodic response is, harmonic by harmonic
(discrete Fourier transform of the forcing over one revolution, Omega the rotor speed),

    q_k = Q_k / (w^2 - (k Omega)^2 + 2 i zeta w k Omega),      q'_k = i k Omega q_k

(e.g. Meirovitch, *Elements of Vibration Analysis*, 2nd ed. 1986, section 3.4, harmonic excitation by
superposition). Replacing the lag coordinates and rates at the end of a march by this response removes
the transient at once; the next march (whose loads see the projected motion) and the periodicity test
of the trim then decide, so the projection is an accelerator, never the answer. Applied to the lag
modes only: the flap forcing contains the strong aerodynamic damping of the flap motion itself and a
projection near the 1/rev flap resonance would amplify its error.
"""

from __future__ import annotations

import dataclasses

import numpy as np


def periodic_response(forces: np.ndarray, frequencies_rad_s: np.ndarray, damping: np.ndarray,
                      rotor_speed_rad_s: float) -> tuple[np.ndarray, np.ndarray]:
    """``(q, q')`` at the last sample of the periodic response to ``forces`` (samples over one
    revolution, equally spaced, the last at the end: ``n_steps x ... x n_modes``)."""
    n = forces.shape[0]
    harmonic = np.fft.fftfreq(n, d=1.0 / n) * rotor_speed_rad_s  # k Omega, signed
    f_hat = np.fft.fft(forces, axis=0)
    shape = (n,) + (1,) * (forces.ndim - 1)
    k = harmonic.reshape(shape)
    h = frequencies_rad_s**2 - k**2 + 2j * damping * frequencies_rad_s * k
    q_hat = f_hat / h
    q = np.fft.ifft(q_hat, axis=0)[-1].real
    qdot = np.fft.ifft(1j * k * q_hat, axis=0)[-1].real
    return q, qdot


def discrete_periodic_response(transition: np.ndarray, weights: np.ndarray,
                               forces: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """``(q, q')`` at the last sample of the periodic orbit of the march's own recursion (periodic
    shooting in closed form): with the implicit stencil of :mod:`.modal_integrator`, ``x_{n+1} = T x_n +
    g_n``, ``g_n = sum_j W_j F_{n-3+j}`` (indices modulo the revolution), the ``N``-periodic solution is,
    per discrete Fourier harmonic ``z_k = exp(2 pi i k / N)``, ``X_k = (z_k I - T)^-1 G_k`` (the
    monodromy ``x_0 = (I - T^N)^-1 sum T^(N-1-n) g_n`` written harmonic by harmonic). ``transition`` is
    ``n_modes x 2 x 2``, ``weights`` ``5 x n_modes x 2`` (the ``"implicit"`` stencil), ``forces``
    ``N x ... x n_modes`` (sample ``n`` at the end of step ``n``, the last at the end of the march).
    Unlike :func:`periodic_response` (the continuous oscillator's), the orbit is the one the march
    integrates, so a march started from it is periodic to round-off for that forcing."""
    n = forces.shape[0]
    rolled = np.stack([np.roll(forces, 3 - j, axis=0) for j in range(weights.shape[0])])  # F_{n-3+j}
    g_q = np.einsum("jn...m,jm->n...m", rolled, weights[..., 0])
    g_v = np.einsum("jn...m,jm->n...m", rolled, weights[..., 1])
    gq_hat, gv_hat = np.fft.fft(g_q, axis=0), np.fft.fft(g_v, axis=0)
    z = np.exp(2j * np.pi * np.fft.fftfreq(n, d=1.0 / n) / n).reshape((n,) + (1,) * (forces.ndim - 1))
    t00, t01, t10, t11 = (transition[:, i, j] for i, j in ((0, 0), (0, 1), (1, 0), (1, 1)))
    a, b, c, d = z - t00, -t01, -t10, z - t11  # z I - T
    det = a * d - b * c
    q_hat = (d * gq_hat - b * gv_hat) / det
    v_hat = (-c * gq_hat + a * gv_hat) / det
    return np.fft.ifft(q_hat, axis=0)[-1].real, np.fft.ifft(v_hat, axis=0)[-1].real


def project_lag_modes(model, result, integrator=None):
    """The march's end state with the lag coordinates and rates of every blade replaced by the
    periodic response to the last revolution's lag forcing (``result.generalised_forces``): the
    march's own discrete orbit (:func:`discrete_periodic_response`) when its ``integrator`` (the
    :class:`.modal_integrator.DuhamelIntegrator` of all modes) is given, else the continuous
    oscillator's (:func:`periodic_response`)."""
    if model.lag_modes is None or result.generalised_forces is None:
        return result.state
    nf = model.n_flap
    w = model.lag_modes.frequencies_rad_s
    if np.any(w <= 0.0):
        return result.state
    forces = result.generalised_forces[:, :, nf:]
    if integrator is None:
        q_lag, v_lag = periodic_response(forces, w, model.lag_modes.damping_ratios, model.rotor.omega_rad_s)
    else:
        q_lag, v_lag = discrete_periodic_response(integrator.transition[nf:],
                                                  integrator.weights["implicit"][:, nf:], forces)
    q, v = result.state.q.copy(), result.state.qdot.copy()
    q[:, nf:], v[:, nf:] = q_lag, v_lag
    return dataclasses.replace(result.state, q=q, qdot=v)
