"""Leave-one-out predictions of a trained Kriging model in closed form, for fixed hyper-parameters.

Dubrule, "Cross validation of kriging in a unique neighborhood", Math. Geol. 15 (1983): for a
universal-Kriging predictor of fixed covariance, the prediction at a training point ``i`` from the
other ``n - 1`` points follows from the inverse of the augmented system
``A = [[R, F], [F^T, 0]]`` (correlation matrix ``R`` with its nugget, regression matrix ``F``) alone:
the residual is ``e_i = (A^-1 [y; 0])_i / (A^-1)_ii``. With SMT's factors of the trained model
(``R = C C^T``, ``C^-1 F = Q G``; Sacks et al. 1989 generalised least squares) the top-left block of
``A^-1`` is ``M = C^-T (I - Q Q^T) C^-1``, so that ``M y = gamma`` (SMT's ``optimal_par['gamma']``,
already computed by the fit) and ``M_ii = |C^-1 e_i|^2 - |Q^T C^-1 e_i|^2``: one triangular inverse,
O(n^3 / 3), instead of ``n`` refits of O(n^3) each.

The covariance is held fixed in the model's own (standardised) input coordinates, as is the KPLS
projection: this is the leave-one-out of the fitted correlation function. Refitting SMT on ``n - 1``
points would also re-standardise the inputs (and redo the PLS directions), a slightly different
correlation function; ``tests/search/test_search_kriging_loo.py`` checks the closed form against
brute-force refits whose correlation parameters are rescaled so that the function is the same.
"""

from __future__ import annotations

import numpy as np
from scipy.linalg import solve_triangular


def loo_closed_form(model) -> np.ndarray:
    """Leave-one-out predictions (n,) at the training points of a trained single-output SMT ``KRG`` /
    ``KPLS`` model (standard GLS path: no re-interpolation, no noise estimation), in output units."""
    par = model.optimal_par
    C, Q, gamma = par["C"], par["Q"], np.ravel(par["gamma"])
    n = C.shape[0]
    c_inv = solve_triangular(C, np.eye(n), lower=True)
    projected = Q.T @ c_inv
    diag = np.einsum("ij,ij->j", c_inv, c_inv) - np.einsum("ij,ij->j", projected, projected)
    residual = gamma / diag  # in SMT's standardised output units
    y_std = float(np.ravel(model.y_std)[0])
    y = np.ravel(model.training_points[None][0][1])
    return y - y_std * residual
