"""A least-change term for a trust region's surface step: among the designs the surfaces cannot tell
apart, the one nearest the trust region's centre.

A surface that is flat in some variables (a fuel surface that depends on the loiter speed only) has,
in a trust-region box, a set of near-equal minimisers; a global search of the box (SAE) returns one
of them at random, typically with every flat variable on the box's edge. The simulation then pays
for the surfaces' error in all those directions at once (police, session 7b: the EPNL polish's
candidates moved the climb altitudes, cruise speeds and waypoints to their box edges, simulated
0.5-0.8 dB above the surfaces' EPNL and were refused). The remedy is the classical one for an
under-determined step: take the least-change step among the model's minimisers (the minimum-norm
solution of a rank-deficient Gauss-Newton step, Dennis & Schnabel, "Numerical Methods for
Unconstrained Optimization", 1983, section 6.5; the proximal point regularisation of Rockafellar,
"Monotone operators and the proximal point algorithm", SIAM J. Control Optim. 14, 1976; in the
normal step of a composite-step trust region the least-norm step that reduces the linearised
constraint violation, Conn, Gould & Toint, "Trust-Region Methods", 2000, section 15.4.1).

The term added to the step's merit is ``w sum_i ((x_i - c_i) / h_i)^2`` with ``h`` the box's
half-width per variable and ``w`` what the trust region counts as agreement between simulations (its
convergence tolerance on the merit): a variable moves by the whole half-width only where the surfaces
predict a gain of at least ``2 w`` over it, i.e. more than the trust region can resolve; where the
surfaces' gain is real and larger, the step still reaches the box's edge (and the box grows)."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from workflows.search.problem import Problem


@dataclass(frozen=True)
class Proximal:
    """``centre`` and ``half_width`` (> 0) per variable, in design units; ``weight``: the cost, in the
    merit's units, of a move by the whole half-width in one variable."""

    centre: np.ndarray
    half_width: np.ndarray
    weight: float

    def value(self, X: np.ndarray) -> np.ndarray:
        d = (np.atleast_2d(X) - self.centre) / self.half_width
        return self.weight * (d ** 2).sum(axis=1)

    def gradient(self, X: np.ndarray) -> np.ndarray:
        return 2.0 * self.weight * (np.atleast_2d(X) - self.centre) / self.half_width ** 2


def box_half_width(lower: np.ndarray, upper: np.ndarray, centre: np.ndarray) -> np.ndarray:
    """The half-width per variable of a trust-region box clipped to the design space around
    ``centre``: the longer side (a box of radius <= 0.5 of the range is clipped on one side at most)."""
    c = np.asarray(centre, float)
    h = np.maximum(np.asarray(upper, float) - c, c - np.asarray(lower, float))
    return np.where(h > 0, h, 1.0)


def with_proximal(problem: Problem, prox: Proximal) -> Problem:
    """``problem`` with one more objective column, ``prox.value`` (its Jacobian row analytic where
    ``problem`` has Jacobians): the scalarisations that sum the columns after the first (the
    lexicographic polishes of :mod:`workflows.search.tie_break`) then add the term with scale 1."""
    def objectives(X):
        f = np.asarray(problem.objectives(X), float).reshape(np.atleast_2d(X).shape[0], -1)
        return np.column_stack([f, prox.value(X)])

    def gradients(X):
        df, dg = problem.jacobians(X)
        return np.concatenate([df, prox.gradient(X)[:, None, :]], axis=1), dg

    return Problem(problem.lower, problem.upper, objectives, problem.constraints, problem.n_constr,
                   (*problem.names, "proximal") if problem.names else (),
                   gradients if problem.gradients is not None else None)
