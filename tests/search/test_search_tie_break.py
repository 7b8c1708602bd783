"""Lexicographic optima of the ``optimise`` step (``tie_break``) and NBI anchors that are Pareto optimal.

Reference: ZDT1 (Zitzler, Deb & Thiele, Evol. Comput. 8, 2000) on three variables, f1 = x1 and
f2 = g (1 - sqrt(f1 / g)), g = 1 + 9 mean(x2, x3): the minimum of f1 (0) is weak, every x2, x3 attain
it; among those designs f2 = g is least (1) at x2 = x3 = 0, the lexicographic optimum of (f1, f2)."""

from __future__ import annotations

import textwrap

import pytest

from tests.one_line_errors import run_fails_with
from tests.study_texts import two_objective_study
from workflows.pipeline import RunOptions, run_pipeline
from workflows.study import load_study

STUDY = two_objective_study('zdt-tie-break', """\
  - {name: doe, step: doe, samples: 30, seed: 4}
  - {name: rsm, step: surrogate, data: doe, method: rbf}
  - {name: f1_opt, step: optimise, surrogate: rsm, objective: f1OPTIONS}
""")

OPTS = RunOptions(jobs=1, quiet=True, progress=False)


def run(tmp_path, options: str = ""):
    path = tmp_path / "study.yaml"
    path.write_text(textwrap.dedent(STUDY.replace("OPTIONS", options)), encoding="utf-8")
    return run_pipeline(load_study(path), tmp_path / "r", OPTS)["steps"]["f1_opt"]


def test_default_tie_break_gives_the_lexicographic_optimum(tmp_path):
    entry = run(tmp_path)
    polish = entry["polish"]
    assert polish["tie_break"] == ["f2"]
    sim = entry["simulated"]
    before = polish["before"]["simulated"]
    # f1 within the tolerance of the simulated optimum before the polish (its minimum is 0)
    assert polish["objective_limit"] == pytest.approx(before["f1"] + polish["tolerance"], rel=1e-12)
    assert sim["f1"] <= polish["objective_limit"] + 1e-9
    # on the front at the f1 the tolerance allowed (f2 = 1 - sqrt(f1): x2 = x3 = 0), not above it
    assert sim["f2"] == pytest.approx(1 - sim["f1"] ** 0.5, abs=0.01)
    assert entry["design"]["x2"] < 2e-3 and entry["design"]["x3"] < 2e-3
    assert before["f2"] >= sim["f2"] - 1e-9               # the polish never makes the tie-break worse
    # the default tolerance: f1's leave-one-out RMS error, at least 0.1 % of its training range; the
    # cubic RBF with its linear tail reproduces f1 = x1 exactly, so the floor applies (a 30-point LHS
    # in [0, 1]: a range just under 1)
    assert polish["tolerance_source"] == "range" and polish["objective_loo_rms"] < 1e-6
    assert 0.9e-3 < polish["tolerance"] <= 1e-3


def test_without_tie_break_the_optimum_is_the_searchs(tmp_path):
    entry = run(tmp_path, ", tie_break: []")
    assert entry["polish"] is None and entry["simulated"]["f1"] < 1e-3


def test_absolute_tolerance(tmp_path):
    entry = run(tmp_path, ", tie_break: [f2], tie_tol: 0.05")
    polish = entry["polish"]
    assert polish["tolerance"] == 0.05 and polish["tolerance_source"] == "tie_tol"
    f1_opt = polish["before"]["simulated"]["f1"]
    assert entry["simulated"]["f1"] <= f1_opt + 0.05 + 1e-9
    # within f1 <= f1_opt + 0.05 the best f2 is on the front there: 1 - sqrt(f1_opt + 0.05)
    assert entry["simulated"]["f2"] == pytest.approx(1 - (f1_opt + 0.05)**0.5, abs=0.02)


@pytest.mark.parametrize("options, key", [
    (", tie_break: [f9]", "pipeline.f1_opt.tie_break"),
    (", tie_break: [f1]", "pipeline.f1_opt.tie_break"),
    (", tie_break: f2", "pipeline.f1_opt.tie_break"),
    (", tie_tol_pct: 0", "pipeline.f1_opt.tie_tol_pct"),
    (", tie_tol_pct: -1", "pipeline.f1_opt.tie_tol_pct"),
    (", tie_tol: 0", "pipeline.f1_opt.tie_tol"),
    (", tie_tol: small", "pipeline.f1_opt.tie_tol"),
])
def test_bad_tie_break_options_exit_2(tmp_path, capsys, options, key):
    run_fails_with(tmp_path, capsys, STUDY.replace("OPTIONS", options), key)
