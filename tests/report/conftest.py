"""A synthetic campaign for the report tests: a study file, ``summary.json`` entries of every step,
stored records (ok, infeasible, failed) and NPZ series files with a mission-like baseline (a straight
track near Stockholm, a noise grid, engine traces). Values are made up; the tests check the report
against them, not against physics."""

from __future__ import annotations

import json
import math
from pathlib import Path

import numpy as np
import pytest
import yaml

from surrogates.validation import ValidationReport
from workflows.steps.base import Record
from workflows.steps.results import to_entry
from workflows.steps.results.base import BaselineRun, RecordRef
from workflows.steps.results.doe import DoeResult
from workflows.steps.results.optimise import (
    OptimiseResult,
    SaeGeneration,
    SearchHistory,
    SearchSummary,
    SqpIteration,
)
from workflows.steps.results.pareto import Anchors, FrontPoint, ParetoResult
from workflows.steps.results.pareto_model import Consistency, Extremes, ParetoModelResult
from workflows.steps.results.select import SelectResult
from workflows.steps.results.surrogate import (
    CorrelatedPair,
    Correlation,
    SurfaceOutput,
    SurrogateResult,
)

VARS = {
    "cruise_speed_kt": ([80.0, 140.0], 100.0, "kt"),
    "cruise_alt_ft": ([1000.0, 2000.0], 1500.0, "ft"),
    "loiter_speed_kt": ([40.0, 80.0], 60.0, "kt"),
}
OUTPUTS = {"fuel_kg": ("kg", "minimise"), "nox_kg": ("kg", "minimise"), "epnl_db": ("dB", "minimise"),
           "mission_time_s": ("s", None)}
CENTRE = (59.33, 18.07)


def outputs_of(x: dict[str, float]) -> dict[str, float]:
    v, h, w = x["cruise_speed_kt"], x["cruise_alt_ft"], x["loiter_speed_kt"]
    fuel = 300 + 0.02 * (v - 110) ** 2 + 0.01 * (w - 70) ** 2 - 0.02 * (h - 1000)
    return {"fuel_kg": fuel, "nox_kg": fuel / 350 + 0.001 * v, "epnl_db": 80 - 0.005 * h + 0.02 * v,
            "mission_time_s": 6000 * 100 / v, "feasible": 1.0}


def mission_series(x: dict[str, float], n: int = 200) -> dict[str, np.ndarray]:
    t = np.linspace(0, 5800, n)
    lat = CENTRE[0] + np.linspace(-0.05, 0.05, n) + 0.01 * (x["cruise_alt_ft"] - 1500) / 500
    lon = CENTRE[1] + np.linspace(-0.1, 0.1, n)
    alt_m = 0.3048 * x["cruise_alt_ft"] * np.clip(np.minimum(t, t[-1] - t) / 300, 0, 1)
    speed = 0.514444 * x["cruise_speed_kt"] * np.clip(np.minimum(t, t[-1] - t) / 200, 0.1, 1)
    glat, glon = np.meshgrid(np.linspace(59.25, 59.41, 30), np.linspace(17.9, 18.25, 40), indexing="ij")
    dist = np.hypot((glat - CENTRE[0]) * 111e3, (glon - CENTRE[1]) * 57e3)
    return {
        "time_s": t, "lat_deg": lat, "lon_deg": lon, "altitude_m": alt_m, "airspeed_m_s": speed,
        "engine_power_W": 250e3 + 100 * speed ** 2, "fuel_flow_kg_s": 0.02 + 1e-6 * speed ** 2,
        "sfc_kg_per_J": np.full(n, 0.36 / 3.6e6), "sot_K": 1000 + speed,
        "grid_lat_deg": glat, "grid_lon_deg": glon, "grid_epnl_db": 90 - 20 * np.log10(1 + dist / 500),
    }


def _record(key, x, status, step, series_path=None, error=None, reason=None):
    out = outputs_of(x) if status != "failed" else {}
    if status == "infeasible":
        out["feasible"] = 0.0
    return Record(key=key, design=x, inputs=x, outputs=out, status=status, error=error, reason=reason,
                  step=step, wall_time_s=0.05, series_path=series_path)


