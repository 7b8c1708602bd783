"""The ``report`` pipeline step: writes the study report of what the campaign holds so far.

Options (all optional)::

    - name: report
      step: report
      formats: [html, md, csv, parquet]   # default: all four
      out: report                         # folder, relative to the campaign folder (default "report")
      contour: {output: fuel_kg, x: cruise1_speed_kt, y: cruise2_speed_kt}   # Fig. 7.4 surface plot
      max_listed: 50                      # failed points listed in the page (all go to the CSV)
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from simulators.errors import InputError
from workflows.report.export import FORMATS, parse_formats
from workflows.report.sections import ContourSpec, ReportOptions
from workflows.steps.base import OptionContext, Step, StepContext
from workflows.steps.results.codec import to_entry
from workflows.steps.results.report import ReportResult, ReportWriting

_KEYS = ("formats", "out", "contour", "max_listed")


@dataclass(frozen=True)
class ReportStepOptions:
    formats: tuple[str, ...] = FORMATS
    out: str = "report"
    report: ReportOptions = ReportOptions()


def parse_contour(raw: Any, where: OptionContext) -> ContourSpec:
    """``contour: {output, x, y, resolution}``, checked against the study's outputs and variables."""
    key = f"{where.key}.contour"
    if raw is None:
        return ContourSpec()
    if not isinstance(raw, Mapping):
        raise InputError(where.file, key, "a mapping with output, x, y", got=raw)
    unknown = sorted(set(raw) - {"output", "x", "y", "resolution"})
    if unknown:
        raise InputError(where.file, f"{key}.{unknown[0]}", "one of output, x, y, resolution", got=unknown[0])
    output = raw.get("output")
    if output is not None and output not in where.outputs:
        raise InputError(where.file, f"{key}.output", f"an output of the study ({', '.join(where.outputs)})",
                         got=output)
    for axis in ("x", "y"):
        value = raw.get(axis)
        if value is not None and value not in where.variables:
            raise InputError(where.file, f"{key}.{axis}",
                             f"a design variable ({', '.join(where.variables)})", got=value)
    if raw.get("x") is not None and raw.get("x") == raw.get("y"):
        raise InputError(where.file, f"{key}.y", "a variable other than x", got=raw.get("y"))
    resolution = raw.get("resolution", 60)
    if not isinstance(resolution, int) or isinstance(resolution, bool) or not 5 <= resolution <= 400:
        raise InputError(where.file, f"{key}.resolution", "an integer from 5 to 400", got=resolution)
    return ContourSpec(output, raw.get("x"), raw.get("y"), resolution)


class ReportStep(Step):
    """Writes ``<campaign>/report/`` (HTML, Markdown, CSV/Parquet, PNG/SVG) from the campaign."""

    kind = "report"

    @classmethod
    def parse_options(cls, raw: Mapping[str, Any], where: OptionContext) -> ReportStepOptions:
        raw = dict(raw or {})
        unknown = sorted(set(raw) - set(_KEYS))
        if unknown:
            raise InputError(where.file, f"{where.key}.{unknown[0]}", f"one of {', '.join(_KEYS)}",
                             got=unknown[0])
        formats = raw.get("formats", list(FORMATS))
        if not isinstance(formats, list | str):
            raise InputError(where.file, f"{where.key}.formats", f"a list of {', '.join(FORMATS)}",
                             got=formats)
        formats = parse_formats(formats, file=where.file, key=f"{where.key}.formats")
        out = raw.get("out", "report")
        if not isinstance(out, str) or not out.strip():
            raise InputError(where.file, f"{where.key}.out", "a folder name", got=out)
        max_listed = raw.get("max_listed", 50)
        if not isinstance(max_listed, int) or isinstance(max_listed, bool) or max_listed < 0:
            raise InputError(where.file, f"{where.key}.max_listed", "a non-negative integer", got=max_listed)
        return ReportStepOptions(formats, out, ReportOptions(parse_contour(raw.get("contour"), where),
                                                             max_listed))

    def run(self, ctx: StepContext) -> ReportResult:
        from workflows.report.build import make_report, read_summary, records_with_steps, requesting_steps
        from workflows.report.surfaces import load_predictors

        opts: ReportStepOptions = self.options
        results = Path(ctx.results_dir)
        out = Path(opts.out) if Path(opts.out).is_absolute() else results / opts.out
        summary = dict(read_summary(results))
        summary["steps"] = {**dict(ctx.summary), self.name: to_entry(ReportWriting())}
        study_file = ctx.study.file
        data, files, elapsed = make_report(
            study_file, results, out, formats=opts.formats, options=opts.report, summary=summary,
            records=records_with_steps(ctx.records, requesting_steps(ctx.summary, summary)),
            predictors=load_predictors(ctx, summary), log=ctx.log)
        return ReportResult(
            folder=str(out),
            html=str(files.html) if files.html else None,
            markdown=str(files.markdown) if files.markdown else None,
            figures=len(files.figures),
            tables=len(files.tables),
            evaluations=data.counts.total,
            report_time_s=round(elapsed, 3),
        )
