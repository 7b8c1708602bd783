"""Influence of constant-strength planar source panels: potential and velocity (thesis Eqs. 5.8-5.10).

A panel j of unit source strength per unit area has the potential (thesis Eq. 5.9)

    B_j(P) = -1/(4 pi) * integral over S_j of dS / r,

and the velocity is its gradient (Eq. 5.10). The closed forms are those of Hess & Smith (1967, "Calculation
of potential flow about arbitrary bodies", Prog. Aero. Sci. 8, Eqs. 4.9-4.22), written here without a
local frame: with R_k the vector from P to corner k, r_k = |R_k|, d_k the length of edge k (corner k
to k+1), m_k its in-plane outward normal, n the panel normal and z = n . (P - corner 1),

    L_k   = ln((r_k + r_{k+1} + d_k) / (r_k + r_{k+1} - d_k))      (line integral of 1/r along edge k)
    Omega = signed solid angle of the panel seen from P (Van Oosterom & Strackee 1983), > 0 for z > 0
    integral dS / r = sum_k (m_k . R_k) L_k - z Omega
    velocity        = 1/(4 pi) * (sum_k L_k m_k + Omega n).

On the panel itself (P at its centroid, approached from outside) Omega = 2 pi, the normal velocity sigma/2.
Far from a panel its expansion about the centroid c is used (Hess & Smith's multipole zones): the point
source A/rho plus the quadrupole of the second moments Q = integral s s^T dS,
    integral dS / r ~ A/rho + 1/2 (3 rho.Q.rho / rho^5 - tr Q / rho^3),      rho = P - c,
within ``far_ratio`` panel diameters and the point source alone beyond.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from simulators.rotorcraft.fuselage.mesh import PanelMesh

FOUR_PI = 4.0 * np.pi
# zone limits in panel diameters (largest corner distance) from the centroid, as Hess & Smith's three
# zones: per pair the quadrupole is within 0.2 % of the exact velocity beyond 2.5 diameters and the
# point source within 0.5 % beyond 5 (measured over all directions, tests/fuselage/test_influence.py)
NEAR_RATIO = 2.5   # exact closed form within this many panel diameters of the centroid
FAR_RATIO = 5.0    # point source alone beyond this many diameters; with the quadrupole in between
CHUNK_PAIRS = 2_000_000  # point x panel pairs per block (bounds the memory of the dense arrays)


def _exact_terms(corners: np.ndarray, edge_normals: np.ndarray, normal: np.ndarray,
                 points: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """For K (panel, point) pairs: the edge logarithms L (K, 4), the signed solid angle (K,) and the
    vectors R from the points to the corners (K, 4, 3)."""
    rvec = corners - points[:, None, :]
    r = np.sqrt(np.einsum("kej,kej->ke", rvec, rvec))
    r_next = np.roll(r, -1, axis=1)
    edge = np.roll(corners, -1, axis=1) - corners
    d = np.sqrt(np.einsum("kej,kej->ke", edge, edge))
    s = r + r_next
    tiny = 1e-12 * (s + 1e-300)
    log = np.log((s + d + tiny) / np.maximum(s - d, tiny))
    omega = np.zeros(len(points))
    for i, j, k in ((0, 1, 2), (0, 2, 3)):
        a, b, c = rvec[:, i], rvec[:, j], rvec[:, k]
        ra, rb, rc = r[:, i], r[:, j], r[:, k]
        num = np.einsum("ki,ki->k", a, np.cross(b, c))
        den = (ra * rb * rc + np.einsum("ki,ki->k", a, b) * rc + np.einsum("ki,ki->k", a, c) * rb
               + np.einsum("ki,ki->k", b, c) * ra)
        omega -= 2.0 * np.arctan2(num, den)
    # a point in the panel's plane: the solid angle of its outer side (2 pi inside the panel, 0 outside;
    # inside = on the inner side of every edge)
    z = -np.einsum("kj,kj->k", rvec[:, 0], normal)
    scale = np.max(r, axis=1)
    in_plane = np.abs(z) <= 1e-12 * scale
    inside = np.all(np.einsum("kej,kej->ke", edge_normals, rvec) >= -1e-12 * scale[:, None], axis=1)
    omega = np.where(in_plane, np.where(inside, 2.0 * np.pi, 0.0), omega)
    return log, omega, rvec


def exact_potential(mesh: PanelMesh, panel: np.ndarray, points: np.ndarray) -> np.ndarray:
    """B_j(P) of thesis Eq. 5.9 for pairs (panel[k], points[k]), Hess-Smith closed form."""
    corners = mesh.planar_corners_m[panel]
    m = mesh.edge_normals[panel]
    n = mesh.normal[panel]
    log, omega, rvec = _exact_terms(corners, m, n, points)
    z = -np.einsum("kj,kj->k", rvec[:, 0], n)
    integral = np.einsum("kej,kej,ke->k", m, rvec, log) - z * omega
    return -integral / FOUR_PI


def exact_velocity(mesh: PanelMesh, panel: np.ndarray, points: np.ndarray) -> np.ndarray:
    """Velocity (K, 3) induced at points[k] by panel[k] of unit strength, Hess-Smith closed form."""
    corners = mesh.planar_corners_m[panel]
    m = mesh.edge_normals[panel]
    n = mesh.normal[panel]
    log, omega, _ = _exact_terms(corners, m, n, points)
    return (np.einsum("ke,kej->kj", log, m) + omega[:, None] * n) / FOUR_PI


def multipole_velocity(mesh: PanelMesh, panel: np.ndarray, points: np.ndarray,
                       quadrupole: bool = True) -> np.ndarray:
    """Far-field velocity (K, 3) of unit-strength panels: point source (+ quadrupole) at the centroid."""
    rho = points - mesh.centroid_m[panel]
    r2 = np.einsum("kj,kj->k", rho, rho)
    r = np.sqrt(r2)
    inv3 = 1.0 / (r2 * r)
    v = mesh.area_m2[panel][:, None] * rho * inv3[:, None]
    if quadrupole:
        q = mesh.second_moment_m4.reshape(-1, 9)[panel]  # gathered rows of the symmetric 3 x 3
        x, y, z = rho[:, 0], rho[:, 1], rho[:, 2]
        q_rho = np.stack([q[:, 0] * x + q[:, 1] * y + q[:, 2] * z,
                          q[:, 1] * x + q[:, 4] * y + q[:, 5] * z,
                          q[:, 2] * x + q[:, 5] * y + q[:, 8] * z], axis=1)
        rho_q_rho = np.einsum("ki,ki->k", rho, q_rho)
        trace = q[:, 0] + q[:, 4] + q[:, 8]
        inv5 = inv3 / r2
        grad = 0.5 * (6.0 * q_rho * inv5[:, None] - 15.0 * (rho_q_rho * inv5 / r2)[:, None] * rho
                      + 3.0 * (trace * inv5)[:, None] * rho)
        v = v - grad
    return v / FOUR_PI


def _close_velocity(mesh: PanelMesh, panel: np.ndarray, points: np.ndarray, near_ratio: float) -> np.ndarray:
    """Unit-strength velocity (K, 3) of K close (panel, point) pairs: the exact closed form within
    ``near_ratio`` panel diameters, point source plus quadrupole beyond."""
    offset = points - mesh.centroid_m[panel]
    dist = np.sqrt(np.einsum("kj,kj->k", offset, offset)) / mesh.diameter_m[panel]
    exact = dist < near_ratio
    out = np.empty((len(panel), 3))
    sel = np.nonzero(exact)[0]
    if sel.size:
        out[sel] = exact_velocity(mesh, panel[sel], points[sel])
    sel = np.nonzero(~exact)[0]
    if sel.size:
        out[sel] = multipole_velocity(mesh, panel[sel], points[sel], quadrupole=True)
    return out


def _squared_distances(p: np.ndarray, c: np.ndarray, c2: np.ndarray, floor: float) -> np.ndarray:
    """|p_i - c_j|^2 (B, N) from one matrix product, |p|^2 + |c|^2 - 2 p.c, at least ``floor``."""
    r2 = p @ c.T
    r2 *= -2.0
    r2 += c2[None, :]
    r2 += np.einsum("ij,ij->i", p, p)[:, None]
    return np.maximum(r2, floor, out=r2)


def _point_source_blocks(mesh: PanelMesh, points: np.ndarray, far_ratio: float, chunk: int = CHUNK_PAIRS):
    """Yield (start, block points, 1/r^3 (B, N) with zeros at close pairs, close pair indices) over
    blocks of points; r^2 from one matrix product, |p|^2 + |c|^2 - 2 p.c."""
    c = mesh.centroid_m
    c2 = np.einsum("ij,ij->i", c, c)
    limit2 = (far_ratio * mesh.diameter_m) ** 2
    rows = max(1, chunk // mesh.n_panels)
    for start in range(0, len(points), rows):
        p = points[start:start + rows]
        r2 = _squared_distances(p, c, c2, 0.0)
        close = r2 < limit2[None, :]
        r3 = np.sqrt(r2)
        r3 *= r2
        inv3 = np.divide(1.0, r3, out=np.zeros_like(r3), where=~close)
        yield start, p, inv3, np.nonzero(close)


@dataclass(frozen=True, eq=False)
class SelfInfluence:
    """The panels' influence on their own centroids (outer side), for the solve and the surface
    velocity: 1/r^3 of every far pair (N, N; zero for close pairs) and the unit-strength velocities
    (K, 3) of the K close pairs (within ``far_ratio`` diameters) with their indices."""

    mesh: PanelMesh
    inv3: np.ndarray
    rows: np.ndarray
    cols: np.ndarray
    close_velocity: np.ndarray

    @classmethod
    def build(cls, mesh: PanelMesh, near_ratio: float = NEAR_RATIO, far_ratio: float = FAR_RATIO):
        n = mesh.n_panels
        _, p, inv3, (pi, pj) = next(_point_source_blocks(mesh, mesh.centroid_m, far_ratio, chunk=n * n))
        return cls(mesh, inv3, pi, pj, _close_velocity(mesh, pj, p[pi], near_ratio))

    def normal_matrix(self) -> np.ndarray:
        """n_i . v_ij (N, N) at unit strengths (the tangency matrix of the exact solve)."""
        mesh = self.mesh
        c, normal = mesh.centroid_m, mesh.normal
        out = normal @ c.T
        out *= -1.0
        out += np.einsum("ij,ij->i", normal, c)[:, None]
        out *= self.inv3
        out *= (mesh.area_m2 / FOUR_PI)[None, :]
        out[self.rows, self.cols] = np.einsum("kj,kj->k", self.close_velocity, normal[self.rows])
        return out

    def velocity(self, sigma: np.ndarray) -> np.ndarray:
        """Induced velocity (N, 3) at the centroids (outer side) for the strengths ``sigma``."""
        mesh = self.mesh
        c = mesh.centroid_m
        q = sigma * mesh.area_m2 / FOUR_PI
        out = c * (self.inv3 @ q)[:, None] - self.inv3 @ (q[:, None] * c)
        contribution = self.close_velocity * sigma[self.cols][:, None]
        for k in range(3):
            out[:, k] += np.bincount(self.rows, weights=contribution[:, k], minlength=mesh.n_panels)
        return out


def normal_matrix_rows(mesh: PanelMesh, rows: np.ndarray, near_ratio: float = NEAR_RATIO,
                       far_ratio: float = FAR_RATIO) -> np.ndarray:
    """Rows ``rows`` of the tangency matrix n_i . v_ij (len(rows), N) at unit strengths, the same zones
    as :meth:`SelfInfluence.normal_matrix` (for a solve that needs only some rows: mirror_solve.py)."""
    c, normal = mesh.centroid_m, mesh.normal
    p, n_rows = c[rows], normal[rows]
    _, _, inv3, (pi, pj) = next(_point_source_blocks(mesh, p, far_ratio, chunk=len(rows) * mesh.n_panels))
    out = n_rows @ c.T
    out *= -1.0
    out += np.einsum("ij,ij->i", n_rows, p)[:, None]
    out *= inv3
    out *= (mesh.area_m2 / FOUR_PI)[None, :]
    out[pi, pj] = np.einsum("kj,kj->k", _close_velocity(mesh, pj, p[pi], near_ratio), n_rows[pi])
    return out


def velocity_matrix(mesh: PanelMesh, points: np.ndarray, near_ratio: float = NEAR_RATIO) -> np.ndarray:
    """Velocity (M, 3, N) at M points per unit strength of each of the N panels: the exact closed form
    within ``near_ratio`` panel diameters, point source plus quadrupole beyond (every pair; for the
    fixed points of a rotor grid, computed once)."""
    points = np.atleast_2d(np.asarray(points, dtype=float))
    out = np.empty((len(points), mesh.n_panels, 3))
    rows = max(1, CHUNK_PAIRS // (4 * mesh.n_panels))
    for start in range(0, len(points), rows):
        block = points[start:start + rows]
        pi, pj = np.meshgrid(np.arange(len(block)), np.arange(mesh.n_panels), indexing="ij")
        v = _close_velocity(mesh, pj.ravel(), block[pi.ravel()], near_ratio)
        out[start:start + len(block)] = v.reshape(len(block), mesh.n_panels, 3)
    return out.transpose(0, 2, 1)


def _close_pairs(mesh: PanelMesh, points: np.ndarray, far_ratio: float) -> tuple[np.ndarray, np.ndarray]:
    """(point index, panel index) of every pair closer than ``far_ratio`` panel diameters (k-d tree)."""
    from scipy.spatial import cKDTree

    lists = cKDTree(points).query_ball_point(mesh.centroid_m, r=far_ratio * mesh.diameter_m,
                                             return_sorted=False)
    counts = np.fromiter((len(x) for x in lists), dtype=np.int64, count=len(lists))
    if counts.sum() == 0:
        return np.zeros(0, dtype=np.int64), np.zeros(0, dtype=np.int64)
    return np.concatenate([np.asarray(x, dtype=np.int64) for x in lists if x]), np.repeat(
        np.arange(mesh.n_panels), counts)


def induced_velocity(mesh: PanelMesh, strengths: np.ndarray, points: np.ndarray, *,
                     near_ratio: float = NEAR_RATIO, far_ratio: float = FAR_RATIO) -> np.ndarray:
    """Perturbation velocity (M, 3) of the source panels with the given strengths at M field points.

    The point-source part of every pair is dense array algebra (r^2 from one matrix product); the pairs
    within ``far_ratio`` panel diameters, found with a k-d tree, are then corrected to the quadrupole or
    exact value, so the cost of the corrections scales with the number of close pairs. A point on a
    panel's centroid gets that panel's outer-side value."""
    points = np.asarray(points, dtype=float)
    sigma = np.asarray(strengths, dtype=float)
    c = mesh.centroid_m
    q = sigma * mesh.area_m2 / FOUR_PI
    c2 = np.einsum("ij,ij->i", c, c)
    floor = (1e-6 * float(mesh.diameter_m.mean())) ** 2
    out = np.empty((len(points), 3))
    rows = max(1, CHUNK_PAIRS // mesh.n_panels)
    for start in range(0, len(points), rows):
        p = points[start:start + rows]
        w = _squared_distances(p, c, c2, floor)
        w *= np.sqrt(w)
        np.divide(q[None, :], w, out=w)
        out[start:start + len(p)] = p * w.sum(axis=1)[:, None] - w @ c
    return out + close_corrections(mesh, sigma, points, near_ratio, far_ratio)


def close_corrections(mesh: PanelMesh, sigma: np.ndarray, points: np.ndarray, near_ratio: float,
                      far_ratio: float) -> np.ndarray:
    """Velocity (M, 3) to add to the point-source sum of the panels: for every pair within
    ``far_ratio`` panel diameters, the quadrupole or exact value minus the point source."""
    out = np.zeros((len(points), 3))
    pi, pj = _close_pairs(mesh, points, far_ratio)
    if pi.size == 0:
        return out
    c = mesh.centroid_m
    floor = (1e-6 * float(mesh.diameter_m.mean())) ** 2
    q = sigma * mesh.area_m2 / FOUR_PI
    rho = points[pi] - c[pj]
    r2 = np.maximum(np.einsum("kj,kj->k", rho, rho), floor)
    point_source = rho * (q[pj] / (r2 * np.sqrt(r2)))[:, None]
    correction = _close_velocity(mesh, pj, points[pi], near_ratio) * sigma[pj][:, None] - point_source
    for k in range(3):
        out[:, k] = np.bincount(pi, weights=correction[:, k], minlength=len(points))
    return out
