"""CPU seconds of every step of a study run in the main process (issue 16, session 9).

Runs ``study run ARGS...`` in this process and prints, when each step ends, its CPU seconds
(``time.process_time``: every thread of the main process, so the threaded surface predictions of
:mod:`surrogates.parallel_predict` count; the pool workers' simulations do not) beside its wall
seconds. On a shared machine wall times follow the load; CPU seconds and their ratios between two
runs of the same work are what to compare. With every simulation in the campaign store already (a
copy of a finished campaign with the optimise steps' artifacts removed, run ``--until`` the last of
them), the CPU seconds are the steps' cost besides their simulations.

    python benchmarks/step_cpu.py studies/police.yaml --results DIR --until epnl_opt --no-progress
"""

from __future__ import annotations

import os
import sys
import time
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

from workflows.cli import main  # noqa: E402
from workflows.steps import step_classes  # noqa: E402


def _timed(run):
    def wrapper(self, ctx):
        wall, cpu = time.perf_counter(), time.process_time()
        try:
            return run(self, ctx)
        finally:
            print(f"step_cpu: {self.name}: cpu {time.process_time() - cpu:.2f} s, "
                  f"wall {time.perf_counter() - wall:.2f} s, load {os.getloadavg()[0]:.1f}",
                  file=sys.stderr, flush=True)
    return wrapper


if __name__ == "__main__":
    for cls in set(step_classes().values()):
        if "run" in vars(cls):  # an inherited run is wrapped once, on its own class
            cls.run = _timed(cls.run)
    print(f"step_cpu: load average before {os.getloadavg()[0]:.1f} on {os.cpu_count()} cores",
          file=sys.stderr, flush=True)
    sys.exit(main(["run", *sys.argv[1:]]))
