"""Chord (lag) bending moments of the level-3 trim (rotor/level3/chord_moments.py, reported by ``study
trim --loads``): the spectral rate and the flap foreshortening velocity against closed forms, and the
thesis' mode-convergence statements for the Bo105 in level flight at mu = 0.197 (Goulos 2012 section
4.3.4, Figs. 4.14a/b: "the basic waveform of chordwise bending moment at r/R = 0.144 is well captured
using a single flap/lag bending mode", "predominantly 1P loading"; at r/R = 0.45 "the inclusion of
higher modal content is important"), with force summation against modal curvature as a cross-check."""

import dataclasses
from pathlib import Path

import numpy as np
import pytest

from simulators.rotorcraft.aircraft import load_aircraft
from simulators.rotorcraft.rotor.level1.trim import FlightCondition
from simulators.rotorcraft.rotor.level3.aircraft_rotor import aircraft_rotor
from simulators.rotorcraft.rotor.level3.chord_moments import foreshortening_rate, periodic_rate
from simulators.rotorcraft.rotor.level3.trim_outputs import trim_level3
from workflows.trim_level3 import bending_moments

ROOT = Path(__file__).resolve().parents[2]
BASE = load_aircraft(ROOT / "studies/aircraft/bo105.yaml")
STATIONS = np.array([0.144, 0.45])


def test_periodic_rate_of_harmonics_is_exact():
    omega, n = 44.4, 72
    psi = 2 * np.pi * np.arange(n) / n
    q = np.stack([0.3 + np.cos(psi) - 0.2 * np.sin(3 * psi), np.sin(2 * psi)], axis=1)
    exact = omega * np.stack([-np.sin(psi) - 0.6 * np.cos(3 * psi), 2 * np.cos(2 * psi)], axis=1)
    assert periodic_rate(q, omega) == pytest.approx(exact, abs=1e-10 * omega)


def test_rigid_flap_foreshortening_rate():
    """A rigid flap mode (slope beta, constant): ``u_dot = -(r - e) beta beta_dot``."""
    r = np.linspace(0.3, 4.9, 101)
    beta, beta_dot = np.array([[0.05]]), np.array([[2.0]])
    got = foreshortening_rate(lambda x: np.ones((1, x.size)), beta, beta_dot, r)
    assert got[0] == pytest.approx(-(r - 0.3) * 0.05 * 2.0, rel=1e-12, abs=1e-15)


def _chord_moments(n_modes: int, torque: bool = False):
    opts = dataclasses.replace(BASE.rotor_level3, flap_modes=n_modes, lag_modes=n_modes, inflow="uniform",
                               sections="quasi_steady", radial_stations=12, steps_per_rev=72)
    aircraft = dataclasses.replace(BASE, rotor_model="level3", rotor_level3=opts)
    rotor = aircraft_rotor(aircraft)
    cond = FlightCondition(mass_kg=2300.0, airspeed_m_s=0.197 * aircraft.main_rotor.tip_speed_m_s)
    _, solution = trim_level3(aircraft, rotor, cond)
    loads = bending_moments(rotor, solution, STATIONS, aircraft)
    if torque:
        return np.array(loads["rotor_torque_N_m"]), solution.evaluation.result.torque_N_m
    return np.array(loads["chord_moment_N_m"]), np.array(loads["chord_moment_modal_curvature_N_m"])


def test_thesis_mode_convergence_of_the_chord_moment():
    """1 vs 6 flap/lag modes: at 0.144 R the oscillatory chord moment of one mode is within 20 % rms of
    six modes' (measured 9 %) and its 1P harmonic holds > 90 % of the oscillatory amplitude (measured
    99.7 %); at 0.45 R one mode misses by more than 15 % (measured 31 %). With six modes, force
    summation and modal curvature agree on the oscillatory rms within 15 % (measured 3 % / 9 %)."""
    one, _ = _chord_moments(1)
    six, six_curvature = _chord_moments(6)
    osc1, osc6 = one - one.mean(axis=0), six - six.mean(axis=0)
    error = np.sqrt(np.mean((osc1 - osc6) ** 2, axis=0)) / np.std(osc6, axis=0)
    assert error[0] < 0.20
    assert error[1] > 0.15
    spectrum = np.abs(np.fft.rfft(osc1[:, 0]))
    assert spectrum[1] / np.sqrt(np.sum(spectrum[1:] ** 2)) > 0.9
    assert np.std(six_curvature, axis=0) == pytest.approx(np.std(six, axis=0), rel=0.15)


def test_force_summation_torque_balances_the_aerodynamic_torque():
    """The rotor torque by force summation of the in-plane loads (drag, lag inertia, flap Coriolis),
    3 + 3 modes at mu = 0.197: its mean is the march's aerodynamic torque within 1 % (the inertial and
    Coriolis parts carry no mean over a periodic revolution: angular momentum; measured -0.46 %, the two
    radial quadratures), and it holds harmonics of N_b = 4 per revolution only."""
    torque, aerodynamic = _chord_moments(3, torque=True)
    assert torque.mean() == pytest.approx(aerodynamic, rel=0.01)
    spectrum = np.abs(np.fft.rfft(torque)) / torque.size
    harmonics = np.arange(spectrum.size)
    assert np.all(spectrum[harmonics % 4 != 0] < 1e-9 * abs(aerodynamic))
    assert spectrum[4] > 1e-4 * abs(aerodynamic)
