"""Issue 12 targets on the 14-variable ZDT1 and ZDT2 problems (Zitzler, Deb & Thiele, Evol. Comput.
8, 2000; fronts f2 = 1 - sqrt(f1) and f2 = 1 - f1^2, x2..x14 = 0) with a 200-sample DOE: the kept
simulated front has no dominated point, lies on the true front and covers it (GD and IGD <= 0.005,
normalised by the true utopia (0, 0) and nadir (1, 1)), is evenly spread (spacing CV <= 0.3), and
every selection (trade 0 to 1 by 0.1, accepted f1 increases of 1 % to 50 % of its range) simulates
within 0.01 of the true front.

IGD <= 0.005 needs about 80 evenly spread points or more: IGD also measures coverage, and N points
along a front of arc length ~1.48 leave the true front's points about a quarter spacing, 1.48 / (4 (N
- 1)), from the nearest (0.018 for 21 points). The front has 101 points, all simulated; the
refinement rounds solve 41 (``refine: {points: 41}``: 101 clustered front points per round made the
cubic-RBF refits oscillate), and the reported round's surfaces give the 101-point front."""

from __future__ import annotations

import json

import numpy as np
import pytest

from tests.study_texts import python_adapter, study_text
from workflows.cli import main
from workflows.pipeline import RunOptions, run_pipeline
from workflows.search.indicators import gd, igd
from workflows.search.nbi import spacing_cv
from workflows.study import load_study

MODEL = '''
import numpy as np

def evaluate(design):
    x = np.array([design[f"x{i + 1}"] for i in range(14)])
    f1 = x[0]
    g = 1 + 9 * x[1:].mean()
    f2 = g * (1 - np.sqrt(f1 / g)) if KIND == "zdt1" else g * (1 - (f1 / g) ** 2)
    return {"f1": float(f1), "f2": float(f2)}
'''


def study(tmp_path, kind: str):
    (tmp_path / f"{kind}_model.py").write_text(f"KIND = {kind!r}\n" + MODEL, encoding="utf-8")
    names = [f"x{i + 1}" for i in range(14)]
    pipeline = (
        "  - {name: doe, step: doe, samples: 200, seed: 1}\n"
        "  - {name: rsm, step: surrogate, data: doe, method: rbf}\n"
        "  - {name: front, step: pareto, surrogate: rsm, objectives: [f1, f2], points: 101, verify: 101,\n"
        "     refine: {budget: 84, per_round: all, points: 41}}\n"
        "  - {name: front_model, step: pareto_model, pareto: front}\n")
    path = tmp_path / "study.yaml"
    path.write_text(study_text(f"{kind}-14", python_adapter(f"{kind}_model:evaluate", names, ["f1", "f2"]),
                               dict.fromkeys(names, 0.5), pipeline, {"f1": "minimise", "f2": "minimise"}),
                    encoding="utf-8")
    return path


def true_f2(kind, f1):
    f1 = np.clip(f1, 0, None)
    return 1 - np.sqrt(f1) if kind == "zdt1" else 1 - f1**2


@pytest.mark.slow
@pytest.mark.parametrize("kind", ["zdt1", "zdt2"])
def test_zdt14_front_and_selections(tmp_path, capsys, kind):
    path = study(tmp_path, kind)
    results = tmp_path / "r"
    steps = run_pipeline(load_study(path), results, RunOptions(jobs=1, quiet=True, progress=False))["steps"]
    front = steps["front"]
    kept = [p for p in front["points"] if p["excluded"] is None]
    F = np.array([[p["simulated"]["f1"], p["simulated"]["f2"]] for p in kept])
    for i, f in enumerate(F):
        others = np.delete(F, i, axis=0)
        assert not np.any(np.all(others <= f, axis=1) & np.any(others < f, axis=1))
    t = np.linspace(0, 1, 4001)
    reference = np.column_stack([t, true_f2(kind, t)])
    # on the front (GD: the mean distance of the simulated points to it) and covering it (IGD: the
    # mean distance of the true front's points to the nearest simulated one), module docstring
    assert len(F) >= 90 and front["refinement"]["final_simulations"] == 101
    assert gd(F, reference, np.zeros(2), np.ones(2)) <= 0.005
    assert igd(F, reference, np.zeros(2), np.ones(2)) <= 0.005
    assert spacing_cv(F, np.zeros(2), np.ones(2)) <= 0.3
    assert steps["front_model"]["fitted_on"] == "simulations"
    choices = [["--trade", f"{s:.1f}"] for s in np.linspace(0, 1, 11)]
    # accepted f1 increases of 1 % to 50 % of its range (f1's optimum is 0: a relative increase of it
    # is not defined), absolute in f1's units
    choices += [["--accept-increase", f"f1={v}"] for v in (0.01, 0.02, 0.05, 0.1, 0.2, 0.5)]
    for choice in choices:
        assert main(["select", str(path), "--results", str(results), "--json", *choice]) == 0
        entry = json.loads(capsys.readouterr().out)
        sim = entry["simulated"]
        assert abs(sim["f2"] - true_f2(kind, sim["f1"])) <= 0.01, (choice, sim)
