"""The shed wake counted once when the Peters-He wake and Leishman-Beddoes sections run together
(Goulos 2012 section 4.2.4: the shed-wake induced flow must not be duplicated by the inflow and the
unsteady aerodynamics models). Chosen: the Peters-He states carry it (their inflow responds to every
change of blade lift), so LB's circulatory deficiency functions are off (``shed_wake=False``) and LB
keeps its impulsive, separation and vortex parts.

Case: hovering Bo105 rotor with 1/rev cyclic, a very stiff blade (flap frequency x 20: no flapping
feedback, the element incidence follows the pitch) and Peters-He harmonics 0..2, element at 0.75 R,
reduced frequency ``k = c / (2 r R)`` = 0.035. References: (1) the same march with quasi-steady sections
of LB's lift slope (the shed wake once, in the wake model): the chosen case differs only by LB's
3/4-chord pitch-rate and impulsive terms, a phase lead of about ``atan(k)`` + ``k / 2`` rad (3 deg);
(2) Theodorsen's ``C(k) = H1(k) / (H1(k) + i H0(k))`` (Hankel functions of the second kind): the
counted-twice case lags the chosen one by a second two-dimensional shed-wake lag of that order."""

import dataclasses
from functools import lru_cache

import numpy as np
import pytest
from scipy.special import hankel2

from simulators.rotorcraft.rotor.level1.blade_element import rotor_grid
from simulators.rotorcraft.rotor.level3.aerofoil_constants import load_lb_constants
from simulators.rotorcraft.rotor.level3.flap_modes import rigid_flap_mode
from simulators.rotorcraft.rotor.level3.inflow_models import PetersHeCoupling
from simulators.rotorcraft.rotor.level3.lb_attached import lift_slope
from simulators.rotorcraft.rotor.level3.peters_he import peters_he_inflow
from simulators.rotorcraft.rotor.level3.rotor_march import (
    Controls,
    WindTunnelCondition,
    initial_state,
    march,
    rotor_model,
)
from simulators.rotorcraft.rotor.level3.section_models import LBSections, QuasiSteadySections, lb_sections_for
from tests.rotor_level3.bo105_rotor import BO105

GRID = rotor_grid(BO105, n_radial=10, n_azimuth=48)
STIFF = rigid_flap_mode(BO105, GRID.r)
STIFF = dataclasses.replace(STIFF, frequencies_rad_s=STIFF.frequencies_rad_s * 20.0)
NACA0012 = load_lb_constants("naca0012")
FLOW = WindTunnelCondition(0.0, 0.0, 0.0, 0.05, 1.225, 340.3)
CONTROLS = Controls(np.radians(8.0), np.radians(1.0), np.radians(-3.0))
STATION = int(np.argmin(np.abs(GRID.r - 0.75)))


@lru_cache(maxsize=4)
def first_harmonic(kind: str) -> complex:
    """Complex 1/rev normal force of blade 0's element at 0.75 R after 8 revolutions."""
    if kind == "quasi_steady":
        mach = GRID.r[STATION] * BO105.tip_speed_m_s / FLOW.speed_of_sound_m_s
        sections = QuasiSteadySections(dataclasses.replace(
            BO105.section, lift_slope_per_rad=float(lift_slope(NACA0012, mach))))
    elif kind == "once":
        sections = lb_sections_for(NACA0012, BO105.section, "peters_he")
    else:
        sections = LBSections(NACA0012, BO105.section, shed_wake=True)
    model = rotor_model(BO105, STIFF, GRID.r, GRID.weight, GRID.lifting, sections=sections)
    wake = PetersHeCoupling(peters_he_inflow(2, 3), BO105.radius_m, BO105.tip_speed_m_s, 1.225, 0.0, 0.0,
                            0.0, GRID.r, GRID.weight, initial_inflow=0.05)
    res = march(model, CONTROLS, FLOW, initial_state(model), n_revs=8, steps_per_rev=48, inflow=wake)
    return complex(2.0 * np.mean(res.f_z_blade0[:, STATION] * np.exp(-1j * res.psi)))


def theodorsen_phase_deg(k: float) -> float:
    c = hankel2(1, k) / (hankel2(1, k) + 1j * hankel2(0, k))
    return float(np.degrees(np.angle(c)))


def test_the_peters_he_configuration_drops_the_circulatory_lag():
    assert lb_sections_for(NACA0012, BO105.section, "peters_he").shed_wake is False
    assert lb_sections_for(NACA0012, BO105.section, "uniform").shed_wake is True


def test_shed_wake_once_matches_the_wake_model_and_twice_adds_theodorsen_lag():
    k = BO105.chord_m / (2.0 * GRID.r[STATION] * BO105.radius_m)
    lead_deg = np.degrees(np.arctan(k) + 0.5 * k)
    qs, once, twice = (first_harmonic(kind) for kind in ("quasi_steady", "once", "twice"))
    once_vs_qs = np.degrees(np.angle(once / qs))
    assert abs(once) == pytest.approx(abs(qs), rel=0.02)
    assert once_vs_qs == pytest.approx(lead_deg, abs=1.5)  # measured 3.2 deg against 3.0
    twice_vs_once = np.degrees(np.angle(twice / once))
    theodorsen = theodorsen_phase_deg(k)  # -6.5 deg at k = 0.035
    assert 0.5 * theodorsen > twice_vs_once > 1.5 * theodorsen  # measured -5.2 deg
    assert abs(twice) < abs(once)
