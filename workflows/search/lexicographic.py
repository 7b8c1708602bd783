"""Lexicographic polish of an individual minimum (an NBI anchor): among the designs whose objective
``i`` is within a tolerance of its minimum, the one that minimises the other objectives, so that the
anchor is Pareto optimal and not only weakly (Miettinen, "Nonlinear Multiobjective Optimization",
Kluwer 1999, section 2.5 / the lexicographic ordering; Das & Dennis 1998 require Pareto-optimal
anchors).

The problem ``min sum_j (f_j - f_j(x0)) / s_j (j != i)  s.t.  f_i <= f_i(x0) + delta s_i`` is degenerate at
``delta = 0``: at the minimum of ``f_i`` its gradient vanishes, the linearised constraint carries no
information and SLSQP can report it inconsistent or wander. It is therefore solved by continuation in
``delta`` (1e-3, 1e-5, ... down to ``tol``, each stage from the last), where the constraint is active
with a non-zero gradient; the result is the last stage that converged to a feasible design no worse
than the start, and ``tolerance`` says which ``delta`` that was. A last local minimisation of ``f_i``
from the polished design takes it back onto the minimum set of ``f_i`` (to SLSQP's tolerance, not
``delta``): a strict minimiser returns to itself, a design on a flat valley of minima stays at the
valley point nearest the polished one (stage ``delta`` 0). ``s_j``: the objective's spread over
a fixed random sample of the design space."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from workflows.search.problem import Problem
from workflows.search.sqp import slsqp


@dataclass(frozen=True)
class LexicographicResult:
    """``x``: the polished design; ``f_before`` / ``f_after``: every objective at the start and at
    ``x``; ``tolerance``: the ``delta`` reached (None: no stage succeeded, ``x`` is the start);
    ``scale``: the spreads ``s``; ``stages``: (delta, SLSQP message) of every stage run."""

    x: np.ndarray
    f_before: np.ndarray
    f_after: np.ndarray
    tolerance: float | None
    scale: np.ndarray
    stages: tuple[tuple[float, str], ...]


def objective_spread(problem: Problem, n: int = 64, seed: int = 0) -> np.ndarray:
    """Spread (max - min) of every objective over ``n`` random designs (a fixed seed)."""
    probe = problem.from_unit(np.random.default_rng(seed).random((n, problem.n_var)))
    return np.ptp(problem.evaluate(probe)[0], axis=0)


def deltas(tol: float, start: float = 1e-3, factor: float = 100.0) -> list[float]:
    """The continuation ``start, start / factor, ...`` down to ``tol`` (``tol`` always last; only
    ``tol`` when it is at least ``start``)."""
    out, d = [], start
    while d > tol * (1 + 1e-12) and len(out) < 20:
        out.append(d)
        d /= factor
    return [*out, tol]


def lexicographic_problem(problem: Problem, i: int, f0: np.ndarray, scale: np.ndarray,
                          limit: float) -> Problem:
    """``min 1 + sum_j (f_j - f0_j) / s_j (j != i)  s.t.  (f_i - limit) / s_i <= 0, g <= 0`` (1 at the
    start, so that SLSQP's relative tolerance is one of the spread), with its Jacobians by the chain
    rule where ``problem`` has them."""
    others = [j for j in range(np.size(f0)) if j != i]

    def obj(X):
        f, _ = problem.evaluate(X)
        return 1.0 + ((f[:, others] - f0[others]) / scale[others]).sum(axis=1)

    def cons(X):
        f, g = problem.evaluate(X)
        return np.column_stack([(f[:, i] - limit) / scale[i], g])

    def gradients(X):
        df, dg = problem.jacobians(X)
        d_obj = (df[:, others] / scale[others][None, :, None]).sum(axis=1, keepdims=True)
        return d_obj, np.concatenate([df[:, i : i + 1] / scale[i], dg], axis=1)

    return Problem(problem.lower, problem.upper, obj, cons, n_constr=1 + problem.n_constr,
                   gradients=gradients if problem.gradients is not None else None)


def return_problem(problem: Problem, i: int, fx: float, scale: np.ndarray) -> Problem:
    """``min 1 + (f_i - fx) / s_i  s.t.  g <= 0``: the return onto the minimum set of ``f_i``."""
    def gradients(X):
        df, dg = problem.jacobians(X)
        return df[:, i : i + 1] / scale[i], dg

    return Problem(problem.lower, problem.upper,
                   lambda X: 1.0 + (problem.evaluate(X)[0][:, i] - fx) / scale[i],
                   problem.constraints, problem.n_constr,
                   gradients=gradients if problem.gradients is not None else None)


def lexicographic_polish(problem: Problem, i: int, x0: np.ndarray, *, tol: float = 1e-9,
                         tol_abs: float | None = None, scale: np.ndarray | None = None,
                         back: bool = True, time_limit_s: float | None = None) -> LexicographicResult:
    """Polish the minimiser ``x0`` of objective ``i`` of ``problem`` (module docstring). ``tol``: the
    last ``delta`` (in units of the spread ``s_i``); ``tol_abs``: instead, the tolerance in the
    objective's own units; ``scale``: the spreads ``s`` (default: over a random sample); ``back``:
    end with the return onto the minimum set of ``f_i`` (for NBI anchors; off where the tolerance is
    the designer's accepted slack)."""
    x0 = np.asarray(x0, dtype=float)
    f0 = problem.evaluate(x0[None])[0][0]
    spread = objective_spread(problem) if scale is None else np.asarray(scale, dtype=float)
    scale = np.where(spread > 0, spread, np.maximum(np.abs(f0), 1e-12))
    if tol_abs is not None:
        tol = float(tol_abs) / float(scale[i])
    x, reached, stages = x0, None, []
    start = float(lexicographic_problem(problem, i, f0, scale, f0[i]).objectives(x0[None])[0])
    for delta in deltas(tol):
        lex = lexicographic_problem(problem, i, f0, scale, f0[i] + delta * scale[i])
        res = slsqp(lex, x, tol=1e-10, max_restarts=1, feasibility_tol=0.1 * delta,
                    time_limit_s=time_limit_s)
        stages.append((delta, res.message))
        if not (res.feasible and res.f <= start + 1e-12):
            break
        x, reached = res.x, delta
    if back and reached is not None:  # back onto the minimum set of f_i, from the polished design
        fx = problem.evaluate(x[None])[0][0, i]
        res = slsqp(return_problem(problem, i, fx, scale), x, tol=1e-12, max_restarts=2,
                    feasibility_tol=1e-9, time_limit_s=time_limit_s)
        stages.append((0.0, res.message))
        if res.feasible and res.f <= 1.0:
            x = res.x
    f1 = problem.evaluate(x[None])[0][0]
    return LexicographicResult(x, f0, f1, reached, scale, tuple(stages))
