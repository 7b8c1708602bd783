"""The lexicographic optimum verified by simulation (``optimise`` with ``tie_break``; the polish's own
trust region with ``refine``) on an analytic problem with flat directions.

Reference (analytic): four variables in [0, 1], f = 1 + 4 (x1 - 0.3)^2 (flat in x2, x3, x4: the
"EPNL" of a town under one leg) and g = 1 + 0.5 x1 + (x2 - 0.7)^2 + (x3 - 0.2)^2 + (x4 - 0.5)^2 (the
"fuel"). Among the designs with f <= L (L >= 1) the least g is at x1 = 0.3 - sqrt((L - 1) / 4),
x2 = 0.7, x3 = 0.2, x4 = 0.5, g = 1 + 0.5 x1: the lexicographic optimum of (f, g) at the limit L."""

from __future__ import annotations

import json
import textwrap

import pytest

from tests.study_texts import python_adapter, study_text
from workflows.pipeline import RunOptions, run_pipeline
from workflows.study import load_study

MODEL = """
def evaluate(x):
    x1, x2, x3, x4 = x["x1"], x["x2"], x["x3"], x["x4"]
    return {"f": 1.0 + 4.0 * (x1 - 0.3) ** 2,
            "g": 1.0 + 0.5 * x1 + (x2 - 0.7) ** 2 + (x3 - 0.2) ** 2 + (x4 - 0.5) ** 2}
"""

STUDY = study_text(
    "flat-lexicographic", python_adapter("lexflat_model:evaluate", ["x1", "x2", "x3", "x4"], ["f", "g"]),
    dict.fromkeys(["x1", "x2", "x3", "x4"], 0.5), outputs={"f": "minimise", "g": "minimise"}, pipeline="""\
  - {name: doe, step: doe, samples: 40, seed: 3}
  - {name: rsm, step: surrogate, data: doe, method: rbf}
  - {name: opt, step: optimise, surrogate: rsm, objective: fOPTIONS}
""")


def run(tmp_path, options: str):
    (tmp_path / "lexflat_model.py").write_text(MODEL)
    path = tmp_path / "study.yaml"
    path.write_text(textwrap.dedent(STUDY.replace("OPTIONS", options)), encoding="utf-8")
    return run_pipeline(load_study(path), tmp_path / "r", RunOptions(jobs=1, quiet=True, progress=False))


def lexicographic(limit: float) -> dict[str, float]:
    x1 = 0.3 - ((limit - 1.0) / 4.0) ** 0.5
    return {"x1": x1, "x2": 0.7, "x3": 0.2, "x4": 0.5, "g": 1.0 + 0.5 * x1}


def test_refined_polish_reaches_the_lexicographic_optimum(tmp_path):
    entry = run(tmp_path, ", tie_tol: 0.04, refine: true")["steps"]["opt"]
    polish = entry["polish"]
    before = polish["before"]["simulated"]
    assert before["f"] == pytest.approx(1.0, abs=1e-3)          # the refined minimum of f (1)
    assert polish["objective_limit"] == pytest.approx(before["f"] + 0.04, rel=1e-12)
    sim = entry["simulated"]
    assert sim["f"] <= polish["objective_limit"] + 1e-12       # within the tolerance, in simulation
    ref = lexicographic(polish["objective_limit"])
    assert polish["converged"] and polish["moved"]
    assert polish["extra_simulations"] <= 20                    # the default polish_budget
    # the lexicographic g to the convergence criterion: max_error_pct 0.5 % of g (about 1.1)
    assert sim["g"] == pytest.approx(ref["g"], abs=5.5e-3)
    assert entry["design"]["x1"] == pytest.approx(ref["x1"], abs=0.03)
    for name in ("x2", "x3", "x4"):     # g - g_ref >= (x_i - x_i,ref)^2: bounded by the g tolerance
        assert entry["design"][name] == pytest.approx(ref[name], abs=5.5e-3 ** 0.5)
    assert polish["after"]["simulated"] == sim and before["g"] > sim["g"] + 0.3


def test_unrefined_polish_is_simulated_and_never_worse(tmp_path):
    summary = run(tmp_path, "")
    entry, rsm = summary["steps"]["opt"], summary["steps"]["rsm"]
    polish = entry["polish"]
    # the default tolerance: f's leave-one-out RMS error on the surrogate step (above 0.1 % of range)
    assert polish["tolerance_source"] == "loo"
    assert polish["tolerance"] == rsm["outputs"]["f"]["validation"]["rms_error"]
    before, sim = polish["before"]["simulated"], entry["simulated"]
    assert sim["f"] <= polish["objective_limit"] + 1e-12
    assert sim["g"] <= before["g"]                              # kept only when better in simulation
    assert polish["extra_simulations"] == 1 and polish["converged"] is None
    saved = json.loads((tmp_path / "r" / "summary.json").read_text())["steps"]["opt"]["polish"]
    assert saved["tolerance"] == polish["tolerance"]
