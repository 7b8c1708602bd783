"""Speed of the level-3 rotor building blocks (issue 13): one wind-tunnel march revolution and one
wind-tunnel trim of the Bo105 rotor (rigid flap mode and 6 elastic flap modes, 4 blades x 12 stations,
72 steps per revolution); one Peters-He state-derivative evaluation (79 states) and one Leishman-Beddoes
step of 4 x 12 elements; free-flight trims of the Bo105 in the configuration of its aircraft file
(Peters-He m = 0..4 / r^6, 6 elastic flap modes, quasi-steady sections) at mu = 0, 0.1, 0.2, 0.3 and
0.35, wall time and CPU time (the issue's target: 2 s on one core). Prints the measured times.

Run from the repository root: ``python benchmarks/rotor_level3_speed.py``.
"""

from __future__ import annotations

import sys
import time
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

from simulators.rotorcraft.aircraft import load_aircraft  # noqa: E402
from simulators.rotorcraft.modal import blade_modes, load_blade  # noqa: E402
from simulators.rotorcraft.rotor.level1.blade_element import rotor_grid  # noqa: E402
from simulators.rotorcraft.rotor.level3.aerofoil_constants import load_lb_constants  # noqa: E402
from simulators.rotorcraft.rotor.level3.flap_modes import elastic_flap_modes, rigid_flap_mode  # noqa: E402
from simulators.rotorcraft.rotor.level3.lb_stall import lb_initial_state, lb_step  # noqa: E402
from simulators.rotorcraft.rotor.level3.peters_he import peters_he_inflow  # noqa: E402
from simulators.rotorcraft.rotor.level3.rotor_march import (  # noqa: E402
    Controls,
    WindTunnelCondition,
    initial_state,
    march,
    rotor_model,
)
from simulators.rotorcraft.rotor.level3.wind_tunnel_trim import TrimTargets, wind_tunnel_trim  # noqa: E402


def best_of(function, repeats: int) -> float:
    times = []
    for _ in range(repeats):
        start = time.perf_counter()
        function()
        times.append(time.perf_counter() - start)
    return min(times)


def main() -> None:
    file = ROOT / "studies" / "aircraft" / "bo105.yaml"
    rotor = load_aircraft(file).main_rotor
    grid = rotor_grid(rotor, n_radial=12, n_azimuth=72)
    mu, shaft = 0.2, np.radians(-5.0)
    flow = WindTunnelCondition(mu * np.cos(shaft), 0.0, mu * np.sin(shaft), 0.02, 1.225, 340.3)
    controls = Controls(np.radians(8.0), np.radians(1.0), np.radians(-4.0))
    flap = blade_modes(load_blade(file), rotor_speed_rad_s=rotor.omega_rad_s, n_modes=6)["flap"]
    for name, modes in (("rigid flap mode", rigid_flap_mode(rotor, grid.r)),
                        ("6 elastic flap modes", elastic_flap_modes(flap, rotor, grid.r, 6))):
        model = rotor_model(rotor, modes, grid.r, grid.weight, grid.lifting)
        t_rev = best_of(lambda m=model: march(m, controls, flow, initial_state(m), n_revs=1), 3)
        start = time.perf_counter()
        guess = Controls(0.12, 0.0, 0.0)
        sol = wind_tunnel_trim(model, flow, TrimTargets(30000.0), guess, initial_state(model))
        t_trim = time.perf_counter() - start
        print(f"{name:22s}: one revolution {1e3 * t_rev:7.1f} ms, wind-tunnel trim {t_trim:5.2f} s "
              f"({sol.iterations} Newton iterations)")
    ph = peters_he_inflow()
    tau = np.zeros(ph.n_states)
    tau[0] = 0.005
    states = ph.steady_states(tau, 0.2, 0.01)
    t_ph = best_of(lambda: [ph.derivative(states, tau, 0.2, 0.01) for _ in range(100)], 3) / 100
    print(f"Peters-He derivative ({ph.n_states} states): {1e6 * t_ph:7.1f} us")
    lb = load_lb_constants("naca0012")
    alpha = np.full((4, 12), np.radians(8.0))
    mach = np.full((4, 12), 0.5)
    st = lb_initial_state(lb, alpha, mach)
    steps = lambda: [lb_step(lb, st, alpha, 0.0, mach, 170.0, 0.27, 1e-4) for _ in range(100)]  # noqa: E731
    t_lb = best_of(steps, 3) / 100
    print(f"Leishman-Beddoes step (48 elements): {1e6 * t_lb:7.1f} us")
    free_flight(load_aircraft(file))


def free_flight(aircraft) -> None:
    from simulators.rotorcraft.rotor.level1.trim import FlightCondition
    from simulators.rotorcraft.rotor.level3.aircraft_rotor import aircraft_rotor
    from simulators.rotorcraft.rotor.level3.free_flight_trim import free_flight_trim

    rotor = aircraft_rotor(aircraft)
    for mu in (0.0, 0.1, 0.2, 0.3, 0.35):
        cond = FlightCondition(mass_kg=2300.0, airspeed_m_s=mu * aircraft.main_rotor.tip_speed_m_s)
        wall, cpu = time.perf_counter(), time.process_time()
        sol = free_flight_trim(aircraft, rotor.model, cond, rotor.grid)
        wall, cpu = time.perf_counter() - wall, time.process_time() - cpu
        print(f"free-flight trim mu = {mu}: {wall:5.2f} s wall, {cpu:5.2f} s CPU ({sol.iterations} Broyden "
              f"iterations, {sol.marches} periodic marches)")


if __name__ == "__main__":
    main()
