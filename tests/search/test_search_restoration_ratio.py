"""The trust region of a lexicographic polish whose centre is above the objective's limit (restoring
it) judges its steps on the constraint: the ratio of simulated to predicted gain compares the
simulated excess over the limit with the surfaces' predicted excess (Conn, Gould & Toint,
"Trust-Region Methods", 2000, section 15.4), not the simulated excess with the predicted tie-break.

Reference (analytic, two variables in [0, 1]): objective f = 2 - x1 (limit 1.2, tolerance 0.1), the
tie-break g = x1 + 0.5 x2 (it rises where f falls: restoring the limit costs tie-break). The
"surfaces" are the exact functions, so a step's predicted and simulated gains are equal and the
ratio is exactly 1 while the candidate stays above the limit; the box never shrinks. Measured on the
tie-break instead, the predicted gain g(centre) - g(x) is negative for a step that lowers f and the
ratio is not finite (police, session 7: ratios of -9.5e6 to -3.2e7 halved the box on every step)."""

from __future__ import annotations

import numpy as np
import pytest

from workflows.search.lexicographic_trust import RESTORATION_OFFSET, LexicographicGoal
from workflows.search.tie_break import TieBreak
from workflows.search.trust_region import TrustRegionHooks, TrustRegionSettings, trust_region


def f_of(x):
    return 2.0 - x[..., 0]


def g_of(x):
    return x[..., 0] + 0.5 * x[..., 1]


class ExactSurfaces:
    """The analytic functions as surfaces (``predict`` as the fitted surfaces give it)."""

    def predict(self, X):
        X = np.atleast_2d(np.asarray(X, float))
        return {"f": f_of(X), "g": g_of(X)}


def goal() -> LexicographicGoal:
    return LexicographicGoal("f", "minimise", TieBreak(("g",), ("minimise",)), (), 1.2, (1.0,),
                             tolerance=0.1, band=10.0)


def iteration(x) -> dict:
    x = np.asarray(x, float)
    return {"design": x, "simulated": {"f": float(f_of(x)), "g": float(g_of(x))},
            "refinement_error_pct": 0.0}


def test_predicted_restoration_is_the_corrected_excess():
    """At a centre above the limit: the offset plus the predicted excess in tolerances, with the
    surfaces' objective shifted by their error at the centre; within the limit: the tie-break sum."""
    lg, s = goal(), ExactSurfaces()
    centre = iteration([0.3, 0.5])                       # f = 1.7: 5 tolerances above 1.2
    centre["simulated"]["f"] += 0.05                      # the surfaces err by -0.05 at the centre
    x = np.array([0.5, 0.5])                              # f = 1.5 (+0.05): excess 0.35 = 3.5 tol
    assert lg.predicted_restoration(s, x, centre["design"], centre) == pytest.approx(
        RESTORATION_OFFSET + 3.5, abs=1e-9)
    assert lg.predicted_restoration(s, np.array([0.95, 0.0]), centre["design"], centre) == (
        RESTORATION_OFFSET)                               # predicted within the limit: no excess
    within = iteration([0.9, 0.2])                        # f = 1.1
    assert lg.predicted_restoration(s, x, within["design"], within) == pytest.approx(0.75)


def _hooks(lg: LexicographicGoal, step: float) -> TrustRegionHooks:
    """A trust region on exact surfaces whose search moves ``step`` of the way to the box's upper
    corner (+x1: towards the limit; +x2: raising the tie-break), no infill."""
    s = ExactSurfaces()

    def search(_s, box, _offset, centre):
        x = np.asarray(centre["design"], float)
        return None, x + step * (box[1] - x)

    return TrustRegionHooks(
        merit=lg.restoration_merit, agree_tol=lambda c: lg.agree_tol(c, 0.5),
        infill=lambda x, r, n: 0, refit=lambda: s, search=search,
        predicted_merit=lg.predicted_merit, verify=lambda _s, x, _r: iteration(x),
        to_unit=lambda x: np.asarray(x, float), from_unit=lambda u: np.asarray(u, float),
        centre_x=lambda it: np.asarray(it["design"], float),
        predicted_centred=lg.predicted_restoration)


def test_restoration_steps_of_an_exact_model_keep_the_box():
    """From f = 1.75 (5.5 tolerances above; promising within 10), steps of a quarter of the box along
    +x1 and +x2 on exact surfaces: every ratio is 1 (or +inf on the step that ends within the
    limit), no radius shrinks."""
    lg = goal()
    its = [iteration([0.25, 0.2])]
    run = trust_region(its, _hooks(lg, 0.25), TrustRegionSettings(budget=4, infill=0, trust_radius=0.2),
                       centre=0, accept_first=False)
    steps = [it["trust_region"] for it in its[1:]]
    assert run.used == 4 and all(s["accepted"] for s in steps)
    radii = [s["radius"] for s in steps]
    assert all(b >= a for a, b in zip(radii, radii[1:], strict=False)), radii
    for it, s in zip(its[1:], steps, strict=True):
        if not np.isfinite(lg.merit(it)):                 # still above the limit: exact ratio 1
            assert s["ratio"] == pytest.approx(1.0, rel=1e-9)
