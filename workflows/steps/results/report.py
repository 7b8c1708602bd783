"""The ``report`` step's summary entry (:mod:`workflows.steps.report`)."""

from __future__ import annotations

from dataclasses import dataclass
from typing import ClassVar

from workflows.steps.results.base import StepSummary


@dataclass(frozen=True, kw_only=True)
class ReportResult(StepSummary):
    """Where the report went (``folder``; the HTML page and the Markdown file, None when not asked),
    how many figures and tables it has, the evaluations it covers and the time it took."""

    kind: ClassVar[str] = "report"

    folder: str
    html: str | None
    markdown: str | None
    figures: int
    tables: int
    evaluations: int
    report_time_s: float


@dataclass(frozen=True, kw_only=True)
class ReportWriting(StepSummary):
    """The entry a report step shows of itself while it writes the report (never saved)."""

    kind: ClassVar[str] = "report"

    writing: bool = True
