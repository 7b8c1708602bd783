"""The interactive Pareto explorer of the HTML report: data prepared here, drawn by the plain
JavaScript of ``assets/explorer.js`` over inline SVG (no library, no network at view time).

The page embeds, as JSON: the front's points (the surfaces' prediction, the simulation where simulated,
excluded or kept), each simulated point's ground track and altitude profile (downsampled), the
baseline and the selection, the design variables' bounds, the populated areas, and the candidates of
the accepted-trade control: for accepted increases of the selection's objective from 0 to the whole
front, the design that ``study select`` chooses on the Pareto model, computed here with the selection
rule itself (:func:`workflows.search.selection.select_accepted_increase`), so the script only looks
them up. ``study select`` then simulates that design (and returns a simulated front point instead when
one dominates the simulation: :mod:`workflows.search.selection_guard`); the page says so."""

from __future__ import annotations

import json
import math
import sys
from collections.abc import Mapping
from importlib import resources
from pathlib import Path
from typing import Any

import numpy as np

from workflows.report import figures as fig
from workflows.report.collect import ReportData, Run, StepResult
from workflows.report.document import Interactive
from workflows.report.sections import Log
from workflows.report.step_facts import (
    Result,
    front_objectives,
    front_points,
    pareto_model_of,
    pareto_of_model,
    selection_result,
)
from workflows.report.summary_section import headline_outputs
from workflows.report.summary_text import LEVEL_UNITS
from workflows.report.tables import header

TRACK_POINTS = 300       # ground-track and profile points kept per flight (page size)
TRADE_STEPS = 100        # candidates of the accepted-trade control (plus the study's own choice)
WGS84_A_M, WGS84_E2 = 6378137.0, 0.00669437999014


def _metres_per_degree(lat_deg: float) -> tuple[float, float]:
    """Metres per degree of longitude and of latitude at ``lat_deg`` (WGS84: prime-vertical radius
    N cos(phi) and meridional radius M, e.g. Torge & Mueller, Geodesy, sec. 4.1)."""
    phi = math.radians(lat_deg)
    w = math.sqrt(1 - WGS84_E2 * math.sin(phi) ** 2)
    n, m = WGS84_A_M / w, WGS84_A_M * (1 - WGS84_E2) / w ** 3
    return math.radians(1) * n * math.cos(phi), math.radians(1) * m


def _thin(n: int) -> np.ndarray:
    return np.unique(np.linspace(0, n - 1, min(n, TRACK_POINTS)).round().astype(int))


class _Frame:
    """Local east/north kilometres around a reference latitude/longitude (equirectangular at the
    reference latitude: the page's map spans tens of kilometres)."""

    def __init__(self, lat0: float, lon0: float) -> None:
        self.lat0, self.lon0 = lat0, lon0
        self.kx, self.ky = (v / 1000.0 for v in _metres_per_degree(lat0))

    def xy(self, lat: np.ndarray, lon: np.ndarray) -> list[list[float]]:
        x = (np.asarray(lon) - self.lon0) * self.kx
        y = (np.asarray(lat) - self.lat0) * self.ky
        return [[round(float(a), 3), round(float(b), 3)] for a, b in zip(x, y, strict=True)
                if math.isfinite(a) and math.isfinite(b)]


def _profile(run: Run) -> list[list[float]] | None:
    t = fig.pick(run.series, fig.TIME)
    alt = fig._scaled(run.series, fig.ALTITUDE_FT)
    if t is None or alt is None or len(alt) != len(t[1]):
        return None
    keep = _thin(len(alt))
    return [[round(float(t[1][i]) / 60.0, 3), round(float(alt[i]), 1)] for i in keep]


def _track(run: Run | None, frame: _Frame) -> list[list[float]] | None:
    found = fig.track(run) if run is not None else None
    if found is None:
        return None
    keep = _thin(len(found[0]))
    return frame.xy(found[0][keep], found[1][keep])


def _reference(data: ReportData, runs: list[Run]) -> _Frame | None:
    lats, lons = [], []
    for run in runs:
        found = fig.track(run)
        if found is not None:
            lats.append(np.nanmean(found[0]))
            lons.append(np.nanmean(found[1]))
    lats += [a.lat_deg for a in data.areas]
    lons += [a.lon_deg for a in data.areas]
    return _Frame(float(np.mean(lats)), float(np.mean(lons))) if lats else None


def _numbers(values: Mapping[str, float] | None) -> dict[str, float] | None:
    if values is None:
        return None
    return {k: float(v) for k, v in values.items() if isinstance(v, int | float) and math.isfinite(v)}


