"""Effect of the fuselage interference on the Bo105-like trim with the level-3 rotor (Goulos 2012 sec.
5.3.2, Figs. 5.9-5.12; issue 14): free-flight level-3 trims of ``studies/aircraft/bo105.yaml`` at 2 200 kg,
sea level, level flight, advance ratio 0-0.36, without and with the inflow of the ROBIN body of
``studies/aircraft/bo105-fuselage.yaml`` (scaled to the rotor radius, as the thesis uses ROBIN for the
Bo105). Prints a markdown table (power, collective, both cyclics, pitch, flapping) and the CPU time.

Run from the repository root: ``python benchmarks/fuselage_trim_effect.py [--flap-modes N]``
(default: the aircraft file's level-3 options).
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
from simulators.rotorcraft.model_selection import ModelChoice, select_models  # noqa: E402
from simulators.rotorcraft.rotor.level3.direct_trims import level3_trim_conditions  # noqa: E402

MU = np.array([0.0, 0.05, 0.10, 0.15, 0.20, 0.25, 0.30, 0.36])
ROWS = (("power_required_W", "power (kW)", 1e-3, "{:.1f}"),
        ("collective_rad", "collective (deg)", None, "{:.2f}"),
        ("cyclic_lateral_rad", "theta_1c (deg)", None, "{:.2f}"),
        ("cyclic_longitudinal_rad", "theta_1s (deg)", None, "{:.2f}"),
        ("pitch_rad", "pitch (deg)", None, "{:.2f}"),
        ("trim_roll_rad", "trim roll (deg)", None, "{:.2f}"),
        ("beta1c_rad", "beta_1c (deg)", None, "{:.2f}"),
        ("beta1s_rad", "beta_1s (deg)", None, "{:.2f}"))


def trims(aircraft, mass_kg: float = 2200.0) -> dict[str, np.ndarray]:
    n = MU.size
    speed = MU * aircraft.main_rotor.tip_speed_m_s
    zero = np.zeros(n)
    return level3_trim_conditions(aircraft, np.full(n, mass_kg), speed, zero, zero, zero, zero,
                                  np.full(n, np.inf))


def main() -> None:
    parser = argparse.ArgumentParser()
    parser.add_argument("--flap-modes", type=int, default=None)
    args = parser.parse_args()
    aircraft = select_models(load_aircraft(ROOT / "studies/aircraft/bo105.yaml"),
                             ModelChoice(rotor_model="level3"))
    if args.flap_modes is not None:
        aircraft = dataclasses.replace(aircraft, rotor_level3=dataclasses.replace(
            aircraft.rotor_level3, flap_modes=args.flap_modes))
    geometry = ROOT / "studies/aircraft/bo105-fuselage.yaml"
    on = select_models(aircraft, ModelChoice(fuselage_interference=True, fuselage_geometry_file=geometry))
    start = time.process_time()
    off_out, on_out = trims(aircraft), trims(on)
    cpu = time.process_time() - start
    print(f"level-3 options: {aircraft.rotor_level3}; {2 * MU.size} trims in {cpu:.1f} s CPU")
    print("| advance ratio | " + " | ".join(f"{m:.2f}" for m in MU) + " |")
    print("|---|" + "---|" * MU.size)
    for key, name, factor, fmt in ROWS:
        scale = factor if factor is not None else 180.0 / np.pi
        pairs = zip(off_out[key], on_out[key], strict=True)
        cells = [f"{fmt.format(a * scale)} / {fmt.format(b * scale)}" for a, b in pairs]
        print(f"| {name}, without / with | " + " | ".join(cells) + " |")
    theta_1c = off_out["cyclic_lateral_rad"]
    change = (on_out["cyclic_lateral_rad"] - theta_1c) / np.abs(theta_1c)
    print("| theta_1c change | " + " | ".join(f"{100 * c:+.0f} %" for c in change) + " |")
    print("feasible:", off_out["feasible"].tolist(), on_out["feasible"].tolist())
    print("reasons:", [r for r in list(off_out["reason"]) + list(on_out["reason"]) if r])


if __name__ == "__main__":
    main()
