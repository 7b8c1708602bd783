"""Rotor hub moments over the revolution and their ``N_b``/rev amplitudes (Goulos 2012 Eqs. 4.25b,
4.27-4.29) from blade 0's moment about the hub centre ``M_b(psi)`` (flap direction, N m: the offset term
``e R F`` of Eq. 4.28 plus the root term of Eq. 4.29), every blade repeating blade 0's periodic history
``b / N_b`` of a revolution later. In shaft axes (as :func:`.rotor_march._hub_loads`; ``psi`` from
downstream) ``M_x = -sum_b M_b(psi_b) sin psi_b`` (roll), ``M_y = -sum_b M_b(psi_b) cos psi_b``
(pitch): the blades pass only the ``k N_b - 1`` and ``k N_b + 1``/rev harmonics of ``M_b`` to the hub, as
its mean (from 1/rev) and its ``k N_b``/rev vibration (the rotating-to-fixed frame filter of rotor
loads: Johnson, *Helicopter Theory*, 1980, on multiblade coordinates and rotor vibration).

Blade 0's moment: the force summation of :mod:`.hub_force_summation` for elastic flap modes; for the
rigid flap mode of the level-1 blade (hinge offset ``e``, spring ``K``; uniform blade of its inertia, as
:func:`.hub_forces.rigid_blade_inertia`) the exact hinge loads of the rigid blade,
``M_b = K beta + e R (int F_z dr - S_beta beta_ddot)`` (vertical force balance; ``S_beta = 3 I / (2 L)``).
Kept out of the performance decks' source fingerprint (a report-only output).
"""

from __future__ import annotations

import numpy as np

from .force_summation import periodic_acceleration


def hub_moment_history(blade_moment_N_m, psi, n_blades: int) -> np.ndarray:
    """Hub roll and pitch moments (steps x 2, N m, shaft axes) from blade 0's moment about the hub
    centre at its azimuths ``psi`` over one revolution of steps a multiple of ``n_blades``."""
    m, psi = np.asarray(blade_moment_N_m, dtype=float), np.asarray(psi, dtype=float)
    if psi.size % n_blades:
        raise ValueError(f"steps per revolution ({psi.size}) not a multiple of the blades ({n_blades})")
    one = np.stack([-m * np.sin(psi), -m * np.cos(psi)], axis=1)
    shift = psi.size // n_blades
    return sum(np.roll(one, -b * shift, axis=0) for b in range(n_blades))


def harmonic_amplitude(history, harmonic: int) -> np.ndarray:
    """Amplitude of the ``harmonic``/rev component of each column of a uniformly sampled revolution."""
    spectrum = np.fft.rfft(np.asarray(history, dtype=float), axis=0)
    if harmonic >= spectrum.shape[0]:
        return np.zeros(spectrum.shape[1:])
    return 2.0 * np.abs(spectrum[harmonic]) / np.shape(history)[0]


def rigid_blade_moment(rotor, result, weight) -> np.ndarray:
    """Blade 0's moment about the hub centre (N m, each step of the last revolution) of the rigid flap
    mode: spring moment plus hinge offset times the exact hinge shear of the uniform rigid blade, from
    the march's modal coordinate and element normal forces (stations' quadrature ``weight``, r/R)."""
    inertia = rotor.blade_flap_inertia_kg_m2
    root = rotor.hinge_offset * rotor.radius_m
    length = rotor.radius_m - root
    beta = result.q_blade0[:, 0] / np.sqrt(inertia)
    beta_dd = periodic_acceleration(beta[:, None], rotor.omega_rad_s)[:, 0]
    shear = result.f_z_blade0 @ (np.asarray(weight, dtype=float) * rotor.radius_m) \
        - 1.5 * inertia / length * beta_dd
    return rotor.flap_spring_N_m_per_rad * beta + root * shear
