"""The ``doe`` step: a Latin-hypercube design of experiments (thesis section 7.2: the DOE that feeds the
response surfaces), plus the baseline design, evaluated through the campaign store.

The plan is built in the unit cube by ``smt.sampling_methods.LHS`` (criterion ``maximin``: pyDOE's
maximin LHS; ``ese``: the enhanced stochastic evolutionary optimisation of Jin, Chen & Sudjianto 2005,
J. Stat. Planning and Inference 134) with a fixed seed, so the same seed always gives the same plan and
a resumed campaign asks for exactly the same points.

Options: ``method: lhs``, ``samples`` (>= 1), ``criterion`` (maximin | ese | center | centermaximin |
correlation; default maximin), ``seed`` (integer, default 1), ``baseline`` (default true).
"""

from __future__ import annotations

import hashlib
from typing import Literal

import numpy as np

from simulators.schema_types import Flag, integer
from workflows.steps.base import Step, StepContext
from workflows.steps.results.doe import DoeResult
from workflows.steps.step_options import StepOptions
from workflows.study_schema import MAX_SAMPLES

CRITERIA = ("maximin", "ese", "center", "centermaximin", "correlation")


class DoeOptions(StepOptions):
    """Validated options of a ``doe`` step (the plan's size limits: :class:`workflows.study_schema.
    StudyFile`, which knows the number of variables)."""

    method: Literal["lhs"] = "lhs"
    samples: integer(1, MAX_SAMPLES, description="the number of LHS samples (a positive integer)")
    criterion: Literal[CRITERIA] = "maximin"
    seed: integer(0, description="a non-negative integer") = 1
    baseline: Flag = True


def lhs_unit_plan(n_samples: int, dimension: int, *, criterion: str, seed: int) -> np.ndarray:
    """An (n_samples, dimension) Latin hypercube in [0, 1]^d from smt's ``LHS`` (deterministic in seed)."""
    from smt.sampling_methods import LHS

    xlimits = np.tile([0.0, 1.0], (dimension, 1))
    return LHS(xlimits=xlimits, criterion=criterion, seed=seed)(n_samples)


class DoeStep(Step):
    """Latin-hypercube DOE plus the baseline; summary: requested / evaluated / cached / failed."""

    kind = "doe"
    options_model = DoeOptions

    def plan(self, ctx: StepContext) -> np.ndarray:
        """The designs this step asks for, in design units: the baseline first (if on), then the LHS."""
        o: DoeOptions = self.options
        unit = lhs_unit_plan(o.samples, len(ctx.space.names), criterion=o.criterion, seed=o.seed)
        designs = ctx.space.from_unit(unit)
        if o.baseline:
            designs = np.vstack([ctx.space.baseline[None, :], designs])
        return designs

    def run(self, ctx: StepContext) -> DoeResult:
        o: DoeOptions = self.options
        designs = self.plan(ctx)
        np.savetxt(
            ctx.artifact_dir(self.name) / "plan.csv",
            designs,
            delimiter=",",
            header=",".join(ctx.space.names),
            comments="",
        )
        records = ctx.evaluate(designs, step=self.name)
        cached = sum(bool(r.extra.get("cached")) for r in records)
        by_status = {s: sum(r.status == s for r in records) for s in ("ok", "infeasible", "failed")}
        plan_hash = hashlib.sha256(np.ascontiguousarray(designs).tobytes()).hexdigest()[:16]
        return DoeResult(method=o.method, criterion=o.criterion, seed=o.seed, samples=o.samples,
                         baseline=o.baseline, requested=len(records), evaluated=len(records) - cached,
                         cached=cached, plan_hash=plan_hash, keys=[r.key for r in records], **by_status)
