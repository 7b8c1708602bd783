"""Speed of the blade modal analysis (issue 8 targets): 6 flap + 6 lag modes at one rotor speed in under
50 ms (matrices assembled from scratch, default 30 assumed functions), and a 50-point resonance chart in
under 2 s. Prints the measured times and their ratios to the targets.

Run from the repository root: ``python benchmarks/modal_speed.py [BLADE_OR_AIRCRAFT.yaml]``.
"""

from __future__ import annotations

import sys
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

from best_times import best_of  # noqa: E402

from simulators.rotorcraft.modal import blade_modes, fan_chart, load_blade  # noqa: E402
from simulators.rotorcraft.modal.beam_functions import _roots_cached  # noqa: E402

DEFAULT = Path(__file__).resolve().parents[1] / "tests" / "modal" / "data" / "stepped-hingeless.yaml"


def main() -> None:
    path = Path(sys.argv[1]) if len(sys.argv) > 1 else DEFAULT
    blade = load_blade(path)

    def cold() -> None:
        _roots_cached.cache_clear()  # include the root marching of Eq. (3.8) every time
        blade_modes(blade, n_modes=6)

    single = best_of(cold, 20)
    speeds = np.linspace(0.0, 1.2 * blade.rotor_speed_rad_s, 50)

    def chart() -> None:
        _roots_cached.cache_clear()
        fan_chart(blade, speeds, n_modes=6)

    fan = best_of(chart, 5)
    print(f"blade: {path}")
    print(
        f"6 flap + 6 lag modes, one speed: {single * 1e3:8.2f} ms (target 50 ms, ratio {single / 0.05:.3f})"
    )
    print(f"50-point fan chart, 6 + 6 modes: {fan * 1e3:8.2f} ms (target 2000 ms, ratio {fan / 2.0:.3f})")


if __name__ == "__main__":
    main()
