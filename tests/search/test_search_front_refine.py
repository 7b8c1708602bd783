"""Refinement of a Pareto front (the ``pareto`` step's ``refine``) on the analytic ``bisphere`` problem
(two spheres centred on the corner 0 and the vertex e1 of the unit cube, shifted by 1; Schaffer 1985
in n dimensions): the Pareto set is the edge x1 = t in [0, 1], x2 = x3 = 0, the front
sqrt(f1 - 1) + sqrt(f2 - 1) = 1. A 12-point Latin hypercube in 3-D has no point near that edge, so the
initial cubic-RBF surfaces are poor along the front; refinement must bring the RSM error at the
verified front points within the threshold, inside the budget, and the front onto the analytic one."""

from __future__ import annotations

import math
import textwrap

import numpy as np
import pytest

from simulators.analytic import AnalyticAdapter
from tests.study_texts import two_objective_study
from workflows.campaign import Campaign
from workflows.cli import main
from workflows.pipeline import RunOptions, run_pipeline
from workflows.study import load_study

STUDY = two_objective_study('bisphere-refine', """\
  - {name: doe, step: doe, samples: 12, seed: 3}
  - {name: rsm, step: surrogate, data: doe, method: rbf}
  - {name: front, step: pareto, surrogate: rsm, objectives: [f1, f2], points: 9, verify: 3, restarts: 0REFINE}
  - {name: front_model, step: pareto_model, pareto: front}
  - {name: pick, step: select, pareto_model: front_model, trade: 0.5}
""", problem='bisphere')

OPTS = RunOptions(jobs=1, quiet=True, progress=False)


def study(tmp_path, refine: str = ""):
    path = tmp_path / "study.yaml"
    path.write_text(textwrap.dedent(STUDY.replace("REFINE", refine)), encoding="utf-8")
    return path


def front_gap(f1: float, f2: float) -> float:
    """Distance of (f1, f2) from the analytic front, sqrt(f1 - 1) + sqrt(f2 - 1) - 1 (0 on it)."""
    return math.sqrt(max(f1 - 1.0, 0.0)) + math.sqrt(max(f2 - 1.0, 0.0)) - 1.0


def predicted_gaps(front) -> np.ndarray:
    return np.array([front_gap(p["predicted"]["f1"], p["predicted"]["f2"]) for p in front["points"]])


@pytest.fixture(scope="module")
def plain(tmp_path_factory):
    tmp = tmp_path_factory.mktemp("plain")
    return run_pipeline(load_study(study(tmp)), tmp / "r", OPTS)["steps"]


@pytest.fixture(scope="module")
def refined(tmp_path_factory):
    tmp = tmp_path_factory.mktemp("refined")
    path = study(tmp, ", refine: {max_error_pct: 0.5, budget: 30, per_round: all}")
    results = tmp / "r"
    return path, results, run_pipeline(load_study(path), results, OPTS)


def test_initial_surfaces_are_poor_along_the_front(plain):
    """Without refinement the surfaces miss the analytic front (the premise of the other tests)."""
    front = plain["front"]
    verified = [p for p in front["points"] if p["verified"]]
    errors = [abs(p["rsm_error_pct"][name]) for p in verified for name in ("f1", "f2")]
    assert max(errors) > 2.0
    assert np.abs(predicted_gaps(front)).max() > 0.05


def test_refinement_reaches_the_threshold_within_the_budget(refined, plain):
    path, results, summary = refined
    front = summary["steps"]["front"]
    ref = front["refinement"]
    assert ref["converged"] and ref["extra_simulations"] <= 30
    assert ref["rounds"][0]["max_error_pct"] > 0.5 >= ref["rounds"][-1]["max_error_pct"]
    verified = [p for p in front["points"] if p["verified"]]
    assert len(verified) == front["n_points"] >= 7  # per_round: all
    for p in verified:
        for name in ("f1", "f2"):
            assert abs(p["rsm_error_pct"][name]) <= 0.5
        # the simulated points are Pareto optimal: on the edge x2 = x3 = 0, on the analytic front
        assert front_gap(p["simulated"]["f1"], p["simulated"]["f2"]) == pytest.approx(0.0, abs=1e-4)
        assert p["design"]["x2"] < 1e-3 and p["design"]["x3"] < 1e-3
    # the predicted front approaches the analytic one
    assert np.abs(predicted_gaps(front)).max() < 0.1 * np.abs(predicted_gaps(plain["front"])).max()
    # every simulation went through the campaign store, counted by the summary
    with Campaign(results) as campaign:
        keys = {r.key for r in campaign.records(step="front")}
    assert len(keys) == ref["simulations"] == sum(r["simulations_added"] for r in ref["rounds"])


