"""Speed of the rotorcraft trim: one direct trim (target < 20 ms) and one deck lookup for a mission's
~1200 time steps (target < 5 ms). Prints the measured figures (median of repeats).

Run: /work/venv/bin/python benchmarks/trim_speed.py [AIRCRAFT.yaml]
"""

from __future__ import annotations

import sys
import time
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

from best_times import median_wall_cpu  # noqa: E402

from simulators.rotorcraft.aircraft import load_aircraft  # noqa: E402
from simulators.rotorcraft.performance import PowerModel  # noqa: E402
from simulators.rotorcraft.units import FPM_TO_M_S, KT_TO_M_S  # noqa: E402


def main(path: str) -> None:
    aircraft = load_aircraft(path)
    direct = PowerModel(aircraft, decks=False)
    deck = PowerModel(aircraft, decks=True)
    start = time.perf_counter()
    _ = deck.deck
    build = time.perf_counter() - start
    rng = np.random.default_rng(0)
    n = 1200
    steps = (rng.uniform(aircraft.oew_kg, aircraft.mtow_kg, n), rng.uniform(0, 140, n) * KT_TO_M_S,
             rng.uniform(-1000, 1500, n) * FPM_TO_M_S, rng.uniform(0, 3000, n),
             np.radians(rng.uniform(0, 30, n)))
    mass = 0.5 * (aircraft.oew_kg + aircraft.mtow_kg)
    one = direct.power_required(mass, 80 * KT_TO_M_S, 0.0, 500.0)
    assert bool(one["feasible"]), one["reason"]
    t_direct, c_direct = median_wall_cpu(lambda: direct.power_required(mass, 80 * KT_TO_M_S, 0.0, 500.0), 15)
    t_deck, c_deck = median_wall_cpu(lambda: deck.power_required(*steps), 30)
    print(f"aircraft: {aircraft.name}")
    print(f"deck build or cache load: {build * 1e3:.0f} ms")
    table = deck.deck.free_air
    degrees = ", ".join(f"{name} {s.degree}" for name, s in zip(table.names, table.splines, strict=True))
    rows = int(np.prod([spline.degree + 1 for spline in table.splines]))
    print(f"deck interpolation: B-spline degree per axis {degrees} ({rows} coefficient rows per point)")
    print(f"one direct trim: {t_direct * 1e3:.2f} ms wall, {c_direct * 1e3:.2f} ms CPU "
          f"(target < 20 ms, ratio {t_direct / 0.020:.2f} wall, {c_direct / 0.020:.2f} CPU)")
    print(f"deck lookup, {n} time steps: {t_deck * 1e3:.2f} ms wall, {c_deck * 1e3:.2f} ms CPU "
          f"(target < 5 ms, ratio {t_deck / 0.005:.2f} wall, {c_deck / 0.005:.2f} CPU; "
          f"{deck.deck.last_direct} points trimmed directly)")


if __name__ == "__main__":
    default = Path(__file__).resolve().parents[1] / "studies" / "aircraft" / "bo105.yaml"
    main(sys.argv[1] if len(sys.argv) > 1 else str(default))
