"""Analytic gradient of scipy's :class:`scipy.interpolate.RBFInterpolator` (single output, no
neighbour restriction).

scipy's interpolant is ``y(u) = sum_i c_i phi(eps |u - y_i|) + sum_j a_j prod_l s_l^(p_jl)`` with the
polynomial in ``s = (u - shift) / scale`` (scipy's ``_shift`` / ``_scale`` of the centres, as in
:func:`surrogates.batch_predict.rbf_mean`). Its gradient is
``dy/du_l = eps^2 sum_i c_i psi(eps r_i) (u_l - y_il) + sum_j a_j d(prod)/ds_l / scale_l`` with
``psi(r) = phi'(r) / r`` (the radial derivative over the radius, finite at r = 0 for every kernel but
the linear one, whose cone has no derivative at a centre: 0 is taken there)."""

from __future__ import annotations

import numpy as np

#: phi'(r) / r of scipy's kernels (phi as in :data:`surrogates.rbf.KERNELS`)
RADIAL_SLOPES = {
    "linear": lambda r: np.where(r > 0, -1.0 / np.where(r > 0, r, 1.0), 0.0),
    "thin_plate_spline": lambda r: np.where(r > 0, 2.0 * np.log(np.where(r > 0, r, 1.0)) + 1.0, 0.0),
    "cubic": lambda r: 3.0 * r,
    "quintic": lambda r: -5.0 * r**3,
    "multiquadric": lambda r: -1.0 / np.sqrt(r**2 + 1.0),
    "inverse_multiquadric": lambda r: -1.0 / (r**2 + 1.0) ** 1.5,
    "inverse_quadratic": lambda r: -2.0 / (r**2 + 1.0) ** 2,
    "gaussian": lambda r: -2.0 * np.exp(-(r**2)),
}


def gradient_available(model) -> bool:
    """Whether :func:`rbf_gradient` applies to the fitted ``RBFInterpolator`` ``model``."""
    return (model is not None and getattr(model, "neighbors", None) is None
            and model.d.shape[1] == 1 and model.kernel in RADIAL_SLOPES)


def rbf_gradient(model, u: np.ndarray) -> np.ndarray:
    """d y / d u (m, d) of the fitted single-output ``model`` at points ``u`` (m, d) of its inputs."""
    u = np.atleast_2d(np.asarray(u, dtype=float))
    centres = np.asarray(model.y, dtype=float)
    n = centres.shape[0]
    eps = float(model.epsilon)
    weights, poly = model._coeffs[:n, 0], model._coeffs[n:, 0]
    diff = u[:, None, :] - centres[None, :, :]                     # (m, n, d)
    r = np.sqrt(np.einsum("mnd,mnd->mn", diff, diff))
    slope = RADIAL_SLOPES[model.kernel](eps * r) * weights[None, :]  # (m, n)
    out = eps**2 * np.einsum("mn,mnd->md", slope, diff)
    powers = np.asarray(model.powers)
    if len(powers):
        out += _polynomial_gradient((u - model._shift) / model._scale, powers, poly) / model._scale
    return out


def _polynomial_gradient(s: np.ndarray, powers: np.ndarray, poly: np.ndarray) -> np.ndarray:
    """d/ds_l of ``sum_j a_j prod_k s_k^(p_jk)`` (m, d): every axis at once, ``p_jl s_l^(p_jl - 1)
    prod_(k != l) s_k^(p_jk)``, in blocks of rows (an (m, d, P, d) power table)."""
    d = s.shape[1]
    lowered = np.maximum(powers[None, :, :] - np.eye(d, dtype=powers.dtype)[:, None, :], 0)  # (d, P, d)
    factor = powers.T.astype(float)                                                         # (d, P)
    block = max(1, 2**20 // max(1, lowered.size))
    out = np.empty(s.shape)
    for i in range(0, s.shape[0], block):
        mono = np.prod(s[i:i + block, None, None, :] ** lowered[None], axis=3) * factor[None]
        out[i:i + block] = mono @ poly
    return out
