"""The ``optimise`` step: the thesis' hybrid single-objective search on the response surfaces (SAE then
SLSQP, section 7.3 / 7.5.2), verified by direct simulation.

Options:
- ``surrogate``: the earlier ``surrogate`` step whose surfaces are searched (required);
- ``objective``: the output to optimise (required); ``sense``: ``minimise`` / ``maximise`` (default:
  the output's sense in the study);
- ``constraints``: list of ``"OUTPUT <= VALUE"`` / ``"OUTPUT >= VALUE"`` on the surfaces;
- ``population`` (lambda, default 75), ``mu`` (default lambda / 4), ``sigma0`` (0.3), ``tol`` (SAE step
  length, 1e-2), ``restarts`` (2; 0 = the thesis' single run), ``seed`` (1), ``sqp_tol`` (1e-4);
- ``tie_break``: outputs that break ties of the objective (default: every other output with a sense in
  the study; ``[]``: none): after the search, the lexicographic polish minimises their sum (each
  scaled by its training range, in its study sense) with the objective held within ``tie_tol_pct``
  (default 0.1) percent of its training range of the search's optimum, or within ``tie_tol`` (in the
  objective's units) (:mod:`workflows.search.tie_break`). The polished design is the one verified;
  ``polish`` in the summary holds the design before and after, both simulated;
- ``refine``: ``false`` (default), ``true`` or ``{max_error_pct: 0.5, budget: 20, strategy:
  trust_region, trust_radius: 0.2, infill: 4, radius: 0.05, nugget: 1e-5}``: refine the surfaces by
  simulation until the RSM error at the verified optimum is within ``max_error_pct`` for every output,
  or ``budget`` extra simulations are spent. Each round simulates ``infill`` random designs within
  ``radius`` (unit cube) of the current design, refits the surfaces on their data plus every
  simulation of this step (Kriging with its trained hyper-parameters, full Kriging with a nugget of at
  least ``nugget``) and searches again: ``strategy: trust_region`` (default) in a box of half-width
  ``trust_radius`` around the best simulated design, resized by the ratio of simulated to predicted
  improvement (see :meth:`OptimiseStep._refine_trust_region`); ``global``: the whole space (the former
  scheme, which can chase optimistic dips of a rough surface from corner to corner).

Reported optima are the simulated ones (thesis 7.5.2: the RSMs only drive the search). The summary
entry holds the design, the RSM prediction, the simulation, the RSM relative error per output (Eq. 7.3)
with its RMS, the trade-off against the simulated baseline (Eq. 7.4) and the convergence history of both
stages (Fig. 7.5).
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass, field, replace
from typing import Any

import numpy as np

from simulators.errors import InputError
from workflows.search.hybrid import hybrid_minimize
from workflows.search.sae import SAE
from workflows.search.surface_problem import OutputConstraint, parse_constraint, surface_problem
from workflows.search.tie_break import TieBreak, polish_on_surfaces
from workflows.search.verification import rsm_errors_pct, tradeoff_pct
from workflows.steps.artifacts import require_fitted
from workflows.steps.base import OptionContext, Step, StepContext
from workflows.steps.refit import krg_nuggets, refit_with_step
from workflows.steps.results.base import BaselineRun, RecordRef
from workflows.steps.results.codec import from_entry
from workflows.steps.results.optimise import (
    BestSimulated,
    OptimiseResult,
    OptimumRefinement,
    Polish,
    PolishedDesign,
    RefinementIteration,
    SearchHistory,
    SearchSummary,
    TrustRegionStart,
    TrustRegionStep,
)
from workflows.steps.surrogate import load_surfaces

_SEARCH_KEYS = (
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
_KEYS = (*_SEARCH_KEYS, "objective", "sense", "refine", "tie_break", "tie_tol_pct", "tie_tol")
_REFINE_KEYS = ("max_error_pct", "budget", "infill", "radius", "strategy", "trust_radius", "nugget")
_STRATEGIES = ("trust_region", "global")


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


@dataclass(frozen=True)
class Refinement:
    """``strategy``: ``trust_region`` (search a box of half-width ``trust_radius`` around the best
    simulated design, resized by the ratio of simulated to predicted improvement) or ``global`` (search
    the whole space again after each refit)."""

    max_error_pct: float = 0.5
    budget: int = 20
    infill: int = 4
    radius: float = 0.05
    strategy: str = "trust_region"
    trust_radius: float = 0.2
    nugget: float = 1e-5


@dataclass(frozen=True)
class OptimiseOptions:
    search: SearchSettings
    objective: str
    sense: str
    refine: Refinement | None = field(default=None)
    tie_break: TieBreak | None = None


def _int(v: Any) -> bool:
    return isinstance(v, int) and not isinstance(v, bool)


def _num(v: Any) -> bool:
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
        "population": (lambda v: _int(v) and v >= 4, "an integer >= 4"),
        "mu": (lambda v: v is None or (_int(v) and v >= 1), "a positive integer"),
        "sigma0": (lambda v: _num(v) and 0 < v <= 1, "a number in (0, 1] (unit-cube step length)"),
        "tol": (lambda v: _num(v) and v > 0, "a positive number"),
        "restarts": (lambda v: _int(v) and 0 <= v <= 10, "an integer in [0, 10]"),
        "seed": (lambda v: _int(v) and v >= 0, "a non-negative integer"),
        "sqp_tol": (lambda v: _num(v) and v > 0, "a positive number"),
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


def parse_tie_break(raw: Mapping[str, Any], where: OptionContext, objective: str) -> TieBreak | None:
    """``tie_break`` (a list of outputs; default: every other output with a sense in the study; ``[]``:
    no polish), ``tie_tol_pct`` (percent of the objective's training range, default 0.1) and
    ``tie_tol`` (the tolerance in the objective's units instead)."""
    f, k = where.file, where.key
    names = raw.get("tie_break")
    if names is None:
        names = [n for n, sense in where.outputs.items() if sense and n != objective]
    if not isinstance(names, list) or any(not isinstance(n, str) for n in names):
        raise InputError(f, f"{k}.tie_break", "a list of outputs of the study", got=names)
    for n in names:
        if n not in where.outputs or n == objective:
            expected = f"outputs of the study other than the objective {objective}"
            raise InputError(f, f"{k}.tie_break", expected, got=n)
    pct = raw.get("tie_tol_pct", 0.1)
    if not _num(pct) or not pct > 0:
        raise InputError(f, f"{k}.tie_tol_pct", "a positive percentage of the objective's range", got=pct)
    tol = raw.get("tie_tol")
    if tol is not None and (not _num(tol) or not tol > 0):
        raise InputError(f, f"{k}.tie_tol", "a positive tolerance in the objective's units", got=tol)
    if not names:
        return None
    senses = tuple(where.outputs.get(n) or "minimise" for n in names)
    return TieBreak(tuple(names), senses, float(pct), None if tol is None else float(tol),
                    explicit="tie_break" in raw)


def unknown_keys(raw: Mapping[str, Any], allowed: tuple[str, ...], where: OptionContext, what: str) -> None:
    for key in raw:
        if key not in allowed:
            raise InputError(
                where.file, f"{where.key}.{key}", f"one of the {what} options {', '.join(allowed)}", got=key
            )


def simulated_outputs(record) -> dict[str, float] | None:
    return {k: float(v) for k, v in record.outputs.items()} if record.status == "ok" else None


def baseline_outputs(ctx: StepContext, step: str) -> dict[str, float] | None:
    rec = ctx.evaluate(ctx.space.baseline[None, :], step=step)[0]
    return simulated_outputs(rec)


def record_entry(record) -> dict[str, Any]:
    return {"key": record.key, "status": record.status, "error": record.error, "reason": record.reason}


def record_ref(record) -> RecordRef:
    """The summary's reference to a stored evaluation."""
    return RecordRef(key=record.key, status=record.status, error=record.error, reason=record.reason)


def best_simulated(iterations, objective: str, sense: str) -> dict[str, Any] | None:
    """The verified iteration with the best simulated objective (index, design, simulated outputs):
    refinement may pass a better simulated design on its way to an accurate surface."""
    done = [(i, it) for i, it in enumerate(iterations) if it.get("simulated")]
    if not done:
        return None
    sign = -1.0 if sense == "maximise" else 1.0
    i, it = min(done, key=lambda item: sign * item[1]["simulated"][objective])
    return {"iteration": i, "design": it["design"], "simulated": it["simulated"]}


def _finite(value: float | None) -> float | None:
    return value if value is not None and np.isfinite(value) else None


def refinement_error_pct(iteration: Mapping[str, Any], surfaces) -> float:
    """The refinement criterion: the largest RSM error at the verified optimum over the outputs, Eq. 7.3
    where it is defined, else (a simulated value of 0) the error in percent of the output's range over
    the training data. Infinite when the optimum could not be simulated."""
    sim = iteration.get("simulated")
    if not sim:
        return float("inf")
    worst = 0.0
    for name, pred in iteration["predicted"].items():
        rel = (iteration["rsm_error_pct"] or {}).get(name)
        if rel is None:
            span = float(np.ptp(surfaces.surfaces_[name].y_)) or 1.0
            rel = 100.0 * abs(pred - sim[name]) / span
        worst = max(worst, abs(rel))
    return worst


class OptimiseStep(Step):
    """Hybrid SAE + SLSQP search of one objective on the surfaces, verified by simulation."""

    kind = "optimise"
    version = "4"
    upstream = ("search.surrogate",)
    artifact_shape = {"iterations": list, "search": dict, "history": dict}

    @classmethod
    def parse_options(cls, raw: Mapping[str, Any], where: OptionContext) -> OptimiseOptions:
        unknown_keys(raw, _KEYS, where, "optimise")
        search = parse_search_settings(raw, where)
        objective = check_objective(raw.get("objective"), where, f"{where.key}.objective")
        sense = objective_sense(objective, raw.get("sense"), where, f"{where.key}.sense")
        refine_raw = raw.get("refine", False)
        refine = None
        if refine_raw is True:
            refine = Refinement()
        elif isinstance(refine_raw, Mapping):
            for key in refine_raw:
                if key not in _REFINE_KEYS:
                    raise InputError(
                        where.file, f"{where.key}.refine.{key}", f"one of {', '.join(_REFINE_KEYS)}", got=key
                    )
            r = Refinement()
            checks = {
                "max_error_pct": (lambda v: _num(v) and v > 0, "a positive percentage"),
                "budget": (lambda v: _int(v) and v >= 1, "a positive integer"),
                "infill": (lambda v: _int(v) and v >= 0, "a non-negative integer"),
                "radius": (lambda v: _num(v) and 0 < v <= 0.5, "a number in (0, 0.5]"),
                "strategy": (lambda v: v in _STRATEGIES, " or ".join(_STRATEGIES)),
                "trust_radius": (lambda v: _num(v) and 0 < v <= 0.5, "a number in (0, 0.5]"),
                "nugget": (lambda v: _num(v) and 0 <= v < 1, "a number in [0, 1) (0: the surfaces' own)"),
            }
            vals = {}
            for key, (ok, expected) in checks.items():
                if key in refine_raw:
                    if not ok(refine_raw[key]):
                        raise InputError(
                            where.file, f"{where.key}.refine.{key}", expected, got=refine_raw[key]
                        )
                    vals[key] = refine_raw[key]
            refine = Refinement(**{**vars(r), **vals})
        elif refine_raw is not False and refine_raw is not None:
            raise InputError(
                where.file,
                f"{where.key}.refine",
                "false, true or a mapping of refinement options",
                got=refine_raw,
            )
        return OptimiseOptions(search, objective, sense, refine, parse_tie_break(raw, where, objective))

    # -------------------------------------------------------------------------------------------------
    def _search(self, surfaces, ctx: StepContext, seed_offset: int = 0, box=None):
        """Hybrid search on ``surfaces`` over the design space, or over ``box`` (lower, upper)."""
        o: OptimiseOptions = self.options
        lower, upper = box if box is not None else (ctx.space.lower, ctx.space.upper)
        problem = surface_problem(surfaces, lower, upper, [o.objective], [o.sense], o.search.constraints)
        res = hybrid_minimize(problem, sae=o.search.sae(seed_offset), sqp_tol=o.search.sqp_tol)
        if o.tie_break is None or not res.feasible:
            return res
        polish = polish_on_surfaces(surfaces, lower, upper, o.objective, o.sense, o.tie_break,
                                    o.search.constraints, res.x)
        f, g = problem.evaluate(polish.x_after[None])
        return replace(res, x=polish.x_after, f=float(f[0, 0]), g=g[0], polish=polish)

    def _verify(self, ctx: StepContext, surfaces, x: np.ndarray, polish=None) -> dict[str, Any]:
        predicted = {k: float(v[0]) for k, v in surfaces.predict(x[None]).items()}
        record = ctx.evaluate(x[None], step=self.name)[0]
        simulated = simulated_outputs(record)
        entry = {
            "design": ctx.space.as_dict(x),
            "predicted": predicted,
            "simulated": simulated,
            "record": record_entry(record),
            "rsm_error_pct": rsm_errors_pct(predicted, simulated) if simulated else None,
        }
        if polish is not None:
            before = {k: float(v[0]) for k, v in surfaces.predict(polish.x_before[None]).items()}
            entry["polish"] = {"design_before": ctx.space.as_dict(polish.x_before),
                               "predicted_before": before, "tolerance": polish.tolerance,
                               "reached": polish.reached, "stages": [list(st) for st in polish.stages]}
        return entry

    def _polish_entry(self, ctx: StepContext, final: Mapping[str, Any]) -> Polish | None:
        """The tie-break polish of the reported optimum: the tie-break outputs and tolerance, the
        design before it (simulated too: the campaign store caches it) and after it."""
        o: OptimiseOptions = self.options
        p = final.get("polish")
        if o.tie_break is None or p is None:
            return None
        rec = ctx.evaluate(ctx.space.as_vector(p["design_before"])[None], step=self.name)[0]
        return Polish(
            tie_break=list(o.tie_break.outputs),
            tolerance=p["tolerance"],
            tolerance_reached=p["reached"],
            before=PolishedDesign(design=p["design_before"], predicted=p["predicted_before"],
                                  simulated=simulated_outputs(rec), record=record_ref(rec)),
            after=PolishedDesign(design=final["design"], predicted=final["predicted"],
                                 simulated=final["simulated"]),
        )

    def run(self, ctx: StepContext) -> OptimiseResult:
        o: OptimiseOptions = self.options
        surfaces, surf_hash = load_surfaces(ctx, o.search.surrogate, f"pipeline.{self.name}.surrogate")
        key = f"pipeline.{self.name}"
        require_fitted(ctx, surfaces, [o.objective], f"{key}.objective", o.search.surrogate)
        require_fitted(
            ctx, surfaces, [c.output for c in o.search.constraints], f"{key}.constraints", o.search.surrogate
        )
        if o.tie_break is not None and o.tie_break.explicit:
            require_fitted(ctx, surfaces, o.tie_break.outputs, f"{key}.tie_break", o.search.surrogate)
        elif o.tie_break is not None:  # the default: the other study objectives the surfaces fit
            tie = self.options.tie_break
            kept = [(n, sn) for n, sn in zip(tie.outputs, tie.senses, strict=True) if n in surfaces.surfaces_]
            tie = replace(tie, outputs=tuple(n for n, _ in kept), senses=tuple(sn for _, sn in kept))
            self.options = o = replace(o, tie_break=tie if kept else None)
        saved, _ = ctx.cached(self, lambda: self._compute(ctx, surfaces), reused="search unchanged, reused")
        final = saved["iterations"][saved.get("optimum_iteration", -1)]
        baseline = baseline_outputs(ctx, self.name)
        names = list(final["predicted"])
        polish = self._polish_entry(ctx, final)
        if polish is not None:
            b, a = polish.before.simulated, final["simulated"]
            ctx.log(f"{self.name}: tie-break polish on {', '.join(o.tie_break.outputs)}: "
                    + ", ".join(f"{n} {b[n]:.6g} -> {a[n]:.6g}" for n in (o.objective, *o.tie_break.outputs)
                                if b and a and n in b and n in a))
        return OptimiseResult(
            objective=o.objective,
            sense=o.sense,
            constraints=[c.text() for c in o.search.constraints],
            status=final["record"]["status"],
            design=final["design"],
            predicted=final["predicted"],
            simulated=final["simulated"],
            rsm_error_pct=final["rsm_error_pct"],
            baseline=BaselineRun(design=ctx.space.baseline_design(), simulated=baseline),
            tradeoff_vs_baseline_pct=tradeoff_pct(final["simulated"], baseline, names)
            if final["simulated"] and baseline
            else None,
            search=SearchSummary(**saved["search"]),
            history=from_entry(SearchHistory, saved["history"], path=f"steps.{self.name}.history"),
            polish=polish,
            refinement=self._refinement_entry(saved) if o.refine is not None else None,
        )

    def _refinement_entry(self, saved: Mapping[str, Any]) -> OptimumRefinement:
        """The refinement of the reported optimum, from the saved search (:meth:`_compute`)."""
        o: OptimiseOptions = self.options
        best = best_simulated(saved["iterations"], o.objective, o.sense)
        start = saved.get("trust_region_start")
        return OptimumRefinement(
            max_error_pct=o.refine.max_error_pct,
            budget=o.refine.budget,
            strategy=o.refine.strategy,
            optimum_iteration=saved.get("optimum_iteration", len(saved["iterations"]) - 1),
            trust_region_start=TrustRegionStart(**start) if start is not None else None,
            extra_simulations=saved["extra_simulations"],
            best_simulated=BestSimulated(**best) if best is not None else None,
            converged=saved["refine_converged"],
            iterations=[
                RefinementIteration(
                    design=it["design"],
                    rsm_error_pct=it["rsm_error_pct"],
                    criterion_pct=_finite(it.get("refinement_error_pct")),
                    simulated_objective=(it["simulated"] or {}).get(o.objective),
                    trust_region=TrustRegionStep(**it["trust_region"]) if it.get("trust_region") else None,
                )
                for it in saved["iterations"]
            ],
        )

    def _infill(self, ctx: StepContext, rng, x: np.ndarray, n: int, radius: float) -> int:
        """Simulate ``n`` random designs within ``radius`` (unit cube, per variable) of ``x``."""
        if n <= 0:
            return 0
        u = ctx.space.to_unit(x[None])[0]
        infill = np.clip(u + rng.uniform(-radius, radius, (n, u.size)), 0, 1)
        ctx.evaluate(ctx.space.from_unit(infill), step=self.name)
        return n

    def _refine_global(self, ctx: StepContext, surfaces, res, iterations) -> tuple[int, bool, Any]:
        """Refinement by global re-search: infill around the last optimum, refit, search the whole
        space again; until the RSM error at the last verified optimum is within the threshold."""
        o: OptimiseOptions = self.options
        r = o.refine
        rng = np.random.default_rng(o.search.seed)
        used = 0
        while True:
            worst = refinement_error_pct(iterations[-1], surfaces)
            iterations[-1]["refinement_error_pct"] = worst
            if worst <= r.max_error_pct:
                return used, True, res
            if used >= r.budget:
                return used, False, res
            used += self._infill(ctx, rng, res.x, min(r.infill, r.budget - used - 1), r.radius)
            surfaces = refit_with_step(
                ctx, surfaces, o.search.surrogate, self.name, min_nugget=krg_nuggets(surfaces, r.nugget)
            )
            res = self._search(surfaces, ctx, seed_offset=len(iterations))
            iterations.append(self._verify(ctx, surfaces, res.x, res.polish))
            used += 1
            errors = iterations[-1]["rsm_error_pct"]
            ctx.log(f"{self.name}: refinement {len(iterations) - 1}: RSM errors {errors}")

    def _merit(self, iteration: Mapping[str, Any]) -> float:
        """The simulated objective to minimise (negated when maximised); infinite when the design failed
        or violates a constraint in simulation."""
        o: OptimiseOptions = self.options
        sim = iteration.get("simulated")
        if not sim:
            return float("inf")
        for c in o.search.constraints:
            value = sim.get(c.output, 1.0 if c.output == "feasible" else float("nan"))
            if not np.isfinite(value) or (value > c.limit if c.op == "<=" else value < c.limit):
                return float("inf")
        value = float(sim[o.objective])
        return -value if o.sense == "maximise" else value

    def _refine_trust_region(
        self, ctx: StepContext, surfaces, res, iterations
    ) -> tuple[int, bool, int, Any, dict[str, Any]]:
        """Trust-region refinement (Alexandrov, Dennis, Lewis & Torczon, "A trust-region framework for
        managing the use of approximation models in optimization", Struct. Optim. 15, 1998): the best
        simulated design so far is the centre (at first the verified optimum, or the best design of the
        training data when that is better); the surfaces, refitted on every simulation, are searched
        in a box of half-width ``radius`` (unit cube) around it; the candidate is simulated and
        accepted as the new centre when its simulated objective is better. The ratio ``rho`` of
        simulated to predicted improvement resizes the box (``rho < 0.25``: halve; ``rho > 0.75`` with
        the candidate on the box's edge: double, at most 0.5). Converged when a candidate's RSM error
        is within the threshold and its simulated objective is better than the centre's, or worse by
        less than the same threshold (the surfaces are right where their optimum is and agree with the
        best simulation): that candidate is the optimum. Stopped unconverged when the budget is spent
        or the box is below 1e-3; the optimum is then the centre (the best simulated candidate; the
        best candidate when none beat the training data, whose best design ``trust_region_start``
        names)."""
        o: OptimiseOptions = self.options
        r = o.refine
        rng = np.random.default_rng(o.search.seed)
        sign = -1.0 if o.sense == "maximise" else 1.0
        radius, used = r.trust_radius, 0
        first = iterations[0]
        first["refinement_error_pct"] = refinement_error_pct(first, surfaces)
        first["trust_region"] = {"radius": None, "ratio": None, "accepted": True}
        # the centre: the best simulated design, the training data's best when it beats the first optimum
        # (a DOE design, e.g. the baseline, can be better than the surfaces' optimum where they are poor)
        c, centre = first, 0
        data_best = self._best_training(ctx)
        if data_best is not None and self._merit(data_best) < self._merit(first):
            c, centre = data_best, None
            first["trust_region"]["accepted"] = False
            start = {"source": "training data", "design": data_best["design"],
                     "simulated_objective": data_best["simulated"][o.objective]}
        else:
            start = {"source": "search"}

        def agrees(it, centre_it) -> bool:
            tolerance = r.max_error_pct / 100.0 * abs(self._merit(centre_it))
            merit = self._merit(it)
            return bool(np.isfinite(merit) and merit <= self._merit(centre_it) + tolerance)

        if agrees(first, c) and first["refinement_error_pct"] <= r.max_error_pct:
            return used, True, 0, res, start
        while True:
            if used >= r.budget or radius < 1e-3:
                if centre is None:  # no candidate beat the training data: report the best candidate
                    centre = min(range(len(iterations)), key=lambda i: self._merit(iterations[i]))
                return used, False, centre, res, start
            xc = ctx.space.as_vector(c["design"])
            used += self._infill(ctx, rng, xc, min(r.infill, r.budget - used - 1), min(r.radius, radius))
            surfaces = refit_with_step(
                ctx, surfaces, o.search.surrogate, self.name, min_nugget=krg_nuggets(surfaces, r.nugget)
            )
            uc = ctx.space.to_unit(xc[None])[0]
            box = (
                ctx.space.from_unit(np.clip(uc - radius, 0.0, 1.0)[None])[0],
                ctx.space.from_unit(np.clip(uc + radius, 0.0, 1.0)[None])[0],
            )
            res = self._search(surfaces, ctx, seed_offset=len(iterations), box=box)
            predicted_centre = float(surfaces.predict(xc[None])[o.objective][0])
            it = self._verify(ctx, surfaces, res.x, res.polish)
            used += 1
            it["refinement_error_pct"] = refinement_error_pct(it, surfaces)
            predicted_gain = sign * (predicted_centre - it["predicted"][o.objective])
            actual_gain = self._merit(c) - self._merit(it)
            if not np.isfinite(actual_gain):
                ratio = -np.inf
            elif predicted_gain > 0:
                ratio = actual_gain / predicted_gain
            else:
                ratio = np.inf if actual_gain > 0 else -np.inf
            step = float(np.max(np.abs(ctx.space.to_unit(res.x[None])[0] - uc)))
            accepted = bool(actual_gain > 0)
            radius_used = radius
            it["trust_region"] = {"radius": radius, "ratio": _finite(float(ratio)), "accepted": accepted}
            if ratio < 0.25:
                radius *= 0.5
            elif ratio > 0.75 and step >= 0.9 * radius:
                radius = min(2.0 * radius, 0.5)
            iterations.append(it)
            converged = agrees(it, c) and it["refinement_error_pct"] <= r.max_error_pct
            if accepted:
                c, centre = it, len(iterations) - 1
            ctx.log(
                f"{self.name}: trust region {len(iterations) - 1}: radius {radius_used:.3g}, "
                f"simulated {o.objective} {(it['simulated'] or {}).get(o.objective)}, "
                f"{'accepted' if accepted else 'rejected'}, criterion {it['refinement_error_pct']:.3g} %"
            )
            if converged:
                return used, True, len(iterations) - 1, res, start

    def _best_training(self, ctx: StepContext) -> dict[str, Any] | None:
        """The best design of the surfaces' training data by :meth:`_merit` (design, simulated outputs)."""
        o: OptimiseOptions = self.options
        best, best_merit = None, float("inf")
        for step in ctx.study.step(o.search.surrogate).options.data:
            for rec in ctx.records(step=step):
                entry = {"design": rec.design, "simulated": simulated_outputs(rec)}
                merit = self._merit(entry) if o.objective in (entry["simulated"] or {}) else float("inf")
                if merit < best_merit:
                    best, best_merit = entry, merit
        return best

    def _compute(self, ctx: StepContext, surfaces) -> dict[str, Any]:
        o: OptimiseOptions = self.options
        res = self._search(surfaces, ctx)
        iterations = [self._verify(ctx, surfaces, res.x, res.polish)]
        ctx.log(
            f"{self.name}: {o.objective} optimum predicted {iterations[-1]['predicted'][o.objective]:.6g}, "
            f"simulated {(iterations[-1]['simulated'] or {}).get(o.objective)}"
        )
        used, converged, optimum, start = 0, False, 0, None
        if o.refine is not None and o.refine.strategy == "global":
            used, converged, res = self._refine_global(ctx, surfaces, res, iterations)
            optimum = len(iterations) - 1
        elif o.refine is not None:
            used, converged, optimum, res, start = self._refine_trust_region(ctx, surfaces, res, iterations)
        return {
            "iterations": iterations,
            "optimum_iteration": optimum,
            "trust_region_start": start,
            "extra_simulations": used,
            "refine_converged": converged,
            "search": {
                "predicted_objective": float(res.f) * (-1 if o.sense == "maximise" else 1),
                "feasible_on_surfaces": bool(res.feasible),
                "sae_generations": res.sae.n_generations,
                "sae_evaluations": res.sae.n_evals,
                "sae_converged": res.sae.converged,
                "sqp_iterations": res.sqp.n_iterations,
                "sqp_success": res.sqp.success,
                "sqp_message": res.sqp.message,
            },
            "history": {
                "sae": [
                    {"run": h.run, "generation": h.generation, "best": h.best_f, "step_length": h.step_length}
                    for h in res.sae.history
                ],
                "sqp": [
                    {"iteration": h.iteration, "objective": h.f, "max_violation": h.max_violation}
                    for h in res.sqp.history
                ],
            },
        }
