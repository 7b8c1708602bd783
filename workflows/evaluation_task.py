"""One evaluation task, as every process runs it: the adapter recipe a worker builds its adapter from,
the outcome it returns, the per-evaluation timeout, the check of the outputs, and the rules that make
every failure an outcome.

- Every process builds, checks and sets up the adapter once (:func:`simulators.registry.process_adapter`);
  the study process adopts the instance the study already checked.
- A task never raises: an exception, ``sys.exit``, a ``KeyboardInterrupt`` raised by the model, a timeout
  or a declared output that is missing or not finite becomes an :class:`Outcome` with status ``failed``
  and the reason. A real Ctrl-C (SIGINT) of the study is told apart from a model's ``KeyboardInterrupt``
  (:func:`sigint_guard`) and stops the run. Pool workers ignore SIGINT, die with the study and watch it
  (:mod:`simulators.process_ties`).
- The per-evaluation timeout interrupts the evaluation with ``SIGALRM`` where the task runs in a
  process's main thread (serial and loky workers, and the child process a dask worker runs each
  evaluation in when there is a timeout: :func:`workflows.dask_pool.evaluate_in_child`); elsewhere the
  evaluation runs in a helper thread that is abandoned at the deadline.
"""

from __future__ import annotations

import contextlib
import math
import os
import signal
import socket
import threading
import time
from collections.abc import Iterable, Iterator, Mapping
from dataclasses import dataclass, field
from functools import cached_property
from typing import Any

import numpy as np

from simulators import process_ties
from simulators.adapter import Adapter, Evaluation
from simulators.process_ties import init_worker
from simulators.registry import adapter_token, process_adapter


@dataclass(frozen=True)
class AdapterRecipe:
    """Everything a worker needs to build the adapter (picklable): registry name, configuration, the
    study file's folder and the study file, and the adapter identity (fingerprint included: a changed
    model is built afresh)."""

    name: str
    config: Mapping[str, Any]
    base_dir: str
    source: str | None = None
    identity: str = ""

    @cached_property
    def _token(self) -> str:
        return adapter_token(self.name, self.config, self.base_dir, self.source, self.identity)

    def token(self) -> str:
        return self._token

    def build(self, checked: Adapter | None = None) -> Adapter:
        """The adapter of this process (built, checked and set up on first use; ``checked``: an instance
        this process checked already, adopted instead of building another)."""
        return process_adapter(
            self.name, self.config, self.base_dir, self.source, self.identity, checked=checked
        )


@dataclass
class Outcome:
    """One finished evaluation, as a worker returns it."""

    key: str
    status: str
    outputs: dict[str, float] = field(default_factory=dict)
    series: dict[str, np.ndarray] = field(default_factory=dict)
    error: str | None = None
    reason: str | None = None
    wall_time_s: float = 0.0
    host: str = ""
    started_at: float = 0.0
    finished_at: float = 0.0


class EvaluationTimeout(Exception):
    """An evaluation ran past the per-evaluation timeout."""


class InvalidOutput(Exception):
    """A feasible evaluation left a declared output out or gave a value that is not a finite number."""


_HOST = socket.gethostname()
_DECLARED: dict[str, frozenset[str]] = {}  # recipe token -> declared outputs (adapter.outputs())


class _Interrupts:
    """``guarded``: a ``KeyboardInterrupt`` can be told apart: in a pool worker (SIGINT ignored) it is
    always the model's; in the study process under :func:`sigint_guard`, ``seen`` says a real SIGINT came."""

    guarded = False
    seen = False
    signum = signal.SIGINT  # the signal that stopped the run (SIGINT or SIGTERM)
    deferred = 0  # depth of deferred_interrupts() blocks
    held = False  # a signal came inside one: raised at its end


