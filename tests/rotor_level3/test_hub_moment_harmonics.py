"""Hub moments over the revolution and their N_b/rev amplitudes (`hub_moment_harmonics.py`) against
closed forms: the rotating-to-fixed frame filter of a 4-bladed rotor (blade harmonics 1, 3, 5 to the
hub's mean and 4/rev; 2/rev and 4/rev of the blade cancel); hover symmetry of the march; a rigid
articulated blade with hinge offset, whose mean hub moment is ``N_b/2 e R S_beta Omega^2 beta_1c`` to
first order in the offset (the centrifugal hinge shear of the tilted disc; Johnson, *Helicopter Theory*,
1980, on hub moments of articulated rotors with offset)."""

import dataclasses

import numpy as np

from simulators.rotorcraft.rotor.level1.blade_element import rotor_grid
from simulators.rotorcraft.rotor.level3.hub_moment_harmonics import (
    harmonic_amplitude,
    hub_moment_history,
    rigid_blade_moment,
)
from simulators.rotorcraft.rotor.level3.rotor_march import Controls, WindTunnelCondition, initial_state, march
from tests.rotor_level3.bo105_rotor import BO105, rigid_model


def test_four_blades_pass_harmonics_3_and_5_at_4_per_rev():
    psi = np.linspace(0.0, 2 * np.pi, 72, endpoint=False)
    a1, b1, a2, a3, b3, a4, a5 = 900.0, -300.0, 700.0, 120.0, -80.0, 500.0, 45.0
    m = (a1 * np.cos(psi) + b1 * np.sin(psi) + a2 * np.cos(2 * psi) + a3 * np.cos(3 * psi)
         + b3 * np.sin(3 * psi) + a4 * np.cos(4 * psi) + a5 * np.cos(5 * psi))
    hub = hub_moment_history(m, psi, 4)
    assert np.allclose(hub.mean(axis=0), [-2.0 * b1, -2.0 * a1], atol=1e-9)
    amp = harmonic_amplitude(hub, 4)
    assert np.allclose(amp, [2 * np.hypot(a5 - a3, b3), 2 * np.hypot(a3 + a5, b3)], rtol=1e-12)
    other = [harmonic_amplitude(hub, k) for k in (1, 2, 3, 5, 6, 7)]
    assert np.max(np.abs(other)) < 1e-9


def _hover(rotor, theta1s_deg=0.0, revs=12):
    grid = rotor_grid(rotor, n_radial=16, n_azimuth=72)
    model = rigid_model(rotor, grid)
    flow = WindTunnelCondition(0.0, 0.0, 0.0, 0.05, 1.225, 340.3)
    res = march(model, Controls(np.radians(8.0), 0.0, np.radians(theta1s_deg)), flow, initial_state(model),
                n_revs=revs)
    return res, hub_moment_history(rigid_blade_moment(rotor, res, grid.weight), res.psi, rotor.n_blades)


def test_hover_without_cyclic_has_no_hub_moment():
    """Axisymmetric hover: every blade the same steady load, no hub moment at any instant."""
    res, hub = _hover(BO105)
    scale = BO105.flap_spring_N_m_per_rad * abs(res.beta0_rad)
    assert np.max(np.abs(hub)) < 1e-9 * scale


def test_articulated_offset_hub_moment_against_closed_form():
    """Free hinge (no spring) with offsets e = 2 % and 4 %, hover with 2 deg lateral cyclic (the disc
    tilts forward-back: beta_1c): mean hub pitch moment against ``-N_b/2 e R S Omega^2 beta_1c``
    and the roll moment against ``-N_b/2 e R S Omega^2 beta_1s``: they differ by the first-order
    aerodynamic part of the hinge shear, about ``e R / r_aero`` with the lift's centre ``r_aero ~ 0.75 R``
    (measured 2.7 % at e = 2 %, 5.7 % at 4 %: 1.03 and 1.07 e / 0.75; tested 0.5-1.5 e / 0.75); the
    4/rev amplitudes of a tilted disc in hover are zero (1e-4 of the mean: the march's transient)."""
    for e in (0.02, 0.04):
        rotor = dataclasses.replace(BO105, hinge_offset=e, flap_spring_N_m_per_rad=0.0)
        res, hub = _hover(rotor, theta1s_deg=-2.0)
        length = rotor.radius_m * (1 - e)
        s_beta = 1.5 * rotor.blade_flap_inertia_kg_m2 / length
        k = 0.5 * rotor.n_blades * e * rotor.radius_m * s_beta * rotor.omega_rad_s**2
        closed = np.array([-k * res.beta1s_rad, -k * res.beta1c_rad])
        mean = hub.mean(axis=0)
        deviation = np.linalg.norm(mean - closed) / np.linalg.norm(closed)
        assert 0.5 * e / 0.75 < deviation < 1.5 * e / 0.75
        assert np.max(harmonic_amplitude(hub, rotor.n_blades)) < 1e-4 * np.linalg.norm(mean)


def _bo105_trim_4_per_rev(n_modes: int):
    from simulators.rotorcraft.rotor.level1.trim import FlightCondition
    from simulators.rotorcraft.rotor.level3.aircraft_rotor import aircraft_rotor
    from simulators.rotorcraft.rotor.level3.free_flight_trim import free_flight_trim
    from simulators.rotorcraft.rotor.level3.trim_hub_forces import hub_force_outputs
    from tests.rotor_level3.bo105_rotor import AIRCRAFT

    opts = dataclasses.replace(AIRCRAFT.rotor_level3, inflow="uniform", flap_modes=n_modes, lag_modes=0,
                               radial_stations=10, steps_per_rev=48)
    aircraft = dataclasses.replace(AIRCRAFT, rotor_model="level3", rotor_level3=opts)
    rotor = aircraft_rotor(aircraft)
    cond = FlightCondition(mass_kg=2300.0, airspeed_m_s=0.25 * aircraft.main_rotor.tip_speed_m_s)
    sol = free_flight_trim(aircraft, rotor.model, cond, rotor.grid, steps_per_rev=48)
    out = hub_force_outputs(aircraft, rotor, sol, cond)
    res = sol.evaluation.result
    curvature = hub_moment_history(res.q_blade0[:, :n_modes] @ rotor.model.modes.root_moment_N_m, res.psi,
                                   aircraft.main_rotor.n_blades)
    vib = np.array([out["hub_vibratory_roll_N_m"], out["hub_vibratory_pitch_N_m"]])
    return vib, harmonic_amplitude(curvature, aircraft.main_rotor.n_blades)


def test_bo105_4_per_rev_hub_moments_converge_in_modes():
    """Bo105 elastic hingeless blade, free-flight trim at mu = 0.25 (uniform inflow): the 4/rev hub roll
    and pitch moments of ``study trim``'s outputs (force summation, Eqs. 4.27-4.29) with 3 and 6 flap
    modes agree within 2 % (measured 0.3 %, about 475 N m each); the root-curvature route gives the same
    within 20 % (measured 10-11 % lower: its known error at the root's stiffness step,
    docs/rotor-level3.md)."""
    three, _ = _bo105_trim_4_per_rev(3)
    six, curvature = _bo105_trim_4_per_rev(6)
    assert np.all(six > 100.0)
    assert np.max(np.abs(three / six - 1.0)) < 0.02
    assert np.max(np.abs(curvature / six - 1.0)) < 0.2
