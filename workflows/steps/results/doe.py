"""The ``doe`` step's summary entry (:mod:`workflows.steps.doe`)."""

from __future__ import annotations

from dataclasses import dataclass
from typing import ClassVar

from workflows.steps.results.base import StepSummary


@dataclass(frozen=True, kw_only=True)
class DoeResult(StepSummary):
    """The plan (method, criterion, seed, samples, baseline included) and how its designs fared:
    ``requested`` designs, ``evaluated`` now (the rest ``cached``), by status; ``plan_hash``: SHA-256
    (16 hex digits) of the plan in design units; ``keys``: the campaign keys, in plan order."""

    kind: ClassVar[str] = "doe"

    method: str
    criterion: str
    seed: int
    samples: int
    baseline: bool
    requested: int
    evaluated: int
    cached: int
    ok: int
    infeasible: int
    failed: int
    plan_hash: str
    keys: list[str]
