"""The Bo105 of ``studies/aircraft/bo105.yaml`` as the level-3 rotor tests use it: the aircraft, its
main rotor, the wind-tunnel flow at a shaft angle, a level-3 rotor model with one rigid flap mode, and
the level-1 reference those tests compare against (blade-element loads of rotor/level1/blade_element.py
with the harmonic balance of the rigid flap equation of rotor/level1/trim.py)."""

from __future__ import annotations

from pathlib import Path

import numpy as np
from scipy.optimize import fsolve

from simulators.rotorcraft.aircraft import load_aircraft
from simulators.rotorcraft.rotor.level1.blade_element import main_rotor_loads
from simulators.rotorcraft.rotor.level3.flap_modes import rigid_flap_mode
from simulators.rotorcraft.rotor.level3.rotor_march import WindTunnelCondition, rotor_model

ROOT = Path(__file__).resolve().parents[2]
AIRCRAFT_FILE = ROOT / "studies" / "aircraft" / "bo105.yaml"
AIRCRAFT = load_aircraft(AIRCRAFT_FILE)
BO105 = AIRCRAFT.main_rotor
RHO, SOUND = 1.225, 340.3


def rigid_model(rotor, grid, **options):
    """The level-3 rotor model of ``rotor`` on ``grid`` with one rigid flap mode (``options``: those of
    :func:`rotor_model`, e.g. ``sections``)."""
    return rotor_model(rotor, rigid_flap_mode(rotor, grid.r), grid.r, grid.weight, grid.lifting, **options)


def flow(mu, shaft_deg, lam):
    """Wind-tunnel flow at shaft angle of attack ``shaft_deg`` (positive nose up, air entering the disc
    from below; negative = shaft tilted forward, a propulsive rotor): the hub moves along +z (down the
    shaft) at mu sin(alpha_s); sea-level density ``RHO`` and speed of sound ``SOUND``."""
    a = np.radians(shaft_deg)
    return WindTunnelCondition(mu * np.cos(a), 0.0, mu * np.sin(a), lam, RHO, SOUND)


def level1(grid, x, f: WindTunnelCondition, drees: bool = False):
    """Level-1 loads of ``BO105`` on ``grid`` and the harmonic-balance residuals of its rigid flap
    equation (3) at controls and flapping ``x`` (6), in flow ``f`` with its uniform induced inflow or,
    ``drees``, Drees' longitudinal gradient about it."""
    one = lambda v: np.array([v])  # noqa: E731
    th0, th1c, th1s, b0, b1c, b1s = x
    loads = main_rotor_loads(
        BO105, grid, theta0=one(th0), theta1c=one(th1c), theta1s=one(th1s), beta0=one(b0),
        beta1c=one(b1c), beta1s=one(b1s), lambda_i=one(f.induced_inflow), mu_x=one(f.mu_x),
        mu_y=one(f.mu_y), mu_z=one(f.mu_z), density_kg_m3=one(RHO), speed_of_sound_m_s=one(SOUND),
        drees=drees)
    i2 = BO105.blade_flap_inertia_kg_m2 * BO105.omega_rad_s**2
    lb2 = BO105.flap_frequency_sq
    flap = np.array([lb2 * b0 - loads.flap_moment_0[0] / i2, (lb2 - 1) * b1c - loads.flap_moment_1c[0] / i2,
                     (lb2 - 1) * b1s - loads.flap_moment_1s[0] / i2])
    return flap, loads


def level1_trim(grid, thrust, f: WindTunnelCondition, drees: bool = False):
    """Level-1 wind-tunnel trim of ``BO105`` on ``grid``: controls and flapping ``x`` (6) for
    ``thrust`` (N) with the tip-path plane normal to the shaft (beta_1c = beta_1s = 0)."""

    def residual(x):
        flap, loads = level1(grid, x, f, drees)
        return np.concatenate([flap, [(loads.thrust_N[0] - thrust) / thrust, x[4], x[5]]])

    return fsolve(residual, [0.12, 0.0, 0.0, 0.05, 0.0, 0.0], xtol=1e-12)
