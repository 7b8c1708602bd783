"""``refine: {points: N}``: the refinement rounds solve fronts of N subproblems, and the reported front is
solved again with the step's ``points`` on the reported round's surfaces, its ``verify`` points
simulated. On the bisphere problem (Schaffer 1985 in 3-D: the Pareto set is the edge x1 = t,
x2 = x3 = 0, the front sqrt(f1 - 1) + sqrt(f2 - 1) = 1) every kept point of the final front is a
simulation on that front; bad values exit 2 naming the key."""

from __future__ import annotations

import math

import numpy as np
import pytest

from tests.search.test_search_front_refine import OPTS, study
from workflows.campaign import Campaign
from workflows.cli import main
from workflows.pipeline import run_pipeline
from workflows.study import load_study


def front_gap(f1: float, f2: float) -> float:
    return math.sqrt(max(f1 - 1.0, 0.0)) + math.sqrt(max(f2 - 1.0, 0.0)) - 1.0


def test_rounds_coarse_final_front_dense_and_simulated(tmp_path):
    path = study(tmp_path, ", refine: {max_error_pct: 0.5, budget: 30, per_round: all, points: 5}")
    text = path.read_text(encoding="utf-8").replace("points: 9, verify: 3", "points: 17, verify: 17")
    path.write_text(text, encoding="utf-8")
    results = tmp_path / "r"
    front = run_pipeline(load_study(path), results, OPTS)["steps"]["front"]
    ref = front["refinement"]
    assert ref["round_points"] == 5 and all(r["points"] <= 5 for r in ref["rounds"])
    assert front["subproblems"] == 17 and ref["final_simulations"] == front["n_points"] >= 15
    kept = [p for p in front["points"] if p["excluded"] is None]
    assert len(kept) >= 15 and all(p["simulated"] for p in kept)
    gaps = [front_gap(p["simulated"]["f1"], p["simulated"]["f2"]) for p in kept]
    assert np.max(np.abs(gaps)) <= 1e-3
    with Campaign(results) as campaign:   # the rounds' simulations and the final front's, no more
        n = len({r.key for r in campaign.records(step="front")})
    assert n <= ref["simulations"] + ref["final_simulations"]


@pytest.mark.parametrize("value", ["2", "many", "1.5"])
def test_bad_round_points_exit_2(tmp_path, capsys, value):
    path = study(tmp_path, f", refine: {{points: {value}}}")
    assert main(["run", str(path), "--results", str(tmp_path / "r")]) == 2
    err = capsys.readouterr().err
    assert "pipeline.front.refine.points" in err and "Traceback" not in err
    assert len(err.strip().splitlines()) == 1
