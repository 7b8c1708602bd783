"""Global lexicographic optima: the polish's surface stage searches the whole box (hybrid SAE + SLSQP),
and the ``optimise`` step's trust regions start also from the best simulated designs of earlier steps
(``refine: {starts: N}``, :mod:`workflows.search.multi_start`).

References (analytic):
- two basins of the objective: f = 25 (x1 - 0.2)^2 (x1 - 0.8)^2 + 0.01 (x2 - 0.5)^2 is 0 at x1 = 0.2
  and at x1 = 0.8 (x2 = 0.5), with a barrier of 0.2025 between; the tie-break g = (x1 - 1)^2 +
  (x2 - 0.5)^2 is least, among the designs with f <= 0.01, where (x1 - 0.2)(x1 - 0.8) = 0.02, x1 =
  (1 + sqrt(0.44)) / 2 = 0.83166, g = 0.02834 (in the basin of x1 = 0.2 the best is at its right end
  (1 - sqrt(0.28)) / 2 = 0.23542, g = 0.5846);
- a narrow well the DOE misses: f = 1 + (x1 - 0.2)^2 + 0.1 (x2 - 0.5)^2 - 0.5 exp(-r^2 / 0.03^2),
  r the distance to (0.85, 0.5); its minimum is in the well (about 0.92 at x1 = 0.85), the surfaces
  (20 samples) only know the broad minimum 1.0 at x1 = 0.2. An earlier step minimising
  h = (x1 - 0.85)^2 + (x2 - 0.5)^2 simulates designs in the well."""

from __future__ import annotations

import textwrap

import numpy as np
import pytest

from tests.exact_surfaces import ExactSet
from tests.one_line_errors import run_fails_with
from tests.study_texts import python_adapter, study_text
from workflows.pipeline import RunOptions, run_pipeline
from workflows.search.multi_start import Candidate, distinct_starts
from workflows.search.sae import SAE
from workflows.search.tie_break import TieBreak, global_polish_on_surfaces
from workflows.study import load_study


def two_basins():
    return ExactSet(
        f=lambda X: 25 * (X[:, 0] - 0.2) ** 2 * (X[:, 0] - 0.8) ** 2 + 0.01 * (X[:, 1] - 0.5) ** 2,
        g=lambda X: (X[:, 0] - 1.0) ** 2 + (X[:, 1] - 0.5) ** 2)


def test_global_polish_reaches_the_other_basin():
    s, tol = two_basins(), 0.01
    tie = TieBreak(("g",), ("minimise",))
    lo, hi, x0 = np.zeros(2), np.ones(2), np.array([0.2, 0.5])
    lexicographic = (1 + 0.44 ** 0.5) / 2
    found = global_polish_on_surfaces(s, lo, hi, "f", "minimise", tie, (), x0, tol, SAE(seed=1))
    f, g = s.predict_matrix(found.x_after[None], ["f", "g"])[0]
    assert f <= tol * (1 + 1e-9)
    assert found.x_after[0] == pytest.approx(lexicographic, abs=2e-3)
    assert found.x_after[1] == pytest.approx(0.5, abs=2e-2)
    assert g == pytest.approx((1 - lexicographic) ** 2, abs=2e-3)   # 0.028 against >= 0.58 locally


def test_distinct_starts_keep_the_first_and_skip_near_duplicates():
    def c(name, merit, u):
        return Candidate(name, {}, merit, np.asarray(u, float))
    first = c("search", 5.0, [0.5, 0.5])
    cands = [c("a", 1.0, [0.1, 0.1]), c("b", 0.5, [0.12, 0.1]), c("c", 2.0, [0.9, 0.9]),
             c("d", float("inf"), [0.3, 0.3]), c("e", 3.0, [0.55, 0.5])]
    picked = distinct_starts(first, cands, 3)
    # first always; then by merit: b (0.5); a is within 0.1 of b; c (2.0); e within 0.1 of first
    assert [p.source for p in picked] == ["search", "b", "c"]


MODEL = """
import math
def evaluate(x):
    x1, x2 = x["x1"], x["x2"]
    r2 = (x1 - 0.85) ** 2 + (x2 - 0.5) ** 2
    return {"f": 1.0 + (x1 - 0.2) ** 2 + 0.1 * (x2 - 0.5) ** 2 - 0.5 * math.exp(-r2 / 0.03 ** 2),
            "h": r2}
"""

STUDY = study_text("narrow-well", python_adapter("well_model:evaluate", ["x1", "x2"], ["f", "h"]),
                   {"x1": 0.5, "x2": 0.3}, outputs={"f": "minimise", "h": "minimise"}, pipeline="""\
  - {name: doe, step: doe, samples: 20, seed: 2}
  - {name: rsm, step: surrogate, data: doe, method: rbf}
  - {name: h_opt, step: optimise, surrogate: rsm, objective: h, tie_break: []}
  - {name: f_opt, step: optimise, surrogate: rsm, objective: f, tie_break: [], refine: {budget: 10STARTS}}
""")


def run(tmp_path, starts: str):
    (tmp_path / "well_model.py").write_text(MODEL)
    path = tmp_path / "study.yaml"
    path.write_text(textwrap.dedent(STUDY.replace("STARTS", starts)), encoding="utf-8")
    return run_pipeline(load_study(path), tmp_path / "r", RunOptions(jobs=1, quiet=True, progress=False))


