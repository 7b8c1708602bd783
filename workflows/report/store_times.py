"""Simulation times per requesting step, from the campaign store's rows (each evaluation's wall time,
start and finish, as the evaluator recorded them)."""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from dataclasses import dataclass

from workflows.steps.base import Record


@dataclass(frozen=True)
class StoreTimes:
    """Evaluations a step asked for that the store holds as finished (``count``), the sum of their
    wall times (``simulated_s``) and the span from the first start to the last finish (UTC epoch
    seconds; ``None`` when the rows carry no timestamps)."""

    count: int
    simulated_s: float
    first_start: float | None
    last_finish: float | None

    @property
    def span_s(self) -> float | None:
        if self.first_start is None or self.last_finish is None:
            return None
        return max(0.0, self.last_finish - self.first_start)


def _times(rows: Sequence[Record]) -> StoreTimes:
    starts = [float(r.extra["started_at"]) for r in rows if (r.extra or {}).get("started_at") is not None]
    ends = [float(r.extra["finished_at"]) for r in rows if (r.extra or {}).get("finished_at") is not None]
    return StoreTimes(len(rows), float(sum(r.wall_time_s or 0.0 for r in rows)),
                      min(starts) if starts else None, max(ends) if ends else None)


def store_times(records: Sequence[Record]) -> tuple[Mapping[str, StoreTimes], StoreTimes]:
    """Per step, the finished evaluations (ok, infeasible, failed) it was the first to ask for (those
    simulated for it: the first row of each key, as the store lists them before the rows other steps
    asked for again, :func:`workflows.report.build.records_with_steps`), and over the whole campaign
    (each evaluation once), with their times."""
    first: dict[str, Record] = {}
    for r in records:
        first.setdefault(r.key, r)
    done = [r for r in first.values() if r.status in ("ok", "infeasible", "failed")]
    by_step: dict[str, list[Record]] = {}
    for r in done:
        by_step.setdefault(r.step or "", []).append(r)
    return {k: _times(v) for k, v in by_step.items() if k}, _times(done)
