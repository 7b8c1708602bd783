"""Self-Adaptive Evolution (SAE): a multi-recombinant (mu/rho, lambda) evolution strategy with self-
adaptive step lengths (thesis section 7.3, Eqs. 7.1 and 7.2).

Each generation creates ``lambda`` members. Member ``m`` recombines ``rho = mu`` parents drawn
uniformly with replacement from the ``mu`` best of the previous generation: its design is their
mean (intermediate recombination) and its step length is the mean of their step lengths,
``delta_m = (1/rho) sum_j delta_{p, z_j(1, mu)}`` (Eq. 7.2), mutated log-normally,
``delta_m <- delta_m exp(tau N(0, 1))`` with ``tau = 1/sqrt(2 n)`` (Beyer & Schwefel, "Evolution
strategies: a comprehensive introduction", Natural Computing 1, 2002). The design is mutated along a
random direction ``s ~ N(0, I)``: ``chi_m,i = chi_p,i + delta_m s_i`` (Eq. 7.1). Comma selection
keeps the ``mu`` best members (constrained: feasible first, then by violation; Deb, CMAME 186, 2000).
The search runs in the unit cube of the bounds (designs reflected at the walls) and has converged when
the generation step length (mean step length of the selected parents) is below ``tol`` (1e-2, the
thesis' setting).

Beyond the thesis: ``restarts`` re-runs the strategy after convergence from a fresh random population
with a doubled ``lambda`` (the IPOP restart rule of Auger & Hansen, CEC 2005), keeping the best design
found; it helps on strongly multimodal functions such as Rastrigin, where one run stalls.

``stall_generations`` (None: off, the thesis' rule alone) adds pymoo's default single-objective
stagnation termination (``DefaultSingleObjectiveTermination``: ``ftol`` 1e-6, ``cvtol`` 1e-8,
``period`` 30; Blank & Deb, "pymoo: Multi-objective optimization in Python", IEEE Access 8, 2020):
a run also ends when, in each of its last ``stall_generations`` generations, its best feasible
objective improved by at most ``ftol`` (absolute), or, while no member has been feasible, its least
constraint violation by at most ``cvtol``. A run whose step lengths do not shrink (a thin feasible
set the comma selection keeps losing) then ends when it stops improving instead of at ``max_evals``.
"""

from __future__ import annotations

from collections import deque
from collections.abc import Callable
from dataclasses import dataclass, field

import numpy as np

from workflows.search.problem import Problem, violation


@dataclass(frozen=True)
class SAEGeneration:
    """One generation of the history (thesis Fig. 7.5)."""

    run: int
    generation: int
    n_evals: int
    best_f: float
    generation_best_f: float
    step_length: float


@dataclass
class SAEResult:
    x: np.ndarray
    f: float
    g: np.ndarray
    feasible: bool
    n_evals: int
    n_generations: int
    converged: bool
    history: list[SAEGeneration] = field(default_factory=list)
    run_best: list[np.ndarray] = field(default_factory=list)   # best design of each (re)start


def _reflect(u: np.ndarray) -> np.ndarray:
    """Fold values into [0, 1] by reflection at the walls."""
    u = np.mod(u, 2.0)
    return np.where(u > 1.0, 2.0 - u, u)


def _centres(parents: np.ndarray, picks: np.ndarray) -> np.ndarray:
    """The mean of the parents each offspring picked, ``parents[picks].mean(axis=1)`` ((lambda, n) from
    parents (mu, n) and picks (lambda, mu)) to the bit (both sum the picks in order, then divide),
    gathered as (mu, lambda, n) and summed over its first axis: half the time of numpy's mean over
    the middle axis."""
    return parents[picks.T].sum(axis=0) / picks.shape[1]


def _improvement(prev: tuple[float, float], cur: tuple[float, float], ftol: float,
                 cvtol: float) -> bool:
    """Whether a run's best (violation, objective) moved from ``prev`` to ``cur`` by more than the
    stagnation tolerances (pymoo: ``ftol`` on the best feasible objective, ``cvtol`` on the least
    violation while nothing is feasible; becoming feasible is an improvement)."""
    if cur[0] <= 0.0:
        return prev[0] > 0.0 or prev[1] - cur[1] > ftol
    return prev[0] - cur[0] > cvtol


def _rank_key(f: np.ndarray, cv: np.ndarray) -> np.ndarray:
    """Order: feasible by objective, then infeasible by violation."""
    return np.lexsort((f, cv))


