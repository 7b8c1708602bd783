"""Steady trim of the whole rotorcraft: force and moment balance solved by Newton's method.

Unknowns (11 per flight condition): main rotor collective ``theta0`` (at 0.75 R), cyclics ``theta1c``,
``theta1s``, tail-rotor collective, pitch and roll attitude, flapping ``beta0, beta1c, beta1s`` and the
main and tail rotor induced inflow ratios. Equations: the three forces and three moments about the centre
of gravity (body axes), the flap equation's mean and first harmonics, and the two momentum inflow
equations. The Jacobian is formed by forward differences of the vectorised residual (all conditions and
all perturbations in one numpy pass), the step is limited and backtracked (damped Newton).

Flight condition: ``airspeed`` is the horizontal true airspeed and ``climb_rate`` the vertical speed (no
wind, no sideslip, heading along the velocity). A steady turn at bank angle ``phi_b`` is treated as
level flight at load factor ``n = 1 / cos(phi_b)`` in the banked frame (turn-rate aerodynamic and
gyroscopic moments neglected); the reported roll attitude is bank + trim roll.
The residuals of the equations: :mod:`simulators.rotorcraft.rotor.level1.trim_balance`.
Conventions and sources: docs/flight-physics.md.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np

from simulators.rotorcraft.aircraft import Aircraft
from simulators.rotorcraft.atmosphere import CEILING_M, isa
from simulators.rotorcraft.fuselage.wake_trims import level1_wake_raw, wake_on
from simulators.rotorcraft.rotor.level1.aircraft_grid import aircraft_grid
from simulators.rotorcraft.rotor.level1.blade_element import RotorGrid
from simulators.rotorcraft.rotor.level1.inflow import (
    ground_effect_factor,
    induced_ratio,
)
from simulators.rotorcraft.rotor.level1.trim_balance import Condition as _Condition
from simulators.rotorcraft.rotor.level1.trim_balance import balance as _balance
from simulators.rotorcraft.rotor.level1.trim_balance import tpp_angle_of_attack as tpp_angle_of_attack
from simulators.rotorcraft.units import G0_M_S2

N_UNKNOWNS = 11
_FD_STEP = 1e-6
_MAX_STEP = np.array([0.1, 0.1, 0.1, 0.2, 0.1, 0.1, 0.1, 0.1, 0.1, 0.02, 0.05])
_TOLERANCE = 1e-8
_MAX_ITERATIONS = 40
ISA_FLOOR_M = -500.0     # lowest altitude of the ISA model (simulators.rotorcraft.atmosphere)
MAX_ISA_DEV_K = 60.0     # ISA deviations beyond this are outside any flight manual's envelope

OUTPUT_KEYS = (
    "power_required_W", "main_rotor_power_W", "tail_rotor_power_W", "main_rotor_thrust_N",
    "tail_rotor_thrust_N", "collective_rad", "cyclic_lateral_rad", "cyclic_longitudinal_rad",
    "tail_collective_rad", "pitch_rad", "roll_rad", "tpp_aoa_rad", "advance_ratio", "inflow_ratio",
    "thrust_coefficient", "advancing_tip_mach",
)
EXTRA_KEYS = ("beta0_rad", "beta1c_rad", "beta1s_rad", "induced_inflow_ratio", "fuselage_download_N",
              "stall_fraction", "transmission_loss_W", "accessory_power_W", "trim_roll_rad", "iterations")


@dataclass(frozen=True)
class FlightCondition:
    """A steady flight condition (scalars or arrays that broadcast together)."""

    mass_kg: float | np.ndarray
    airspeed_m_s: float | np.ndarray = 0.0
    climb_rate_m_s: float | np.ndarray = 0.0
    altitude_m: float | np.ndarray = 0.0
    bank_rad: float | np.ndarray = 0.0
    isa_dev_K: float | np.ndarray = 0.0
    height_agl_m: float | np.ndarray = np.inf


@dataclass(frozen=True)
class TrimResult:
    """The trimmed state: every key of :data:`OUTPUT_KEYS` and :data:`EXTRA_KEYS` as arrays (or 0-d
    arrays for a scalar condition), ``feasible`` and ``reason``."""

    values: dict[str, np.ndarray] = field(repr=False)

    def __getitem__(self, key: str) -> np.ndarray:
        return self.values[key]

    @property
    def feasible(self) -> np.ndarray:
        return self.values["feasible"]

    @property
    def reason(self) -> np.ndarray:
        return self.values["reason"]


def trim(aircraft: Aircraft, condition: FlightCondition, *, grid: RotorGrid | None = None) -> TrimResult:
    """Trim the aircraft at ``condition`` (direct solution, no deck)."""
    arrays = np.broadcast_arrays(*(np.asarray(getattr(condition, name), dtype=float) for name in (
        "mass_kg", "airspeed_m_s", "climb_rate_m_s", "altitude_m", "bank_rad", "isa_dev_K", "height_agl_m")))
    shape = arrays[0].shape
    flat = [a.ravel() for a in arrays]
    out = trim_conditions(aircraft, *flat, grid=grid)
    return TrimResult({k: v.reshape(shape) for k, v in out.items()})


# ------------------------------------------------------------------------------------------------


class _Reasons:
    """Writes the first reason that applies into an object array of reasons ('' = none yet)."""

    def __init__(self, reason: np.ndarray) -> None:
        self.reason = reason
        self.free = reason == ""

    def __call__(self, mask, text: str) -> None:
        hit = np.asarray(mask, dtype=bool) & self.free
        if hit.any():
            self.reason[hit] = text
            self.free &= ~hit


def physical_condition(aircraft: Aircraft, mass_kg, airspeed_m_s, climb_rate_m_s, altitude_m, bank_rad,
                       isa_dev_K, height_agl_m) -> tuple[_Condition, np.ndarray]:
    """Atmosphere, apparent weight and ground-effect factor; also the reasons why a condition is outside
    the aircraft's envelope ('' where inside)."""
    n = mass_kg.size
    reason = np.full(n, "", dtype=object)
    flag = _Reasons(reason)

    flag(altitude_m > aircraft.ceiling_m, f"altitude above the service ceiling ({aircraft.ceiling_m:.0f} m)")
    flag(altitude_m < ISA_FLOOR_M, f"altitude below the atmosphere model's range ({ISA_FLOOR_M:.0f} m)")
    flag(np.abs(isa_dev_K) > MAX_ISA_DEV_K, f"ISA deviation beyond +-{MAX_ISA_DEV_K:.0f} K")
    flag(np.hypot(airspeed_m_s, climb_rate_m_s) > aircraft.vne_m_s,
         f"airspeed above Vne ({aircraft.vne_m_s:.1f} m/s)")
    flag(mass_kg > aircraft.mtow_kg * (1 + 1e-9), f"mass above MTOW ({aircraft.mtow_kg:.0f} kg)")
    flag(np.abs(bank_rad) > math.radians(60.0), "bank angle beyond 60 deg")
    # flagged conditions are still evaluated (clipped into the atmosphere's range) so outputs stay finite
    atm = isa(np.clip(altitude_m, ISA_FLOOR_M, CEILING_M), np.clip(isa_dev_K, -MAX_ISA_DEV_K, MAX_ISA_DEV_K))
    rotor = aircraft.main_rotor
    load_factor = 1.0 / np.cos(np.clip(bank_rad, -math.radians(75), math.radians(75)))
    weight = mass_kg * G0_M_S2 * load_factor
    if aircraft.inflow.ground_effect == "cheeseman-bennett":
        v_h = np.sqrt(weight / (2 * atm.density_kg_m3 * rotor.area_m2))
        z = (np.maximum(height_agl_m, 0.0) + rotor.height_above_ground_m) / rotor.radius_m
        ground = ground_effect_factor(z, np.hypot(airspeed_m_s, climb_rate_m_s) / v_h)
    else:
        ground = np.ones(n)
    cond = _Condition(density=atm.density_kg_m3 * np.ones(n), sound=atm.speed_of_sound_m_s * np.ones(n),
                      airspeed=airspeed_m_s * 1.0, climb=climb_rate_m_s * 1.0, weight=weight, ground=ground)
    return cond, reason


