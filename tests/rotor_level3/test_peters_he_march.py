"""The level-3 march driven by the Peters-He wake (blade lift -> pressure coefficients -> inflow states
-> element inflow, every step), trimmed in the wind tunnel, against Glauert's momentum inflow and beside
level 1 with the Drees longitudinal inflow gradient (an independent empirical inflow model)."""

import numpy as np
import pytest
from scipy.optimize import brentq

from simulators.rotorcraft.rotor.level1.blade_element import rotor_grid
from simulators.rotorcraft.rotor.level3.inflow_models import PetersHeCoupling
from simulators.rotorcraft.rotor.level3.peters_he import peters_he_inflow
from simulators.rotorcraft.rotor.level3.rotor_march import Controls, initial_state
from simulators.rotorcraft.rotor.level3.wind_tunnel_trim import TrimTargets, wind_tunnel_trim
from tests.rotor_level3.bo105_rotor import BO105, RHO, flow, level1_trim, rigid_model

GRID = rotor_grid(BO105, n_radial=12, n_azimuth=72)
MODEL = rigid_model(BO105, GRID)


def test_trapezoidal_step_settles_on_the_steady_solution():
    ph = peters_he_inflow(4, 6)
    tau = ph.forcing(np.full((4, GRID.r.size), 0.002) * GRID.r, GRID.r, GRID.weight, np.arange(4) * np.pi / 2)
    states = np.zeros(ph.n_states)
    states[0] = 0.01
    for _ in range(1500):
        states = ph.step_trapezoidal(states, tau, 0.2, 0.01, 2 * np.pi / 72)
    steady = ph.steady_states(tau, 0.2, 0.01)
    assert np.max(np.abs(states - steady)) < 1e-6 * np.max(np.abs(steady))


@pytest.mark.slow
def test_peters_he_march_mean_inflow_power_and_lateral_cyclic():
    """Bo105, mu = 0.2, shaft -4 deg, thrust 25 kN (harmonics 0..4, powers to r^6 for speed): the
    trimmed mean inflow lambda_m is Glauert's within 2 % (measured 1.0 %); the non-uniform wake costs
    power (0-10 % above the uniform-inflow trim at Glauert's inflow; measured 4 %); and the
    longitudinal inflow gradient shifts the lateral cyclic theta_1c the same way as level 1's Drees
    model, by 0.5-2 times as much (measured 1.15 deg against 0.84 deg)."""
    mu, thrust = 0.2, 25000.0
    f = flow(mu, -4.0, 0.0)
    coupling = PetersHeCoupling(peters_he_inflow(4, 6), BO105.radius_m, BO105.tip_speed_m_s, RHO,
                                f.mu_x, f.mu_y, f.mu_z, GRID.r, GRID.weight)
    sol = wind_tunnel_trim(MODEL, f, TrimTargets(thrust), Controls(0.12, 0.0, 0.0), initial_state(MODEL),
                           inflow=coupling, periodicity=1e-4, max_revs=12, tolerance=1e-5)
    ct = thrust / (RHO * np.pi * BO105.radius_m**2 * BO105.tip_speed_m_s**2)
    lam_g = brentq(lambda li: li - ct / (2 * np.sqrt(f.mu_x**2 + (li - f.mu_z) ** 2)), 1e-6, 1.0)
    assert np.sqrt(3) * sol.result.state.inflow[0] == pytest.approx(lam_g, rel=0.02)
    fu = flow(mu, -4.0, lam_g)
    uniform = wind_tunnel_trim(MODEL, fu, TrimTargets(thrust), Controls(0.12, 0.0, 0.0), initial_state(MODEL))
    assert 1.0 < sol.result.power_W / uniform.result.power_W < 1.10
    shift_l3 = sol.controls.theta1c_rad - uniform.controls.theta1c_rad
    shift_l1 = level1_trim(GRID, thrust, fu, drees=True)[1] - level1_trim(GRID, thrust, fu)[1]
    assert shift_l1 > 0 and 0.5 < shift_l3 / shift_l1 < 2.0
