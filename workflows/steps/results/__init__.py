"""Typed step results: one dataclass per step kind for its ``summary.json`` entry (a module per kind),
one (de)serialiser (:mod:`workflows.steps.results.codec`).

A step's ``run`` returns its result; the pipeline writes :func:`to_entry` of it under
``steps.<name>``; readers (the report, ``study select``) get it back with :func:`read_entry`, which
refuses an entry that is not what its step writes with one line ending in "rerun the step".
"""

from __future__ import annotations

from collections.abc import Mapping
from typing import Any

from workflows.steps.results.base import StepSummary
from workflows.steps.results.codec import ResultError, from_entry, to_entry
from workflows.steps.results.doe import DoeResult
from workflows.steps.results.optimise import OptimiseResult
from workflows.steps.results.pareto import ParetoResult
from workflows.steps.results.pareto_model import ParetoModelResult
from workflows.steps.results.report import ReportResult, ReportWriting
from workflows.steps.results.select import SelectResult
from workflows.steps.results.sensitivity import SensitivityResult
from workflows.steps.results.surrogate import SurrogateResult
from workflows.steps.results.uncertainty import UncertaintySummary

__all__ = ["RESULTS", "ResultError", "StepSummary", "from_entry", "read_entry", "to_entry"]

#: the result class of each step kind
RESULTS: dict[str, type[StepSummary]] = {
    cls.kind: cls
    for cls in (DoeResult, SurrogateResult, OptimiseResult, ParetoResult, ParetoModelResult, SelectResult,
                SensitivityResult, UncertaintySummary, ReportResult)
}


def read_entry(kind: str, entry: Any, *, path: str, file: Any = "summary.json") -> StepSummary:
    """The result of a step of ``kind`` that ``entry`` (its ``summary.json`` entry at ``path``, e.g.
    ``steps.fuel_opt``) holds; :class:`ResultError` when it is not one (strict:
    :func:`workflows.steps.results.codec.from_entry`)."""
    cls = RESULTS.get(kind)
    if cls is None:
        raise ResultError(file, f"{path}.kind".lstrip("."), f"one of the step kinds {', '.join(RESULTS)}",
                          got=kind)
    if cls is ReportResult and isinstance(entry, Mapping) and "writing" in entry:
        cls = ReportWriting
    return from_entry(cls, entry, file=file, path=path)
