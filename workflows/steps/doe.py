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
from collections.abc import Mapping
from dataclasses import dataclass
from typing import Any

import numpy as np

from simulators.errors import InputError
from workflows.steps.base import OptionContext, Step, StepContext
from workflows.steps.results.doe import DoeResult

CRITERIA = ("maximin", "ese", "center", "centermaximin", "correlation")
_KEYS = ("method", "samples", "criterion", "seed", "baseline")


@dataclass(frozen=True)
class DoeOptions:
    """Validated options of a ``doe`` step."""

    method: str = "lhs"
    samples: int = 100
    criterion: str = "maximin"
    seed: int = 1
    baseline: bool = True


def _integer(value: Any) -> bool:
    return isinstance(value, int) and not isinstance(value, bool)


def lhs_unit_plan(n_samples: int, dimension: int, *, criterion: str, seed: int) -> np.ndarray:
    """An (n_samples, dimension) Latin hypercube in [0, 1]^d from smt's ``LHS`` (deterministic in seed)."""
    from smt.sampling_methods import LHS

    xlimits = np.tile([0.0, 1.0], (dimension, 1))
    return LHS(xlimits=xlimits, criterion=criterion, seed=seed)(n_samples)


class DoeStep(Step):
    """Latin-hypercube DOE plus the baseline; summary: requested / evaluated / cached / failed."""

    kind = "doe"

    @classmethod
    def parse_options(cls, raw: Mapping[str, Any], where: OptionContext) -> DoeOptions:
        for key in raw:
            if key not in _KEYS:
                raise InputError(
                    where.file, f"{where.key}.{key}", f"one of the doe options {', '.join(_KEYS)}", got=key
                )
        method = raw.get("method", "lhs")
        if method != "lhs":
            raise InputError(where.file, f"{where.key}.method", "lhs", got=method)
        if "samples" not in raw:
            raise InputError(where.file, f"{where.key}.samples", "the number of LHS samples (missing)")
        samples = raw["samples"]
        if not _integer(samples) or samples < 1:
            raise InputError(where.file, f"{where.key}.samples", "a positive integer", got=samples)
        criterion = raw.get("criterion", "maximin")
        if criterion not in CRITERIA:
            raise InputError(
                where.file, f"{where.key}.criterion", f"one of {', '.join(CRITERIA)}", got=criterion
            )
        seed = raw.get("seed", 1)
        if not _integer(seed) or seed < 0:
            raise InputError(where.file, f"{where.key}.seed", "a non-negative integer", got=seed)
        baseline = raw.get("baseline", True)
        if not isinstance(baseline, bool):
            raise InputError(where.file, f"{where.key}.baseline", "true or false", got=baseline)
        return DoeOptions(method, int(samples), criterion, int(seed), baseline)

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
        return DoeResult(
            method=o.method,
            criterion=o.criterion,
            seed=o.seed,
            samples=o.samples,
            baseline=o.baseline,
            requested=len(records),
            evaluated=len(records) - cached,
            cached=cached,
            ok=by_status["ok"],
            infeasible=by_status["infeasible"],
            failed=by_status["failed"],
            plan_hash=plan_hash,
            keys=[r.key for r in records],
        )
