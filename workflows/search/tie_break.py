"""Lexicographic optima on response surfaces: the optimum of one objective, then, among the designs
within a tolerance of it, the best one for the tie-break outputs (their sum, each scaled by its
range over the training data). An objective that is flat in some variables (EPNL over a town far
from most legs) otherwise leaves them at arbitrary values: a weakly optimal design whose fuel burn
depends on incidental choices of the search, not on the designer's question."""

from __future__ import annotations

import copy
from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np

from workflows.search.hybrid import hybrid_minimize
from workflows.search.lexicographic import lexicographic_polish
from workflows.search.problem import Problem
from workflows.search.proximal import Proximal, with_proximal
from workflows.search.sae import SAE
from workflows.search.surface_problem import OutputConstraint, surface_problem

#: percent of the objective's training range: the floor of the default tolerance (an objective whose
#: surface reproduces its data exactly still needs a slack SLSQP can work with)
SEARCH_POLISH_PCT = 0.1

#: the global polish's SAE also stops a run that has not improved in this many generations (pymoo's
#: default single-objective stagnation period, :class:`workflows.search.sae.SAE`): the feasible set
#: of ``objective <= limit`` is a thin band where the step lengths need not shrink (police epnl_opt:
#: a restart ran 609 generations of 300 to the 200 000-evaluation cap without improving)
POLISH_STALL_GENERATIONS = 30


@dataclass(frozen=True)
class TieBreak:
    """``outputs``/``senses``: the tie-break outputs; ``tol_pct``: the tolerance on the objective in
    percent of its range over the training data; ``tol``: instead, in the objective's units; both
    None: the default (:func:`tie_tolerance`)."""

    outputs: tuple[str, ...]
    senses: tuple[str, ...]
    tol_pct: float | None = None
    tol: float | None = None
    explicit: bool = True    # named in the study (else the default: the other objectives)


@dataclass(frozen=True)
class TieTolerance:
    """The tolerance of the lexicographic optimum in the objective's units and where it comes from
    (``tie_tol``, ``tie_tol_pct``, ``loo`` or ``range``); ``loo_rms``: the objective surface's
    leave-one-out RMS error (None: not validated)."""

    value: float
    source: str
    loo_rms: float | None


def tie_tolerance(tie: TieBreak, objective_range: float, loo_rms: float | None) -> TieTolerance:
    """How far above its minimum the objective may go in the lexicographic optimum. Explicit
    ``tie_tol`` / ``tie_tol_pct`` win; the default is the objective surface's leave-one-out RMS error
    (what the model that found the minimum can resolve: designs whose objectives differ by less are
    equal as far as it can tell), at least ``SEARCH_POLISH_PCT`` percent of the training range."""
    if tie.tol is not None:
        return TieTolerance(float(tie.tol), "tie_tol", loo_rms)
    if tie.tol_pct is not None:
        return TieTolerance(tie.tol_pct / 100.0 * objective_range, "tie_tol_pct", loo_rms)
    floor = SEARCH_POLISH_PCT / 100.0 * objective_range
    if loo_rms is not None and np.isfinite(loo_rms) and loo_rms > floor:
        return TieTolerance(float(loo_rms), "loo", loo_rms)
    return TieTolerance(float(floor), "range", loo_rms)


@dataclass(frozen=True)
class PolishResult:
    """The design before and after the polish, the objective tolerance used (objective units) and
    the tolerance reached (None: the polish could not move, the design is the search's)."""

    x_before: np.ndarray
    x_after: np.ndarray
    tolerance: float
    reached: float | None
    stages: tuple[tuple[float, str], ...]


def training_range(surfaces, name: str) -> float:
    """Range of output ``name`` over the surfaces' training data (1 when it is constant)."""
    return float(np.ptp(surfaces.surfaces_[name].y_)) or 1.0


def _tie_surfaces(surfaces, lower, upper, objective: str, sense: str, tie: TieBreak,
                  constraints: Sequence[OutputConstraint], proximal: Proximal | None):
    """The (objective, tie-break outputs[, proximal term]) problem on ``surfaces`` and its scales."""
    names = [objective, *tie.outputs]
    problem = surface_problem(surfaces, lower, upper, names, [sense, *tie.senses], constraints)
    scale = np.array([training_range(surfaces, n) for n in names])
    if proximal is None:
        return problem, scale
    return with_proximal(problem, proximal), np.append(scale, 1.0)


