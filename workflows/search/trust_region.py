"""Trust-region management of a response-surface search with simulations (Alexandrov, Dennis, Lewis &
Torczon, "A trust-region framework for managing the use of approximation models in optimization",
Struct. Optim. 15, 1998).

The best simulated design so far is the centre; the surfaces, refitted on every simulation, are
searched in a box of half-width ``radius`` (unit cube) around it; the candidate is simulated and
accepted as the new centre when its simulated merit is better. The ratio ``rho`` of simulated to
predicted improvement resizes the box (``rho < 0.25``: halve; ``rho > 0.75`` with the candidate on
the box's edge: double, at most 0.5). Converged when a candidate's RSM error is within the threshold
and its simulated merit is better than the centre's, or worse by less than the agreement tolerance
(the surfaces are right where their optimum is and agree with the best simulation): that candidate
is the optimum. Stopped unconverged when the budget is spent or the box is below 1e-3; the optimum is
then the centre (the best simulated candidate).

The loop knows nothing of studies: the caller gives it :class:`TrustRegionHooks` (search, simulate,
refit, merit). An iteration is the mapping ``verify`` returns, with
at least ``refinement_error_pct`` (the RSM error criterion at it); the loop adds ``trust_region``
(radius, ratio, accepted)."""

from __future__ import annotations

from collections.abc import Callable, MutableSequence
from dataclasses import dataclass
from typing import Any

import numpy as np


@dataclass(frozen=True)
class TrustRegionSettings:
    """``max_error_pct``: the RSM error threshold; ``budget``: simulations after the first candidate;
    ``infill``/``radius``: random designs simulated per round within ``radius`` of the centre;
    ``trust_radius``: the first box half-width (unit cube); ``interior``: converged only when the
    candidate is inside the box (its step below 0.9 of the radius): a candidate on the box's edge
    was stopped by the box, not by the optimum (the lexicographic stage, whose optimum may lie far
    along a valley of the objective); ``infill_on_failure``: the infill designs are simulated in the
    first round and after a round whose candidate was rejected or poorly predicted (ratio below
    0.25) only, not after a well-predicted successful step: the model-improvement step of
    derivative-free trust regions, taken when an iteration fails, not when the model has just
    predicted a gain it delivered (Conn, Scheinberg & Vicente, "Introduction to Derivative-Free
    Optimization", SIAM 2009, Algorithm 10.1, steps 4-5). Along a long valley (the lexicographic
    stage's) each successful round then costs one simulation instead of ``infill + 1``."""

    max_error_pct: float = 0.5
    budget: int = 20
    infill: int = 4
    radius: float = 0.05
    trust_radius: float = 0.2
    interior: bool = False
    infill_on_failure: bool = False


@dataclass(frozen=True)
class TrustRegionHooks:
    """What the loop calls. ``merit(it)``: the simulated merit (minimised; inf: failed or infeasible);
    ``agree_tol(centre)``: how much worse than the centre a converged candidate may be;
    ``infill(x, radius, n)``: simulate ``n`` random designs near ``x``, return how many;
    ``refit()``: the surfaces refitted on every simulation; ``search(surfaces, box, seed_offset,
    centre)``: (search result, design) in ``box`` (lower, upper design vectors);
    ``predicted_merit(surfaces, x)``: the surfaces' merit at ``x``; ``verify(surfaces, x, res)``: the
    simulated iteration of ``x``; ``to_unit``/``from_unit``: design <-> unit cube (1-D);
    ``predicted_centred(surfaces, x, x_centre, centre)``: where given, the surfaces' merit at ``x``
    measured like ``merit`` at the simulated ``centre`` (used instead of ``predicted_merit`` for the
    ratio: a centre above a limit, whose merit is its simulated excess, is compared with the
    predicted excess: ``LexicographicGoal.predicted_restoration`` of
    :mod:`workflows.search.lexicographic_trust`)."""

    merit: Callable[[Any], float]
    agree_tol: Callable[[Any], float]
    infill: Callable[[np.ndarray, float, int], int]
    refit: Callable[[], Any]
    search: Callable[[Any, tuple[np.ndarray, np.ndarray], int, Any], tuple[Any, np.ndarray]]
    predicted_merit: Callable[[Any, np.ndarray], float]
    verify: Callable[[Any, np.ndarray, Any], Any]
    to_unit: Callable[[np.ndarray], np.ndarray]
    from_unit: Callable[[np.ndarray], np.ndarray]
    centre_x: Callable[[Any], np.ndarray]
    log: Callable[[str], None] = lambda message: None
    predicted_centred: Callable[[Any, np.ndarray, np.ndarray, Any], float] | None = None


