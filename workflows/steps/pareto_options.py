"""Options of the ``pareto`` step that have their own mapping: ``nsga2`` (``method: nsga2``) and
``refine`` (the front's refinement loop, :mod:`workflows.search.front_refine`); documented in
:mod:`workflows.steps.pareto` and docs/search.md."""

from __future__ import annotations

from collections.abc import Mapping
from typing import Any

from simulators.errors import InputError
from workflows.search.front_refine import FrontRefinement
from workflows.search.nsga2 import NSGA2Settings
from workflows.steps.base import OptionContext

_NSGA2_KEYS = ("population", "generations", "seed")
_REFINE_KEYS = ("max_error_pct", "budget", "per_round", "outputs", "nugget", "point_sweeps",
                "exclude_above_pct")


def parse_nsga2(raw: Any, where: OptionContext) -> NSGA2Settings:
    """``nsga2: {population: 100, generations: 200, seed: 1}`` of a pareto step (``method: nsga2``)."""
    key = f"{where.key}.nsga2"
    if not isinstance(raw, Mapping):
        raise InputError(where.file, key, "a mapping of NSGA-II options", got=raw)
    values = {}
    for name, v in raw.items():
        if name not in _NSGA2_KEYS:
            raise InputError(where.file, f"{key}.{name}", f"one of {', '.join(_NSGA2_KEYS)}", got=name)
        low = {"population": 4, "generations": 1, "seed": 0}[name]
        if isinstance(v, bool) or not isinstance(v, int) or v < low:
            raise InputError(where.file, f"{key}.{name}", f"an integer >= {low}", got=v)
        values[name] = v
    return NSGA2Settings(**values)


def parse_front_refinement(raw: Any, where: OptionContext, verify: int) -> FrontRefinement | None:
    """``refine`` of a pareto step: false / true / a mapping of :class:`FrontRefinement` options;
    ``per_round`` defaults to the step's ``verify``."""
    key = f"{where.key}.refine"
    if raw is False or raw is None:
        return None
    if raw is True:
        raw = {}
    if not isinstance(raw, Mapping):
        raise InputError(where.file, key, "false, true or a mapping of refinement options", got=raw)
    for name in raw:
        if name not in _REFINE_KEYS:
            raise InputError(where.file, f"{key}.{name}", f"one of {', '.join(_REFINE_KEYS)}", got=name)
    values: dict[str, Any] = {}
    v = raw.get("max_error_pct", FrontRefinement.max_error_pct)
    if isinstance(v, bool) or not isinstance(v, (int, float)) or not v > 0:
        raise InputError(where.file, f"{key}.max_error_pct", "a positive percentage", got=v)
    values["max_error_pct"] = float(v)
    v = raw.get("budget", FrontRefinement.budget)
    if isinstance(v, bool) or not isinstance(v, int) or v < 1:
        raise InputError(where.file, f"{key}.budget", "a positive integer", got=v)
    values["budget"] = v
    v = raw.get("per_round", verify)
    if v != "all" and (isinstance(v, bool) or not isinstance(v, int) or v < 2):
        raise InputError(
            where.file, f"{key}.per_round", "all or an integer >= 2 (both ends; default: verify)", got=v
        )
    values["per_round"] = None if v == "all" else v
    v = raw.get("outputs")
    if v is not None:
        if not isinstance(v, list) or not v or any(n not in where.outputs for n in v):
            expected = f"a list of outputs of the study ({', '.join(where.outputs)})"
            raise InputError(where.file, f"{key}.outputs", expected, got=v)
        values["outputs"] = tuple(v)
    v = raw.get("nugget", FrontRefinement.nugget)
    if isinstance(v, bool) or not isinstance(v, (int, float)) or not 0 <= v < 1:
        raise InputError(where.file, f"{key}.nugget", "a number in [0, 1) (0: the surfaces' own)", got=v)
    values["nugget"] = float(v)
    v = raw.get("point_sweeps", FrontRefinement.point_sweeps)
    if isinstance(v, bool) or not isinstance(v, int) or not 0 <= v <= 50:
        raise InputError(where.file, f"{key}.point_sweeps", "an integer in [0, 50]", got=v)
    values["point_sweeps"] = v
    v = raw.get("exclude_above_pct")
    if v is not None and (isinstance(v, bool) or not isinstance(v, (int, float)) or not v > 0):
        raise InputError(where.file, f"{key}.exclude_above_pct", "a positive percentage or null", got=v)
    values["exclude_above_pct"] = None if v is None else float(v)
    return FrontRefinement(**values)
