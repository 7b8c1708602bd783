"""Simulation records as the searching steps report them: simulated outputs, the record's identity
and status, and the simulated baseline."""

from __future__ import annotations

from typing import Any

from workflows.steps.base import StepContext


def simulated_outputs(record) -> dict[str, float] | None:
    """The record's outputs as floats, or None unless it simulated successfully."""
    return {k: float(v) for k, v in record.outputs.items()} if record.status == "ok" else None


def baseline_outputs(ctx: StepContext, step: str) -> dict[str, float] | None:
    """The simulated outputs of the study's baseline design (through the campaign store)."""
    rec = ctx.evaluate(ctx.space.baseline[None, :], step=step)[0]
    return simulated_outputs(rec)


def record_entry(record) -> dict[str, Any]:
    """The identity and status of a campaign record, as the summary entries report it."""
    return {"key": record.key, "status": record.status, "error": record.error, "reason": record.reason}
