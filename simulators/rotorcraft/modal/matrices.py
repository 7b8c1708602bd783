"""Lagrangian inter-modal coupling matrices of a rotating blade (Goulos 2012, section 3.2.2).

For one bending direction with assumed functions ``phi_i(r)`` (Bernoulli-Euler modes of Appendix A,
moved to the radius domain by Eq. A.3):

* inertia ``m_ij = int rhoA phi_i phi_j dr`` (Eq. 3.15a);
* elastic ``k_ij = int EI phi_i'' phi_j'' dr`` (Eq. 3.15b);
* hub spring ``f_ij = K phi_i'(eR) phi_j'(eR)`` (Eq. 3.15c);
* centrifugal stiffening ``I_ij = int rhoA Omega^2 r a_ij(r) dr`` with
  ``a_ij(r) = int_eR^r phi_i' phi_j' d xi`` (Eqs. 3.25, 3.28a), and for lag additionally
  ``- Omega^2 m_ij`` (Eq. 3.28b).

Exchanging the order of integration in Eq. (3.28a) gives the equivalent single integral
``I_ij = int_eR^R T(r) phi_i'(r) phi_j'(r) dr`` with the centrifugal tension
``T(r) = Omega^2 int_r^R rhoA(rho) rho d rho``, computed exactly for the linearly interpolated mass
table. All integrals use composite Gauss-Legendre quadrature on panels that break at every table
station (the interpolated properties are smooth inside each panel); everything is vectorised.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from .beam_functions import BeamModes, beam_modes
from .blade import BladeStructure

_GAUSS_ORDER = 10
_GX, _GW = np.polynomial.legendre.leggauss(_GAUSS_ORDER)


def quadrature(blade: BladeStructure, direction: str, n_assumed: int) -> tuple[np.ndarray, np.ndarray]:
    """Nodes ``r`` (m) and weights of a composite Gauss-Legendre rule on ``[eR, R]``: panels break at the
    table stations and are at most ``l / max(16, 2 n_assumed)`` long."""
    r0 = blade.root_radius_m(direction)
    R = blade.radius_m
    inner = blade.station_r_m[(blade.station_r_m > r0) & (blade.station_r_m < R)]
    edges = np.concatenate([[r0], inner, [R]])
    h_max = (R - r0) / max(16, 2 * n_assumed)
    counts = np.maximum(1, np.ceil(np.diff(edges) / h_max - 1e-9).astype(int))
    fine = np.concatenate(
        [np.linspace(a, b, c + 1)[:-1] for a, b, c in zip(edges[:-1], edges[1:], counts, strict=True)] + [[R]]
    )
    half = 0.5 * np.diff(fine)
    mid = 0.5 * (fine[1:] + fine[:-1])
    nodes = (mid[:, None] + half[:, None] * _GX[None, :]).ravel()
    weights = (half[:, None] * _GW[None, :]).ravel()
    return nodes, weights


def centrifugal_tension_per_omega2(blade: BladeStructure, r_m: np.ndarray) -> np.ndarray:
    """``T(r) / Omega^2 = int_r^R rhoA(rho) rho d rho`` (kg m), exact for the piecewise-linear mass table
    (Eq. 3.20a integrated from ``r`` to the tip)."""
    s = blade.station_r_m
    m = blade.mass_kg_per_m
    slope = np.diff(m) / np.diff(s)

    def primitive(x: np.ndarray) -> np.ndarray:
        x = np.asarray(x, dtype=float)
        k = np.clip(np.searchsorted(s, x, side="right") - 1, 0, len(s) - 2)
        a, ma, sl = s[k], m[k], slope[k]
        partial = (ma - sl * a) * (x**2 - a**2) / 2.0 + sl * (x**3 - a**3) / 3.0
        seg = (m[:-1] - slope * s[:-1]) * (s[1:] ** 2 - s[:-1] ** 2) / 2.0 + slope * (
            s[1:] ** 3 - s[:-1] ** 3
        ) / 3.0
        cumulative = np.concatenate([[0.0], np.cumsum(seg)])
        return cumulative[k] + partial

    return primitive(np.array(blade.radius_m)) - primitive(r_m)


@dataclass(frozen=True, eq=False)
class LagrangeMatrices:
    """The matrices of Eq. (3.29) for one direction; ``centrifugal_per_omega2`` is ``I / Omega^2``
    (Eq. 3.28a, minus ``m`` for lag, Eq. 3.28b), so that ``G(Omega) = k + f + Omega^2 I'``."""

    direction: str
    root_radius_m: float
    basis: BeamModes
    mass: np.ndarray
    elastic: np.ndarray
    hub_spring: np.ndarray
    centrifugal_per_omega2: np.ndarray

    def stiffness(self, rotor_speed_rad_s: float) -> np.ndarray:
        """Overall effective stiffness ``G_ij = k_ij + f_ij + I_ij`` at a rotor speed (Eq. 3.30)."""
        return self.elastic + self.hub_spring + rotor_speed_rad_s**2 * self.centrifugal_per_omega2

    def assumed_functions(self, r_m: np.ndarray, derivative: int = 0) -> np.ndarray:
        """``d^k phi_j / dr^k`` (Eq. A.3; zero inboard of the hinge/root), shape ``(N, len(r))``."""
        r = np.atleast_1d(np.asarray(r_m, dtype=float))
        values = self.basis.evaluate(np.maximum(r - self.root_radius_m, 0.0), derivative)
        values[:, r < self.root_radius_m] = 0.0
        return values


