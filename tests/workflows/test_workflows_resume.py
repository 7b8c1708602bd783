"""Resumable campaigns: a run killed with SIGKILL midway loses at most the evaluations in flight, and
the re-run evaluates only what is missing (adapter calls counted in a file); two processes sharing a
store split the work without evaluating any design twice (issue 2)."""

from __future__ import annotations

import json
import os
import signal
import sqlite3
import subprocess
import sys
import time
from collections import Counter
from pathlib import Path

import pytest

from workflows.campaign import Campaign
from workflows.pipeline import RunOptions, run_pipeline
from workflows.study import load_study

ROOT = Path(__file__).resolve().parents[2]

MODEL = """
import json, os, time

_waited = []


def wait_for_peer(path, timeout_s=60.0):
    # Once per process: sign in, then wait until another process has signed in too (or the timeout)
    with open(path, "a") as handle:
        handle.write(f"{os.getpid()}\\n")
    deadline = time.monotonic() + timeout_s
    while time.monotonic() < deadline:
        with open(path) as handle:
            if len(set(handle.read().split())) >= 2:
                break
        time.sleep(0.01)
    _waited.append(True)


def evaluate(inputs):
    if os.environ.get("FD_BARRIER") and not _waited:
        wait_for_peer(os.environ["FD_BARRIER"])
    time.sleep(float(os.environ.get("FD_SLEEP_S", "0")))
    f = sum(i * (inputs[f"x{i}"] - 0.5) ** 2 for i in range(1, 15))
    with open(os.environ["FD_COUNTER"], "a") as handle:   # one line per adapter call (O_APPEND)
        handle.write(f"{os.getpid()} {json.dumps(inputs, sort_keys=True)}\\n")
    return {"f": f}
"""


def study_text(samples: int) -> str:
    names = [f"x{i}" for i in range(1, 15)]
    variables = "\n".join(f"  {n}: {{bounds: [0, 1]}}" for n in names)
    return f"""\
name: resume-test
adapter:
  name: python
  config: {{function: counted:evaluate, inputs: [{", ".join(names)}], outputs: [f]}}
variables:
{variables}
pipeline:
  - {{name: doe, step: doe, method: lhs, samples: {samples}, criterion: maximin, seed: 11}}
"""


@pytest.fixture
def counted_study(tmp_path):
    (tmp_path / "counted.py").write_text(MODEL)

    def make(samples: int) -> Path:
        path = tmp_path / "study.yaml"
        path.write_text(study_text(samples))
        return path

    return make


def start(
    study: Path, results: Path, counter: Path, jobs: int, sleep_s: float, barrier: Path | None = None
) -> subprocess.Popen:
    env = {**os.environ, "FD_COUNTER": str(counter), "FD_SLEEP_S": str(sleep_s)}
    env.pop("FD_BARRIER", None)
    if barrier is not None:
        env["FD_BARRIER"] = str(barrier)
    return subprocess.Popen(
        [
            sys.executable,
            "-m",
            "workflows",
            "run",
            str(study),
            "--jobs",
            str(jobs),
            "--results",
            str(results),
            "--no-progress",
        ],
        cwd=ROOT,
        env=env,
        stdout=subprocess.PIPE,
        stderr=subprocess.PIPE,
        text=True,
        start_new_session=True,
    )


def ok_rows(results: Path) -> int:
    db = results / "campaign.sqlite"
    if not db.exists():
        return 0
    with sqlite3.connect(f"file:{db}?mode=ro", uri=True, timeout=10) as con:
        try:
            return con.execute("SELECT COUNT(*) FROM evaluations WHERE status = 'ok'").fetchone()[0]
        except sqlite3.OperationalError:
            return 0


def calls(counter: Path) -> Counter:
    """Adapter calls per design (inputs as JSON)."""
    lines = counter.read_text().splitlines() if counter.exists() else []
    return Counter(line.partition(" ")[2] for line in lines)


def calling_pids(counter: Path) -> set[str]:
    return {line.partition(" ")[0] for line in counter.read_text().splitlines()}


