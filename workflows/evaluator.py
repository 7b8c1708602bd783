"""The parallel evaluator: runs adapter evaluations on a joblib pool and streams each result back as it
finishes (``return_as="generator_unordered"``), so the caller can commit it to the campaign store at once.

- ``jobs == 1`` evaluates in this process (no pool); ``jobs > 1`` uses joblib's loky process pool;
  ``backend="dask://HOST:PORT"`` runs the same tasks (the same task function) on a dask.distributed
  cluster (client futures; see :meth:`Evaluator._run_on_dask` for why not joblib's dask backend).
- Each worker process builds (``check`` + ``setup``) the adapter once and reuses it for every task.
- A task never raises: an exception or a timeout becomes an :class:`Outcome` with status ``failed``
  and the error's type and message. The per-evaluation timeout interrupts the evaluation with
  ``SIGALRM`` where the task runs in a process's main thread (serial and loky workers); elsewhere (dask
  worker threads) the evaluation runs in a helper thread that is abandoned at the deadline.

On dask: the worker nanny sets ``MALLOC_TRIM_THRESHOLD_=65536`` in every worker, which was measured to
slow numpy-heavy tasks by about 30 %; :func:`local_cluster` clears that setting (and the variable in the
parent) before starting workers.
"""

from __future__ import annotations

import itertools
import os
import signal
import socket
import sys
import threading
import time
from collections.abc import Callable, Iterable, Iterator, Mapping, Sequence
from dataclasses import dataclass, field
from typing import Any

import numpy as np

from simulators.adapter import Adapter, Evaluation
from simulators.errors import InputError


@dataclass(frozen=True)
class AdapterRecipe:
    """Everything a worker needs to build the adapter (picklable): registry name, configuration, the
    study file's folder and the study file."""

    name: str
    config: Mapping[str, Any]
    base_dir: str
    source: str | None = None
    identity: str = ""  # the adapter identity (fingerprint included): a changed model is built afresh

    def token(self) -> str:
        import json

        return json.dumps([self.name, self.config, self.base_dir, self.identity], sort_keys=True, default=str)

    def build(self) -> Adapter:
        from pathlib import Path

        from workflows.study import make_adapter

        adapter = make_adapter(self.name, self.config, Path(self.base_dir), self.source)
        adapter.check()
        adapter.setup()
        return adapter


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


_HOST = socket.gethostname()
_ADAPTERS: dict[str, Adapter] = {}
_ADAPTERS_LOCK = threading.Lock()


def worker_adapter(recipe: AdapterRecipe) -> Adapter:
    """The adapter of this worker process, built on first use (once per process)."""
    token = recipe.token()
    adapter = _ADAPTERS.get(token)
    if adapter is None:
        with _ADAPTERS_LOCK:
            adapter = _ADAPTERS.get(token)
            if adapter is None:
                adapter = recipe.build()
                _ADAPTERS[token] = adapter
    return adapter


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


def _outputs_status(evaluation: Evaluation) -> tuple[str, dict[str, float], str | None]:
    if not isinstance(evaluation, Evaluation):
        raise TypeError(f"adapter.evaluate must return an Evaluation, got {type(evaluation).__name__}")
    outputs: dict[str, float] = {}
    for name, value in evaluation.outputs.items():
        outputs[str(name)] = float(value)
    feasible = outputs.get("feasible", 1.0)
    if feasible == 0.0:
        return "infeasible", outputs, evaluation.reason or "infeasible (no reason given)"
    return "ok", outputs, evaluation.reason


def evaluate_task(
    recipe: AdapterRecipe, key: str, inputs: Mapping[str, Any], timeout_s: float | None = None
) -> Outcome:
    """Evaluate one design on this worker; never raises (failures are outcomes)."""
    host = _HOST
    started = time.time()
    t0 = time.perf_counter()
    try:
        adapter = worker_adapter(recipe)  # built once per process; not part of the evaluation's time
        started = time.time()
        t0 = time.perf_counter()
        evaluation = _call_with_timeout(adapter, inputs, timeout_s)
        status, outputs, reason = _outputs_status(evaluation)
        series = {k: np.asarray(v) for k, v in evaluation.series.items()}
        return Outcome(
            key, status, outputs, series, None, reason, time.perf_counter() - t0, host, started, time.time()
        )
    except Exception as error:  # a failed evaluation is a result, never a crash of the campaign
        message = f"{type(error).__name__}: {error}"
        return Outcome(
            key, "failed", {}, {}, message, None, time.perf_counter() - t0, host, started, time.time()
        )


def _evaluate_batch(
    recipe: AdapterRecipe, tasks: Sequence[tuple[str, Mapping[str, Any]]], timeout_s: float | None
) -> list[Outcome]:
    return [evaluate_task(recipe, key, inputs, timeout_s) for key, inputs in tasks]