def sigint_guard() -> contextlib.AbstractContextManager[None]:
    """While active (main thread only), a SIGINT or a SIGTERM (``kill``, ``timeout``, a batch system's
    stop) sets :attr:`_Interrupts.seen` and raises ``KeyboardInterrupt``: the run stops the same way for
    both (finished rows kept, claimed ones released, the pool ended); a ``KeyboardInterrupt`` a model
    raises itself fails its design."""

    @contextlib.contextmanager
    def guard() -> Iterator[None]:
        if threading.current_thread() is not threading.main_thread():
            yield
            return

        def on_signal(signum, frame):
            _Interrupts.seen, _Interrupts.signum = True, signum
            if _Interrupts.deferred:
                _Interrupts.held = True
                return
            raise KeyboardInterrupt

        previous = {s: signal.signal(s, on_signal) for s in (signal.SIGINT, signal.SIGTERM)}
        was = _Interrupts.guarded
        _Interrupts.guarded, _Interrupts.seen, _Interrupts.held = True, False, False
        try:
            yield
        finally:
            for s, handler in previous.items():
                signal.signal(s, handler)
            _Interrupts.guarded = was

    return guard()


@contextlib.contextmanager
def deferred_interrupts() -> Iterator[None]:
    """A short piece of the run loop's bookkeeping that a stop must not split (claimed keys and the
    list that remembers them, a finished outcome and its commit): under :func:`sigint_guard`, a SIGINT
    or SIGTERM arriving inside is held and raised as ``KeyboardInterrupt`` at the block's end. Never
    around an evaluation or a wait (the stop must stay prompt)."""
    _Interrupts.deferred += 1
    try:
        yield
    finally:
        _Interrupts.deferred -= 1
    if _Interrupts.held and not _Interrupts.deferred:
        _Interrupts.held = False
        raise KeyboardInterrupt


def interrupted() -> bool:
    """Whether a real SIGINT or SIGTERM reached this process under :func:`sigint_guard`."""
    return _Interrupts.seen


def interrupt_exit_code() -> int:
    """128 + the number of the signal that stopped the run (130 for SIGINT, 143 for SIGTERM)."""
    return 128 + int(_Interrupts.signum if _Interrupts.seen else signal.SIGINT)


def _call_with_timeout(adapter: Adapter, inputs: Mapping[str, Any], timeout_s: float | None) -> Evaluation:
    if not timeout_s:
        return adapter.evaluate(inputs)
    in_main = threading.current_thread() is threading.main_thread()
    if in_main and hasattr(signal, "setitimer"):

        def on_alarm(signum, frame):
            raise EvaluationTimeout(f"evaluation exceeded the timeout of {timeout_s:g} s")

        previous = signal.signal(signal.SIGALRM, on_alarm)
        signal.setitimer(signal.ITIMER_REAL, timeout_s)
        try:
            return adapter.evaluate(inputs)
        finally:
            signal.setitimer(signal.ITIMER_REAL, 0.0)
            signal.signal(signal.SIGALRM, previous)
    box: dict[str, Any] = {}

    def target() -> None:
        try:
            box["value"] = adapter.evaluate(inputs)
        except BaseException as error:  # noqa: BLE001 - handed back to the caller below
            box["error"] = error

    thread = threading.Thread(target=target, daemon=True, name="rotorstudy-evaluation")
    thread.start()
    thread.join(timeout_s)
    if thread.is_alive():
        raise EvaluationTimeout(
            f"evaluation exceeded the timeout of {timeout_s:g} s (its thread was abandoned)"
        )
    if "error" in box:
        raise box["error"]
    return box["value"]


