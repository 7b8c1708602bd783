"""A police-like pipeline (surrogate with Kriging/KPLS per output, refined optimisations, a verified
Pareto front, its model and a selection) on the analytic ZDT1 problem (Zitzler, Deb & Thiele 2000):
interrupted in the Pareto step and resumed, it repeats no simulation and no finished search; and the
selections made by `study select` survive a new `study run`."""

from __future__ import annotations

import json
import textwrap

import pytest

from simulators.analytic import AnalyticAdapter
from simulators.errors import InputError
from tests.study_texts import two_objective_study
from workflows.cli import main
from workflows.pipeline import RunOptions, run_pipeline
from workflows.study import load_study

POLICE_LIKE = two_objective_study('police-like', """\
  - {name: doe, step: doe, samples: 30, seed: 5}
  - {name: rsm, step: surrogate, data: doe, method: rbf, per_output: {f2: kpls}, kriging_loo_points: 5}
  - {name: f1_opt, step: optimise, surrogate: rsm, objective: f1, restarts: 0, refine: {budget: 4}}
  - {name: f2_opt, step: optimise, surrogate: rsm, objective: f2, restarts: 0, refine: {budget: 4}}
  - {name: front, step: pareto, surrogate: rsm, objectives: [f1, f2], points: 7, verify: 3, restarts: 0}
  - {name: front_model, step: pareto_model, pareto: front}
  - {name: pick, step: select, pareto_model: front_model, trade: 0.5}
""")

OPTS = RunOptions(jobs=1, quiet=True, progress=False)


@pytest.fixture()
def simulated(monkeypatch):
    """Every design the analytic adapter simulates, in order."""
    seen: list[tuple[float, ...]] = []
    original = AnalyticAdapter.evaluate

    def counting(self, design):
        seen.append(tuple(float(design[k]) for k in sorted(design)))
        return original(self, design)

    monkeypatch.setattr(AnalyticAdapter, "evaluate", counting)
    return seen


def test_interrupted_pipeline_resumes_without_repeating(tmp_path, monkeypatch, simulated):
    path = tmp_path / "study.yaml"
    path.write_text(textwrap.dedent(POLICE_LIKE), encoding="utf-8")
    results = tmp_path / "r"
    from workflows.search.nbi import NBI

    solve = NBI.solve

    def interrupted(*a, **k):
        raise KeyboardInterrupt("interrupted in the Pareto step")

    monkeypatch.setattr(NBI, "solve", interrupted)
    with pytest.raises(KeyboardInterrupt):
        run_pipeline(load_study(path), results, OPTS)
    first = list(simulated)
    done = json.loads((results / "summary.json").read_text())["steps"]
    assert {"doe", "rsm", "f1_opt", "f2_opt"} <= set(done) and "front" not in done
    assert len(first) == len(set(first))
    bad = POLICE_LIKE.replace("verify: 3,", "verify: 3, anchors_from_optima: yes please,")
    path.write_text(textwrap.dedent(bad), encoding="utf-8")
    with pytest.raises(InputError, match="anchors_from_optima"):
        load_study(path)
    path.write_text(textwrap.dedent(POLICE_LIKE), encoding="utf-8")

    def boom(*a, **k):
        raise AssertionError("a finished search or fit was repeated")

    searched = []
    monkeypatch.setattr(NBI, "solve", lambda self, *a, **k: searched.append(1) or solve(self, *a, **k))
    monkeypatch.setattr("workflows.steps.optimise.hybrid_minimize", boom)
    monkeypatch.setattr("workflows.search.nbi.hybrid_minimize", boom)  # anchors start from the optima
    monkeypatch.setattr("workflows.steps.surrogate.SurfaceSet.fit", boom)
    simulated.clear()
    summary = run_pipeline(load_study(path), results, OPTS)
    second = list(simulated)
    assert searched, "the interrupted Pareto search ran on resume"
    assert not set(first) & set(second), "a simulation was repeated"
    assert len(second) == len(set(second))
    # what the resumed run simulated is only what the unfinished steps needed: the verified Pareto points
    # (ends may coincide with earlier optima) and the selected design
    assert 1 <= len(second) <= 3 + 1
    assert summary["steps"]["pick"]["record"]["status"] == "ok"
    front = summary["steps"]["front"]
    assert front["anchor_starts"] == ["f1_opt", "f2_opt"]
    # ZDT1 anchors: the f1 minimum at x1 = 0, the f2 minimum at x1 = 1, x2 = x3 = 0
    f1_anchor, f2_anchor = front["anchors"]["designs"]
    assert f1_anchor[0] == pytest.approx(0.0, abs=0.02)
    assert f2_anchor == pytest.approx([1.0, 0.0, 0.0], abs=0.05)
    assert summary["campaign"]["total"]["ok"] == len(first) + len(second)


def test_selections_survive_a_new_run(tmp_path):
    path = tmp_path / "study.yaml"
    path.write_text(textwrap.dedent(POLICE_LIKE), encoding="utf-8")
    results = tmp_path / "r"
    run_pipeline(load_study(path), results, OPTS)
    assert main(["select", str(path), "--results", str(results), "--trade", "0.25"]) == 0
    before = json.loads((results / "summary.json").read_text())
    assert before["selections"] and before["last_selection"] in before["selections"]
    after = run_pipeline(load_study(path), results, OPTS)
    assert after["selections"] == before["selections"]
    assert after["last_selection"] == before["last_selection"]
    assert json.loads((results / "summary.json").read_text())["selections"] == before["selections"]


def test_artifacts_of_another_step_version_are_recomputed(tmp_path, monkeypatch):
    """A campaign made by a version of the optimise step whose results differ (``Step.version``) has
    its searches redone; the other steps' artifacts are reused."""
    import workflows.search.hybrid as hybrid_module
    from workflows.steps.optimise import OptimiseStep

    path = tmp_path / "study.yaml"
    path.write_text(textwrap.dedent(POLICE_LIKE), encoding="utf-8")
    results = tmp_path / "r"
    run_pipeline(load_study(path), results, OPTS)
    calls = []
    original = hybrid_module.hybrid_minimize

    def counting(*args, **kwargs):
        calls.append(1)
        return original(*args, **kwargs)

    monkeypatch.setattr("workflows.steps.optimise.hybrid_minimize", counting)
    run_pipeline(load_study(path), results, OPTS)
    assert calls == []  # same version: both searches reused
    monkeypatch.setattr(OptimiseStep, "version", "999")
    run_pipeline(load_study(path), results, OPTS)
    assert len(calls) >= 2  # both optimise steps searched again
