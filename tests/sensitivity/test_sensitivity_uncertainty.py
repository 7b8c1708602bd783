"""Uncertain data-file parameters and the paired ``uncertainty`` step on the analytic sphere.

f = scale * sum_i i (x_i - c_i)^2 + offset (``simulators.analytic``, ``data:`` file). With ``offset``
uncertain, the difference of two designs' f does not depend on it: its paired spread is zero while
the unpaired spread is that of two independent offsets, sqrt(2 var) = sqrt(2 (b - a)^2 / 12) for
offset ~ U(a, b). With ``scale`` uncertain, the relative change is independent of it instead.
"""

from __future__ import annotations

import textwrap

import numpy as np
import pytest

from tests.study_texts import analytic_adapter, study_text
from workflows.cli import main
from workflows.pipeline import RunOptions, run_pipeline
from workflows.sensitivity.uncertain import UncertainParameter, latin_hypercube
from workflows.study import load_study

STUDY = study_text("robust", analytic_adapter("sphere", 2, ", data: model.yaml"), {"x1": 0.9, "x2": 0.1},
                   outputs={"f": "minimise"}, extra="uncertain:\nUNCERTAIN\n", pipeline="""\
  - {name: doe, step: doe, samples: 20, seed: 1}
  - {name: rsm, step: surrogate, data: doe, method: rbf, validation: none}
  - {name: opt, step: optimise, surrogate: rsm, objective: f, restarts: 0}
  - {name: robust, step: uncertainty, samples: 16, seed: 3}
""")


def sphere(x1: float, x2: float) -> float:
    return (x1 - 1 / 3) ** 2 + 2 * (x2 - 2 / 3) ** 2


def write(tmp_path, uncertain: str):
    (tmp_path / "model.yaml").write_text("offset: 0.0\nscale: 1.0\n", encoding="utf-8")
    path = tmp_path / "study.yaml"
    path.write_text(STUDY.replace("UNCERTAIN", textwrap.indent(uncertain, "  ")), encoding="utf-8")
    return path


def run(path, results):
    return run_pipeline(load_study(path), results, RunOptions(jobs=1, quiet=True, progress=False))


def test_paired_difference_has_no_spread_when_the_parameter_cancels(tmp_path):
    path = write(tmp_path, "shift: {parameter: 'data:offset', distribution: uniform, lower: 0, upper: 10}")
    entry = run(path, tmp_path / "r")["steps"]["robust"]
    assert list(entry["designs"]) == ["baseline", "opt"]
    assert entry["evaluations"]["requested"] == 2 * 16 and entry["evaluations"]["ok"] == 32
    change = entry["designs"]["opt"]["change"]["f"]
    opt = entry["design_values"]["opt"]
    expected = sphere(opt["x1"], opt["x2"]) - sphere(0.9, 0.1)
    assert change["paired"]["mean"] == pytest.approx(expected, abs=1e-9)
    assert change["paired"]["std"] == pytest.approx(0.0, abs=1e-9)
    assert change["paired"]["p5"] == pytest.approx(change["paired"]["p95"], abs=1e-9)
    assert change["unpaired_std"] == pytest.approx(np.sqrt(2 * 100 / 12), rel=0.1)
    # each design's own output spreads with the offset: std of U(0, 10) = 2.89
    assert entry["designs"]["baseline"]["outputs"]["f"]["std"] == pytest.approx(np.sqrt(100 / 12), rel=0.1)
    # the report's table holds the same figures
    from workflows.report.assemble import build_document
    from workflows.report.build import read_records
    from workflows.report.collect import collect_from_records, load_study_info

    summary = run(path, tmp_path / "r")
    data = collect_from_records(load_study_info(path), summary, read_records(tmp_path / "r", path, summary),
                                tmp_path / "r")
    table = build_document(data).section("sensitivity").tables()[0].frame
    row = table[(table["Design"] == "opt") & (table["Output"] == "f")].iloc[0]
    assert row["Change vs baseline [%] (paired mean)"] == pytest.approx(change["paired_pct"]["mean"])
    # resumed: nothing simulated again
    again = run(path, tmp_path / "r")["steps"]["robust"]
    assert again["evaluations"]["cached"] == 32 and again["designs"] == entry["designs"]


