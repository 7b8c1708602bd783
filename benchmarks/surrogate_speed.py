"""Where the time of a ``surrogate`` step goes (issue 16): per output and phase, on a campaign.

Reads the training data of a surrogate step from a campaign that already holds its DOE (run the study
once with ``study run STUDY --until doe --results DIR``), then times, per output:
- ``fit``: the surface fit (Kriging / KPLS: SMT's COBYLA hyper-parameter search, ``n_start`` starts);
- ``loo``: leave-one-out, closed form (RBF: Rippa 1999; Kriging: Dubrule 1983) on every point;
- ``loo_refits``: for Kriging, the former method (one SMT refit with fixed hyper-parameters per left-out
  point, 100 points by default), measured on ``--refits`` points and scaled to 100;
then the outputs' correlation matrix, and the whole fit serial against the study's parallel fit
(``--jobs``), with the largest relative difference of their predictions and LOO values (must be 0 or
at most 1e-12). Times are wall and CPU (process, and children for the parallel fit) seconds; report
the machine's load (printed) with them.

    python benchmarks/surrogate_speed.py studies/police.yaml --results DIR [--step rsm] [--jobs 2]
"""

from __future__ import annotations

import argparse
import os
import resource
import sys
import time
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

from surrogates.surface_set import make_surface  # noqa: E402
from workflows.pipeline import Context, RunOptions  # noqa: E402
from workflows.steps.surrogate import build_surfaces, correlation, training_data  # noqa: E402
from workflows.study import load_study  # noqa: E402


def clocks() -> tuple[float, float, float]:
    """(wall, this process's CPU, finished children's CPU) in seconds."""
    child = resource.getrusage(resource.RUSAGE_CHILDREN)
    return time.perf_counter(), time.process_time(), child.ru_utime + child.ru_stime


def since(start: tuple[float, float, float]) -> tuple[float, float, float]:
    return tuple(b - a for a, b in zip(start, clocks(), strict=True))  # type: ignore[return-value]


def old_loo_seconds(surface, X, y, points: int, total: int = 100) -> float:
    """CPU seconds of the former Kriging LOO (one NoOp refit per left-out point), scaled to ``total``."""
    start = time.process_time()
    for i in range(points):
        keep = np.arange(len(X)) != i
        surface.refit(X[keep], y[keep])
    return (time.process_time() - start) * total / points


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("study")
    parser.add_argument("--results", required=True)
    parser.add_argument("--step", default="rsm")
    parser.add_argument("--jobs", type=int, default=2)
    parser.add_argument("--refits", type=int, default=3, help="former-LOO refits measured per Kriging output")
    args = parser.parse_args()
    study = load_study(args.study)
    spec = next(s for s in study.pipeline if s.name == args.step)
    o = spec.options
    with Context(study, args.results, RunOptions(jobs=args.jobs)) as ctx:
        X, Y, _ = training_data(ctx, o.data, o.outputs)
        lower, upper = ctx.space.lower, ctx.space.upper
        load = os.getloadavg()[0]
        print(f"load average {load:.1f} on {os.cpu_count()} cores; {len(X)} x {X.shape[1]} data")
        surfaces = build_surfaces(o, lower, upper)
        print(f"{'output':16s} {'method':7s} {'fit s':>8s} {'loo s':>8s} {'old loo s (CPU)':>16s}")
        total_fit = total_loo = total_old = 0.0
        for name in o.outputs:
            method = surfaces.methods[name]
            surface = make_surface(method, dict((surfaces.options or {}).get(method) or {}), lower, upper)
            t = clocks()
            surface.fit(X, Y[name])
            fit = since(t)
            t = clocks()
            surface.loo_predictions()
            loo = since(t)
            old = old_loo_seconds(surface, X, Y[name], args.refits) if method != "rbf" else 0.0
            total_fit, total_loo, total_old = total_fit + fit[1], total_loo + loo[1], total_old + old
            print(f"{name:16s} {method:7s} {fit[0]:8.2f} {loo[0]:8.3f} {old:16.1f}   "
                  f"(CPU fit {fit[1]:.2f} s)")
        t = clocks()
        correlation(Y, o.strong_correlation)
        print(f"correlation: {since(t)[0]:.4f} s")
        print(f"CPU: fits {total_fit:.1f} s, closed-form LOO {total_loo:.2f} s, former LOO {total_old:.0f} s")
        compare_parallel(ctx, o, X, Y, args.jobs)


def compare_parallel(ctx, o, X, Y, jobs: int) -> None:
    """The step's fits and validation serial and through the evaluator's pool, timed and compared."""
    results = {}
    for label, runner in (("serial", None), (f"{jobs} workers", ctx.map_tasks)):
        surfaces = build_surfaces(o, ctx.space.lower, ctx.space.upper)
        t = clocks()
        fitted = surfaces.fit(X, Y, runner=runner)
        quality = fitted.validate()
        wall, cpu, _ = since(t)
        results[label] = (fitted, quality)
        print(f"whole fit + LOO, {label}: {wall:.1f} s wall, CPU {cpu:.1f} s in this process")
    (a, qa), (b, qb) = results.values()
    probe = ctx.space.lower + np.random.default_rng(0).random((500, X.shape[1])) * (
        ctx.space.upper - ctx.space.lower
    )
    worst = 0.0
    for name in o.outputs:
        pa, pb = a.surfaces_[name].predict(probe), b.surfaces_[name].predict(probe)
        worst = max(worst, float(np.max(np.abs(pa - pb) / np.maximum(np.abs(pa), 1e-300))))
        worst = max(worst, abs(qa[name].rms_rel_error_pct - qb[name].rms_rel_error_pct))
    print(f"largest relative difference serial / parallel (predictions, LOO RMS): {worst:.3g}")


if __name__ == "__main__":
    main()
