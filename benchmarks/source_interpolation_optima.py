"""Error of the interpolated noise-source database along the flight paths of the police optima and the
selection (:mod:`simulators.rotorcraft.noise.parameter_source`), against the database built exactly at
the changed parameter.

For each design (the baseline and the ``optimise``/``select`` steps' designs of a police run's
``summary.json``) and each flat-plate area (default: the midpoints 1.08 and 1.32 m^2 between the nodes
0.96, 1.2, 1.44 m^2 that the default node spacing 0.2 gives, where linear interpolation errs most):
the mission is simulated once with the area changed, exactly as the ``uncertainty`` step does (the
adapter's interpolated database), and its noise is computed again on the same trajectory with the
database built at that area. Printed per design: the source band levels at every trajectory sample
(the blended hemispheres of the flight conditions the mission flies, thrust correction included, all
directions and bands): rms and largest difference, interpolated - built; and the EPNL over the
populated area(s) with each database. Databases are cached (deck cache): a rerun only simulates.

Run: /work/venv/bin/python benchmarks/source_interpolation_optima.py \
        --summary results/police/summary.json [--at 1.08 1.32]
"""

from __future__ import annotations

import argparse
import json
import os
import subprocess
import sys
import time
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))  # this checkout's code, not an installed one

from simulators.rotorcraft.noise import mission_noise
from simulators.rotorcraft.noise.rotor_source import source_database
from workflows.design_space import DesignSpace
from workflows.study import load_study

ROOT = Path(__file__).resolve().parents[1]
KEY = "fuselage.flat_plate_area_m2"
TRAJECTORY = ("time_s", "lat_deg", "lon_deg", "height_m", "airspeed_m_s", "heading_rad",
              "flight_path_angle_rad", "pitch_rad", "roll_rad", "main_rotor_thrust_N", "tpp_aoa_rad",
              "advance_ratio", "mass_kg")  # fmt: skip


def designs_of(summary_path: Path, space: DesignSpace) -> dict[str, dict[str, float]]:
    """The baseline and every optimise/select step's design of a run's summary."""
    steps = json.loads(summary_path.read_text())["steps"]
    chosen = {"baseline": space.baseline_design()}
    for name, entry in steps.items():
        if entry.get("kind") in ("optimise", "select") and entry.get("design"):
            chosen[name] = space.complete(entry["design"])
    return chosen


def band_level_differences(interpolated, built, series) -> tuple[float, float]:
    """rms and largest |difference| [dB] of the source spectra of the two databases at every sample of
    the trajectory (its airspeed, flight-path angle and thrust), over every direction and band."""
    args = (series["airspeed_m_s"], series["flight_path_angle_rad"])
    blend_i, blend_b = interpolated.blend(*args), built.blend(*args)
    assert np.array_equal(blend_i.corner, blend_b.corner)
    thrust = np.asarray(series["main_rotor_thrust_N"], dtype=float)
    # thrust correction: the direction-independent part of each sample
    shift = blend_i.thrust_correction_db(thrust) - blend_b.thrust_correction_db(thrust)
    node_diff = blend_i.spl - blend_b.spl                    # (nodes, nE, nA, 24)
    square_sum, count, largest = 0.0, 0, 0.0
    for start in range(0, len(thrust), 64):
        k = slice(start, start + 64)
        diff = np.einsum("tc,tceab->teab", blend_i.weight[k], node_diff[blend_i.corner[k]])
        diff += shift[k][:, None, None, :]
        square_sum += float(np.sum(diff**2))
        count += diff.size
        largest = max(largest, float(np.abs(diff).max()))
    return float(np.sqrt(square_sum / count)), largest


def main() -> None:
    parser = argparse.ArgumentParser()
    parser.add_argument("--summary", type=Path, default=ROOT / "results" / "police" / "summary.json")
    parser.add_argument("--study", type=Path, default=ROOT / "studies" / "police.yaml")
    parser.add_argument("--at", type=float, nargs="+", default=[1.08, 1.32], help="flat-plate areas [m2]")
    args = parser.parse_args()
    commit = subprocess.run(["git", "-C", str(ROOT), "rev-parse", "--short", "HEAD"],
                            capture_output=True, text=True).stdout.strip()  # fmt: skip
    print(f"code at commit {commit}; designs of {args.summary}")
    study = load_study(args.study)
    adapter = study.checked_adapter()
    adapter.setup()
    space = DesignSpace.from_study(study)
    settings = adapter._noise_settings
    for value in args.at:
        t, cpu = time.perf_counter(), time.process_time()
        built = source_database(adapter._aircraft_with({KEY: value}), settings.source)
        print(f"flat-plate area {value:g} m2: database built in {time.perf_counter() - t:.1f} s wall, "
              f"{time.process_time() - cpu:.1f} s CPU (0 if cached)")  # fmt: skip
        print("| design | band levels rms [dB] | max [dB] | EPNL built [dB] | EPNL interpolated [dB] | "
              "diff [dB] |")
        print("|---|---|---|---|---|---|")
        for name, design in designs_of(args.summary, space).items():
            inputs = {**space.inputs(design), f"aircraft:{KEY}": value}
            _, _, perf, noise = adapter.simulate(inputs)
            if noise is None:
                print(f"| {name} | infeasible | | | | |")
                continue
            interpolated = adapter._noise_database(inputs)
            trajectory = {k: perf.series[k] for k in TRAJECTORY}
            aircraft = adapter._aircraft_with({KEY: value})
            exact = mission_noise(aircraft, trajectory, settings, database=built)
            e_i = float(np.mean(list(noise.area_epnl_db.values())))
            e_b = float(np.mean(list(exact.area_epnl_db.values())))
            rms, largest = band_level_differences(interpolated, built, perf.series)
            print(f"| {name} | {rms:.3f} | {largest:.2f} | {e_b:.3f} | {e_i:.3f} | {e_i - e_b:+.4f} |")
    print(f"load average: {' '.join(f'{x:.1f}' for x in os.getloadavg())} (on {os.cpu_count()} cores)")


if __name__ == "__main__":
    main()
