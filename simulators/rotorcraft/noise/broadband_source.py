"""Broadband trailing-edge self-noise of the rotor blades by Brooks, Pope & Marcolini (1989), NASA
RP-1218, turbulent-boundary-layer / trailing-edge model (eqs. 24-48), revolution-averaged and summed
over blades; the model is described in :mod:`simulators.rotorcraft.noise.rotor_source` (item 2)."""

from __future__ import annotations

from typing import NamedTuple

import numpy as np

from simulators.rotorcraft.noise.bands import EXACT_HZ, N_BANDS
from simulators.rotorcraft.noise.source_frames import (
    N_BPM_AZIMUTH,
    N_SOURCE_MAIN,
    P_REF_PA,
    shaft_to_body,
    tail_geometry,
)

KINEMATIC_VISCOSITY_M2_S = 1.46e-5  # air near sea level (ISA 15 C)


class _Bound(NamedTuple):
    """One BPM spectral bound: ``sqrt(circle - 886.788 x^2) - offset`` below ``x_low``, the line
    ``line[0] x + line[1]`` up to ``x_high``, the cubic ``cubic[0] x^3 + ... + cubic[3]`` above."""

    x_low: float
    x_high: float
    circle: float
    offset: float
    line: tuple[float, float]
    cubic: tuple[float, float, float, float]


class _Shape(NamedTuple):
    """A BPM spectral shape: its two bounds and ``x0(R_c)``, ``low`` below R_c = 9.52e4, ``high``
    above 8.57e5 and the parabola ``curvature (R_c - 8.57e5)^2 + high`` between."""

    lower: _Bound
    upper: _Bound
    low: float
    curvature: float
    high: float


# BPM (1989) spectral shape A (pressure and suction sides): A_min, A_max and a_0(R_c).
_SHAPE_A = _Shape(
    lower=_Bound(0.204, 0.244, 67.552, 8.219, (-32.665, 3.981), (-142.795, 103.656, -57.757, 6.006)),
    upper=_Bound(0.13, 0.321, 67.552, 8.219, (-15.901, 1.098), (-4.669, 3.491, -16.699, 1.149)),
    low=0.57, curvature=-9.57e-13, high=1.13,
)
# BPM (1989) spectral shape B (angle-of-attack contribution): B_min, B_max and b_0(R_c).
_SHAPE_B = _Shape(
    lower=_Bound(0.13, 0.145, 16.888, 4.109, (-83.607, 8.138), (-817.810, 355.210, -135.024, 10.619)),
    upper=_Bound(0.10, 0.187, 16.888, 4.109, (-31.330, 1.854), (-80.541, 44.174, -39.381, 2.344)),
    low=0.30, curvature=-4.48e-13, high=0.56,
)


def _bound(c: _Bound, x):
    c3, c2, c1, c0 = c.cubic
    return np.where(
        x < c.x_low,
        np.sqrt(np.maximum(c.circle - 886.788 * x * x, 0.0)) - c.offset,
        np.where(x <= c.x_high, c.line[0] * x + c.line[1], c3 * x**3 + c2 * x**2 + c1 * x + c0),
    )


def _spectrum(shape: _Shape, st_ratio, rc):
    """Spectral shape (dB) at Strouhal ratio ``st_ratio`` and chord Reynolds number ``rc``: BPM
    (1989)'s interpolation between the two bounds, scaled to -20 dB at ``x0(R_c)``."""
    x = np.abs(np.log10(st_ratio))
    x0 = np.where(rc < 9.52e4, shape.low,
                  np.where(rc <= 8.57e5, shape.curvature * (rc - 8.57e5) ** 2 + shape.high, shape.high))
    lower0, upper0 = _bound(shape.lower, x0), _bound(shape.upper, x0)
    ratio = (-20.0 - lower0) / (upper0 - lower0)
    lower = _bound(shape.lower, x)
    return lower + ratio * (_bound(shape.upper, x) - lower)


