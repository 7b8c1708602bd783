"""The rotor wake on the fuselage as a fixed point (Goulos 2012 sec. 5.2.2; issue 14).

The downwash the body sees depends on the trimmed rotor (its induced inflow distribution, attitude and
wake skew), and the body's perturbation of that downwash changes the rotor inflow and so the trim:

    trim(wake term T_k) -> rotor inflow, attitude -> wake on the body -> panel solve -> T_{k+1}

(:func:`.wake_coupling.wake_inflow_ratio` is the arrow from the trim to T). Pass 0 trims with the
free-stream interference only (T_0 = 0); the iteration stops when the largest change of the wake term
over the rotor grid, ``max |T_{k+1} - T_k|`` (inflow ratio, a fraction of the tip speed), falls below
``tolerance``: the last trim then used a wake term that its own wake reproduces within the tolerance.
``max_passes`` caps the trims; a condition that does not meet the tolerance within the cap is reported
(``converged`` False), never hidden. The contraction is strong (the wake term is a fraction of the
induced inflow, which the body changes by a few per cent), so two or three passes are typical.

:func:`iterate_wake` is the iteration for any trim (a callable of the wake term);
:func:`iterate_wake_batch` the same for a batch of independent conditions, each stopped on its own
change (level 1's deck batches: one condition that cannot meet the tolerance is flagged alone); the
level-1 and level-3 trims are in :mod:`.wake_trims`.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass

import numpy as np

TOLERANCE = 2e-5   # inflow ratio: 4 mm/s at the Bo105's 218 m/s tip speed (the induced inflow ~ 0.05)
MAX_PASSES = 8


@dataclass(frozen=True)
class WakeState:
    """What one trim pass hands to the wake: the trim's outputs and the wake term they produce, and
    optionally the trim's own solution object (level 3's ``FreeFlightSolution``, for its loads)."""

    raw: dict[str, np.ndarray]
    next_term: np.ndarray
    solution: object = None


@dataclass(frozen=True)
class WakeFixedPoint:
    """The result of :func:`iterate_wake`: the outputs of the last trim, the wake term it used, the
    number of trims, the largest change of the term at each pass, whether the tolerance was met and the
    last trim's solution object (:attr:`WakeState.solution`)."""

    raw: dict[str, np.ndarray]
    wake_term: np.ndarray
    passes: int
    changes: tuple[float, ...]
    converged: bool
    solution: object = None

    @property
    def change(self) -> float:
        """The last ``max |T_{k+1} - T_k|``: below the tolerance when ``converged``."""
        return self.changes[-1]


def iterate_wake(trim_pass: Callable[[np.ndarray | None], WakeState], *, tolerance: float = TOLERANCE,
                 max_passes: int = MAX_PASSES, initial_term: np.ndarray | None = None) -> WakeFixedPoint:
    """Fixed-point iteration T_{k+1} = G(T_k) of the wake term, G being ``trim_pass`` (a trim with the
    given wake term, None for the free-stream interference only, returning its outputs and the wake
    term of its trimmed rotor). Stops at ``max |T_{k+1} - T_k| < tolerance`` or after ``max_passes``
    trims, at least 2: the first trim is never the answer (so it may be trimmed loosely). It trims
    with T_0 = 0 (the free-stream pass) or, warm-started, with ``initial_term`` (e.g. the converged
    term of a neighbouring deck node: the second trim then starts nearer the fixed point). The stopping
    criterion is the same either way, so the answer is the cold iteration's within the tolerance."""
    if not tolerance > 0.0 or max_passes < 2:
        raise ValueError("tolerance must be positive and max_passes at least 2")
    term = None if initial_term is None else np.asarray(initial_term, dtype=float)
    state = trim_pass(term)
    if term is None:
        term = np.zeros_like(state.next_term)
    changes = [float(np.max(np.abs(state.next_term - term)))]          # |T_1 - T_0|
    for passes in range(2, max_passes + 1):
        term = state.next_term
        state = trim_pass(term)
        changes.append(float(np.max(np.abs(state.next_term - term))))  # |T_{k+1} - T_k|
        if changes[-1] < tolerance:
            return WakeFixedPoint(state.raw, term, passes, tuple(changes), True, state.solution)
    return WakeFixedPoint(state.raw, term, max_passes, tuple(changes), False, state.solution)


@dataclass(frozen=True)
class WakeBatchFixedPoint:
    """The result of :func:`iterate_wake_batch` for K conditions: each condition's outputs of its last
    trim (``raw``, arrays (K,)), the wake term that trim used (``wake_term`` (K, ...)), its number of
    trims (``node_passes``), its last change and whether it met the tolerance (``node_change``,
    ``converged``, (K,)); ``passes`` is the number of batched passes and ``changes`` the largest change
    among the conditions still iterating at each pass."""

    raw: dict[str, np.ndarray]
    wake_term: np.ndarray
    node_passes: np.ndarray
    node_change: np.ndarray
    converged: np.ndarray
    changes: tuple[float, ...]

    @property
    def passes(self) -> int:
        return int(self.node_passes.max())

    @property
    def change(self) -> float:
        """The largest last change over the conditions: below the tolerance when all converged."""
        return float(self.node_change.max())


def iterate_wake_batch(trim_pass: Callable[[np.ndarray, np.ndarray | None], WakeState], n: int, *,
                       tolerance: float = TOLERANCE, max_passes: int = MAX_PASSES) -> WakeBatchFixedPoint:
    """:func:`iterate_wake` for ``n`` independent conditions trimmed in batches, with the stopping rule
    applied to each condition on its own: condition i stops at its first pass p >= 2 with ``max |T_{k+1}
    - T_k|`` over its own grid below ``tolerance`` and keeps that pass's trim; only the conditions still
    iterating are trimmed again. ``trim_pass(index, term)`` trims the conditions ``index`` (int array)
    with the wake terms ``term`` (len(index), ...), None for the free-stream pass, and returns their
    :class:`WakeState` (``raw`` arrays and ``next_term`` with len(index) rows). So one condition that
    cannot meet the tolerance is reported alone (``converged`` False) and costs the others nothing."""
    if not tolerance > 0.0 or max_passes < 2:
        raise ValueError("tolerance must be positive and max_passes at least 2")
    index = np.arange(n)
    state = trim_pass(index, None)
    raw = {key: np.array(value, copy=True) for key, value in state.raw.items()}
    next_term = np.array(state.next_term, dtype=float, copy=True)
    used = np.zeros_like(next_term)
    axes = tuple(range(1, next_term.ndim))
    node_change = np.max(np.abs(next_term), axis=axes)                   # |T_1 - T_0|
    node_passes = np.ones(n, dtype=int)
    converged = np.zeros(n, dtype=bool)
    changes = [float(node_change.max(initial=0.0))]
    active = index
    for passes in range(2, max_passes + 1):
        if not active.size:
            break
        state = trim_pass(active, next_term[active])
        used[active] = next_term[active]
        change = np.max(np.abs(np.asarray(state.next_term, float) - used[active]), axis=axes)
        for key, value in state.raw.items():
            raw[key][active] = value
        next_term[active] = state.next_term
        node_change[active], node_passes[active] = change, passes
        changes.append(float(change.max()))
        done = change < tolerance
        converged[active[done]] = True
        active = active[~done]
    return WakeBatchFixedPoint(raw, used, node_passes, node_change, converged, tuple(changes))
