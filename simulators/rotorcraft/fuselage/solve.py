"""Source strengths of a panelled body in an onset flow: ``exact`` (flow tangency at every centroid, an
N x N solve) or ``explicit`` (the thesis' closed form, no solve).

With the induced potential of Eq. 5.7 (phi = -1/(4 pi) integral sigma / r dS, outward normals) the
tangency condition at centroid i is

    n_i . V_onset,i + sum_j sigma_j n_i . v_ij = 0,            v_ii . n_i = 1/2   (exact)

(Hess & Smith 1967, Eq. 3.6). The thesis instead sets each strength from the local normal onset
component (Eqs. 5.6-5.8, Katz & Plotkin's source-only Dirichlet form with the doublets dropped); in the
sign convention here that is sigma_i = -n_i . V_onset,i (explicit). On a sphere the explicit strengths
give exactly 2/3 of the exact perturbation (a single layer of strength -V cos(theta) has the exterior
potential V a^3 cos(theta) / (3 r^2), the exact doublet V a^3 cos(theta) / (2 r^2)).
"""

from __future__ import annotations

from dataclasses import dataclass
from functools import cached_property

import numpy as np
import scipy.linalg

from simulators.rotorcraft.fuselage.blas_threads import panel_blas_threads
from simulators.rotorcraft.fuselage.influence import SelfInfluence, induced_velocity
from simulators.rotorcraft.fuselage.mesh import PanelMesh
from simulators.rotorcraft.fuselage.mirror_solve import MirrorLU, mirror_partners
from simulators.rotorcraft.fuselage.treecode import clusters_of, tree_velocity

SOLUTIONS = ("exact", "explicit")


@dataclass(frozen=True, eq=False)
class SourceSolution:
    """Strengths ``sigma`` (m/s) on ``mesh`` for the onset velocity at each centroid (N, 3)."""

    mesh: PanelMesh
    sigma: np.ndarray
    onset_m_s: np.ndarray
    solution: str
    solver: PanelSolver

    @property
    def influence(self) -> SelfInfluence:
        """The body's self-influence (built on first use: the mirror solve needs only half its rows)."""
        return self.solver.influence

    @cached_property
    def surface_velocity_m_s(self) -> np.ndarray:
        """Total velocity at the centroids (outer side), computed on first use."""
        return self.onset_m_s + self.influence.velocity(self.sigma)

    def perturbation(self, points_m: np.ndarray, method: str = "tree") -> np.ndarray:
        """Induced velocity (M, 3) of the panels at M field points (Eq. 5.10): by the treecode
        (``tree``, treecode.py, error bound there) or the direct panel sum (``direct``)."""
        return panel_velocity(self.mesh, self.sigma, points_m, method)

    @property
    def normal_residual_m_s(self) -> np.ndarray:
        """n . V_total at the centroids: zero for ``exact`` (to solver precision)."""
        return np.einsum("ij,ij->i", self.surface_velocity_m_s, self.mesh.normal)


def panel_velocity(mesh: PanelMesh, sigma: np.ndarray, points_m: np.ndarray,
                   method: str = "tree") -> np.ndarray:
    """Induced velocity (M, 3) of strengths ``sigma`` on ``mesh`` at M points, ``tree`` or ``direct``."""
    points = np.atleast_2d(np.asarray(points_m, dtype=float))
    if method == "direct":
        return induced_velocity(mesh, sigma, points)
    if method != "tree":
        raise ValueError(f"method must be 'tree' or 'direct', got {method!r}")
    return tree_velocity(clusters_of(mesh), sigma, points).velocity_m_s


def onset_per_panel(mesh: PanelMesh, onset_m_s: np.ndarray) -> np.ndarray:
    """The onset velocity at each centroid (N, 3) from one vector (3,) or per-panel values (N, 3)."""
    onset = np.asarray(onset_m_s, dtype=float)
    return np.broadcast_to(onset, (mesh.n_panels, 3)).copy() if onset.ndim == 1 else onset


class PanelSolver:
    """One panelled body: its self-influence and (for ``exact``) the LU factors of the tangency matrix,
    computed once and reused for every onset flow (each new condition costs a back-substitution).

    A body found mirror-symmetric about y = 0 (:func:`.mirror_solve.mirror_partners`) is solved as its
    symmetric and antisymmetric halves (:class:`.mirror_solve.MirrorLU`, the same strengths to rounding);
    ``symmetry=False`` forces the full N x N factorisation (``symmetric`` says which is used)."""

    def __init__(self, mesh: PanelMesh, symmetry: bool = True) -> None:
        self.mesh = mesh
        self._influence: SelfInfluence | None = None
        self._partner = mirror_partners(mesh) if symmetry else None
        self._lu = None

    @property
    def symmetric(self) -> bool:
        """True when the solve uses the mirror split (a symmetric mesh and ``symmetry`` on)."""
        return self._partner is not None

    @property
    def mirror_factors(self) -> MirrorLU | None:
        """The split factors once the exact solve has run on a symmetric body (None before or else)."""
        return self._lu if isinstance(self._lu, MirrorLU) else None

    @property
    def influence(self) -> SelfInfluence:
        if self._influence is None:
            self._influence = SelfInfluence.build(self.mesh)
        return self._influence

    def _solve_tangency(self, rhs: np.ndarray, trans: int = 0) -> np.ndarray:
        """A x = rhs (or A^T x = rhs) with the tangency matrix A, factorised on first use (one BLAS
        thread: :mod:`.blas_threads`)."""
        with panel_blas_threads():
            if self._lu is None:
                if self._partner is not None:
                    self._lu = MirrorLU(self.mesh, self._partner)
                else:
                    self._lu = scipy.linalg.lu_factor(self.influence.normal_matrix(), overwrite_a=True,
                                                      check_finite=False)
            if isinstance(self._lu, MirrorLU):
                return self._lu.solve(rhs, trans)
            return scipy.linalg.lu_solve(self._lu, rhs, trans=trans, check_finite=False)

    def solve(self, onset_m_s: np.ndarray, solution: str = "exact") -> SourceSolution:
        """Source strengths for the onset flow (uniform vector or per-panel (N, 3))."""
        if solution not in SOLUTIONS:
            raise ValueError(f"solution must be one of {SOLUTIONS}, got {solution!r}")
        mesh = self.mesh
        onset = onset_per_panel(mesh, onset_m_s)
        rhs = -np.einsum("ij,ij->i", onset, mesh.normal)
        sigma = self._solve_tangency(rhs) if solution == "exact" else rhs
        return SourceSolution(mesh, sigma, onset, solution, self)

    def response(self, field_matrix: np.ndarray, solution: str = "exact") -> np.ndarray:
        """``F A^-1`` (M, N) for a field matrix ``F`` (M, N; a field quantity at M points per unit
        strength of each panel) and the tangency matrix ``A`` (``exact``; the identity for ``explicit``):
        the field of the solution for the right-hand side ``b = -n . V_onset`` is ``(F A^-1) b``, so a
        new onset costs one (M, N) product (an adjoint solve, A^T X = F^T, once per field matrix)."""
        if solution == "explicit":
            return np.asarray(field_matrix, dtype=float)
        return self._solve_tangency(np.asarray(field_matrix, float).T, trans=1).T


def solve_sources(mesh: PanelMesh, onset_m_s: np.ndarray, solution: str = "exact") -> SourceSolution:
    """Source strengths for one onset flow (uniform vector or per-panel (N, 3)) by the chosen method;
    for several onset flows on one body use :class:`PanelSolver`."""
    return PanelSolver(mesh).solve(onset_m_s, solution)
