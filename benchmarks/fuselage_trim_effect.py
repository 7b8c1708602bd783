"""Effect of the fuselage interference on the Bo105-like trim with the level-3 rotor (Goulos 2012 sec.
5.3.2, Figs. 5.9-5.12; issue 14): free-flight level-3 trims of ``studies/aircraft/bo105.yaml`` at 2 200 kg,
sea level, level flight, advance ratio 0-0.36, without and with the inflow of the ROBIN body of
``studies/aircraft/bo105-fuselage.yaml`` (scaled to the rotor radius, as the thesis uses ROBIN for the
Bo105). Prints a markdown table (power, collective, both cyclics, pitch, flapping) and the CPU time.

With ``--wake [--development disc|momentum]`` a third column per cell: a second trim pass whose rotor
grid also carries the rotor downwash on the body (simulators/rotorcraft/fuselage/wake_coupling.py),
computed from the first pass's trim (its uniform induced inflow, attitude and wake skew).

Run from the repository root: ``python benchmarks/fuselage_trim_effect.py [--flap-modes N] [--inflow
uniform|peters_he] [--peters-he-harmonics N] [--peters-he-max-power P] [--wake]`` (default: the
aircraft file's level-3 options).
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
from simulators.rotorcraft.fuselage.wake import DiscInflow  # noqa: E402
from simulators.rotorcraft.fuselage.wake_coupling import WakeCoupledInterference, wake_inflow_ratio  # noqa: E402
from simulators.rotorcraft.model_selection import ModelChoice, select_models  # noqa: E402
from simulators.rotorcraft.rotor.level1 import trim as level1  # noqa: E402
from simulators.rotorcraft.rotor.level3.aircraft_rotor import aircraft_rotor  # noqa: E402
from simulators.rotorcraft.rotor.level3.direct_trims import level3_trim_conditions, trim_nodes  # noqa: E402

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


def trims_with_wake(aircraft, first: dict[str, np.ndarray], development: str,
                    mass_kg: float = 2200.0) -> dict[str, np.ndarray]:
    """Second pass: each condition trimmed with the wake term of the first pass's trim added."""
    n = MU.size
    mr = aircraft.main_rotor
    speed = MU * mr.tip_speed_m_s
    zero = np.zeros(n)
    args = [np.full(n, mass_kg), speed, zero, zero, zero, zero, np.full(n, np.inf)]
    c, reason = level1.physical_condition(aircraft, *args)
    rotor = aircraft_rotor(aircraft)
    base = rotor.grid.fuselage
    rows, errors = [], []
    for i in range(n):
        pitch = first["pitch_rad"][i]
        u, w = speed[i] * np.cos(pitch), speed[i] * np.sin(pitch)   # level flight, body axes
        inflow = DiscInflow(first["induced_inflow_ratio"][i] * mr.tip_speed_m_s, mr.radius_m)
        term = wake_inflow_ratio(base, u, 0.0, w, inflow, mr.tip_speed_m_s, development)
        grid = dataclasses.replace(rotor.grid, fuselage=WakeCoupledInterference(base, term))
        raw, _, err = trim_nodes(aircraft, dataclasses.replace(rotor, grid=grid), c.take(np.array([i])))
        rows.append(raw)
        errors += err
    raw = {k: np.concatenate([np.atleast_1d(r[k]) for r in rows]) for k in rows[0]}
    reason = reason.copy()
    for i, text in enumerate(errors):
        if text and reason[i] == "":
            reason[i] = f"level-3 trim did not converge ({text})"
    return level1.finish(aircraft, raw, reason, np.ones(n, dtype=bool), args[4], np.zeros(n))


def main() -> None:
    parser = argparse.ArgumentParser()
    parser.add_argument("--flap-modes", type=int, default=None)
    parser.add_argument("--inflow", choices=("uniform", "peters_he"), default=None)
    parser.add_argument("--peters-he-harmonics", type=int, default=None)
    parser.add_argument("--peters-he-max-power", type=int, default=None)
    parser.add_argument("--wake", action="store_true", help="add the rotor downwash on the body (2nd pass)")
    parser.add_argument("--development", choices=("disc", "momentum"), default="momentum")
    args = parser.parse_args()
    aircraft = select_models(load_aircraft(ROOT / "studies/aircraft/bo105.yaml"),
                             ModelChoice(rotor_model="level3"))
    options = {k: v for k, v in (("flap_modes", args.flap_modes), ("inflow", args.inflow),
                                 ("peters_he_harmonics", args.peters_he_harmonics),
                                 ("peters_he_max_power", args.peters_he_max_power)) if v is not None}
    if options:
        aircraft = dataclasses.replace(aircraft, rotor_level3=dataclasses.replace(aircraft.rotor_level3,
                                                                                  **options))
    geometry = ROOT / "studies/aircraft/bo105-fuselage.yaml"
    on = select_models(aircraft, ModelChoice(fuselage_interference=True, fuselage_geometry_file=geometry))
    start = time.process_time()
    outs = [trims(aircraft), trims(on)]
    if args.wake:
        outs.append(trims_with_wake(on, outs[1], args.development))
    cpu = time.process_time() - start
    labels = "without / with" + (f" / with + wake ({args.development})" if args.wake else "")
    print(f"level-3 options: {aircraft.rotor_level3}; {len(outs) * MU.size} trims in {cpu:.1f} s CPU")
    print("| advance ratio | " + " | ".join(f"{m:.2f}" for m in MU) + " |")
    print("|---|" + "---|" * MU.size)
    for key, name, factor, fmt in ROWS:
        scale = factor if factor is not None else 180.0 / np.pi
        cells = [" / ".join(fmt.format(o[key][j] * scale) for o in outs) for j in range(MU.size)]
        print(f"| {name}, {labels} | " + " | ".join(cells) + " |")
    theta_1c = outs[0]["cyclic_lateral_rad"]
    for label, out in zip(("with", "with + wake"), outs[1:], strict=False):
        change = (out["cyclic_lateral_rad"] - theta_1c) / np.abs(theta_1c)
        print(f"| theta_1c change, {label} | " + " | ".join(f"{100 * c:+.0f} %" for c in change) + " |")
    print("feasible:", [o["feasible"].tolist() for o in outs])
    print("reasons:", [r for o in outs for r in list(o["reason"]) if r])


if __name__ == "__main__":
    main()
