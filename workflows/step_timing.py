"""How long each step took when it last computed something, kept across runs in ``summary.json``.

A rerun of a finished study reuses every step's artifact and finds every evaluation in the campaign
store, so its wall times (a second for a DOE that took minutes) say how long the reuse took, not the
step. Each step's entry therefore carries ``last_computed``: the wall time, the time (UTC) and the work
of the last run in which the step simulated a design or computed an artifact; when a run only reused,
the previous entry's ``last_computed`` is kept (``None`` if no run ever recorded it)."""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass, fields, replace
from typing import Any


@dataclass
class WorkCount:
    """What a run did: designs simulated, evaluations found in the store, artifacts computed and
    artifacts reused (counted by the pipeline's context and artifact store)."""

    simulated: int = 0
    from_store: int = 0
    computed: int = 0
    reused: int = 0

    def copy(self) -> WorkCount:
        return replace(self)

    def __sub__(self, other: WorkCount) -> WorkCount:
        return WorkCount(self.simulated - other.simulated, self.from_store - other.from_store,
                         self.computed - other.computed, self.reused - other.reused)

    @property
    def only_reused(self) -> bool:
        """Nothing new was simulated or computed, and something was reused (a step that reuses
        nothing, such as a report, computes every time)."""
        return self.simulated == 0 and self.computed == 0 and (self.from_store > 0 or self.reused > 0)


@dataclass(frozen=True)
class LastComputed:
    """A step entry's ``last_computed``: when (UTC, ISO 8601, the step's end) and how long (wall
    time, seconds) the step ran the last time it computed something, and the work it did then."""

    at: str
    wall_time_s: float
    simulated: int
    from_store: int
    computed: int
    reused: int


def last_computed(previous: Mapping[str, Any] | None, wall_time_s: float, work: WorkCount,
                  now: str) -> LastComputed | None:
    """The ``last_computed`` of a step's new entry: this run's (``at``: ``now``, wall time, the work
    counts) unless this run only reused, then the ``previous`` entry's (None if it has none)."""
    if work.only_reused:
        kept = previous.get("last_computed") if isinstance(previous, Mapping) else None
        names = {f.name for f in fields(LastComputed)}
        if isinstance(kept, Mapping) and set(kept) == names:
            return LastComputed(**kept)
        return None
    return LastComputed(now, float(wall_time_s), work.simulated, work.from_store, work.computed, work.reused)