def well_minimum() -> float:
    x1, x2 = np.meshgrid(np.linspace(0.75, 0.95, 801), np.linspace(0.4, 0.6, 801))
    r2 = (x1 - 0.85) ** 2 + (x2 - 0.5) ** 2
    return float((1.0 + (x1 - 0.2) ** 2 + 0.1 * (x2 - 0.5) ** 2 - 0.5 * np.exp(-r2 / 0.03 ** 2)).min())


def test_single_start_stays_in_the_broad_basin(tmp_path):
    entry = run(tmp_path, "")["steps"]["f_opt"]
    assert entry["simulated"]["f"] >= 0.99                       # the broad minimum 1.0, not the well
    assert entry["refinement"]["trust_region_start"]["source"] == "search"


def test_multi_start_from_an_earlier_steps_design_finds_the_well(tmp_path):
    summary = run(tmp_path, ", starts: 3")
    entry = summary["steps"]["f_opt"]
    best = well_minimum()
    assert best < 0.93
    assert entry["simulated"]["f"] <= best + 0.01                # the well's minimum, to 0.01
    assert entry["design"]["x1"] == pytest.approx(0.85, abs=0.03)
    start = entry["refinement"]["trust_region_start"]
    assert start["source"] == "step h_opt"                       # where the optimum came from
    runs = start["runs"]
    assert runs[0]["role"] == "reference" and runs[0]["optimum_objective"] >= 0.99
    assert sum(r["won"] for r in runs) == 1 and len(runs) <= 4
    assert entry["refinement"]["extra_simulations"] <= 2 * 10 + 2 * 5   # 2 budgets + 2 probes


@pytest.mark.parametrize("starts", ["0", "1.5", "two", "true"])
def test_bad_starts_exit_2(tmp_path, capsys, starts):
    (tmp_path / "well_model.py").write_text(MODEL)
    run_fails_with(tmp_path, capsys, STUDY.replace("STARTS", f", starts: {starts}"),
                   "pipeline.f_opt.refine.starts")


def test_multi_start_is_reproducible_across_jobs(tmp_path):
    """The starts are chosen by simulated merit in a fixed order and every search is seeded: one and
    two worker processes give the same optimum, runs and polish."""
    (tmp_path / "well_model.py").write_text(MODEL)
    path = tmp_path / "study.yaml"
    path.write_text(STUDY.replace("STARTS", ", starts: 3"), encoding="utf-8")
    study = load_study(path)
    entries = [run_pipeline(study, tmp_path / f"r{jobs}", RunOptions(jobs=jobs, quiet=True, progress=False))
               ["steps"]["f_opt"] for jobs in (1, 2)]
    one, two = entries
    assert one["design"] == pytest.approx(two["design"], rel=1e-9)
    assert one["simulated"] == pytest.approx(two["simulated"], rel=1e-9)
    assert one["refinement"]["trust_region_start"] == two["refinement"]["trust_region_start"]


def test_refit_on_earlier_steps_finds_the_well_with_one_start(tmp_path):
    """``refit_on_earlier``: the surfaces are refitted on h_opt's simulations (in the well) before the
    first search, so a single start finds the well the DOE's surfaces do not know (without it the
    same study ends at the broad minimum, f = 1.00007 at x1 = 0.207)."""
    (tmp_path / "well_model.py").write_text(MODEL)
    path = tmp_path / "study.yaml"
    h_refined = "objective: h, tie_break: [], refine: {budget: 8}}"   # h_opt simulates in the well
    path.write_text(STUDY.replace("STARTS", ", refit_on_earlier: true").replace(
        "objective: h, tie_break: []}", h_refined), encoding="utf-8")
    entry = run_pipeline(load_study(path), tmp_path / "r", RunOptions(jobs=1, quiet=True, progress=False))[
        "steps"]["f_opt"]
    assert entry["simulated"]["f"] <= well_minimum() + 0.01
    assert entry["design"]["x1"] == pytest.approx(0.85, abs=0.03)
    assert entry["refinement"]["trust_region_start"]["source"] == "search"


def test_refit_on_earlier_recomputes_when_an_earlier_steps_simulations_change(tmp_path):
    """The step's cache key holds the earlier steps' simulations: a changed earlier step is no reuse."""
    first = run(tmp_path, ", refit_on_earlier: true")["steps"]["f_opt"]
    (tmp_path / "study.yaml").write_text(STUDY.replace("STARTS", ", refit_on_earlier: true").replace(
        "objective: h, tie_break: []}", "objective: h, tie_break: [], seed: 5}"), encoding="utf-8")
    again = run_pipeline(load_study(tmp_path / "study.yaml"), tmp_path / "r",
                         RunOptions(jobs=1, quiet=True, progress=False))["steps"]["f_opt"]
    assert first["last_computed"]["computed"] == 1
    assert again["last_computed"]["computed"] == 1 and again["last_computed"]["reused"] == 0


@pytest.mark.parametrize("value", ["1", "maybe", "[true]"])
def test_bad_refit_on_earlier_exits_2(tmp_path, capsys, value):
    (tmp_path / "well_model.py").write_text(MODEL)
    run_fails_with(tmp_path, capsys, STUDY.replace("STARTS", f", refit_on_earlier: {value}"),
                   "pipeline.f_opt.refine.refit_on_earlier")
