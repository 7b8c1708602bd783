"""The training distances of SMT Kriging / KPLS models shared by the trainings of one data set (issue 16).

SMT's training (``KrgBased._compute_training_distances``, continuous inputs) forms the componentwise
differences of every pair of standardised training inputs, ``D, ij = cross_distances(X_norma)``
((n(n-1)/2, d): 180 300 x 14 for the police DOE), and scans them for repeated rows (a warning). Both
depend on ``X_norma`` only, which is the same for every output of a set trained on the same designs
(standardised by the designs' own mean and deviation). A set's refit with the hyper-parameters kept
(:meth:`surrogates.surface_set.SurfaceSet.refit`: 4 Kriging / KPLS surfaces on the same data in the
police study) computed them four times: 23 of each training's ~51 ms (measured, police refit at fixed
correlation parameters). Inside :func:`shared_distances` they are computed once per distinct
``X_norma`` (compared bit for bit) by SMT's own ``cross_distances`` and handed to each training: the
same arrays, so the same models to the bit. The shared arrays are read-only (an in-place write by SMT
would raise instead of changing the next model); only the last data set's arrays are kept, and none
outside the block."""

from __future__ import annotations

import warnings
from collections.abc import Iterator
from contextlib import contextmanager

import numpy as np

#: SMT's warning on a repeated training design (``KrgBased._compute_training_distances``)
REPEATED = "Warning: multiple x input features have the same value (at least same row twice)."

_SCOPE: list[dict] = []   # the open blocks' caches (innermost last)


@contextmanager
def shared_distances() -> Iterator[None]:
    """Within the block, the trainings run through :func:`distances_of` share their distances."""
    _SCOPE.append({})
    try:
        yield
    finally:
        _SCOPE.pop()


def _distances(X_norma: np.ndarray) -> tuple[np.ndarray, np.ndarray, bool]:
    """``cross_distances(X_norma)`` and whether a row repeats (SMT's test), once per distinct
    ``X_norma`` in the innermost block."""
    from smt.surrogate_models.krg_based.distances import cross_distances

    cache = _SCOPE[-1]
    key = (X_norma.shape, X_norma.dtype.str, X_norma.tobytes())
    if cache.get("key") != key:
        D, ij = cross_distances(X_norma)
        repeated = bool(np.min(np.sum(np.abs(D), axis=1)) == 0.0)
        D.flags.writeable = False
        ij.flags.writeable = False
        cache.clear()
        cache.update(key=key, value=(D, ij, repeated))
    return cache["value"]


@contextmanager
def distances_of(model) -> Iterator[None]:
    """Around ``model.train()``: inside a :func:`shared_distances` block, a continuous SMT Kriging
    model takes its training distances from the block's cache (its own method restored afterwards,
    so the model pickles like any other); otherwise, and for other models, nothing changes."""
    if not _SCOPE:
        yield
        return

    def compute(X, y, is_acting):
        if not (model.is_continuous and model._should_compute_distances_in_train):
            return type(model)._compute_training_distances(model, X, y, is_acting)
        D, model.ij, repeated = _distances(model.X_norma)
        if repeated:
            warnings.warn(REPEATED, stacklevel=2)
        return D

    model._compute_training_distances = compute
    try:
        yield
    finally:
        del model._compute_training_distances
