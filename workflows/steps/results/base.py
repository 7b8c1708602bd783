"""What every step's ``summary.json`` entry has: its kind, its result version and the wall time the
pipeline measured. Each step kind's result (``workflows/steps/results/<kind>.py``) extends it."""

from __future__ import annotations

from dataclasses import dataclass
from typing import ClassVar

from workflows.step_timing import LastComputed
from workflows.steps.results.codec import omitted_if_none


@dataclass(frozen=True, kw_only=True)
class StepSummary:
    """Base of the step results. ``kind``: the step kind that writes it; ``result_version``: bumped
    when a field is renamed, removed or changes type, so that an older entry is refused with "rerun the
    step" instead of misread (an entry without one is of version 1: the entries written before the
    results were typed); ``wall_time_s``: the step's wall time in this run, set by the pipeline;
    ``last_computed``: the last run in which the step computed something (:mod:`workflows.step_timing`),
    set by the pipeline."""

    kind: ClassVar[str] = ""
    result_version: ClassVar[int] = 1
    entry_tags: ClassVar[tuple[str, ...]] = ("kind", "result_version")

    wall_time_s: float | None = omitted_if_none()
    last_computed: LastComputed | None = omitted_if_none()


@dataclass(frozen=True)
class RecordRef:
    """The stored evaluation of a simulated design: its campaign key, ``status`` (ok / infeasible /
    failed) and, when not ok, the adapter's ``error`` or ``reason``."""

    key: str
    status: str
    error: str | None = None
    reason: str | None = None


@dataclass(frozen=True)
class BaselineRun:
    """The baseline design (variables in their study units) and its simulated outputs (None: failed)."""

    design: dict[str, float]
    simulated: dict[str, float] | None
