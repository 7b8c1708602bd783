"""The ``uncertainty`` step's summary entry (:mod:`workflows.steps.uncertainty`): the chosen designs'
outputs over a Latin-hypercube sample of uncertain data-file parameters, and their paired changes
against the reference design (:mod:`workflows.sensitivity.paired`)."""

from __future__ import annotations

from dataclasses import dataclass
from typing import ClassVar

from workflows.steps.results.base import StepSummary
from workflows.steps.results.codec import omitted_if_none
from workflows.steps.results.sensitivity import EvaluationCounts


@dataclass(frozen=True)
class OutputChange:
    """One design's change of one output against the reference over the sample: the spread of the
    paired differences (output units) and of the paired relative differences (percent), and the
    standard deviation an unpaired comparison would have (None: undefined)."""

    paired: dict[str, float]
    unpaired_std: float | None
    paired_pct: dict[str, float]
    unpaired_std_pct: float | None


@dataclass(frozen=True)
class DesignSpread:
    """One design's outputs over the sample (``n``, ``mean``, ``std``, ``p<lo>``, ``p50``, ``p<hi>``
    per output) and, for a design other than the reference, the changes against it."""

    outputs: dict[str, dict[str, float]]
    change: dict[str, OutputChange] | None = omitted_if_none()


@dataclass(frozen=True, kw_only=True)
class UncertaintySummary(StepSummary):
    """The uncertain parameters (name, data-file parameter, distribution and its values), the designs'
    variables, the evaluations, the reference design, the percentiles reported, the sample size and
    each design's spread."""

    kind: ClassVar[str] = "uncertainty"

    artifact_hash: str
    parameters: list[dict[str, str | float]]
    design_values: dict[str, dict[str, float]]
    evaluations: EvaluationCounts
    reference: str
    percentiles: list[float]
    samples: int
    designs: dict[str, DesignSpread]
