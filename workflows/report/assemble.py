"""The report document: every section whose step has run, in reading order, with safe unique export
names for its tables and figures."""

from __future__ import annotations

import re
from collections.abc import Callable, Mapping

import numpy as np

from workflows.report import search_sections, sections, sensitivity_section, summary_section
from workflows.report.collect import ReportData
from workflows.report.document import Document, Section
from workflows.report.explorer import explorer_block
from workflows.report.sections import Log, ReportOptions
from workflows.report.timings_section import appendix_section


def build_document(data: ReportData, options: ReportOptions | None = None, *,
                   predictors: Mapping[str, Callable[[np.ndarray], Mapping[str, np.ndarray]]] | None = None,
                   log: Log | None = None, pareto_models: Mapping[str, object] | None = None) -> Document:
    """The summary, then all sections whose steps have run, in reading order, then the study's
    metadata as an appendix. ``pareto_models``: fitted Pareto models by step name (the explorer's
    accepted-trade control; without them it shows the front only)."""
    options = options or ReportOptions()
    say = log or (lambda _m: None)
    builders = [
        lambda: sections.baseline_section(data, say),
        lambda: sections.map_section(data, say),
        lambda: sections.doe_section(data, options, say),
        lambda: search_sections.surfaces_section(data, options, predictors or {}, say),
        lambda: search_sections.optima_section(data, say),
        lambda: search_sections.pareto_section(data, say),
        lambda: sensitivity_section.sensitivity_section(data, say),
    ]
    built: list[Section] = []
    for i, build in enumerate(builders, 1):
        section = build()
        if section is not None:
            built.append(section)
            say(f"report: section {i}/{len(builders)} {section.title}")
    explorer = explorer_block(data, pareto_models or {}, say)
    built.insert(0, summary_section.summary_section(data, built, say, explorer))
    built.append(appendix_section(data))
    _unique_names(built)
    return Document(f"Study report: {data.study.name}", data.study.description, built)


def _unique_names(sections: list[Section]) -> None:
    """Export file names must be safe and unique: other characters than letters, digits, ``-`` and
    ``_`` become ``_``; later duplicates get a numeric suffix."""
    seen: dict[tuple[str, str], int] = {}
    for section in sections:
        for i, block in enumerate(section.blocks):
            name = getattr(block, "name", None)
            if name is None:
                continue
            name = re.sub(r"[^A-Za-z0-9_-]+", "_", name).strip("_") or "item"
            object.__setattr__(section.blocks[i], "name", name)
            key = (type(block).__name__, name)
            if key in seen:
                seen[key] += 1
                object.__setattr__(section.blocks[i], "name", f"{name}_{seen[key]}")
            else:
                seen[key] = 1