def initial_state(aircraft: Aircraft, c: _Condition) -> np.ndarray:
    """Starting point of the Newton iteration from momentum theory and the closed-form hover/forward
    flight collective (Johnson 1980, eq. 5.33): theta_75 = (2 C_T/(sigma a) + lambda/2) / (1/3 + mu^2/2)."""
    mr, tr = aircraft.main_rotor, aircraft.tail_rotor
    vt = mr.tip_speed_m_s
    n = c.weight.size
    drag = 0.5 * c.density * aircraft.fuselage.flat_plate_area_m2 * c.airspeed**2
    tilt = np.arctan2(drag, c.weight)
    cw = c.weight / (c.density * mr.area_m2 * vt * vt)
    mu = c.airspeed / vt
    lam_h = np.sqrt(cw / 2)
    lam_inf = c.climb / vt + mu * np.sin(tilt)
    lam_i = mr.induced_power_factor * c.ground * induced_ratio(lam_inf / lam_h, mu / lam_h) * lam_h
    a, sigma = mr.section.lift_slope_per_rad, mr.solidity
    th0 = (2 * cw / (sigma * a) + 0.5 * (lam_i + lam_inf)) / (1 / 3 + 0.5 * mu * mu) * 1.05
    lock = c.density * a * mr.chord_m * mr.radius_m**4 / mr.blade_flap_inertia_kg_m2
    beta0 = lock / 8 * (th0 - 4 / 3 * (lam_i + lam_inf)) / mr.flap_frequency_sq
    # tail rotor: thrust to balance the torque estimate
    torque = (cw * (lam_i + lam_inf) + sigma * mr.section.cd0 / 8 * (1 + 4.65 * mu * mu)) * (
        c.density * mr.area_m2 * vt**3) / mr.omega_rad_s
    t_tail = torque / tr.arm_m / (1 - tr.fin_blockage)
    ct_t = t_tail / (c.density * tr.area_m2 * tr.tip_speed_m_s**2)
    mu_t = c.airspeed / tr.tip_speed_m_s
    lam_ht = np.sqrt(np.maximum(ct_t, 1e-8) / 2)
    lam_it = tr.induced_power_factor * induced_ratio(0.0, mu_t / lam_ht) * lam_ht
    th0t = (2 * ct_t / (tr.solidity * tr.lift_slope_per_rad) + 0.5 * lam_it) / (1 / 3 + 0.5 * mu_t * mu_t)
    x = np.zeros((n, N_UNKNOWNS))
    x[:, 0] = th0
    x[:, 2] = -1.2 * tilt - 0.5 * mu * th0
    x[:, 3] = th0t
    x[:, 4] = 0.5 * mr.shaft_tilt_rad - 0.6 * tilt
    x[:, 5] = -t_tail / c.weight
    x[:, 6] = beta0
    x[:, 9] = lam_i
    x[:, 10] = lam_it
    return x


