"""Fast field of the source panels: a one-level treecode (clusters of panels with far-field expansions).

The panels are split into clusters of at most ``LEAF_SIZE`` panels by recursive median bisection of
their centroids along the longest side of the bounding box. Each cluster k has a centre c_k (its
area-weighted centroid), a radius a_k (largest distance from c_k to a panel corner) and, for the
strengths sigma, the Cartesian moments of its source distribution q = sigma / (4 pi) dS about c_k:
monopole M = sum q_j, dipole D = sum q_j d_j, second moments Q = sum (q_j d_j d_j^T + sigma_j S_j /
(4 pi)) (d_j = centroid_j - c_k, S_j the panel's own second moments; a panel's first moment about its
centroid vanishes), so the expansion is that of the panels' exact source distribution. At a point x,
rho = x - c_k, r = |rho|, the velocity of the cluster to second order (the Taylor expansion of
grad 1/|x - y| in y, Greengard & Rokhlin 1987; Barnes & Hut 1986 for the one-level acceptance) is

    v = M rho / r^3 - D / r^3 + 3 (D.rho) rho / r^5 - (3 Q rho / r^5 - 15/2 (rho.Q.rho) rho / r^7
        + 3/2 tr(Q) rho / r^5).

Error bound. The degree-n term of the field of a unit source at distance s <= a from the centre is
grad_x [s^n P_n(cos gamma) / r^(n+1)], of magnitude at most (n + 1) s^n / r^(n+2) (the gradient of an
exterior solid harmonic; P_n^2 + (1 - x^2) P_n'^2 / (n (n + 1)) <= 1 on [-1, 1], Szego, Orthogonal
Polynomials, sec. 7.3). Summing n >= 3 with t = a / r < 1, the truncation error of cluster k is at most

    |q|_k / r^2 * (1 / (1 - t)^2 - 1 - 2 t - 3 t^2),            |q|_k = sum |sigma_j| A_j / (4 pi),

which :func:`tree_velocity` returns with the field (``bound=True``). A cluster is used through its
expansion where a_k / r <= ``THETA``; the other clusters are summed panel by panel with point source +
panel quadrupole, and the closed form (Hess & Smith) within ``NEAR_RATIO`` panel diameters, as
:func:`influence.induced_velocity` (which keeps the point source alone beyond 5 diameters). float64
throughout; the dense blocks are chunked to bound memory (and to stay in cache).
"""

from __future__ import annotations

import weakref
from dataclasses import dataclass
from functools import cached_property

import numpy as np

from simulators.rotorcraft.fuselage.influence import FOUR_PI, NEAR_RATIO, exact_velocity
from simulators.rotorcraft.fuselage.mesh import PanelMesh

LEAF_SIZE = 32       # panels per cluster at most
THETA = 0.25         # opening ratio: a cluster's expansion is used where a_k / r <= THETA
CHUNK_PAIRS = 1 << 15  # point x panel (or cluster) pairs per dense block: 256 kB arrays stay in cache


def _bisect(centroids: np.ndarray, index: np.ndarray, leaf_size: int) -> list[np.ndarray]:
    """Index sets of the clusters: median splits along the longest side until ``leaf_size``."""
    if len(index) <= leaf_size:
        return [index]
    pts = centroids[index]
    axis = int(np.argmax(pts.max(axis=0) - pts.min(axis=0)))
    order = index[np.argsort(pts[:, axis], kind="stable")]
    half = len(order) // 2
    return _bisect(centroids, order[:half], leaf_size) + _bisect(centroids, order[half:], leaf_size)


def mirror_partners(centroids: np.ndarray) -> np.ndarray | None:
    """Index of every centroid's mirror image in y = 0, or None when the body is not symmetric."""
    from scipy.spatial import cKDTree

    tol = 1e-9 * float(np.ptp(centroids, axis=0).max())
    dist, partner = cKDTree(centroids).query(centroids * np.array([1.0, -1.0, 1.0]))
    return partner if np.all(dist <= tol) else None


