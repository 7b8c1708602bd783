"""The pipeline owns artifact reuse (issue 15): a step's artifact is keyed by its declared inputs
(kind, version, options, the keys of the upstream artifacts it reads, its training data); changing
one of them recomputes that step and the steps downstream of it, and nothing else."""

from __future__ import annotations

from tests.study_texts import two_objective_study
from workflows.pipeline import RunOptions, run_pipeline
from workflows.steps.optimise import OptimiseStep
from workflows.study import load_study

PIPELINE = """\
  - {{name: doe, step: doe, samples: 20, seed: 3}}
  - {{name: rsm, step: surrogate, data: doe, method: rbf, rbf: {{kernel: {kernel}}}}}
  - {{name: other, step: surrogate, data: doe, method: rbf}}
  - {{name: f1_opt, step: optimise, surrogate: rsm, objective: f1, restarts: 0}}
  - {{name: f2_opt, step: optimise, surrogate: other, objective: f2, restarts: {restarts}}}
"""


def _run(tmp_path, capsys, **values):
    path = tmp_path / "study.yaml"
    path.write_text(two_objective_study("keys", PIPELINE.format(**values)), encoding="utf-8")
    capsys.readouterr()
    summary = run_pipeline(load_study(path), tmp_path / "r", RunOptions(jobs=1, progress=False))
    err = capsys.readouterr().err
    reused = {line.split(": ")[1] for line in err.splitlines() if line.endswith("unchanged, reused")}
    return summary["steps"], reused


def test_a_changed_input_recomputes_its_step_and_those_downstream_only(tmp_path, capsys):
    first, reused = _run(tmp_path, capsys, kernel="cubic", restarts=0)
    assert reused == set()
    again, reused = _run(tmp_path, capsys, kernel="cubic", restarts=0)
    assert reused == {"rsm", "other", "f1_opt", "f2_opt"}
    assert {n: e.get("artifact_hash") for n, e in again.items()} == {
        n: e.get("artifact_hash") for n, e in first.items()
    }
    # an option of rsm: rsm is refitted and f1_opt (which reads it) searches again; the rest is reused
    changed, reused = _run(tmp_path, capsys, kernel="thin_plate_spline", restarts=0)
    assert reused == {"other", "f2_opt"}
    assert changed["rsm"]["artifact_hash"] != first["rsm"]["artifact_hash"]
    # an option of the last step only
    _, reused = _run(tmp_path, capsys, kernel="thin_plate_spline", restarts=1)
    assert reused == {"rsm", "other", "f1_opt"}


def test_declared_inputs_name_the_upstream_artifacts():
    step = OptimiseStep.__new__(OptimiseStep)
    step.name = "f1_opt"
    step.options = type("O", (), {"search": type("S", (), {"surrogate": "rsm"})()})()
    assert step.upstream_steps() == ("rsm",)
    declared = step.declared_inputs({"rsm": "abc"}, extra=None)
    assert declared["upstream"] == {"rsm": "abc"} and declared["version"] == OptimiseStep.version
    assert declared["step"] == "optimise"