@dataclass(frozen=True)
class TrustRegionResult:
    """``used``: simulations spent; ``converged``; ``optimum``: index of the optimum in the iterations;
    ``last``: the last search result (None when no search ran)."""

    used: int
    converged: bool
    optimum: int
    last: Any


def _ratio(actual_gain: float, predicted_gain: float) -> float:
    if not np.isfinite(actual_gain):
        return -np.inf
    if predicted_gain > 0:
        return actual_gain / predicted_gain
    return np.inf if actual_gain > 0 else -np.inf


def trust_region(iterations: MutableSequence[dict], hooks: TrustRegionHooks, settings: TrustRegionSettings,
                 *, centre: int | None = 0, centre_it: dict | None = None,
                 accept_first: bool = True) -> TrustRegionResult:
    """Run the loop (module docstring) from ``iterations`` (the verified candidates so far, appended
    to). ``centre``: the index of the centre in ``iterations``, or None with ``centre_it`` a design
    outside them (e.g. the training data's best); ``accept_first``: the first candidate may already
    be the converged optimum (False: search at least once)."""
    s = settings
    radius, used, res = s.trust_radius, 0, None
    c = iterations[centre] if centre is not None else centre_it

    def agrees(it, centre_it) -> bool:
        merit = hooks.merit(it)
        return bool(np.isfinite(merit) and merit <= hooks.merit(centre_it) + hooks.agree_tol(centre_it))

    last = iterations[-1]
    if accept_first and agrees(last, c) and last["refinement_error_pct"] <= s.max_error_pct:
        return TrustRegionResult(used, True, len(iterations) - 1, res)
    improve = True   # simulate the infill designs this round (``infill_on_failure``)
    while True:
        if used >= s.budget or radius < 1e-3:
            if centre is None:  # no candidate beat the outside centre: report the best candidate
                centre = min(range(len(iterations)), key=lambda i: hooks.merit(iterations[i]))
            return TrustRegionResult(used, False, centre, res)
        xc = hooks.centre_x(c)
        if improve or not s.infill_on_failure:
            used += hooks.infill(xc, min(s.radius, radius), min(s.infill, s.budget - used - 1))
        surfaces = hooks.refit()
        uc = hooks.to_unit(xc)
        box = (hooks.from_unit(np.clip(uc - radius, 0.0, 1.0)),
               hooks.from_unit(np.clip(uc + radius, 0.0, 1.0)))
        res, x = hooks.search(surfaces, box, len(iterations), c)
        if hooks.predicted_centred is not None:
            predicted_gain = (hooks.predicted_centred(surfaces, xc, xc, c)
                              - hooks.predicted_centred(surfaces, x, xc, c))
        else:
            predicted_gain = hooks.predicted_merit(surfaces, xc) - hooks.predicted_merit(surfaces, x)
        it = hooks.verify(surfaces, x, res)
        used += 1
        actual_gain = hooks.merit(c) - hooks.merit(it)
        ratio = _ratio(actual_gain, predicted_gain)
        step = float(np.max(np.abs(hooks.to_unit(x) - uc)))
        accepted = bool(actual_gain > 0)
        it["trust_region"] = {"radius": radius, "ratio": float(ratio) if np.isfinite(ratio) else None,
                              "accepted": accepted}
        hooks.log(f"trust region {len(iterations)}: radius {radius:.3g}, merit {hooks.merit(it):.6g} "
                  f"(centre {hooks.merit(c):.6g}; gain predicted {predicted_gain:.4g}, simulated "
                  f"{actual_gain:.4g}), {'accepted' if accepted else 'rejected'}, criterion "
                  f"{it['refinement_error_pct']:.3g} %")
        improve = not accepted or ratio < 0.25
        if ratio < 0.25:
            radius *= 0.5
        elif ratio > 0.75 and step >= 0.9 * radius:
            radius = min(2.0 * radius, 0.5)
        iterations.append(it)
        inside = not s.interior or step < 0.9 * it["trust_region"]["radius"]
        converged = agrees(it, c) and it["refinement_error_pct"] <= s.max_error_pct and inside
        if accepted:
            c, centre = it, len(iterations) - 1
        if converged:
            return TrustRegionResult(used, True, len(iterations) - 1, res)
