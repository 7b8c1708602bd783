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

from pathlib import Path
from typing import Annotated, Any

from pydantic import BeforeValidator, Field, ValidationInfo, model_validator

from simulators.schema_types import NonEmptyText, Text, input_error, integer
from workflows.report.export import FORMATS
from workflows.report.sections import ContourSpec, ReportOptions
from workflows.steps.base import Step, StepContext
from workflows.steps.results.codec import to_entry
from workflows.steps.results.report import ReportResult, ReportWriting
from workflows.steps.step_options import StepOptions, known_names, where


class ContourOptions(StepOptions):
    """``contour:`` which response surface to draw over which two design variables (Fig. 7.4)."""

    output: Text | None = None
    x: Text | None = None
    y: Text | None = None
    resolution: integer(5, 400) = 60

    @model_validator(mode="after")
    def _against_the_study(self, info: ValidationInfo):
        context = where(info)
        if context is not None:
            if self.output is not None:
                known_names("output", [self.output], context.outputs, "an output of the study")
            for axis in ("x", "y"):
                if getattr(self, axis) is not None:
                    known_names(axis, [getattr(self, axis)], context.variables, "a design variable")
        if self.x is not None and self.x == self.y:
            raise input_error("y", "a variable other than x", self.y)
        return self


def _formats(value: Any) -> Any:
    """``formats``: a list or a comma-separated text of the report formats, each once."""
    if not isinstance(value, list | tuple | str):
        raise input_error("", f"a list of {', '.join(FORMATS)}", value)
    items = [t.strip() for t in (value.split(",") if isinstance(value, str) else value)]
    items = [t for t in items if t]
    if not items or any(t not in FORMATS for t in items):
        raise input_error("", f"a comma-separated list of {', '.join(FORMATS)}", value)
    return tuple(dict.fromkeys(items))


class ReportStepOptions(StepOptions):
    """Options of the ``report`` step (module docstring); :attr:`report` the report's own options."""

    formats: Annotated[tuple[str, ...], BeforeValidator(_formats),
                       Field(description=f"a list of {', '.join(FORMATS)}")] = FORMATS
    out: NonEmptyText = Field("report", description="a folder name")
    contour: ContourOptions | None = None
    max_listed: integer(0, description="a non-negative integer") = 50

    @property
    def report(self) -> ReportOptions:
        c = self.contour or ContourOptions()
        return ReportOptions(ContourSpec(c.output, c.x, c.y, c.resolution), self.max_listed)


class ReportStep(Step):
    """Writes ``<campaign>/report/`` (HTML, Markdown, CSV/Parquet, PNG/SVG) from the campaign."""

    kind = "report"
    options_model = ReportStepOptions

    def run(self, ctx: StepContext) -> ReportResult:
        from workflows.report.build import make_report, records_with_steps, requesting_steps
        from workflows.report.surfaces import load_predictors
        from workflows.summary_file import read_summary

        opts: ReportStepOptions = self.options
        results = Path(ctx.results_dir)
        out = Path(opts.out) if Path(opts.out).is_absolute() else results / opts.out
        summary = dict(read_summary(results))
        summary["steps"] = {**dict(ctx.summary), self.name: to_entry(ReportWriting())}
        study_file = ctx.study.file
        data, files, elapsed = make_report(
            study_file, results, out, formats=opts.formats, options=opts.report, summary=summary,
            records=records_with_steps(ctx.records, requesting_steps(ctx.summary, summary)),
            predictors=load_predictors(ctx, summary), log=ctx.log,
            runner=lambda function, items: ctx.map_tasks(function, items, label=f"{self.name}:figures",
                                                         unit="figure"))
        return ReportResult(
            folder=str(out),
            html=str(files.html) if files.html else None,
            markdown=str(files.markdown) if files.markdown else None,
            figures=len(files.figures),
            tables=len(files.tables),
            evaluations=data.counts.total,
            report_time_s=round(elapsed, 3),
        )
