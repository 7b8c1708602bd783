"""Timing a benchmark case on a shared machine: repeated runs of a function, wall clock and CPU time
(the CPU time is what the code itself costs where other processes compete for the cores; the best run
is the code's own cost, the median a typical one). Imported by the scripts of this folder, which run
from it (``python benchmarks/NAME.py``)."""

from __future__ import annotations

import time
from collections.abc import Callable

import numpy as np


def _once(function: Callable[[], object]) -> tuple[float, float]:
    wall, cpu = time.perf_counter(), time.process_time()
    function()
    return time.perf_counter() - wall, time.process_time() - cpu


def runs(function: Callable[[], object], repeats: int) -> tuple[list[float], list[float]]:
    """(wall, CPU) seconds of each of ``repeats`` calls of ``function()``."""
    pairs = [_once(function) for _ in range(repeats)]
    return [w for w, _ in pairs], [c for _, c in pairs]


def best_of(function: Callable[[], object], repeats: int) -> float:
    """The least wall-clock seconds of ``repeats`` calls of ``function()``."""
    return min(runs(function, repeats)[0])


def median_wall_cpu(function: Callable[[], object], repeats: int) -> tuple[float, float]:
    """Median wall-clock and median CPU seconds of ``repeats`` calls of ``function()``."""
    wall, cpu = runs(function, repeats)
    return float(np.median(wall)), float(np.median(cpu))