def outputs_status(
    evaluation: Evaluation, declared: Iterable[str]
) -> tuple[str, dict[str, float], str | None]:
    """(status, outputs, reason) of an evaluation: ``infeasible`` when ``feasible == 0``; otherwise
    every declared output (``feasible`` excepted: it defaults to 1) must be there and finite, or
    :class:`InvalidOutput` names the first that is not."""
    if not isinstance(evaluation, Evaluation):
        raise TypeError(f"adapter.evaluate must return an Evaluation, got {type(evaluation).__name__}")
    outputs = {str(name): float(value) for name, value in evaluation.outputs.items()}
    if outputs.get("feasible", 1.0) not in (0.0, 1.0):   # a NaN or 0.5 flag is no verdict: never "ok"
        raise InvalidOutput(f"output 'feasible' is {outputs['feasible']!r}, not 1 or 0")
    if outputs.get("feasible", 1.0) == 0.0:
        return "infeasible", outputs, evaluation.reason or "infeasible (no reason given)"
    for name in declared:
        if name == "feasible":
            continue
        if name not in outputs:
            raise InvalidOutput(f"declared output {name!r} missing from the result")
        if not math.isfinite(outputs[name]):
            raise InvalidOutput(f"declared output {name!r} is {outputs[name]!r}, not a finite number")
    return "ok", outputs, evaluation.reason


def _failure(error: BaseException) -> str:
    if isinstance(error, SystemExit):
        return f"SystemExit: the model called sys.exit({error.code!r})"
    if isinstance(error, KeyboardInterrupt):
        return "KeyboardInterrupt: raised by the model (not a Ctrl-C of the study)"
    return f"{type(error).__name__}: {error}"


def evaluate_task(
    recipe: AdapterRecipe, key: str, inputs: Mapping[str, Any], timeout_s: float | None = None
) -> Outcome:
    """Evaluate one design in this process; never raises (failures are outcomes), except on a real
    Ctrl-C of the study (see :func:`sigint_guard`)."""
    started = time.time()
    t0 = time.perf_counter()
    try:
        adapter = recipe.build()  # built once per process; not part of the evaluation's time
        declared = _DECLARED.get(recipe.token())
        if declared is None:
            declared = _DECLARED.setdefault(recipe.token(), frozenset(adapter.outputs()))
        started = time.time()
        t0 = time.perf_counter()
        evaluation = _call_with_timeout(adapter, inputs, timeout_s)
        status, outputs, reason = outputs_status(evaluation, declared)
        series = {k: np.asarray(v) for k, v in evaluation.series.items()}
        return Outcome(
            key, status, outputs, series, None, reason, time.perf_counter() - t0, _HOST, started, time.time()
        )
    except BaseException as error:  # noqa: BLE001 - a failed evaluation is a result, never a crash
        # signals are handled in the main thread only: elsewhere (a dask worker's task thread) a
        # KeyboardInterrupt is the model's own
        off_main = threading.current_thread() is not threading.main_thread()
        told_apart = _Interrupts.guarded or process_ties.IN_WORKER or off_main
        if isinstance(error, KeyboardInterrupt) and (not told_apart or _Interrupts.seen):
            raise  # the user's Ctrl-C: stop the run
        return Outcome(
            key,
            "failed",
            {},
            {},
            _failure(error),
            None,
            time.perf_counter() - t0,
            _HOST,
            started,
            time.time(),
        )


def _lost(key: str, message: str) -> Outcome:
    now = time.time()
    return Outcome(key, "failed", error=message, host=_HOST, started_at=now, finished_at=now)


def run_isolated(
    recipe: AdapterRecipe, key: str, inputs: Mapping[str, Any], timeout_s: float | None
) -> Outcome:
    """Evaluate one design in a fresh single-worker process pool (tied to this process): if the process
    dies (a crash in the simulator, the kernel's out-of-memory killer), the outcome is ``failed`` with
    that reason."""
    import multiprocessing
    from concurrent.futures import BrokenExecutor, ProcessPoolExecutor

    context = multiprocessing.get_context("spawn")
    with ProcessPoolExecutor(1, mp_context=context, initializer=init_worker, initargs=(os.getpid(),)) as pool:
        try:
            return pool.submit(evaluate_task, recipe, key, inputs, timeout_s).result()
        except BrokenExecutor as error:
            return _lost(key, f"worker process died: {type(error).__name__}: {error}")
