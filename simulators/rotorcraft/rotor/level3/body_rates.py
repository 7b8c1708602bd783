"""Body angular rates of a steady coordinated turn in the level-3 free-flight trim (Goulos 2012 Eq. 4.3:
the body's angular velocity in the blade kinematics; Padfield, *Helicopter Flight Dynamics*, 2007,
section 4.2, Eq. 4.4 for the Euler-angle rates).

A turn at bank ``phi_b`` and true airspeed ``V`` has the heading rate ``psi_dot = g tan(phi_b) / V``
(load factor ``1 / cos(phi_b)``, as level 1's banked frame). With the Euler angles ``theta`` (pitch)
and ``phi = phi_b + phi_trim`` (the reported roll attitude) and ``theta_dot = phi_dot = 0`` the body
rates are ``p = -psi_dot sin(theta)``, ``q = psi_dot sin(phi) cos(theta)``, ``r = psi_dot cos(phi)
cos(theta)`` (body axes: roll starboard-down, pitch nose-up, yaw nose-starboard). The shaft axes are
the body axes turned nose-down about y by the shaft tilt (as :func:`.free_flight_balance.body_flow`).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

from simulators.rotorcraft.aircraft import Aircraft

G0 = 9.80665


@dataclass(frozen=True)
class ShaftRates:
    """Angular rates of the hub in shaft axes (rad/s): roll starboard-down, pitch nose-up, and the yaw
    rate about the shaft (nose starboard; not used by the march)."""

    roll_rad_s: float
    pitch_rad_s: float
    yaw_rad_s: float


NO_RATES = ShaftRates(0.0, 0.0, 0.0)


def turn_rate_rad_s(airspeed_m_s: float, bank_rad: float) -> float:
    """Heading rate of a coordinated level turn (0 at zero airspeed: a hover turn is not modelled)."""
    if airspeed_m_s <= 1e-6:
        return 0.0
    return G0 * math.tan(bank_rad) / airspeed_m_s


def shaft_rates(aircraft: Aircraft, heading_rate_rad_s: float, pitch_rad: float,
                roll_rad: float) -> ShaftRates:
    """Hub rates in shaft axes of a steady heading rate at Euler pitch and roll attitudes (rad)."""
    if heading_rate_rad_s == 0.0:
        return NO_RATES
    p = -heading_rate_rad_s * math.sin(pitch_rad)
    q = heading_rate_rad_s * math.sin(roll_rad) * math.cos(pitch_rad)
    r = heading_rate_rad_s * math.cos(roll_rad) * math.cos(pitch_rad)
    cg, sg = math.cos(aircraft.main_rotor.shaft_tilt_rad), math.sin(aircraft.main_rotor.shaft_tilt_rad)
    return ShaftRates(cg * p + sg * r, q, -sg * p + cg * r)
