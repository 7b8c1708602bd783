"""Predictions of a fitted :class:`scipy.interpolate.RBFInterpolator`, equal to its own to the bit,
computed by numpy and scipy's ``cdist`` instead of scipy's pythran loop (issue 16).

scipy evaluates ``s(x) = sum_i w_i phi(|x - y_i|) + sum_j c_j p_j((x - shift) / scale)`` in a
compiled loop (``_build_evaluation_coefficients``) that holds Python's global interpreter lock for the
whole batch: a search's surfaces predicted on two threads then run one after the other. Here the same
arithmetic: the Euclidean distances by ``scipy.spatial.distance.cdist`` (the same sum of squared
differences and square root, equal to the bit, see the test), the kernel written as scipy's
(``r**3`` compiled as ``r * r * r``; the thin-plate spline ``r**2 log r``, 0 at r = 0), the monomials of
degree <= 1 (exact: ``1`` and the shifted coordinates), the same memory chunks and the same product
``vec @ coeffs``. cdist and numpy's array operations release the lock.

Used only where it is exact: no ``neighbors``, a kernel of :data:`EXACT_KERNELS`, polynomial degree
<= 1 (a product of several coordinates could be rounded in another order); otherwise
:func:`predict` calls the interpolator itself."""

from __future__ import annotations

import numpy as np
from scipy.interpolate import RBFInterpolator
from scipy.spatial.distance import cdist


def _thin_plate_spline(r: np.ndarray) -> np.ndarray:
    out = np.zeros_like(r)
    positive = r > 0
    rp = r[positive]
    out[positive] = rp * rp * np.log(rp)
    return out


#: kernels of scipy's RBFInterpolator written as its compiled code evaluates them (of r = eps * distance)
EXACT_KERNELS = {
    "linear": lambda r: -r,
    "cubic": lambda r: r * r * r,
    "thin_plate_spline": _thin_plate_spline,
}


def exact(model: RBFInterpolator) -> bool:
    """Whether :func:`predict` evaluates ``model`` by numpy (to the bit) rather than by calling it."""
    powers = np.asarray(getattr(model, "powers", np.zeros((0, 0))))
    return (
        getattr(model, "neighbors", 0) is None
        and model.kernel in EXACT_KERNELS
        and (powers.size == 0 or bool(np.all(powers.sum(axis=1) <= 1)))
        and np.asarray(model.d).dtype == np.float64
    )


def _coefficients(model: RBFInterpolator, x: np.ndarray) -> np.ndarray:
    """scipy's evaluation matrix (q, p + r): kernel of the scaled distances, then the monomials."""
    y, eps, powers = model.y, model.epsilon, model.powers
    p, r = y.shape[0], powers.shape[0]
    vec = np.empty((x.shape[0], p + r))
    vec[:, :p] = EXACT_KERNELS[model.kernel](cdist(x * eps, y * eps))
    if r:
        xhat = (x - model._shift) / model._scale
        vec[:, p:] = np.where(powers[None, :, :] == 1, xhat[:, None, :], 1.0).prod(axis=2)
    return vec


def predict(model: RBFInterpolator, x: np.ndarray) -> np.ndarray:
    """``model(x)`` (the same chunks of at most scipy's memory budget, the same product)."""
    if not exact(model):
        return model(x)
    x = np.ascontiguousarray(np.asarray(x, dtype=np.float64))
    if x.ndim != 2 or x.shape[1] != model.y.shape[1]:
        return model(x)  # scipy's own error message
    nx = x.shape[0]
    budget = max(x.size + model.y.size + model.d.size, 1_000_000)
    chunk = budget // (model.powers.shape[0] + model.y.shape[0]) + 1
    coeffs = model._coeffs
    if chunk <= nx:
        out = np.empty((nx, model.d.shape[1]))
        for i in range(0, nx, chunk):
            out[i:i + chunk] = _coefficients(model, x[i:i + chunk]) @ coeffs
    else:
        out = _coefficients(model, x) @ coeffs
    return out.reshape((nx,) + tuple(model.d_shape))
