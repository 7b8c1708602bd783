"""The exact tangency solve of a body symmetric about y = 0, split into its symmetric and antisymmetric
parts (two systems of about N/2 unknowns: a quarter of the LU flops and half the influence rows).

With P the mirror permutation of the panels (panel m(j) is the image of panel j in y = 0), a mirror-
symmetric mesh has a tangency matrix with A[m(i), m(j)] = A[i, j]. Writing the strengths as
sigma_h = s_h + a_h, sigma_m(h) = s_h - a_h over one representative h of every pair (and sigma_k = s_k
on a panel that is its own image, k = m(k)), the N equations separate exactly (group theory of the
reflection: the symmetric and antisymmetric subspaces are invariant under A):

    A_s s = b_s,   A_s[i, h] = A[i, h] + A[i, m(h)]  (A[i, k] for a self-image column k),
                   b_s,i = (b_i + b_m(i)) / 2        (b_k for a self-image row k),
    A_a a = b_a,   A_a[i, h] = A[i, h] - A[i, m(h)], b_a,i = (b_i - b_m(i)) / 2,

rows and columns over the representatives. A zero sideslip and zero lateral onset give b_a = 0 and
only A_s is factorised (an antisymmetric part at rounding level, ``ROUNDING``, is taken as zero). The
symmetry is detected from the mesh (centroids, normals and areas of the image panels agree to 1e-9 of
the body size), never assumed; :func:`mirror_partners` returns None for an asymmetric mesh and the
solver then factorises the full matrix.
"""

from __future__ import annotations

import numpy as np
import scipy.linalg

from simulators.rotorcraft.fuselage.influence import normal_matrix_rows
from simulators.rotorcraft.fuselage.mesh import PanelMesh
from simulators.rotorcraft.fuselage.treecode import mirror_partners as centroid_partners

MIRROR = np.array([1.0, -1.0, 1.0])
# an antisymmetric right-hand side below this fraction of the largest |b| is rounding of the normals of
# a symmetric onset (the exact antisymmetric strengths are then zero): its system is not factorised
ROUNDING = 1e-13


def mirror_partners(mesh: PanelMesh) -> np.ndarray | None:
    """The image m(j) of every panel in y = 0, or None when the mesh is not mirror-symmetric (the
    image panel's centroid, normal and area must match those of the reflected panel)."""
    partner = centroid_partners(mesh.centroid_m)
    if partner is None:
        return None
    size = float(np.ptp(mesh.centroid_m, axis=0).max())
    normal_ok = np.abs(mesh.normal[partner] - mesh.normal * MIRROR).max() <= 1e-9
    area_ok = np.abs(mesh.area_m2[partner] - mesh.area_m2).max() <= 1e-9 * size ** 2
    involution = np.array_equal(partner[partner], np.arange(mesh.n_panels))
    return partner if normal_ok and area_ok and involution else None


class MirrorLU:
    """LU factors of the symmetric and antisymmetric systems of a mirror-symmetric body; ``solve``
    returns the strengths of the full N x N system (or of its transpose, ``trans=1``)."""

    def __init__(self, mesh: PanelMesh, partner: np.ndarray) -> None:
        index = np.arange(mesh.n_panels)
        self.pairs = index[index < partner]           # representatives of the pairs
        self.images = partner[self.pairs]
        self.selfs = index[index == partner]           # panels on the plane of symmetry
        self.n_panels = mesh.n_panels
        rows = normal_matrix_rows(mesh, np.concatenate([self.pairs, self.selfs]))
        sym = np.concatenate([rows[:, self.pairs] + rows[:, self.images], rows[:, self.selfs]], axis=1)
        n_pairs = len(self.pairs)
        anti = rows[:n_pairs, self.pairs] - rows[:n_pairs, self.images]
        self._sym = scipy.linalg.lu_factor(sym, overwrite_a=True, check_finite=False)
        self._anti_matrix = anti
        self._anti = None

    def _anti_factors(self):
        if self._anti is None:
            self._anti = scipy.linalg.lu_factor(self._anti_matrix, overwrite_a=True, check_finite=False)
            self._anti_matrix = None
        return self._anti

    @property
    def antisymmetric_factorised(self) -> bool:
        return self._anti is not None

    def solve(self, rhs: np.ndarray, trans: int = 0) -> np.ndarray:
        """x with A x = rhs (``trans=0``) or A^T x = rhs (``trans=1``); rhs (N,) or (N, K)."""
        b = np.asarray(rhs, dtype=float)
        p, m, k = self.pairs, self.images, self.selfs
        scale = 0.5 if trans == 0 else 1.0   # T^-1 b for A, T^T b for A^T (T: parts -> strengths)
        b_s = np.concatenate([scale * (b[p] + b[m]), b[k]])
        b_a = scale * (b[p] - b[m])
        s = scipy.linalg.lu_solve(self._sym, b_s, trans=trans, check_finite=False)
        if np.abs(b_a).max(initial=0.0) > ROUNDING * np.abs(b).max(initial=0.0):
            a = scipy.linalg.lu_solve(self._anti_factors(), b_a, trans=trans, check_finite=False)
        else:
            a = np.zeros_like(b_a)
        back = 1.0 if trans == 0 else 0.5    # T for A, T^-T for A^T
        out = np.empty_like(b)
        out[p] = back * (s[:len(p)] + a)
        out[m] = back * (s[:len(p)] - a)
        out[k] = s[len(p):]
        return out
