"""Report section of the ``sensitivity`` (and ``uncertainty``) steps: Sobol' first-order and total
indices per output as bar charts with their bootstrap intervals, Morris mu*-sigma plots (Campolongo et
al. 2007: variables far from the origin matter; above the line sigma = mu* their effect is non-linear
or interacting), and their tables (CSV with the report). Results of ``study sensitivity`` run without a
pipeline step (``summary.json`` ``sensitivity.<method>``) are shown too."""

from __future__ import annotations

import numpy as np
import pandas as pd

from workflows.report import figures as fig
from workflows.report.collect import ReportData
from workflows.report.document import Section, Text
from workflows.report.sections import Log
from workflows.report.tables import Table
from workflows.steps.results import ResultError, read_entry
from workflows.steps.results.sensitivity import SensitivityResult
from workflows.steps.results.uncertainty import UncertaintySummary

plt = fig.plt


def sensitivity_entries(data: ReportData) -> list[tuple[str, SensitivityResult | str]]:
    """(name, result) of every sensitivity result of the campaign, pipeline steps first; the result is
    the one-line problem instead when the entry cannot be read."""
    found: list[tuple[str, SensitivityResult | str]] = [
        (s.name, s.result if s.result is not None else str(s.problem)) for s in data.steps_of("sensitivity")]
    for method, entry in ((data.summary or {}).get("sensitivity") or {}).items():
        try:
            found.append((f"sensitivity_{method}",
                          read_entry("sensitivity", entry, path=f"sensitivity.{method}")))
        except ResultError as error:
            found.append((f"sensitivity_{method}", str(error)))
    return found


def sobol_bars(entry: SensitivityResult, output: str, name: str, title: str) -> fig.Figure:
    """Grouped bars of S1 and ST of each variable for one output, with the bootstrap half-widths."""
    variables = list(entry.variables)
    table = entry.indices[output]
    s1 = np.array([table[v].S1 for v in variables])
    st = np.array([table[v].ST for v in variables])
    e1 = np.array([table[v].S1_conf for v in variables])
    et = np.array([table[v].ST_conf for v in variables])
    x = np.arange(len(variables))
    f, ax = plt.subplots(figsize=(max(5.0, 0.55 * len(variables) + 2.0), 3.6))
    ax.bar(x - 0.2, s1, 0.4, yerr=e1, capsize=2, label="first order S1")
    ax.bar(x + 0.2, st, 0.4, yerr=et, capsize=2, label="total ST")
    ax.set_xticks(x, variables, rotation=45, ha="right")
    ax.set_ylabel("Sobol' index [-]")
    ax.set_ylim(min(0.0, float(np.nanmin(s1 - e1))) - 0.02, max(1.0, float(np.nanmax(st + et))) + 0.02)
    ax.axhline(0.0, color="0.3", lw=0.6)
    ax.set_title(title)
    ax.legend()
    caption = (f"Bars: SALib estimates from {entry.n_evaluations} surface evaluations (Saltelli "
               f"sample, N = {entry.n_base}); whiskers: {entry.conf_level:.0%} bootstrap intervals.")
    return fig.render(f, name, title, caption)


def morris_plot(entry: SensitivityResult, output: str, units: str, name: str, title: str) -> fig.Figure:
    """mu* against sigma of each variable for one output (Morris 1991; Campolongo et al. 2007)."""
    variables = list(entry.variables)
    table = entry.indices[output]
    mu_star = np.array([table[v].mu_star for v in variables])
    sigma = np.array([table[v].sigma for v in variables])
    f, ax = plt.subplots(figsize=(5.6, 4.2))
    ax.scatter(mu_star, sigma, color=fig.COLOURS[0], zorder=3)
    for v, a, b in zip(variables, mu_star, sigma, strict=True):
        if np.isfinite(a) and np.isfinite(b):
            ax.annotate(v, (a, b), textcoords="offset points", xytext=(4, 3), fontsize=7)
    top = float(np.nanmax(np.concatenate([mu_star, sigma, [0.0]]))) or 1.0
    ax.plot([0, 1.05 * top], [0, 1.05 * top], ls="--", color="0.5", lw=0.8, label="sigma = mu*")
    unit = f" [{units}]" if units and units != "-" else ""
    ax.set_xlabel(f"mu* (mean |elementary effect| per variable range){unit}")
    ax.set_ylabel(f"sigma (std of elementary effects){unit}")
    ax.set_xlim(left=0)
    ax.set_ylim(bottom=0)
    ax.set_title(title)
    ax.legend()
    caption = (f"{table['trajectories_used']} of {entry.trajectories} trajectories "
               f"({entry.num_levels}-level grid) "
               "simulated without failure.")
    return fig.render(f, name, title, caption)


