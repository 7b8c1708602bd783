"""The `study` subcommands end to end (in-process): simulate, run, status, export."""

from __future__ import annotations

import json
import math

import pandas as pd
import pytest

from workflows.cli import main


def branin(x1: float, x2: float) -> float:
    b, c, t = 5.1 / (4 * math.pi**2), 5 / math.pi, 1 / (8 * math.pi)
    return (x2 - b * x1**2 + c * x1 - 6) ** 2 + 10 * (1 - t) * math.cos(x1) + 10


def test_simulate_baseline_and_set(branin_study, capsys):
    assert main(["simulate", str(branin_study), "--json"]) == 0
    out = json.loads(capsys.readouterr().out)
    assert out["f"] == pytest.approx(branin(0.0, 5.0)) and out["feasible"] == 1.0
    assert (
        main(["simulate", str(branin_study), "--json", "--set", "x1=3.141592653589793", "--set", "x2=2.275"])
        == 0
    )
    assert json.loads(capsys.readouterr().out)["f"] == pytest.approx(0.397887, abs=1e-6)


@pytest.mark.parametrize(
    "assignment, words",
    [
        ("x9=1", "--set x9"),
        ("x1=100", "within the bounds"),
        ("x1", "NAME=VALUE"),
        ("x1=abc", "a finite number"),
    ],
)
def test_simulate_bad_set(branin_study, capsys, assignment, words):
    assert main(["simulate", str(branin_study), "--set", assignment]) == 2
    err = capsys.readouterr().err
    assert words in err and len(err.strip().splitlines()) == 1


def test_run_status_export(branin_study, tmp_path, capsys):
    results = tmp_path / "campaign"
    assert main(["status", str(branin_study), "--results", str(results), "--json"]) == 2  # no such folder
    capsys.readouterr()
    results.mkdir()
    assert main(["status", str(branin_study), "--results", str(results), "--json"]) == 0
    before = json.loads(capsys.readouterr().out)
    assert before["steps"]["doe"]["run"] is False and before["total"]["ok"] == 0
    assert main(["export", str(branin_study), "--results", str(results)]) == 2  # nothing to export yet
    capsys.readouterr()

    assert main(["run", str(branin_study), "--jobs", "1", "--samples", "8", "--results", str(results)]) == 0
    assert "9 ok" in capsys.readouterr().out
    assert main(["status", str(branin_study), "--results", str(results), "--json"]) == 0
    status = json.loads(capsys.readouterr().out)
    assert status["total"] == {"requested": 9, "ok": 9, "infeasible": 0, "failed": 0, "pending": 0}
    assert status["steps"]["doe"]["ok"] == 9 and status["steps"]["doe"]["pending"] == 0
    assert main(["status", str(branin_study), "--results", str(results)]) == 0
    assert "doe" in capsys.readouterr().out

    for fmt in ("csv", "parquet"):
        assert main(["export", str(branin_study), "--results", str(results), "--format", fmt]) == 0
        capsys.readouterr()
        path = results / f"evaluations.{fmt}"
        table = pd.read_csv(path) if fmt == "csv" else pd.read_parquet(path)
        assert len(table) == 9 and list(table.columns[:6]) == ["key", "status", "step", "x1", "x2", "f"]
        for _, row in table.iterrows():
            assert row["f"] == pytest.approx(branin(row["x1"], row["x2"]))
            assert row["input.x1"] == row["x1"]
    assert main(["export", str(branin_study), "--results", str(results), "--format", "xlsx"]) == 2
    summary = json.loads((results / "summary.json").read_text())
    assert summary["steps"]["doe"]["requested"] == 9 and summary["steps"]["doe"]["samples"] == 8
