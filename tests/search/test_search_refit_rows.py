"""The training rows a refit reads through :class:`workflows.steps.recording_context.RecordingContext`
(issue 16, session 9: the DOE's rows were read from the campaign once per refit, 3.5 s of the police
optimise steps' ~50 s CPU). The rows are now read once per step and kept; the reference is the
campaign itself, read anew after every operation: the kept rows must equal it (same records, same
order) after simulations that add rows to the step, to another step, or finish a row another step
had requested."""

from __future__ import annotations

import numpy as np
import pytest

from workflows.campaign import Campaign
from workflows.design_space import DesignSpace
from workflows.steps.recording_context import RecordingContext
from workflows.steps.surrogate import training_data

SPACE = DesignSpace(names=("a", "b"), lower=np.zeros(2), upper=np.ones(2), baseline=np.full(2, 0.5),
                    units=("", ""), drives=((), ()), fixed={})


class StoreContext:
    """A step context on a real campaign store: ``evaluate`` requests the designs for ``step`` and
    'simulates' those not finished (pending, or failed: retried) as y = a + 2 b; ``records`` reads the
    store every time (the behaviour before the rows were kept)."""

    space = SPACE

    def __init__(self, campaign: Campaign):
        self.campaign = campaign
        self.reads = 0

    def records(self, *, status=None, step=None):
        self.reads += 1
        return self.campaign.records(status=status, step=step)

    def evaluate(self, X, *, step):
        items = [(f"k{a:.3f}-{b:.3f}", {"a": float(a), "b": float(b)}, {"a": float(a), "b": float(b)})
                 for a, b in np.atleast_2d(X)]
        self.campaign.request(step, items)
        statuses = self.campaign.statuses([k for k, _, _ in items])
        for key, design, _ in items:
            if statuses[key][0] in ("pending", "failed"):
                self.campaign.finish(key, status="ok", outputs={"y": design["a"] + 2.0 * design["b"]})
        return self.campaign.results(items)


@pytest.fixture
def store(tmp_path):
    with Campaign(tmp_path / "c") as campaign:
        ctx = StoreContext(campaign)
        ctx.evaluate(np.array([[0.1, 0.2], [0.3, 0.4], [0.5, 0.6]]), step="doe")
        items = [(f"kp{i}", {"a": 0.7 + 0.1 * i, "b": 0.1}, {"a": 0.7 + 0.1 * i, "b": 0.1}) for i in range(3)]
        items.append(("k0.200-0.900", {"a": 0.2, "b": 0.9}, {"a": 0.2, "b": 0.9}))
        campaign.request("doe", items)   # kp0, k0.200-0.900 stay pending, kp1 failed, kp2 infeasible
        campaign.finish("kp1", status="failed", outputs=None, error="boom")
        campaign.finish("kp2", status="infeasible", outputs={"y": 1.0})
        yield ctx


def same_as_store(rc: RecordingContext, inner: StoreContext, steps=("doe", "other")) -> None:
    for step in steps:
        for status in (None, "ok", "failed", "pending"):
            assert rc.records(status=status, step=step) == inner.campaign.records(status=status, step=step)
    X, Y, excluded = training_data(rc, steps, ("y",))
    X0, Y0, excluded0 = training_data(inner, steps, ("y",))
    np.testing.assert_array_equal(X, X0)
    np.testing.assert_array_equal(Y["y"], Y0["y"])
    assert excluded == excluded0


def test_kept_rows_equal_the_store_after_every_kind_of_simulation(store):
    inner = store
    rc = RecordingContext(inner, "opt")
    same_as_store(rc, inner)
    reads = inner.reads
    X, _, _ = training_data(rc, ("doe",), ("y",))
    assert inner.reads == reads                          # kept: no second read of the store
    assert X.tolist() == [[0.1, 0.2], [0.3, 0.4], [0.5, 0.6]]

    rc.evaluate(np.array([[0.9, 0.9]]), step="opt")      # a new row of the step only
    assert inner.reads == reads and len(rc.records(step="opt")) == 1
    same_as_store(rc, inner)

    rc.evaluate(np.array([[0.7, 0.1]]), step="opt")      # k0.700-0.100 is not kp0: a new key
    same_as_store(rc, inner)
    # the step simulates a design doe left pending (same key): doe's row is now ok
    assert [r.key for r in rc.records(status="pending", step="doe")] == ["kp0", "k0.200-0.900"]
    rc.evaluate(np.array([[0.2, 0.9]]), step="opt")
    assert [r.key for r in rc.records(status="pending", step="doe")] == ["kp0"]
    assert rc.records(status="ok", step="doe")[-1].outputs["y"] == pytest.approx(2.0)
    same_as_store(rc, inner)
    rc.evaluate(np.array([[0.25, 0.25]]), step="doe")    # a row added to another step through the context
    assert rc.records(step="doe")[-1].key == "k0.250-0.250"
    same_as_store(rc, inner)
    rc.evaluate(np.array([[0.3, 0.4]]), step="other")    # a stored doe design requested by another step
    same_as_store(rc, inner)


def test_a_failed_simulation_drops_every_kept_row(store):
    rc = RecordingContext(store, "opt")
    same_as_store(rc, store)

    def broken(X, *, step):
        store.campaign.finish("kp0", status="ok", outputs={"y": 3.0})   # committed before the error
        raise KeyboardInterrupt

    rc._ctx = type("Broken", (), {"evaluate": staticmethod(broken), "records": store.records,
                                  "space": SPACE, "campaign": store.campaign})()
    with pytest.raises(KeyboardInterrupt):
        rc.evaluate(np.array([[0.0, 0.0]]), step="opt")
    rc._ctx = store
    same_as_store(rc, store)
