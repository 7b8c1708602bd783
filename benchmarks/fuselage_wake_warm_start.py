"""Cost of the level-3 deck nodes with the rotor wake on the fuselage (issue 14): a line of the
default deck grid's nodes along the advance ratio (the first ``--nodes`` of its mu nodes, middle weight
node, level flight, the Bo105's own level-3 options and the ROBIN body of ``bo105-fuselage.yaml``)
trimmed by ``direct_trims.trim_nodes`` cold (each node's wake fixed point from the free-stream pass)
and warm-started (from the previous node's fixed point: ``fuselage.wake_trims.predicted_term``). Prints
per node the CPU time, wake passes, level-3 trims, periodic evaluations and two-revolution marches
(the load-independent measure of the work), and the largest warm/cold differences of the outputs.

Run from the repository root: ``python benchmarks/fuselage_wake_warm_start.py [--nodes 6]``.
"""

from __future__ import annotations

import argparse
import sys
import time
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

from simulators.rotorcraft.aircraft import load_aircraft  # noqa: E402
from simulators.rotorcraft.model_selection import ModelChoice, select_models  # noqa: E402
from simulators.rotorcraft.rotor.level1 import rotor_deck as level1_deck  # noqa: E402
from simulators.rotorcraft.rotor.level3 import direct_trims, performance_deck, wind_tunnel_trim  # noqa: E402
from simulators.rotorcraft.rotor.level3.aircraft_rotor import aircraft_rotor  # noqa: E402

COUNTS = {"marches": 0, "evaluations": 0, "trims": 0}


def _count(module, name, key, weight=None):
    original = getattr(module, name)

    def counted(*a, **k):
        out = original(*a, **k)
        COUNTS[key] += 1
        if weight is not None:
            COUNTS[weight] += out.marches
        return out

    setattr(module, name, counted)


def _line(aircraft, n):
    view = performance_deck.level1_view(aircraft)
    axes = level1_deck.deck_axes(view)
    idx = performance_deck.correction_indices(axes)
    mu = axes["mu"][idx["mu"]][:n]
    lc = axes["lc"][idx["lc"]]
    cw, lc, mt = axes["cw"][idx["cw"]][1], lc[np.argmin(np.abs(lc))], axes["mtip"][idx["mtip"]][0]
    return mu, level1_deck.node_condition(aircraft, np.full(n, cw), mu, np.full(n, lc), np.full(n, mt),
                                          np.ones(n))


def main() -> None:
    parser = argparse.ArgumentParser()
    parser.add_argument("--nodes", type=int, default=6)
    args = parser.parse_args()
    aircraft = select_models(load_aircraft(ROOT / "studies/aircraft/bo105.yaml"), ModelChoice(
        rotor_model="level3", fuselage_interference=True,
        fuselage_geometry_file=ROOT / "studies/aircraft/bo105-fuselage.yaml", fuselage_wake="momentum",
        prefix="--"))
    mu, c = _line(aircraft, args.nodes)
    rotor = aircraft_rotor(aircraft)
    _count(direct_trims, "trim_physical", "trims", "evaluations")
    _count(wind_tunnel_trim, "march", "marches")
    wake_node, results = direct_trims._wake_node, {}
    for warm in (False, True):
        rows: list = []

        def timed(*a, rows=rows, **k):
            before, cpu = dict(COUNTS), time.process_time()
            out = wake_node(*a, **k)
            rows.append((time.process_time() - cpu, out[1].passes,
                         *(COUNTS[key] - before[key] for key in ("trims", "evaluations", "marches"))))
            return out

        direct_trims._wake_node = timed
        cpu = time.process_time()
        raw, converged, _ = direct_trims.trim_nodes(aircraft, rotor, c, warm_start=warm)
        direct_trims._wake_node = wake_node
        results[warm] = raw
        total = np.sum([r[1:] for r in rows], axis=0)
        print(f"{'warm' if warm else 'cold'}: {time.process_time() - cpu:.1f} s CPU, {converged.sum()} of "
              f"{c.weight.size} converged; passes {total[0]}, trims {total[1]}, evaluations {total[2]}, "
              f"2-rev marches {total[3]}")
        for m, (t, passes, trims, evaluations, marches) in zip(mu, rows, strict=True):
            print(f"  mu {m:.4f}: {t:5.2f} s CPU, passes {passes}, trims {trims}, evaluations {evaluations}, "
                  f"2-rev marches {marches}")
    power = np.abs(results[True]["main_rotor_power_W"] / results[False]["main_rotor_power_W"] - 1).max()
    print(f"warm vs cold: power {power:.1e} relative", end="")
    for key in ("collective_rad", "cyclic_longitudinal_rad", "cyclic_lateral_rad", "pitch_rad"):
        print(f", {key[:-4]} {np.degrees(np.abs(results[True][key] - results[False][key]).max()):.1e} deg",
              end="")
    print()


if __name__ == "__main__":
    main()