def _table(entry: SensitivityResult, output: str, fields: tuple[str, ...]) -> pd.DataFrame:
    rows = [[v, *(getattr(entry.indices[output][v], k) for k in fields)] for v in entry.variables]
    return pd.DataFrame(rows, columns=["Variable", *fields])


def _blocks(data: ReportData, name: str, entry: SensitivityResult | str, log: Log) -> list:
    if isinstance(entry, str):
        return [Text(f"{name}: {entry}.")]
    sobol = entry.method == "sobol"
    blocks: list = [Text(
        f"{name}: Sobol' first-order (S1) and total (ST) indices on the surfaces of "
        f"{entry.surrogate}: the share of each output's variance due to each design variable "
        "alone and with its interactions (tied inputs count as their one variable)."
        if sobol else
        f"{name}: Morris elementary effects on {entry.trajectories} simulated trajectories "
        f"({entry.trajectories * (len(entry.variables) + 1)} simulations): mu* ranks the "
        "variables' influence, sigma shows non-linearity and interactions.")]
    for out in entry.indices:
        title = f"{'Sobol indices' if sobol else 'Morris screening'} of {out} ({name})"
        log(f"report: figure {title}")
        if sobol:
            blocks.append(sobol_bars(entry, out, f"sobol_{name}_{out}", title))
            frame = _table(entry, out, ("S1", "S1_conf", "ST", "ST_conf"))
        else:
            units = data.study.output_units(out)
            blocks.append(morris_plot(entry, out, units, f"morris_{name}_{out}", title))
            frame = _table(entry, out, ("mu_star", "mu_star_conf", "sigma", "mu"))
        blocks.append(Table(f"{'sobol' if sobol else 'morris'}_{name}_{out}", title, frame))
    return blocks


def uncertainty_table(name: str, entry: UncertaintySummary) -> Table:
    """Per design and output: the distribution over the parameter sample and the paired change
    against the reference (in %), with the unpaired spread for comparison."""
    lo, hi = (f"p{p:g}" for p in entry.percentiles)
    rows = []
    for label, d in entry.designs.items():
        for out, stats in d.outputs.items():
            c = (d.change or {}).get(out)
            pct = c.paired_pct if c is not None else {}
            rows.append([label, out, stats.get("mean"), stats.get(lo), stats.get(hi), pct.get("mean"),
                         pct.get(lo), pct.get(hi), c.unpaired_std_pct if c is not None else None])
    frame = pd.DataFrame(rows, columns=[
        "Design", "Output", "Mean", lo, hi, f"Change vs {entry.reference} [%] (paired mean)",
        f"paired {lo} [%]", f"paired {hi} [%]", "unpaired std [%]"])
    text = ", ".join(f"{p['name']} = {p['parameter']} ({p['distribution']})" for p in entry.parameters)
    return Table(f"uncertainty_{name}", f"Outputs under uncertain parameters ({name})", frame,
                 f"{entry.samples} Latin-hypercube samples of {text}; every design simulated at every "
                 "sample (paired changes: same parameter values).")


def sensitivity_section(data: ReportData, log: Log) -> Section | None:
    """The section, or ``None`` when no sensitivity or uncertainty result exists."""
    entries = sensitivity_entries(data)
    uncertain = data.steps_of("uncertainty")
    if not entries and not uncertain:
        return None
    blocks: list = []
    for name, entry in entries:
        blocks += _blocks(data, name, entry, log)
    for st in uncertain:
        blocks.append(uncertainty_table(st.name, st.result) if isinstance(st.result, UncertaintySummary)
                      else Text(f"Step {st.name}: {st.problem}."))
    return Section("sensitivity", "Sensitivity and uncertainty", blocks)
