"""SAE's stagnation termination (pymoo's default single-objective rule: ``period`` generations whose
best feasible objective improved by at most ``ftol``, or, with nothing feasible, whose least violation
improved by at most ``cvtol``). References are counts that follow from the rule alone: on a constant
objective no generation improves, so each run ends after exactly ``period`` generations; on the sphere
the minimiser 0 is known."""

import numpy as np

from workflows.search.problem import Problem
from workflows.search.sae import SAE

D = 6


def _flat(X):
    return np.zeros(len(X))


def test_flat_objective_runs_end_after_the_stall_period():
    # a constant objective: the step lengths never shrink below tol (selection is by index alone), so
    # without the stall rule every run goes to max_generations
    problem = Problem(np.zeros(D), np.ones(D), _flat)
    lam, period = 20, 30
    res = SAE(pop_size=lam, restarts=1, stall_generations=period, seed=3).minimize(problem)
    assert res.n_generations == 2 * period
    assert res.n_evals == lam * (1 + period) + 2 * lam * (1 + period)
    assert not res.converged
    off = SAE(pop_size=lam, restarts=0, max_generations=200, seed=3).minimize(problem)
    assert off.n_generations == 200


def test_infeasible_problem_ends_on_the_violation_rule():
    # a constant violation (nothing is ever feasible, it never decreases): cvtol ends each run
    problem = Problem(np.zeros(D), np.ones(D), _flat, lambda X: np.ones((len(X), 1)), 1)
    res = SAE(pop_size=20, restarts=0, stall_generations=25, seed=0).minimize(problem)
    assert res.n_generations == 25 and not res.feasible


def test_sphere_still_converges_with_the_stall_rule():
    # the sphere improves every generation by far more than ftol until the step lengths shrink: the
    # thesis' step-length rule ends it, and the minimum 0 is found to the step-length tolerance
    problem = Problem(np.full(D, -1.0), np.ones(D), lambda X: (X ** 2).sum(axis=1))
    res = SAE(pop_size=6 * D, restarts=0, stall_generations=30, seed=1).minimize(problem)
    assert res.converged
    assert np.abs(res.x).max() < 2e-2