def _jacobian_inverse(aircraft: Aircraft, grid: RotorGrid, x: np.ndarray, res: np.ndarray, c: _Condition):
    """Inverse of the forward-difference Jacobian at ``x`` (all perturbations in one residual call)."""
    m = x.shape[0]
    eye = np.eye(N_UNKNOWNS) * _FD_STEP
    perturbed = (x[:, None, :] + eye[None, :, :]).reshape(-1, N_UNKNOWNS)
    res_p = _balance(aircraft, grid, perturbed, c.repeat(N_UNKNOWNS)).reshape(m, N_UNKNOWNS, N_UNKNOWNS)
    jac = (res_p - res[:, None, :]).transpose(0, 2, 1) / _FD_STEP
    jac = np.where(np.isfinite(jac), jac, 0.0)
    inv = np.linalg.pinv(jac)
    return np.where(np.isfinite(inv), inv, 0.0)


def solve(aircraft: Aircraft, c: _Condition, *, grid: RotorGrid | None = None, x0: np.ndarray | None = None,
          tolerance: float = _TOLERANCE, max_iterations: int | None = None):
    """Quasi-Newton iteration on all conditions at once: forward-difference Jacobian at the start,
    Broyden's ("good") rank-one updates of its inverse while the residual norm falls, a fresh Jacobian
    and a halved step where it does not (Dennis & Schnabel 1996, ch. 8). Steps are limited per unknown.
    Returns (state, converged, iterations)."""
    grid = grid or aircraft_grid(aircraft)
    max_iterations = _MAX_ITERATIONS if max_iterations is None else max_iterations
    x = initial_state(aircraft, c) if x0 is None else x0.copy()
    n = x.shape[0]
    converged = np.zeros(n, dtype=bool)
    iterations = np.full(n, max_iterations)
    res = _balance(aircraft, grid, x, c)
    jinv = _jacobian_inverse(aircraft, grid, x, res, c)
    scale = np.ones(n)
    fresh = np.ones(n, dtype=bool)
    active = np.arange(n)
    for it in range(max_iterations):
        norm = np.max(np.abs(res), axis=1)
        done = norm < tolerance
        converged[active[done]] = True
        iterations[active[done]] = it
        keep = ~done & np.all(np.isfinite(res), axis=1)
        if not keep.all():
            active, res, jinv, scale, fresh = active[keep], res[keep], jinv[keep], scale[keep], fresh[keep]
        if active.size == 0:
            break
        xa = x[active]
        ca = c.take(active)
        step = -np.einsum("nij,nj->ni", jinv, res)
        step *= np.min(np.minimum(1.0, _MAX_STEP / (np.abs(step) + 1e-30)), axis=1)[:, None] * scale[:, None]
        trial = xa + step
        res_new = _balance(aircraft, grid, trial, ca)
        ok = np.linalg.norm(res_new, axis=1) < np.linalg.norm(res, axis=1)
        ok &= np.all(np.isfinite(res_new), axis=1)
        if ok.any():
            s_, y_ = step[ok], res_new[ok] - res[ok]
            jy = np.einsum("nij,nj->ni", jinv[ok], y_)
            sj = np.einsum("ni,nij->nj", s_, jinv[ok])
            denom = np.einsum("ni,ni->n", s_, jy)
            denom = np.where(np.abs(denom) < 1e-300, 1e-300, denom)
            jinv[ok] += np.einsum("ni,nj->nij", s_ - jy, sj) / denom[:, None, None]
            x[active[ok]] = trial[ok]
            res[ok] = res_new[ok]
            scale[ok] = 1.0
            fresh[ok] = False
        bad = ~ok
        if bad.any():
            # a stale Jacobian failed: rebuild it; a fresh one failed: also shorten the step
            scale[bad & fresh] *= 0.5
            idx = np.flatnonzero(bad)
            jinv[idx] = _jacobian_inverse(aircraft, grid, xa[idx], res[idx], ca.take(idx))
            fresh[idx] = True
    else:
        norm = np.max(np.abs(res), axis=1)
        converged[active[norm < tolerance]] = True
    return x, converged, iterations


