"""The report on real campaigns of the analytic adapter (foundation's store and pipeline, the search
steps): as a pipeline step, from `study report`, on a partial campaign, and bad input."""

import json
import re

import pandas as pd
import pytest
import yaml

from simulators.errors import InputError
from tests.study_texts import branin_study_text, two_objective_study
from workflows.cli import main
from workflows.pipeline import RunOptions, run_pipeline
from workflows.study import load_study

STUDY = two_objective_study('zdt-report', """\
  - {name: doe, step: doe, samples: 30, seed: 2}
  - {name: rsm, step: surrogate, data: doe, method: rbf}
  - {name: f2_opt, step: optimise, surrogate: rsm, objective: f2, refine: {budget: 4}}
  - {name: front, step: pareto, surrogate: rsm, objectives: [f1, f2], points: 7, verify: 3,
     refine: {budget: 6}}
  - {name: front_model, step: pareto_model, pareto: front}
  - {name: pick, step: select, pareto_model: front_model, trade: 0.5}
  - {name: report, step: report, contour: {output: f2, x: x1, y: x2, resolution: 30}}
""", description='ZDT1 (Zitzler, Deb & Thiele 2000) on three variables through the whole pipeline')


@pytest.fixture(scope="module")
def zdt(tmp_path_factory):
    root = tmp_path_factory.mktemp("zdt")
    path = root / "study.yaml"
    path.write_text(STUDY, encoding="utf-8")
    results = root / "results"
    summary = run_pipeline(load_study(path), results, RunOptions(jobs=1, quiet=True, progress=False))
    return path, results, summary


def test_report_step_writes_every_section_of_the_search_pipeline(zdt):
    path, results, summary = zdt
    entry = summary["steps"]["report"]
    html = (results / "report" / "report.html").read_text(encoding="utf-8")
    for section in ("study", "baseline", "doe", "surfaces", "optima", "pareto"):
        assert f'<section id="{section}">' in html
    assert '<section id="map">' not in html            # the analytic adapter has no ground track
    assert "<td>this report</td>" in html and "SAE " in html and " generations" in html
    # the refinements, with the counts of the summary
    opt = summary["steps"]["f2_opt"]["refinement"]
    assert "refinement (trust region" in html and f"{opt['extra_simulations']} extra simulations" in html
    front = summary["steps"]["front"]["refinement"]
    assert f"refined in {len(front['rounds'])} rounds with {front['extra_simulations']} extra" in html
    assert entry["figures"] == 2 * 4                    # scatter, contour, convergence, front; PNG + SVG
    assert (results / "report" / "figures" / "surface_rsm_f2.svg").is_file()
    assert (results / "report" / "tables" / "selection_pick.csv").is_file()
    ev = pd.read_parquet(results / "report" / "evaluations.parquet")
    assert (ev["status"] == "ok").all() and len(ev) == entry["evaluations"]


def test_every_entry_the_pipeline_writes_reads_back_as_its_steps_result(zdt):
    from workflows.steps.results import read_entry, to_entry

    path, results, summary = zdt
    on_disk = json.loads((results / "summary.json").read_text(encoding="utf-8"))
    kinds = {}
    for name, entry in on_disk["steps"].items():
        result = read_entry(entry["kind"], entry, path=f"steps.{name}")   # strict: raises if not
        kinds[name] = type(result).__name__
        assert to_entry(result) == entry
    assert kinds == {"doe": "DoeResult", "rsm": "SurrogateResult", "f2_opt": "OptimiseResult",
                     "front": "ParetoResult", "front_model": "ParetoModelResult", "pick": "SelectResult",
                     "report": "ReportResult"}


def test_report_tables_agree_with_the_store(zdt):
    path, results, summary = zdt
    optimum = summary["steps"]["f2_opt"]
    design = pd.read_csv(results / "report" / "tables" / "optima_design.csv").set_index("Variable")
    for name, value in optimum["design"].items():
        assert design.loc[name, "f2_opt"] == pytest.approx(value, abs=5e-4 * max(1.0, abs(value)))
    # ZDT1 (Zitzler et al. 2000): f1 = x1 at every evaluated point
    ev = pd.read_csv(results / "report" / "evaluations.csv")
    assert (ev["f1"] - ev["x1"]).abs().max() < 1e-12
    doe = pd.read_csv(results / "report" / "tables" / "doe_counts.csv")
    assert doe.loc[0, "Requested"] == 31 and doe.loc[0, "ok"] == 31


def test_study_report_command_formats_and_out(zdt, tmp_path, capsys):
    path, results, _ = zdt
    out = tmp_path / "out"
    code = main(["report", str(path), "--results", str(results), "--format", "md,csv", "--out", str(out)])
    assert code == 0
    assert (out / "report.md").is_file() and not (out / "report.html").exists()
    assert (out / "evaluations.csv").is_file() and not (out / "evaluations.parquet").exists()
    md = (out / "report.md").read_text(encoding="utf-8")
    assert "## Response surfaces" in md and "![" in md
    # the fitted surfaces are read back from the campaign's artifacts; the study's contour choice used
    assert "figures/surface_rsm_f2.png" in md and (out / "figures" / "surface_rsm_f2.png").is_file()
    assert "report:" in capsys.readouterr().err           # progress lines


