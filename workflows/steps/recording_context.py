"""A step context that knows which simulations *this computation* of a step made.

A campaign keeps every request a step of a given name ever made: an earlier version's, an
interrupted run's, one with other options. A step whose refits, incumbents or screens read
``ctx.records(step=its name)`` would then compute something else on a resumed campaign than on a
clean one (police, session 7: the pareto step's front refits on a resumed campaign picked 231.41 kg
where the clean campaign picked 233.20 kg / 49.22 dB; the optimise step's fuel_opt 227.41 kg /
56.73 dB against 229.10 kg / 51.96 dB). Wrapping the step's context in :class:`RecordingContext`
makes those reads see only what the computation itself simulated (issue 12: the same study file and
seeds give the same optima, front and selection from a clean campaign or a resumed one).

It also keeps the records of the *other* steps it has read (the refits' training rows: the DOE's 601
rows, read again for each of the 54 refits of the police optimise steps, 3.5 s of their ~50 s CPU;
docs/search.md, session 8), until a simulation through it could have changed them."""

from __future__ import annotations

from typing import Any


class RecordingContext:
    """A step context that records every design simulated through it (``simulated``, in order),
    answers ``records(step=STEP)`` of its own step ``step`` with those only (each once, in the order
    first simulated), and delegates everything else to the context it wraps.

    ``records(step=OTHER)`` is read from the wrapped context once and then answered from memory (the
    same records in the same order, a new list each time; ``status`` filtered from the step's
    unfiltered records, which keeps their order). An :meth:`evaluate` through this context drops the
    kept records of the step it requests for and of every step that requested one of its keys (a
    stored row a simulation may have changed: a pending or, with ``retry_failed``, a failed one).
    ``records()`` of no step is always read anew. Writes to the campaign that bypass this context
    (another process sharing the store) are not seen until then: a step computes from the rows it
    first read."""

    def __init__(self, ctx, step: str):
        self._ctx = ctx
        self._step = step
        self.simulated: list[Any] = []
        self._kept: dict[str, tuple[list[Any], frozenset[str]]] = {}

    def __getattr__(self, name: str):
        return getattr(self._ctx, name)

    def records(self, *, status: str | None = None, step: str | None = None) -> list[Any]:
        if step is None:
            return self._ctx.records(status=status)
        rows = self.own() if step == self._step else self._other(step)
        return [r for r in rows if status is None or r.status == status]

    def _other(self, step: str) -> list[Any]:
        """The wrapped context's records of ``step`` (every status, in its order), read once."""
        if step not in self._kept:
            rows = self._ctx.records(step=step)
            self._kept[step] = (rows, frozenset(r.key for r in rows))
        return self._kept[step][0]

    def own(self) -> list[Any]:
        """The records simulated through this context, each design once, in the order first
        simulated."""
        seen: dict[str, Any] = {}
        for rec in self.simulated:
            seen.setdefault(rec.key, rec)
        return list(seen.values())

    def evaluate(self, X, **kwargs):
        try:
            out = self._ctx.evaluate(X, **kwargs)
        except BaseException:
            self._kept.clear()   # some of the batch may be committed: read everything anew
            raise
        self.simulated.extend(out)
        keys = {r.key for r in out}
        self._kept = {
            s: kept for s, kept in self._kept.items() if s != kwargs.get("step") and kept[1].isdisjoint(keys)
        }
        return out