def polish_on_surfaces(surfaces, lower, upper, objective: str, sense: str, tie: TieBreak,
                       constraints: Sequence[OutputConstraint], x0: np.ndarray,
                       tol: float | None = None, proximal: Proximal | None = None) -> PolishResult:
    """The lexicographic polish of ``x0`` (the optimum of ``objective``) on ``surfaces``: the tie-break
    sum (plus ``proximal``'s least-change term, :mod:`workflows.search.proximal`, where given)
    minimised with the objective within ``tol`` (objective units; default ``SEARCH_POLISH_PCT``
    percent of its training range) of its value at ``x0``."""
    problem, scale = _tie_surfaces(surfaces, lower, upper, objective, sense, tie, constraints, proximal)
    tol = SEARCH_POLISH_PCT / 100.0 * scale[0] if tol is None else float(tol)
    res = lexicographic_polish(problem, 0, x0, tol_abs=tol, scale=scale, back=False)
    return PolishResult(np.asarray(x0, float), res.x, float(tol),
                        None if res.tolerance is None else float(res.tolerance * scale[0]), res.stages)


def tie_problem(problem: Problem, scale: np.ndarray, limit: float) -> Problem:
    """``min sum_j f_j / s_j (j >= 1)  s.t.  (f_0 - limit) / s_0 <= 0, g <= 0`` on the (objective,
    tie-break) ``problem``, with its Jacobians by the chain rule where ``problem`` has them."""
    def tie_sum(X):
        return (problem.evaluate(X)[0][:, 1:] / scale[1:]).sum(axis=1)

    def cons(X):
        f, g = problem.evaluate(X)
        return np.column_stack([(f[:, 0] - limit) / scale[0], g])

    def gradients(X):
        df, dg = problem.jacobians(X)
        d_sum = (df[:, 1:] / scale[1:][None, :, None]).sum(axis=1, keepdims=True)
        return d_sum, np.concatenate([df[:, :1] / scale[0], dg], axis=1)

    return Problem(problem.lower, problem.upper, tie_sum, cons, 1 + problem.n_constr,
                   gradients=gradients if problem.gradients is not None else None)


def _with_stall(sae: SAE) -> SAE:
    """``sae`` with the stagnation termination (``POLISH_STALL_GENERATIONS``) unless it sets one."""
    if sae.stall_generations is not None:
        return sae
    out = copy.copy(sae)
    out.stall_generations = POLISH_STALL_GENERATIONS
    return out


def global_polish_on_surfaces(surfaces, lower, upper, objective: str, sense: str, tie: TieBreak,
                              constraints: Sequence[OutputConstraint], x0: np.ndarray, tol: float,
                              sae: SAE, proximal: Proximal | None = None) -> PolishResult:
    """The lexicographic candidate searched over the whole box: ``min sum of the tie-break outputs
    (each / its training range) s.t. objective <= its value at x0 + tol`` (and the study's
    constraints) by the hybrid SAE + SLSQP search (thesis section 7.3), with ``x0`` in SAE's first
    population, and the local continuation polish of :func:`polish_on_surfaces` from ``x0``; the one
    with the lower tie-break sum among those within the limit on the surfaces wins (the local one on
    ties). The local polish alone stays in the valley of ``x0``; the lexicographic optimum may lie in
    another basin of the objective within the tolerance (police: the EPNL minimum flies the loiter at
    40-50 kt, the designs within its tolerance that burn the least fuel at 80 kt). ``proximal``: a
    least-change term added to the tie-break sum of both searches (a trust region's box:
    :mod:`workflows.search.proximal`)."""
    problem, scale = _tie_surfaces(surfaces, lower, upper, objective, sense, tie, constraints, proximal)
    x0 = np.asarray(x0, float)
    # the limit less 1e-4 of the tolerance, for both polishes: SLSQP ends on the constraint to its
    # own tolerance (with analytic gradients exactly on it), and a design a hair above the limit
    # would be refused in simulation. A negative ``tol`` (a centre above the limit: restore it) has
    # no local polish (the continuation starts within its limit): the global search only
    inner = float(tol) - 1e-4 * abs(float(tol))
    limit = float(problem.evaluate(x0[None])[0][0, 0]) + inner

    lex = tie_problem(problem, scale, limit)
    tie_sum, cons = lex.objectives, lex.constraints
    local = (polish_on_surfaces(surfaces, lower, upper, objective, sense, tie, constraints, x0, tol=inner,
                                proximal=proximal)
             if inner > 0 else PolishResult(x0, x0, float(tol), None, ()))
    found = hybrid_minimize(lex, sae=_with_stall(sae), x0=x0)

    def merit(x):   # the tie-break sum where within the limit (1e-6 of the range), else inf
        g = cons(x[None])[0]
        return float(tie_sum(x[None])[0]) if np.all(g <= 1e-6) else float("inf")

    if merit(found.x) < merit(local.x_after) or inner <= 0:   # restoring: the search's best attempt
        return PolishResult(x0, np.asarray(found.x, float), float(tol), float(tol),
                            (*local.stages, (float(tol), f"global: {found.sqp.message}")))
    return local
