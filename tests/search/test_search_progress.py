"""Progress bars of the search phases (issue 16): the optimise step's first surface search (SAE
generations and SLSQP polishes), trust regions and polish, the pareto step's NBI subproblems, NSGA-II
generations, refinement rounds and point sweeps each show a bar (on stderr, as the
DOE's), and showing them changes no figure of the run."""

from __future__ import annotations

import textwrap

import numpy as np

from tests.study_texts import two_objective_study
from workflows.pipeline import RunOptions, run_pipeline
from workflows.progress import Progress
from workflows.study import load_study

STUDY = two_objective_study('zdt-progress', """\
  - {name: doe, step: doe, samples: 16, seed: 5}
  - {name: rsm, step: surrogate, data: doe, method: rbf}
  - {name: f2_opt, step: optimise, surrogate: rsm, objective: f2, restarts: 0,
     refine: {budget: 2, polish_budget: 2}}
  - {name: front, step: pareto, surrogate: rsm, objectives: [f1, f2], points: 5, verify: 5,
     restarts: 0, refine: {budget: 3, per_round: all, max_error_pct: 1.0e-6, point_sweeps: 1}}
  - {name: ga_front, step: pareto, surrogate: rsm, objectives: [f1, f2], points: 4, verify: 2,
     method: nsga2, nsga2: {population: 12, generations: 7, seed: 2}}
""")


def run(tmp_path, name, progress: bool):
    folder = tmp_path / name
    folder.mkdir()
    path = folder / "study.yaml"
    path.write_text(textwrap.dedent(STUDY), encoding="utf-8")
    return run_pipeline(load_study(path), folder / "r", RunOptions(jobs=1, quiet=True, progress=progress))


def figures(summary) -> np.ndarray:
    s = summary["steps"]
    values = [*s["f2_opt"]["design"].values(), *s["f2_opt"]["simulated"].values()]
    for front in ("front", "ga_front"):
        for p in s[front]["points"]:
            values += [*p["design"].values(), *(p.get("simulated") or {}).values()]
    return np.array(values, dtype=float)


def test_every_search_phase_shows_a_bar_and_the_figures_are_unchanged(tmp_path, capsys):
    quiet = run(tmp_path, "quiet", progress=False)
    assert "subproblem" not in capsys.readouterr().err
    shown = run(tmp_path, "shown", progress=True)
    err = capsys.readouterr().err
    # 5 points of two objectives: 5 weight vectors (2 anchors, 3 subproblems), one bar per NBI solve
    assert "zdt-progress:front:nbi" in err and "5/5 [" in err and "subproblem" in err
    assert "zdt-progress:front:refine" in err and "round" in err
    assert shown["steps"]["front"]["refinement"]["point_simulations"] > 0   # the sweeps ran
    assert "zdt-progress:front:point sweeps" in err
    assert "zdt-progress:f2_opt:trust regions" in err and "zdt-progress:f2_opt:polish" in err
    assert "zdt-progress:f2_opt:search" in err and "generation" in err   # the first surface search
    assert "zdt-progress:ga_front:nsga2" in err and "7/7 [" in err        # one unit per NSGA-II generation
    assert len(shown["steps"]["ga_front"]["points"]) == 4
    np.testing.assert_array_equal(figures(shown), figures(quiet))


def test_an_open_ended_bar_counts_without_a_remaining_count(capsys):
    lines = []
    bar = Progress(None, label="demo:refine", log=lines.append, log_every_s=0.0, unit="round")
    assert bar.advance(3) == 3 and bar.advance(0) == 0
    bar.update("failed")
    bar.close()
    assert lines == ["demo:refine: 3 done, 0 failed", "demo:refine: 4 done, 1 failed"]
    with Progress(2, label="demo:sweeps", enabled=True, unit="sweep") as shown:
        shown.advance(2)
    err = capsys.readouterr().err
    assert "demo:sweeps" in err and "2/2" in err and "remaining=0" in err
