"""The fuselage's perturbation field at the rotor disc (Goulos 2012, sec. 5.2.2 and Eq. 5.11).

:class:`FuselageFlow` holds one panelled body (geometry axes, see frames.py), the hub position and
the rotor radius. A flight condition is the free-stream speed, the fuselage incidence and sideslip
and, optionally, the rotor wake: the thesis adds a time-averaged rotor downwash to the onset flow of
the panels that lie under the wake, found by following the skewed wake (skew angle chi from the disc
normal, chi = atan(mu / lambda)) from each panel back to the disc plane; a panel whose wake-line meets
the disc inside its radius gets the downwash, the others only the free stream ("larger wake skew
angles dictate that the wake does not impinge on the fuselage"). The matrix is factorised once per
body; the flow being linear in the onset, the free-stream part of any condition (speed, incidence,
sideslip) combines three unit solutions solved once per body, and the wake part is one solution per
wake condition, cached.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from simulators.rotorcraft.fuselage.frames import DISC_TO_HUB, disc_to_wind, wind_to_geometry
from simulators.rotorcraft.fuselage.influence import exact_velocity
from simulators.rotorcraft.fuselage.mesh import PanelMesh
from simulators.rotorcraft.fuselage.solve import PanelSolver, SourceSolution, panel_velocity

CACHE_DIGITS = 9  # conditions equal to this many significant digits share a cached solution
DISC_GRID = (41, 96)  # radial x azimuthal nodes of the cached disc field (r/R = 0 .. 1.05)


class DiscField:
    """The thesis' (u_bar, v_bar, w_bar) of one condition tabulated on a polar grid of the disc plane
    (r/R = 0 .. 1.05, all azimuths) and interpolated bilinearly in (r, azimuth): the cached field the
    rotor models read per blade element at no panel cost."""

    def __init__(self, flow: FuselageFlow, speed_m_s: float, alpha_f_rad: float, beta_rad: float,
                 alpha_s_rad: float, wake: RotorWake | PanelWake | None,
                 grid: tuple[int, int] = DISC_GRID) -> None:
        from scipy.interpolate import RegularGridInterpolator

        self.radius_m = flow.radius_m
        r = np.linspace(0.0, 1.05, grid[0]) * flow.radius_m
        psi = np.linspace(0.0, 2.0 * np.pi, grid[1] + 1)  # periodic: the last column repeats the first
        rr, pp = np.meshgrid(r, psi[:-1], indexing="ij")
        values = flow.disc_perturbation(rr * np.cos(pp), rr * np.sin(pp), speed_m_s, alpha_f_rad, beta_rad,
                                        alpha_s_rad, wake)
        values = np.concatenate([values, values[:, :1]], axis=1)
        self._interp = RegularGridInterpolator((r, psi), values, bounds_error=False, fill_value=None)

    def at(self, x_m: np.ndarray, y_m: np.ndarray) -> np.ndarray:
        """(u_bar, v_bar, w_bar) (..., 3) at disc points (x downstream, y lateral) from the hub."""
        x, y = np.broadcast_arrays(np.asarray(x_m, float), np.asarray(y_m, float))
        r = np.hypot(x, y)
        psi = np.mod(np.arctan2(y, x), 2.0 * np.pi)
        return self._interp(np.stack([r.ravel(), psi.ravel()], axis=-1)).reshape(x.shape + (3,))

    def hub_axes(self, points_hub_m: np.ndarray) -> np.ndarray:
        """(u, v, w)/V (M, 3) in hub axes (x forward, y starboard, z down) at points given in hub axes,
        projected on the disc plane."""
        points = np.atleast_2d(np.asarray(points_hub_m, dtype=float))
        return self.at(-points[:, 0], points[:, 1]) @ DISC_TO_HUB


@dataclass(frozen=True)
class RotorWake:
    """Time-averaged rotor downwash for the panels' onset flow: induced velocity at the panels under
    the wake (``downwash_m_s``, positive down the shaft) and the wake skew angle from the disc normal."""

    downwash_m_s: float
    skew_rad: float


@dataclass(frozen=True, eq=False)
class PanelWake:
    """A rotor wake given as its onset at every panel centroid (``onset_m_s`` (N, 3), geometry axes,
    m/s; e.g. a trimmed rotor's non-uniform downwash, :func:`.wake.wake_onset`), with its mean
    downwash (positive down) and skew from the disc normal for the report."""

    onset_m_s: np.ndarray
    downwash_m_s: float
    skew_rad: float

    @property
    def panels_under_wake(self) -> int:
        return int(np.any(self.onset_m_s != 0.0, axis=1).sum())


def solid_angle_sum(mesh: PanelMesh, points_m: np.ndarray) -> np.ndarray:
    """Sum over the panels of the signed solid angle they subtend at each point: -4 pi inside a closed
    outward-oriented body, 0 outside (Gauss). The normal velocity of a unit source panel is
    Omega / (4 pi) (its edge terms lie in the panel's plane), so the sum is 4 pi sum_j n_j . v_j."""
    points = np.atleast_2d(np.asarray(points_m, dtype=float))
    n = mesh.n_panels
    out = np.empty(len(points))
    rows = max(1, 200_000 // n)
    for start in range(0, len(points), rows):
        block = points[start:start + rows]
        pi, pj = np.meshgrid(np.arange(len(block)), np.arange(n), indexing="ij")
        v = exact_velocity(mesh, pj.ravel(), block[pi.ravel()])
        normal_v = np.einsum("kj,kj->k", v, mesh.normal[pj.ravel()])
        out[start:start + len(block)] = 4.0 * np.pi * normal_v.reshape(len(block), n).sum(axis=1)
    return out


def inside_body(mesh: PanelMesh, points_m: np.ndarray) -> np.ndarray:
    """True where a point lies inside the closed body."""
    return solid_angle_sum(mesh, points_m) < -2.0 * np.pi


class FuselageFlow:
    """Perturbation velocities of one fuselage at rotor-disc points, cached per flight condition."""

    def __init__(self, mesh: PanelMesh, hub_m: np.ndarray, radius_m: float, solution: str = "exact") -> None:
        self.mesh = mesh
        self.hub_m = np.asarray(hub_m, dtype=float)
        self.radius_m = float(radius_m)
        self.solution = solution
        self.solver = PanelSolver(mesh)
        self._cache: dict[tuple, SourceSolution] = {}
        self._unit: list[SourceSolution] = []
        self._fields: dict[tuple, DiscField] = {}

    # -- geometry ---------------------------------------------------------------------------------
    def disc_to_geometry(self, alpha_f_rad: float, beta_rad: float, alpha_s_rad: float) -> np.ndarray:
        """3x3 matrix from disc axes (t downstream, lateral, n up) to geometry axes."""
        return wind_to_geometry(alpha_f_rad, beta_rad) @ disc_to_wind(alpha_s_rad)

    def disc_points(self, x_m: np.ndarray, y_m: np.ndarray, alpha_f_rad: float, beta_rad: float,
                    alpha_s_rad: float) -> np.ndarray:
        """Geometry-axis positions of disc points at (x downstream, y lateral) from the hub in the disc."""
        local = np.stack(np.broadcast_arrays(np.asarray(x_m, float), np.asarray(y_m, float),
                                             np.zeros(1)), axis=-1).reshape(-1, 3)
        return self.hub_m + local @ self.disc_to_geometry(alpha_f_rad, beta_rad, alpha_s_rad).T

    # -- flow ---------------------------------------------------------------------------------------
    def onset(self, speed_m_s: float, alpha_f_rad: float, beta_rad: float, alpha_s_rad: float,
              wake: RotorWake | None = None) -> np.ndarray:
        """Onset velocity (N, 3) at the panel centroids: free stream plus the downwash under the wake."""
        to_geom = wind_to_geometry(alpha_f_rad, beta_rad)
        onset = np.broadcast_to(speed_m_s * to_geom[:, 0], (self.mesh.n_panels, 3)).copy()
        if wake is not None and wake.downwash_m_s != 0.0:
            disc_normal = self.disc_to_geometry(alpha_f_rad, beta_rad, alpha_s_rad)[:, 2]
            onset[self.under_wake(alpha_f_rad, beta_rad, alpha_s_rad, wake.skew_rad)] -= (
                wake.downwash_m_s * disc_normal)
        return onset

    def under_wake(self, alpha_f_rad: float, beta_rad: float, alpha_s_rad: float,
                   skew_rad: float) -> np.ndarray:
        """Panels whose centroid, followed up the skewed wake to the disc plane, meets the disc."""
        rot = self.disc_to_geometry(alpha_f_rad, beta_rad, alpha_s_rad)
        d = (self.mesh.centroid_m - self.hub_m) @ rot  # disc axes
        s = -d[:, 2] / max(np.cos(skew_rad), 1e-9)       # distance along the wake below the disc
        x_disc = d[:, 0] - s * np.sin(skew_rad)
        return (s > 0.0) & (x_disc**2 + d[:, 1] ** 2 <= self.radius_m**2)

    def unit_solutions(self) -> list[SourceSolution]:
        """Solutions for unit onset along the geometry axes x, y, z (solved once per body): any free
        stream is their combination, the problem being linear in the onset."""
        if not self._unit:
            self._unit = [self.solver.solve(e, self.solution) for e in np.eye(3)]
        return self._unit

    def wake_solution(self, alpha_f_rad: float, beta_rad: float, alpha_s_rad: float,
                      skew_rad: float) -> SourceSolution:
        """Solution for a unit downwash on the panels under the wake (cached per condition)."""
        key = tuple(float(f"{v:.{CACHE_DIGITS}g}") for v in (alpha_f_rad, beta_rad, alpha_s_rad, skew_rad))
        if key not in self._cache:
            wake = RotorWake(downwash_m_s=1.0, skew_rad=skew_rad)
            onset = self.onset(0.0, alpha_f_rad, beta_rad, alpha_s_rad, wake)
            self._cache[key] = self.solver.solve(onset, self.solution)
        return self._cache[key]

    def disc_field(self, speed_m_s: float, alpha_f_rad: float, beta_rad: float = 0.0,
                   alpha_s_rad: float = 0.0, wake: RotorWake | PanelWake | None = None) -> DiscField:
        """The cached :class:`DiscField` of one condition (tabulated once per condition; a
        :class:`PanelWake` is not cached, its onset being no part of the key)."""
        if isinstance(wake, PanelWake):
            return DiscField(self, speed_m_s, alpha_f_rad, beta_rad, alpha_s_rad, wake)
        values = (speed_m_s, alpha_f_rad, beta_rad, alpha_s_rad,
                  wake.downwash_m_s / speed_m_s if wake else 0.0, wake.skew_rad if wake else 0.0)
        key = ("disc",) + tuple(float(f"{v:.{CACHE_DIGITS}g}") for v in values)
        if key not in self._fields:
            self._fields[key] = DiscField(self, speed_m_s, alpha_f_rad, beta_rad, alpha_s_rad, wake)
        return self._fields[key]

    def perturbation_geometry(self, points_m: np.ndarray, speed_m_s: float, alpha_f_rad: float,
                              beta_rad: float = 0.0, alpha_s_rad: float = 0.0,
                              wake: RotorWake | PanelWake | None = None) -> np.ndarray:
        """Perturbation velocity (M, 3, m/s) in geometry axes at M points given in geometry axes."""
        stream = speed_m_s * wind_to_geometry(alpha_f_rad, beta_rad)[:, 0]
        sigma = sum(stream[k] * sol.sigma for k, sol in enumerate(self.unit_solutions()))
        if isinstance(wake, PanelWake):
            sigma = sigma + self.solver.solve(wake.onset_m_s, self.solution).sigma
        elif wake is not None and wake.downwash_m_s != 0.0:
            sol = self.wake_solution(alpha_f_rad, beta_rad, alpha_s_rad, wake.skew_rad)
            sigma = sigma + wake.downwash_m_s * sol.sigma
        # the flow is linear in the strengths: one field evaluation of the combined strengths
        return panel_velocity(self.mesh, sigma, points_m)

    def disc_perturbation(self, x_m: np.ndarray, y_m: np.ndarray, speed_m_s: float, alpha_f_rad: float,
                          beta_rad: float = 0.0, alpha_s_rad: float = 0.0,
                          wake: RotorWake | PanelWake | None = None) -> np.ndarray:
        """The thesis' (u_bar, v_bar, w_bar) (Eq. 5.11; shape (..., 3)) at disc points (x, y) from the
        hub: perturbation velocity / free-stream speed in disc axes (u_bar downstream, w_bar up-wash)."""
        shape = np.broadcast_shapes(np.shape(x_m), np.shape(y_m))
        points = self.disc_points(x_m, y_m, alpha_f_rad, beta_rad, alpha_s_rad)
        v_geom = self.perturbation_geometry(points, speed_m_s, alpha_f_rad, beta_rad, alpha_s_rad, wake)
        rot = self.disc_to_geometry(alpha_f_rad, beta_rad, alpha_s_rad)
        return (v_geom @ rot / speed_m_s).reshape(shape + (3,))

    def hub_axes_perturbation(self, points_hub_m: np.ndarray, speed_m_s: float, alpha_f_rad: float,
                              beta_rad: float = 0.0, alpha_s_rad: float = 0.0,
                              wake: RotorWake | PanelWake | None = None) -> np.ndarray:
        """(u, v, w)/V (M, 3) in the rotor's hub (shaft) axes, x forward, y starboard, z down, at M
        points given in those axes (origin at the hub): the function the rotor models call."""
        points_disc = np.atleast_2d(np.asarray(points_hub_m, dtype=float)) @ DISC_TO_HUB
        rot = self.disc_to_geometry(alpha_f_rad, beta_rad, alpha_s_rad)
        points = self.hub_m + points_disc @ rot.T
        v_geom = self.perturbation_geometry(points, speed_m_s, alpha_f_rad, beta_rad, alpha_s_rad, wake)
        return (v_geom @ rot) @ DISC_TO_HUB / speed_m_s
