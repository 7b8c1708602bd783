"""Sobol' first-order and total sensitivity indices from Saltelli sampling, through SALib.

For outputs Y = f(X) with independent inputs X_i uniform on [lower_i, upper_i]:
S1_i = V[E(Y | X_i)] / V(Y) (the share of the variance due to X_i alone) and
ST_i = E[V(Y | X_~i)] / V(Y) (the share due to X_i with all its interactions)
(Sobol', Math. Comput. Simul. 55, 2001; Homma & Saltelli, Reliab. Eng. Syst. Saf. 52, 1996).

The sample is SALib's Saltelli extension of a scrambled Sobol' sequence (N (d + 2) points without the
second-order terms; Saltelli, Comput. Phys. Commun. 145, 2002; Saltelli et al., Comput. Phys. Commun.
181, 2010), the estimators and bootstrap confidence intervals are SALib's ``sobol.analyze``
(Jansen's estimator of ST, Saltelli 2010's of S1; ``num_resamples`` bootstrap resamples at
``conf_level``). The predictor is called once on the whole sample (vectorised), e.g. a fitted
response-surface set, so 10^5 evaluations take seconds.
"""

from __future__ import annotations

from collections.abc import Callable, Mapping, Sequence
from dataclasses import dataclass

import numpy as np

Predictor = Callable[[np.ndarray], Mapping[str, np.ndarray]]


@dataclass(frozen=True)
class IndexTable:
    """Sensitivity indices as (outputs, variables) arrays: rows in ``outputs`` order, columns in the
    variables' ``names`` order (the common part of the Sobol' and Morris results)."""

    names: tuple[str, ...]
    outputs: tuple[str, ...]


@dataclass(frozen=True)
class SobolResult(IndexTable):
    """Sobol' indices of each output (rows, in ``outputs`` order) for each variable (columns, in
    ``names`` order); ``*_conf`` are the half-widths of the bootstrap confidence intervals at
    ``conf_level``. ``n_base`` is N, ``n_evaluations`` = N (d + 2) predictor evaluations."""

    S1: np.ndarray
    S1_conf: np.ndarray
    ST: np.ndarray
    ST_conf: np.ndarray
    n_base: int
    n_evaluations: int
    conf_level: float
    seed: int

    def as_dict(self) -> dict:
        """Plain JSON-ready values: ``{output: {variable: {S1, S1_conf, ST, ST_conf}}}`` plus settings."""
        return {
            "method": "sobol",
            "variables": list(self.names),
            "n_base": self.n_base,
            "n_evaluations": self.n_evaluations,
            "conf_level": self.conf_level,
            "seed": self.seed,
            "indices": indices_by_output(self.outputs, self.names, {
                "S1": self.S1, "S1_conf": self.S1_conf, "ST": self.ST, "ST_conf": self.ST_conf}),
        }


def indices_by_output(outputs: Sequence[str], names: Sequence[str],
                      arrays: Mapping[str, np.ndarray]) -> dict[str, dict[str, dict[str, float]]]:
    """``{output: {variable: {key: value}}}`` of the (outputs, variables) index ``arrays`` (Sobol' S1/ST,
    Morris mu/mu*/sigma), as plain floats for the summary."""
    return {out: {name: {key: float(a[i, j]) for key, a in arrays.items()} for j, name in enumerate(names)}
            for i, out in enumerate(outputs)}


def salib_problem(names: Sequence[str], lower: np.ndarray, upper: np.ndarray) -> dict:
    """SALib's problem definition of independent uniform inputs on [lower, upper]."""
    bounds = np.column_stack([np.asarray(lower, float), np.asarray(upper, float)])
    return {"num_vars": len(names), "names": list(names), "bounds": bounds.tolist()}


def saltelli_sample(names: Sequence[str], lower: np.ndarray, upper: np.ndarray, *, n_base: int,
                    seed: int = 1) -> np.ndarray:
    """The (n_base (d + 2), d) Saltelli sample on the box (``n_base`` a power of 2: Sobol' balance)."""
    from SALib.sample import sobol as sobol_sample

    if n_base < 2 or n_base & (n_base - 1):
        raise ValueError(f"n_base must be a power of 2 >= 2 (Sobol' sequence balance), got {n_base}")
    problem = salib_problem(names, lower, upper)
    return sobol_sample.sample(problem, n_base, calc_second_order=False, seed=seed)


def bootstrap_seed(seed: int, output: str) -> int:
    """The seed of the bootstrap of ``output``, derived from the step's ``seed`` (any non-negative
    integer, 0 included) and the output's name (so an output's intervals do not depend on which others
    are analysed): never 0, which SALib's ``sobol.analyze`` (``if seed:``) would take as "no seed" and
    draw from numpy's global generator instead."""
    entropy = [int(seed), *output.encode("utf-8")]
    state = np.random.SeedSequence(entropy).generate_state(1, np.uint64)[0]
    return int(state % np.uint64(2**63 - 1)) + 1


def _analyse(problem: dict, y: np.ndarray, num_resamples: int, conf_level: float, seed: int):
    from SALib.analyze import sobol as sobol_analyze

    if not seed:
        raise ValueError("a bootstrap seed must be non-zero (SALib ignores 0)")

    res = sobol_analyze.analyze(problem, y, calc_second_order=False, num_resamples=num_resamples,
                                conf_level=conf_level, seed=seed)
    return res["S1"], res["S1_conf"], res["ST"], res["ST_conf"]


def sobol_indices(predict: Predictor, names: Sequence[str], lower: np.ndarray, upper: np.ndarray, *,
                  outputs: Sequence[str], n_base: int = 8192, seed: int = 1, num_resamples: int = 100,
                  conf_level: float = 0.95, jobs: int = 1) -> SobolResult:
    """S1 and ST (with bootstrap confidence half-widths) of ``outputs`` of ``predict`` over the box.

    ``predict(X)`` maps an (n, d) array to ``{output: (n,)}``; it is called once on the Saltelli sample.
    An output that is constant over the sample has no variance to share: its indices are NaN. The
    outputs are analysed on ``jobs`` threads, each bootstrap with its own generator seeded by
    :func:`bootstrap_seed` (``seed``, output name; SALib then draws from ``np.random.default_rng(seed)``,
    never from numpy's global generator): the indices and intervals depend on ``seed`` only, not on
    ``jobs`` nor on the order the threads run in (numpy releases the GIL in the resampling: 2 threads
    take about half the wall time of 1 on 2 cores)."""
    X = saltelli_sample(names, lower, upper, n_base=n_base, seed=seed)
    Y = predict(X)
    d, m = len(names), len(outputs)
    S1, S1c, ST, STc = (np.full((m, d), np.nan) for _ in range(4))
    problem = salib_problem(names, lower, upper)

    def analyse(i: int) -> None:
        y = np.asarray(Y[outputs[i]], dtype=float).ravel()
        if y.shape[0] != X.shape[0] or not np.all(np.isfinite(y)):
            raise ValueError(f"predictor output {outputs[i]!r}: expected {X.shape[0]} finite values")
        if np.ptp(y) > 0.0:
            S1[i], S1c[i], ST[i], STc[i] = _analyse(problem, y, num_resamples, conf_level,
                                                    bootstrap_seed(seed, outputs[i]))

    from concurrent.futures import ThreadPoolExecutor

    with ThreadPoolExecutor(max_workers=max(1, int(jobs))) as pool:
        list(pool.map(analyse, range(m)))   # list(): re-raises an output's error here
    return SobolResult(tuple(names), tuple(outputs), S1, S1c, ST, STc, int(n_base), int(X.shape[0]),
                       float(conf_level), int(seed))