def bpm_tbl_te_db(
    speed_m_s, chord_m, alpha_deg, span_m, distance_m, cos_theta, sin_phi, c0, frequency_hz=EXACT_HZ
):
    """One-third-octave SPL (dB, last axis = bands) of turbulent-boundary-layer trailing-edge noise
    of an aerofoil section, BPM (1989) eqs. 24-48, tripped boundary layer, high-frequency directivity
    D_h = 2 sin^2(Theta/2) sin^2(Phi) / ((1 + M cos Theta)(1 + (M - Mc) cos Theta)^2), Mc = 0.8 M."""
    u = np.asarray(speed_m_s, dtype=float)[..., None]
    alpha = np.clip(np.abs(np.asarray(alpha_deg, dtype=float)), 0.0, 12.5)[..., None]
    mach = u / c0
    rc = u * chord_m / KINEMATIC_VISCOSITY_M2_S
    lg = np.log10(rc)
    d0 = chord_m * np.where(
        rc <= 3.0e5, 0.0601 * rc**-0.114, 10.0 ** (3.411 - 1.5397 * lg + 0.1059 * lg * lg)
    )
    d_p = d0 * 10.0 ** (-0.0432 * alpha + 0.00113 * alpha * alpha)
    d_s = d0 * np.where(alpha <= 5.0, 10.0 ** (0.0679 * alpha), 0.381 * 10.0 ** (0.1516 * alpha))
    ct = np.asarray(cos_theta, dtype=float)[..., None]
    mc = 0.8 * mach
    dh = (
        2.0
        * (0.5 * (1.0 - ct))
        * np.asarray(sin_phi, dtype=float)[..., None] ** 2
        / ((1.0 + mach * ct) * (1.0 + (mach - mc) * ct) ** 2)
    )
    geom = (
        mach**5
        * np.asarray(span_m, dtype=float)[..., None]
        * np.maximum(dh, 1e-12)
        / np.asarray(distance_m, dtype=float)[..., None] ** 2
    )
    st1 = 0.02 * mach**-0.6
    st2 = st1 * np.where(
        alpha < 1.33, 1.0, np.where(alpha <= 12.5, 10.0 ** (0.0054 * (alpha - 1.33) ** 2), 4.72)
    )
    st1_bar = 0.5 * (st1 + st2)
    k1 = np.where(rc < 2.47e5, -4.31 * lg + 156.3, np.where(rc <= 8.0e5, -9.0 * lg + 181.6, 128.5))
    re_dp = u * d_p / KINEMATIC_VISCOSITY_M2_S
    dk1 = np.where(re_dp <= 5000.0, alpha * (1.43 * np.log10(re_dp) - 5.29), 0.0)
    gam, gam0 = 27.094 * mach + 3.31, 23.43 * mach + 4.651
    bet, bet0 = 72.65 * mach + 10.74, -34.19 * mach - 13.82
    inner = np.maximum(bet**2 - (bet / gam) ** 2 * (alpha - gam0) ** 2, 0.0)
    k2 = k1 + np.where(
        alpha < gam0 - gam, -1000.0, np.where(alpha <= gam0 + gam, np.sqrt(inner) + bet0, -12.0)
    )
    f = np.asarray(frequency_hz, dtype=float)
    st_p, st_s = f * d_p / u, f * d_s / u
    spl_p = 10.0 * np.log10(d_p * geom) + _spectrum(_SHAPE_A, st_p / st1, rc) + k1 - 3.0 + dk1
    spl_s = 10.0 * np.log10(d_s * geom) + _spectrum(_SHAPE_A, st_s / st1_bar, rc) + k1 - 3.0
    spl_a = 10.0 * np.log10(d_s * geom) + _spectrum(_SHAPE_B, st_s / st2, rc) + k2
    return 10.0 * np.log10(10.0 ** (0.1 * spl_p) + 10.0 ** (0.1 * spl_s) + 10.0 ** (0.1 * spl_a))


def _section_frame_angles(e, chord_dir, span_dir, normal_dir):
    """cos(Theta_e), sin(Phi_e) of unit vectors ``e`` in a section frame (BPM Fig. B3)."""
    ex = np.einsum("...i,...i->...", e, chord_dir)
    ey = np.einsum("...i,...i->...", e, span_dir)
    ez = np.einsum("...i,...i->...", e, normal_dir)
    return ex, np.abs(ez) / np.sqrt(ey * ey + ez * ez + 1e-12)


