"""Careless --results folders. The commands that write a campaign's ``summary.json`` (``study run``,
``study sensitivity``) pointed at a folder that holds another study's campaign: one line, exit 2, the
other study's summary (its steps and its ``study select`` selections, simulated designs recorded
nowhere else) left as it was; before, ``run`` replaced it with its own and the selections were gone."""

from __future__ import annotations

import json

import pytest

from tests.one_line_errors import assert_one_line_error
from tests.workflows.test_workflows_cli_guards import TINY
from workflows.cli import main


@pytest.mark.parametrize("command", [["run", "--no-progress"], ["sensitivity", "--method", "sobol"]],
                         ids=["run", "sensitivity"])
def test_a_folder_of_another_study_is_not_overwritten(tmp_path, write_study, capsys, command):
    path = write_study(TINY.replace("pipeline:", "outputs:\n  f: {sense: minimise}\npipeline:")
                       + "  - {name: rsm, step: surrogate, data: doe, method: rbf}\n")
    folder = tmp_path / "r"
    folder.mkdir()
    summary = {"study": "another-study", "steps": {"doe": {"kind": "doe", "evaluations": 3}},
               "selections": {"fuel_kg+3%": {"kind": "select", "pareto_model": "front_model"}}}
    (folder / "summary.json").write_text(json.dumps(summary), encoding="utf-8")
    code = main([command[0], str(path), "--results", str(folder), *command[1:]])
    assert_one_line_error(capsys, code, "summary.json", "'tiny'", "another-study")
    assert json.loads((folder / "summary.json").read_text(encoding="utf-8")) == summary
    assert not (folder / "campaign.sqlite").exists()          # refused before anything ran

