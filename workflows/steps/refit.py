"""Surfaces refitted on the data of their ``surrogate`` step plus the simulations a searching step has
added (refinement of an optimum, of a Pareto front): the infill loop of docs/search.md."""

from __future__ import annotations

from collections.abc import Mapping

from surrogates.kriging import KrigingSurface
from surrogates.surface_set import SurfaceSet
from workflows.steps.base import StepContext
from workflows.steps.surrogate import add_feasibility, feasibility_data, training_data


def refit_with_step(
    ctx: StepContext,
    surfaces: SurfaceSet,
    surrogate_step: str,
    step_name: str,
    *,
    min_nugget: Mapping[str, float] | None = None,
) -> SurfaceSet:
    """``surfaces`` (of the study's step ``surrogate_step``) refitted on that step's training data plus
    the ``ok`` evaluations requested by ``step_name``, each design once. Kriging surfaces keep their
    trained hyper-parameters (:meth:`SurfaceSet.refit`, which also takes ``min_nugget``); a
    ``feasible`` surface is rebuilt from the same steps' ok / infeasible flags."""
    data = (*ctx.study.step(surrogate_step).options.data, step_name)
    X, Y, _ = training_data(ctx, data, tuple(surfaces.methods))
    refitted = surfaces.refit(X, Y, min_nugget=min_nugget)
    if "feasible" in surfaces.surfaces_:
        add_feasibility(refitted, *feasibility_data(ctx, data))
    return refitted


def krg_nuggets(surfaces, nugget: float) -> dict[str, float]:
    """The nugget floor of the refits, per output whose surface is full Kriging (KRG). Measured on the
    police front (docs/search.md): with 60 front points added, the EPNL KRG (14 length scales, some
    very long) became near singular and oscillated by thousands of dB between them, held-out front
    error 252 % without a nugget, 1.3 % with 1e-5; the KPLS surfaces (2 components) stayed well
    conditioned and a nugget only degraded them (CO2 0.4 % -> 2.7 %), so they keep their own."""
    return {
        name: nugget
        for name, s in surfaces.surfaces_.items()
        if nugget > 0 and isinstance(s, KrigingSurface) and s.kind == "KRG"
    }