def trim_conditions(aircraft: Aircraft, mass_kg, airspeed_m_s, climb_rate_m_s, altitude_m, bank_rad,
                    isa_dev_K, height_agl_m, *, grid: RotorGrid | None = None) -> dict[str, np.ndarray]:
    """Direct trims of 1-D arrays of flight conditions: the output dict of ``PowerModel.power_required``
    (plus :data:`EXTRA_KEYS`). Infeasible conditions carry a reason; outputs are always finite."""
    mass_kg = np.asarray(mass_kg, dtype=float)
    c, reason = physical_condition(aircraft, mass_kg, *(np.asarray(a, dtype=float) for a in (
        airspeed_m_s, climb_rate_m_s, altitude_m, bank_rad, isa_dev_K, height_agl_m)))
    bank = np.asarray(bank_rad, dtype=float) * np.ones(c.weight.size)
    if grid is None and wake_on(aircraft):  # the rotor wake on the body at its fixed point (docs/fuselage.md)
        raw, converged = level1_wake_raw(aircraft, aircraft_grid(aircraft), c, solve, raw_outputs)
        return finish(aircraft, raw, reason, converged, bank, np.zeros(c.weight.size))
    grid = grid or aircraft_grid(aircraft)
    x, converged, iterations = solve(aircraft, c, grid=grid)
    return assemble(aircraft, grid, x, c, converged, reason, bank, iterations)


