"""A global stage for a surface search with simulations: a trust region
(:mod:`workflows.search.trust_region`) is local and the surfaces of a design of experiments can miss
the basin that holds the optimum (police: the DOE's EPNL Kriging predicts 56-58 dB where the front
simulates 47.4-48.2 dB; the EPNL trust region converged at 49.15 dB in the slow-loiter basin).

Each round simulates a batch of two designs (the two workers run them at once), chosen on the
surfaces refitted on every simulation so far (the step's refit: fixed hyper-parameters):

- the **surfaces' optimum** over the whole design space (the step's own surface search: the hybrid
  SAE + SLSQP of the objective, or the lexicographic search within the limit): "minimise the
  surface, sample there, refit" (Jones, "A taxonomy of global optimization methods based on response
  surfaces", J. Global Optim. 21, 2001, method 1);
- an **exploration design**: of ``candidates`` random designs (seeded), the one that minimises
  ``w V_R + (1 - w) V_D`` with ``V_R`` the surfaces' merit and ``V_D`` minus the distance to the
  nearest simulated design (the first of the batch included), both scaled to [0, 1] over the
  candidates: the metric stochastic response surface of Regis & Shoemaker ("A stochastic radial basis
  function method for the global optimization of expensive functions", INFORMS J. Computing 19, 2007),
  whose weight ``w`` trades the surfaces' value against the distance to the data, cycling through
  their pattern 0.3, 0.5, 0.8, 0.95 (exploration first, then closer to the surfaces' dips); the
  surfaces' mean only is used (the Surface interface gives no Kriging variance, so the expected
  improvement of Jones, Schonlau & Welch 1998 is not available), and the distance term is what makes
  the batch explore where the data are not, as the kriging believer / constant liar batches of
  Ginsbourger, Le Riche & Carraro (2010) do with the variance.

When the better of the two beats the best simulated design in simulation by more than the trust
region's agreement tolerance (what it counts as equal), the existing trust region runs from it with
``budget`` simulations; the best simulated optimum wins. "Better" is the hooks' ``promise`` where
given (the lexicographic stage: a design a little above the objective's limit in another basin is
promising, and its trust region first restores the limit there,
:mod:`workflows.search.lexicographic_trust`), else the trust region's merit. Deterministic: the
candidates come from ``seed``, the surface searches are seeded by the round."""

from __future__ import annotations

from collections.abc import Callable, MutableSequence
from dataclasses import dataclass
from typing import Any

import numpy as np

from workflows.search.trust_region import (
    TrustRegionHooks,
    TrustRegionResult,
    TrustRegionSettings,
    trust_region,
)


@dataclass(frozen=True)
class GlobalSettings:
    """``rounds``: batches of two simulated designs; ``budget``: simulations of the trust region from
    an improving design; ``weights``: the cycle of ``w`` of the exploration score (1: the surfaces'
    value only, 0: the distance only; Regis & Shoemaker 2007); ``candidates``: random designs scored
    per round; ``seed``."""

    rounds: int = 2
    budget: int = 20
    weights: tuple[float, ...] = (0.3, 0.5, 0.8, 0.95)
    candidates: int = 2000
    seed: int = 1


@dataclass(frozen=True)
class GlobalHooks:
    """What the stage needs besides the trust region's hooks: ``surface_search(surfaces, seed_offset,
    best)``: the surfaces' optimum over the whole space (a design) from the best iteration;
    ``surface_merit(surfaces, X, best)``: the surfaces' merit at designs ``X`` (n, d), vectorised
    (penalised where the surfaces predict a constraint broken); ``data(surfaces)``: the simulated
    designs the surfaces are fitted on (n, d); ``simulate(X)``: simulate designs ``X`` at once (the
    campaign store then holds them), returns how many; ``promise(iteration)``: the simulated value
    that decides whether a round's design starts a trust region (None: the trust region's merit)."""

    surface_search: Callable[[Any, int, Any], np.ndarray]
    surface_merit: Callable[[Any, np.ndarray, Any], np.ndarray]
    data: Callable[[Any], np.ndarray]
    simulate: Callable[[np.ndarray], int]
    promise: Callable[[Any], float] | None = None


