"""The ``surrogate`` step: response surfaces per output on the DOE results (thesis section 7.5.1),
their leave-one-out quality, and the linear correlation of the outputs (Tables 7.8 / 7.9).

Options:
- ``data``: the earlier step (or list of steps) whose evaluations train the surfaces (required);
  failed and infeasible evaluations are excluded and counted;
- ``method``: ``rbf`` (default; the thesis' RSM), ``kriging`` (SMT KRG) or ``kpls``;
- ``per_output``: ``{output: method}`` overrides (e.g. ``{nox_kg: kriging}``, section 7.5.2);
- ``outputs``: the outputs to fit (default: every study output except ``feasible``);
- ``rbf``: ``{kernel, epsilon, degree, smoothing}``; ``kriging``: ``{kind, n_comp, corr, poly,
  hyper_opt, nugget, n_start, seed}`` (``hyper_opt`` default ``Cobyla``);
- ``validation``: ``loo`` (default) or ``none``; ``kriging_loo_points``: LOO refits per Kriging
  output (default 100; all points when null);
- ``strong_correlation``: |r| from which two outputs count as strongly correlated (default 0.95);
- ``hyperparameters_from``: an earlier surrogate step; every Kriging / KPLS output fitted here by the
  same method and Kriging options as there keeps that step's trained correlation parameters (SMT
  ``hyper_opt='NoOp'``) instead of a new search: for surfaces refitted on the DOE plus a few searches'
  simulations, where a new COBYLA search on 700+ x 14 data takes minutes and moves little;
- ``feasibility``: ``auto`` (default: when the data hold infeasible evaluations), ``true`` or ``false``:
  also fit a surface ``feasible`` (cubic RBF of 1 = ok, 0 = infeasible over both kinds of evaluation),
  so that searches can keep to the feasible region with the constraint ``"feasible >= 0.5"``.

The fitted :class:`surrogates.surface_set.SurfaceSet` is the step's artifact (also written alone to
``artifacts/<step>/surfaces.json`` and ``.npz``, readable with :func:`surrogates.persistence.load`); it
is refitted only when the training data, the options or the ``hyperparameters_from`` surfaces change
(``artifact_hash`` in the summary entry).
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass, field
from typing import Any

import numpy as np

from simulators.errors import InputError
from surrogates.persistence import save
from surrogates.rbf import KERNELS
from surrogates.surface_set import METHODS, SurfaceSet
from surrogates.validation import ValidationReport
from workflows.steps.artifacts import earlier_artifact
from workflows.steps.base import OptionContext, Step, StepContext
from workflows.steps.results.codec import from_entry
from workflows.steps.results.surrogate import Correlation, SurfaceOutput, SurrogateResult

_KEYS = (
    "feasibility",
    "hyperparameters_from",
    "data",
    "method",
    "per_output",
    "outputs",
    "rbf",
    "kriging",
    "validation",
    "kriging_loo_points",
    "strong_correlation",
)
_RBF_KEYS = ("kernel", "epsilon", "degree", "smoothing")
_KRIGING_KEYS = (
    "kind", "n_comp", "corr", "poly", "hyper_opt", "nugget", "max_nugget", "n_start", "seed", "theta0"
)


@dataclass(frozen=True)
class SurrogateOptions:
    data: tuple[str, ...]
    method: str = "rbf"
    per_output: Mapping[str, str] = field(default_factory=dict)
    outputs: tuple[str, ...] = ()
    rbf: Mapping[str, Any] = field(default_factory=dict)
    kriging: Mapping[str, Any] = field(default_factory=dict)
    validation: str = "loo"
    kriging_loo_points: int | None = 100
    strong_correlation: float = 0.95
    feasibility: str = "auto"
    hyperparameters_from: str | None = None


def _names(value: Any) -> tuple[str, ...] | None:
    if isinstance(value, str):
        return (value,)
    if isinstance(value, list) and value and all(isinstance(v, str) for v in value):
        return tuple(value)
    return None


def _number(value: Any) -> bool:
    return isinstance(value, (int, float)) and not isinstance(value, bool)


def parse_surrogate_options(raw: Mapping[str, Any], where: OptionContext) -> SurrogateOptions:
    """Validate the options of a ``surrogate`` step (errors name ``pipeline.<name>.<option>``)."""
    f, k = where.file, where.key
    for key in raw:
        if key not in _KEYS:
            raise InputError(f, f"{k}.{key}", f"one of the surrogate options {', '.join(_KEYS)}", got=key)
    data = _names(raw.get("data"))
    if data is None:
        raise InputError(
            f,
            f"{k}.data",
            "the name (or list of names) of earlier steps with evaluations",
            got=raw.get("data"),
        )
    for name in data:
        if name not in where.earlier_steps:
            raise InputError(
                f, f"{k}.data", f"an earlier step ({', '.join(where.earlier_steps) or 'none'})", got=name
            )
    methods = sorted(METHODS)
    method = raw.get("method", "rbf")
    if method not in METHODS:
        raise InputError(f, f"{k}.method", f"one of {', '.join(methods)}", got=method)
    known = [o for o in where.outputs]
    outputs = raw.get("outputs")
    if outputs is None:
        outputs = tuple(o for o in known if o != "feasible")
    else:
        outputs = _names(outputs)
        if outputs is None:
            raise InputError(f, f"{k}.outputs", "a list of output names", got=raw.get("outputs"))
        for o in outputs:
            if o not in where.outputs:
                raise InputError(f, f"{k}.outputs", f"an output of the study ({', '.join(known)})", got=o)
    if not outputs:
        raise InputError(f, f"{k}.outputs", "at least one output to fit")
    per_output = raw.get("per_output", {}) or {}
    if not isinstance(per_output, Mapping):
        raise InputError(f, f"{k}.per_output", "a mapping {output: method}", got=per_output)
    for o, m in per_output.items():
        if o not in outputs:
            raise InputError(
                f, f"{k}.per_output.{o}", f"an output that is fitted ({', '.join(outputs)})", got=o
            )
        if m not in METHODS:
            raise InputError(f, f"{k}.per_output.{o}", f"one of {', '.join(methods)}", got=m)
    rbf = raw.get("rbf", {}) or {}
    if not isinstance(rbf, Mapping):
        raise InputError(f, f"{k}.rbf", "a mapping of RBF options", got=rbf)
    for key in rbf:
        if key not in _RBF_KEYS:
            raise InputError(f, f"{k}.rbf.{key}", f"one of {', '.join(_RBF_KEYS)}", got=key)
    if "kernel" in rbf and rbf["kernel"] not in KERNELS:
        raise InputError(f, f"{k}.rbf.kernel", f"one of {', '.join(sorted(KERNELS))}", got=rbf["kernel"])
    if rbf.get("kernel") not in (None, "linear", "thin_plate_spline", "cubic", "quintic") and not _number(
        rbf.get("epsilon")
    ):
        raise InputError(
            f, f"{k}.rbf.epsilon", f"a shape parameter for kernel {rbf['kernel']}", got=rbf.get("epsilon")
        )
    if "epsilon" in rbf and (not _number(rbf["epsilon"]) or rbf["epsilon"] <= 0):
        raise InputError(f, f"{k}.rbf.epsilon", "a positive number", got=rbf["epsilon"])
    if "degree" in rbf and (
        not isinstance(rbf["degree"], int) or isinstance(rbf["degree"], bool) or rbf["degree"] < -1
    ):
        raise InputError(f, f"{k}.rbf.degree", "an integer >= -1", got=rbf["degree"])
    if "smoothing" in rbf and (not _number(rbf["smoothing"]) or rbf["smoothing"] < 0):
        raise InputError(f, f"{k}.rbf.smoothing", "a non-negative number", got=rbf["smoothing"])
    kriging = raw.get("kriging", {}) or {}
    if not isinstance(kriging, Mapping):
        raise InputError(f, f"{k}.kriging", "a mapping of Kriging options", got=kriging)
    for key in kriging:
        if key not in _KRIGING_KEYS:
            raise InputError(f, f"{k}.kriging.{key}", f"one of {', '.join(_KRIGING_KEYS)}", got=key)
    if kriging.get("hyper_opt", "Cobyla") not in ("Cobyla", "TNC", "NoOp"):
        raise InputError(f, f"{k}.kriging.hyper_opt", "Cobyla, TNC or NoOp", got=kriging["hyper_opt"])
    for key in ("nugget", "max_nugget"):
        if key in kriging and (not _number(kriging[key]) or not 0 < kriging[key] < 1):
            raise InputError(f, f"{k}.kriging.{key}", "a number in (0, 1)", got=kriging[key])
    if kriging.get("kind", "KRG") not in ("KRG", "KPLS"):
        raise InputError(f, f"{k}.kriging.kind", "KRG or KPLS", got=kriging["kind"])
    validation = raw.get("validation", "loo")
    if validation not in ("loo", "none"):
        raise InputError(f, f"{k}.validation", "loo or none", got=validation)
    loo_points = raw.get("kriging_loo_points", 100)
    if loo_points is not None and (
        not isinstance(loo_points, int) or isinstance(loo_points, bool) or loo_points < 1
    ):
        raise InputError(f, f"{k}.kriging_loo_points", "a positive integer or null", got=loo_points)
    strong = raw.get("strong_correlation", 0.95)
    if not _number(strong) or not 0 < strong <= 1:
        raise InputError(f, f"{k}.strong_correlation", "a number in (0, 1]", got=strong)
    feasibility = raw.get("feasibility", "auto")
    if feasibility not in ("auto", True, False):
        raise InputError(f, f"{k}.feasibility", "auto, true or false", got=feasibility)
    source = raw.get("hyperparameters_from")
    if source is not None and (not isinstance(source, str) or where.earlier_steps.get(source) != "surrogate"):
        earlier = [n for n, kind in where.earlier_steps.items() if kind == "surrogate"]
        raise InputError(
            f, f"{k}.hyperparameters_from", f"an earlier surrogate step ({', '.join(earlier) or 'none'})",
            got=source,
        )
    return SurrogateOptions(
        data,
        method,
        dict(per_output),
        tuple(outputs),
        dict(rbf),
        dict(kriging),
        validation,
        loo_points,
        float(strong),
        {True: "true", False: "false"}.get(feasibility, "auto"),
        source,
    )


def feasibility_data(ctx: StepContext, steps: tuple[str, ...]) -> tuple[np.ndarray, np.ndarray]:
    """Designs of the ``ok`` and ``infeasible`` evaluations of ``steps`` and their flag (1 / 0)."""
    seen: dict[str, Any] = {}
    for step in steps:
        for r in ctx.records(step=step):
            if r.status in ("ok", "infeasible"):
                seen.setdefault(r.key, r)
    X = np.array([ctx.space.as_vector(r.design) for r in seen.values()]).reshape(
        len(seen), len(ctx.space.names)
    )
    flag = np.array([1.0 if r.status == "ok" else 0.0 for r in seen.values()])
    return X, flag


def add_feasibility(surfaces: SurfaceSet, X: np.ndarray, flag: np.ndarray) -> SurfaceSet:
    """Add the ``feasible`` surface (cubic RBF of the 0/1 flags, unit-cube scaling of ``surfaces``)."""
    from surrogates.rbf import RBFSurface

    X, idx = np.unique(X, axis=0, return_index=True)
    return surfaces.add("feasible", RBFSurface(lower=surfaces.lower, upper=surfaces.upper).fit(X, flag[idx]))


def training_data(ctx: StepContext, steps: tuple[str, ...], outputs: tuple[str, ...]):
    """Designs (n, d) and outputs {name: (n,)} of the ``ok`` evaluations requested by ``steps``
    (each design once), and the counts of what was excluded."""
    seen: dict[str, Any] = {}
    for step in steps:
        for r in ctx.records(step=step):
            seen.setdefault(r.key, r)
    records = list(seen.values())
    excluded = {
        s: sum(r.status == s for r in records) for s in ("failed", "infeasible", "pending", "running")
    }
    ok = [
        r for r in records if r.status == "ok" and all(np.isfinite(r.outputs.get(o, np.nan)) for o in outputs)
    ]
    excluded["missing_output"] = sum(r.status == "ok" for r in records) - len(ok)
    X = np.array([ctx.space.as_vector(r.design) for r in ok]).reshape(len(ok), len(ctx.space.names))
    Y = {o: np.array([float(r.outputs[o]) for r in ok]) for o in outputs}
    return X, Y, excluded


def correlation(Y: Mapping[str, np.ndarray], strong: float) -> dict[str, Any]:
    """Pearson correlation matrix of the outputs over the data (Tables 7.8 / 7.9) and the pairs with
    |r| >= ``strong``."""
    names = [n for n, v in Y.items() if np.ptp(v) > 0]
    if len(names) < 2:
        return {"outputs": names, "matrix": [], "strongly_correlated": []}
    r = np.corrcoef(np.vstack([Y[n] for n in names]))
    pairs = [
        {"outputs": [names[i], names[j]], "r": round(float(r[i, j]), 6)}
        for i in range(len(names))
        for j in range(i + 1, len(names))
        if abs(r[i, j]) >= strong
    ]
    return {
        "outputs": names,
        "matrix": np.round(r, 6).tolist(),
        "strongly_correlated": pairs,
        "threshold": strong,
    }


def build_surfaces(o: SurrogateOptions, lower: np.ndarray, upper: np.ndarray) -> SurfaceSet:
    methods = {name: o.per_output.get(name, o.method) for name in o.outputs}
    return SurfaceSet(
        methods=methods,
        options={"rbf": dict(o.rbf), "kriging": dict(o.kriging), "kpls": dict(o.kriging)},
        lower=lower,
        upper=upper,
    )


class SurrogateStep(Step):
    """Fit, validate and store one response surface per output; report the outputs' correlation."""

    kind = "surrogate"
    upstream = ("hyperparameters_from",)
    artifact_shape = {"surfaces": SurfaceSet, "quality": dict, "correlation": dict}

    @classmethod
    def parse_options(cls, raw: Mapping[str, Any], where: OptionContext) -> SurrogateOptions:
        return parse_surrogate_options(raw, where)

    def run(self, ctx: StepContext) -> SurrogateResult:
        o: SurrogateOptions = self.options
        X, Y, excluded = training_data(ctx, o.data, o.outputs)
        n_min = len(ctx.space.names) + 2
        if len(X) < n_min:
            raise InputError(
                ctx.study.file,
                f"pipeline.{self.name}.data",
                f"at least {n_min} successful evaluations to fit surfaces on",
                got=len(X),
            )
        XF, flag = feasibility_data(ctx, o.data)
        with_feasibility = o.feasibility == "true" or (o.feasibility == "auto" and bool((flag == 0).any()))
        surfaces = build_surfaces(o, ctx.space.lower, ctx.space.upper)
        source, kept = None, ()
        if o.hyperparameters_from is not None:
            source = load_surfaces(ctx, o.hyperparameters_from, f"pipeline.{self.name}")[0]
            kept = surfaces.keepable(source)

        def fit() -> dict[str, Any]:
            fitted = surfaces.fit(X, Y, keep_from=source, keep=kept)
            if with_feasibility:
                add_feasibility(fitted, XF, flag)
            quality = (
                {n: r.as_dict() for n, r in fitted.validate(kriging_max_points=o.kriging_loo_points).items()}
                if o.validation == "loo"
                else {}
            )
            save(fitted, ctx.artifact_dir(self.name) / "surfaces")
            ctx.log(f"{self.name}: fitted {len(o.outputs)} surface(s) on {len(X)} designs")
            return {
                "surfaces": fitted, "quality": quality, "correlation": correlation(Y, o.strong_correlation)
            }

        training = {"X": X, "Y": Y, "feasibility": (XF, flag) if with_feasibility else None}
        saved, digest = ctx.cached(self, fit, extra=training, reused="surfaces unchanged, reused")
        surfaces = saved["surfaces"]
        notes = {name: surfaces.surfaces_[name].warnings_[0] for name in o.outputs}
        for name, note in notes.items():
            if note:
                method = surfaces.methods[name]
                ctx.log(f"{self.name}: warning: {name} ({method}): {note}; compare method rbf")
        learned = {name: surfaces.surfaces_[name].hyperparameters() for name in o.outputs}
        quality = saved["quality"]
        return SurrogateResult(
            artifact_hash=digest,
            data=list(o.data),
            n_train=int(len(X)),
            excluded=excluded,
            outputs={
                name: SurfaceOutput(
                    method=surfaces.methods[name],
                    validation=ValidationReport(**quality[name]) if quality.get(name) else None,
                    nugget=learned[name]["nugget"][0] if "nugget" in learned[name] else None,
                    hyperparameter_warning=notes[name] or None,
                )
                for name in o.outputs
            },
            correlation=from_entry(Correlation, saved["correlation"], path=f"steps.{self.name}.correlation"),
            hyperparameters_from=o.hyperparameters_from,
            kept_hyperparameters=sorted(kept),
            feasibility_surface="feasible" in surfaces.surfaces_,
            n_feasibility_data=int(len(XF)) if with_feasibility else 0,
        )


def load_surfaces(ctx: StepContext, step_name: str, where_key: str) -> tuple[SurfaceSet, str]:
    """The fitted surfaces of the earlier surrogate step ``step_name`` and their artifact hash."""
    saved, digest = earlier_artifact(ctx, step_name, "the fitted surfaces", where_key,
                                     shape=SurrogateStep.artifact_shape)
    return saved["surfaces"], digest
