"""Options shared by the searching steps (``optimise``, ``pareto``): the surfaces searched, output
constraints and the hybrid SAE + SLSQP settings (thesis section 7.3), with their checks."""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass
from typing import Any

from simulators.errors import InputError
from workflows.search.sae import SAE
from workflows.search.surface_problem import OutputConstraint, parse_constraint
from workflows.steps.base import OptionContext

SEARCH_KEYS = (
    "surrogate",
    "constraints",
    "population",
    "mu",
    "sigma0",
    "tol",
    "restarts",
    "seed",
    "sqp_tol",
)


@dataclass(frozen=True)
class SearchSettings:
    """Options shared by the searching steps (optimise, pareto)."""

    surrogate: str
    constraints: tuple[OutputConstraint, ...] = ()
    population: int = 75
    mu: int | None = None
    sigma0: float = 0.3
    tol: float = 1e-2
    restarts: int = 2
    seed: int = 1
    sqp_tol: float = 1e-4

    def sae(self, seed_offset: int = 0) -> SAE:
        return SAE(
            pop_size=self.population,
            mu=self.mu,
            sigma0=self.sigma0,
            tol=self.tol,
            restarts=self.restarts,
            seed=self.seed + seed_offset,
        )


def is_int(v: Any) -> bool:
    return isinstance(v, int) and not isinstance(v, bool)


def is_number(v: Any) -> bool:
    return isinstance(v, (int, float)) and not isinstance(v, bool)


def check_objective(name: Any, where: OptionContext, key: str) -> str:
    """An objective must be an output of the study."""
    if not isinstance(name, str) or name not in where.outputs:
        raise InputError(where.file, key, f"an output of the study ({', '.join(where.outputs)})", got=name)
    return name


def objective_sense(name: str, raw_sense: Any, where: OptionContext, key: str) -> str:
    sense = raw_sense if raw_sense is not None else where.outputs.get(name)
    if sense not in ("minimise", "maximise"):
        raise InputError(
            where.file, key, f"minimise or maximise (output {name} has no sense in the study)", got=sense
        )
    return sense


def parse_search_settings(raw: Mapping[str, Any], where: OptionContext) -> SearchSettings:
    f, k = where.file, where.key
    surrogate = raw.get("surrogate")
    if not isinstance(surrogate, str) or where.earlier_steps.get(surrogate) != "surrogate":
        earlier = [n for n, kind in where.earlier_steps.items() if kind == "surrogate"]
        raise InputError(
            f, f"{k}.surrogate", f"an earlier surrogate step ({', '.join(earlier) or 'none'})", got=surrogate
        )
    cons_raw = raw.get("constraints", []) or []
    if not isinstance(cons_raw, list):
        raise InputError(
            f, f"{k}.constraints", "a list of 'OUTPUT <= VALUE' / 'OUTPUT >= VALUE'", got=cons_raw
        )
    constraints = []
    for i, text in enumerate(cons_raw):
        c = parse_constraint(text)
        if c is None:
            raise InputError(f, f"{k}.constraints[{i}]", "'OUTPUT <= VALUE' or 'OUTPUT >= VALUE'", got=text)
        if c.output not in where.outputs and c.output != "feasible":
            raise InputError(
                f,
                f"{k}.constraints[{i}]",
                f"a constraint on an output of the study ({', '.join(where.outputs)})",
                got=c.output,
            )
        constraints.append(c)
    s = SearchSettings(surrogate, tuple(constraints))
    checks = {
        "population": (lambda v: is_int(v) and v >= 4, "an integer >= 4"),
        "mu": (lambda v: v is None or (is_int(v) and v >= 1), "a positive integer"),
        "sigma0": (lambda v: is_number(v) and 0 < v <= 1, "a number in (0, 1] (unit-cube step length)"),
        "tol": (lambda v: is_number(v) and v > 0, "a positive number"),
        "restarts": (lambda v: is_int(v) and 0 <= v <= 10, "an integer in [0, 10]"),
        "seed": (lambda v: is_int(v) and v >= 0, "a non-negative integer"),
        "sqp_tol": (lambda v: is_number(v) and v > 0, "a positive number"),
    }
    values = {}
    for key, (ok, expected) in checks.items():
        if key in raw:
            if not ok(raw[key]):
                raise InputError(f, f"{k}.{key}", expected, got=raw[key])
            values[key] = raw[key]
    if values.get("mu") is not None and values["mu"] > values.get("population", s.population):
        raise InputError(f, f"{k}.mu", "at most the population (lambda)", got=values["mu"])
    return SearchSettings(surrogate, tuple(constraints), **values)


def unknown_keys(raw: Mapping[str, Any], allowed: tuple[str, ...], where: OptionContext, what: str) -> None:
    for key in raw:
        if key not in allowed:
            raise InputError(
                where.file, f"{where.key}.{key}", f"one of the {what} options {', '.join(allowed)}", got=key
            )
