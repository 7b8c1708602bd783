"""Planar quadrilateral source panels: geometry and mesh checks (Hess & Smith 1967, sec. 4).

A panel is given by four corner points ordered counter-clockwise seen from outside the body (a
triangle repeats one corner). As in Hess & Smith, a slightly warped quadrilateral is replaced by the
plane quadrilateral obtained by projecting its corners on the plane through their mean, whose normal
is the cross product of the diagonals; the panel's centroid, area and local frame are those of the
projected panel. Checks: zero-area panels, open meshes (an edge not shared by exactly one other panel
running the opposite way) and inverted meshes (normals pointing into the body: negative enclosed
volume), each raising :class:`simulators.errors.InputError` naming the file and key.
"""

from __future__ import annotations

from dataclasses import dataclass
from functools import cached_property
from pathlib import Path

import numpy as np

from simulators.errors import InputError

# a panel is degenerate below this area relative to the mean panel area; an edge is collapsed (the
# panel is a triangle) below this length relative to the panel's diameter
ZERO_AREA_RATIO = 1e-9
COLLAPSED_EDGE_RATIO = 1e-9
#: the farthest a corner may lie from the geometry origin (a fuselage is metres long; 1e300 overflowed)
MAX_COORDINATE_M = 1e4


@dataclass(frozen=True, eq=False)
class PanelMesh:
    """``corners_m``: (N, 4, 3) panel corners, counter-clockwise seen from outside."""

    corners_m: np.ndarray

    @cached_property
    def _diagonal_cross(self) -> np.ndarray:
        c = self.corners_m
        return np.cross(c[:, 2] - c[:, 0], c[:, 3] - c[:, 1])

    @property
    def n_panels(self) -> int:
        return int(self.corners_m.shape[0])

    @cached_property
    def area_m2(self) -> np.ndarray:
        """Area of the projected panel: half the norm of the diagonals' cross product."""
        return 0.5 * np.linalg.norm(self._diagonal_cross, axis=1)

    @cached_property
    def normal(self) -> np.ndarray:
        """Unit outward normal: the diagonals' cross product (Hess & Smith 1967, Eq. 4.1)."""
        norm = np.linalg.norm(self._diagonal_cross, axis=1, keepdims=True)
        return self._diagonal_cross / np.where(norm > 0.0, norm, 1.0)

    @cached_property
    def planar_corners_m(self) -> np.ndarray:
        """Corners projected on the mean plane of the panel (N, 4, 3)."""
        mean = self.corners_m.mean(axis=1, keepdims=True)
        height = np.einsum("nkj,nj->nk", self.corners_m - mean, self.normal)
        return self.corners_m - height[..., None] * self.normal[:, None, :]

    @cached_property
    def warp_m(self) -> np.ndarray:
        """Largest distance of a corner from the panel's mean plane."""
        offset = self.corners_m - self.planar_corners_m
        return np.abs(np.einsum("nkj,nj->nk", offset, self.normal)).max(axis=1)

    @cached_property
    def centroid_m(self) -> np.ndarray:
        """Area centroid of the projected panel (two triangles 1-2-3 and 1-3-4)."""
        p = self.planar_corners_m
        a1 = 0.5 * np.linalg.norm(np.cross(p[:, 1] - p[:, 0], p[:, 2] - p[:, 0]), axis=1)
        a2 = 0.5 * np.linalg.norm(np.cross(p[:, 2] - p[:, 0], p[:, 3] - p[:, 0]), axis=1)
        c1 = (p[:, 0] + p[:, 1] + p[:, 2]) / 3.0
        c2 = (p[:, 0] + p[:, 2] + p[:, 3]) / 3.0
        total = np.where(a1 + a2 > 0.0, a1 + a2, 1.0)
        return (a1[:, None] * c1 + a2[:, None] * c2) / total[:, None]

    @cached_property
    def diameter_m(self) -> np.ndarray:
        """Largest corner-to-corner distance (both diagonals and all edges)."""
        p = self.planar_corners_m
        d = np.linalg.norm(p[:, :, None, :] - p[:, None, :, :], axis=-1)
        return d.reshape(len(p), -1).max(axis=1)

    @cached_property
    def frame(self) -> np.ndarray:
        """Local panel frame (N, 3, 3): rows l (along diagonal 1-3), m = n x l, n (Hess & Smith 1967)."""
        p = self.planar_corners_m
        lvec = p[:, 2] - p[:, 0]
        lvec /= np.linalg.norm(lvec, axis=1, keepdims=True)
        mvec = np.cross(self.normal, lvec)
        return np.stack([lvec, mvec, self.normal], axis=1)

    @cached_property
    def edge_normals(self) -> np.ndarray:
        """In-plane unit normals of the four edges pointing out of the panel (N, 4, 3); zero for a
        collapsed edge (a triangle)."""
        p = self.planar_corners_m
        edge = np.roll(p, -1, axis=1) - p
        length = np.linalg.norm(edge, axis=-1, keepdims=True)
        out = np.cross(edge, self.normal[:, None, :])
        collapsed = length <= COLLAPSED_EDGE_RATIO * self.diameter_m[:, None, None]
        return np.where(collapsed, 0.0, out / np.where(collapsed, 1.0, length))

    @cached_property
    def second_moment_m4(self) -> np.ndarray:
        """Second moments of area about the centroid (N, 3, 3): integral of s s^T over the panel."""
        p = self.planar_corners_m - self.centroid_m[:, None, :]
        moment = np.zeros((len(p), 3, 3))
        for tri in ((0, 1, 2), (0, 2, 3)):
            v = p[:, list(tri)]
            area = 0.5 * np.linalg.norm(np.cross(v[:, 1] - v[:, 0], v[:, 2] - v[:, 0]), axis=1)
            s = v.sum(axis=1)
            moment += (area / 12.0)[:, None, None] * (
                np.einsum("nki,nkj->nij", v, v) + np.einsum("ni,nj->nij", s, s)
            )
        return moment

    @property
    def enclosed_volume_m3(self) -> float:
        """Volume enclosed by the mesh (divergence theorem): positive for outward normals."""
        return float(np.sum(self.area_m2 * np.einsum("ij,ij->i", self.centroid_m, self.normal)) / 3.0)

    def transformed(self, rotation: np.ndarray, offset_m: np.ndarray | None = None) -> PanelMesh:
        """The mesh rotated by the 3x3 ``rotation`` (x' = R x) and then shifted by ``offset_m``."""
        corners = self.corners_m @ np.asarray(rotation).T
        if offset_m is not None:
            corners = corners + np.asarray(offset_m)
        return PanelMesh(corners)


