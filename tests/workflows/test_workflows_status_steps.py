"""`study status` marks a step that ran but simulated nothing (a surrogate fit) as run, and a step that
has not run yet as not run."""

from __future__ import annotations

import json
import textwrap

from tests.study_texts import branin_study_text
from workflows.cli import main

STUDY = branin_study_text('status-steps', """\
  - {name: doe, step: doe, samples: 12, seed: 3}
  - {name: rsm, step: surrogate, data: doe, method: rbf}
""")


def test_status_reports_steps_without_simulations(tmp_path, capsys):
    study = tmp_path / "study.yaml"
    study.write_text(textwrap.dedent(STUDY), encoding="utf-8")
    results = tmp_path / "results"
    results.mkdir()                     # an empty campaign folder: every step "not run"
    assert main(["status", str(study), "--results", str(results), "--json"]) == 0
    before = json.loads(capsys.readouterr().out)
    assert not before["steps"]["doe"]["run"] and not before["steps"]["rsm"]["run"]
    assert main(["run", str(study), "--results", str(results), "--jobs", "1", "--no-progress"]) == 0
    capsys.readouterr()
    assert main(["status", str(study), "--results", str(results), "--json"]) == 0
    after = json.loads(capsys.readouterr().out)
    assert after["steps"]["doe"]["run"] and after["steps"]["doe"]["ok"] == 13  # 12 samples + baseline
    assert after["steps"]["rsm"]["run"] and after["steps"]["rsm"]["requested"] == 0
