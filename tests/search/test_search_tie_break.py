"""Lexicographic optima of the ``optimise`` step (``tie_break``) and NBI anchors that are Pareto optimal.

Reference: ZDT1 (Zitzler, Deb & Thiele, Evol. Comput. 8, 2000) on three variables, f1 = x1 and
f2 = g (1 - sqrt(f1 / g)), g = 1 + 9 mean(x2, x3): the minimum of f1 (0) is weak, every x2, x3 attain
it; among those designs f2 = g is least (1) at x2 = x3 = 0, the lexicographic optimum of (f1, f2)."""

from __future__ import annotations

import textwrap

import pytest

from tests.study_texts import two_objective_study
from workflows.cli import main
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
    assert sim["f1"] <= polish["tolerance"] + 1e-9       # f1 within the tolerance of its minimum 0
    # on the front at the f1 the tolerance allowed (f2 = 1 - sqrt(f1): x2 = x3 = 0), not above it
    assert sim["f2"] == pytest.approx(1 - sim["f1"] ** 0.5, abs=0.01)
    assert entry["design"]["x2"] < 2e-3 and entry["design"]["x3"] < 2e-3
    before = polish["before"]["simulated"]
    assert before["f2"] >= sim["f2"] - 1e-9               # the polish never makes the tie-break worse
    # the tolerance: 0.1 % of f1's range over the training data (f1 = x1, a 30-point LHS in [0, 1])
    assert 0.9e-3 < polish["tolerance"] <= 1e-3


def test_without_tie_break_the_optimum_is_the_searchs(tmp_path):
    entry = run(tmp_path, ", tie_break: []")
    assert entry["polish"] is None and entry["simulated"]["f1"] < 1e-3


def test_absolute_tolerance(tmp_path):
    entry = run(tmp_path, ", tie_break: [f2], tie_tol: 0.05")
    assert entry["polish"]["tolerance"] == 0.05
    assert entry["simulated"]["f1"] <= 0.05 + 1e-9
    # within f1 <= 0.05 the best f2 is on the front at f1 = 0.05: 1 - sqrt(0.05)
    assert entry["simulated"]["f2"] == pytest.approx(1 - 0.05**0.5, abs=0.02)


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
    path = tmp_path / "study.yaml"
    path.write_text(STUDY.replace("OPTIONS", options), encoding="utf-8")
    assert main(["run", str(path), "--results", str(tmp_path / "r")]) == 2
    err = capsys.readouterr().err.strip()
    assert key in err and str(path) in err and "Traceback" not in err and len(err.splitlines()) == 1
