"""Effect of the rotor downwash on the body (simulators/rotorcraft/fuselage/wake_coupling.py) on the
level-1 trim of ``studies/aircraft/bo105.yaml`` with the ROBIN body of ``bo105-fuselage.yaml`` (2 200 kg,
sea level, level flight, 12 x 36 blade elements, advance ratio 0-0.36), for the aircraft file's uniform
momentum inflow and for Drees' linear inflow (``inflow: drees``): the wake on the body is fed with the
trimmed rotor's own distribution. Per advance ratio: theta_1c without / with (free stream on the body)
/ with + wake (iterated with the trim to its fixed point, fuselage/wake_trims.py), power and
collective, and the CPU time.

Run from the repository root: ``python benchmarks/fuselage_wake_level1.py [--development disc|momentum]``.
"""

from __future__ import annotations

import argparse
import dataclasses
import sys
import time
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

from simulators.rotorcraft.aircraft import load_aircraft  # noqa: E402
from simulators.rotorcraft.fuselage.wake_trims import level1_wake_raw  # noqa: E402
from simulators.rotorcraft.model_selection import ModelChoice, select_models  # noqa: E402
from simulators.rotorcraft.rotor.level1 import trim as level1  # noqa: E402
from simulators.rotorcraft.rotor.level1.aircraft_grid import aircraft_grid  # noqa: E402
from simulators.rotorcraft.rotor.level1.trim import trim_conditions  # noqa: E402

MU = np.array([0.0, 0.05, 0.10, 0.15, 0.20, 0.25, 0.30, 0.36])
MASS_KG = 2200.0


def trims(aircraft, grid, speed: np.ndarray) -> dict[str, np.ndarray]:
    n = speed.size
    zero = np.zeros(n)
    return trim_conditions(aircraft, np.full(n, MASS_KG), speed, zero, zero, zero, zero, np.full(n, np.inf),
                           grid=grid)


def trims_with_wake(aircraft, grid, speed: np.ndarray, development: str):
    """The trims with the rotor wake on the body at its fixed point (fuselage/wake_trims.py)."""
    n = speed.size
    zero = np.zeros(n)
    wake = select_models(aircraft, ModelChoice(fuselage_wake=development))
    c, reason = level1.physical_condition(wake, np.full(n, MASS_KG), speed, zero, zero, zero, zero,
                                          np.full(n, np.inf))
    raw, converged = level1_wake_raw(wake, grid, c, level1.solve, level1.raw_outputs)
    return level1.finish(wake, raw, reason, converged, zero, zero)


def main() -> None:
    parser = argparse.ArgumentParser()
    parser.add_argument("--development", choices=("disc", "momentum"), default="momentum")
    args = parser.parse_args()
    plain = load_aircraft(ROOT / "studies/aircraft/bo105.yaml")
    geometry = ROOT / "studies/aircraft/bo105-fuselage.yaml"
    print("| inflow | advance ratio | " + " | ".join(f"{m:.2f}" for m in MU) + " |")
    print("|---|---|" + "---|" * MU.size)
    for model in ("uniform", "drees"):
        aircraft = dataclasses.replace(plain, inflow=dataclasses.replace(plain.inflow, model=model))
        on = select_models(aircraft, ModelChoice(fuselage_interference=True, fuselage_geometry_file=geometry))
        speed = MU * aircraft.main_rotor.tip_speed_m_s
        start = time.process_time()
        outs = [trims(aircraft, aircraft_grid(aircraft, 12, 36), speed)]
        grid = aircraft_grid(on, 12, 36)
        outs.append(trims(on, grid, speed))
        outs.append(trims_with_wake(on, grid, speed, args.development))
        cpu = time.process_time() - start
        for key, name, scale, fmt in (("power_required_W", "power (kW)", 1e-3, "{:.1f}"),
                                      ("collective_rad", "collective (deg)", 180 / np.pi, "{:.2f}"),
                                      ("cyclic_lateral_rad", "theta_1c (deg)", 180 / np.pi, "{:.2f}")):
            cells = [" / ".join(fmt.format(o[key][j] * scale) for o in outs) for j in range(MU.size)]
            print(f"| {model} | {name} | " + " | ".join(cells) + " |")
        base = outs[0]["cyclic_lateral_rad"]
        change = [(o["cyclic_lateral_rad"] - base) / np.abs(base) for o in outs[1:]]
        cells = [f"{100 * a:+.0f} / {100 * b:+.0f} %" for a, b in zip(*change, strict=True)]
        print(f"| {model} | theta_1c change, with / with + wake | " + " | ".join(cells) + " |")
        print(f"| {model} | CPU | {cpu:.1f} s for {3 * MU.size} trims |" + " |" * (MU.size - 1))


if __name__ == "__main__":
    main()
