"""First-run deck build of a study (issue 16): each deck alone, then shared out over 2 workers.

On a fresh machine a mission study first builds its cached decks (rotor free air and in ground effect,
engine, noise hemisphere database; :mod:`simulators.rotorcraft.deck_builds`). Prints, from empty
temporary caches: the wall and CPU seconds of each build run alone in this process, then the wall time
of all of them through the evaluator's pool (``--jobs``, as ``study run`` does before its first
simulation) and the ratio of the two. Before issue 16 every worker built every deck on its first
evaluation: the serial wall time, with every core busy building the same decks.

    python benchmarks/deck_build_speed.py [STUDY] [--jobs 2]
"""

from __future__ import annotations

import argparse
import os
import sys
import tempfile
import time
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))


def builds_in_fresh_cache(study_path: str):
    """The study's deck builds, against a new empty cache directory (set for this process and the
    workers it starts)."""
    from workflows.study import load_study

    os.environ["ROTORSTUDY_CACHE_DIR"] = tempfile.mkdtemp(prefix="rotorstudy-bench-cache-")
    return load_study(study_path).checked_adapter().deck_builds()


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    police = Path(__file__).resolve().parents[1] / "studies" / "police.yaml"
    parser.add_argument("study", nargs="?", default=str(police))
    parser.add_argument("--jobs", type=int, default=2)
    args = parser.parse_args()
    from workflows.decks import run_build
    from workflows.evaluator import Evaluator

    print(f"load average {os.getloadavg()[0]:.1f} on {os.cpu_count()} cores")
    serial_wall = 0.0
    for build in builds_in_fresh_cache(args.study):
        wall, cpu = time.perf_counter(), time.process_time()
        build()
        wall, cpu = time.perf_counter() - wall, time.process_time() - cpu
        serial_wall += wall
        print(f"{build.label:30s} wall {wall:7.1f} s   CPU {cpu:7.1f} s")
    print(f"{'one after the other':30s} wall {serial_wall:7.1f} s")
    builds = builds_in_fresh_cache(args.study)
    with Evaluator(None, jobs=args.jobs) as pool:
        pool.map(abs, [0, 0])  # start the workers outside the timing
        wall = time.perf_counter()
        pool.map(run_build, builds)
        wall = time.perf_counter() - wall
    print(f"{'shared out, ' + str(args.jobs) + ' workers':30s} wall {wall:7.1f} s   "
          f"({serial_wall / wall:.2f}x faster; load average {os.getloadavg()[0]:.1f})")


if __name__ == "__main__":
    main()