def trade_candidates(model: Any, objective: str, chosen: tuple[float, bool] | None, variables: list[str],
                     log: Log | None = None, level: bool = False) -> dict[str, Any] | None:
    """The accepted-trade control's candidates: for increases of ``objective`` from 0 to the whole
    front (:data:`TRADE_STEPS` steps, plus the study's ``chosen`` (increase, relative)), the
    selection rule's design on the Pareto ``model`` (trade parameter, design by ``variables`` name,
    predicted outputs, limit). Increases are relative or absolute as the study's choice is; without
    one, relative (percent of the optimum) unless the objective is a ``level`` (dB) or its optimum is
    near zero against the front's spread (an analytic problem's f1 = 0): then absolute, in its units."""
    from workflows.search.selection import SelectionError, select_accepted_increase

    if model is None or objective not in tuple(model.objectives):
        return None
    k = list(model.objectives).index(objective)
    ends = np.asarray(model.extremes)
    best, worst = float(ends[k, k]), float(ends[1 - k, k])
    if not worst > best:
        return None
    relative = chosen[1] if chosen is not None else (not level and abs(best) > 1e-3 * (worst - best))
    if relative and not best:
        return None
    full = 100.0 * (worst - best) / abs(best) if relative else worst - best
    values = set(np.linspace(0.0, full, TRADE_STEPS + 1).tolist())
    if chosen is not None and 0 <= chosen[0] <= full:
        values.add(float(chosen[0]))
    names = list(model.outputs or ())
    out, failed = [], 0
    for inc in sorted(values):
        try:
            sel = select_accepted_increase(model, k, min(inc, full * (1 - 1e-9)), relative=relative)
        except (SelectionError, ValueError):  # the rule finds no design at this increase
            failed += 1
            continue
        predicted = {n: float(v) for n, v in zip(names, sel.outputs, strict=True)}
        for j, n in enumerate(model.objectives):
            predicted.setdefault(n, float(sel.objectives[j]))
        design = dict(zip(variables, (float(v) for v in sel.design), strict=True))
        out.append({"increase": inc, "s": float(sel.s), "limit": float(sel.limit), "design": design,
                    "predicted": predicted})
    if failed and log is not None:
        log(f"report: explorer: the selection rule found no design at {failed} of {len(values)} "
            f"accepted increases of {objective}; those are left out of the slider")
    return {"objective": objective, "relative": relative, "optimum": best, "max": full,
            "chosen": chosen[0] if chosen is not None else None, "candidates": out}


def _front_step(data: ReportData) -> tuple[StepResult | None, StepResult | None, str | None]:
    """(pareto step, select step, pareto_model step) the explorer shows: the front of the last
    selection, else the first front that has points."""
    for sel in reversed(data.steps_of("select")):
        model = pareto_model_of(data, sel)
        pareto = pareto_of_model(data, model)
        step = next((s for s in data.steps_of("pareto") if s.name == pareto), None)
        if step is not None and front_points(step):
            return step, sel, model
    step = next((s for s in data.steps_of("pareto")
                 if front_points(s) and len(front_objectives(s)) >= 2), None)
    if step is None:
        return None, None, None
    model = next((s.name for s in data.steps_of("pareto_model")
                  if pareto_of_model(data, s.name) == step.name), None)
    return step, None, model


