"""Bad study files: each kind exits with code 2 and one line on stderr naming the file, the key path
and what was expected (issue 2), before anything is simulated."""

from __future__ import annotations

import subprocess
import sys
from pathlib import Path

import pytest

from workflows.cli import main

GOOD = """\
name: bad-test
adapter:
  name: analytic
  config: {problem: branin}
variables:
  x1: {bounds: [-5, 10], baseline: 0}
  x2: {bounds: [0, 15], baseline: 5, drives: [x2]}
outputs:
  f: {units: "-", sense: minimise}
pipeline:
  - {name: doe, step: doe, method: lhs, samples: 5, seed: 1}
"""

# (label, text replacement applied to GOOD, key path expected in the message, words expected)
CASES = [
    ("unknown top-level key", ("outputs:", "outputz:"), "outputz", "one of the keys"),
    (
        "unknown variable key",
        ("baseline: 0}", "baseline: 0, bound: 3}"),
        "variables.x1.bound",
        "one of the keys",
    ),
    ("bounds reversed", ("[-5, 10]", "[10, -5]"), "variables.x1.bounds", "lower < upper"),
    ("bounds not numbers", ("[-5, 10]", "[low, 10]"), "variables.x1.bounds", "two finite numbers"),
    # hostile9: each bound finite but the width overflows: every design but the baseline was inf
    ("bounds of infinite width", ("[-5, 10]", "[-1.0e308, 1.0e308]"), "variables.x1.bounds", "finite width"),
    (
        "baseline outside bounds",
        ("baseline: 0}", "baseline: 11}"),
        "variables.x1.baseline",
        "within the bounds",
    ),
    (
        "tie to nothing",
        ("drives: [x2]", "drives: [x2, x9]"),
        "variables.x2.drives[1]",
        "an input of the adapter",
    ),
    ("input tied twice", ("drives: [x2]", "drives: [x1]"), "variables.x2.drives", "one variable only"),
    ("unknown adapter", ("name: analytic", "name: nastran"), "adapter.name", "one of the adapters"),
    # rotorcraft-mission is built now (mission branch): its check rejects the analytic configuration
    ("rotorcraft config", ("name: analytic", "name: rotorcraft-mission"), "adapter.config.problem",
     "one of the keys aircraft"),
    (
        "bad adapter config",
        ("problem: branin", "problem: bananas"),
        "adapter.config.problem",
        "one of branin",
    ),
    ("unknown step kind", ("step: doe", "step: frobnicate"), "pipeline.doe.step", "one of the step kinds"),
    ("step kind not text", ("step: doe", "step: [doe]"), "pipeline.doe.step", "one of the step kinds"),
    ("wrong option type", ("samples: 5", "samples: many"), "pipeline.doe.samples", "a positive integer"),
    ("unknown step option", ("seed: 1", "seed: 1, sed: 2"), "pipeline.doe.sed", "keys method, samples"),
    ("unknown output", ("  f: {units", "  g: {units"), "outputs.g", "an output of the adapter"),
    ("bad sense", ("sense: minimise", "sense: smaller"), "outputs.f.sense", "minimise, maximise"),
    ("missing variables", ("variables:", "variablez:"), "variablez", "one of the keys"),
    ("duplicate YAML key", ("  x2: {bounds", "  x1: {bounds"), "line 7, column 3", "duplicate key"),
    ("study name not a folder name", ("name: bad-test", "name: bad/test"), "name", "usable as a folder"),
]


def _run(argv: list[str], capsys) -> tuple[int, str, str]:
    code = main(argv)
    out, err = capsys.readouterr()
    return code, out, err


