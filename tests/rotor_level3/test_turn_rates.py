"""Body motion in the level-3 free-flight trim (rotor/level3/body_rates.py, free_flight_trim.py; Goulos
2012 Eq. 4.3): a steady coordinated turn puts its body rates into the blade kinematics. Reference: the
quasi-steady flap response to hub roll and pitch rates of a rigid blade (Johnson, *Helicopter Theory*,
1980, section 11.5; the wind-tunnel form is tests/rotor_level3/test_hub_rates.py)::

    beta'' + (gamma / 8) beta' + nu^2 beta = (gamma / 8)(theta_1c cos psi + theta_1s sin psi)
        + (gamma / 8)(p sin psi + q cos psi) / Omega + 2 (p cos psi - q sin psi) / Omega + ...

In free flight the hub moments and the disc are held by the aircraft's moment balance, which the rates
hardly change, so the trim cancels the rates' 1/rev forcing with cyclic pitch whatever ``nu``:
``d theta_1c = -(q + 16 p / gamma) / Omega``, ``d theta_1s = (16 q / gamma - p) / Omega`` (shaft axes,
``theta_1c`` lateral, ``theta_1s`` longitudinal), the turn's rates ``p = -psi_dot sin(theta)``,
``q = psi_dot sin(phi) cos(theta)`` (Padfield 2007, Eq. 4.4) with ``psi_dot = g tan(phi_b) / V``."""

import dataclasses
from pathlib import Path

import numpy as np
import pytest

from simulators.rotorcraft.aircraft import load_aircraft
from simulators.rotorcraft.rotor.level1.trim import FlightCondition
from simulators.rotorcraft.rotor.level3.aircraft_rotor import aircraft_rotor
from simulators.rotorcraft.rotor.level3.body_rates import G0, shaft_rates, turn_rate_rad_s
from simulators.rotorcraft.rotor.level3.free_flight_trim import free_flight_trim

BASE = load_aircraft(Path(__file__).resolve().parents[2] / "studies" / "aircraft" / "bo105.yaml")
V = 60 * 0.514444


def _aircraft(flap_modes: int):
    opts = dataclasses.replace(BASE.rotor_level3, inflow="uniform", flap_modes=flap_modes, lag_modes=0,
                               radial_stations=12, steps_per_rev=48)
    return dataclasses.replace(BASE, rotor_model="level3", rotor_level3=opts)


def _expected(aircraft, grid, sol, bank_rad):
    """Cyclic change of the quasi-steady flap equation (module docstring) for the turn's rates at the
    trimmed attitudes; ``gamma / 8`` on the march's lifting stations, linear lift slope."""
    mr = aircraft.main_rotor
    gamma8 = (1.225 * mr.section.lift_slope_per_rad * mr.chord_m * mr.radius_m**4
              * np.sum(grid.weight * grid.lifting * grid.r**3) / (2 * mr.blade_flap_inertia_kg_m2))
    rates = shaft_rates(aircraft, turn_rate_rad_s(V, bank_rad), float(sol.x[4]), bank_rad + float(sol.x[5]))
    p, q, omega = rates.roll_rad_s, rates.pitch_rad_s, mr.omega_rad_s
    return np.array([-(q + 2 * p / gamma8) / omega, (2 * q / gamma8 - p) / omega])


def test_turn_rates_are_the_euler_rates_in_shaft_axes():
    """At zero pitch the turn's body rates are ``(0, psi_dot sin phi, psi_dot cos phi)``; the shaft's
    forward tilt moves part of the yaw rate into roll; no rates without bank."""
    w = turn_rate_rad_s(V, np.radians(30.0))
    assert w == pytest.approx(G0 * np.tan(np.radians(30.0)) / V)
    r = shaft_rates(BASE, w, 0.0, np.radians(30.0))
    tilt = BASE.main_rotor.shaft_tilt_rad
    assert (r.roll_rad_s, r.pitch_rad_s) == pytest.approx((np.sin(tilt) * w * np.cos(np.radians(30.0)),
                                                           w * 0.5))
    assert turn_rate_rad_s(V, 0.0) == 0.0 and turn_rate_rad_s(0.0, 0.5) == 0.0


@pytest.mark.parametrize("flap_modes, band", [(0, 0.05), (3, 0.10)])
@pytest.mark.parametrize("bank_deg", [30.0, -30.0])
def test_turn_cyclic_against_the_quasi_steady_flap_response(flap_modes, band, bank_deg):
    """60 kt, 30 deg bank either way, Bo105 with the rigid flap mode (within 5 % of the larger cyclic
    change; measured 3.5 % on theta_1c, 0.7 % on theta_1s) and 3 elastic modes (10 %: the elastic
    blade's Lock number is not the rigid one; measured 7 %); the same trims without the rates differ
    from them by these cyclic changes only (power +0.25-0.35 %)."""
    aircraft = _aircraft(flap_modes)
    rotor = aircraft_rotor(aircraft)
    cond = FlightCondition(mass_kg=2300.0, airspeed_m_s=V, bank_rad=np.radians(bank_deg))
    turn = free_flight_trim(aircraft, rotor.model, cond, rotor.grid, steps_per_rev=48)
    level = free_flight_trim(aircraft, rotor.model, cond, rotor.grid, steps_per_rev=48, turn_rates=False)
    expected = _expected(aircraft, rotor.grid, turn, np.radians(bank_deg))
    got = (turn.x - level.x)[1:3]
    assert got == pytest.approx(expected, abs=band * np.max(np.abs(expected)))
    assert abs(expected[1]) > np.radians(0.3)  # the turn's rates move the cyclic measurably