class SAE:
    """Self-adaptive (mu/mu, lambda) evolution strategy. ``pop_size`` is lambda (thesis: 75, 5-6 x the
    number of variables); ``mu`` defaults to lambda // 4; ``sigma0`` is the initial step length in
    unit-cube units."""

    def __init__(
        self,
        *,
        pop_size: int = 75,
        mu: int | None = None,
        sigma0: float = 0.3,
        tol: float = 1e-2,
        max_generations: int = 1000,
        max_evals: int = 200_000,
        restarts: int = 2,
        seed: int | None = None,
        stall_generations: int | None = None,
        ftol: float = 1e-6,
        cvtol: float = 1e-8,
    ) -> None:
        self.pop_size = pop_size
        self.mu = mu
        self.sigma0 = sigma0
        self.tol = tol
        self.max_generations = max_generations
        self.max_evals = max_evals
        self.restarts = restarts
        self.seed = seed
        self.stall_generations = stall_generations
        self.ftol = ftol
        self.cvtol = cvtol

    def _stalled(self, moves: deque[bool]) -> bool:
        """pymoo's stagnation test: ``stall_generations`` generations, none an improvement."""
        return (self.stall_generations is not None and len(moves) == self.stall_generations
                and not any(moves))

    def minimize(self, problem: Problem, x0: np.ndarray | None = None,
                 progress: Callable[[int], object] | None = None) -> SAEResult:
        """Minimise the (single) objective of ``problem``. ``x0`` (design units), if given, joins the
        first population; ``progress(1)`` is called after every generation (a progress bar)."""
        rng = np.random.default_rng(self.seed)
        n = problem.n_var
        tau = 1.0 / np.sqrt(2.0 * n)
        best_u, best_f, best_cv, best_g = None, np.inf, np.inf, None
        history: list[SAEGeneration] = []
        n_evals = 0
        n_gen_total = 0
        run_best: list[np.ndarray] = []
        converged = False
        lam = int(self.pop_size)
        for run in range(self.restarts + 1):
            mu = int(self.mu) if self.mu is not None and run == 0 else max(2, lam // 4)
            # initial parents: the best mu of a random population of lambda
            u = rng.random((lam, n))
            if run == 0 and x0 is not None:
                u[0] = np.clip(problem.to_unit(np.asarray(x0, dtype=float)), 0, 1)
            f, g = problem.evaluate(problem.from_unit(u))
            f = f[:, 0]
            cv = violation(g)
            n_evals += lam
            order = _rank_key(f, cv)[:mu]
            parents, p_delta = u[order], np.full(mu, self.sigma0)
            p_f, p_cv, p_g = f[order], cv[order], g[order]
            if (p_cv[0], p_f[0]) < (best_cv, best_f):
                best_u, best_f, best_cv, best_g = parents[0].copy(), float(p_f[0]), float(p_cv[0]), p_g[0]
            run_u, run_key = parents[0].copy(), (p_cv[0], p_f[0])
            run_converged = False
            moves: deque[bool] = deque(maxlen=self.stall_generations or 1)
            for gen in range(self.max_generations):
                picks = rng.integers(0, mu, size=(lam, mu))                        # z_j(1, mu), Eq. 7.2
                centre = _centres(parents, picks)
                delta = p_delta[picks].mean(axis=1) * np.exp(tau * rng.standard_normal(lam))
                s = rng.standard_normal((lam, n))
                u = _reflect(centre + delta[:, None] * s)                           # Eq. 7.1
                f, g = problem.evaluate(problem.from_unit(u))
                f = f[:, 0]
                cv = violation(g)
                n_evals += lam
                order = _rank_key(f, cv)[:mu]
                parents, p_delta = u[order], np.minimum(delta[order], 1.0)
                p_f, p_cv, p_g = f[order], cv[order], g[order]
                if (p_cv[0], p_f[0]) < (best_cv, best_f):
                    best_u, best_f, best_cv, best_g = parents[0].copy(), float(p_f[0]), float(p_cv[0]), p_g[0]
                before = run_key
                if (p_cv[0], p_f[0]) < run_key:
                    run_u, run_key = parents[0].copy(), (p_cv[0], p_f[0])
                moves.append(_improvement(before, run_key, self.ftol, self.cvtol))
                step = float(p_delta.mean())
                history.append(SAEGeneration(run, gen, n_evals, best_f, float(p_f[0]), step))
                n_gen_total += 1
                if progress is not None:
                    progress(1)
                if step < self.tol:
                    run_converged = True
                    break
                if n_evals >= self.max_evals or self._stalled(moves):
                    break
            converged = converged or run_converged
            run_best.append(problem.from_unit(run_u))
            if n_evals >= self.max_evals:
                break
            lam *= 2
        if best_u is None:  # never improved on the initial sample (cannot happen with >= 1 generation)
            best_u, best_f, best_cv, best_g = parents[0], float(p_f[0]), float(p_cv[0]), p_g[0]
        return SAEResult(
            x=problem.from_unit(best_u), f=best_f, g=np.asarray(best_g, dtype=float),
            feasible=bool(best_cv <= 0.0), n_evals=n_evals, n_generations=n_gen_total,
            converged=converged, history=history, run_best=run_best,
        )
