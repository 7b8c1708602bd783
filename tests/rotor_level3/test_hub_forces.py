"""In-plane hub forces of the level-3 march by force summation (rotor/level3/hub_forces.py; Goulos 2012
Eqs. 4.24a-4.26, 4.30a) against independent references:

- the closed-form H and Y forces of a rigid articulated blade (no offset, no spring) in forward flight:
  Johnson, *Helicopter Theory* (1980) section 5.x's blade-element integral in shaft axes (linear lift,
  constant profile drag, small angles, uniform inflow ``lambda``, linear twist), integrated over
  azimuth and from the root cut-out ``r0`` to the tip (with ``M_k = (1 - r0^(k+1)) / (k + 1)``; at
  ``r0 = 0`` the known form ``C_H / sigma a = mu c_d / 4a + ... + mu (b0^2 + b1c^2) / 4`` with the sign
  of a forward force reversed), evaluated at the march's flapping;
- hover: no cyclic, no in-plane force (symmetry); with cyclic pitch the thrust tilts with the tip-path
  plane (``F_x = T beta_1c``, ``F_y = -T beta_1s``; e.g. Leishman, *Principles of Helicopter
  Aerodynamics*, 2006, section 4.13);
- the d'Alembert loads of a periodic rotor add no mean force (the mean rate of change of momentum of a
  periodic motion vanishes), for the rigid and the elastic Bo105 blade, and they do change the 4/rev
  hub shear (the test can fail).
"""

import dataclasses

import numpy as np
import pytest

from simulators.rotorcraft.rotor.level1.blade_element import rotor_grid
from simulators.rotorcraft.rotor.level3.hub_forces import hub_forces, rigid_blade_inertia
from simulators.rotorcraft.rotor.level3.rotor_march import Controls, WindTunnelCondition, initial_state, march
from tests.rotor_level3.bo105_rotor import BO105, rigid_model

SECTION = dataclasses.replace(BO105.section, cd1=0.0, cd2=0.0, drag_rise_factor=0.0)
ROTOR = dataclasses.replace(BO105, hinge_offset=0.0, flap_spring_N_m_per_rad=0.0, tip_loss_factor=1.0,
                            section=SECTION)
GRID = rotor_grid(ROTOR, n_radial=16, n_azimuth=72)
DENSITY, LAMBDA_I = 1.225, 0.04


@dataclasses.dataclass(frozen=True)
class SmallAngleSections:
    """Johnson's small-angle section: ``d_t = a (theta u_T^2 - u_P u_T)``, ``d_q = a (theta u_T u_P -
    u_P^2) + c_d0 u_T^2`` (per unit 1/2 rho c (Omega R)^2)."""

    a: float = SECTION.lift_slope_per_rad
    cd0: float = SECTION.cd0

    def forces(self, state, theta, theta_rate, ut, up, lifting, tip_speed, sound, chord, dt):
        lift = self.a * lifting * (theta * ut - up)
        return lift * ut, lift * up + self.cd0 * ut * ut, None


def closed_form(mu, lam, t0, tw, th1c, th1s, b0, b1c, b1s, r0):
    """``(T, F_x, F_y) / (N_b 1/2 rho a c (Omega R)^2 R)`` of the rigid articulated blade, twist about
    the shaft (``theta = t0 + tw r + ...``), ``F_x`` forward, ``F_y`` starboard."""
    m = [(1 - r0 ** (k + 1)) / (k + 1) for k in range(4)]
    d = SECTION.cd0 / SECTION.lift_slope_per_rad
    fx = (-mu * (b0**2 + b1c**2) * m[1] / 2 + b0 * (th1c - b1s) * m[2] / 2 - 1.5 * b1c * lam * m[1]
          + b1c * mu * th1s * m[1] / 2 + b1c * (t0 * m[2] + tw * m[3]) - d * mu * m[1]
          - lam * mu * (t0 * m[0] + tw * m[1]) / 2 - lam * th1s * m[1] / 2)
    fy = (b0 * b1c * mu**2 * m[0] - b0 * b1c * m[2] / 2 + 1.5 * b0 * lam * mu * m[0]
          - b0 * mu**2 * th1s * m[0] / 2 - 1.5 * b0 * mu * (t0 * m[1] + tw * m[2]) - b0 * th1s * m[2] / 2
          + b1c * b1s * mu * m[1] / 2 - b1c * mu * th1c * m[1] / 2 + 1.5 * b1s * lam * m[1]
          - b1s * mu**2 * (t0 * m[0] + tw * m[1]) / 2 - b1s * mu * th1s * m[1] - b1s * (t0 * m[2] + tw * m[3])
          - lam * th1c * m[1] / 2)
    thrust = -lam * m[1] + mu**2 * (t0 * m[0] + tw * m[1]) / 2 + mu * th1s * m[1] + t0 * m[2] + tw * m[3]
    return np.array([thrust, fx, fy])