def explorer_payload(data: ReportData, pareto_models: Mapping[str, Any],
                     log: Log | None = None) -> dict[str, Any] | None:
    """The JSON the explorer script reads (see the module docstring); ``None`` without a front."""
    step, sel_step, model_step = _front_step(data)
    if step is None:
        return None
    objectives = front_objectives(step)[:2]
    selection: Result | None = selection_result(data, sel_step) if sel_step is not None else None
    runs = dict(data.front_runs.get(step.name, {}))
    sel_run = data.runs.get(sel_step.name) if sel_step is not None else None
    base = data.baseline
    frame = _reference(data, [r for r in [base, sel_run, *runs.values()] if r is not None])
    tracks: dict[str, Any] = {}
    profiles: dict[str, Any] = {}
    for name, run in [("baseline", base), ("selection", sel_run), *[(f"p{i}", r) for i, r in runs.items()]]:
        if run is None:
            continue
        if frame is not None and (t := _track(run, frame)):
            tracks[name] = t
        if (p := _profile(run)) is not None:
            profiles[name] = p
    points = [{"index": p.index, "predicted": _numbers(p.predicted), "simulated": _numbers(p.simulated),
               "excluded": p.excluded, "design": _numbers(p.design)} for p in front_points(step)]
    outputs = list(dict.fromkeys([*objectives, *headline_outputs(data)]))
    model = pareto_models.get(model_step) if model_step else None
    accepted = selection.accepted if selection is not None else None
    trade_objective = accepted[0] if accepted else objectives[0]
    chosen = (accepted[1], accepted[2]) if accepted else None
    return {
        "front": step.name, "model": model_step, "objectives": objectives, "outputs": outputs,
        "labels": {o: header(o, data.study.output_units(o)) for o in outputs},
        "units": {o: data.study.output_units(o) for o in outputs},
        "variables": [{"name": v.name, "units": v.units, "lower": v.lower, "upper": v.upper,
                       "baseline": v.baseline if math.isfinite(v.baseline) else None}
                      for v in data.study.variables],
        "points": points,
        "baseline": None if base is None else {"outputs": _numbers(base.outputs),
                                               "design": _numbers(base.design)},
        "selection": None if selection is None else {
            "label": selection.label, "choice": selection.choice, "outputs": _numbers(selection.simulated),
            "design": _numbers(selection.design)},
        "tracks": tracks, "profiles": profiles,
        "areas": [frame.xy(*fig.circle_lat_lon(a, 49)) for a in data.areas] if frame is not None else [],
        "trade": trade_candidates(model, trade_objective, chosen, [v.name for v in data.study.variables],
                                  log, data.study.output_units(trade_objective) in LEVEL_UNITS),
    }


SKELETON = """<div class="explorer" id="explorer">
<h3 id="explorer-title">Pareto explorer</h3>
<p class="caption">Point at a front point (filled: simulated; hollow: the surfaces' prediction only;
crossed: simulated and excluded) to see its outputs, its design against the bounds, its ground track
and profile. The slider sets the accepted increase; the panel shows the design that
<code>study select</code> chooses on the Pareto model for it.</p>
<div class="explorer-grid">
<div class="explorer-plot" id="explorer-front" data-live="1"></div>
<div class="explorer-panel" id="explorer-point" data-live="1"></div>
<div class="explorer-plot" id="explorer-map" data-live="1"></div>
<div class="explorer-plot" id="explorer-profile" data-live="1"></div>
</div>
<div class="explorer-trade" id="explorer-trade" data-live="1"></div>
<div class="explorer-panel" id="explorer-choice" data-live="1"></div>
</div>"""


def asset(name: str) -> str:
    """A text file of ``workflows/report/assets`` (shipped with the package)."""
    return resources.files("workflows.report").joinpath("assets", name).read_text(encoding="utf-8")


def explorer_html(payload: Mapping[str, Any]) -> str:
    """The explorer's markup: skeleton, data (JSON, ``</`` escaped) and the inlined script."""
    text = json.dumps(payload, separators=(",", ":"), allow_nan=False).replace("</", "<\\/")
    return (SKELETON + f'\n<script type="application/json" id="explorer-data">{text}</script>\n'
            f"<script>{asset('explorer.js')}</script>")


def load_pareto_models(results_dir: Path, summary: Mapping[str, Any]) -> dict[str, Any]:
    """The fitted Pareto models of the pareto_model steps that have run, by step name, read from the
    campaign's artifacts (data, never pickles: :func:`workflows.steps.artifacts.read_artifact`); a
    step whose artifact is missing or refused gets none (one line on stderr says why, and the
    explorer says its accepted-trade control is off)."""
    from workflows.search.pareto_model import ParetoModel
    from workflows.steps.artifacts import ArtifactRefused, read_artifact

    out: dict[str, Any] = {}
    for name, entry in (summary.get("steps") or {}).items():
        if isinstance(entry, Mapping) and entry.get("kind") == "pareto_model" and entry.get("artifact_hash"):
            try:
                model = read_artifact(Path(results_dir), name, entry["artifact_hash"])
            except ArtifactRefused as error:
                print(f"report: {error}; no accepted-trade control for step {name}", file=sys.stderr)
                continue
            if isinstance(model, ParetoModel):
                out[name] = model
    return out


def explorer_block(data: ReportData, pareto_models: Mapping[str, Any], log: Log) -> Interactive | None:
    payload = explorer_payload(data, pareto_models, log)
    if payload is None:
        return None
    n = len((payload.get("trade") or {}).get("candidates", []))
    log(f"report: Pareto explorer ({len(payload['points'])} points, {n} accepted-trade candidates)")
    return Interactive("explorer", explorer_html(payload),
                       "The HTML report has an interactive explorer of this front.")
