"""A Pareto front by NSGA-II (Deb, Pratap, Agarwal & Meyarivan, IEEE Trans. Evol. Comput. 6, 2002;
pymoo's implementation) on a :class:`workflows.search.problem.Problem` (the response surfaces), the
``pareto`` step's ``method: nsga2`` beside NBI. The final non-dominated set is thinned to ``n_points``
by farthest-point sampling in normalised objectives (the two ends first), and returned as an
:class:`workflows.search.nbi.NBIResult` (anchors: the individual minima of that set)."""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass

import numpy as np
from pymoo.algorithms.moo.nsga2 import NSGA2
from pymoo.core.callback import Callback
from pymoo.core.problem import Problem as PymooProblem
from pymoo.optimize import minimize

from workflows.search.nbi import NBIPoint, NBIResult, mark_dominated_and_duplicates
from workflows.search.problem import Problem


@dataclass(frozen=True)
class NSGA2Settings:
    population: int = 100
    generations: int = 200
    seed: int = 1


class _Wrapped(PymooProblem):
    def __init__(self, problem: Problem, n_obj: int) -> None:
        super().__init__(n_var=problem.n_var, n_obj=n_obj, n_ieq_constr=problem.n_constr,
                         xl=problem.lower, xu=problem.upper)
        self.inner = problem

    def _evaluate(self, X, out, *args, **kwargs):
        f, g = self.inner.evaluate(X)
        out["F"] = f
        if self.inner.n_constr:
            out["G"] = g


def thin(F: np.ndarray, n: int) -> list[int]:
    """``n`` indices of ``F`` by farthest-point sampling in normalised objectives, starting from the
    individual minima (deterministic)."""
    F = np.asarray(F, dtype=float)
    span = np.where(np.ptp(F, axis=0) > 0, np.ptp(F, axis=0), 1.0)
    Fn = (F - F.min(axis=0)) / span
    chosen = list(dict.fromkeys(int(i) for i in np.argmin(F, axis=0)))
    while len(chosen) < min(n, len(F)):
        d = np.min(np.linalg.norm(Fn[:, None, :] - Fn[None, chosen, :], axis=2), axis=1)
        chosen.append(int(np.argmax(d)))
    return chosen


class _Generations(Callback):
    """pymoo's per-generation callback: ``done(1)`` after every generation (a progress bar)."""

    def __init__(self, done: Callable[[int], object]) -> None:
        super().__init__()
        self.done = done

    def notify(self, algorithm) -> None:
        self.done(1)


def nsga2_front(problem: Problem, n_points: int, settings: NSGA2Settings = NSGA2Settings(),
                progress: Callable[[int], object] | None = None) -> NBIResult:
    """The NSGA-II front of ``problem`` thinned to ``n_points`` (module docstring); ``progress(1)``
    after every generation (``settings.generations`` in all)."""
    k = problem.evaluate(problem.from_unit(np.full((1, problem.n_var), 0.5)))[0].shape[1]
    callback = _Generations(progress) if progress is not None else None
    res = minimize(_Wrapped(problem, k), NSGA2(pop_size=settings.population),
                   ("n_gen", settings.generations), seed=settings.seed, verbose=False, callback=callback)
    X = np.atleast_2d(res.X) if res.X is not None else np.empty((0, problem.n_var))
    if not len(X):
        raise ValueError("NSGA-II found no feasible design")
    F, _ = problem.evaluate(X)
    idx = thin(F, n_points)
    X, F = X[idx], F[idx]
    anchors = [int(i) for i in np.argmin(F, axis=0)]
    utopia, nadir = F.min(axis=0), F[anchors].max(axis=0)
    result = NBIResult(anchors_x=X[anchors], anchors_f=F[anchors], utopia=utopia, nadir=nadir)
    for j in np.argsort(F[:, 0]):
        status = "anchor" if int(j) in anchors else "ok"
        result.points.append(NBIPoint((), X[j], F[j], 0.0, status, "NSGA-II"))
    span = np.where(nadir - utopia > 0, nadir - utopia, 1.0)
    mark_dominated_and_duplicates(result, span)
    return result
