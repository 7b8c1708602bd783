"""Speed of Sobol' indices on response surfaces like the police study's (issue 17 target: <= 20 s on
2 cores for the police surfaces).

Surfaces fitted on a 600 x 14 random design of smooth stand-in outputs with the police study's methods
(``studies/police.yaml``, step ``rsm``): KPLS for fuel, CO2 and NOx, full Kriging for EPNL, cubic RBF
for the four recorded outputs. The Kriging correlation parameters are fixed (``hyper_opt: NoOp``): the
prediction cost, which is what is timed, does not depend on them, and a COBYLA search on 600 x 14 takes
minutes. Timed: the Saltelli sample (N = 8192: 131 072 points), the surface predictions and SALib's
analysis with 100 bootstrap resamples for all eight outputs, i.e. what ``method: sobol`` does.

With ``--surfaces results/police/artifacts/rsm/surfaces`` the police study's own fitted surfaces (the
600-sample ``rsm`` step of a finished police run) are timed instead, on the study's 14-variable box.

Run: /work/venv/bin/python benchmarks/sensitivity_speed.py [--samples N] [--surfaces STEM]
"""

from __future__ import annotations

import argparse
import os
import time

import numpy as np

from surrogates.batch_predict import BatchPredictor
from surrogates.surface_set import SurfaceSet
from workflows.sensitivity.sobol import sobol_indices

D = 14
METHODS = {"fuel_kg": "kpls", "co2_kg": "kpls", "nox_kg": "kpls", "epnl_db": "kriging",
           "mission_time_s": "rbf", "range_km": "rbf", "max_power_kW": "rbf", "fuel_iterations": "rbf"}


def stand_in(X: np.ndarray, k: int) -> np.ndarray:
    """A smooth 14-D output with a few dominant variables and couplings (different per ``k``)."""
    u = 2.0 * X - 1.0
    w = np.linspace(1.0, 0.05, D) ** (1 + k % 3)
    return 100.0 + 8.0 * (w * u**2).sum(1) + 3.0 * np.sin(3.0 * u[:, k % D]) + 2.0 * u[:, 0] * u[:, 1 + k % 5]


def stand_in_surfaces():
    rng = np.random.default_rng(0)
    lower, upper = np.zeros(D), np.ones(D)
    X = rng.random((600, D))
    Y = {name: stand_in(X, k) for k, name in enumerate(METHODS)}
    fixed = {"hyper_opt": "NoOp", "theta0": [1.0]}
    options = {"kriging": {**fixed, "theta0": [1.0] * D}, "kpls": fixed}
    t = time.perf_counter()
    surfaces = SurfaceSet(methods=METHODS, options=options, lower=lower, upper=upper).fit(X, Y)
    print(f"fit of 8 surfaces on 600 x 14 (fixed Kriging hyper-parameters): {time.perf_counter() - t:.1f} s")
    return surfaces, lower, upper


def police_surfaces(stem: str):
    from surrogates import persistence

    t = time.perf_counter()
    surfaces = persistence.load(stem)
    first = next(iter(surfaces.surfaces_.values()))
    print(f"loaded (refitted) {len(surfaces.surfaces_)} surfaces of {stem}: {time.perf_counter() - t:.1f} s")
    return surfaces, np.asarray(first.lower_, float), np.asarray(first.upper_, float)


def main() -> None:
    parser = argparse.ArgumentParser()
    parser.add_argument("--samples", type=int, default=8192, help="Saltelli N (power of 2)")
    parser.add_argument("--jobs", type=int, default=2, help="threads over outputs (default 2)")
    parser.add_argument("--surfaces", default=None, help="a saved surface set (artifacts/<step>/surfaces)")
    args = parser.parse_args()
    surfaces, lower, upper = police_surfaces(args.surfaces) if args.surfaces else stand_in_surfaces()
    outputs = tuple(n for n in surfaces.surfaces_ if n != "feasible")
    names = tuple(f"x{i}" for i in range(1, D + 1))
    t, cpu = time.perf_counter(), time.process_time()
    predict = BatchPredictor(surfaces, lower, upper, jobs=args.jobs)
    res = sobol_indices(predict, names, lower, upper, outputs=outputs, n_base=args.samples, jobs=args.jobs)
    elapsed, cpu = time.perf_counter() - t, time.process_time() - cpu
    print(f"Sobol' S1/ST with bootstrap, {len(outputs)} outputs, 14 variables, {res.n_evaluations} surface "
          f"evaluations each: {elapsed:.1f} s wall, {cpu:.1f} s CPU of this process (target <= 20 s)")
    t = time.perf_counter()
    predict(np.random.default_rng(1).random((res.n_evaluations, D)))
    print(f"  of which surface predictions (fast means; slow: {list(predict.slow)}; at round-off: "
          f"{list(predict.round_off)}): "
          f"{time.perf_counter() - t:.1f} s")
    t = time.perf_counter()
    surfaces.predict(np.random.default_rng(1).random((4096, D)))
    print(f"  the surfaces' own predict on 4096 points, for comparison: {time.perf_counter() - t:.1f} s")
    print(f"load average during the run: {os.getloadavg()[0]:.1f} (on {os.cpu_count()} cores)")


if __name__ == "__main__":
    main()
