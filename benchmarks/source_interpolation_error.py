"""Error of the noise-source database interpolated in an aircraft-file parameter
(:mod:`simulators.rotorcraft.noise.parameter_source`) against the database built at the parameter.

The police study's Bo105, parameter ``fuselage.flat_plate_area_m2`` (file value 1.2 m^2): for each
node spacing s, the databases at the nodes 1.2 (1 + k s) and the one built at the midpoint between two
nodes (where linear interpolation errs most); printed: the largest and rms difference of the band levels
over the whole database, and the police baseline mission's EPNL over the area and its fuel (no change:
the source model does not enter the performance) with the interpolated and the built database, plus the
build times. The databases are cached (deck cache), so a rerun only interpolates.

Run: /work/venv/bin/python benchmarks/source_interpolation_error.py [--steps 0.1 0.2]
"""

from __future__ import annotations

import argparse
import os
import time
from pathlib import Path

import numpy as np

from simulators.rotorcraft.mission_adapter import MissionAdapter
from simulators.rotorcraft.noise import mission_noise
from simulators.rotorcraft.noise.parameter_source import interpolated_database
from simulators.rotorcraft.noise.rotor_source import source_database

STUDIES = Path(__file__).resolve().parents[1] / "studies"
KEY = "fuselage.flat_plate_area_m2"
FILE_VALUE = 1.2


def police_adapter() -> MissionAdapter:
    config = {"aircraft": "aircraft/bo105.yaml", "mission": "missions/police.yaml",
              "noise": "noise/police.yaml",
              "numerics": {"time_step_s": 5, "dynamic_time_step_s": 1, "decks": False}}
    adapter = MissionAdapter(config, base_dir=STUDIES, source="benchmark")
    adapter.check()
    adapter.setup()
    return adapter


def timed_database(adapter, value: float):
    t, cpu = time.perf_counter(), time.process_time()
    db = source_database(adapter._aircraft_with({KEY: value}), adapter._noise_settings.source)
    return db, time.perf_counter() - t, time.process_time() - cpu


def epnl(adapter, value: float, db) -> float:
    _, _, perf, _ = adapter.simulate({f"aircraft:{KEY}": value})
    s = perf.series
    keys = ("time_s", "lat_deg", "lon_deg", "height_m", "airspeed_m_s", "heading_rad",
            "flight_path_angle_rad", "pitch_rad", "roll_rad", "main_rotor_thrust_N", "tpp_aoa_rad",
            "advance_ratio", "mass_kg")
    noise = mission_noise(adapter._aircraft_with({KEY: value}), {k: s[k] for k in keys},
                          adapter._noise_settings, database=db)
    return float(np.mean(list(noise.area_epnl_db.values())))


def main() -> None:
    parser = argparse.ArgumentParser()
    parser.add_argument("--steps", type=float, nargs="+", default=[0.1, 0.2])
    args = parser.parse_args()
    adapter = police_adapter()
    for step in args.steps:
        h = step * FILE_VALUE
        mid = FILE_VALUE + 0.5 * h
        for value in (FILE_VALUE, FILE_VALUE + h, mid):
            _, wall, cpu = timed_database(adapter, value)
            print(f"database at {value:.4g} m2: {wall:.1f} s wall, {cpu:.1f} s CPU (0 if cached)")
        built = timed_database(adapter, mid)[0]
        build = lambda a: source_database(a, adapter._noise_settings.source)  # noqa: E731
        interpolated = interpolated_database(adapter._aircraft_with, {KEY: FILE_VALUE}, {KEY: mid}, build,
                                             step)
        diff = interpolated.spl_db - built.spl_db
        audible = built.spl_db > 20.0
        print(f"step {step:g} ({h:.3g} m2), at {mid:.4g} m2: band levels max |diff| "
              f"{np.abs(diff).max():.3f} dB, rms {np.sqrt(np.mean(diff**2)):.4f} dB, over bands above 20 dB "
              f"max {np.abs(diff[audible]).max():.3f} dB; thrust max rel diff "
              f"{np.abs(interpolated.thrust_N / built.thrust_N - 1).max():.2e}")
        e_built, e_interp = epnl(adapter, mid, built), epnl(adapter, mid, interpolated)
        print(f"  police baseline EPNL: built {e_built:.3f} dB, interpolated {e_interp:.3f} dB "
              f"(difference {e_interp - e_built:+.4f} dB)")
    print(f"load average: {os.getloadavg()[0]:.1f} (on {os.cpu_count()} cores)")


if __name__ == "__main__":
    main()