def assemble(aircraft: Aircraft, grid: RotorGrid, x, c: _Condition, converged, reason, bank_rad, iterations):
    """Outputs, limit checks and reasons from trimmed states."""
    return finish(aircraft, raw_outputs(aircraft, grid, x, c), reason, converged, bank_rad, iterations)


def raw_outputs(aircraft: Aircraft, grid: RotorGrid, x, c: _Condition) -> dict[str, np.ndarray]:
    """Loads, powers and state of trimmed states ``x`` (SI), before limit checks."""
    x = np.where(np.isfinite(x), x, 0.0)
    _, info = _balance(aircraft, grid, x, c, details=True)
    raw = {key: info[key] for key in (
        "main_rotor_power_W", "tail_rotor_power_W", "main_rotor_thrust_N", "tail_rotor_thrust_N",
        "tpp_aoa_rad", "advance_ratio", "inflow_ratio", "thrust_coefficient", "advancing_tip_mach",
        "fuselage_download_N", "stall_fraction")}
    raw["vortex_ring"] = info["vortex_ring"].astype(float)
    for i, key in enumerate(STATE_KEYS):
        raw[key] = x[:, i]
    return raw


STATE_KEYS = ("collective_rad", "cyclic_lateral_rad", "cyclic_longitudinal_rad", "tail_collective_rad",
              "pitch_rad", "trim_roll_rad", "beta0_rad", "beta1c_rad", "beta1s_rad", "induced_inflow_ratio",
              "tail_induced_inflow_ratio")


def finish(aircraft: Aircraft, raw: dict[str, np.ndarray], reason, converged, bank_rad, iterations):
    """Shaft power (transmission losses, accessories), limit checks and reasons; never non-finite."""
    mr, tr = aircraft.main_rotor, aircraft.tail_rotor
    reason = reason.copy()
    flag = _Reasons(reason)

    flag(~converged, "trim did not converge")
    limits = (("collective_rad", mr.collective_limits_rad, "main rotor collective"),
              ("cyclic_lateral_rad", mr.cyclic_lateral_limits_rad, "lateral cyclic"),
              ("cyclic_longitudinal_rad", mr.cyclic_longitudinal_limits_rad, "longitudinal cyclic"),
              ("tail_collective_rad", tr.collective_limits_rad, "tail rotor collective"))
    for key, (lo, hi), name in limits:
        flag((raw[key] < lo) | (raw[key] > hi),
             f"{name} beyond its limit ({math.degrees(lo):.1f}..{math.degrees(hi):.1f} deg)")
    flag(raw["advancing_tip_mach"] > mr.max_advancing_tip_mach,
         f"advancing tip Mach number above {mr.max_advancing_tip_mach}")
    flag(raw["stall_fraction"] > mr.max_stall_fraction, "retreating blade stall")
    flag(raw["vortex_ring"] > 0.5, "vortex-ring state (steady momentum inflow not valid)")
    p_rotors = raw["main_rotor_power_W"] + raw["tail_rotor_power_W"]
    p_shaft = np.maximum(p_rotors, 0.0) / aircraft.transmission_efficiency + aircraft.accessory_power_W
    mirror = -1.0 if mr.rotation == "cw" else 1.0
    internal = ("trim_roll_rad", "vortex_ring", "tail_induced_inflow_ratio")
    out = {key: raw[key] for key in raw if key not in internal}
    out["power_required_W"] = p_shaft
    out["trim_roll_rad"] = mirror * raw["trim_roll_rad"]
    out["roll_rad"] = bank_rad + out["trim_roll_rad"]
    out["transmission_loss_W"] = np.maximum(p_rotors, 0.0) * (1 / aircraft.transmission_efficiency - 1)
    out["accessory_power_W"] = np.full(p_shaft.shape, aircraft.accessory_power_W)
    out["iterations"] = np.asarray(iterations, dtype=float) * np.ones(p_shaft.shape)
    for key, value in out.items():
        bad = ~np.isfinite(value)
        if bad.any():
            flag(bad, f"non-finite {key}")
            out[key] = np.where(bad, 0.0, value)
    out["feasible"] = reason == ""
    out["reason"] = reason
    return out
