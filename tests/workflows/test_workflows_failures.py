"""Failures are failures: a model's NaN, infinity or missing declared output, ``sys.exit`` and a raised
``KeyboardInterrupt`` fail only their design, with the reason, are counted by ``study status`` and run
again with ``--retry-failed``; a real Ctrl-C (SIGINT) of the study stops it with what is finished kept."""

from __future__ import annotations

import json
import signal
import sqlite3
import subprocess
import sys
import time
from pathlib import Path

import pytest

from tests.study_texts import python_adapter, study_text
from workflows.campaign import Campaign
from workflows.cli import main
from workflows.pipeline import RunOptions, run_pipeline
from workflows.study import load_study

ROOT = Path(__file__).resolve().parents[2]

# one failure mode per band of a (the Latin hypercube puts one of 10 samples in each tenth)
MODEL = """
import math, sys, os

def evaluate(inputs):
    a, b = inputs["a"], inputs["b"]
    if os.path.exists(os.path.join(os.path.dirname(__file__), "fixed")):
        return {"f": a + b, "g": a - b}
    band = int(a * 10)
    if band == 0:
        return {"f": math.nan, "g": 1.0}
    if band == 1:
        return {"f": math.inf, "g": 1.0}
    if band == 2:
        return {"f": 1.0}                      # g left out
    if band == 3:
        sys.exit(3)
    if band == 4:
        raise KeyboardInterrupt
    return {"f": a + b, "g": a - b}
"""

STUDY = study_text("fail-test", python_adapter("model:evaluate", ["a", "b"], ["f", "g"]),
                   {"a": None, "b": None}, pipeline="  - {name: doe, step: doe, samples: 10, seed: 4}\n")

EXPECTED = {
    0: "'f' is nan",
    1: "'f' is inf",
    2: "'g' missing",
    3: "SystemExit: the model called sys.exit(3)",
    4: "KeyboardInterrupt: raised by the model",
}


@pytest.mark.parametrize("jobs", [1, 2])
def test_bad_outputs_exit_and_interrupt_fail_only_their_design(tmp_path, write_study, capsys, jobs):
    (tmp_path / "model.py").write_text(MODEL)
    path = write_study(STUDY)
    results = tmp_path / "r"
    code = main(["run", str(path), "--jobs", str(jobs), "--results", str(results), "--no-progress"])
    assert code == 0, capsys.readouterr().err
    with Campaign(results) as campaign:
        records = campaign.records(step="doe")
    assert len(records) == 11  # 10 samples and the baseline
    for r in records:
        band = int(r.design["a"] * 10)
        if band in EXPECTED:
            assert r.status == "failed" and EXPECTED[band] in r.error, (band, r.error)
        else:
            assert r.status == "ok" and r.outputs == pytest.approx(
                {"f": r.design["a"] + r.design["b"], "g": r.design["a"] - r.design["b"]}
            )
    failed = sum(int(r.design["a"] * 10) in EXPECTED for r in records)
    capsys.readouterr()
    assert main(["status", str(path), "--results", str(results), "--json"]) == 0
    status = json.loads(capsys.readouterr().out)
    assert status["total"]["failed"] == failed == 5  # one sample per band; the baseline a = 0.5 is fine
    assert status["total"]["ok"] == 11 - failed

    # the model is fixed: --retry-failed evaluates exactly the failed designs again
    (tmp_path / "fixed").write_text("")
    assert main(["run", str(path), "--jobs", str(jobs), "--results", str(results), "--no-progress"]) == 0
    with Campaign(results) as campaign:
        assert campaign.counts()["total"]["failed"] == failed  # no retry without the flag
    args = [
        "run",
        str(path),
        "--jobs",
        str(jobs),
        "--results",
        str(results),
        "--no-progress",
        "--retry-failed",
    ]
    assert main(args) == 0
    with Campaign(results) as campaign:
        records = campaign.records(step="doe")
    assert all(r.status == "ok" for r in records)
    assert sorted(r.extra["attempts"] for r in records) == [1] * (11 - failed) + [2] * failed


PROGRAM = """\
import json, sys
inputs = json.load(open(sys.argv[1]))
a = inputs["a"]
band = int(a * 10)
out = {"f": a, "g": 2 * a}
if band == 0:
    out["f"] = float("nan")                  # json writes NaN
elif band == 1:
    out["g"] = float("inf")                  # json writes Infinity
elif band == 2:
    del out["g"]
json.dump(out, open(sys.argv[2], "w"))
"""


