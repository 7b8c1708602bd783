"""Batch predictions of a stored surface set, the way the searches ask for them (issue 16, session 9).

For the outputs given (default: the police EPNL polish's pair, ``epnl_db`` and ``fuel_kg``) and batch
sizes of the searches (75, 150, 300), prints per batch the wall and CPU microseconds of
``SurfaceSet.predict_matrix`` with the RBF surfaces through scipy's interpolant (as before session 9)
and through :mod:`surrogates.rbf_predictor`, serial (``ROTORSTUDY_PREDICTION_THREADS=1``) and on two
threads, and checks that every variant gives the same predictions to the bit. The load average is
printed: on a shared machine read CPU seconds and the threaded wall time only when a core is free.

    python benchmarks/surface_threads_speed.py results/police/artifacts/rsm_front/surfaces [--outputs a b]
"""

from __future__ import annotations

import argparse
import os
import sys
import time
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

from surrogates import rbf_predictor  # noqa: E402
from surrogates.persistence import load  # noqa: E402


def _time(function, reps: int) -> tuple[float, float]:
    wall, cpu = time.perf_counter(), time.process_time()
    for _ in range(reps):
        function()
    return (time.perf_counter() - wall) / reps * 1e6, (time.process_time() - cpu) / reps * 1e6


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("stem", help="a stored surface set (STEM.json + STEM.npz)")
    parser.add_argument("--outputs", nargs="+", default=["epnl_db", "fuel_kg"])
    parser.add_argument("--reps", type=int, default=60)
    args = parser.parse_args()
    surfaces = load(args.stem)
    lower, upper = np.asarray(surfaces.lower, float), np.asarray(surfaces.upper, float)
    rng = np.random.default_rng(0)
    print(f"load average before: {os.getloadavg()}")
    exact_predict = rbf_predictor.predict
    for n in (75, 150, 300):
        X = lower + rng.random((n, lower.size)) * (upper - lower)
        rows, reference = [], None
        for label, threads, exact in (("scipy RBF, serial", "1", False), ("numpy RBF, serial", "1", True),
                                      ("numpy RBF, 2 threads", "2", True)):
            os.environ["ROTORSTUDY_PREDICTION_THREADS"] = threads
            rbf_predictor.predict = exact_predict if exact else (lambda model, x: model(x))
            try:
                values = surfaces.predict_matrix(X, args.outputs)
                wall, cpu = _time(lambda X=X: surfaces.predict_matrix(X, args.outputs), args.reps)
            finally:
                rbf_predictor.predict = exact_predict
            reference = values if reference is None else reference
            rows.append(f"  {label:22s} wall {wall:8.0f} us  cpu {cpu:8.0f} us  "
                        f"equal to the first: {bool(np.array_equal(values, reference))}")
        print(f"batch of {n} designs, outputs {args.outputs}:")
        print("\n".join(rows))
    print(f"load average after: {os.getloadavg()}")


if __name__ == "__main__":
    main()
