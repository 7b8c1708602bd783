"""Pre-cone in the level-3 march (``RotorModel.precone_rad``, ``rotor_march.precone_forces``; thesis
Eq. 4.6b) against the closed form of a rigid spring-restrained blade with no offset in hover (Johnson,
*Helicopter Theory*, 1980, s. 9.2; Bramwell, *Helicopter Dynamics*, 2001, s. 9.4): the flap equation
about the coned axis ``delta = beta - beta_p``,

    I delta'' + I Omega^2 nu^2 delta = M_aero - I Omega^2 beta_p    (nu^2 = 1 + K / (I Omega^2)),

so at the same controls in hover (where the aerodynamic moment does not depend on the coning) the
coning from the hub plane grows by ``beta_p (nu^2 - 1) / nu^2`` and the spring moment falls by
``I Omega^2 (nu^2 - 1) beta_p / nu^2``: the pre-cone relieves the root. For the Bo105's elastic
hingeless blade (force-summation root moment, Eqs. 4.27-4.29) the relief lies between zero and the
stiff blade's ``Omega^2 beta_p int m r (r - eR) dr`` (the blade bends down under the pre-cone's load)."""

import dataclasses

import numpy as np

from simulators.rotorcraft.rotor.level1.blade_element import rotor_grid
from simulators.rotorcraft.rotor.level3.rotor_march import Controls, WindTunnelCondition, initial_state, march
from tests.rotor_level3.bo105_rotor import BO105, rigid_model

GRID = rotor_grid(BO105, n_radial=12, n_azimuth=72)
PRECONE = np.radians(3.0)
HOVER = WindTunnelCondition(0.0, 0.0, 0.0, 0.05, 1.225, 340.3)
CONTROLS = Controls(np.radians(8.0), 0.0, 0.0)


def _hover(model):
    res = march(model, CONTROLS, HOVER, initial_state(model), n_revs=10)
    root = float(np.mean(res.q_blade0[:, :1] @ model.modes.root_moment_N_m))
    return res, root


def test_rigid_spring_blade_coning_and_root_relief_against_closed_form():
    model = rigid_model(BO105, GRID)
    nu2 = BO105.flap_frequency_sq
    i_omega2 = BO105.blade_flap_inertia_kg_m2 * BO105.omega_rad_s**2
    base, root0 = _hover(model)
    coned, root1 = _hover(dataclasses.replace(model, precone_rad=PRECONE))
    assert abs((coned.beta0_rad - base.beta0_rad) / (PRECONE * (nu2 - 1) / nu2) - 1.0) < 1e-3
    relief = i_omega2 * (nu2 - 1) * PRECONE / nu2
    assert abs((root0 - root1) / relief - 1.0) < 1e-3
    assert abs(coned.thrust_N / base.thrust_N - 1.0) < 1e-9   # hover: the aerodynamics see no coning
    assert coned.periodicity < 1e-6


def _elastic_hover(precone_deg: float, n_modes: int = 6):
    from simulators.rotorcraft.rotor.level3.aircraft_rotor import aircraft_rotor
    from simulators.rotorcraft.rotor.level3.hub_force_summation import gauss_points, march_hub_moments
    from tests.rotor_level3.bo105_rotor import AIRCRAFT

    opts = dataclasses.replace(AIRCRAFT.rotor_level3, inflow="uniform", flap_modes=n_modes, lag_modes=0,
                               sections="quasi_steady", radial_stations=10, steps_per_rev=48,
                               precone_deg=precone_deg)
    rotor = aircraft_rotor(dataclasses.replace(AIRCRAFT, rotor_model="level3", rotor_level3=opts))
    model = rotor.model
    res = march(model, CONTROLS, HOVER, initial_state(model), n_revs=10, steps_per_rev=48)
    mr = AIRCRAFT.main_rotor
    _, _, loads = march_hub_moments(rotor.blade, rotor.modal_solution, n_modes, res, model.r, mr.root_cutout,
                                    mr.n_blades, mr.omega_rad_s, precone_rad=model.precone_rad)
    r, w = gauss_points(rotor.blade)
    stiff = mr.omega_rad_s**2 * np.radians(precone_deg) * np.sum(
        w * rotor.blade.mass_per_length_kg_m(r) * r * (r - rotor.blade.root_radius_m("flap")))
    nu2 = (model.modes.frequencies_rad_s[0] / mr.omega_rad_s) ** 2
    return res, float(np.mean(loads.root_moment_N_m)), stiff, nu2


def test_elastic_hingeless_root_relief_as_the_equivalent_spring_blade():
    """Bo105 elastic hingeless blade, 6 flap modes, hover at fixed controls, 3 deg pre-cone: the
    force-summation root moment is relieved by about the fraction ``(nu_1^2 - 1) / nu_1^2`` (the rigid
    spring blade of the first mode's frequency, above) of the stiff blade's ``Omega^2 beta_p int m r
    (r - eR) dr``: measured 0.172 against 0.206 (tested within 25 %); thrust unchanged."""
    base, root0, _, _ = _elastic_hover(0.0)
    coned, root1, stiff, nu2 = _elastic_hover(3.0)
    fraction = (root0 - root1) / stiff
    assert abs(fraction / ((nu2 - 1) / nu2) - 1.0) < 0.25
    assert abs(coned.thrust_N / base.thrust_N - 1.0) < 1e-9