def expected_f(inputs: dict) -> float:
    return sum(i * (inputs[f"x{i}"] - 0.5) ** 2 for i in range(1, 15))


def test_sigkill_midway_then_resume(counted_study, tmp_path, monkeypatch):
    study = counted_study(200)
    results, counter = tmp_path / "killed", tmp_path / "calls.txt"
    process = start(study, results, counter, jobs=2, sleep_s=0.02)
    deadline = time.monotonic() + 90
    while ok_rows(results) < 60:
        assert process.poll() is None, process.communicate()
        assert time.monotonic() < deadline
        time.sleep(0.02)
    os.killpg(process.pid, signal.SIGKILL)
    process.wait()
    time.sleep(0.3)  # let orphaned pool workers notice
    with Campaign(results) as campaign:
        committed = {json.dumps(r.inputs, sort_keys=True) for r in campaign.records(status="ok")}
    assert 60 <= len(committed) < 201, "the kill must happen midway"
    before = calls(counter)

    rerun = start(study, results, counter, jobs=2, sleep_s=0.0)
    out, err = rerun.communicate(timeout=120)
    assert rerun.returncode == 0, err
    after = calls(counter)

    with Campaign(results) as campaign:
        records = campaign.records(step="doe")
        assert campaign.counts()["total"] == {
            "requested": 201,
            "ok": 201,
            "infeasible": 0,
            "failed": 0,
            "pending": 0,
        }
    assert len(records) == 201
    # nothing committed before the kill was evaluated again
    again = after - before
    assert not (set(again) & committed)
    # every design was called; the only repeats are evaluations that were in flight at the kill
    repeats = {k: n for k, n in after.items() if n > 1}
    repeated = sum(repeats.values()) - len(repeats)
    print(f"committed before the kill: {len(committed)}; adapter calls repeated after it: {repeated}")
    assert set(after) == {json.dumps(r.inputs, sort_keys=True) for r in records}
    assert sum(n - 1 for n in repeats.values()) <= 8  # in flight: at most one claim chunk (8 designs)
    summary = json.loads((results / "summary.json").read_text())["steps"]["doe"]
    assert summary["cached"] == len(committed) and summary["evaluated"] == 201 - len(committed)

    # identical to an uninterrupted run (and to the formula)
    monkeypatch.setenv("FD_COUNTER", str(tmp_path / "calls-ref.txt"))
    monkeypatch.setenv("FD_SLEEP_S", "0")
    run_pipeline(load_study(study), tmp_path / "reference", RunOptions(jobs=1, quiet=True))
    with Campaign(tmp_path / "reference") as campaign:
        reference = {r.key: r.outputs for r in campaign.records(step="doe")}
    assert {r.key: r.outputs for r in records} == reference
    for r in records:
        assert r.outputs["f"] == pytest.approx(expected_f(r.inputs), rel=1e-12)


def test_two_processes_share_a_store(counted_study, tmp_path):
    """Each process's first evaluation waits until the other one is evaluating too (a barrier file), so
    that both are in the campaign at once however slowly either starts; how the designs are split
    between them is left to the claims."""
    study = counted_study(100)
    results, counter = tmp_path / "shared", tmp_path / "calls.txt"
    barrier = tmp_path / "barrier.txt"
    first = start(study, results, counter, jobs=1, sleep_s=0.01, barrier=barrier)
    second = start(study, results, counter, jobs=1, sleep_s=0.01, barrier=barrier)
    for process in (first, second):
        out, err = process.communicate(timeout=120)
        assert process.returncode == 0, err
    made = calls(counter)
    assert len(made) == 101 and max(made.values()) == 1  # every design exactly once
    with Campaign(results) as campaign:
        assert campaign.counts()["total"]["ok"] == 101
    assert len(calling_pids(counter)) == 2, "both processes took a share of the work"
    assert json.loads((results / "summary.json").read_text())["steps"]["doe"]["requested"] == 101