def test_relative_change_is_independent_of_a_scale_factor(tmp_path):
    path = write(tmp_path, "k: {parameter: 'data:scale', distribution: triangular, lower: 0.5, mode: 1,"
                           " upper: 2}")
    text = path.read_text().replace("{name: robust, step: uncertainty, samples: 16, seed: 3}",
                                    "{name: robust, step: uncertainty, samples: 16, seed: 3,"
                                    " designs: [baseline, {near: {x1: 0.4}}]}")
    path.write_text(text)
    entry = run(path, tmp_path / "r")["steps"]["robust"]
    assert list(entry["designs"]) == ["baseline", "near"]
    change = entry["designs"]["near"]["change"]["f"]
    expected_pct = 100 * (sphere(0.4, 0.1) / sphere(0.9, 0.1) - 1)  # x2 left at its baseline
    assert change["paired_pct"]["mean"] == pytest.approx(expected_pct, abs=1e-7)
    assert change["paired_pct"]["std"] == pytest.approx(0.0, abs=1e-7)
    assert change["unpaired_std_pct"] > 10.0
    assert change["paired"]["std"] > 0.0  # the absolute change does scale


def test_latin_hypercube_has_one_point_per_stratum():
    params = (UncertainParameter("a", "f:a", "uniform", {"lower": 2.0, "upper": 4.0}),
              UncertainParameter("b", "f:b", "normal", {"mean": 1.0, "std": 0.5}))
    s = latin_hypercube(params, 50, seed=7)
    assert sorted(np.floor(50 * (s[:, 0] - 2.0) / 2.0).astype(int)) == list(range(50))
    from scipy.stats import truncnorm

    # the normal distribution is truncated at mean +- 3 std (workflows/sensitivity/uncertain.py)
    assert sorted(np.floor(50 * truncnorm.cdf(s[:, 1], -3, 3, 1.0, 0.5)).astype(int)) == list(range(50))


@pytest.mark.parametrize("spec, key", [
    ("shift: {parameter: 'data:drag', distribution: uniform, lower: 0, upper: 1}",
     "uncertain.shift.parameter"),
    ("off: {parameter: 'data:offset', distribution: uniform, lower: 0, upper: 1}", "uncertain.False"),
    ("shift: {parameter: 'data:offset', distribution: uniform, lower: 2, upper: 1}", "uncertain.shift.upper"),
    ("shift: {parameter: 'data:offset', distribution: normal, mean: 0, std: -1}", "uncertain.shift.std"),
    ("shift: {parameter: 'data:offset', distribution: triangular, lower: 0, mode: 3, upper: 2}",
     "uncertain.shift.mode"),
    ("shift: {parameter: 'data:offset', distribution: lognormal, lower: 0, upper: 1}",
     "uncertain.shift.distribution"),
    ("shift: {parameter: 'data:offset', lower: 0, upper: 1}", "uncertain.shift.distribution"),
    ("shift: {parameter: 'data:offset', distribution: uniform, upper: 1}",
     "uncertain.shift.lower: expected a number"),
    ("shift: {parameter: 'data:offset', distribution: uniform, lower: 0, upper: 1, std: 1}",
     "uncertain.shift.std: expected one of parameter, distribution, lower, upper"),
    ("null: {parameter: 'data:offset', distribution: uniform, lower: 0, upper: 1}",
     "uncertain.None: expected a text key"),
    ("shift: 7", "uncertain.shift: expected a mapping"),
])
def test_bad_uncertain_parameters_exit_2_naming_file_and_key(tmp_path, capsys, spec, key):
    path = write(tmp_path, spec)
    assert main(["validate", str(path)]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and path.name in err[0] and key in err[0]


@pytest.mark.parametrize(("text", "key"), [("offset: abc\nscale: 1.0\n", "offset"),
                                           ("offset: 0.0\nscale: .nan\n", "scale"),
                                           ("offset: 0.0\ndrag: 1.0\n", "drag"),
                                           ("- 1\n- 2\n", "")])  # "": the file's top level
def test_bad_data_file_is_one_line_naming_the_key(tmp_path, capsys, text, key):
    """The analytic problem's data file is validated by its schema (AnalyticDataFile)."""
    path = write(tmp_path, "shift: {parameter: 'data:offset', distribution: uniform, lower: 0, upper: 10}")
    (tmp_path / "model.yaml").write_text(text, encoding="utf-8")
    assert main(["validate", str(path)]) == 2
    err = capsys.readouterr().err.strip()
    assert err.count("\n") == 0 and "model.yaml" in err and f"{key}: expected" in err