@pytest.mark.parametrize("label, change, key, words", CASES, ids=[c[0] for c in CASES])
def test_bad_study_exits_2_with_one_line(label, change, key, words, write_study, capsys):
    old, new = change
    assert old in GOOD, label
    path = write_study(GOOD.replace(old, new, 1))
    code, out, err = _run(["validate", str(path)], capsys)
    assert code == 2, (label, out, err)
    lines = err.strip().splitlines()
    assert len(lines) == 1, err
    assert str(path.resolve().name) in lines[0]
    assert f": {key}: " in lines[0], lines[0]
    assert words in lines[0], lines[0]


def test_missing_file(tmp_path, capsys):
    code, _, err = _run(["validate", str(tmp_path / "nope.yaml")], capsys)
    assert code == 2
    assert len(err.strip().splitlines()) == 1 and "nope.yaml" in err and "an existing study file" in err


def test_yaml_syntax_error(write_study, capsys):
    path = write_study(GOOD.replace("bounds: [-5, 10]", "bounds: [-5, 10"))
    code, _, err = _run(["validate", str(path)], capsys)
    assert code == 2
    assert len(err.strip().splitlines()) == 1 and "valid YAML" in err and "line 6" in err


def test_empty_file(write_study, capsys):
    code, _, err = _run(["validate", str(write_study(""))], capsys)
    assert code == 2 and "an empty file" in err


def test_yaml_tags_are_not_evaluated(write_study, capsys, tmp_path):
    marker = tmp_path / "pwned"
    path = write_study(
        GOOD.replace("name: bad-test", f"name: !!python/object/apply:os.system ['touch {marker}']")
    )
    code, _, err = _run(["validate", str(path)], capsys)
    assert code == 2 and "valid YAML" in err
    assert not marker.exists()


def test_duplicate_step_name(write_study, capsys):
    text = GOOD + "  - {name: doe, step: doe, samples: 3}\n"
    code, _, err = _run(["validate", str(write_study(text))], capsys)
    assert code == 2 and "pipeline.doe.name" in err and "used once" in err


def test_step_not_available_yet(write_study, capsys, monkeypatch):
    """A step kind of the thesis workflow that this version does not build is named as such."""
    import workflows.steps as steps

    built = dict(steps.step_classes())
    built.pop("surrogate", None)
    monkeypatch.setattr(steps, "step_classes", lambda: built)
    text = GOOD + "  - {name: rsm, step: surrogate, data: doe, method: rbf}\n"
    code, _, err = _run(["validate", str(write_study(text))], capsys)
    assert code == 2
    assert "pipeline.rsm.step" in err and "step 'surrogate' is not available in this version" in err


def test_fixed_input_driven_by_variable(write_study, capsys):
    text = GOOD.replace("outputs:", "fixed:\n  x1: 2.0\noutputs:")
    code, _, err = _run(["validate", str(write_study(text))], capsys)
    assert code == 2 and "fixed.x1" in err and "no design variable drives" in err


@pytest.mark.parametrize(
    "argv, option",
    [
        (["--jobs", "0"], "--jobs"),
        (["--samples", "x"], "--samples"),
        (["--backend", "mpi"], "--backend"),
        (["--timeout", "-1"], "--timeout"),
    ],
)
def test_bad_run_options(argv, option, write_study, capsys, tmp_path):
    path = write_study(GOOD)
    code, _, err = _run(["run", str(path), "--results", str(tmp_path / "r"), *argv], capsys)
    assert code == 2 and option in err and len(err.strip().splitlines()) == 1
    assert not (tmp_path / "r" / "campaign.sqlite").exists()


def test_console_script_exit_code_and_no_traceback(write_study):
    """The real process: exit status 2, one line, no traceback."""
    path = write_study(GOOD.replace("[-5, 10]", "[10, 10]"))
    done = subprocess.run(
        [sys.executable, "-m", "workflows", "validate", str(path)],
        capture_output=True,
        text=True,
        cwd=Path(__file__).resolve().parents[2],
        timeout=60,
    )
    assert done.returncode == 2
    assert done.stderr.strip().count("\n") == 0 and "Traceback" not in done.stderr
    assert "variables.x1.bounds" in done.stderr