def main_rotor_broadband(aircraft, loads, i, observers, c0):
    """BPM TBL-TE band energies (nE, nA, 24) of the main rotor, revolution-averaged, all blades."""
    mr = aircraft.main_rotor
    mirror = -1.0 if mr.rotation == "cw" else 1.0
    step = N_SOURCE_MAIN // N_BPM_AZIMUTH
    psi = loads["psi"][::step]
    lift = loads["lifting"] > 0
    r, w = loads["r"][lift], loads["w"][lift]
    ut = loads["ut"][i][lift][:, ::step]
    alpha = np.degrees(loads["alpha"][i][lift][:, ::step])
    cp, sp = np.cos(psi), np.sin(psi)
    zero = np.zeros_like(psi)
    pos = shaft_to_body(
        aircraft,
        np.stack([-np.outer(r, cp), mirror * np.outer(r, sp), np.zeros((len(r), len(psi)))], -1)
        * mr.radius_m,
    )
    chord_dir = shaft_to_body(aircraft, np.stack([-sp, -mirror * cp, zero], -1))[None]
    span_dir = shaft_to_body(aircraft, np.stack([-cp, mirror * sp, zero], -1))[None]
    normal = shaft_to_body(aircraft, np.array([0.0, 0.0, -1.0]))
    obs = observers.reshape(-1, 3)
    d = obs[:, None, None, :] - pos[None]
    dist = np.linalg.norm(d, axis=-1)
    ct, sphi = _section_frame_angles(d / dist[..., None], chord_dir, span_dir, normal)
    spl = bpm_tbl_te_db(
        np.maximum(ut, 0.1) * mr.tip_speed_m_s,
        mr.chord_m,
        alpha,
        (w * mr.radius_m)[:, None],
        dist,
        ct,
        sphi,
        c0,
    )
    energy = (P_REF_PA**2 * 10.0 ** (0.1 * spl) * (ut > 0.1)[None, ..., None]).sum(axis=1).mean(axis=1)
    return mr.n_blades * energy.reshape(observers.shape[:-1] + (N_BANDS,))


def tail_rotor_broadband(aircraft, states, i, observers, rho, c0):
    """BPM TBL-TE band energies of the tail rotor (steady loading: mean c_l = 6 C_T / sigma)."""
    tr = aircraft.tail_rotor
    hub, r, w = tail_geometry(aircraft)
    psi = 2.0 * np.pi * np.arange(N_BPM_AZIMUTH) / N_BPM_AZIMUTH
    cp, sp = np.cos(psi), np.sin(psi)
    ct_coeff = abs(float(states["tail_rotor_thrust_N"][i])) / (rho * tr.area_m2 * tr.tip_speed_m_s**2)
    alpha = np.degrees(6.0 * ct_coeff / (tr.solidity * tr.lift_slope_per_rad))
    pos = np.stack([np.outer(r, sp), np.zeros((len(r), len(psi))), np.outer(r, cp)], -1) * tr.radius_m + hub
    chord_dir = np.stack([-cp, 0 * cp, sp], -1)[None]
    span_dir = np.stack([sp, 0 * cp, cp], -1)[None]
    normal = np.array([0.0, 1.0, 0.0])
    obs = observers.reshape(-1, 3)
    d = obs[:, None, None, :] - pos[None]
    dist = np.linalg.norm(d, axis=-1)
    ct, sphi = _section_frame_angles(d / dist[..., None], chord_dir, span_dir, normal)
    speed = np.broadcast_to((r * tr.tip_speed_m_s)[:, None], dist.shape[1:])
    spl = bpm_tbl_te_db(speed, tr.chord_m, alpha, (w * tr.radius_m)[:, None], dist, ct, sphi, c0)
    energy = (P_REF_PA**2 * 10.0 ** (0.1 * spl)).sum(axis=1).mean(axis=1)
    return tr.n_blades * energy.reshape(observers.shape[:-1] + (N_BANDS,))
