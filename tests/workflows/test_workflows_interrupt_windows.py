"""A Ctrl-C (SIGINT) or SIGTERM that lands in the run loop's bookkeeping (between a claim and its
record, between a finished outcome and its commit) leaves no row ``running`` and loses nothing
computed: the signal is raised right here, in this process, at the exact moment a loaded machine once
delivered it (a Ctrl-C test left a row ``running`` under load 10: the outcome had left the pool but was
not committed yet)."""

from __future__ import annotations

import signal

import pytest

from tests.study_texts import python_adapter, study_text
from workflows.campaign import Campaign
from workflows.pipeline import RunOptions, run_pipeline
from workflows.study import load_study

MODEL = """
def evaluate(inputs):
    return {"f": inputs["a"]}
"""


def _study(tmp_path, write_study):
    (tmp_path / "quick.py").write_text(MODEL)
    return write_study(study_text("window-test", python_adapter("quick:evaluate", ["a"], ["f"]), {"a": None},
                                  pipeline="  - {name: doe, step: doe, samples: 20, seed: 1}\n"))


def _statuses(results):
    with Campaign(results) as campaign:
        return [r.status for r in campaign.records()], campaign.counts()["total"]


@pytest.mark.parametrize("signum", [signal.SIGINT, signal.SIGTERM], ids=["INT", "TERM"])
def test_a_stop_just_before_an_outcome_is_committed_keeps_the_outcome(tmp_path, write_study, monkeypatch,
                                                                       signum):
    path = _study(tmp_path, write_study)
    finish = Campaign.finish
    calls = []

    def finish_after_a_stop(self, key, **kwargs):
        calls.append(key)
        if len(calls) == 3:
            signal.raise_signal(signum)      # the stop arrives as the third outcome is being committed
        return finish(self, key, **kwargs)

    monkeypatch.setattr(Campaign, "finish", finish_after_a_stop)
    with pytest.raises(KeyboardInterrupt):
        run_pipeline(load_study(path), tmp_path / "r", RunOptions(jobs=1, quiet=True))
    statuses, total = _statuses(tmp_path / "r")
    assert "running" not in statuses                 # no claim left behind
    assert total["ok"] == 3 and total["pending"] == 18   # the outcome in hand was committed, not lost


def test_a_stop_just_after_a_claim_gives_the_claimed_keys_back(tmp_path, write_study, monkeypatch):
    path = _study(tmp_path, write_study)
    claim = Campaign.claim

    def claim_then_stop(self, keys, **kwargs):
        taken = claim(self, keys, **kwargs)
        signal.raise_signal(signal.SIGINT)      # the keys are 'running' in the store, not yet recorded
        return taken

    monkeypatch.setattr(Campaign, "claim", claim_then_stop)
    with pytest.raises(KeyboardInterrupt):
        run_pipeline(load_study(path), tmp_path / "r", RunOptions(jobs=1, quiet=True))
    statuses, total = _statuses(tmp_path / "r")
    assert "running" not in statuses and total["pending"] == 21
    # a resume finishes every design, each simulated once
    monkeypatch.setattr(Campaign, "claim", claim)
    run_pipeline(load_study(path), tmp_path / "r", RunOptions(jobs=1, quiet=True))
    with Campaign(tmp_path / "r") as campaign:
        assert [r.status for r in campaign.records()] == ["ok"] * 21
        assert all(r.extra["attempts"] == 1 for r in campaign.records())