def test_partial_campaign_doe_only(tmp_path):
    path = tmp_path / "study.yaml"
    text = STUDY.split("  - {name: rsm")[0]
    path.write_text(text, encoding="utf-8")
    results = tmp_path / "results"
    run_pipeline(load_study(path), results, RunOptions(jobs=1, quiet=True, progress=False))
    # the study now also declares the search steps, which have not run: their sections stay out
    path.write_text(STUDY, encoding="utf-8")
    assert main(["report", str(path), "--results", str(results), "--format", "html", "--quiet"]) == 0
    html = (results / "report" / "report.html").read_text(encoding="utf-8")
    assert '<section id="doe">' in html and '<section id="optima">' not in html
    assert "not run" in html


def test_bad_command_input_exits_2(tmp_path, capsys):
    path = tmp_path / "study.yaml"
    path.write_text(STUDY, encoding="utf-8")
    assert main(["report", str(path), "--results", str(tmp_path / "none")]) == 2
    assert "--results" in capsys.readouterr().err
    assert main(["report", str(path), "--format", "pdf"]) == 2
    assert "--format" in capsys.readouterr().err
    assert main(["report", str(tmp_path / "missing.yaml")]) == 2


@pytest.mark.parametrize("options, key", [
    ("{formats: [html, pdf]}", "pipeline.report.formats"),
    ("{colour: red}", "pipeline.report.colour"),
    ("{contour: {output: nope}}", "pipeline.report.contour.output"),
    ("{contour: {x: x1, y: x1}}", "pipeline.report.contour.y"),
    ("{contour: {x: x9}}", "pipeline.report.contour.x"),
    ("{max_listed: -1}", "pipeline.report.max_listed"),
])
def test_bad_step_options_name_their_key(tmp_path, options, key):
    study = yaml.safe_load(STUDY)
    report = {"name": "report", "step": "report", **yaml.safe_load(options)}
    study["pipeline"] = [study["pipeline"][0], report]
    path = tmp_path / "study.yaml"
    path.write_text(yaml.safe_dump(study), encoding="utf-8")
    with pytest.raises(InputError) as error:
        load_study(path)
    assert error.value.key == key


BRANIN = branin_study_text('branin-failing', """\
  - {name: doe, step: doe, samples: 24, seed: 3}
  - {name: report, step: report, formats: [html, csv]}
""", problem='branin_partial')


def test_failed_points_of_a_real_campaign_are_listed_with_their_errors(tmp_path):
    path = tmp_path / "study.yaml"
    path.write_text(BRANIN, encoding="utf-8")
    results = tmp_path / "results"
    run_pipeline(load_study(path), results, RunOptions(jobs=1, quiet=True, progress=False))
    ev = pd.read_csv(results / "report" / "evaluations.csv")
    failing = ev[ev["x1"] + ev["x2"] > 15]            # where branin_partial raises, by its definition
    assert len(failing) > 0
    listed = pd.read_csv(results / "report" / "tables" / "doe_failed.csv")
    assert len(listed) == len(failing)
    assert listed["Status"].eq("failed").all()
    assert listed["Reason"].str.contains("ValueError").all()
    html = (results / "report" / "report.html").read_text(encoding="utf-8")
    assert f"Failed and infeasible points ({len(failing)})" in html


def test_selections_made_with_study_select_are_reported(zdt, tmp_path):
    import shutil

    path, results, _ = zdt
    copy = tmp_path / "results"
    shutil.copytree(results, copy)
    assert main(["select", str(path), "--results", str(copy), "--trade", "0.25"]) == 0
    summary = json.loads((copy / "summary.json").read_text())
    (choice, entry), = summary["selections"].items()
    assert main(["report", str(path), "--results", str(copy), "--format", "html,csv", "--quiet"]) == 0
    html = (copy / "report" / "report.html").read_text(encoding="utf-8")
    assert f"Selected design outputs (study select: {choice})" in html
    tables = {p.stem for p in (copy / "report" / "tables").glob("*.csv")}
    assert all(re.fullmatch(r"[A-Za-z0-9_-]+", t) for t in tables)      # safe file names
    stem = re.sub(r"[^A-Za-z0-9_-]+", "_", f"selection_study select: {choice}").strip("_")
    frame = pd.read_csv(copy / "report" / "tables" / f"{stem}.csv").set_index("Output")
    assert frame.loc["f1", "Selected (simulated)"] == pytest.approx(entry["simulated"]["f1"], rel=1e-3)


def test_every_requesting_step_is_listed_and_old_models_are_left_out(zdt, tmp_path):
    import shutil

    path, results, summary = zdt
    ev = pd.read_csv(results / "report" / "evaluations.csv").set_index("key")
    baseline_key = summary["steps"]["f2_opt"]["baseline"]
    base = ev[(ev["x1"] == 0.5) & (ev["x2"] == 0.5) & (ev["x3"] == 0.5)]
    assert len(base) == 1 and baseline_key is not None
    steps = base["steps"].iloc[0].split(",")
    assert steps[0] == "doe" and "f2_opt" in steps          # the optimiser asked for the baseline too
    # the same store under a changed model configuration: its rows are not the current model's
    copy = tmp_path / "results"
    shutil.copytree(results, copy)
    changed = tmp_path / "changed.yaml"
    changed.write_text(STUDY.replace("dimension: 3}", "dimension: 3, work_s: 0.0}"), encoding="utf-8")
    assert main(["report", str(changed), "--results", str(copy), "--format", "csv", "--quiet"]) == 0
    assert len(pd.read_csv(copy / "report" / "evaluations.csv")) == 0
