"""The hybrid single-objective search of the thesis (section 7.3): SAE for the global basin, then
SLSQP (NLPQL) from SAE's best design for the exact optimum. The SLSQP result replaces SAE's only when
it is feasible and no worse."""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass
from typing import Any

import numpy as np

from workflows.search.problem import Problem
from workflows.search.sae import SAE, SAEResult
from workflows.search.sqp import SQPResult, slsqp


@dataclass
class HybridResult:
    x: np.ndarray
    f: float
    g: np.ndarray
    feasible: bool
    sae: SAEResult
    sqp: SQPResult
    polish: Any = None      # a tie-break polish (workflows.search.tie_break.PolishResult) when one ran

    def history(self) -> dict[str, Any]:
        """Convergence history of both stages (thesis Fig. 7.5), JSON-ready."""
        return {
            "sae": [vars(h) for h in self.sae.history],
            "sqp": [vars(h) for h in self.sqp.history],
            "sae_evals": self.sae.n_evals,
            "sqp_evals": self.sqp.n_evals,
            "sae_converged": self.sae.converged,
            "sqp_success": self.sqp.success,
            "sqp_message": self.sqp.message,
            "sqp_gradients": self.sqp.gradients,
        }


def hybrid_minimize(problem: Problem, *, sae: SAE | None = None, sqp_tol: float = 1e-4,
                    x0: np.ndarray | None = None,
                    progress: Callable[[int], object] | None = None) -> HybridResult:
    """SAE then SLSQP on the single objective of ``problem``. With SAE restarts, the best design of
    every restart is polished and the best polished design is kept. ``progress(1)``: after every SAE
    generation and every SLSQP polish (a progress bar; the search is the same without it)."""
    sae = sae or SAE()
    first = sae.minimize(problem, x0=x0, progress=progress)
    starts = first.run_best or [first.x]
    polished = []
    for x in starts:
        polished.append(slsqp(problem, x, tol=sqp_tol))
        if progress is not None:
            progress(1)
    feasible = [p for p in polished if p.feasible]
    second = min(feasible or polished, key=lambda p: p.f)
    take_second = second.feasible and (not first.feasible or second.f <= first.f)
    best = second if take_second else first
    return HybridResult(x=np.asarray(best.x), f=float(best.f), g=np.asarray(best.g),
                        feasible=bool(best.feasible), sae=first, sqp=second)
