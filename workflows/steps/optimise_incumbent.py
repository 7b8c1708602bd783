"""The lexicographic incumbent of an ``optimise`` step: a trust region reports its best *centre*, and
a multi-start or global stage its best run, but the step simulates more designs than those (the
infill around each centre, the probes, the rounds' exploration designs) and can see more (its
surfaces' training data, the earlier steps' simulations). The step never reports a design worse, in
its stage's simulated merit, than one of those: the best of them replaces the stage's optimum when it
is better (the incumbent of a derivative-free trust-region method is the best point evaluated, Conn,
Scheinberg & Vicente, "Introduction to Derivative-Free Optimization", SIAM 2009, section 10.3; the
best evaluated point of Regis & Shoemaker 2007).

Only the designs this computation of the step simulated count as its own (recorded as they are
simulated, :class:`workflows.steps.recording_context.RecordingContext`, which the pareto step uses
too), for the incumbents and for the refits of its trust regions:
the campaign's older requests by a step of the same name (an earlier version, an interrupted run)
would make a resumed campaign differ from a clean one (police: a rerun after a version bump on a
campaign that held the earlier version's fuel_opt simulations ended at 227.41 kg / 56.73 dB, the
run before it at 229.10 kg / 51.96 dB, from the same first search)."""

from __future__ import annotations

from collections.abc import Callable, Mapping, Sequence
from typing import Any

import numpy as np

from workflows.search.multi_start import Candidate
from workflows.steps.optimise_starts import labelled_candidates
from workflows.steps.recording_context import RecordingContext


def own_candidates(ctx: RecordingContext, label: str, merit: Callable[[Mapping[str, Any]], float]
                   ) -> list[Candidate]:
    """The successfully simulated designs recorded by ``ctx`` (each once, in order) with their
    simulated ``merit``."""
    return labelled_candidates(ctx, ((label, rec) for rec in ctx.simulated), merit)


def better_incumbent(candidates: Sequence[Candidate], current: float) -> Candidate | None:
    """The candidate of least finite merit when it is below ``current`` (the first on ties), else
    None."""
    finite = [c for c in candidates if np.isfinite(c.merit)]
    if not finite:
        return None
    best = min(finite, key=lambda c: c.merit)
    return best if best.merit < current else None
