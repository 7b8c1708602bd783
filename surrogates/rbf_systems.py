"""One LU factorisation for the RBF surfaces of a set fitted on the same designs (issue 16).

A :class:`surrogates.surface_set.SurfaceSet` refit trains every RBF output on the same scaled designs
with the same kernel, shape parameter, degree and smoothing: scipy's ``RBFInterpolator`` builds the
same interpolation matrix ``A`` and solves ``A [w; c] = [y; 0]`` by LAPACK's ``dgesv`` (an LU
factorisation ``dgetrf`` and the triangular solves ``dgetrs``) once per output. Inside
:func:`shared_rbf_systems` the first surface of such a group is fitted by scipy as before; for the
others ``A`` is factorised once (scipy's own ``_build_system`` and LAPACK's ``dgetrf``) and each
right-hand side solved by ``dgetrs``: ``dgesv`` is exactly these two calls, so the coefficients are the
same to the bit (tested against ``RBFInterpolator`` at the police size, one BLAS thread as every
training, :mod:`surrogates.threads`). The interpolant is assembled through scipy's own
``__setstate__`` (its pickle format), with the first surface's validated arrays."""

from __future__ import annotations

import hashlib
from contextlib import contextmanager
from dataclasses import dataclass, field

import numpy as np
from scipy.interpolate import RBFInterpolator
from scipy.interpolate._rbfinterp_pythran import _build_system
from scipy.linalg.lapack import dgetrf, dgetrs


@dataclass
class _System:
    """The first fitted interpolant of a group and, once a second surface asks, its LU factors."""

    first: RBFInterpolator
    lu: tuple[np.ndarray, np.ndarray] | None = field(default=None)


_SYSTEMS: dict[tuple, _System] | None = None


@contextmanager
def shared_rbf_systems():
    """Inside the block, RBF fits on the same designs and options share one factorisation."""
    global _SYSTEMS
    outer = _SYSTEMS is not None
    if not outer:
        _SYSTEMS = {}
    try:
        yield
    finally:
        if not outer:
            _SYSTEMS = None


def _key(y: np.ndarray, kernel: str, epsilon: float, degree: int, smoothing: float) -> tuple:
    digest = hashlib.sha1(np.ascontiguousarray(y).tobytes()).hexdigest()
    return (digest, y.shape, kernel, float(epsilon), int(degree), float(smoothing))


def _solved(system: _System, d: np.ndarray) -> np.ndarray:
    """``[w; c]`` for outputs ``d`` (p, s) with the group's factors (computed on first need)."""
    m = system.first
    if system.lu is None:
        lhs, _rhs, _shift, _scale = _build_system(m.y, np.ascontiguousarray(m.d), m.smoothing, m.kernel,
                                                  m.epsilon, m.powers)
        lu, piv, info = dgetrf(lhs, overwrite_a=True)
        if info != 0:
            raise np.linalg.LinAlgError("Singular matrix.")
        system.lu = (lu, piv)
    rhs = np.zeros((m.y.shape[0] + m.powers.shape[0], d.shape[1]), order="F")
    rhs[: d.shape[0]] = d
    coeffs, info = dgetrs(*system.lu, rhs, overwrite_b=True)
    if info != 0:
        raise ValueError(f"dgetrs: the {-info}-th argument had an illegal value")
    return coeffs


def interpolator(y: np.ndarray, d: np.ndarray, *, kernel: str, epsilon: float, degree: int,
                 smoothing: float) -> RBFInterpolator:
    """``RBFInterpolator(y, d, kernel=..., epsilon=..., degree=..., smoothing=...)``, the same to the
    bit; inside :func:`shared_rbf_systems` its system is solved with the factors of an earlier fit on
    the same ``y`` and options. ``d``: real values (p,) or (p, s)."""
    d = np.asarray(d)
    if _SYSTEMS is None or np.iscomplexobj(d):
        return RBFInterpolator(y, d, kernel=kernel, epsilon=epsilon, degree=degree, smoothing=smoothing)
    key = _key(np.asarray(y, dtype=float), kernel, epsilon, degree, smoothing)
    system = _SYSTEMS.get(key)
    if system is None:
        model = RBFInterpolator(y, d, kernel=kernel, epsilon=epsilon, degree=degree, smoothing=smoothing)
        _SYSTEMS[key] = _System(model)
        return model
    m = system.first
    values = np.asarray(d, dtype=float, order="C")
    if values.shape[0] != m.y.shape[0]:
        raise ValueError(f"Expected the first axis of `d` to have length {m.y.shape[0]}.")
    shape = values.shape[1:]
    values = values.reshape((m.y.shape[0], -1))
    coeffs = _solved(system, values)
    model = RBFInterpolator.__new__(RBFInterpolator)
    model.__setstate__(((m.y, values, shape, np.float64, None, m.smoothing, m.kernel, m.epsilon, m.powers),
                        (m._shift, m._scale, coeffs)))
    return model