@dataclass(frozen=True)
class GlobalRound:
    """One round: the iterations of its two designs (surfaces' optimum, exploration), whether the
    better improved on the best simulated design, and the trust region run from it (None: none)."""

    optimum_iteration: int
    exploration_iteration: int
    improved: bool
    trust_region: TrustRegionResult | None


def _scaled(values: np.ndarray) -> np.ndarray:
    finite = np.isfinite(values)
    out = np.ones_like(values)
    if finite.any():
        lo, hi = values[finite].min(), values[finite].max()
        out[finite] = (values[finite] - lo) / (hi - lo) if hi > lo else 0.0
    return out


def exploration_design(merit: np.ndarray, U: np.ndarray, data_unit: np.ndarray, weight: float) -> int:
    """The index of the candidate (unit-cube positions ``U``) with the least ``w V_R + (1 - w) V_D``:
    ``V_R`` its surfaces' ``merit``, ``V_D`` minus its distance to the nearest of ``data_unit``, each
    scaled to [0, 1] over the candidates (Regis & Shoemaker 2007); a non-finite merit scores 1."""
    d2 = (U ** 2).sum(axis=1)[:, None] + (data_unit ** 2).sum(axis=1)[None, :] - 2.0 * U @ data_unit.T
    d = np.sqrt(np.maximum(d2.min(axis=1), 0.0))
    score = weight * _scaled(np.asarray(merit, float)) + (1.0 - weight) * _scaled(-d)
    return int(np.argmin(score))


def global_stage(iterations: MutableSequence[dict], hooks: TrustRegionHooks, more: GlobalHooks,
                 settings: GlobalSettings, trust: TrustRegionSettings, best: int
                 ) -> tuple[list[GlobalRound], int, int]:
    """Run the rounds (module docstring) from ``best``, the index of the best simulated iteration;
    iterations are appended to ``iterations``. Returns the rounds, the index of the best simulated
    optimum and the simulations spent."""
    rng = np.random.default_rng(settings.seed)
    rounds: list[GlobalRound] = []
    used = 0
    for _ in range(settings.rounds):
        surfaces = hooks.refit()
        centre = iterations[best]
        xa = np.asarray(more.surface_search(surfaces, len(iterations), centre), float)
        n = xa.size
        U = rng.random((settings.candidates, n))
        X = np.array([hooks.from_unit(u) for u in U])
        data = np.array([hooks.to_unit(x) for x in more.data(surfaces)]).reshape(-1, n)
        data = np.vstack([data, hooks.to_unit(xa)[None]])
        weight = settings.weights[len(rounds) % len(settings.weights)]
        xb = X[exploration_design(more.surface_merit(surfaces, X, centre), U, data, weight)]
        used += more.simulate(np.vstack([xa, xb]))
        a, b = len(iterations), len(iterations) + 1
        for x in (xa, xb):
            it = hooks.verify(surfaces, x, None)
            it["trust_region"] = {"radius": None, "ratio": None, "accepted": False}
            iterations.append(it)
        promise = more.promise or hooks.merit
        pick = a if promise(iterations[a]) <= promise(iterations[b]) else b
        gain = promise(iterations[best]) - promise(iterations[pick])
        improved = bool(np.isfinite(gain) and gain > hooks.agree_tol(iterations[best]))
        hooks.log(f"global round {len(rounds) + 1}: surfaces' optimum {hooks.merit(iterations[a]):.6g}, "
                  f"exploration {hooks.merit(iterations[b]):.6g}, best {hooks.merit(iterations[best]):.6g}")
        run = None
        if improved:
            iterations[pick]["trust_region"]["accepted"] = True
            run = trust_region(iterations, hooks, trust, centre=pick, accept_first=False)
            used += run.used
            best = min((best, pick, run.optimum), key=lambda i: (hooks.merit(iterations[i]), i))
        rounds.append(GlobalRound(a, b, improved, run))
    return rounds, best, used