def test_pareto_model_uses_the_refined_front_and_surfaces(refined):
    """The model is fitted on the refined front; its consistency check runs on the refitted surfaces,
    and the pick at trade 0.5 (simulated) is predicted within the refinement threshold."""
    steps = refined[2]["steps"]
    model = steps["front_model"]
    assert model["n_points"] == steps["front"]["n_points"]
    for name in ("f1", "f2"):
        assert model["consistency_with_surfaces_pct"][name]["max_pct"] < 0.5
    pick = steps["pick"]
    assert front_gap(pick["simulated"]["f1"], pick["simulated"]["f2"]) == pytest.approx(0.0, abs=1e-3)
    assert pick["pareto_model_error_pct"]["rms"] < 0.5


def test_budget_is_honoured(tmp_path):
    """An unreachable threshold: the loop stops when the budget is spent, the last round cut to it.
    The surfaces smooth (RBF smoothing 1e-3: they do not interpolate their data), so that 1e-9 % is
    out of reach even where a front point repeats a simulated design (an interpolating surface is
    exact there, and a front that settles on simulated designs converges)."""
    path = study(tmp_path, ", refine: {max_error_pct: 1.0e-9, budget: 5, per_round: 3}")
    text = path.read_text(encoding="utf-8").replace("method: rbf}", "method: rbf, rbf: {smoothing: 1.0e-3}}")
    path.write_text(text, encoding="utf-8")
    results = tmp_path / "r"
    ref = run_pipeline(load_study(path), results, OPTS)["steps"]["front"]["refinement"]
    assert not ref["converged"]
    assert ref["extra_simulations"] <= 5 and ref["extra_simulations"] == sum(
        r["simulations_added"] for r in ref["rounds"][1:]
    )
    assert [r["verified"] for r in ref["rounds"]] == [3, 3, 2]
    with Campaign(results) as campaign:
        assert len({r.key for r in campaign.records(step="front")}) <= 3 + 5


def test_resume_after_refinement_repeats_no_search_or_simulation(refined, monkeypatch):
    path, results, first = refined

    def boom(*a, **k):
        raise AssertionError("a search, refit or simulation was repeated")

    monkeypatch.setattr("workflows.steps.pareto.NBI.solve", boom)
    monkeypatch.setattr("workflows.steps.pareto.refit_with_step", boom)
    monkeypatch.setattr("workflows.steps.surrogate.SurfaceSet.fit", boom)
    monkeypatch.setattr(AnalyticAdapter, "evaluate", boom)
    second = run_pipeline(load_study(path), results, OPTS)
    assert second["steps"]["front"]["refinement"] == first["steps"]["front"]["refinement"]
    assert second["steps"]["front"]["points"] == first["steps"]["front"]["points"]
    assert second["steps"]["pick"]["simulated"] == first["steps"]["pick"]["simulated"]


@pytest.mark.parametrize(
    "refine, key",
    [
        ("3", "pipeline.front.refine"),
        ("{budget: 0}", "pipeline.front.refine.budget"),
        ("{max_error_pct: -1}", "pipeline.front.refine.max_error_pct"),
        ("{per_round: 1}", "pipeline.front.refine.per_round"),
        ("{per_round: some}", "pipeline.front.refine.per_round"),
        ("{outputs: [f9]}", "pipeline.front.refine.outputs"),
        ("{colour: red}", "pipeline.front.refine.colour"),
    ],
)
def test_bad_refine_options_exit_2(tmp_path, capsys, refine, key):
    path = study(tmp_path, f", refine: {refine}")
    assert main(["run", str(path), "--results", str(tmp_path / "r")]) == 2
    err = capsys.readouterr().err
    assert key in err and "Traceback" not in err
