"""Time one police baseline mission (flight path + trims + engine + emissions; decks cached), and with
ground noise when the study configures it. Targets (issue 4): < 0.3 s median on one core without noise,
< 1 s with noise. Prints the medians, the number of time steps and of trims, and the ratio to target.

    python benchmarks/mission_speed.py [--study studies/police.yaml] [--repeat 7] [--rotor level3]
"""

from __future__ import annotations

import argparse
import os
import statistics
import sys
import time
from pathlib import Path

os.environ.setdefault("OMP_NUM_THREADS", "1")
os.environ.setdefault("OPENBLAS_NUM_THREADS", "1")
ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))


def _time(adapter, design, repeat: int) -> tuple[float, object]:
    adapter.evaluate(design)   # warm: decks built or loaded
    times, result = [], None
    for _ in range(repeat):
        t0 = time.perf_counter()
        result = adapter.simulate(design)
        times.append(time.perf_counter() - t0)
    return statistics.median(times), result


def main() -> int:
    from simulators.rotorcraft.mission_adapter import MissionAdapter
    from workflows.design_space import DesignSpace
    from workflows.study import load_study

    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--study", default=str(ROOT / "studies" / "police.yaml"))
    parser.add_argument("--repeat", type=int, default=7)
    parser.add_argument("--rotor", choices=("level1", "level3"), help="rotor model (default: the study's)")
    args = parser.parse_args()
    study = load_study(args.study)
    space = DesignSpace.from_study(study)
    design = space.inputs(space.baseline_design())
    config = dict(study.adapter.config)
    if args.rotor:
        config["numerics"] = {**(config.get("numerics") or {}), "rotor_model": args.rotor}
    has_noise = config.get("noise") is not None
    quiet = dict(config)
    quiet.pop("noise", None)
    adapter = MissionAdapter(quiet, base_dir=study.base_dir, source=str(study.file))
    adapter.setup()
    median, (mission, path, perf, _) = _time(adapter, design, args.repeat)
    print(f"{study.name} baseline without noise: median {median:.3f} s over {args.repeat} runs "
          f"(target 0.3 s: ratio {median / 0.3:.2f}); {path.n_steps} time steps, {perf.trims} trims "
          f"(deck lookups with decks on; 3 per distinct flight condition), "
          f"{perf.engine_points} engine points, "
          f"{perf.iterations} fuel iterations; fuel {perf.fuel_burnt_kg:.2f} kg")
    if has_noise:
        noisy = MissionAdapter(config, base_dir=study.base_dir, source=str(study.file))
        noisy.setup()
        median_n, _ = _time(noisy, design, args.repeat)
        print(f"{study.name} baseline with noise: median {median_n:.3f} s (target 1 s: ratio {median_n:.2f})")
    else:
        print(f"{study.name}: no noise settings in the study: the with-noise figure is not measured")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
