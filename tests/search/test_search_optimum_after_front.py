"""An ``optimise`` step placed after a ``pareto`` step sees the front's simulations (the simulations of
every earlier step: workflows/steps/optimise_starts.py ``visible_steps``) as starts and as lexicographic
incumbents (workflows/steps/optimise_incumbent.py), so no simulated front point dominates its optimum
and its objective stage is at least as good as the front's best simulated value: the order of the shipped
police study (docs/search.md, "The EPNL optimum after the front")."""

from __future__ import annotations

import textwrap

import pytest

from tests.study_texts import two_objective_study
from workflows.pipeline import RunOptions, run_pipeline
from workflows.study import load_study

# a coarse DOE and a small polish budget: the surfaces alone do not find the front's corner
STUDY = two_objective_study("zdt-after-front", """\
  - {name: doe, step: doe, samples: 16, seed: 5}
  - {name: rsm, step: surrogate, data: doe, method: rbf}
  - {name: front, step: pareto, surrogate: rsm, objectives: [f1, f2], points: 7, verify: 7,
     refine: {budget: 7, per_round: all}}
  - {name: f2_opt, step: optimise, surrogate: rsm, objective: f2, tie_break: [f1], tie_tol: 0.02,
     restarts: 0, refine: {budget: 2, polish_budget: 2}}
""")


def dominates(a, b) -> bool:
    return all(x <= y for x, y in zip(a, b, strict=True)) and any(x < y for x, y in zip(a, b, strict=True))


@pytest.mark.timeout(300)
def test_an_optimum_after_the_front_is_never_dominated_by_its_points(tmp_path):
    path = tmp_path / "study.yaml"
    path.write_text(textwrap.dedent(STUDY), encoding="utf-8")
    options = RunOptions(jobs=1, quiet=True, progress=False)
    steps = run_pipeline(load_study(path), tmp_path / "r", options)["steps"]
    simulated = [(p["simulated"]["f1"], p["simulated"]["f2"]) for p in steps["front"]["points"]
                 if p.get("simulated")]
    assert len(simulated) >= 3
    optimum = (steps["f2_opt"]["simulated"]["f1"], steps["f2_opt"]["simulated"]["f2"])
    assert not any(dominates(p, optimum) for p in simulated), (optimum, simulated)
    # the objective stage starts from the front's best f2; the polish keeps f2 within its tolerance of it
    polish = steps["f2_opt"]["polish"]
    assert any(start["source"] == "step front" for start in polish["starts"])   # the front's points seen
    assert polish["before"]["simulated"]["f2"] <= min(f2 for _, f2 in simulated) + 1e-12
    assert optimum[1] <= polish["objective_limit"] + 1e-12
