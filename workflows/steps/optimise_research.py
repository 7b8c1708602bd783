"""The ``optimise`` step's former refinement scheme, ``refine: {strategy: global}``: after each
refit the whole design space is searched again (docs/search.md: on a rough surface it chases
optimistic dips from corner to corner; the default is the trust region)."""

from __future__ import annotations

from typing import Any

import numpy as np

from workflows.steps.base import StepContext
from workflows.steps.optimise_options import OptimiseOptions
from workflows.steps.refit import krg_nuggets, refit_with_step


def refine_by_global_search(step, ctx: StepContext, surfaces, res, iterations) -> tuple[int, bool, Any]:
    """Refinement by global re-search: infill around the last optimum, refit, search the whole
    space again; until the RSM error at the last verified optimum is within the threshold."""
    o: OptimiseOptions = step.options
    r = o.refine
    rng = np.random.default_rng(o.search.seed)
    used = 0
    with ctx.progress(r.budget, f"{step.name}:global refinement", unit="sim") as bar:
        while True:
            if iterations[-1]["refinement_error_pct"] <= r.max_error_pct:
                return used, True, res
            if used >= r.budget:
                return used, False, res
            n = min(r.infill, r.budget - used - 1)
            used += bar.advance(step._infill(ctx, rng, res.x, n, r.radius))
            surfaces = refit_with_step(
                ctx, surfaces, o.search.surrogate, step.name, min_nugget=krg_nuggets(surfaces, r.nugget)
            )
            res = step._search(surfaces, ctx, seed_offset=len(iterations))
            iterations.append(step._verify(ctx, surfaces, res.x, bar))
            used += 1
            errors = iterations[-1]["rsm_error_pct"]
            ctx.log(f"{step.name}: refinement {len(iterations) - 1}: RSM errors {errors}")
