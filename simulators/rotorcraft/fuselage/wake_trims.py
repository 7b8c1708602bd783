"""Trims with the rotor wake on the fuselage iterated to a fixed point (:mod:`.wake_fixed_point`;
Goulos 2012 sec. 5.2.2), for the level-1 and the level-3 rotor, one flight condition at a time.

Each pass trims the condition with the rotor grid's fuselage inflow (:class:`.level1.Level1Interference`)
plus the wake term of the previous pass (:class:`.wake_coupling.WakeCoupledInterference`), then computes
the wake term of its own trim: the body velocity from the trimmed attitude, the wake transported with
the relative wind plus the induced velocity, and the rotor's induced inflow distribution over the disc
(:class:`.wake.DiscInflow` or :class:`.wake.TabulatedDiscInflow`):

- level 1: uniform momentum inflow, or Drees' linear inflow with the aircraft file's ``inflow: drees``;
- level 3 with ``inflow: peters_he``: the Peters-He wake's inflow (ground factor included) at the trim's
  final inflow states over the disc (one instant of the periodic solution: the b/rev oscillation of
  the states is not averaged); with ``inflow: uniform`` the uniform momentum inflow.

The rotor's own trim functions are passed in (level 1's ``solve`` and ``raw_outputs``, level 3's
``trim_physical`` and ``level1_style_raw``), so the rotor packages call this module without an import
cycle. Switched on by the geometry's ``rotor_wake`` (:func:`wake_on`; aircraft file, study, command).
"""

from __future__ import annotations

import dataclasses
import math

import numpy as np

from simulators.rotorcraft.fuselage.wake import DiscInflow, TabulatedDiscInflow
from simulators.rotorcraft.fuselage.wake_coupling import WakeCoupledInterference, wake_inflow_ratio
from simulators.rotorcraft.fuselage.wake_fixed_point import WakeFixedPoint, WakeState, iterate_wake

PSI_TABLE = np.linspace(0.0, 2.0 * np.pi, 72, endpoint=False)
R_TABLE = np.linspace(0.0, 1.0, 21)


def wake_on(aircraft) -> bool:
    """True when the aircraft flies with the fuselage interference and the rotor wake on the body."""
    g = aircraft.fuselage_geometry
    return bool(aircraft.fuselage_interference) and g is not None and g.rotor_wake != "off"


def body_wind(airspeed_m_s: float, climb_m_s: float, pitch_rad: float, roll_rad: float):
    """Body-axis velocity (u forward, v starboard, w down) of level flight at the trimmed attitude (the
    same as level 3's ``free_flight_balance.body_flow``)."""
    cth, sth = math.cos(pitch_rad), math.sin(pitch_rad)
    vert = sth * airspeed_m_s - cth * climb_m_s
    return cth * airspeed_m_s + sth * climb_m_s, math.sin(roll_rad) * vert, math.cos(roll_rad) * vert


def _wind(c, raw: dict[str, np.ndarray]):
    return body_wind(float(c.airspeed[0]), float(c.climb[0]), float(raw["pitch_rad"][0]),
                     float(raw["trim_roll_rad"][0]))


def level1_inflow(aircraft, raw: dict[str, np.ndarray]) -> DiscInflow:
    """The level-1 trim's induced inflow over the disc: uniform, or Drees' with the trim's mu, lambda."""
    mr = aircraft.main_rotor
    lam_i = float(raw["induced_inflow_ratio"][0])
    if aircraft.inflow.model != "drees":
        return DiscInflow(lam_i * mr.tip_speed_m_s, mr.radius_m)
    mu, lam = float(raw["advance_ratio"][0]), float(raw["inflow_ratio"][0])
    return DiscInflow.drees(lam_i, mu, lam, mr.tip_speed_m_s, mr.radius_m)


def _with_term(grid, base, term):
    return grid if term is None else dataclasses.replace(grid, fuselage=WakeCoupledInterference(base, term))


