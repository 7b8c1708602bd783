"""A step context that knows which simulations *this computation* of a step made.

A campaign keeps every request a step of a given name ever made: an earlier version's, an
interrupted run's, one with other options. A step whose refits, incumbents or screens read
``ctx.records(step=its name)`` would then compute something else on a resumed campaign than on a
clean one (police, session 7: the pareto step's front refits on a resumed campaign picked 231.41 kg
where the clean campaign picked 233.20 kg / 49.22 dB; the optimise step's fuel_opt 227.41 kg /
56.73 dB against 229.10 kg / 51.96 dB). Wrapping the step's context in :class:`RecordingContext`
makes those reads see only what the computation itself simulated (issue 12: the same study file and
seeds give the same optima, front and selection from a clean campaign or a resumed one)."""

from __future__ import annotations

from typing import Any


class RecordingContext:
    """A step context that records every design simulated through it (``simulated``, in order),
    answers ``records(step=STEP)`` of its own step ``step`` with those only (each once, in the order
    first simulated), and delegates everything else to the context it wraps."""

    def __init__(self, ctx, step: str):
        self._ctx = ctx
        self._step = step
        self.simulated: list[Any] = []

    def __getattr__(self, name: str):
        return getattr(self._ctx, name)

    def records(self, *, status: str | None = None, step: str | None = None) -> list[Any]:
        if step != self._step:
            return self._ctx.records(status=status, step=step)
        return [r for r in self.own() if status is None or r.status == status]

    def own(self) -> list[Any]:
        """The records simulated through this context, each design once, in the order first
        simulated."""
        seen: dict[str, Any] = {}
        for rec in self.simulated:
            seen.setdefault(rec.key, rec)
        return list(seen.values())

    def evaluate(self, X, **kwargs):
        out = self._ctx.evaluate(X, **kwargs)
        self.simulated.extend(out)
        return out
