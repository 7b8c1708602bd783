"""Report figures drawn on the study's workers (issue 16): the same PNG bytes as drawn here, one batch
for all figures of a report, and the figures still drawn when the workers fail or a figure cannot be
pickled."""

from __future__ import annotations

import numpy as np
import pytest

from workflows import figure_render
from workflows.evaluator import Evaluator
from workflows.report import figures


def _matrix() -> figures.Figure | None:
    """A small DOE scatter matrix (rasterized scatters, twin-axis histograms, shared columns)."""
    rng = np.random.default_rng(3)
    cols = {f"y{i}": rng.normal(size=40) * 10.0 ** i for i in range(2)}
    return figures.scatter_matrix(cols, {c: f"{c} [kg]" for c in cols}, "DOE")


@pytest.fixture(scope="module")
def pool():
    evaluator = Evaluator(None, jobs=2)
    yield evaluator
    evaluator.close()


def test_figures_drawn_on_the_workers_have_the_same_png(pool):
    here = _matrix()
    calls = []

    def runner(function, items):
        calls.append(len(items))
        return pool.map(function, items)

    with figure_render.deferred(runner):
        far = _matrix()
        other = _matrix()
        assert far.png == b"" and far.svg == b""   # drawn only when the block ends
    assert calls == [2]                             # one batch for the block's figures
    assert far.png == here.png and other.png == here.png
    assert far.svg.startswith(b"<?xml") and len(far.svg) == len(here.svg)


def test_a_failing_runner_draws_the_figures_here():
    here = _matrix()
    said = []

    def broken(function, items):
        raise RuntimeError("worker lost")

    with figure_render.deferred(broken, said.append):
        far = _matrix()
    assert far.png == here.png
    assert said and "worker lost" in said[0]


def test_a_figure_that_cannot_be_shipped_is_drawn_here():
    """A figure the pool cannot pickle (a lock in an artist, as a transport would meet it) fails the
    runner; every figure of the block is then drawn in this process, with the same bytes."""
    import pickle
    import threading

    here = _matrix()
    said = []

    def shipping(function, items):   # what a process pool does: each item through pickle
        return [function(pickle.loads(pickle.dumps(item))) for item in items]

    with figure_render.deferred(shipping, said.append):
        fine = _matrix()
        plt = figure_render.plt
        fig = plt.figure()
        fig.gca().plot([0, 1], [0, 1])
        fig.lock = threading.Lock()   # not picklable
        odd = figure_render.render(fig, lambda png, svg: figures.Figure("odd", "odd", png, svg, ""))
    assert fine.png == here.png
    assert odd.png.startswith(b"\x89PNG")
    assert said and "pickle" in said[0].lower()
