"""The report's appendix: the study's metadata (study file, data files, variables, outputs, pipeline
states: :func:`workflows.report.sections.header_section`) and the timings.

Timings that describe the study, not the last rerun: per step, the wall time of the last run in which
it computed something (``last_computed`` in its summary entry, :mod:`workflows.step_timing`), the
simulations the campaign store holds for it (count, summed wall time, first start to last finish);
for the study, the sum over the evaluations of their wall times, the span of the stored simulations,
and the study's elapsed time as the sum of each step's last computing wall time. The last run's own
start and elapsed time are labelled as that run's."""

from __future__ import annotations

import datetime as _dt
import math

import pandas as pd

from workflows.report.collect import ReportData
from workflows.report.document import Section
from workflows.report.sections import _elapsed_s, _hms, header_section
from workflows.report.tables import Table


def _utc(epoch: float | None) -> str:
    if epoch is None:
        return "–"
    return _dt.datetime.fromtimestamp(epoch, _dt.UTC).strftime("%Y-%m-%d %H:%M:%S UTC")


def _last(entry) -> dict | None:
    value = entry.get("last_computed") if isinstance(entry, dict) else getattr(entry, "last_computed", None)
    return value if isinstance(value, dict) else None


def step_timings(data: ReportData) -> tuple[Table, float | None]:
    """One row per step that has run; and the sum of the last computing wall times (``None`` if a
    step has none recorded)."""
    rows, total, complete = [], 0.0, True
    for st in data.steps:
        if not st.has_run:
            continue
        entry = st.entry if isinstance(st.entry, dict) else {}
        last = _last(entry)
        times = data.step_times.get(st.name)
        this_run = entry.get("wall_time_s")
        if entry.get("writing"):
            last_text, wall = "this report", math.nan
        elif last is None:
            last_text, wall = "not recorded", math.nan
            complete = False
        else:
            last_text, wall = str(last.get("at", "–")), float(last.get("wall_time_s", math.nan))
            total += wall
        rows.append([st.name, st.kind, last_text, wall,
                     this_run if isinstance(this_run, int | float) else math.nan,
                     times.count if times else 0, times.simulated_s if times else math.nan,
                     times.span_s if times and times.span_s is not None else math.nan])
    frame = pd.DataFrame(rows, columns=[
        "Step", "Kind", "Last computed (finished, UTC)", "Wall time when last computed [s]",
        "Wall time in the last run [s]",
        "Simulated for it (stored)", "Their simulation time, sum [s]", "First start to last finish [s]"])
    table = Table("step_timings", "Step timings", frame,
                  "Wall time when last computed: the last run in which the step simulated or computed "
                  "something (a rerun that only reuses keeps that run's figure; 'not recorded': no run "
                  "since step timings were recorded). Simulated for it: the stored evaluations this step was "
                  "the first to ask for, with the wall times and timestamps the evaluator stored.",
                  decimals={"Wall time when last computed [s]": 1, "Wall time in the last run [s]": 1,
                            "Their simulation time, sum [s]": 1, "First start to last finish [s]": 1})
    return table, (total if complete and rows else None)


def study_timings(data: ReportData, study_elapsed_s: float | None) -> Table:
    c = data.campaign_times
    rows = [("Simulation time, sum over the stored evaluations", _hms(data.counts.simulated_wall_time_s))]
    if c is not None and c.span_s is not None:
        rows.append(("Stored simulations, first start to last finish",
                     f"{_hms(c.span_s)} ({_utc(c.first_start)} to {_utc(c.last_finish)})"))
    rows.append(("Study elapsed time (sum of each step's wall time when last computed)",
                 _hms(study_elapsed_s) if study_elapsed_s is not None
                 else "not recorded for every step (see the step timings)"))
    started, finished = data.summary.get("started_at"), data.summary.get("finished_at")
    if isinstance(started, str):
        elapsed = _elapsed_s(started, finished)
        rows.append(("Last run (possibly a rerun that reused results): started", started))
        if elapsed is not None:
            rows.append(("Last run: elapsed", _hms(elapsed)))
    return Table("study_timings", "Study timings", pd.DataFrame(rows, columns=["Item", "Value"]))


def appendix_section(data: ReportData) -> Section:
    """The study's metadata and the timings, after the results."""
    meta = header_section(data)
    steps, total = step_timings(data)
    return Section("study", "Appendix: study, campaign and timings",
                   [*meta.blocks, study_timings(data, total), steps])