def level1_wake_trim(aircraft, grid, c, solve, raw_outputs) -> WakeFixedPoint:
    """Level-1 trim of the one-point physical condition ``c`` on ``grid`` (its ``fuselage``: the
    free-stream interference) with the wake at its fixed point; ``solve`` and ``raw_outputs`` are
    level 1's (``raw`` gains ``converged``, 1.0 where the last trim converged)."""
    base, vt = grid.fuselage, aircraft.main_rotor.tip_speed_m_s
    development = aircraft.fuselage_geometry.rotor_wake

    def trim_pass(term):
        g = _with_term(grid, base, term)
        x, converged, _ = solve(aircraft, c, grid=g)
        raw = raw_outputs(aircraft, g, x, c)
        raw["converged"] = converged.astype(float)
        inflow = level1_inflow(aircraft, raw)
        return WakeState(raw, wake_inflow_ratio(base, *_wind(c, raw), inflow, vt, development))

    return iterate_wake(trim_pass)


def level1_wake_raw(aircraft, grid, c, solve, raw_outputs) -> tuple[dict[str, np.ndarray], np.ndarray]:
    """:func:`level1_wake_trim` at every point of ``c``: the raw outputs and where both the trim and
    the wake iteration converged."""
    n = max(np.size(getattr(c, f.name)) for f in dataclasses.fields(c))
    c = dataclasses.replace(c, **{f.name: np.broadcast_to(np.asarray(getattr(c, f.name)), (n,))
                                  for f in dataclasses.fields(c)})     # one value of each per condition
    fixed = [level1_wake_trim(aircraft, grid, c.take(np.array([i])), solve, raw_outputs) for i in range(n)]
    raw = {k: np.concatenate([f.raw[k] for f in fixed]) for k in fixed[0].raw} if fixed else {}
    converged = np.array([bool(f.raw["converged"][0]) and f.converged for f in fixed], dtype=bool)
    raw.pop("converged", None)
    return raw, converged


def peters_he_inflow(aircraft, model, states: np.ndarray, ground: float) -> TabulatedDiscInflow:
    """The Peters-He induced velocity over the disc at the inflow ``states`` (main-rotor states, then
    the tail rotor's) of a level-3 free-flight solution."""
    mr = aircraft.main_rotor
    lam = ground * model.wake.inflow(np.asarray(states, float)[:-1], R_TABLE, PSI_TABLE)   # n_psi x n_r
    return TabulatedDiscInflow(R_TABLE * mr.radius_m, PSI_TABLE, lam.T * mr.tip_speed_m_s)


def level3_wake_trim(aircraft, rotor, c, trim_physical, level1_style_raw) -> WakeFixedPoint:
    """Level-3 free-flight trim of the one-point condition ``c`` with ``rotor`` (level 3's
    ``AircraftRotor``; its grid carries the free-stream interference) and the wake at its fixed point;
    each pass starts from the previous pass's trim. Raises what ``trim_physical`` raises."""
    base, vt = rotor.grid.fuselage, aircraft.main_rotor.tip_speed_m_s
    development = aircraft.fuselage_geometry.rotor_wake
    start: list[np.ndarray | None] = [None]

    def trim_pass(term):
        grid = _with_term(rotor.grid, base, term)
        sol = trim_physical(aircraft, rotor.model, c, grid, steps_per_rev=rotor.steps_per_rev, start=start[0])
        start[0] = sol.x
        raw = level1_style_raw(aircraft, sol, c, grid)
        states = sol.evaluation.inflow_states
        if getattr(rotor.model, "wake", None) is not None and states is not None:
            inflow = peters_he_inflow(aircraft, rotor.model, states, float(c.ground[0]))
        else:
            inflow = DiscInflow(float(raw["induced_inflow_ratio"][0]) * vt, aircraft.main_rotor.radius_m)
        return WakeState(raw, wake_inflow_ratio(base, *_wind(c, raw), inflow, vt, development))

    return iterate_wake(trim_pass)



def level3_wake_raw(aircraft, rotor, c, trim_physical, level1_style_raw, error=RuntimeError
                    ) -> dict[str, np.ndarray]:
    """The raw outputs of :func:`level3_wake_trim`; raises ``error`` (level 3's ``TrimError``, the
    class ``trim_physical`` raises) when the wake iteration does not converge."""
    fixed = level3_wake_trim(aircraft, rotor, c, trim_physical, level1_style_raw)
    if not fixed.converged:
        raise error(f"the rotor wake on the fuselage did not converge in {fixed.passes} passes "
                    f"(last change {fixed.change:.2g})")
    return fixed.raw
