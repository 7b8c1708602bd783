"""On a dask cluster a timed-out model really stops, and a model's own ``KeyboardInterrupt`` fails its
design with that reason (as on loky), while every other design's result is kept.

The models write a marker file when they get past their sleep: a model abandoned in a worker thread
(instead of stopped) writes it after the study has finished."""

from __future__ import annotations

import time

import distributed  # noqa: F401 - a test dependency: its absence fails loudly, never skips
import pytest

from tests.study_texts import python_adapter, study_text
from workflows.campaign import Campaign
from workflows.evaluator import local_cluster
from workflows.pipeline import RunOptions, run_pipeline
from workflows.study import load_study

SLEEP_S = 8.0
TIMEOUT_S = 1.0

# a > 0.55: sleeps SLEEP_S (a > 0.75: with SIGALRM blocked, so only a kill stops it); 0.3 < a < 0.4:
# raises KeyboardInterrupt if INTERRUPT; else f = a + b at once. 10 Latin-hypercube samples: one per
# tenth of a.
MODEL = """
import os, signal, time

def evaluate(inputs):
    a, b = inputs["a"], inputs["b"]
    if INTERRUPT and 0.3 < a < 0.4:
        raise KeyboardInterrupt
    if a > 0.55:
        if a > 0.75:
            signal.pthread_sigmask(signal.SIG_BLOCK, {signal.SIGALRM})  # deaf to the alarm
        time.sleep(SLEEP_S)
        open(os.path.join(os.path.dirname(__file__), "ran-on-%.6f" % a), "w").close()
    return {"f": a + b}
"""

STUDY = study_text("dask-stops", python_adapter("sleeper:evaluate", ["a", "b"], ["f"]),
                   {"a": None, "b": None}, pipeline="  - {name: doe, step: doe, samples: 10, seed: 4}\n")


def _run(folder, write_study, address, timeout_s, *, sleep_s: float, interrupt: bool):
    folder.mkdir()
    model = MODEL.replace("SLEEP_S", repr(sleep_s)).replace("INTERRUPT", repr(interrupt))
    (folder / "sleeper.py").write_text(model)
    path = write_study(STUDY, name=f"{folder.name}/study.yaml")
    options = RunOptions(jobs=2, backend=address, timeout_s=timeout_s, quiet=True)
    run_pipeline(load_study(path), folder / "r", options)
    with Campaign(folder / "r") as campaign:
        return campaign.records(step="doe")


def _interrupted(r) -> bool:
    return 0.3 < r.design["a"] < 0.4


def _check_quick(records) -> None:
    for r in records:
        if r.design["a"] <= 0.55 and not _interrupted(r):
            assert r.status == "ok", r.error
            assert r.outputs["f"] == pytest.approx(r.design["a"] + r.design["b"])


@pytest.mark.timeout(180)
def test_a_timed_out_model_stops_on_dask_and_the_other_results_stay(tmp_path, write_study):
    with local_cluster(2) as cluster:
        address = cluster.scheduler_address
        records = _run(tmp_path / "t", write_study, address, TIMEOUT_S, sleep_s=SLEEP_S, interrupt=False)
        slow = [r for r in records if r.design["a"] > 0.55]
        assert {r.design["a"] > 0.75 for r in slow} == {True, False}  # both kinds of slow model ran
        for r in slow:
            assert r.status == "failed" and "timeout of 1 s" in r.error, r.error
        _check_quick(records)
        # past the moment every slow model would have finished its sleep, had it been left running
        latest_start = max(r.extra["started_at"] for r in slow)
        time.sleep(max(0.0, latest_start + SLEEP_S + 2.0 - time.time()))
        assert not list(tmp_path.glob("t/ran-on-*")), "a timed-out model kept running"


@pytest.mark.timeout(120)
@pytest.mark.parametrize("timeout_s", [None, 30.0])  # in the dask worker's thread; in its child process
def test_a_models_keyboard_interrupt_on_dask_fails_its_design(tmp_path, write_study, timeout_s):
    with local_cluster(2) as cluster:
        address = cluster.scheduler_address
        workers = set(cluster.scheduler_info["workers"])
        records = _run(tmp_path / "k", write_study, address, timeout_s, sleep_s=0.0, interrupt=True)
        assert set(cluster.scheduler_info["workers"]) == workers  # no worker died of it
    _check_quick(records)
    assert all(r.status == "ok" for r in records if r.design["a"] > 0.55)
    (r,) = [r for r in records if _interrupted(r)]
    # the model's failure as loky reports it, not a dead worker or a KilledWorker run again alone
    assert r.status == "failed" and r.error.startswith("KeyboardInterrupt: raised by the model"), r.error
