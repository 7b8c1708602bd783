"""Periodic shooting of the lag modes and the march's stop at its periodicity floor (issue 13, the thesis'
configuration's cost): the closed-form periodic orbit of the march's own recursion against the
recursion marched one revolution (it must return to its start) and against the continuous oscillator's
exact steady response (the step's fifth-order error), and the stop rule of the periodic march on
prescribed periodicity histories (a decaying transient runs on, a floor stops, a large floor runs to the
revolution cap)."""

from types import SimpleNamespace

import numpy as np
import pytest

from simulators.rotorcraft.rotor.level3 import wind_tunnel_trim as wtt
from simulators.rotorcraft.rotor.level3.modal_integrator import duhamel_integrator
from simulators.rotorcraft.rotor.level3.periodic_projection import (
    discrete_periodic_response,
    periodic_response,
)

OMEGA = 44.4  # rad/s, the Bo105's rotor speed


def _forcing(n: int, blades: int = 3):
    """A revolution of forcing with a mean, 1/rev, 2/rev and 9/rev parts, the last sample at the end."""
    psi = np.arange(1, n + 1) * 2 * np.pi / n
    f = np.stack([0.2 + np.cos(psi) + 0.3 * np.sin(3 * psi), 0.5 * np.sin(2 * psi + 0.4),
                  np.cos(9 * psi)], -1)
    return f[:, None, :] * (1.0 + 0.1 * np.arange(blades))[None, :, None]


def _modes():
    """Lag-like modes: 0.69/rev (the Bo105's first lag mode), 5.5/rev and 13.3/rev, 2 % damping."""
    return np.array([0.69, 5.47, 13.25]) * OMEGA, np.full(3, 0.02)


def test_shooting_orbit_is_periodic_under_the_march_recursion():
    """Marching the implicit-stencil recursion one revolution from the returned end state, with the same
    periodic forcing, comes back to it (round-off); without the shooting the 0.69/rev mode's transient
    decays by only exp(-2 pi 0.02 0.69) = 0.917 per revolution."""
    n = 72
    w, zeta = _modes()
    integ = duhamel_integrator(w, zeta, 2 * np.pi / n / OMEGA)
    forces = _forcing(n)
    q0, v0 = discrete_periodic_response(integ.transition, integ.weights["implicit"], forces)
    q, v = q0.copy(), v0.copy()
    for s in range(n):  # the step from sample s - 1 to s uses the forces at samples s - 4 .. s
        window = np.stack([forces[(s - 4 + j) % n] for j in range(5)])
        q, v = integ.step(q, v, window, stencil="implicit")
    assert np.max(np.abs(q - q0)) < 1e-12 * np.max(np.abs(q0))
    assert np.max(np.abs(v - v0)) < 1e-12 * np.max(np.abs(v0))


def test_shooting_orbit_converges_to_the_continuous_steady_response_at_fifth_order():
    """Against the oscillator's exact steady response (harmonic by harmonic, :func:`periodic_response`):
    the difference is the step's interpolation error and falls by about 2^5 when the step halves
    (asserted > 16x from 36 to 72 steps per revolution and from 72 to 144)."""
    w, zeta = _modes()
    errors = []
    for n in (36, 72, 144):
        integ = duhamel_integrator(w, zeta, 2 * np.pi / n / OMEGA)
        forces = _forcing(n)
        q, _ = discrete_periodic_response(integ.transition, integ.weights["implicit"], forces)
        exact, _ = periodic_response(forces, w, zeta, OMEGA)
        errors.append(np.max(np.abs(q - exact)) / np.max(np.abs(exact)))
    assert errors[0] / errors[1] > 16 and errors[1] / errors[2] > 16
    assert errors[1] < 1e-4  # 9/rev forcing sampled 8 times a period at 72 steps


def _fake_march(periodicities):
    """A march whose successive calls report ``periodicities``; records the calls."""
    calls = []

    def march(model, controls, flow, state, n_revs, steps_per_rev, inflow):
        calls.append(n_revs)
        p = periodicities[min(len(calls), len(periodicities)) - 1]
        return SimpleNamespace(periodicity=p, state=state, generalised_forces=None)
    return march, calls


@pytest.mark.parametrize("history, expected_marches", [
    ([0.36, 5e-2, 8.7e-3, 1.6e-3, 1.29e-3, 1.28e-3], 6),   # the thesis configuration at 42 kt: a floor
    ([0.36, 5e-2, 1e-2, 2e-3, 4e-4, 8e-5, 1.6e-5, 3e-6, 6e-7], 9),  # a decaying transient: to tolerance
    ([0.5, 0.3, 0.2, 0.19, 0.189, 0.188], 30),  # a large floor (deep stall): to the revolution cap
])
def test_periodic_march_stops_at_its_floor_only(monkeypatch, history, expected_marches):
    march, calls = _fake_march(history)
    monkeypatch.setattr(wtt, "march", march)
    monkeypatch.setattr(wtt, "march_integrator", lambda model, steps: None)
    model = SimpleNamespace(lag_modes=None)
    res = wtt._periodic(model, None, None, None, 72, 1e-6, 60, None)
    assert len(calls) == expected_marches
    assert res.periodicity == history[min(expected_marches, len(history)) - 1]