def _march(mu, shaft_deg, controls_deg, sections=None):
    model = rigid_model(ROTOR, GRID, sections=sections)
    a = np.radians(shaft_deg)
    flow = WindTunnelCondition(mu * np.cos(a), 0.0, mu * np.sin(a), LAMBDA_I, DENSITY, 340.3)
    res = march(model, Controls(*np.radians(controls_deg)), flow, initial_state(model), n_revs=14)
    return model, flow, res, hub_forces(model, res, flow.mu_x, flow.mu_y, rigid_blade_inertia(ROTOR))


def _reference(flow, controls_deg, res):
    th0, th1c, th1s = np.radians(controls_deg)
    tw = ROTOR.twist_rad
    k = ROTOR.n_blades * 0.5 * DENSITY * SECTION.lift_slope_per_rad * ROTOR.chord_m \
        * ROTOR.tip_speed_m_s**2 * ROTOR.radius_m
    return k * closed_form(flow.mu_x, LAMBDA_I - flow.mu_z, th0 - 0.75 * tw, tw, th1c, th1s, res.beta0_rad,
                           res.beta1c_rad, res.beta1s_rad, ROTOR.root_cutout)


CASES = [(0.0, 0.0, (8.0, 2.0, -1.0)), (0.1, -2.0, (8.0, 1.0, -3.0)), (0.2, -4.0, (8.0, 1.5, -5.0)),
         (0.3, -6.0, (9.0, 2.0, -7.0))]


@pytest.mark.parametrize("mu, shaft_deg, controls_deg", CASES[:3])
def test_small_angle_blade_against_the_closed_form(mu, shaft_deg, controls_deg):
    """With Johnson's own section the march's hub forces are the closed form's at its flapping within
    1 % of each force, thrust 0.2 % (measured: <= 0.41 %, thrust 0.02 %). At mu = 0.3 (not tested) the
    march's 2/rev and 3/rev flapping, which the closed form omits, enter at ``mu beta_2``: F_x -1.7 %,
    F_y +6.3 %."""
    _, flow, res, hf = _march(mu, shaft_deg, controls_deg, SmallAngleSections())
    ref = _reference(flow, controls_deg, res)
    assert res.thrust_N == pytest.approx(ref[0], rel=2e-3)
    assert hf.mean_N[:2] == pytest.approx(ref[1:], rel=1e-2)


@pytest.mark.parametrize("mu, shaft_deg, controls_deg, band", [(*CASES[0], 0.02), (*CASES[1], 0.03),
                                                               (*CASES[2], 0.10)])
def test_level1_section_against_the_closed_form(mu, shaft_deg, controls_deg, band):
    """The march's own quasi-steady section (resultant velocity, ``atan`` inflow angle) departs from the
    small-angle theory by the square of the inflow angle: within 2 % in hover, 3 % at mu = 0.1 and 10 %
    at mu = 0.2 (measured 1.3, 1.9, 6.9 % on F_x; F_y 0.6-3.3 %); thrust within 1.5 %."""
    _, flow, res, hf = _march(mu, shaft_deg, controls_deg)
    ref = _reference(flow, controls_deg, res)
    assert res.thrust_N == pytest.approx(ref[0], rel=0.015)
    assert hf.mean_N[:2] == pytest.approx(ref[1:], rel=band)


def test_hover_symmetry_and_thrust_tilt():
    """No cyclic: no in-plane force; cyclic pitch: the in-plane force is the thrust tilted with the
    tip-path plane within 1 %; the H and Y forces of hover are the shaft-axes forces turned aft."""
    _, _, res, hf = _march(0.0, 0.0, (8.0, 0.0, 0.0))
    assert np.abs(hf.mean_N[:2]).max() < 1e-6 * res.thrust_N
    _, _, res, hf = _march(0.0, 0.0, (8.0, 2.0, -1.0))
    tilt = res.thrust_N * np.array([res.beta1c_rad, -res.beta1s_rad])
    assert hf.mean_N[:2] == pytest.approx(tilt, rel=1e-2)
    assert (hf.h_force_N, hf.y_force_N) == pytest.approx((-hf.mean_N[0], hf.mean_N[1]))


