"""The disconnected front in 14 variables (issue 12): ZDT3 (Zitzler, Deb & Thiele, Evol. Comput. 8,
2000; f1 = x1, g = 1 + 9 mean(x2..x14), f2 = g (1 - sqrt(f1 / g) - (f1 / g) sin(10 pi f1)); the front:
the non-dominated part of g = 1, five pieces) with a 200-sample DOE and cubic RBF surfaces.

From 200 samples the RBF aliases the sin(10 pi x1) term onto other variables: NBI on it puts x4 at
its upper bound along the whole front, the simulated front lies at g ~ 1.95 (f2 = 1.95 at f1 = 0,
where the true front has 1.0), and the refinement's refits, made on front points clustered along a
curve, oscillate (docs/search.md, session 9). The per-point trust regions with regression models of
the simulations (``point_model: regression``) bring the front onto g ~ 1. Checked against the
analytic front (IGD, hypervolume normalised by its utopia and nadir) and against pymoo's NSGA-II run
directly on the same function with five times the step's simulations (seeded: deterministic)."""

from __future__ import annotations

import numpy as np
import pytest
from pymoo.algorithms.moo.nsga2 import NSGA2
from pymoo.core.problem import Problem
from pymoo.optimize import minimize

from tests.study_texts import python_adapter, study_text
from workflows.campaign import Campaign
from workflows.pipeline import RunOptions, run_pipeline
from workflows.search.indicators import hypervolume, igd
from workflows.search.nbi import nondominated
from workflows.study import load_study

MODEL = '''
import numpy as np
import pytest

def evaluate(design):
    x = np.array([design[f"x{i + 1}"] for i in range(14)])
    f1 = x[0]
    g = 1 + 9 * x[1:].mean()
    return {"f1": float(f1), "f2": float(g * (1 - np.sqrt(f1 / g) - f1 / g * np.sin(10 * np.pi * f1)))}
'''


def zdt3(X: np.ndarray) -> np.ndarray:
    f1 = X[:, 0]
    g = 1 + 9 * X[:, 1:].mean(axis=1)
    return np.column_stack([f1, g * (1 - np.sqrt(f1 / g) - f1 / g * np.sin(10 * np.pi * f1))])


def true_front() -> np.ndarray:
    f1 = np.linspace(0, 1, 4001)
    F = np.column_stack([f1, 1 - np.sqrt(f1) - f1 * np.sin(10 * np.pi * f1)])
    return F[nondominated(F)]


class Direct(Problem):
    def __init__(self) -> None:
        super().__init__(n_var=14, n_obj=2, xl=np.zeros(14), xu=np.ones(14))

    def _evaluate(self, X, out, *args, **kwargs):
        out["F"] = zdt3(X)


def study(tmp_path):
    (tmp_path / "zdt3_model.py").write_text(MODEL, encoding="utf-8")
    names = [f"x{i + 1}" for i in range(14)]
    pipeline = (
        "  - {name: doe, step: doe, samples: 200, seed: 1}\n"
        "  - {name: rsm, step: surrogate, data: doe, method: rbf}\n"
        "  - {name: front, step: pareto, surrogate: rsm, objectives: [f1, f2], points: 21, verify: 21,\n"
        "     refine: {budget: 42, per_round: all, point_sweeps: 6, point_model: regression,\n"
        "              point_radius: 1.0}}\n"
        "  - {name: front_model, step: pareto_model, pareto: front}\n")
    path = tmp_path / "study.yaml"
    path.write_text(study_text("zdt3-14", python_adapter("zdt3_model:evaluate", names, ["f1", "f2"]),
                               dict.fromkeys(names, 0.5), pipeline, {"f1": "minimise", "f2": "minimise"}),
                    encoding="utf-8")
    return path


def test_zdt3_14_front_reaches_the_disconnected_front(tmp_path):
    results = tmp_path / "r"
    steps = run_pipeline(load_study(study(tmp_path)), results, RunOptions(jobs=1, quiet=True,
                                                                          progress=False))["steps"]
    front = steps["front"]
    ref = true_front()
    utopia, nadir = ref.min(axis=0), ref.max(axis=0)
    kept = np.array([[p["simulated"]["f1"], p["simulated"]["f2"]] for p in front["points"]
                     if p["excluded"] is None and p.get("simulated")])
    # the f1 = 0 end of the front is the design with x2..x14 = 0: f2 = g = 1 (main: 1.95)
    assert abs(kept[np.argmin(kept[:, 0]), 1] - 1.0) <= 0.02
    # no kept point dominates another: the kept points are the step's non-dominated simulations
    for i, f in enumerate(kept):
        others = np.delete(kept, i, axis=0)
        assert not np.any(np.all(others <= f, axis=1) & np.any(others < f, axis=1))
    # on and along the analytic front (main: IGD 0.32, hypervolume 0.26 of the true front's 0.727)
    assert igd(kept, ref, utopia, nadir) <= 0.04
    assert hypervolume(kept, utopia, nadir) >= 0.93 * hypervolume(ref, utopia, nadir)
    assert steps["front_model"]["fitted_on"] == "simulations"
    with Campaign(results) as c:
        sims = [r for r in c.records() if r.status == "ok"]
    F = np.array([[r.outputs["f1"], r.outputs["f2"]] for r in sims])
    # at least the hypervolume of NSGA-II run on the function itself with 5x the simulations
    res = minimize(Direct(), NSGA2(pop_size=40), ("n_eval", 5 * len(sims)), seed=1, verbose=False)
    assert hypervolume(F[nondominated(F)], utopia, nadir) >= hypervolume(res.F, utopia, nadir)


def test_regression_step_on_linear_objectives():
    """On linear objectives the weighted regression is exact (any weights) and the linear programme's
    step is the analytic one: f1 = u1, f2 = 1 - u1 + 2 u2 from the centre (0.5, 0.5) with reference
    f(centre) and radius 0.2: decreasing u2 lowers f2 alone, so u2 -> 0.3, and t = max(du1, -du1 +
    2 du2) / span is least at du1 = (2 du2) / 2 = -0.2: t = -0.2 (span 1)."""
    from workflows.search.front_points_regression import regression_gradients, regression_step

    U = np.random.default_rng(3).uniform(size=(40, 2))
    F = np.column_stack([U[:, 0], 1 - U[:, 0] + 2 * U[:, 1]])
    c = np.array([0.5, 0.5])
    assert np.allclose(regression_gradients(U, F, c), [[1.0, 0.0], [-1.0, 2.0]], atol=1e-12)
    fc = np.array([0.5, 1.5])
    u, t = regression_step(U, F, c, fc, fc, np.ones(2), 0.2)
    assert t == pytest.approx(-0.2, abs=1e-9)
    assert u[1] == pytest.approx(0.3, abs=1e-9) and u[0] == pytest.approx(0.3, abs=1e-9)


@pytest.mark.parametrize("good, bad, key", [
    ("point_model: regression", "point_model: bogus", "point_model"),
    ("point_radius: 1.0", "point_radius: 0", "point_radius"),
    ("point_radius: 1.0", "point_radius: 1.5", "point_radius"),
])
def test_bad_point_options(tmp_path, good, bad, key):
    from simulators.errors import InputError

    path = study(tmp_path)
    path.write_text(path.read_text().replace(good, bad), encoding="utf-8")
    with pytest.raises(InputError, match=f"pipeline.front.refine.{key}"):
        load_study(path)
