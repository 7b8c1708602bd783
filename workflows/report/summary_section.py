"""The summary that opens the report: one plain-words sentence per result, the headline table (the
baseline, each optimum and each selection: simulated headline outputs, their change against the
baseline (Eq. 7.4) and the largest RSM / Pareto-model error (Eq. 7.3) at the design), the Pareto front
figure, the interactive explorer (HTML) and the map of the selected route against the baseline."""

from __future__ import annotations

import math
from collections.abc import Sequence

import pandas as pd

from workflows.report import figures as fig
from workflows.report.collect import ReportData
from workflows.report.document import Section, Text
from workflows.report.sections import Log
from workflows.report.step_facts import Result, results, unreadable
from workflows.report.summary_text import LEVEL_UNITS, sentence
from workflows.report.tables import Table, header

MAX_HEADLINE = 6


def headline_outputs(data: ReportData) -> list[str]:
    """The outputs the summary shows: the study's objectives (outputs with a sense), then its outputs
    in seconds (the mission time); all declared outputs if none has a sense (at most
    :data:`MAX_HEADLINE`)."""
    declared = data.study.outputs
    timed = [o.name for o in declared if not o.sense and data.study.output_units(o.name) == "s"]
    chosen = [o.name for o in declared if o.sense] + timed
    if not chosen:
        chosen = [o.name for o in declared] or [c.removeprefix("out.") for c in data.output_columns]
    return chosen[:MAX_HEADLINE]


def _what(r: Result) -> str:
    if r.kind == "optimise":
        return f"{'most' if r.sense == 'maximise' else 'least'} {r.objective}"
    if r.kind == "select":
        return f"selected: {r.choice}" if r.choice else "selected"
    return "baseline design"


def headline_tables(data: ReportData, rows: Sequence[Result], outputs: Sequence[str]) -> list[Table]:
    """The simulated values; then the change of each against the baseline (percent; the difference
    for levels in dB) and the model's largest relative error at the design."""
    base = next((r for r in rows if r.kind == "baseline"), None)
    units = {o: data.study.output_units(o) for o in outputs}
    values, changes = [], []
    for r in rows:
        values.append({"Result": r.label, "What": _what(r),
                       **{header(o, units[o]): r.simulated.get(o, math.nan) for o in outputs}})
        row: dict[str, object] = {"Result": r.label}
        for o in outputs:
            b, v = (base.simulated.get(o, math.nan) if base else math.nan), r.simulated.get(o, math.nan)
            if units[o] in LEVEL_UNITS:
                row[f"{o} [{units[o]}]"] = v - b
            else:
                row[f"{o} [%]"] = 100.0 * (v - b) / abs(b) if b else math.nan
        errs = [abs(r.error_pct[o]) for o in outputs if o in r.error_pct]
        row["Model"] = r.model or "–"
        row["Largest model error [%]"] = max(errs) if errs else math.nan
        changes.append(row)
    change = pd.DataFrame(changes)
    return [
        Table("headline", "Headline results (simulated)", pd.DataFrame(values),
              "Each design simulated directly: the baseline, the optimum of each search, the selection."),
        Table("headline_change", "Change against the baseline and model error", change,
              "Change: 100 (Q - Q_base) / Q_base (Goulos 2012, Eq. 7.4); levels in dB as the difference "
              "Q - Q_base. Model error: 100 (Q_model - Q_sim) / Q_sim (Eq. 7.3), the largest over these "
              "outputs, of the response surfaces (RSM) at an optimum and of the Pareto model at a "
              "selection.", decimals={c: 2 for c in change.columns if c not in ("Result", "Model")}),
    ]


def take_pareto_figure(sections: Sequence[Section]) -> fig.Figure | None:
    """The first Pareto front figure of the Pareto section, moved out of it (a pointer to the summary
    is left in its place), so that the page holds it once."""
    pareto = next((s for s in sections if s.id == "pareto"), None)
    if pareto is None:
        return None
    for i, block in enumerate(pareto.blocks):
        if isinstance(block, fig.Figure) and block.name.startswith("pareto_"):
            pareto.blocks[i] = Text(f"The front ({block.title}) is drawn in the summary at the top.")
            return block
    return None


def selected_route_map(data: ReportData, rows: Sequence[Result], log: Log) -> fig.Figure | None:
    """Ground tracks of the last selection and the baseline, with the selection's EPNL contours."""
    sel = next((r for r in reversed(rows) if r.kind == "select"), None)
    base = data.baseline
    run = data.runs.get(sel.label) if sel is not None else None
    if run is None or base is None or fig.track(run) is None:
        return None
    log("report: figure map of the selected route")
    contours = run if fig.noise_grid(run) is not None else None
    return fig.ground_track_map([base, run], data.areas, contours_of=contours, name="summary_map",
                                title=f"Selected route ({run.label}) against the baseline"
                                      + (" and its EPNL contours" if contours else ""),
                                corridors=data.corridors)


def summary_section(data: ReportData, built: Sequence[Section], log: Log,
                    explorer: object | None = None) -> Section:
    """The summary (see the module docstring); ``explorer``: an HTML block placed after the table."""
    rows = results(data)
    outputs = headline_outputs(data)
    blocks: list = []
    base = next((r for r in rows if r.kind == "baseline"), None)
    optima = [r for r in rows if r.kind == "optimise"]
    for r in rows:
        blocks.append(Text(sentence(r, base, optima, outputs, data.study)))
    for step in data.steps:
        if step.kind in ("optimise", "select") and unreadable(step):
            blocks.append(Text(f"{step.name}: not summarised: {unreadable(step)}"))
    if not rows:
        blocks.append(Text("No simulated baseline, optimum or selection yet: the sections below show "
                           "what the campaign holds so far."))
    else:
        blocks += headline_tables(data, rows, outputs)
    front = take_pareto_figure(built)
    if front is not None:
        blocks.append(front)
    if explorer is not None:
        blocks.append(explorer)
    route = selected_route_map(data, rows, log)
    if route is not None:
        blocks.append(route)
    return Section("summary", "Summary", blocks)
