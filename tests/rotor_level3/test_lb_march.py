"""The level-3 march with Leishman-Beddoes sections (NACA 0012 constants on the Bo105 rotor: the only
aerofoil with constants so far): attached-flow trim beside the quasi-steady one, and dynamic stall
confined to the retreating side at high thrust and advance ratio."""

import numpy as np
import pytest

from simulators.rotorcraft.rotor.level1.blade_element import rotor_grid
from simulators.rotorcraft.rotor.level3.aerofoil_constants import load_lb_constants
from simulators.rotorcraft.rotor.level3.rotor_march import Controls, initial_state, march
from simulators.rotorcraft.rotor.level3.section_models import LBSections
from simulators.rotorcraft.rotor.level3.wind_tunnel_trim import TrimTargets, wind_tunnel_trim
from tests.rotor_level3.bo105_rotor import BO105, flow, rigid_model

GRID = rotor_grid(BO105, n_radial=12, n_azimuth=72)
QS = rigid_model(BO105, GRID)
LB = rigid_model(BO105, GRID, sections=LBSections(load_lb_constants("naca0012"), BO105.section))


@pytest.mark.slow
def test_attached_flow_trim_is_close_to_quasi_steady():
    """mu = 0.2, 25 kN: no leading-edge separation anywhere; the collective within 1 deg of the
    quasi-steady trim (lower: the Prandtl-Glauert lift slope exceeds the level-1 constant one; measured
    -0.48 deg), cyclics within 0.5 deg and power within 10 % (measured +6 %: LB pressure drag)."""
    f = flow(0.2, -4.0, 0.012)
    qs = wind_tunnel_trim(QS, f, TrimTargets(25000.0), Controls(0.12, 0.0, 0.0), initial_state(QS))
    lb = wind_tunnel_trim(LB, f, TrimTargets(25000.0), Controls(0.12, 0.0, 0.0), initial_state(LB),
                          periodicity=1e-4)
    assert not lb.result.vortex_shedding.any()
    d = np.degrees(np.array([lb.controls.theta0_rad - qs.controls.theta0_rad,
                             lb.controls.theta1c_rad - qs.controls.theta1c_rad,
                             lb.controls.theta1s_rad - qs.controls.theta1s_rad]))
    assert -1.0 < d[0] < 0.0
    assert np.all(np.abs(d[1:]) < 0.5)
    assert lb.result.power_W == pytest.approx(qs.result.power_W, rel=0.10)


def test_dynamic_stall_occurs_on_the_retreating_side():
    """mu = 0.3, controls of a 40 kN quasi-steady trim: leading-edge vortices are shed on the retreating
    side (psi 200-340 deg, outboard stations included) and nowhere on the advancing side
    (psi 30-165 deg), on every blade."""
    f = flow(0.3, -6.0, 0.012)
    qs = wind_tunnel_trim(QS, f, TrimTargets(40000.0), Controls(0.12, 0.0, 0.0), initial_state(QS))
    res = march(LB, qs.controls, f, initial_state(LB), n_revs=4)
    shed = res.vortex_shedding
    psi = np.degrees(res.psi)
    for b in range(BO105.n_blades):
        psi_b = (psi + 360.0 * b / BO105.n_blades) % 360.0
        advancing = (psi_b > 30) & (psi_b < 165)
        retreating = (psi_b > 200) & (psi_b < 340)
        assert not shed[advancing, b].any()
        assert shed[retreating, b].any()
        assert shed[retreating, b][:, GRID.r > 0.8].any()