def parse_backend(text: str | None) -> str | None:
    """``None``/``loky`` -> ``None`` (local processes); ``dask://HOST:PORT`` -> ``tcp://HOST:PORT``.
    Anything else is an :class:`InputError` naming ``--backend``."""
    if text is None or text in ("", "loky"):
        return None
    if text.startswith("dask://"):
        address = text[len("dask://") :]
        host, _, port = address.rpartition(":")
        if host and port.isdigit():
            return f"tcp://{address}"
    raise InputError(None, "--backend", "loky or dask://HOST:PORT", got=text)


class Evaluator:
    """Runs evaluation tasks on the configured pool (see the module docstring).

    ``jobs``: worker processes (``1``: in this process); ``backend``: ``None`` or ``tcp://HOST:PORT`` of a
    dask scheduler; ``timeout_s``: per-evaluation timeout (``None``: none); ``batch``: tasks per pool job
    (``None``: one task per job, results stream back one by one)."""

    def __init__(
        self,
        recipe: AdapterRecipe,
        *,
        jobs: int = 2,
        backend: str | None = None,
        timeout_s: float | None = None,
        batch: int | None = None,
    ) -> None:
        self.recipe = recipe
        self.jobs = jobs
        self.backend = backend
        self.timeout_s = timeout_s
        self.batch = batch
        self._client = None

    def close(self) -> None:
        if self._client is not None:
            self._client.close()
            self._client = None

    def __enter__(self) -> Evaluator:
        return self

    def __exit__(self, *exc: Any) -> None:
        self.close()

    def _dask_client(self):
        if self._client is None:
            from distributed import Client

            try:
                self._client = Client(self.backend, timeout="20s")
            except (OSError, TimeoutError) as error:
                raise InputError(
                    None,
                    "--backend",
                    "the address of a reachable dask scheduler",
                    got=f"{self.backend} ({type(error).__name__})",
                ) from None
        return self._client

    def run(self, tasks: Iterable[tuple[str, Mapping[str, Any]]]) -> Iterator[Outcome]:
        """Evaluate ``(key, inputs)`` tasks; yields each outcome as soon as it is finished.

        ``tasks`` may be a lazy iterator: the pool pulls from it only as workers free up (at most two
        tasks per worker ahead), and it may be advanced from a joblib callback thread. With ``jobs > 1``
        even a single task runs in a worker (isolated from this process, adapter already set up)."""
        tasks = iter(tasks)
        head = list(itertools.islice(tasks, 1))
        if not head:
            return
        if self.backend is None and self.jobs <= 1:
            for key, inputs in itertools.chain(head, tasks):
                yield evaluate_task(self.recipe, key, inputs, self.timeout_s)
            return
        if self.backend is not None:
            yield from self._run_on_dask(_batches(itertools.chain(head, tasks), self.batch or 1))
            return
        from joblib import Parallel, delayed

        job = delayed(_evaluate_batch)
        calls = (
            job(self.recipe, b, self.timeout_s)
            for b in _batches(itertools.chain(head, tasks), self.batch or 1)
        )
        parallel = Parallel(
            n_jobs=self.jobs, return_as="generator_unordered", batch_size=1, pre_dispatch="2*n_jobs"
        )
        for outcomes in parallel(calls):
            yield from outcomes

    def _run_on_dask(self, batches: Iterator[list[tuple[str, Mapping[str, Any]]]]) -> Iterator[Outcome]:
        """The same tasks on a dask.distributed cluster, at most four per worker in flight.

        Submitted with ``client.submit`` and collected with ``distributed.as_completed`` rather than
        through joblib's dask backend: in joblib 1.6 the ``generator_unordered`` mode never returns when a
        task's worker dies (joblib sets the error on its future but never calls the completion callback
        the generator waits for). A batch that kept killing workers (``KilledWorker``, which dask also
        reports for the healthy tasks that shared the dying worker) is run again design by design,
        each alone in a fresh local process (:func:`run_isolated`): the culprit fails, the others are
        results, and the campaign goes on."""
        from distributed import as_completed

        client = self._dask_client()
        window = 4 * max(1, len(client.scheduler_info().get("workers", {})))
        flying: dict[Any, tuple[list[tuple[str, Mapping[str, Any]]], int]] = {}
        done = as_completed()

        def submit(batch: list[tuple[str, Mapping[str, Any]]], attempt: int = 0) -> None:
            future = client.submit(_evaluate_batch, self.recipe, batch, self.timeout_s, pure=False)
            flying[future] = (batch, attempt)
            done.add(future)

        def submit_next() -> bool:
            batch = next(batches, None)
            if batch is not None:
                submit(batch)
            return batch is not None

        for _ in range(window):
            if not submit_next():
                break
        for future in done:
            batch, attempt = flying.pop(future)
            status = future.status
            if status == "finished":
                outcomes = future.result()
            elif status != "error" and attempt < 3:  # lost with its worker before it was gathered
                future.release()
                submit(batch, attempt + 1)
                continue
            elif type(future.exception()).__name__ == "KilledWorker":
                # dask blames every task a dying worker held (a one-thread worker holds two): run each
                # design of the batch alone in a fresh local process, so that only the culprit fails
                outcomes = []
                for key, inputs in batch:
                    outcome = run_isolated(self.recipe, key, inputs, self.timeout_s)
                    if outcome.status == "failed":
                        outcome.error = f"KilledWorker on the cluster; run alone: {outcome.error}"
                    outcomes.append(outcome)
            else:
                error = future.exception() if status == "error" else None
                now = time.time()
                message = (
                    f"worker process died: {type(error).__name__}: {error}"
                    if error
                    else (f"the result was lost with its worker {attempt + 1} times (status {status})")
                )
                outcomes = [
                    Outcome(k, "failed", error=message, started_at=now, finished_at=now) for k, _ in batch
                ]
            future.release()
            yield from outcomes
            submit_next()