def assumed_basis(blade: BladeStructure, direction: str, n_assumed: int) -> BeamModes:
    """Bernoulli-Euler assumed functions for a direction, with the mid-span mass and stiffness of the
    beam ``[eR, R]`` (Eq. 3.5) and the direction's hub support."""
    hub = blade.hub(direction)
    r0 = blade.root_radius_m(direction)
    length = blade.radius_m - r0
    r_mid = r0 + 0.5 * length
    mass_mid = float(blade.mass_per_length_kg_m(r_mid))
    ei_mid = float(blade.ei_N_m2(direction, r_mid))
    return beam_modes(hub.support, n_assumed, length, mass_mid, ei_mid, hub.spring_N_m_per_rad)


def lagrange_matrices(blade: BladeStructure, direction: str, n_assumed: int = 12) -> LagrangeMatrices:
    """Assemble the inertial, elastic, hub-spring and centrifugal matrices (Eqs. 3.15, 3.28) of one
    direction with ``n_assumed`` Bernoulli-Euler functions."""
    if n_assumed < 1:
        raise ValueError("n_assumed must be at least 1")
    basis = assumed_basis(blade, direction, n_assumed)
    r0 = blade.root_radius_m(direction)
    r, w = quadrature(blade, direction, n_assumed)
    x = r - r0
    phi = basis.evaluate(x, 0)
    dphi = basis.evaluate(x, 1)
    ddphi = basis.evaluate(x, 2)
    mass_w = w * blade.mass_per_length_kg_m(r)
    mass = (phi * mass_w) @ phi.T
    elastic = (ddphi * (w * blade.ei_N_m2(direction, r))) @ ddphi.T
    slope_root = basis.evaluate(np.array([0.0]), 1)[:, 0]
    hub_spring = blade.hub(direction).spring_N_m_per_rad * np.outer(slope_root, slope_root)
    centrifugal = (dphi * (w * centrifugal_tension_per_omega2(blade, r))) @ dphi.T
    if direction == "lag":
        centrifugal = centrifugal - mass
    return LagrangeMatrices(direction=direction, root_radius_m=r0, basis=basis, mass=_symmetric(mass),
                            elastic=_symmetric(elastic), hub_spring=_symmetric(hub_spring),
                            centrifugal_per_omega2=_symmetric(centrifugal))


def _symmetric(value: np.ndarray) -> np.ndarray:
    """The symmetric part of a quadrature-assembled matrix (rounding makes it slightly asymmetric),
    read-only."""
    value = 0.5 * (value + value.T)
    value.setflags(write=False)
    return value


def default_assumed_modes(n_modes: int) -> int:
    """Number of assumed functions used for ``n_modes`` output modes: ``max(30, 2 n_modes + 4)`` (section
    3.3.2: the higher modes, and blades with large root steps, need more functions to converge,
    Figs. 3.4/3.5)."""
    return max(30, 2 * int(n_modes) + 4)


__all__ = [
    "LagrangeMatrices",
    "assumed_basis",
    "centrifugal_tension_per_omega2",
    "default_assumed_modes",
    "lagrange_matrices",
    "quadrature",
]