def test_hub_wind_axes_turn_with_the_sideslip():
    """Eq. 4.30a: the same march seen with the hub's in-plane velocity turned by 90 deg to starboard has
    the H force along -y and the Y force along +x of the shaft."""
    model, flow, res, hf = _march(0.1, -2.0, (8.0, 1.0, -3.0))
    turned = hub_forces(model, res, 0.0, flow.mu_x, rigid_blade_inertia(ROTOR))
    assert turned.h_force_N == pytest.approx(-hf.mean_N[1])
    assert turned.y_force_N == pytest.approx(-hf.mean_N[0])
    assert hf.h_force_N == pytest.approx(-hf.mean_N[0])


def test_inertia_adds_no_mean_force_but_shapes_the_vibratory_shear():
    """d'Alembert loads of the periodic rigid blade: mean force change below 1e-6 of the thrust, the
    4/rev in-plane shear changed by more than 10 %."""
    model, flow, res, hf = _march(0.2, -4.0, (8.0, 1.5, -5.0))
    assert np.abs(hf.mean_N - hf.aerodynamic_mean_N).max() < 1e-6 * res.thrust_N
    aero = hub_forces(model, res, flow.mu_x, flow.mu_y)
    assert np.abs(hf.vibratory_N[:2] - aero.vibratory_N[:2]).max() > 0.1 * aero.vibratory_N[:2].max()


def test_elastic_trim_reports_the_hub_forces_the_balance_used():
    """Bo105 elastic hingeless blade (3 flap modes, uniform inflow), free-flight trim at mu = 0.2: the
    reported force-summation hub forces with the elastic d'Alembert loads have the mean in-plane force
    the trim balanced (the aerodynamic sum) within 1e-5 of the thrust, H is the forward force reversed
    turned by the hub's sideslip, and the inertia changes the 4/rev vertical shear by more than 5 %
    (measured 28.3 -> 18.8 N)."""
    from pathlib import Path

    from simulators.rotorcraft.aircraft import load_aircraft
    from simulators.rotorcraft.rotor.level1.trim import FlightCondition
    from simulators.rotorcraft.rotor.level3.aircraft_rotor import aircraft_rotor
    from simulators.rotorcraft.rotor.level3.free_flight_balance import body_flow
    from simulators.rotorcraft.rotor.level3.free_flight_trim import free_flight_trim
    from simulators.rotorcraft.rotor.level3.trim_hub_forces import hub_force_outputs

    base = load_aircraft(Path(__file__).resolve().parents[2] / "studies" / "aircraft" / "bo105.yaml")
    opts = dataclasses.replace(base.rotor_level3, inflow="uniform", flap_modes=3, lag_modes=0,
                               radial_stations=10, steps_per_rev=48)
    aircraft = dataclasses.replace(base, rotor_model="level3", rotor_level3=opts)
    rotor = aircraft_rotor(aircraft)
    v = 0.2 * aircraft.main_rotor.tip_speed_m_s
    cond = FlightCondition(mass_kg=2300.0, airspeed_m_s=v)
    sol = free_flight_trim(aircraft, rotor.model, cond, rotor.grid, steps_per_rev=48)
    out = hub_force_outputs(aircraft, rotor, sol, cond)
    hub = sol.evaluation.hub
    assert abs(out["hub_force_x_N"] - hub.force_x_N) < 1e-5 * hub.thrust_N
    assert abs(out["hub_force_y_N"] - hub.force_y_N) < 1e-5 * hub.thrust_N
    flow = body_flow(aircraft, v, 0.0, float(sol.x[4]), float(sol.x[5]))
    side = np.arctan2(flow.mu_y, flow.mu_x)
    h = -(hub.force_x_N * np.cos(side) + hub.force_y_N * np.sin(side))
    assert out["hub_h_force_N"] == pytest.approx(h, abs=1e-5 * hub.thrust_N)
    aero = hub_forces(rotor.model, sol.evaluation.result, flow.mu_x, flow.mu_y)
    assert abs(out["hub_vibratory_z_N"] - aero.vibratory_N[2]) > 0.05 * aero.vibratory_N[2]