def run_isolated(
    recipe: AdapterRecipe, key: str, inputs: Mapping[str, Any], timeout_s: float | None
) -> Outcome:
    """Evaluate one design in a fresh single-worker process pool: if the process dies (a crash in the
    simulator, the kernel's out-of-memory killer), the outcome is ``failed`` with that reason."""
    import multiprocessing
    from concurrent.futures import BrokenExecutor, ProcessPoolExecutor

    with ProcessPoolExecutor(max_workers=1, mp_context=multiprocessing.get_context("spawn")) as executor:
        try:
            return executor.submit(evaluate_task, recipe, key, inputs, timeout_s).result()
        except BrokenExecutor as error:
            now = time.time()
            message = f"worker process died: {type(error).__name__}: {error}"
            return Outcome(key, "failed", error=message, host=_HOST, started_at=now, finished_at=now)


def _batches(items: Iterator[Any], size: int) -> Iterator[list[Any]]:
    while True:
        batch = list(itertools.islice(items, size))
        if not batch:
            return
        yield batch


class Progress:
    """Progress on stderr: a tqdm bar (done / failed / remaining and tqdm's ETA) on a terminal; elsewhere
    (logs, CI), with ``log`` given, one line at most every ``log_every_s`` seconds with the same counts."""

    def __init__(
        self,
        total: int,
        *,
        label: str,
        enabled: bool | None = None,
        log: Callable[[str], None] | None = None,
        log_every_s: float = 30.0,
    ) -> None:
        from tqdm import tqdm

        self.done = 0
        self.failed = 0
        self.total = total
        self.label = label
        disable = (not sys.stderr.isatty()) if enabled is None else not enabled
        self._bar = tqdm(
            total=total,
            desc=label,
            unit="eval",
            file=sys.stderr,
            disable=disable,
            dynamic_ncols=True,
            mininterval=0.2,
        )
        self._log = log if disable and enabled is None else None
        self._every = log_every_s
        self._t0 = self._last = time.monotonic()

    def update(self, status: str) -> None:
        self.done += 1
        self.failed += status == "failed"
        self._bar.set_postfix(
            done=self.done, failed=self.failed, remaining=self.total - self.done, refresh=False
        )
        self._bar.update(1)
        now = time.monotonic()
        if self._log is not None and now - self._last >= self._every and self.done < self.total:
            self._last = now
            eta = (now - self._t0) / self.done * (self.total - self.done)
            self._log(
                f"{self.label}: {self.done} done, {self.failed} failed, {self.total - self.done} remaining, "
                f"ETA {time.strftime('%H:%M:%S', time.gmtime(eta))}"
            )

    def close(self) -> None:
        self._bar.close()


def clear_malloc_trim_setting() -> None:
    """Stop dask's nanny from setting ``MALLOC_TRIM_THRESHOLD_`` in workers (measured ~30 % slow-down
    of numpy-heavy tasks on this machine) and remove the variable from this process."""
    import dask

    environ = dict(dask.config.get("distributed.nanny.pre-spawn-environ", default={}) or {})
    environ.pop("MALLOC_TRIM_THRESHOLD_", None)
    dask.config.set({"distributed.nanny.pre-spawn-environ": environ})
    os.environ.pop("MALLOC_TRIM_THRESHOLD_", None)


def local_cluster(n_workers: int = 2, *, host: str = "127.0.0.1"):
    """Start a dask ``LocalCluster`` of single-threaded worker processes on ``host`` (call it under an
    ``if __name__ == "__main__":`` guard in scripts) with the malloc-trim setting cleared."""
    from distributed import LocalCluster

    clear_malloc_trim_setting()
    return LocalCluster(
        n_workers=n_workers,
        threads_per_worker=1,
        processes=True,
        host=host,
        dashboard_address=None,
        scheduler_port=0,
        # the scheduler's HTTP server (health routes; no dashboard) on a free port too: left to itself it
        # tries the fixed port 8787 first
        scheduler_kwargs={"dashboard": False, "dashboard_address": f"{host}:0"},
    )
