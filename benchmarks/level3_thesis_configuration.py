"""The thesis' own level-3 configuration in a mission (issue 13): Peters-He m = 0..8 / r^12 (79 states),
6 elastic flap + 6 elastic lag modes, Leishman-Beddoes sections (the NACA 0012 constants as the stand-in
for the Bo105's NACA 23012, docs/rotor-level3.md), against the aircraft file's configuration (Peters-He
m = 0..4 / r^6, 6 flap modes, quasi-steady sections), Bo105-like aircraft.

For each configuration: one free-flight trim at ``--speed-kt`` (CPU), then a reduced level-3 deck (its
increment on ``--nodes`` advance-ratio nodes, one node in weight, climb and tip Mach:
``performance_deck.CORRECTION_NODES`` replaced for this run; the level-1 decks under it are the full
ones) and a short mission on it (take-off, a 100 kt cruise of about 11 km, landing) with its fuel and
time. Decks go to a fresh cache folder (``ROTORSTUDY_CACHE_DIR`` set to a temporary directory unless
given). A reduced deck measures the cost and the difference between the configurations along the
advance ratio, not the deck's accuracy. Session 8: the thesis configuration's top node (mu = 0.36) did
not converge (retreating-blade stall with Leishman-Beddoes sections) and its mission did not finish in
27 min; session 9: the node converges by continuation from its line's neighbour and the mission flies
(docs/validation.md).

Run from the repository root: ``python benchmarks/level3_thesis_configuration.py [--nodes 4]``.
"""

from __future__ import annotations

import argparse
import dataclasses
import os
import re
import sys
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))


CONFIGURATIONS = {
    "file": None,
    "thesis": {"inflow": "peters_he", "peters_he_harmonics": 8, "peters_he_max_power": 12, "flap_modes": 6,
               "lag_modes": 6, "sections": "leishman_beddoes", "aerofoil": "naca0012"},
}


def _cpu() -> float:
    """CPU seconds of this process and its finished children (the deck's pool workers)."""
    import resource

    me, children = (resource.getrusage(w) for w in (resource.RUSAGE_SELF, resource.RUSAGE_CHILDREN))
    return me.ru_utime + me.ru_stime + children.ru_utime + children.ru_stime


def _aircraft_file(folder: Path, options: dict | None) -> Path:
    """bo105.yaml with its engine path made absolute and, given ``options``, its rotor_level3 block
    replaced."""
    text = (ROOT / "studies/aircraft/bo105.yaml").read_text()
    text = text.replace("engine_file: ../engines/", f"engine_file: {ROOT}/studies/engines/")
    if options is not None:
        block = "rotor_level3:\n" + "".join(f"  {k}: {v}\n" for k, v in options.items())
        text, n = re.subn(r"^rotor_level3:\n(?:  .*\n)+", block, text, flags=re.M)
        assert n == 1, "rotor_level3 block not found"
    path = folder / f"bo105-{'file' if options is None else 'thesis'}.yaml"
    path.write_text(text)
    return path


def _one_trim(aircraft_path: Path, speed_kt: float):
    from simulators.rotorcraft.aircraft import load_aircraft
    from simulators.rotorcraft.rotor.level1.trim import FlightCondition
    from simulators.rotorcraft.rotor.level3.aircraft_rotor import aircraft_rotor
    from simulators.rotorcraft.rotor.level3.trim_outputs import trim_level3
    from simulators.rotorcraft.units import KT_TO_M_S

    aircraft = load_aircraft(aircraft_path)
    aircraft = dataclasses.replace(aircraft, rotor_model="level3")
    rotor = aircraft_rotor(aircraft)
    cpu = time.process_time()
    out, _ = trim_level3(aircraft, rotor, FlightCondition(mass_kg=2300.0, airspeed_m_s=speed_kt * KT_TO_M_S))
    return out, time.process_time() - cpu


def main() -> None:
    parser = argparse.ArgumentParser()
    parser.add_argument("--nodes", type=int, default=4, help="level-3 nodes along the advance ratio")
    parser.add_argument("--speed-kt", type=float, default=100.0, help="airspeed of the single trim")
    args = parser.parse_args()
    import numpy as np

    from simulators.rotorcraft.mission_adapter import MissionAdapter
    from tests.hop_mission import hop_mission, reduced_level3_folder

    mission = hop_mission(100.0, 500.0, 0.1, payload_kg=200.0, name="hop100")
    folder = reduced_level3_folder(args.nodes, "thesis-config-", mission)
    results = {}
    for name, options in CONFIGURATIONS.items():
        path = _aircraft_file(folder, options)
        out, trim_cpu = _one_trim(path, args.speed_kt)
        keys = ("collective_rad", "cyclic_lateral_rad", "cyclic_longitudinal_rad")
        deg = " / ".join(f"{np.degrees(float(np.ravel(out[k])[0])):.2f}" for k in keys)
        power = float(np.ravel(out["power_required_W"])[0]) / 1e3
        print(f"{name:6s}: one trim at {args.speed_kt:.0f} kt, 2300 kg: {trim_cpu:.1f} s CPU, power "
              f"{power:.1f} kW, collective / cyclics {deg} deg", flush=True)
        numerics = {"decks": True, "rotor_model": "level3", "time_step_s": 10, "dynamic_time_step_s": 2}
        adapter = MissionAdapter({"aircraft": str(path), "mission": str(folder / "hop.yaml"),
                                  "numerics": numerics}, base_dir=folder, source="study.yaml")
        cpu, wall = _cpu(), time.perf_counter()
        ev = adapter.evaluate({})
        results[name] = ev.outputs
        o = ev.outputs
        print(f"{name:6s}: mission fuel {o['fuel_kg']:.3f} kg, feasible {o['feasible']:.0f}, "
              f"max power {ev.outputs.get('max_power_kW', float('nan')):.1f} kW; deck built and mission "
              f"flown in {_cpu() - cpu:.1f} s CPU (pool workers included) / {time.perf_counter() - wall:.1f} "
              f"s wall", flush=True)
    for key in ("fuel_kg", "max_power_kW", "nox_kg"):
        if key in results["file"]:
            ratio = results["thesis"][key] / results["file"][key] - 1
            print(f"{key}: thesis / file configuration {ratio:+.2%}")
    print(f"load average {os.getloadavg()}; cache {os.environ['ROTORSTUDY_CACHE_DIR']}")


if __name__ == "__main__":
    main()