@dataclass(frozen=True, eq=False)
class PanelClusters:
    """The clusters of one mesh: ``order`` permutes the panels so that cluster k is the slice
    ``order[start[k]:start[k + 1]]``."""

    mesh: PanelMesh
    order: np.ndarray
    start: np.ndarray

    @classmethod
    def build(cls, mesh: PanelMesh, leaf_size: int = LEAF_SIZE) -> PanelClusters:
        """Clusters by bisection; a body symmetric about y = 0 gets mirror-image clusters, so that the
        field of a symmetric flow stays symmetric to rounding (the tests of the thesis' symmetry)."""
        c = mesh.centroid_m
        mirror = mirror_partners(c)
        if mirror is None:
            sets = _bisect(c, np.arange(mesh.n_panels), leaf_size)
        else:
            tol = 1e-9 * float(np.ptp(c, axis=0).max())
            half = _bisect(c, np.nonzero(c[:, 1] > tol)[0], leaf_size)
            middle = np.nonzero(np.abs(c[:, 1]) <= tol)[0]
            sets = half + [mirror[h] for h in half] + (_bisect(c, middle, leaf_size) if middle.size else [])
        start = np.concatenate([[0], np.cumsum([len(s) for s in sets])])
        return cls(mesh, np.concatenate(sets), start)

    @property
    def n_clusters(self) -> int:
        return len(self.start) - 1

    @cached_property
    def cluster_of(self) -> np.ndarray:
        """Cluster index of every panel, in the permuted order."""
        return np.repeat(np.arange(self.n_clusters), np.diff(self.start))

    @cached_property
    def centre_m(self) -> np.ndarray:
        m = self.mesh
        area = m.area_m2[self.order]
        weighted = np.add.reduceat(m.centroid_m[self.order] * area[:, None], self.start[:-1], axis=0)
        return weighted / np.add.reduceat(area, self.start[:-1])[:, None]

    @cached_property
    def radius_m(self) -> np.ndarray:
        corners = self.mesh.planar_corners_m[self.order]
        dist = np.linalg.norm(corners - self.centre_m[self.cluster_of][:, None, :], axis=2).max(axis=1)
        return np.maximum.reduceat(dist, self.start[:-1])

    def moments(self, sigma: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
        """(M (K,), D (K, 3), Q (K, 3, 3), |q| (K,)) of the strengths ``sigma`` about the centres."""
        m, o, s = self.mesh, self.order, self.start[:-1]
        q = sigma[o] * m.area_m2[o] / FOUR_PI
        d = m.centroid_m[o] - self.centre_m[self.cluster_of]
        second = (q[:, None, None] * d[:, :, None] * d[:, None, :]
                  + (sigma[o] / FOUR_PI)[:, None, None] * m.second_moment_m4[o])
        return (np.add.reduceat(q, s), np.add.reduceat(q[:, None] * d, s, axis=0),
                np.add.reduceat(second, s, axis=0), np.add.reduceat(np.abs(q), s))


_CLUSTERS: weakref.WeakKeyDictionary = weakref.WeakKeyDictionary()


def clusters_of(mesh: PanelMesh) -> PanelClusters:
    """The clusters of a mesh, built once per mesh object."""
    if mesh not in _CLUSTERS:
        _CLUSTERS[mesh] = PanelClusters.build(mesh)
    return _CLUSTERS[mesh]


def truncation_factor(t: np.ndarray) -> np.ndarray:
    """sum_{n >= 3} (n + 1) t^n = 1 / (1 - t)^2 - 1 - 2 t - 3 t^2 (the error bound's series)."""
    return 1.0 / (1.0 - t) ** 2 - 1.0 - 2.0 * t - 3.0 * t * t


def expansion_velocity(x: np.ndarray, y: np.ndarray, z: np.ndarray, inv2: np.ndarray, mono: np.ndarray,
                       dip: np.ndarray, quad: np.ndarray) -> np.ndarray:
    """Second-order expansion velocity summed over K clusters (B, 3): offsets x, y, z (B, K) from the
    cluster centres, ``inv2`` = 1 / r^2 (zero where a cluster is not to be used), moments monopole
    (K,), dipole (K, 3), second moments (K, 3, 3); componentwise on contiguous (B, K) arrays."""
    inv3 = np.sqrt(inv2) * inv2
    inv5 = inv3 * inv2
    qx = quad[:, 0, 0] * x + quad[:, 0, 1] * y + quad[:, 0, 2] * z
    qy = quad[:, 1, 0] * x + quad[:, 1, 1] * y + quad[:, 1, 2] * z
    qz = quad[:, 2, 0] * x + quad[:, 2, 1] * y + quad[:, 2, 2] * z
    trace = np.trace(quad, axis1=1, axis2=2)
    radial = (3.0 * (dip[:, 0] * x + dip[:, 1] * y + dip[:, 2] * z) - 1.5 * trace
              + 7.5 * (x * qx + y * qy + z * qz) * inv2) * inv5 + mono * inv3
    inv5 *= 3.0
    return np.stack([(radial * x - dip[:, 0] * inv3 - qx * inv5).sum(axis=1),
                     (radial * y - dip[:, 1] * inv3 - qy * inv5).sum(axis=1),
                     (radial * z - dip[:, 2] * inv3 - qz * inv5).sum(axis=1)], axis=1)


@dataclass(frozen=True)
class TreeField:
    """Velocity (M, 3) from :func:`tree_velocity`, the bound (M,) on the truncation error of the
    clusters used through their expansions, and the fraction of point-panel pairs summed directly."""

    velocity_m_s: np.ndarray
    bound_m_s: np.ndarray
    direct_fraction: float


def _near_block(mesh: PanelMesh, panels: np.ndarray, sigma: np.ndarray, x: np.ndarray) -> np.ndarray:
    """Velocity (B, 3) at points x of the panels ``panels``: point source + panel quadrupole for every
    pair (matrix products over expanded products of rho = x - c), the closed form within NEAR_RATIO
    panel diameters."""
    c = mesh.centroid_m[panels]
    s = sigma[panels]
    q = s * mesh.area_m2[panels] / FOUR_PI
    quad = (s / FOUR_PI)[:, None, None] * mesh.second_moment_m4[panels]        # (n, 3, 3)
    qflat = quad.reshape(-1, 9)
    qc = np.einsum("nij,nj->ni", quad, c)
    cqc = np.einsum("ni,ni->n", c, qc)
    trq = np.trace(quad, axis1=1, axis2=2)
    floor = (1e-6 * float(mesh.diameter_m.mean())) ** 2
    r2 = x @ c.T
    r2 *= -2.0
    r2 += np.einsum("ij,ij->i", c, c)[None, :]
    r2 += np.einsum("ij,ij->i", x, x)[:, None]
    np.maximum(r2, floor, out=r2)
    exact = r2 < (NEAR_RATIO * mesh.diameter_m[panels])[None, :] ** 2
    inv2 = 1.0 / r2
    inv3 = np.sqrt(inv2)
    inv3 *= inv2
    inv5 = inv3 * inv2
    rqr = (x[:, :, None] * x[:, None, :]).reshape(-1, 9) @ qflat.T - 2.0 * (x @ qc.T) + cqc[None, :]
    a = rqr * inv5
    a *= inv2
    a *= 7.5
    a += q[None, :] * inv3
    a -= (1.5 * trq)[None, :] * inv5
    inv5 *= 3.0
    a[exact] = 0.0
    inv5[exact] = 0.0
    bq = (inv5 @ qflat).reshape(-1, 3, 3)
    v = x * a.sum(axis=1)[:, None] - a @ c - np.einsum("bij,bj->bi", bq, x) + inv5 @ qc
    ei, ej = np.nonzero(exact)
    if ei.size:
        contribution = exact_velocity(mesh, panels[ej], x[ei]) * s[ej][:, None]
        for k in range(3):
            v[:, k] += np.bincount(ei, weights=contribution[:, k], minlength=len(x))
    return v


def tree_velocity(clusters: PanelClusters, sigma: np.ndarray, points: np.ndarray,
                  theta: float = THETA) -> TreeField:
    """Perturbation velocity of the panels with strengths ``sigma`` at M points by the one-level
    treecode, with the error bound of the expansions (module docstring)."""
    mesh = clusters.mesh
    points = np.atleast_2d(np.asarray(points, dtype=float))
    sigma = np.asarray(sigma, dtype=float)
    mono, dip, quad, charge = clusters.moments(sigma)
    centre, radius = clusters.centre_m, clusters.radius_m
    velocity = np.zeros((len(points), 3))
    bound = np.zeros(len(points))
    near = np.zeros((len(points), clusters.n_clusters), dtype=bool)
    rows = max(1, CHUNK_PAIRS // clusters.n_clusters)
    for start in range(0, len(points), rows):
        p = points[start:start + rows]
        x, y, z = (p[:, j:j + 1] - centre[None, :, j] for j in range(3))
        r2 = x * x + y * y + z * z
        far = (theta * theta) * r2 >= radius**2
        near[start:start + rows] = ~far
        inv2 = np.divide(1.0, r2, out=np.zeros_like(r2), where=far)
        velocity[start:start + rows] = expansion_velocity(x, y, z, inv2, mono, dip, quad)
        t = np.minimum(radius * np.sqrt(inv2), theta)
        bound[start:start + rows] = (charge * truncation_factor(t) * inv2).sum(axis=1)
    pairs = 0
    for k in range(clusters.n_clusters):
        idx = np.nonzero(near[:, k])[0]
        panels = clusters.order[clusters.start[k]:clusters.start[k + 1]]
        pairs += idx.size * panels.size
        step = max(1, CHUNK_PAIRS // panels.size)
        for start in range(0, idx.size, step):
            sel = idx[start:start + step]
            velocity[sel] += _near_block(mesh, panels, sigma, points[sel])
    return TreeField(velocity, bound, pairs / (len(points) * mesh.n_panels))