def check_mesh(mesh: PanelMesh, file: str | Path | None, key: str) -> PanelMesh:
    """Raise InputError unless the mesh is closed, outward-oriented and free of zero-area panels."""
    corners = np.asarray(mesh.corners_m, dtype=float)
    if corners.ndim != 3 or corners.shape[1:] != (4, 3) or len(corners) < 4:
        raise InputError(file, key, "at least 4 panels of 4 corners with x, y, z each", got=corners.shape)
    if not np.all(np.isfinite(corners)):
        raise InputError(file, key, "finite corner coordinates", got="NaN or infinity")
    if np.abs(corners).max() > MAX_COORDINATE_M:  # 1e300 m: areas and volume overflowed to NaN, accepted
        raise InputError(file, key, f"corner coordinates within {MAX_COORDINATE_M:g} m of the origin",
                         got=f"{np.abs(corners).max():.4g} m")
    area = mesh.area_m2
    tiny = area <= ZERO_AREA_RATIO * max(float(area.mean()), np.finfo(float).tiny)
    if np.any(tiny):
        first = int(np.argmax(tiny))
        raise InputError(file, key, "panels of non-zero area", got=f"panel {first} has zero area")
    unmatched = _unmatched_edges(corners, mesh.diameter_m)
    if unmatched:
        raise InputError(
            file, key, "a closed mesh (every edge shared by two panels running opposite ways)",
            got=f"{unmatched} unmatched edges (an open or inconsistently ordered mesh)",
        )
    if not mesh.enclosed_volume_m3 > 0.0:  # NaN included
        raise InputError(
            file, key, "panel corners counter-clockwise seen from outside (outward normals)",
            got=f"an inverted mesh (enclosed volume {mesh.enclosed_volume_m3:.4g} m^3)",
        )
    return mesh


def _unmatched_edges(corners: np.ndarray, diameter: np.ndarray) -> int:
    """Count directed edges without a reversed twin; corners are merged on a grid of 1e-6 of the
    smallest panel diameter, collapsed edges are ignored."""
    tolerance = 1e-6 * float(diameter.min())
    _, ids = np.unique(np.round(corners.reshape(-1, 3) / tolerance).astype(np.int64), axis=0,
                       return_inverse=True)
    ids = ids.reshape(-1, 4)
    start, end = ids.ravel(), np.roll(ids, -1, axis=1).ravel()
    keep = start != end
    start, end = start[keep], end[keep]
    n_points = int(ids.max()) + 1
    forward = start * n_points + end
    backward = end * n_points + start
    f_keys, f_counts = np.unique(forward, return_counts=True)
    b_keys = np.unique(backward)
    if np.any(f_counts > 1):
        return int(np.sum(f_counts[f_counts > 1]))
    return int(np.setxor1d(f_keys, b_keys).size)
