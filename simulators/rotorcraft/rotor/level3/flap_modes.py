"""Blade flap modes sampled on the aerodynamic stations: the link between the modal coordinates of the
level-3 march and the element kinematics (Goulos 2012, Eqs. 4.9-4.12: ``w_flap(r, t) = sum_i q_i(t)
X_i(r)``, the modes orthonormal in the blade mass so that each coordinate obeys ``q'' + w_i^2 q = Q_i``
with ``Q_i = int F_z(r) X_i(r) dr``).

Two sources: the rigid flap mode of a hinged blade with offset and spring (the level-1 blade, for the
consistency check: ``X = (r - e) / sqrt(I_beta)``, ``w = nu_beta Omega``), and the chapter-3 elastic
modes of :mod:`simulators.rotorcraft.modal` (``ModalSolution.mode_shapes``).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from simulators.errors import InputError
from simulators.rotorcraft.aircraft import MainRotor


@dataclass(frozen=True, eq=False)
class FlapModes:
    """Modes at stations ``r`` (r/R): ``shape_m`` (n_modes x n_r, deflection in m per unit q),
    ``slope`` (n_modes x n_r, dw/dr per unit q), ``frequencies_rad_s`` (rotating), ``damping_ratios``
    (structural), ``hinge_offset`` e/R (where the deflection is measured from) and
    ``root_moment_N_m`` (n_modes: the bending moment the blade root transmits to the hub per unit q,
    or ``None`` when unknown)."""

    r: np.ndarray
    shape_m: np.ndarray
    slope: np.ndarray
    frequencies_rad_s: np.ndarray
    damping_ratios: np.ndarray
    hinge_offset: float
    root_moment_N_m: np.ndarray | None = None
    first_moment: np.ndarray | None = None  # int m r X_i dr (kg m per unit q; r from the shaft), per mode

    @property
    def n_modes(self) -> int:
        return self.shape_m.shape[0]

    def tip_flap_angle(self, q: np.ndarray, radius_m: float) -> np.ndarray:
        """Equivalent flap angle of the tip ``asin(w(R) / (R - e R))`` (Eq. 4.10) for coordinates ``q``
        (``... x n_modes``); needs the stations to include r = 1 or extrapolates the last one."""
        w_tip = q @ self.shape_m[:, -1]
        return np.arcsin(np.clip(w_tip / ((self.r[-1] - self.hinge_offset) * radius_m), -1.0, 1.0))


def rigid_flap_mode(rotor: MainRotor, r: np.ndarray) -> FlapModes:
    """The rigid flap mode of the level-1 blade: ``w = (r - e) R beta`` with ``q = sqrt(I_beta) beta``,
    frequency ``nu_beta Omega`` (``MainRotor.flap_frequency_sq``), no structural damping; root moment
    ``I_beta Omega^2 (nu_beta^2 - 1) beta`` (spring and offset of the effective hinge, as level 1's hub
    stiffness ``N_b I Omega^2 (nu^2 - 1) / 2``)."""
    r = np.asarray(r, dtype=float)
    root_i = np.sqrt(rotor.blade_flap_inertia_kg_m2)
    shape = ((r - rotor.hinge_offset) * rotor.radius_m / root_i)[None, :]
    slope = np.full_like(shape, 1.0 / root_i)
    w = np.array([rotor.flap_frequency_per_rev * rotor.omega_rad_s])
    root = np.array([root_i * rotor.omega_rad_s**2 * (rotor.flap_frequency_sq - 1.0)])
    e = rotor.hinge_offset   # uniform blade (as the frequency): int m r (r - e) = I (1 + 3e / (2(1 - e)))
    first = np.array([root_i * (1.0 + 1.5 * e / (1.0 - e))])
    return FlapModes(r, shape, slope, w, np.zeros(1), rotor.hinge_offset, root, first)


def elastic_flap_modes(solution, rotor: MainRotor, r: np.ndarray, n_modes: int,
                       damping_ratio: float = 0.0, file: str | None = None, blade=None) -> FlapModes:
    """The lowest ``n_modes`` modes of a chapter-3 ``ModalSolution`` (flap, or lag for the in-plane
    modes of :func:`rotor_march.rotor_model`), at the stations ``r`` (r/R); an ``InputError`` naming
    ``n_<direction>_modes`` when more modes are asked than the solution holds. With the
    ``BladeStructure`` ``blade`` the root moment per mode is ``EI X''`` at the blade root (modal
    curvature)."""
    available = solution.frequencies_rad_s.size
    if n_modes > available:
        raise InputError(file, f"n_{solution.direction}_modes", f"at most {available} (modes solved)",
                         got=n_modes)
    r_m = np.asarray(r, dtype=float) * rotor.radius_m
    shape = solution.mode_shapes(r_m)[:n_modes]
    slope = solution.mode_shapes(r_m, derivative=1)[:n_modes]
    w = np.asarray(solution.frequencies_rad_s[:n_modes], dtype=float)
    root = first = None
    if blade is not None:
        r_root = np.array([blade.root_radius_m(solution.direction)])
        root = (solution.mode_shapes(r_root, derivative=2)[:n_modes, 0]
                * blade.ei_N_m2(solution.direction, r_root)[0])
        fine = np.linspace(r_root[0], blade.radius_m, 801)
        first = np.trapezoid(blade.mass_per_length_kg_m(fine) * fine * solution.mode_shapes(fine)[:n_modes],
                             fine, axis=1)
    return FlapModes(np.asarray(r, dtype=float), shape, slope, w, np.full(n_modes, damping_ratio),
                     rotor.hinge_offset, root, first)
