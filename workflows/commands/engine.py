"""``study engine ENGINE.yaml --power-kW P [--altitude-ft H] [--mach M] [--isa-dev-K D] [--json]``:
the operating point of one engine delivering shaft power P (direct component-matching solve, or the
cached deck with ``--deck``). Exit codes (the same rule as ``study trim``): 0 when computed, feasible or
not (``feasible`` and ``reason`` say which), 2 for bad input."""

from __future__ import annotations

import argparse
import math

from simulators.errors import InputError
from simulators.rotorcraft.units import FT_TO_M
from workflows.json_output import strict_json


def register(sub: argparse._SubParsersAction) -> None:
    from workflows.commands.trim import one_line_errors

    parser = one_line_errors(
        sub.add_parser("engine", help="turboshaft operating point at a shaft power and flight condition"))
    parser.add_argument("engine_file", metavar="ENGINE.yaml", help="engine file (studies/engines/*.yaml)")
    parser.add_argument("--power-kW", dest="power_kW", type=float, required=True,
                        help="shaft power of the engine")
    parser.add_argument("--altitude-ft", dest="altitude_ft", type=float, default=0.0,
                        help="pressure altitude")
    parser.add_argument("--mach", type=float, default=0.0, help="flight (intake) Mach number")
    parser.add_argument("--isa-dev-K", dest="isa_dev_K", type=float, default=0.0,
                        help="ISA temperature deviation")
    parser.add_argument("--deck", action="store_true",
                        help="use the cached engine deck instead of the direct solve")
    parser.add_argument("--json", action="store_true", help="print one JSON object")
    parser.set_defaults(func=main)


def _check(value: float, option: str, lo: float, hi: float, what: str) -> None:
    if not math.isfinite(value) or not lo <= value <= hi:
        raise InputError(None, option, what, got=value)


def main(args: argparse.Namespace) -> int:
    from simulators.rotorcraft.engine import Powerplant, load_engine

    _check(args.power_kW, "--power-kW", 1e-9, 1e5, "a shaft power above 0 and at most 100000 kW")
    _check(args.altitude_ft, "--altitude-ft", -1600.0, 20000.0, "an altitude in -1600 .. 20000 ft")
    _check(args.mach, "--mach", 0.0, 0.6, "a Mach number in 0 .. 0.6")
    _check(args.isa_dev_K, "--isa-dev-K", -60.0, 60.0, "an ISA deviation in -60 .. 60 K")
    engine = load_engine(args.engine_file)
    plant = Powerplant(engine, n_engines=1, decks=args.deck)
    op = plant.operating_point(args.power_kW * 1e3, args.altitude_ft * FT_TO_M, args.mach, args.isa_dev_K)
    result: dict[str, object] = {"engine": engine.name, "power_kW": args.power_kW,
                                 "altitude_ft": args.altitude_ft, "mach": args.mach,
                                 "isa_dev_K": args.isa_dev_K}
    for key, value in op.items():
        if key == "engine_power_W":
            result["engine_power_kW"] = float(value) / 1e3
        elif key in ("feasible", "at_idle"):
            result[key] = bool(value)
        elif key == "reason":
            result[key] = str(value.item() if hasattr(value, "item") else value)
        else:
            result[key] = float(value)
    if args.json:
        print(strict_json(result))
    else:
        width = max(len(k) for k in result)
        for key, value in result.items():
            text = f"{value:.6g}" if isinstance(value, float) else str(value)
            print(f"{key:<{width}}  {text}")
    return 0   # computed: an infeasible point is a result (feasible false, reason), as in study trim
