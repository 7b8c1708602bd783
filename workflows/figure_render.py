"""PNG and SVG bytes of matplotlib figures, rendered here or, deferred, on the study's workers (issue 16).

A report's figures cost most of its time (the DOE scatter matrix of a 14-output police campaign alone
is 64 panels, drawn five times: layout, PNG bounding box and render, SVG bounding box and render).
Inside :func:`deferred`, :func:`render` pickles the figure (matplotlib's own figure pickling) instead of
drawing it and returns empty bytes; when the block ends, every pickled figure is drawn by one call of
the given runner (the study's evaluator workers, ``StepContext.map_tasks``) and the bytes are set on the
objects :func:`render` returned. The PNG is the same to the byte as a figure drawn in this process
(tested); the SVG differs only in matplotlib's random ids unless ``svg.hashsalt`` is set. A figure that
cannot be pickled is drawn here at once; a runner that fails draws the pickled figures here.

This module imports only matplotlib, so that a worker unpickling a task loads nothing else.
"""

from __future__ import annotations

import io
import pickle
from collections.abc import Callable, Iterator
from contextlib import contextmanager
from typing import Any

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

DPI = 130  # sharp enough on paper (A4 text width ~ 6.7 in -> ~ 870 px across), moderate page size
Runner = Callable[[Callable[[Any], Any], list[Any]], list[Any]]


def figure_bytes(fig: plt.Figure) -> tuple[bytes, bytes]:
    """``fig`` drawn to PNG (at :data:`DPI`) and SVG (text kept as text), both with tight bounds."""
    png, svg = io.BytesIO(), io.BytesIO()
    fig.savefig(png, format="png", dpi=DPI, bbox_inches="tight")
    with plt.rc_context({"svg.fonttype": "none"}):  # text stays text: searchable, editable in a paper
        fig.savefig(svg, format="svg", bbox_inches="tight", metadata={"Date": None})
    return png.getvalue(), svg.getvalue()


def render_pickled(pickled: bytes) -> tuple[bytes, bytes]:
    """A worker task: the pickled figure drawn to (PNG, SVG) bytes, then closed."""
    fig = pickle.loads(pickled)
    try:
        return figure_bytes(fig)
    finally:
        plt.close(fig)


class _Deferred:
    """The figures pickled inside one :func:`deferred` block: (target, pickled figure)."""

    def __init__(self) -> None:
        self.pending: list[tuple[Any, bytes]] = []


_active: list[_Deferred] = []


def render(fig: plt.Figure, make: Callable[[bytes, bytes], Any]) -> Any:
    """``make(png, svg)`` of ``fig`` (then closed): drawn now, or inside :func:`deferred` made with empty
    bytes that are set (attributes ``png`` and ``svg``) when the block ends."""
    if _active:
        try:
            pickled = pickle.dumps(fig)
        except Exception:  # noqa: BLE001 (an artist matplotlib cannot pickle: draw it here)
            pickled = None
        if pickled is not None:
            plt.close(fig)
            target = make(b"", b"")
            _active[-1].pending.append((target, pickled))
            return target
    try:
        return make(*figure_bytes(fig))
    finally:
        plt.close(fig)


@contextmanager
def deferred(runner: Runner | None, log: Callable[[str], None] | None = None) -> Iterator[None]:
    """Figures rendered inside the block are drawn at its end by ``runner(render_pickled, items)``
    (``None``: drawn at once, as outside the block)."""
    if runner is None:
        yield
        return
    block = _Deferred()
    _active.append(block)
    try:
        yield
    finally:
        _active.remove(block)
    if not block.pending:
        return
    items = [pickled for _target, pickled in block.pending]
    try:
        drawn = runner(render_pickled, items)
    except Exception as exc:  # noqa: BLE001 (a worker lost: the same figures, drawn here)
        if log is not None:
            log(f"report: figures drawn in this process ({type(exc).__name__}: {exc})")
        drawn = [render_pickled(p) for p in items]
    for (target, _pickled), (png, svg) in zip(block.pending, drawn, strict=True):
        object.__setattr__(target, "png", png)
        object.__setattr__(target, "svg", svg)
