"""How smooth the police EPNL is in a design variable (issue 12): the staircase probe.

Simulates the police baseline with ``loiter_speed_kt`` stepped (default 50.000 .. 50.200 kt in 0.025 kt
steps, and a fine sweep of 0.001 kt steps) and with relative perturbations 1e-11 .. 1e-7 of three
variables, and prints the area EPNL and SEL, their first and second differences, and fuel. A measurement,
not a test (a police mission per point, ~3 s each).

Run: /work/venv/bin/python benchmarks/epnl_smoothness.py [--coarse-only]
"""

from __future__ import annotations

import argparse
import sys
import time
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

from workflows.design_space import DesignSpace  # noqa: E402
from workflows.study import load_study  # noqa: E402

ROOT = Path(__file__).resolve().parents[1]


def simulator(study_path: Path):
    """A function design overrides -> (area EPNL, area SEL, fuel) of the study's adapter."""
    study = load_study(study_path)
    space = DesignSpace.from_study(study)
    adapter = study.build_adapter()
    adapter.check()

    def run(changes: dict[str, float]) -> tuple[float, float, float]:
        design = space.baseline_design()
        design.update(changes)
        _, _, perf, noise = adapter.simulate(space.inputs(design))
        area = next(iter(noise.area_epnl_db))
        return noise.area_epnl_db[area], noise.area_sel_db[area], perf.fuel_burnt_kg

    return run, space.baseline_design()


def sweep(run, name: str, values) -> None:
    rows = np.array([run({name: float(v)}) for v in values])
    print(f"{name:>16} {'EPNL dB':>11} {'SEL dB':>11} {'fuel kg':>11}")
    for v, (e, s, f) in zip(values, rows, strict=True):
        print(f"{v:16.4f} {e:11.5f} {s:11.5f} {f:11.4f}")
    for label, col in (("EPNL", 0), ("SEL", 1)):
        d1, d2 = np.diff(rows[:, col]), np.diff(rows[:, col], 2)
        sign_changes = int(np.sum(np.diff(np.sign(d1)) != 0))
        print(f"  {label}: max |1st diff| {np.abs(d1).max():.2e} dB,"
              f" max |2nd diff| {np.abs(d2).max():.2e} dB,"
              f" sign changes of the 1st difference {sign_changes} of {len(d1) - 1}")


def perturbations(run, base: dict[str, float]) -> None:
    names = ("cruise1_speed_kt", "loiter_speed_kt", "climb1_alt_ft")
    ref = run({})
    print("relative change of the outputs for a relative change h of one variable (EPNL / SEL / fuel)")
    for name in names:
        for h in (1e-11, 1e-9, 1e-7):
            out = run({name: base[name] * (1.0 + h)})
            rel = [(o - r) / abs(r) for o, r in zip(out, ref, strict=True)]
            print(f"  {name:>16} h={h:.0e}: " + " / ".join(f"{x:+.1e}" for x in rel))


def main() -> None:
    parser = argparse.ArgumentParser()
    parser.add_argument("--study", type=Path, default=ROOT / "studies" / "police.yaml")
    parser.add_argument("--coarse-only", action="store_true")
    args = parser.parse_args()
    run, base = simulator(args.study)
    t0 = time.process_time()
    sweep(run, "loiter_speed_kt", np.linspace(50.0, 50.2, 9))
    if not args.coarse_only:
        sweep(run, "loiter_speed_kt", np.linspace(50.0, 50.02, 21))
        perturbations(run, base)
    print(f"CPU {time.process_time() - t0:.1f} s (with a noise-database build when the cache is cold)")


if __name__ == "__main__":
    main()
