"""A mission flown on level-3 performance decks with the rotor wake on the fuselage (issue 14): the
short 40 kt hop of tests/fuselage/test_fuselage_wake_mission.py, Bo105-like aircraft, ROBIN body of
``bo105-fuselage.yaml``, ``numerics: {decks: true, rotor_model: level3, fuselage_interference: true}``,
without and with ``fuselage_wake: momentum``. Prints fuel, the cache entries each run added (the
wake's decks have their own keys) and the CPU time.

The level-3 deck's increment is built on ``--nodes`` level-3 nodes along the advance ratio (one node in
weight, climb and tip Mach: ``performance_deck.CORRECTION_NODES`` replaced for this run; the default
grid of 198 nodes costs about 10 min of 2 cores without the wake, and each node is 2-3 trims with it,
the wake's passes); the level-1 decks under it are the full ones. The decks go to a fresh cache folder
(``ROTORSTUDY_CACHE_DIR`` set to a temporary directory unless given). A reduced deck: a measurement of
the path, not of the deck's accuracy.

Run from the repository root: ``python benchmarks/fuselage_wake_level3_mission.py [--nodes 3]``.
"""

from __future__ import annotations

import argparse
import hashlib
import os
import sys
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))


def _cpu() -> float:
    """CPU seconds of this process and its finished children (the deck's pool workers)."""
    import resource

    me, children = (resource.getrusage(w) for w in (resource.RUSAGE_SELF, resource.RUSAGE_CHILDREN))
    return me.ru_utime + me.ru_stime + children.ru_utime + children.ru_stime


def main() -> None:
    parser = argparse.ArgumentParser()
    parser.add_argument("--nodes", type=int, default=3, help="level-3 nodes along the advance ratio")
    args = parser.parse_args()
    from simulators.rotorcraft.mission_adapter import MissionAdapter
    from tests.fuselage.test_fuselage_wake_mission import MISSION
    from tests.hop_mission import reduced_level3_folder

    folder = reduced_level3_folder(args.nodes, "hop-", MISSION)
    results = {}
    for wake in ("off", "momentum"):
        numerics = {"decks": True, "rotor_model": "level3", "fuselage_interference": True,
                    "fuselage_wake": wake, "time_step_s": 10, "dynamic_time_step_s": 2}
        adapter = MissionAdapter({"aircraft": str(ROOT / "studies/aircraft/bo105.yaml"),
                                  "mission": str(folder / "hop.yaml"), "numerics": numerics,
                                  "fuselage_geometry": str(ROOT / "studies/aircraft/bo105-fuselage.yaml")},
                                 base_dir=folder, source="study.yaml")
        cache = Path(os.environ["ROTORSTUDY_CACHE_DIR"])
        before = set(cache.rglob("*"))
        cpu, wall = _cpu(), time.perf_counter()
        ev = adapter.evaluate({})
        results[wake] = ev.outputs["fuel_kg"]
        key = hashlib.sha256(adapter.fingerprint().encode()).hexdigest()[:12]
        print(f"wake {wake:8s}: fuel {ev.outputs['fuel_kg']:.3f} kg, feasible {ev.outputs['feasible']:.0f}, "
              f"fingerprint {key}, decks built and flown in {_cpu() - cpu:.1f} s CPU "
              f"(pool workers included) / {time.perf_counter() - wall:.1f} s wall; new cache entries "
              f"{len(set(cache.rglob('*')) - before)}")
    print(f"fuel with the wake / without: {results['momentum'] / results['off'] - 1:+.2%}; cache "
          f"{os.environ['ROTORSTUDY_CACHE_DIR']}")


if __name__ == "__main__":
    main()
