"""Morris elementary effects: screening of which inputs matter, for costly models, through SALib.

A trajectory moves one input at a time by Delta = p / (2 (p - 1)) of its range on a p-level grid; the
elementary effect of input i is EE_i = [f(x + Delta e_i) - f(x)] / Delta, Delta a fraction of the
input's range (so EE is in output units per full range of the input: comparable across inputs).
Over r trajectories, mu* = mean |EE_i| ranks the overall influence (Campolongo, Cariboni & Saltelli,
Environ. Model. Softw. 22, 2007) and sigma = std EE_i measures non-linearity and interactions
(Morris, Technometrics 33, 1991). r (d + 1) model evaluations in all.

The trajectories are SALib's ``morris.sample`` (optionally the most spread ``optimal_trajectories``
of a larger set, Campolongo 2007; Ruano et al., Environ. Model. Softw. 37, 2012), the statistics
SALib's ``morris.analyze`` with bootstrap confidence intervals of mu*. Evaluations that failed (NaN)
take their whole trajectory out of that output's statistics (an elementary effect needs both ends).
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from dataclasses import dataclass

import numpy as np

from workflows.sensitivity.sobol import IndexTable, indices_by_output, salib_problem


@dataclass(frozen=True)
class MorrisResult(IndexTable):
    """mu, mu*, its bootstrap confidence half-width and sigma of each output (rows, ``outputs`` order)
    for each variable (columns, ``names`` order), in output units per full range of the variable;
    ``trajectories_used`` per output (trajectories with a failed evaluation are left out)."""

    mu: np.ndarray
    mu_star: np.ndarray
    mu_star_conf: np.ndarray
    sigma: np.ndarray
    trajectories: int
    trajectories_used: tuple[int, ...]
    num_levels: int
    seed: int

    def ranks(self, output: str) -> tuple[str, ...]:
        """Variables from the most to the least influential on ``output`` (by mu*)."""
        row = self.mu_star[self.outputs.index(output)]
        order = np.argsort(-np.nan_to_num(row, nan=-np.inf), kind="stable")
        return tuple(self.names[j] for j in order)

    def as_dict(self) -> dict:
        per_variable = indices_by_output(self.outputs, self.names, {
            "mu": self.mu, "mu_star": self.mu_star, "mu_star_conf": self.mu_star_conf, "sigma": self.sigma})
        return {
            "method": "morris",
            "variables": list(self.names),
            "trajectories": self.trajectories,
            "num_levels": self.num_levels,
            "seed": self.seed,
            "indices": {
                out: {"trajectories_used": int(self.trajectories_used[i]), **per_variable[out]}
                for i, out in enumerate(self.outputs)
            },
        }


def morris_design(names: Sequence[str], lower: np.ndarray, upper: np.ndarray, *, trajectories: int,
                  num_levels: int = 4, optimal_from: int | None = None, seed: int = 1) -> np.ndarray:
    """The (trajectories (d + 1), d) Morris design on the box, deterministic in ``seed``. With
    ``optimal_from`` (> trajectories), the ``trajectories`` most spread of that many candidates."""
    from SALib.sample import morris as morris_sample

    problem = salib_problem(names, lower, upper)
    if optimal_from is None:
        return morris_sample.sample(problem, trajectories, num_levels=num_levels, seed=seed)
    return morris_sample.sample(problem, optimal_from, num_levels=num_levels,
                                optimal_trajectories=trajectories, local_optimization=True, seed=seed)


def morris_indices(X: np.ndarray, Y: Mapping[str, np.ndarray], names: Sequence[str], lower: np.ndarray,
                   upper: np.ndarray, *, outputs: Sequence[str], num_levels: int = 4, seed: int = 1,
                   num_resamples: int = 1000, conf_level: float = 0.95) -> MorrisResult:
    """Morris statistics of ``outputs`` from the design ``X`` (:func:`morris_design`) and the values
    ``Y[output]`` at its rows (NaN where an evaluation failed)."""
    from SALib.analyze import morris as morris_analyze

    problem = salib_problem(names, lower, upper)
    X = np.asarray(X, dtype=float)
    d = len(names)
    r = X.shape[0] // (d + 1)
    if r * (d + 1) != X.shape[0] or r < 2:
        raise ValueError(f"a Morris design of d + 1 = {d + 1} rows per trajectory, at least 2; got {len(X)}")
    m = len(outputs)
    mu, mu_star, conf, sigma = (np.full((m, d), np.nan) for _ in range(4))
    used = []
    for i, out in enumerate(outputs):
        y = np.asarray(Y[out], dtype=float).reshape(r, d + 1)
        keep = np.all(np.isfinite(y), axis=1)
        used.append(int(keep.sum()))
        if keep.sum() < 2:
            continue
        rows = np.repeat(keep, d + 1)
        res = morris_analyze.analyze(problem, X[rows], y[keep].ravel(), num_resamples=num_resamples,
                                     conf_level=conf_level, num_levels=num_levels, seed=seed)
        # SALib's effects are output changes per unit-cube Delta: comparable across variables
        mu[i], mu_star[i] = np.asarray(res["mu"]), np.asarray(res["mu_star"])
        conf[i], sigma[i] = np.asarray(res["mu_star_conf"]), np.asarray(res["sigma"])
    return MorrisResult(tuple(names), tuple(outputs), mu, mu_star, conf, sigma, int(r), tuple(used),
                        int(num_levels), int(seed))
