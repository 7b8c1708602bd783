"""Fast evaluation of fitted response surfaces on large samples (10^5 points and more), for Sobol'.

SMT's Kriging prediction forms the (n_eval x n_train x d) array of componentwise differences and
scipy's RBF interpolator evaluates its kernel point by point; on 131 072 points x 600 training designs
x 14 variables that takes minutes. Both means are sums of kernels of the distance to the training
designs, which one matrix product gives for a whole chunk:

- Kriging with the squared-exponential correlation (SMT ``KRG`` and ``KPLS``): the surface's own
  ``predict`` is already such a batch product (:mod:`surrogates.kriging_predictor`, tested against
  SMT's ``predict_values``), used as it is;
- RBF (scipy ``RBFInterpolator``, no neighbours): y = sum_i c_i phi(eps |x - x_i|) + p(x) a.

|a - b|^2 = |a|^2 + |b|^2 - 2 a.b gives the squared distances by BLAS. The fast RBF mean is checked
against the surface's own ``predict`` on a sample of points when it is built: agreement to 1e-8 of the
output's spread, or, for an ill-conditioned surface, to twice the spread of the surface's own
``predict`` between point-by-point and batch evaluation of the same points (its round-off), never
beyond 1e-3 of the spread (:func:`agrees`). A surface of another kind, or one that does not agree, is
evaluated by its own ``predict`` in chunks (:attr:`BatchPredictor.slow` names those;
:attr:`BatchPredictor.round_off`
the surfaces accepted at their round-off, with the two figures).
"""

from __future__ import annotations

from collections.abc import Callable, Mapping
from dataclasses import dataclass, field

import numpy as np

from surrogates.kriging import KrigingSurface
from surrogates.rbf import KERNELS, RBFSurface
from surrogates.scaling import to_unit

CHUNK = 8192
_CHECK_POINTS = 64
_TOLERANCE = 1e-8
_ROUND_OFF_CAP = 1e-3


def _sq_distances(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """(n, m) squared Euclidean distances between the rows of ``a`` and ``b`` (BLAS, clipped >= 0)."""
    d2 = a @ b.T
    d2 *= -2.0
    d2 += np.einsum("ij,ij->i", a, a)[:, None]
    d2 += np.einsum("ij,ij->i", b, b)[None, :]
    return np.maximum(d2, 0.0, out=d2)


def _cubic(r: np.ndarray) -> np.ndarray:
    out = r * r
    out *= r
    return out


#: kernels written with products instead of ``**`` (numpy's float power is several times slower)
_FAST_KERNELS = {"cubic": _cubic, "linear": np.negative}


def rbf_mean(surface: RBFSurface) -> Callable[[np.ndarray], np.ndarray] | None:
    """The fast RBF interpolant of a single-output surface without neighbour restriction, else ``None``."""
    model = getattr(surface, "model_", None)
    if model is None or getattr(model, "neighbors", None) is not None or model.d.shape[1] != 1:
        return None
    kernel = _FAST_KERNELS.get(model.kernel, KERNELS.get(model.kernel))
    if kernel is None:
        return None
    eps, centres = float(model.epsilon), np.asarray(model.y)
    n = centres.shape[0]
    weights, poly = model._coeffs[:n, 0], model._coeffs[n:, 0]
    powers = np.asarray(model.powers)

    def predict(X: np.ndarray) -> np.ndarray:
        u = to_unit(X, surface.lower_, surface.upper_)
        r = _sq_distances(u, centres)
        np.sqrt(r, out=r)
        if eps != 1.0:
            r *= eps
        k = kernel(r)
        scaled = (u - model._shift) / model._scale
        if not len(powers):
            return k @ weights
        return k @ weights + np.prod(scaled[:, None, :] ** powers[None, :, :], axis=2) @ poly

    return predict


def agrees(deviation: float, own_spread: float, scale: float) -> bool:
    """Whether a fast mean whose largest deviation from the surface's ``predict`` is ``deviation``
    reproduces it: within 1e-8 of the output's ``scale``, or within twice the surface's own round-off
    ``own_spread`` (point-by-point against batch ``predict``), and never beyond 1e-3 of ``scale``."""
    if deviation <= _TOLERANCE * scale:
        return True
    return deviation <= 2.0 * own_spread and deviation <= _ROUND_OFF_CAP * scale


def _own_spread(surface, probe: np.ndarray, batch: np.ndarray) -> float:
    """Largest difference of the surface's ``predict`` point by point against in one batch."""
    single = np.array([float(np.ravel(surface.predict(probe[i : i + 1]))[0]) for i in range(len(probe))])
    return float(np.max(np.abs(single - batch)))


def _fast(surface) -> Callable[[np.ndarray], np.ndarray] | None:
    if isinstance(surface, RBFSurface):
        return rbf_mean(surface)
    return None


@dataclass
class BatchPredictor:
    """``predict(X) -> {output: (n,)}`` of a fitted :class:`surrogates.surface_set.SurfaceSet`, chunked,
    through the fast means where they reproduce the surface (see the module docstring)."""

    surfaces: object
    lower: np.ndarray
    upper: np.ndarray
    chunk: int = CHUNK
    seed: int = 0
    jobs: int = 1  # threads over outputs (numpy releases the GIL in the kernel work)
    slow: tuple[str, ...] = field(init=False, default=())
    round_off: dict[str, tuple[float, float]] = field(init=False, default_factory=dict)

    def __post_init__(self) -> None:
        rng = np.random.default_rng(self.seed)
        probe = self.lower + rng.random((_CHECK_POINTS, len(self.lower))) * (self.upper - self.lower)
        self._predict: dict[str, Callable[[np.ndarray], np.ndarray]] = {}
        slow = []
        for name, surface in self.surfaces.surfaces_.items():
            if isinstance(surface, KrigingSurface) and surface.batch_predicted:
                self._predict[name] = lambda X, s=surface: np.asarray(s.predict(X), dtype=float).ravel()
                continue
            fast = _fast(surface)
            if fast is not None:
                exact = np.asarray(surface.predict(probe), dtype=float).ravel()
                scale = max(float(np.ptp(exact)), float(np.abs(exact).max()), 1e-300)
                deviation = float(np.max(np.abs(fast(probe) - exact)))
                own = 0.0 if deviation <= _TOLERANCE * scale else _own_spread(surface, probe, exact)
                if agrees(deviation, own, scale):
                    self._predict[name] = fast
                    if own:
                        self.round_off[name] = (deviation, own)
                    continue
            slow.append(name)
            self._predict[name] = lambda X, s=surface: np.asarray(s.predict(X), dtype=float).ravel()
        self.slow = tuple(slow)

    def __call__(self, X: np.ndarray, names: tuple[str, ...] | None = None) -> Mapping[str, np.ndarray]:
        X = np.atleast_2d(np.asarray(X, dtype=float))
        names = tuple(self._predict) if names is None else names
        from concurrent.futures import ThreadPoolExecutor

        def one(name: str) -> np.ndarray:
            parts = [self._predict[name](X[i : i + self.chunk]) for i in range(0, len(X), self.chunk)]
            return np.concatenate(parts) if parts else np.empty(0)

        with ThreadPoolExecutor(max_workers=max(1, self.jobs)) as pool:
            return dict(zip(names, pool.map(one, names), strict=True))
