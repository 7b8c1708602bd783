"""How the tests check bad input (DEVELOPERS.md, "Bad input"): exit 2 and exactly one line on stderr,
``study: error: ...``, with no traceback, naming what it must (the file, the key, what was expected)."""

from __future__ import annotations

from pathlib import Path

from workflows.cli import main


def assert_one_line_error(capsys, code: int, *words: str) -> str:
    """The captured stderr of a command that returned ``code``: exit 2, one line holding every word."""
    err = capsys.readouterr().err.strip()
    assert code == 2, err
    assert err.count("\n") == 0 and "Traceback" not in err and err.startswith("study: error: "), err
    for word in words:
        assert word in err, err
    return err


def run_fails_with(tmp_path: Path, capsys, text: str, *words: str) -> str:
    """``study run`` of the study ``text`` (written to ``tmp_path/study.yaml``): the one-line error,
    naming that file and every word of ``words``."""
    path = tmp_path / "study.yaml"
    path.write_text(text, encoding="utf-8")
    code = main(["run", str(path), "--results", str(tmp_path / "r")])
    return assert_one_line_error(capsys, code, str(path), *words)
