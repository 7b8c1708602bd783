"""Kriging / KPLS prediction cost per design (issue 16): SMT's ``predict_values`` against the surface's
batch predictor (:mod:`surrogates.kriging_predictor`), CPU microseconds per design for batches of
1, 15 (an SLSQP difference batch), 75 (an SAE generation) and 300 designs, and their largest
relative difference.

With ``--surfaces STEM`` (a stored surrogate step, e.g. ``results/police/artifacts/rsm/surfaces``)
every Kriging output of it is timed; without, a KPLS (2 components) and a KRG surface of 601 x 14
random data at fixed correlation parameters (no hyper-parameter search). The load average is printed:
on a shared machine read the ratios.

    python benchmarks/kriging_predict_speed.py [--surfaces STEM]
"""

from __future__ import annotations

import argparse
import os
import sys
import time
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

from surrogates.kriging import KrigingSurface  # noqa: E402

BATCHES = (1, 15, 75, 300)


def synthetic() -> dict[str, KrigingSurface]:
    rng = np.random.default_rng(0)
    X = rng.random((601, 14))
    y = 250.0 + 30.0 * np.sin(3.0 * X[:, 0]) + 10.0 * X[:, 1] ** 2 + X @ np.linspace(1.0, 3.0, 14)
    return {
        "kpls": KrigingSurface(kind="KPLS", hyper_opt="NoOp", theta0=[0.05, 0.02], nugget=1e-6).fit(X, y),
        "krg": KrigingSurface(kind="KRG", hyper_opt="NoOp", theta0=list(np.linspace(0.01, 0.5, 14)),
                              nugget=1e-6).fit(X, y),
    }


def stored(stem: str) -> dict[str, KrigingSurface]:
    from surrogates.persistence import load

    surfaces = load(stem).surfaces_
    return {name: s for name, s in surfaces.items() if isinstance(s, KrigingSurface)}


def per_design_us(function, X: np.ndarray) -> float:
    reps = max(5, 1500 // len(X))
    start = time.process_time()
    for _ in range(reps):
        function(X)
    return (time.process_time() - start) / reps / len(X) * 1e6


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--surfaces", default=None, help="a stored surface set (stem of its .json/.npz)")
    args = parser.parse_args()
    print(f"load average {os.getloadavg()[0]:.1f} on {os.cpu_count()} cores")
    surfaces = stored(args.surfaces) if args.surfaces else synthetic()
    rng = np.random.default_rng(1)
    for name, s in surfaces.items():
        model = s.models_[0]
        cells = []
        for n in BATCHES:
            X = s.lower_ + rng.random((n, s.n_features_in_)) * (s.upper_ - s.lower_)
            u = (X - s.lower_) / (s.upper_ - s.lower_)
            smt = per_design_us(model.predict_values, u)
            batch = per_design_us(s.predict, X)
            exact = model.predict_values(u).ravel()
            rel = float(np.max(np.abs(s.predict(X) - exact)) / np.max(np.abs(exact)))
            cells.append(f"{n}: SMT {smt:.1f} / batch {batch:.1f} us ({smt / batch:.1f}x, rel {rel:.1e})")
        print(f"{name} ({s.kind}): " + "; ".join(cells))


if __name__ == "__main__":
    main()
