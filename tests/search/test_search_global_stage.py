"""The global stage of an ``optimise`` step (``refine: {global_rounds: N}``,
:mod:`workflows.search.global_stage`): rounds of two simulated designs (the refitted surfaces' optimum
over the whole space, an exploration design scored on the surfaces' value and the distance to the
data, Regis & Shoemaker 2007), a trust region from the better when it beats the best simulation.

Reference (analytic): f = 1 - 0.5 exp(-|x - A|^2 / 0.3^2) - 0.8 exp(-|x - B|^2 / 0.1^2), A = (0.3,
0.6), B = (0.95, 0.05); g = |x - B|^2 (the tie-break). The broad basin of A has f = 0.5 (to 1e-6), the
narrow one of B f = 0.2 - 0.5 exp(-|A - B|^2 / 0.09) = 0.19984 at B, where g = 0: B holds the
objective's optimum and the lexicographic one. The 20-sample DOE (seed 1) leaves its largest empty
region in the corner x1 = 1, x2 = 0, where B lies: its nearest sample is 0.32 away, where B's term is
below 1e-4, so the DOE's surfaces only know A's basin; the trust regions (one or several starts)
stay there (f >= 0.5 and g >= 0.3 at the end of the polish, whose limit is 0.51)."""

from __future__ import annotations

import math
import textwrap
from dataclasses import replace

import numpy as np
import pytest

from workflows.pipeline import RunOptions, run_pipeline
from workflows.search.global_stage import exploration_design
from workflows.search.lexicographic_trust import LexicographicGoal
from workflows.search.tie_break import TieBreak
from workflows.study import load_study

A, B = (0.3, 0.6), (0.95, 0.05)

MODEL = f"""
import math
A, B = {A}, {B}
def evaluate(x):
    x1, x2 = x["x1"], x["x2"]
    ra = (x1 - A[0]) ** 2 + (x2 - A[1]) ** 2
    rb = (x1 - B[0]) ** 2 + (x2 - B[1]) ** 2
    return {{"f": 1.0 - 0.5 * math.exp(-ra / 0.3 ** 2) - 0.8 * math.exp(-rb / 0.1 ** 2), "g": rb}}
"""

STUDY = """\
name: hidden-basin
adapter:
  name: python
  config: {function: "basin_model:evaluate", inputs: [x1, x2], outputs: [f, g]}
variables:
  x1: {bounds: [0, 1], baseline: 0.5}
  x2: {bounds: [0, 1], baseline: 0.3}
outputs:
  f: {sense: minimise}
  g: {sense: minimise}
pipeline:
  - {name: doe, step: doe, samples: 20, seed: 1}
  - {name: rsm, step: surrogate, data: doe, method: rbf}
  - {name: f_opt, step: optimise, surrogate: rsm, objective: f, tie_break: [g], tie_tol: 0.01,
     refine: {budget: 10REFINE}}
"""

F_AT_B = 0.2 - 0.5 * math.exp(-((A[0] - B[0]) ** 2 + (A[1] - B[1]) ** 2) / 0.09)


def write(tmp_path, refine: str):
    (tmp_path / "basin_model.py").write_text(MODEL)
    path = tmp_path / "study.yaml"
    path.write_text(textwrap.dedent(STUDY.replace("REFINE", refine)), encoding="utf-8")
    return path


def run(tmp_path, refine: str, jobs: int = 1, folder: str = "r"):
    study = load_study(write(tmp_path, refine))
    return run_pipeline(study, tmp_path / folder, RunOptions(jobs=jobs, quiet=True, progress=False))


def test_the_doe_misses_the_narrow_basin_and_the_trust_regions_stay_in_the_broad_one(tmp_path):
    summary = run(tmp_path, ", starts: 3")
    entry = summary["steps"]["f_opt"]
    before = entry["polish"]["before"]
    assert before["simulated"]["f"] == pytest.approx(0.5, abs=2e-3)          # A's basin
    assert math.dist((before["design"]["x1"], before["design"]["x2"]), A) < 0.05
    assert entry["simulated"]["f"] >= 0.49 and entry["simulated"]["g"] >= 0.3  # the polish stays too
    assert "global_rounds" not in entry["refinement"]["trust_region_start"]


