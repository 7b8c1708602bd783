"""The police mission of ``studies/police.yaml`` (baseline design, one ``study simulate``) on level-3
performance decks with the fuselage interference, without and with the rotor wake on the body, and on
the level-1 decks with the wake (issue 14). Prints fuel, NOx, EPNL, the CPU time of each run (deck
builds included: this process and its pool processes), the level-3 nodes trimmed and the look-ups the
decks did not cover (trimmed directly in this process: ``RotorDeck._direct``, level 1 or level 3).

``--nodes cw,mu,lc,mtip`` replaces ``performance_deck.CORRECTION_NODES`` (default 3,11,6,1: the full
deck, 198 level-3 nodes per deck); a reduced grid measures the path and the size of the effect, not
the deck's accuracy. The decks go to ``ROTORSTUDY_CACHE_DIR`` (a fresh temporary folder unless set).

Run from the repository root: ``python benchmarks/fuselage_wake_level3_police.py [--nodes 1,6,1,1]``.
"""

from __future__ import annotations

import argparse
import contextlib
import io
import json
import os
import resource
import sys
import tempfile
import time
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

RUNS = (("level 1, wake", ["--rotor", "level1", "--fuselage-wake", "momentum"]),
        ("level 3, no wake", ["--rotor", "level3", "--fuselage-wake", "off"]),
        ("level 3, wake", ["--rotor", "level3", "--fuselage-wake", "momentum"]))


def _cpu() -> float:
    me, children = (resource.getrusage(w) for w in (resource.RUSAGE_SELF, resource.RUSAGE_CHILDREN))
    return me.ru_utime + me.ru_stime + children.ru_utime + children.ru_stime


def _count_direct_trims() -> list[int]:
    """Wrap the decks' direct trims (level 1's and level 3's ``_direct``) to record the number of
    conditions of each call made in this process; returns the list they append to."""
    from simulators.rotorcraft.rotor.level1.rotor_deck import RotorDeck
    from simulators.rotorcraft.rotor.level3.performance_deck import Level3Deck

    calls: list[int] = []
    for cls in (RotorDeck, Level3Deck):
        original = cls.__dict__["_direct"]

        def counted(self, *conditions, _original=original):
            calls.append(int(np.size(conditions[0])))
            return _original(self, *conditions)

        cls._direct = counted
    return calls


def main() -> None:
    parser = argparse.ArgumentParser()
    parser.add_argument("--nodes", default="3,11,6,1", help="level-3 nodes per axis: cw,mu,lc,mtip")
    parser.add_argument("--only", default=None, help="run only the runs whose label contains this text")
    args = parser.parse_args()
    os.environ.setdefault("ROTORSTUDY_CACHE_DIR", tempfile.mkdtemp(prefix="rotorstudy-cache-"))
    from simulators.rotorcraft.rotor.level3 import performance_deck
    from workflows.cli import main as study

    direct = _count_direct_trims()
    counts = dict(zip(("cw", "mu", "lc", "mtip"), map(int, args.nodes.split(",")), strict=True))
    performance_deck.CORRECTION_NODES = counts
    print(f"level-3 nodes {counts}; cache {os.environ['ROTORSTUDY_CACHE_DIR']}")
    common = ["simulate", str(ROOT / "studies/police.yaml"), "--json", "--fuselage-interference", "on",
              "--fuselage-geometry", str(ROOT / "studies/aircraft/bo105-fuselage.yaml")]
    for label, extra in RUNS:
        if args.only and args.only not in label:
            continue
        direct.clear()
        cpu, wall, out = _cpu(), time.perf_counter(), io.StringIO()
        with contextlib.redirect_stdout(out):
            code = study([*common, *extra])
        r = {"fuel_kg": float("nan"), "nox_kg": float("nan"), "epnl_db": float("nan"),
             "max_power_kW": float("nan"), "feasible": float("nan"),
             **(json.loads(out.getvalue()) if code == 0 else {})}
        print(f"{label:<17} exit {code}: fuel {r['fuel_kg']:.3f} kg, NOx {r['nox_kg']:.4f} kg, EPNL "
              f"{r['epnl_db']:.3f} dB, max power {r['max_power_kW']:.1f} kW, feasible {r['feasible']:.0f}; "
              f"{_cpu() - cpu:.1f} s CPU / "
              f"{time.perf_counter() - wall:.1f} s wall; "
              f"direct trims {sum(direct)} in {len(direct)} look-ups",
              flush=True)


if __name__ == "__main__":
    main()
