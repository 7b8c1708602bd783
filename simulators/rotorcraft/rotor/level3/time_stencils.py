"""The thesis' second-order backward time-difference stencils of the blade deflections (Goulos 2012,
Eqs. 4.15-4.17; the scheme of its Ref. 9, time-accurate free-wake analysis), on histories sampled at a
constant step ``dt`` along axis 0 (oldest first):

- Eq. 4.15, the rate half a step before the newest sample:
  ``w'(t + dt/2) = (3 w(t + dt) - w(t) - 3 w(t - dt) + w(t - 2 dt)) / (4 dt)``;
- Eq. 4.16, the rate at ``t`` (4.15 with ``w(t + dt/2) = (w(t) + w(t + dt)) / 2``):
  ``(3 w(t + dt) + 2 w(t) - 4 w(t - dt) - 2 w(t - 2 dt) + w(t - 3 dt)) / (8 dt)``;
- Eq. 4.17, the second derivative at ``t``: Eq. 4.15's stencil applied to the half-step rates
  ``w'(t + dt/2), w'(t - dt/2), w'(t - 3 dt/2), w'(t - 5 dt/2)`` (seven samples, ``t + dt`` .. ``t - 5 dt``).

The level-3 march takes its modal rates from the fifth-order convolution integrator instead
(:mod:`.modal_integrator`: exact for the homogeneous part); these stencils give the thesis' rates of any
sampled deflection history (e.g. to compare with it, or for deflections known only as samples).
"""

from __future__ import annotations

import numpy as np


def half_step_rate(w, dt: float) -> np.ndarray:
    """Eq. 4.15 at every instant with three older samples: ``w'`` at ``t_k + dt/2`` for ``k = 2 .. n-2``
    (the newest sample at ``t_k + dt``), shape ``(n - 3,) + w.shape[1:]``."""
    w = np.asarray(w, dtype=float)
    return (3.0 * w[3:] - w[2:-1] - 3.0 * w[1:-2] + w[:-3]) / (4.0 * dt)


def rate(w, dt: float) -> np.ndarray:
    """Eq. 4.16: ``w'`` at ``t_k`` for ``k = 3 .. n-2``, shape ``(n - 4,) + w.shape[1:]``."""
    w = np.asarray(w, dtype=float)
    return (3.0 * w[4:] + 2.0 * w[3:-1] - 4.0 * w[2:-2] - 2.0 * w[1:-3] + w[:-4]) / (8.0 * dt)


def second_derivative(w, dt: float) -> np.ndarray:
    """Eq. 4.17: ``w''`` at ``t_k`` for ``k = 5 .. n-2`` from Eq. 4.15's half-step rates, shape
    ``(n - 6,) + w.shape[1:]``."""
    return half_step_rate(half_step_rate(w, dt), dt)