class Campaign:
    """Paths and parts of a synthetic campaign."""

    def __init__(self, root: Path, n_doe: int = 60, with_search: bool = True,
                 adapter: str = "rotorcraft-mission"):
        self.root = root
        self.results = root / "results"
        (self.results / "series").mkdir(parents=True)
        aircraft = root / "aircraft.yaml"
        aircraft.write_text("name: test\n")
        config = {"aircraft": "aircraft.yaml"}
        if adapter == "rotorcraft-mission":
            config["noise"] = {"areas": [{"name": "City", "lat_deg": CENTRE[0], "lon_deg": CENTRE[1],
                                           "radius_m": 2000.0}]}
        pipeline = [{"name": "doe", "step": "doe", "method": "lhs", "samples": n_doe, "seed": 1}]
        if with_search:
            pipeline += [
                {"name": "rsm", "step": "surrogate", "data": "doe", "method": "rbf"},
                {"name": "fuel_opt", "step": "optimise", "surrogate": "rsm", "objective": "fuel_kg"},
                {"name": "epnl_opt", "step": "optimise", "surrogate": "rsm", "objective": "epnl_db"},
                {"name": "front", "step": "pareto", "surrogate": "rsm", "objectives": ["fuel_kg", "epnl_db"]},
                {"name": "front_model", "step": "pareto_model", "pareto": "front"},
                {"name": "pick", "step": "select", "pareto_model": "front_model",
                 "accept_fuel_increase_pct": 3},
            ]
        pipeline.append({"name": "report", "step": "report"})
        self.study = {
            "name": "synthetic", "description": "A synthetic campaign for the report tests",
            "adapter": {"name": adapter, "config": config},
            "variables": {k: {"bounds": b, "baseline": base, "units": u} for k, (b, base, u) in VARS.items()},
            "outputs": {k: ({"units": u, "sense": s} if s else {"units": u})
                        for k, (u, s) in OUTPUTS.items()},
            "pipeline": pipeline,
        }
        self.study_file = root / "study.yaml"
        self.study_file.write_text(yaml.safe_dump(self.study, sort_keys=False))
        rng = np.random.default_rng(1)
        names = list(VARS)
        lo = np.array([VARS[k][0][0] for k in names])
        hi = np.array([VARS[k][0][1] for k in names])
        self.records: list[Record] = []
        base = {k: VARS[k][1] for k in names}
        self.records.append(_record("base" + "0" * 60, base, "ok", "doe", self._series("base", base)))
        for i in range(n_doe):
            x = dict(zip(names, lo + (hi - lo) * rng.random(3), strict=True))
            key = f"doe{i:061d}"
            if i % 20 == 3:
                self.records.append(_record(key, x, "failed", "doe", error="RuntimeError: trim failed"))
            elif i % 20 == 7:
                self.records.append(_record(key, x, "infeasible", "doe",
                                            reason="climb needs more power than available"))
            else:
                self.records.append(_record(key, x, "ok", "doe"))
        status = [r.status for r in self.records]
        doe = to_entry(DoeResult(
            method="lhs", criterion="maximin", seed=1, samples=n_doe, baseline=True, requested=n_doe,
            evaluated=n_doe, cached=1, ok=status.count("ok"), infeasible=status.count("infeasible"),
            failed=status.count("failed"), plan_hash="0" * 16, keys=[r.key for r in self.records],
            wall_time_s=12.5))
        self.summary: dict = {"started_at": "2026-12-12T08:00:00+00:00",
                              "finished_at": "2026-12-12T09:02:03+00:00", "steps": {"doe": doe}}
        if with_search:
            self._search_entries(base)
        (self.results / "summary.json").write_text(json.dumps(self.summary))

    def _series(self, key: str, x: dict[str, float]) -> str:
        path = self.results / "series" / f"{key}.npz"
        np.savez(path, **mission_series(x))
        return str(path.relative_to(self.results))

    def _verified(self, key: str, x: dict[str, float], step: str) -> dict:
        self.records.append(_record(key, x, "ok", step, self._series(key[:8], x)))
        return outputs_of(x)

    def _search_entries(self, base):
        """Entries written as the search steps write them: their results (workflows/steps/results/)
        through the summary's codec."""
        s = self.summary["steps"]
        quality = {o: SurfaceOutput("rbf", ValidationReport(55, 0.5 + i, 2.0 + i, 0.1, 1.0 + i, 0.2))
                   for i, o in enumerate(OUTPUTS)}
        s["rsm"] = to_entry(SurrogateResult(
            artifact_hash="0" * 20, data=["doe"], n_train=55, excluded={"failed": 3, "infeasible": 3},
            outputs=quality,
            correlation=Correlation(["fuel_kg", "nox_kg"], [[1.0, 0.921], [0.921, 1.0]],
                                    [CorrelatedPair(["fuel_kg", "nox_kg"], 0.921)], 0.9),
            hyperparameters_from=None, kept_hyperparameters=[], feasibility_surface=False,
            n_feasibility_data=0))
        fuel_x = {"cruise_speed_kt": 110.0, "cruise_alt_ft": 2000.0, "loiter_speed_kt": 70.0}
        epnl_x = {"cruise_speed_kt": 80.0, "cruise_alt_ft": 2000.0, "loiter_speed_kt": 55.0}
        history = SearchHistory(
            sae=[SaeGeneration(0, g, 300 + 30 * math.exp(-g / 3), 0.1 / (g + 1)) for g in range(15)],
            sqp=[SqpIteration(i, 280 - 0.1 * i, 0.0) for i in range(9)])
        search = SearchSummary(280.0, True, 15, 600, True, 9, True, "Optimization terminated successfully")
        for name, x, obj in (("fuel_opt", fuel_x, "fuel_kg"), ("epnl_opt", epnl_x, "epnl_db")):
            key = f"{name:0<64}"
            sim = self._verified(key, x, name)
            pred = {k: v * 1.01 for k, v in sim.items() if k != "feasible"}
            s[name] = to_entry(OptimiseResult(
                objective=obj, sense="minimise", constraints=[], status="ok", design=x, predicted=pred,
                simulated=sim, rsm_error_pct=None, baseline=BaselineRun(base, outputs_of(base)),
                tradeoff_vs_baseline_pct=None, search=search, history=history, polish=None))
        points = []
        for i, t in enumerate(np.linspace(0, 1, 11)):
            x = {k: fuel_x[k] + t * (epnl_x[k] - fuel_x[k]) for k in fuel_x}
            out = outputs_of(x)
            verified = i % 5 == 0
            points.append(FrontPoint(
                index=i, design=x,
                predicted_objectives={"fuel_kg": out["fuel_kg"], "epnl_db": out["epnl_db"]},
                predicted={k: v for k, v in out.items() if k != "feasible"}, verified=verified,
                excluded=None, flag=None,
                simulated={"fuel_kg": out["fuel_kg"] * 1.002, "epnl_db": out["epnl_db"]} if verified
                else None))
        ends = [[p.predicted_objectives["fuel_kg"], p.predicted_objectives["epnl_db"]] for p in points]
        s["front"] = to_entry(ParetoResult(
            anchor_starts=None, method="nbi", objectives=["fuel_kg", "epnl_db"], senses=["minimise"] * 2,
            constraints=[], n_points=11, subproblems=11, infeasible_subproblems=[], dominated_filtered=0,
            spacing_cv=0.05,
            anchors=Anchors([list(fuel_x.values()), list(epnl_x.values())], [ends[0], ends[-1]]),
            utopia=[ends[0][0], ends[-1][1]], nadir=[ends[-1][0], ends[0][1]], points=points,
            kept_points=11,
            indicators=None, better_than_optima=[], artifact_hash="1" * 20))
        s["front_model"] = to_entry(ParetoModelResult(
            pareto="front", fitted_on="simulations", front_points_used=list(range(11)),
            objectives=["fuel_kg", "epnl_db"], outputs=["fuel_kg", "epnl_db"], n_points=11,
            trade_parameter=list(np.linspace(0, 1, 11)),
            extremes=Extremes(dict(zip(["fuel_kg", "epnl_db"], ends[0], strict=True)),
                              dict(zip(["fuel_kg", "epnl_db"], ends[-1], strict=True))),
            consistency_with_surfaces_pct={"fuel_kg": Consistency(0.1, 0.2)}, artifact_hash="2" * 20))
        pick_x = points[4].design
        key = "pick" + "0" * 60
        sim = self._verified(key, pick_x, "pick")
        s["pick"] = to_entry(SelectResult(
            dominated_by_front_point=None, replaced_by_front_point=None, replacement_reason=None,
            model_choice=None, accepted_trade_met=None, choice="accept fuel_kg increase 3 %",
            trade_parameter=0.4, limit=None, objectives=["fuel_kg", "epnl_db"], design=pick_x,
            predicted={k: v * 1.01 for k, v in sim.items()}, simulated=sim, record=RecordRef(key, "ok"),
            baseline=None, change_vs_baseline_pct=None,
            pareto_model_error_pct={"fuel_kg": 0.59, "nox_kg": -1.63, "epnl_db": 1.13}))


