"""The ``sensitivity`` step: which design variables drive each output.

- ``method: sobol``: Sobol' first-order and total indices with bootstrap confidence intervals
  (:mod:`workflows.sensitivity.sobol`, SALib) on the fitted surfaces of an earlier ``surrogate`` step:
  N (d + 2) surface evaluations (N = ``samples``, default 8192: 131 072 for 14 variables);
- ``method: morris``: Morris elementary effects mu*, sigma (:mod:`workflows.sensitivity.morris`) on the
  simulator itself: r (d + 1) designs (``trajectories`` r, default 10: 150 for 14 variables) evaluated
  through the campaign store like a DOE (cached, resumable, parallel).

The inputs of the analysis are the study's design variables: a tied variable (``drives``) is one input,
whatever the number of adapter inputs it sets. Options: :class:`workflows.sensitivity.options.
SensitivityOptions`. The result (a frozen :class:`SobolResult` / :class:`MorrisResult`) is the step's
artifact, its plain values the summary entry, and ``indices.csv`` in the step's artifact folder holds
one row per output and variable.
"""

from __future__ import annotations

from typing import Any

import numpy as np

from surrogates.batch_predict import BatchPredictor
from workflows.sensitivity.morris import MorrisResult, morris_design, morris_indices
from workflows.sensitivity.options import SensitivityOptions
from workflows.sensitivity.sobol import SobolResult, sobol_indices
from workflows.sensitivity.table import write_indices_csv
from workflows.steps.artifacts import require_fitted
from workflows.steps.base import Step, StepContext
from workflows.steps.results.codec import from_entry
from workflows.steps.results.sensitivity import SensitivityResult


def run_sobol(ctx: StepContext, step: Step, o: SensitivityOptions) -> tuple[SobolResult, str]:
    """Sobol' indices on the surfaces of ``o.surrogate`` (through ``ctx.cached``: reused when the
    surfaces, the options, the box and the step's version are unchanged); returns the result and its
    artifact key."""
    from workflows.steps.surrogate import load_surfaces

    name = step.name
    surfaces, _ = load_surfaces(ctx, o.surrogate, f"pipeline.{name}.surrogate")
    outputs = o.outputs or tuple(n for n in surfaces.outputs_ if n != "feasible")
    require_fitted(ctx, surfaces, outputs, f"pipeline.{name}.outputs", o.surrogate)
    space = ctx.space

    def compute() -> SobolResult:
        jobs = max(1, int(getattr(getattr(ctx, "options", None), "jobs", 1) or 1))
        predict = BatchPredictor(surfaces, space.lower, space.upper, jobs=jobs)
        if predict.slow:
            ctx.log(f"{name}: surfaces of {', '.join(predict.slow)} evaluated by their own predict (slower)")
        for out, (dev, own) in predict.round_off.items():
            ctx.log(f"{name}: fast mean of {out} within its own round-off ({dev:.3g} against {own:.3g}: "
                    "ill-conditioned surface)")
        result = sobol_indices(lambda X: predict(X, outputs), space.names, space.lower, space.upper,
                               outputs=outputs, n_base=o.samples, seed=o.seed, num_resamples=o.resamples,
                               conf_level=o.conf_level, jobs=jobs)
        ctx.log(f"{name}: Sobol' indices of {len(outputs)} output(s) from {result.n_evaluations} "
                f"surface evaluations")
        return result

    extra = {"outputs": list(outputs), "names": list(space.names), "lower": np.asarray(space.lower, float),
             "upper": np.asarray(space.upper, float)}
    return ctx.cached(step, compute, extra=extra, reused="Sobol' indices unchanged, reused")


def morris_plan(ctx: StepContext, o: SensitivityOptions) -> np.ndarray:
    """The Morris designs of the step, in design units (deterministic in the seed)."""
    return morris_design(ctx.space.names, ctx.space.lower, ctx.space.upper, trajectories=o.trajectories,
                         num_levels=o.levels, optimal_from=o.candidates, seed=o.seed)


def run_morris(ctx: StepContext, step: Step, o: SensitivityOptions) -> tuple[MorrisResult, str, dict]:
    """Morris statistics from simulations of the trajectories (through the campaign store, the
    statistics through ``ctx.cached``); the result, its artifact key and the evaluation counts."""
    name = step.name
    X = morris_plan(ctx, o)
    records = ctx.evaluate(X, step=name)
    outputs = o.outputs or tuple(n for n in ctx.study.output_senses if n != "feasible")
    Y = {out: np.array([float(r.outputs.get(out, np.nan)) if r.status == "ok" else np.nan
                        for r in records]) for out in outputs}
    counts = {"requested": len(records), "cached": sum(bool(r.extra.get("cached")) for r in records),
              **{s: sum(r.status == s for r in records) for s in ("ok", "infeasible", "failed")}}

    def compute() -> MorrisResult:
        return morris_indices(X, Y, ctx.space.names, ctx.space.lower, ctx.space.upper, outputs=outputs,
                              num_levels=o.levels, seed=o.seed, conf_level=o.conf_level)

    extra = {"records": [r.key for r in records], "status": [r.status for r in records],
             "outputs": list(outputs), "X": np.asarray(X, float), "Y": Y}
    result, key = ctx.cached(step, compute, extra=extra, reused="Morris statistics unchanged, reused")
    return result, key, counts


class SensitivityStep(Step):
    """Sobol' indices on surfaces or Morris screening on the simulator; summary: the indices."""

    kind = "sensitivity"
    #: the artifact's key includes it: bump when the indices computed from the same inputs change
    version = "1"
    upstream = ("surrogate",)
    options_model = SensitivityOptions

    def run(self, ctx: StepContext) -> SensitivityResult:
        o: SensitivityOptions = self.options
        extra: dict[str, Any] = {}
        if o.method == "sobol":
            result, digest = run_sobol(ctx, self, o)
            extra["surrogate"] = o.surrogate
        else:
            result, digest, extra["evaluations"] = run_morris(ctx, self, o)
        csv = write_indices_csv(result, ctx.artifact_dir(self.name) / "indices.csv")
        return from_entry(SensitivityResult, {"artifact_hash": digest, **result.as_dict(), **extra,
                                              "outputs": list(result.outputs), "csv": str(csv)},
                          path=f"steps.{self.name}")
