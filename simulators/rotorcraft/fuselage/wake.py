"""Non-uniform rotor downwash on the fuselage (Goulos 2012, sec. 5.2.2), fed from the rotor's inflow.

The thesis adds the time-averaged rotor downwash to the onset flow of the panels that the wake
impinges on. Here the wake is a straight skewed column: each panel centroid p is followed back along
the wake transport direction d (the mean velocity of the air leaving the disc: the relative wind plus
the induced velocity at the disc, so that the skew from the disc normal is chi = atan(mu / lambda),
sec. 5.2.2) to the disc plane; if it meets the disc at q inside the radius, the panel gets the induced
velocity of the disc at q, v_i(q), directed down the disc normal, times a development factor f(s) at
its depth s below the disc:

- ``development="disc"``: f = 1 (the disc value carried unchanged: with a uniform v_i this is the
  original model, :meth:`field.FuselageFlow.onset` with :class:`field.RotorWake`);
- ``development="momentum"``: f = 1 + s / sqrt(s^2 + R^2), the axial induced velocity of a uniformly
  loaded actuator disc (the semi-infinite vortex cylinder of strength 2 v_i per unit length: v_i at
  the disc, 2 v_i far below it, the momentum-theory far-wake doubling; Leishman 2006, sec. 2.14 /
  Johnson 1980, sec. 4.1).

The column's edge is the disc's rim carried along d. A panel counts with the fraction of it under the
column (:func:`column_fraction`: its corners' footprints on the disc, the radial extent inside the rim),
not by its centroid alone: the centroid test switches a whole panel on or off when the rim crosses it,
so that the wake term jumps with the trimmed attitude and the fixed point of :mod:`.wake_fixed_point`
need not exist (a two-cycle at the rim was found on the deck, docs/fuselage.md, session 9); with the
fraction the term is continuous in the wake direction and equals the centroid test wherever no panel
straddles the rim.

The disc distribution v_i(x, y) is :class:`DiscInflow`: uniform (level 1's and level 3's momentum
inflow) or Drees' linear variation (level 1's ``inflow: drees``, Drees 1949, Leishman 2006 Table 3.2).
:class:`TabulatedDiscInflow` carries any distribution given on a polar grid of the disc: the Peters-He
wake of the level-3 free-flight trim (its induced inflow at the trim's final inflow states,
:mod:`.wake_trims`).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from simulators.rotorcraft.rotor.level1.inflow import drees_coefficients

DEVELOPMENTS = ("disc", "momentum")


@dataclass(frozen=True)
class DiscInflow:
    """Induced velocity (m/s, positive down through the disc) over a disc of radius ``radius_m``:
    v_i(x, y) = v0 (1 + kx x / R + ky y / R), x downstream (the tail side, azimuth 0), y to starboard
    (azimuth 90 deg of a rotor turning anticlockwise seen from above), both from the hub in the disc."""

    v0_m_s: float
    radius_m: float
    kx: float = 0.0
    ky: float = 0.0

    @classmethod
    def drees(cls, lambda_i: float, mu: float, lambda_total: float, tip_speed_m_s: float,
              radius_m: float) -> DiscInflow:
        """Drees' linear inflow of a rotor with mean induced inflow ratio ``lambda_i``, advance ratio
        ``mu`` and total inflow ratio ``lambda_total`` (level 1's coefficients)."""
        kx, ky = drees_coefficients(mu, lambda_total)
        return cls(lambda_i * tip_speed_m_s, radius_m, float(kx), float(ky))

    def at(self, x_m: np.ndarray, y_m: np.ndarray) -> np.ndarray:
        return self.v0_m_s * (1.0 + (self.kx * np.asarray(x_m) + self.ky * np.asarray(y_m)) / self.radius_m)


@dataclass(frozen=True, eq=False)
class TabulatedDiscInflow:
    """Induced velocity (m/s, positive down) tabulated at radii ``r_m`` (from 0 to the disc radius) and
    azimuths ``psi_rad`` (from the tail towards starboard, ``n_psi`` values over one turn, uniformly
    spaced from 0), ``values_m_s`` (n_r, n_psi), interpolated bilinearly (periodic in azimuth);
    ``v0_m_s`` is its area-weighted mean (the transport of the wake)."""

    r_m: np.ndarray
    psi_rad: np.ndarray
    values_m_s: np.ndarray

    @property
    def radius_m(self) -> float:
        return float(self.r_m[-1])

    @property
    def v0_m_s(self) -> float:
        weights = np.gradient(self.r_m) * self.r_m
        return float(np.sum(self.values_m_s.mean(axis=1) * weights) / np.sum(weights))

    def at(self, x_m: np.ndarray, y_m: np.ndarray) -> np.ndarray:
        from scipy.interpolate import RegularGridInterpolator

        psi = np.append(self.psi_rad, 2.0 * np.pi)
        table = np.concatenate([self.values_m_s, self.values_m_s[:, :1]], axis=1)
        interp = RegularGridInterpolator((self.r_m, psi), table, bounds_error=False, fill_value=None)
        x, y = np.broadcast_arrays(np.asarray(x_m, float), np.asarray(y_m, float))
        query = np.stack([np.minimum(np.hypot(x, y), self.radius_m).ravel(),
                          np.mod(np.arctan2(y, x), 2.0 * np.pi).ravel()], axis=-1)
        return interp(query).reshape(x.shape)


def development_factor(depth_m: np.ndarray, radius_m: float, development: str) -> np.ndarray:
    """f(s): the wake's induced velocity at depth s below the disc over its value at the disc."""
    if development not in DEVELOPMENTS:
        raise ValueError(f"development must be one of {DEVELOPMENTS}, got {development!r}")
    s = np.maximum(np.asarray(depth_m, dtype=float), 0.0)
    return np.ones_like(s) if development == "disc" else 1.0 + s / np.sqrt(s * s + radius_m * radius_m)


@dataclass(frozen=True)
class WakeImpingement:
    """Where the wake lines of the panel centroids meet the disc: ``hit`` (N,) panels under the wake
    (at least in part), ``fraction`` (N,) the part of each under it (:func:`column_fraction`; the
    centroid test, 0 or 1, without corners), disc coordinates ``x_m``, ``y_m`` (N,) of the meeting
    points and the depth ``depth_m`` (N,) of the centroid below the disc plane."""

    hit: np.ndarray
    x_m: np.ndarray
    y_m: np.ndarray
    depth_m: np.ndarray
    fraction: np.ndarray


def column_fraction(corners_disc: np.ndarray, centroids_disc: np.ndarray, directions: np.ndarray,
                    radius_m: float) -> np.ndarray:
    """(K, P): the part of each panel under the wake column of each of K transport directions
    (``directions`` (K, 3) unit, disc axes; a row with a non-negative normal component has no column on
    the body). Panels with the centroid above the disc plane get 0. A panel whose corners' footprints
    (each corner followed back along d to the disc plane) lie all inside / outside the rim gets 1 / 0;
    one straddling the rim gets the radial part of its footprint inside, (R - rho_min) / (rho_max -
    rho_min), a linear estimate of its area fraction that is continuous in d. Only the panels within
    reach of the rim (centroid footprint within the largest corner offset, stretched by the projection
    along d: |e| (1 + 1 / |d_n|)) are projected corner by corner."""
    d = np.atleast_2d(np.asarray(directions, dtype=float))
    down = d[:, 2] < 0.0
    dz = np.where(down, d[:, 2], -1.0)
    cz = centroids_disc[:, 2]
    t = cz[None, :] / dz[:, None]                                         # > 0 below the disc
    x = centroids_disc[None, :, 0] - t * d[:, :1]
    y = centroids_disc[None, :, 1] - t * d[:, 1:2]
    rho = np.hypot(x, y)
    valid = down[:, None] & (cz < 0.0)[None, :]
    fraction = np.where(valid & (rho <= radius_m), 1.0, 0.0)
    offset = np.max(np.linalg.norm(corners_disc - centroids_disc[:, None, :], axis=-1), axis=1)   # (P,)
    reach = offset[None, :] * (1.0 + 1.0 / np.abs(dz))[:, None]
    kk, pp = np.nonzero(valid & (np.abs(rho - radius_m) < reach))
    if kk.size:
        corners = corners_disc[pp]                                        # (M, 4, 3)
        tc = corners[..., 2] / dz[kk, None]
        rc = np.hypot(corners[..., 0] - tc * d[kk, 0, None], corners[..., 1] - tc * d[kk, 1, None])
        lo, hi = rc.min(axis=1), rc.max(axis=1)
        fraction[kk, pp] = np.clip((radius_m - lo) / np.maximum(hi - lo, 1e-12 * radius_m), 0.0, 1.0)
    return fraction


def impingement(centroids_m: np.ndarray, hub_m: np.ndarray, disc_to_geometry: np.ndarray, radius_m: float,
                transport_disc: np.ndarray, corners_m: np.ndarray | None = None) -> WakeImpingement:
    """Follow each centroid back along the wake transport direction ``transport_disc`` (disc axes: t
    downstream, lateral, n up; its n component negative) to the disc plane; with the panels'
    ``corners_m`` (N, 4, 3) the fraction under the column is :func:`column_fraction`'s, without them
    the centroid test."""
    d = (np.asarray(centroids_m) - hub_m) @ disc_to_geometry          # centroids in disc axes
    direction = np.asarray(transport_disc, dtype=float)
    if direction[2] >= 0.0:
        raise ValueError("the wake must leave the disc downwards (negative normal component)")
    t = d[:, 2] / direction[2]                                          # > 0 below the disc
    x = d[:, 0] - t * direction[0]
    y = d[:, 1] - t * direction[1]
    if corners_m is None:
        fraction = ((t > 0.0) & (x * x + y * y <= radius_m * radius_m)).astype(float)
    else:
        fraction = column_fraction((np.asarray(corners_m) - hub_m) @ disc_to_geometry, d, direction[None],
                                   radius_m)[0]
    return WakeImpingement(fraction > 0.0, x, y, -d[:, 2], fraction)


def wake_onset(centroids_m: np.ndarray, hub_m: np.ndarray, disc_to_geometry: np.ndarray,
               inflow: DiscInflow, transport_disc: np.ndarray, development: str = "disc",
               corners_m: np.ndarray | None = None) -> np.ndarray:
    """Onset velocity (N, 3, geometry axes, m/s) that the wake adds at the panel centroids: minus
    v_i(q) f(s) times the disc normal, times the part of the panel under the wake (:func:`impingement`),
    zero elsewhere."""
    hit = impingement(centroids_m, hub_m, disc_to_geometry, inflow.radius_m, transport_disc, corners_m)
    speed = np.where(hit.hit, inflow.at(hit.x_m, hit.y_m)
                     * development_factor(hit.depth_m, inflow.radius_m, development), 0.0) * hit.fraction
    return -speed[:, None] * disc_to_geometry[:, 2][None, :]


def transport_from_skew(skew_rad: float) -> np.ndarray:
    """Unit wake direction in disc axes for a skew angle from the normal, downstream in the t-n plane."""
    return np.array([np.sin(skew_rad), 0.0, -np.cos(skew_rad)])