@pytest.fixture
def campaign(tmp_path) -> Campaign:
    return Campaign(tmp_path)


@pytest.fixture
def make_campaign(tmp_path):
    counter = iter(range(100))

    def make(**kwargs) -> Campaign:
        root = tmp_path / f"c{next(counter)}"
        root.mkdir()
        return Campaign(root, **kwargs)

    return make


class Built:
    """A synthetic campaign with its ReportData, Document and written report folder."""

    def __init__(self, root: Path):
        from workflows.report.assemble import build_document
        from workflows.report.collect import collect_from_records, load_study_info
        from workflows.report.export import write_report

        self.campaign = Campaign(root)
        c = self.campaign
        self.data = collect_from_records(load_study_info(c.study_file), c.summary, c.records, c.results)
        self.doc = build_document(self.data)
        self.files = write_report(self.doc, self.data, root / "report")


@pytest.fixture(scope="session")
def built(tmp_path_factory) -> Built:
    """Built once per test session (rendering the figures takes a few seconds)."""
    return Built(tmp_path_factory.mktemp("built"))


@pytest.fixture
def fast_figures(monkeypatch):
    """Skip drawing (for tests that look only at which sections and tables a report has)."""
    import io

    import matplotlib.image
    import matplotlib.pyplot as plt

    from workflows.report import figures

    tiny = io.BytesIO()
    matplotlib.image.imsave(tiny, np.zeros((2, 2)), format="png")

    def render(fig, name, title, caption=""):
        plt.close(fig)
        return figures.Figure(name, title, tiny.getvalue(), b"<svg/>", caption)

    monkeypatch.setattr(figures, "render", render)


def explorable(campaign: Campaign):
    """Give the simulated front points of ``campaign`` stored records with series (ground tracks,
    profiles), and return a Pareto model fitted on its front (the explorer's accepted-trade data)."""
    from workflows.search.pareto_model import ParetoModel

    points = campaign.summary["steps"]["front"]["points"]
    for p in points:
        if p.get("simulated"):
            key = f"front{p['index']:059d}"
            campaign._verified(key, p["design"], "front")
            p["record"] = {"key": key, "status": "ok"}
    names = list(VARS)
    X = np.array([[p["design"][n] for n in names] for p in points])
    F = np.array([[p["predicted"]["fuel_kg"], p["predicted"]["epnl_db"]] for p in points])
    outputs = ("fuel_kg", "nox_kg", "epnl_db", "mission_time_s")
    Y = np.array([[p["predicted"][o] for o in outputs] for p in points])
    lower, upper = (np.array([VARS[n][0][i] for n in names]) for i in (0, 1))
    return ParetoModel(objectives=("fuel_kg", "epnl_db"), outputs=outputs).fit(X, F, lower, upper, Y=Y)
