"""PNG and SVG bytes of matplotlib figures, rendered here or, deferred, on the study's workers (issue 16).

A report's figures cost most of its time (the DOE scatter matrix of a 14-output police campaign alone
is 64 panels, drawn five times: layout, PNG bounding box and render, SVG bounding box and render).
Inside :func:`deferred`, :func:`render` keeps the laid-out figure instead of drawing it and returns
empty bytes; when the block ends, every kept figure is drawn by one call of the given runner (the
study's evaluator workers, ``StepContext.map_tasks``, which ship each figure to a worker by
matplotlib's own figure pickling) and the bytes are set on the objects :func:`render` returned. The PNG
is the same to the byte as a figure drawn in this process (tested); the SVG differs only in
matplotlib's random ids unless ``svg.hashsalt`` is set. A runner that fails (a worker lost, a figure
that cannot be shipped) draws the figures here. Nothing here unpickles: the pool's own transport does,
as for every evaluation task.

This module imports only matplotlib, so that a worker unpickling a task loads nothing else.
"""

from __future__ import annotations

import io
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


def render_figure(fig: plt.Figure) -> tuple[bytes, bytes]:
    """A worker task: the figure drawn to (PNG, SVG) bytes, then closed."""
    try:
        return figure_bytes(fig)
    finally:
        plt.close(fig)


class _Deferred:
    """The figures kept inside one :func:`deferred` block: (target, figure)."""

    def __init__(self) -> None:
        self.pending: list[tuple[Any, plt.Figure]] = []


_active: list[_Deferred] = []


def render(fig: plt.Figure, make: Callable[[bytes, bytes], Any]) -> Any:
    """``make(png, svg)`` of ``fig`` (then closed): drawn now, or inside :func:`deferred` made with empty
    bytes that are set (attributes ``png`` and ``svg``) when the block ends."""
    if _active:
        plt.close(fig)   # out of pyplot's registry; the Figure and its canvas stay alive, held here
        target = make(b"", b"")
        _active[-1].pending.append((target, fig))
        return target
    try:
        return make(*figure_bytes(fig))
    finally:
        plt.close(fig)


@contextmanager
def deferred(runner: Runner | None, log: Callable[[str], None] | None = None) -> Iterator[None]:
    """Figures rendered inside the block are drawn at its end by ``runner(render_figure, figures)``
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
    items = [fig for _target, fig in block.pending]
    try:
        drawn = runner(render_figure, items)
    except Exception as exc:  # noqa: BLE001 (a worker lost, a figure not shipped: the same figures, here)
        if log is not None:
            log(f"report: figures drawn in this process ({type(exc).__name__}: {exc})")
        drawn = [render_figure(fig) for fig in items]
    for (target, _fig), (png, svg) in zip(block.pending, drawn, strict=True):
        object.__setattr__(target, "png", png)
        object.__setattr__(target, "svg", svg)
