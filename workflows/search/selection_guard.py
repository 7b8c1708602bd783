"""A selection must not be dominated by a design already simulated on its front: a designer who is
offered a flight path that another simulated one beats in every objective has been misled. When the
model's simulated design is dominated by a kept, simulated front point, the selection becomes the
best simulated front point that meets the accepted trade (for ``accept increase``: the least other
objective among those within the limit; for a trade parameter: the dominating point nearest the
model's design in normalised objectives), and says so."""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from typing import Protocol

import numpy as np

from workflows.search.front_screen import dominated_by


class FrontPoint(Protocol):
    """What the guard and the correction read of a front point (the pareto step's typed
    ``FrontPoint``): its index, simulated outputs (None: not simulated) and why it is excluded."""

    index: int
    simulated: Mapping[str, float] | None
    excluded: str | None


@dataclass(frozen=True)
class GuardResult:
    """``dominated_by``: the index of a front point that dominates the model's design (None: none
    does); ``replacement``: the index of the front point returned instead (None: the model's design
    stands)."""

    dominated_by: int | None
    replacement: int | None
    reason: str | None


def guard_selection(simulated: Mapping[str, float] | None, objectives: Sequence[str],
                    front_points: Sequence[FrontPoint], objective: str | None = None,
                    limit: float | None = None) -> GuardResult:
    """:class:`GuardResult` for the selection's ``simulated`` outputs against the kept, simulated
    ``front_points`` (the pareto step's typed points); ``objective``/``limit``: an accepted increase."""
    cands = [(p.index, np.array([p.simulated[n] for n in objectives])) for p in front_points
             if p.simulated and p.excluded is None and all(n in p.simulated for n in objectives)]
    if not simulated or not cands or not all(n in simulated for n in objectives):
        return GuardResult(None, None, None)
    s = np.array([simulated[n] for n in objectives])
    F = np.array([f for _, f in cands])
    span = np.ptp(np.vstack([F, s]), axis=0)
    tol = 1e-9 * np.where(span > 0, span, 1.0)
    j = dominated_by(s, F, tol)
    if j is None:
        return GuardResult(None, None, None)
    if objective is not None and limit is not None:
        k = list(objectives).index(objective)
        other = 1 - k if len(objectives) == 2 else None
        within = [i for i, f in enumerate(F) if f[k] <= limit]
        if within and other is not None:
            best = min(within, key=lambda i: F[i][other])
            return GuardResult(cands[j][0], cands[best][0],
                               f"the model's design simulated dominated by front point {cands[j][0]}; "
                               f"front point {cands[best][0]} is the best simulated one within the "
                               f"accepted {objective} limit {limit:.6g}")
    dominating = [i for i, f in enumerate(F) if dominated_by(s, f[None], tol) is not None]
    scale = np.where(span > 0, span, 1.0)
    best = min(dominating, key=lambda i: float(np.linalg.norm((F[i] - s) / scale)))
    return GuardResult(cands[j][0], cands[best][0],
                       f"the model's design simulated dominated by front point {cands[j][0]}; front point "
                       f"{cands[best][0]} (dominating it, nearest in normalised objectives) is returned")
