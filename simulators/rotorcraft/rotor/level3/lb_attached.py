"""Leishman-Beddoes attached-flow unsteady aerodynamics in discrete time (Leishman & Beddoes, J. AHS
34(3) 1989 3-17, "attached flow" section; Leishman, "Principles of Helicopter Aerodynamics", 2nd ed.
2006, section 8.14), vectorised over blade elements (every argument broadcasts).

Circulatory part: the indicial function ``1 - A1 exp(-b1 beta^2 s) - A2 exp(-b2 beta^2 s)`` (``s`` =
distance travelled in semichords, ``beta^2 = 1 - M^2``) applied by Duhamel superposition through the
two deficiency functions ``X, Y`` (one-step recursions, mid-point rule):

    X_n = X_{n-1} exp(-b1 beta^2 ds) + A1 d(alpha_3/4)_n exp(-b1 beta^2 ds / 2)   (Y with A2, b2)
    alpha_E = alpha_3/4 - X - Y,   C_N^C = C_N_alpha (alpha_E - alpha_0),

with the 3/4-chord angle ``alpha_3/4 = alpha + q/2`` (``q = alpha_dot c / V``, pitch about c/4) and the
lift slope scaled from the reference Mach number by Prandtl-Glauert, ``C_N_alpha beta_ref / beta``.

Impulsive (non-circulatory) part, two choices:
``"compressible"`` (LB 1989): ``C_N^I = 4 K_a T_I / M (d alpha/dt - D_a) + K_q T_I / M (dq/dt - D_q)``
with ``T_I = c / a``, ``K_a = 0.75 / ((1 - M) + pi beta^2 M^2 (A1 b1 + A2 b2))``, ``K_q = 0.75 / ((1 - M)
+ 2 pi beta^2 M^2 (A1 b1 + A2 b2))`` and the deficiencies ``D`` lagging the rates by ``K T_I``; moments
``C_M^I = -C_N^I_alpha / 4 - 7 K_q T_I / (12 M) (dq/dt - D_q)``.
``"apparent_mass"`` (incompressible limit, Theodorsen 1935, pitch about c/4 and plunge through
``alpha``): ``C_N^I = (pi/2)(c/V) d alpha/dt + (pi/8)(c/V) dq/dt``; no impulsive moment is computed in
this mode.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from .aerofoil_constants import LBConstants

IMPULSIVE = ("compressible", "apparent_mass")


@dataclass(frozen=True)
class AttachedState:
    """Deficiency functions and the previous inputs (arrays over elements)."""

    alpha: np.ndarray
    q: np.ndarray
    alpha34: np.ndarray
    dalpha_dt: np.ndarray
    dq_dt: np.ndarray
    x: np.ndarray
    y: np.ndarray
    d_alpha: np.ndarray
    d_q: np.ndarray


@dataclass(frozen=True)
class AttachedLoads:
    alpha_e: np.ndarray
    cn_circulatory: np.ndarray
    cn_impulsive: np.ndarray
    cm_impulsive: np.ndarray
    lift_slope: np.ndarray


def lift_slope(constants: LBConstants, mach) -> np.ndarray:
    """Normal-force slope (per rad) at Mach ``mach``: Prandtl-Glauert from the reference Mach number."""
    beta = np.sqrt(1.0 - np.asarray(mach, dtype=float) ** 2)
    beta_ref = np.sqrt(1.0 - constants.reference_mach**2)
    return constants.lift_slope_per_rad * beta_ref / beta


def attached_initial_state(alpha, q=0.0) -> AttachedState:
    """Steady flow at ``alpha`` (rad) and pitch rate ``q``: all deficiencies zero."""
    alpha = np.asarray(alpha, dtype=float)
    zero = np.zeros_like(alpha + np.asarray(q, dtype=float))
    q = zero + q
    return AttachedState(alpha + zero, q, alpha + 0.5 * q, zero, zero, zero, zero, zero, zero)


def _gains(constants: LBConstants, mach):
    beta2 = 1.0 - mach**2
    ab = constants.a1 * constants.b1 + constants.a2 * constants.b2
    k_alpha = 0.75 / ((1.0 - mach) + np.pi * beta2 * mach**2 * ab)
    k_q = 0.75 / ((1.0 - mach) + 2.0 * np.pi * beta2 * mach**2 * ab)
    return beta2, k_alpha, k_q


def lagged_deficiency(d_prev, rate_new, rate_old, dt, tau):
    """Deficiency of a quantity lagged by the time constant ``tau`` (``dt`` in the same time or
    semi-chord units): the one-step recursion of Leishman & Beddoes (1989) for the impulsive rates and
    for the lags of the normal force and the separation point."""
    return d_prev * np.exp(-dt / tau) + (rate_new - rate_old) * np.exp(-0.5 * dt / tau)


def attached_step(
    constants: LBConstants, state: AttachedState, alpha, q, mach, speed_m_s, chord_m, dt_s,
    impulsive: str = "compressible", shed_wake: bool = True,
) -> tuple[AttachedState, AttachedLoads]:
    """Advance the attached-flow model by ``dt_s`` to the new angle of attack ``alpha`` (rad) and pitch
    rate ``q``; returns the new state and the loads (module docstring). ``shed_wake=False`` drops the
    circulatory lag (``X = Y = 0``, ``alpha_E = alpha_3/4``): for a march whose inflow model already
    carries the shed wake's induced velocity (Peters-He; :mod:`.section_models`), the impulsive part
    and everything downstream (separation, vortex) unchanged."""
    if impulsive not in IMPULSIVE:
        raise ValueError(f"impulsive must be one of {IMPULSIVE}, got {impulsive!r}")
    alpha, q = np.asarray(alpha, dtype=float), np.asarray(q, dtype=float)
    mach, speed = np.asarray(mach, dtype=float), np.asarray(speed_m_s, dtype=float)
    beta2, k_alpha, k_q = _gains(constants, mach)
    ds = 2.0 * speed * dt_s / chord_m
    alpha34 = alpha + 0.5 * q
    d34 = alpha34 - state.alpha34
    e1, e2 = np.exp(-constants.b1 * beta2 * ds), np.exp(-constants.b2 * beta2 * ds)
    x = state.x * e1 + constants.a1 * d34 * np.sqrt(e1)
    y = state.y * e2 + constants.a2 * d34 * np.sqrt(e2)
    if not shed_wake:
        x, y = np.zeros_like(x), np.zeros_like(y)
    alpha_e = alpha34 - x - y
    slope = lift_slope(constants, mach)
    cn_c = slope * (alpha_e - constants.zero_lift_alpha_rad)
    dalpha_dt = (alpha - state.alpha) / dt_s
    dq_dt = (q - state.q) / dt_s
    if impulsive == "compressible":
        t_i = chord_m * mach / speed  # c / a
        d_a = lagged_deficiency(state.d_alpha, dalpha_dt, state.dalpha_dt, dt_s, k_alpha * t_i)
        d_q = lagged_deficiency(state.d_q, dq_dt, state.dq_dt, dt_s, k_q * t_i)
        cn_ia = 4.0 * k_alpha * t_i / mach * (dalpha_dt - d_a)
        cn_iq = k_q * t_i / mach * (dq_dt - d_q)
        cn_i = cn_ia + cn_iq
        cm_i = -0.25 * cn_ia - 7.0 * k_q * t_i / (12.0 * mach) * (dq_dt - d_q)
    else:
        d_a, d_q = state.d_alpha, state.d_q
        cn_i = 0.5 * np.pi * chord_m / speed * dalpha_dt + 0.125 * np.pi * chord_m / speed * dq_dt
        cm_i = np.zeros_like(cn_i)
    new = AttachedState(alpha, q, alpha34, dalpha_dt, dq_dt, x, y, d_a, d_q)
    return new, AttachedLoads(alpha_e, cn_c, cn_i, cm_i, slope)
