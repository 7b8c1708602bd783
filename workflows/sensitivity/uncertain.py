"""The study section ``uncertain:``: model parameters of the adapter's data files with a probability
distribution each, and their Latin-hypercube sample.

    uncertain:
      drag_area:                                      # a name of your choice
        parameter: "aircraft:fuselage.flat_plate_area_m2"   # <data file>:<key path> of the adapter
        distribution: uniform                         # uniform: lower, upper
        lower: 1.0
        upper: 1.4
      sfc:
        parameter: "engine:...": normal with mean, std; triangular with lower, mode, upper

A parameter must be one the adapter exposes (``adapter.parameters()``: the numeric keys of its data
files, :mod:`simulators.data_parameters`), as a design variable must drive one of its inputs. Values are
in the file's own units. The sample is a Latin hypercube in probability (McKay, Beckman & Conover,
Technometrics 21, 1979) mapped through each distribution's inverse CDF (scipy.stats).

Support: a normal distribution is truncated at mean +- :data:`NORMAL_TRUNCATION_STD` std (scipy's
``truncnorm``; 99.73 % of the untruncated mass), so every distribution has a bounded support, and both
ends of it must be values the data file's own loader accepts (``adapter.check_parameters``, e.g. the
aircraft schema's 0.8-1.0 for the transmission efficiency): checked when the study is loaded, one line
naming ``uncertain.<name>.<key>`` and exit 2, instead of failed evaluations later.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from typing import Any

import numpy as np

from simulators.errors import InputError

DISTRIBUTIONS = {"uniform": ("lower", "upper"), "normal": ("mean", "std"),
                 "triangular": ("lower", "mode", "upper")}
#: a normal distribution is truncated at mean +- this many standard deviations
NORMAL_TRUNCATION_STD = 3.0


@dataclass(frozen=True)
class UncertainParameter:
    """One uncertain data-file parameter and its distribution (values in the file's units)."""

    name: str
    parameter: str
    distribution: str
    values: Mapping[str, float]   # the distribution's parameters, e.g. {lower, upper}

    def ppf(self, p: np.ndarray) -> np.ndarray:
        """Inverse CDF at probabilities ``p``."""
        from scipy import stats

        v = self.values
        if self.distribution == "uniform":
            return stats.uniform(loc=v["lower"], scale=v["upper"] - v["lower"]).ppf(p)
        if self.distribution == "normal":
            k = NORMAL_TRUNCATION_STD
            return stats.truncnorm(-k, k, loc=v["mean"], scale=v["std"]).ppf(p)
        width = v["upper"] - v["lower"]
        return stats.triang(c=(v["mode"] - v["lower"]) / width, loc=v["lower"], scale=width).ppf(p)

    def support(self) -> tuple[float, float]:
        """Smallest and largest value the distribution draws (a normal one truncated)."""
        v = self.values
        if self.distribution == "normal":
            half = NORMAL_TRUNCATION_STD * v["std"]
            return (v["mean"] - half, v["mean"] + half)
        return (v["lower"], v["upper"])

    def as_dict(self) -> dict[str, Any]:
        return {"name": self.name, "parameter": self.parameter, "distribution": self.distribution,
                **{k: float(x) for k, x in self.values.items()}}


def latin_hypercube(params: Sequence[UncertainParameter], n: int, *, seed: int = 1) -> np.ndarray:
    """An (n, k) Latin-hypercube sample of the parameters (deterministic in ``seed``)."""
    from scipy.stats import qmc

    p = qmc.LatinHypercube(d=len(params), seed=seed).random(n)
    p = np.clip(p, 1e-12, 1.0 - 1e-12)
    return np.column_stack([q.ppf(p[:, j]) for j, q in enumerate(params)]) if params else np.zeros((n, 0))


def _number(value: Any) -> bool:
    return isinstance(value, (int, float)) and not isinstance(value, bool) and np.isfinite(value)


def _check_bounds(kind: str, v: Mapping[str, float], file: Any, key: str) -> None:
    if kind == "normal" and not v["std"] > 0:
        raise InputError(file, f"{key}.std", "a positive standard deviation", got=v["std"])
    if kind in ("uniform", "triangular") and not v["lower"] < v["upper"]:
        raise InputError(file, f"{key}.upper", f"a value above lower ({v['lower']:g})", got=v["upper"])
    if kind == "triangular" and not v["lower"] <= v["mode"] <= v["upper"]:
        raise InputError(file, f"{key}.mode", f"a value in [lower, upper] = [{v['lower']:g}, {v['upper']:g}]",
                         got=v["mode"])


def _listing(names: Sequence[str], limit: int = 8) -> str:
    shown = ", ".join(list(names)[:limit])
    return shown + (f", ... ({len(names)} in all)" if len(names) > limit else "") if names else "none"


def parse_parameter(name: str, raw: Any, file: Any, parameters: Mapping[str, Any]) -> UncertainParameter:
    """One ``uncertain.<name>`` entry, checked against the adapter's parameters."""
    key = f"uncertain.{name}"
    if not isinstance(raw, Mapping):
        raise InputError(file, key, "a mapping {parameter, distribution, ...}", got=raw)
    target = raw.get("parameter")
    if not isinstance(target, str) or target not in parameters:
        raise InputError(file, f"{key}.parameter",
                         f"a numeric key of the adapter's data files ({_listing(sorted(parameters))})",
                         got=target)
    kind = raw.get("distribution")
    if kind not in DISTRIBUTIONS:
        raise InputError(file, f"{key}.distribution", f"one of {', '.join(DISTRIBUTIONS)}", got=kind)
    fields = DISTRIBUTIONS[kind]
    for extra in raw:
        if extra not in ("parameter", "distribution", *fields):
            raise InputError(file, f"{key}.{extra}", f"one of parameter, distribution, {', '.join(fields)}",
                             got=extra)
    for f in fields:
        if not _number(raw.get(f)):
            raise InputError(file, f"{key}.{f}", f"a number ({kind} distribution)", got=raw.get(f))
    values = {f: float(raw[f]) for f in fields}
    _check_bounds(kind, values, file, key)
    return UncertainParameter(name, target, kind, values)


def check_support(param: UncertainParameter, file: Any, adapter: Any) -> None:
    """Both ends of the parameter's support are accepted by the data file's loader (adapters that can
    tell: ``check_parameters({parameter: value})`` raising the loader's :class:`InputError`)."""
    check = getattr(adapter, "check_parameters", None)
    if check is None:
        return
    low, high = param.support()
    names = ("mean", "std") if param.distribution == "normal" else ("lower", "upper")
    for value, key in ((low, names[0]), (high, names[1])):
        try:
            check({param.parameter: value})
        except InputError as exc:
            if param.distribution == "normal":
                try:
                    check({param.parameter: param.values["mean"]})
                    key = "std"
                except InputError:
                    key = "mean"
            rule = " (normal: mean +- 3 std)" if param.distribution == "normal" else ""
            raise InputError(file, f"uncertain.{param.name}.{key}", f"a support{rule} within the range "
                             f"its loader accepts ({exc.key}: {exc.expected})", got=value) from None


def parse_uncertain(raw: Any, file: Any, adapter: Any) -> tuple[UncertainParameter, ...]:
    """The study's ``uncertain:`` section (``()`` when absent)."""
    if raw is None:
        return ()
    if not isinstance(raw, Mapping) or not raw:
        raise InputError(file, "uncertain", "a mapping {name: {parameter, distribution, ...}}", got=raw)
    parameters = adapter.parameters() if hasattr(adapter, "parameters") else {}
    for n in raw:
        if not isinstance(n, str):  # YAML 1.1 reads off / no / yes as booleans
            raise InputError(file, f"uncertain.{n}", "a parameter name (text; quote yes, no, on, off)", got=n)
    out = tuple(parse_parameter(str(n), spec, file, parameters) for n, spec in raw.items())
    for p in out:
        check_support(p, file, adapter)
    seen = [p.parameter for p in out]
    if len(set(seen)) != len(seen):
        raise InputError(file, "uncertain", "each data-file parameter once", got=seen)
    return out