def test_command_program_writing_nan_infinity_or_omitting_an_output_fails(tmp_path, write_study):
    (tmp_path / "prog.py").write_text(PROGRAM)
    path = write_study(f"""\
    name: cmd-fail
    adapter:
      name: command
      config:
        command: ["{sys.executable}", prog.py, "{{inputs}}", "{{outputs}}"]
        inputs: [a]
        outputs: [f, g]
        keep_workdir: never
    variables:
      a: {{bounds: [0, 1]}}
    pipeline:
      - {{name: doe, step: doe, samples: 10, seed: 2}}
    """)
    run_pipeline(load_study(path), tmp_path / "r", RunOptions(jobs=1, quiet=True))
    expected = {0: "'f' is nan", 1: "'g' is inf", 2: "'g' missing"}
    with Campaign(tmp_path / "r") as campaign:
        for r in campaign.records():
            band = int(r.design["a"] * 10)
            if band in expected:
                assert r.status == "failed" and "InvalidOutput" in r.error and expected[band] in r.error
            else:
                assert r.status == "ok" and r.outputs == pytest.approx(
                    {"f": r.design["a"], "g": 2 * r.design["a"]}
                )


SLOW_MODEL = """
import os, time

def evaluate(inputs):
    time.sleep(float(os.environ.get("SLOW_TEST_S", "0.15")))
    return {"f": inputs["a"]}
"""


@pytest.mark.parametrize("jobs, signum", [(1, signal.SIGINT), (2, signal.SIGINT), (1, signal.SIGTERM),
                                           (2, signal.SIGTERM)], ids=["1-INT", "2-INT", "1-TERM", "2-TERM"])
def test_ctrl_c_stops_the_run_and_keeps_what_is_finished(tmp_path, write_study, jobs, signum, monkeypatch):
    """SIGINT (Ctrl-C) and SIGTERM (``kill``, ``timeout``, a batch system) stop the run the same way:
    exit 128 + the signal's number, one line, finished rows kept, claims released."""
    (tmp_path / "slow.py").write_text(SLOW_MODEL)
    path = write_study(study_text("sigint-test", python_adapter("slow:evaluate", ["a"], ["f"]), {"a": None},
                                  pipeline="  - {name: doe, step: doe, samples: 60, seed: 1}\n"))
    results = tmp_path / "r"
    command = [sys.executable, "-m", "workflows", "run", str(path), "--jobs", str(jobs), "--results",
               str(results), "--no-progress"]  # fmt: skip
    process = subprocess.Popen(command, cwd=ROOT, stderr=subprocess.PIPE, text=True)
    db = results / "campaign.sqlite"
    deadline = time.monotonic() + 60
    done = 0
    while time.monotonic() < deadline and done < 5:
        time.sleep(0.1)
        if db.is_file():
            with sqlite3.connect(db) as con:
                try:
                    done = con.execute("SELECT COUNT(*) FROM evaluations WHERE status = 'ok'").fetchone()[0]
                except sqlite3.OperationalError:
                    done = 0
    assert done >= 5, "the run did not get going"
    process.send_signal(signum)
    _, err = process.communicate(timeout=30)
    assert process.returncode == 128 + signum, err
    assert "interrupted" in err and "Traceback" not in err
    with Campaign(results) as campaign:
        counts = campaign.counts()["total"]
        rows = campaign.records()
    assert counts["failed"] == 0  # the Ctrl-C was not taken for a model's failure
    assert 5 <= counts["ok"] < 61 and counts["ok"] + counts["pending"] == 61
    assert {r.status for r in rows} <= {"ok", "pending"}  # claims given back, not left "running"
    assert all(r.outputs["f"] == pytest.approx(r.design["a"]) for r in rows if r.status == "ok")
    # a new run finishes the rest without redoing any
    monkeypatch.setenv("SLOW_TEST_S", "0")
    run_pipeline(load_study(path), results, RunOptions(jobs=1, quiet=True))
    with Campaign(results) as campaign:
        assert campaign.counts()["total"]["ok"] == 61
        assert all(r.extra["attempts"] == 1 for r in campaign.records())


@pytest.mark.parametrize("flag", [float("nan"), 0.5, -1.0])
def test_a_feasible_flag_that_is_neither_1_nor_0_is_an_invalid_output(flag):
    """``feasible`` is 1 or 0 (docs/study-files.md); a NaN passed ``== 0`` and the finite check (which
    skips the flag) and the design was stored as ``ok``."""
    from simulators.adapter import Evaluation
    from workflows.evaluation_task import InvalidOutput, outputs_status

    assert outputs_status(Evaluation({"f": 1.0, "feasible": 1.0}), ["f", "feasible"])[0] == "ok"
    assert outputs_status(Evaluation({"feasible": 0.0}), ["f", "feasible"])[0] == "infeasible"
    with pytest.raises(InvalidOutput, match="'feasible' is"):
        outputs_status(Evaluation({"f": 1.0, "feasible": flag}), ["f", "feasible"])
