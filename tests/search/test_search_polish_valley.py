"""The lexicographic polish along a long valley of the objective whose tie-break is flat in most
variables (police epnl_opt, session 7b: fuel depends on the loiter speed alone, EPNL mostly on the
legs near the area; the polish's candidates moved every variable the fuel surface ignores to its box
edge, simulated above the EPNL limit where the EPNL surface had not resolved those variables, and the
20 simulations ended at +38 % fuel while front points at the limit burnt -3 %).

Reference (analytic, eight variables in [0, 1]): the objective
f = 1 + 2 (x1 - 0.2)^2 + 0.25 x2 + R,  R = 0.006 sum_k sin(12 x_k)  (k = 3..8: ripples the
40-sample DOE's surfaces do not resolve, up to +-0.036 over the six variables),
the tie-break g = 2 - x2 (flat in x1 and x3..x8). The objective's minimum is weakly optimal in x2 = 0
(g = 2); with the tolerance 0.2 the lexicographic optimum runs along x2 until f reaches the limit
L = f(optimum) + 0.2. Holding the ripple variables where the optimum has them (what a model that does
not resolve them can do), the best g is 2 - x2*, x2* = (L - 1 - 2 (x1 - 0.2)^2 - R) / 0.25 at
x1 = 0.2, computed here from the simulated optimum (independent of the step's surfaces); moving them
can lower R by at most 0.072 (0.29 in x2): the true lexicographic g lies within 0.29 below."""

from __future__ import annotations

import textwrap

import numpy as np
import pytest

from tests.study_texts import python_adapter, study_text
from workflows.pipeline import RunOptions, run_pipeline
from workflows.study import load_study

NAMES = [f"x{i}" for i in range(1, 9)]
RIPPLE, OMEGA, SLOPE, WIGGLE = 0.01, 12.0, 0.4, 0.01
BOWL = {"x1": 0.3, "x3": 0.6, "x4": 0.4, "x5": 0.7}   # f's bowl (g ignores these)
FLAT = NAMES[5:]                                       # x6..x8: flat for g, f's unresolved ripples

MODEL = f"""
import math
def evaluate(x):
    f = 1.0 + 3.0 * sum((x[n] - c) ** 2 for n, c in {BOWL!r}.items()) + {SLOPE} * x["x2"]
    f += {RIPPLE} * sum(math.sin({OMEGA} * x[n]) for n in {FLAT!r})
    g = 2.0 - x["x2"] + {WIGGLE} * sum(math.cos(9.0 * x[n] + 1.0) for n in {FLAT!r})
    return {{"f": f, "g": g}}
"""

STUDY = study_text("valley", python_adapter("valley_model:evaluate", NAMES, ["f", "g"]),
                   dict.fromkeys(NAMES, 0.5), outputs={"f": "minimise", "g": "minimise"}, pipeline="""\
  - {name: doe, step: doe, samples: 40, seed: 3}
  - {name: rsm, step: surrogate, data: doe, method: rbf}
  - {name: f_opt, step: optimise, surrogate: rsm, objective: f, tie_break: [g], tie_tol: 0.2,
     refine: {budget: 10, polish_budget: 15}}
""")


def ripples(design) -> float:
    """f's ripple sum R at ``design``."""
    return RIPPLE * float(np.sum(np.sin(OMEGA * np.array([design[n] for n in FLAT]))))


def wiggles(design) -> float:
    """g's wiggle sum W at ``design``."""
    return WIGGLE * float(np.sum(np.cos(9.0 * np.array([design[n] for n in FLAT]) + 1.0)))


def run(tmp_path, jobs: int = 1):
    (tmp_path / "valley_model.py").write_text(MODEL)
    path = tmp_path / "study.yaml"
    path.write_text(textwrap.dedent(STUDY), encoding="utf-8")
    options = RunOptions(jobs=jobs, quiet=True, progress=False)
    return run_pipeline(load_study(path), tmp_path / "r", options)["steps"]["f_opt"]


@pytest.fixture(scope="module")
def valley(tmp_path_factory):
    return run(tmp_path_factory.mktemp("valley"))


def test_the_polish_walks_the_valley_to_the_limit(valley):
    polish = valley["polish"]
    limit = polish["objective_limit"]
    before = polish["before"]
    x2_star = min(1.0, (limit - 1.0 - ripples(before["design"])) / SLOPE)
    g_held = 2.0 - x2_star + wiggles(before["design"])   # the best g, x6..x8 held at the optimum's
    assert before["simulated"]["g"] > g_held + 0.5  # the objective's optimum is far from it (weak)
    sim = valley["simulated"]
    assert sim["f"] <= limit + 1e-12               # within the limit, in simulation
    assert sim["g"] <= g_held + 0.05, (sim, g_held)
    g_true = 2.0 - min(1.0, (limit - 1.0 + RIPPLE * len(FLAT)) / SLOPE) - WIGGLE * len(FLAT)
    assert sim["g"] >= g_true - 1e-9               # the true lexicographic optimum's bound
    assert polish["extra_simulations"] <= 15


def test_the_valley_polish_is_reproducible_across_jobs(tmp_path, valley):
    two = run(tmp_path, jobs=2)
    assert two["design"] == pytest.approx(valley["design"], rel=1e-9)
    assert two["simulated"] == pytest.approx(valley["simulated"], rel=1e-9)
