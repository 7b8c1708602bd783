"""Engine speed: the direct component-matching solve and the deck lookup for a mission's time steps.

Prints, for each engine file, the time of one direct solve of ~1200 operating points (the time steps
of a mission: a police mission of ~5800 s at 5 s steps), the time of the same points through the
cached deck (target: under 5 ms) and the full ``Powerplant.operating_point`` call through the deck
(adds the power-available check and the emission indices). Run: ``python benchmarks/engine_speed.py``.
"""

from __future__ import annotations

import sys
import time
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

from best_times import best_of  # noqa: E402

from simulators.rotorcraft.engine import Powerplant, load_engine  # noqa: E402
from simulators.rotorcraft.engine.off_design import inlet_state  # noqa: E402

N_POINTS = 1200


def main() -> None:
    rng = np.random.default_rng(0)
    for name in ("allison-250-c20b.yaml", "turmo-ivc.yaml"):
        measure(load_engine(ROOT / "studies" / "engines" / name), rng)


def measure(engine, rng) -> None:
    """Time the direct solve, the deck lookup and the powerplant call for one engine."""
    h = rng.uniform(0.0, 3000.0, N_POINTS)
    mach = rng.uniform(0.0, 0.25, N_POINTS)
    dev = rng.uniform(-20.0, 30.0, N_POINTS)
    power = rng.uniform(0.2, 0.95, N_POINTS) * engine.ratings["max_contingency"].power_W
    direct = Powerplant(engine, 1, decks=False)
    direct.operating_point(power[:10], h[:10], mach[:10], dev[:10])          # warm up (running line)
    t0 = time.perf_counter()
    build = Powerplant(engine, 1, decks=True)
    build.operating_point(power[:2], h[:2], mach[:2], dev[:2])               # load or build the deck
    t_deck_ready = time.perf_counter() - t0
    solver = build.solver
    inlet = inlet_state(engine, h, mach, dev)
    t_direct = best_of(lambda: direct.solver.at_power(inlet, power), 3)
    t_lookup = best_of(lambda: solver.at_power(inlet, power), 25)
    t_inlet = best_of(lambda: inlet_state(engine, h, mach, dev), 25)
    solver.direct_points = 0
    t_plant = best_of(lambda: build.operating_point(power, h, mach, dev), 25)
    fallback = solver.direct_points
    print(f"{engine.name}: {N_POINTS} points")
    print(f"  direct solve (vectorised matching)      {t_direct * 1e3:9.2f} ms"
          f"  ({t_direct / N_POINTS * 1e6:.1f} us/point)")
    print(f"  deck lookup (referred inputs -> state)  {t_lookup * 1e3:9.2f} ms   target < 5 ms")
    print(f"  intake/ISA state for the points         {t_inlet * 1e3:9.2f} ms")
    print(f"  Powerplant.operating_point via deck     {t_plant * 1e3:9.2f} ms"
          f"  (+ power available, emissions)")
    print(f"  points solved directly (outside deck)   {fallback:9d}")
    print(f"  deck load/build on first use            {t_deck_ready:9.2f} s")
    print(f"  speed-up deck vs direct                 {t_direct / t_lookup:9.1f} x")


if __name__ == "__main__":
    main()
