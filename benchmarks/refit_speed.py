"""What one refit of a searching step costs besides its training (issue 16, session 9), on a campaign.

The optimise and pareto steps refit their ``surrogate`` step's surfaces on its data plus their own
simulations, with the hyper-parameters kept (:func:`workflows.steps.refit.refit_with_step`). This
times, on the surrogate step's stored surfaces and training data:
- ``rows``: the training rows read from the campaign (``training_data``) against their second read
  through :class:`workflows.steps.recording_context.RecordingContext` (kept from the first);
- ``set refit``: :meth:`SurfaceSet.refit` (its Kriging / KPLS trainings share SMT's training
  distances, :mod:`surrogates.kriging_distances`) against each surface refitted alone,
with the largest difference of their predictions at 500 random designs (must be 0: the same models).
CPU seconds of this process; report the machine's load (printed) with them.

    python benchmarks/refit_speed.py studies/police.yaml --results DIR [--step rsm] [--repeat 5]
"""

from __future__ import annotations

import argparse
import os
import sys
import time
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

from surrogates.persistence import load  # noqa: E402
from workflows.pipeline import Context, RunOptions  # noqa: E402
from workflows.steps.recording_context import RecordingContext  # noqa: E402
from workflows.steps.surrogate import training_data  # noqa: E402
from workflows.study import load_study  # noqa: E402


def cpu_ms(function, repeat: int) -> float:
    """Mean CPU milliseconds of ``function()`` over ``repeat`` calls."""
    start = time.process_time()
    for _ in range(repeat):
        function()
    return (time.process_time() - start) / repeat * 1e3


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("study")
    parser.add_argument("--repeat", type=int, default=5, help="calls per measured figure")
    parser.add_argument("--results", required=True)
    parser.add_argument("--step", default="rsm")
    args = parser.parse_args()
    study = load_study(args.study)
    with Context(study, args.results, RunOptions(jobs=1, quiet=True, progress=False)) as ctx:
        surfaces = load(Path(ctx.artifact_dir(args.step)) / "surfaces")
        data = tuple(study.step(args.step).options.data)
        outputs = tuple(surfaces.methods)
        X, Y, _ = training_data(ctx, data, outputs)
        load_avg = os.getloadavg()[0]
        print(f"load average {load_avg:.1f} on {os.cpu_count()} cores; {len(X)} x {X.shape[1]} data")
        kept = RecordingContext(ctx, "benchmark")
        training_data(kept, data, outputs)
        store = cpu_ms(lambda: training_data(ctx, data, outputs), args.repeat)
        again = cpu_ms(lambda: training_data(kept, data, outputs), args.repeat)
        print(f"rows: from the store {store:.1f} ms, kept {again:.1f} ms per read")
        together = cpu_ms(lambda: surfaces.refit(X, Y), args.repeat)
        alone = cpu_ms(lambda: {n: s.refit(X, Y[n]) for n, s in surfaces.surfaces_.items()}, args.repeat)
        print(f"set refit: {together:.1f} ms, each surface alone {alone:.1f} ms ({together / alone:.2f}x)")
        rng = np.random.default_rng(0)
        probe = surfaces.lower + rng.random((500, X.shape[1])) * (surfaces.upper - surfaces.lower)
        refitted = surfaces.refit(X, Y)
        worst = max(
            float(np.max(np.abs(refitted.surfaces_[n].predict(probe) - s.refit(X, Y[n]).predict(probe))))
            for n, s in surfaces.surfaces_.items()
        )
        print(f"largest prediction difference, set refit against each alone: {worst:g} (must be 0)")


if __name__ == "__main__":
    main()
