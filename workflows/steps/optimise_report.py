"""The ``optimise`` step's summary parts: the search's figures and history, the objective's
refinement and the lexicographic optimum (:mod:`workflows.steps.optimise`)."""

from __future__ import annotations

from collections.abc import Mapping
from typing import Any

import numpy as np

from workflows.steps.optimise_options import OptimiseOptions


def best_simulated(iterations, objective: str, sense: str) -> dict[str, Any] | None:
    """The verified iteration with the best simulated objective (index, design, simulated outputs):
    refinement may pass a better simulated design on its way to an accurate surface."""
    done = [(i, it) for i, it in enumerate(iterations) if it.get("simulated")]
    if not done:
        return None
    sign = -1.0 if sense == "maximise" else 1.0
    i, it = min(done, key=lambda item: sign * item[1]["simulated"][objective])
    return {"iteration": i, "design": it["design"], "simulated": it["simulated"]}


def finite(value: float | None) -> float | None:
    return value if value is not None and np.isfinite(value) else None


def polish_entry(o: OptimiseOptions, saved: Mapping[str, Any]) -> dict[str, Any] | None:
    """The lexicographic optimum's report: tie-break outputs, tolerance (value, source, the
    objective surface's LOO RMS error), the simulated limit, the design before (the objective's
    optimum) and after (both simulated), and the polish's own trust region."""
    p = saved.get("polish")
    if o.tie_break is None or p is None:
        return None
    its = p["iterations"]
    before, after = its[0], its[p["optimum"]]
    b, a = before["simulated"], after["simulated"]
    return {
        "tie_break": list(o.tie_break.outputs),
        "tolerance": p["tolerance"]["value"],
        "tolerance_source": p["tolerance"]["source"],
        "objective_loo_rms": p["tolerance"]["loo_rms"],
        "objective_limit": p["limit"],
        "tolerance_reached": (a[o.objective] - b[o.objective]) if a and b else None,
        "moved": p["optimum"] != 0,
        "extra_simulations": p["used"],
        "converged": p["converged"],
        "before": {"design": before["design"], "predicted": before["predicted"], "simulated": b,
                   "record": before["record"]},
        "after": {"design": after["design"], "predicted": after["predicted"], "simulated": a},
        "iterations": [{"design": it["design"], "simulated": it["simulated"],
                        "criterion_pct": finite(it.get("refinement_error_pct")),
                        "trust_region": it.get("trust_region")} for it in its],
        "source": p.get("source"),
        "starts": p.get("runs"),
        "global_rounds": p.get("global_rounds"),
        "incumbent": p.get("incumbent"),
    }


def refinement_entry(o: OptimiseOptions, saved: Mapping[str, Any]) -> dict[str, Any]:
    """The objective's refinement: options, simulations, convergence and every iteration."""
    return {
        "max_error_pct": o.refine.max_error_pct,
        "budget": o.refine.budget,
        "strategy": o.refine.strategy,
        "optimum_iteration": saved.get("optimum_iteration", len(saved["iterations"]) - 1),
        "trust_region_start": saved.get("trust_region_start"),
        "extra_simulations": saved["extra_simulations"],
        "best_simulated": best_simulated(saved["iterations"], o.objective, o.sense),
        "converged": saved["refine_converged"],
        "iterations": [
            {
                "design": it["design"],
                "rsm_error_pct": it["rsm_error_pct"],
                "criterion_pct": finite(it.get("refinement_error_pct")),
                "simulated_objective": (it["simulated"] or {}).get(o.objective),
                "trust_region": it.get("trust_region"),
            }
            for it in saved["iterations"]
        ],
    }


def search_summary(res, sense: str) -> dict[str, Any]:
    """The last hybrid search's figures (predicted objective in the study's sense, SAE and SLSQP)."""
    return {
        "predicted_objective": float(res.f) * (-1 if sense == "maximise" else 1),
        "feasible_on_surfaces": bool(res.feasible),
        "sae_generations": res.sae.n_generations,
        "sae_evaluations": res.sae.n_evals,
        "sae_converged": res.sae.converged,
        "sqp_iterations": res.sqp.n_iterations,
        "sqp_success": res.sqp.success,
        "sqp_message": res.sqp.message,
        "sqp_gradients": res.sqp.gradients,
    }


def search_history(res) -> dict[str, Any]:
    """Convergence history of both stages of the last search (thesis Fig. 7.5)."""
    return {
        "sae": [{"run": h.run, "generation": h.generation, "best": h.best_f, "step_length": h.step_length}
                for h in res.sae.history],
        "sqp": [{"iteration": h.iteration, "objective": h.f, "max_violation": h.max_violation}
                for h in res.sqp.history],
    }