def test_the_global_stage_finds_the_basin_holding_the_lexicographic_optimum(tmp_path):
    entry = run(tmp_path, ", global_rounds: 1, global_budget: 10")["steps"]["f_opt"]
    assert entry["simulated"]["f"] <= F_AT_B + 2e-3
    assert math.dist((entry["design"]["x1"], entry["design"]["x2"]), B) < 0.02
    assert entry["simulated"]["g"] < 1e-3
    start = entry["refinement"]["trust_region_start"]
    assert start["source"] == "global stage (round 1)"                        # where it came from
    (first,) = start["global_rounds"]
    assert first["improved"] and first["won"] and first["trust_region_simulations"] <= 10
    assert first["exploration_objective"] < 0.5 <= first["optimum_objective"]  # exploration found it
    assert entry["refinement"]["extra_simulations"] <= 10 + 2 + 10


def test_the_global_stage_is_reproducible_across_jobs(tmp_path):
    """Seeded candidates and searches, batches simulated through the campaign: one and two worker
    processes give the same optimum and rounds."""
    refine = ", global_rounds: 1, global_budget: 10"
    one, two = (run(tmp_path, refine, jobs, f"r{jobs}")["steps"]["f_opt"] for jobs in (1, 2))
    assert one["design"] == pytest.approx(two["design"], rel=1e-9)
    assert one["simulated"] == pytest.approx(two["simulated"], rel=1e-9)
    assert one["refinement"]["trust_region_start"] == two["refinement"]["trust_region_start"]
    assert one["polish"]["global_rounds"] == two["polish"]["global_rounds"]


def test_exploration_design_trades_the_surfaces_value_against_the_distance():
    U = np.array([[0.1, 0.1], [0.5, 0.5], [0.95, 0.95]])
    data = np.array([[0.0, 0.0], [0.5, 0.45]])
    merit = np.array([0.0, 1.0, 2.0])
    assert exploration_design(merit, U, data, 1.0) == 0         # the surfaces' value only
    assert exploration_design(merit, U, data, 0.0) == 2         # the farthest from the data
    assert exploration_design(np.array([np.inf, 1.0, np.inf]), U, data, 1.0) == 1   # inf scores worst


def test_the_polish_backs_off_its_limit_by_the_margin_at_most_half_the_slack():
    """``limit_margin_pct``: the surfaces' limit of the polish is the simulated limit less that
    percentage of the centre's objective, never more than half the centre's slack."""
    tie = TieBreak(("g",), ("minimise",))
    goal = LexicographicGoal("f", "minimise", tie, (), limit=102.0, scales=(1.0,), margin_pct=0.5)
    assert goal.search_slack({"f": 100.0}) == pytest.approx(2.0 - 0.5)        # 0.5 % of 100
    assert goal.search_slack({"f": 101.6}) == pytest.approx(0.4 - 0.2)        # half the slack 0.4
    assert replace(goal, margin_pct=0.0).search_slack({"f": 100.0}) == pytest.approx(2.0)
    up = LexicographicGoal("f", "maximise", tie, (), limit=98.0, scales=(1.0,), margin_pct=1.0)
    assert up.search_slack({"f": 100.0}) == pytest.approx(2.0 - 1.0)          # maximised: below


@pytest.mark.parametrize("option, value", [("global_rounds", "-1"), ("global_rounds", "1.5"),
                                           ("global_rounds", "two"), ("global_rounds", "51"),
                                           ("global_budget", "0"), ("global_budget", "true"),
                                           ("limit_margin_pct", "-1"), ("limit_margin_pct", "60"),
                                           ("limit_margin_pct", "half")])
def test_bad_global_options_exit_2(tmp_path, capsys, option, value):
    from workflows.cli import main

    path = write(tmp_path, f", {option}: {value}")
    assert main(["run", str(path), "--results", str(tmp_path / "r")]) == 2
    err = capsys.readouterr().err.strip()
    assert f"pipeline.f_opt.refine.{option}" in err and str(path) in err
    assert "Traceback" not in err and len(err.splitlines()) == 1
