"""Careless command lines of the read-side commands (a hostile-input pass over `study status`,
`report`, `export`, `schema`): a mistyped campaign folder, a store or summary that is a folder, a
summary another study wrote, outputs behind a loop of symbolic links or on a kernel file system.
Each is one line, exit 2, no traceback, nothing written or lost."""

from __future__ import annotations

import json

import pytest

from tests.one_line_errors import assert_one_line_error as _one_line_error
from tests.workflows.test_workflows_cli_guards import TINY
from workflows.cli import main


def test_status_of_a_missing_campaign_folder_is_bad_input(tmp_path, write_study, capsys):
    path = write_study(TINY)
    missing = tmp_path / "no-such-campaign"
    _one_line_error(capsys, main(["status", str(path), "--results", str(missing)]), "--results",
                    "an existing campaign folder", "no-such-campaign")
    _one_line_error(capsys, main(["status", str(path), "--results", str(missing), "--json"]), "--results")
    assert not missing.exists()


def test_status_with_a_store_that_is_a_folder(tmp_path, write_study, capsys):
    path = write_study(TINY)
    (tmp_path / "r" / "campaign.sqlite").mkdir(parents=True)
    _one_line_error(capsys, main(["status", str(path), "--results", str(tmp_path / "r")]),
                    "campaign.sqlite", "a folder")


@pytest.mark.parametrize("command", ["status", "report"])
def test_a_summary_written_by_another_study_is_refused(tmp_path, write_study, capsys, command):
    path = write_study(TINY)
    folder = tmp_path / "r"
    folder.mkdir()
    summary = {"study": "another-study", "steps": {"doe": {"kind": "doe", "evaluations": 3}}}
    (folder / "summary.json").write_text(json.dumps(summary), encoding="utf-8")
    extra = ["--out", str(tmp_path / "report"), "--quiet"] if command == "report" else []
    code = main([command, str(path), "--results", str(folder), *extra])
    _one_line_error(capsys, code, "summary.json", "'tiny'", "another-study")
    assert json.loads((folder / "summary.json").read_text(encoding="utf-8")) == summary
    assert not (tmp_path / "report").exists() or not any((tmp_path / "report").iterdir())   # no report


def _outputs(tmp_path):
    loop = tmp_path / "loop"
    loop.mkdir()
    (loop / "a").symlink_to(loop / "b")
    (loop / "b").symlink_to(loop / "a")
    dangling = tmp_path / "dangling.csv"
    dangling.symlink_to(tmp_path / "nowhere" / "target.csv")
    return [(loop / "a", "broken symbolic link"), (dangling, "broken symbolic link"),
            ("/proc/rotorstudy-output.csv", "a writable file")]


def test_export_and_schema_outputs_that_cannot_be_written(tmp_path, write_study, capsys):
    path = write_study(TINY)
    results = tmp_path / "r"
    assert main(["run", str(path), "--jobs", "1", "--results", str(results), "--no-progress"]) == 0
    capsys.readouterr()
    for target, words in _outputs(tmp_path):
        code = main(["export", str(path), "--results", str(results), "--output", str(target)])
        _one_line_error(capsys, code, "--output", words)
        _one_line_error(capsys, main(["schema", "--output", str(target)]), "--output", words)
    assert not (tmp_path / "nowhere").exists()       # the dangling link's target was not made
    written = tmp_path / "schema.json"                   # a good path still works
    assert main(["schema", "--output", str(written)]) == 0
    assert json.loads(written.read_text(encoding="utf-8"))
