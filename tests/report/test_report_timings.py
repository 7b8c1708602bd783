"""Step timings that describe the study, not the last rerun: the pipeline keeps each step's wall time
of the last run in which it simulated or computed something (``last_computed``), a rerun that only
reuses leaves it alone, and the report's appendix shows those figures and their sum as the study's
elapsed time, the last run's own time labelled as that run's."""

from __future__ import annotations

import time

from workflows.pipeline import RunOptions, run_pipeline
from workflows.report.assemble import build_document
from workflows.report.collect import collect_from_records, load_study_info
from workflows.step_timing import LastComputed, WorkCount, last_computed
from workflows.study import load_study

STUDY = """\
name: timing
adapter: {name: analytic, config: {problem: zdt1, dimension: 2}}
variables:
  x1: {bounds: [0, 1], baseline: 0.5}
  x2: {bounds: [0, 1], baseline: 0.5}
outputs:
  f1: {units: "-", sense: minimise}
  f2: {units: "-", sense: minimise}
pipeline:
  - {name: doe, step: doe, method: lhs, samples: 12, seed: 3}
  - {name: rsm, step: surrogate, data: doe, method: rbf}
"""


def _lc(at: str, wall: float, simulated: int = 0) -> dict:
    return {"at": at, "wall_time_s": wall, "simulated": simulated, "from_store": 0, "computed": 1,
            "reused": 0}


def test_a_run_that_only_reuses_keeps_the_computing_runs_figure():
    previous = {"wall_time_s": 0.2, "last_computed": _lc("T0", 276.5, 600)}
    kept = last_computed(previous, 1.1, WorkCount(from_store=600), "T1")
    assert kept == LastComputed(**previous["last_computed"])
    fresh = last_computed(previous, 5.0, WorkCount(simulated=3, from_store=597), "T2")
    assert fresh.at == "T2" and fresh.wall_time_s == 5.0 and fresh.simulated == 3
    assert last_computed(None, 1.1, WorkCount(reused=1), "T3") is None       # never recorded
    assert last_computed(None, 0.3, WorkCount(), "T4").wall_time_s == 0.3     # reuses nothing: computes


def test_the_pipeline_records_and_keeps_last_computed(tmp_path):
    (tmp_path / "s.yaml").write_text(STUDY)
    study = load_study(tmp_path / "s.yaml")
    first = run_pipeline(study, tmp_path / "r", RunOptions(jobs=1, quiet=True))["steps"]
    assert first["doe"]["last_computed"]["simulated"] == 13                   # 12 samples and the baseline
    assert first["rsm"]["last_computed"]["computed"] == 1
    for name in ("doe", "rsm"):
        assert first[name]["last_computed"]["wall_time_s"] == first[name]["wall_time_s"]
    time.sleep(1.1)                                                           # timestamps have 1 s steps
    second = run_pipeline(study, tmp_path / "r", RunOptions(jobs=1, quiet=True))["steps"]
    for name in ("doe", "rsm"):
        assert second[name]["last_computed"] == first[name]["last_computed"]  # only reused
    more = load_study(tmp_path / "s.yaml")
    from workflows.pipeline import with_samples

    third = run_pipeline(with_samples(more, 20), tmp_path / "r", RunOptions(jobs=1, quiet=True))["steps"]
    assert third["doe"]["last_computed"]["at"] > first["doe"]["last_computed"]["at"]
    assert third["doe"]["last_computed"]["simulated"] > 0


def test_the_appendix_shows_the_computing_runs_and_their_sum(make_campaign, fast_figures):
    c = make_campaign()
    steps = c.summary["steps"]
    steps["doe"].update(wall_time_s=1.1, last_computed=_lc("2026-12-12T08:04:36Z", 276.5, 61))
    steps["rsm"].update(wall_time_s=0.4, last_computed=_lc("2026-12-12T08:07:33Z", 176.5))
    data = collect_from_records(load_study_info(c.study_file), c.summary, c.records, c.results)
    doc = build_document(data)
    table = next(t for t in doc.tables() if t.name == "step_timings").frame.set_index("Step")
    assert table.loc["doe", "Wall time when last computed [s]"] == 276.5
    assert table.loc["doe", "Wall time in the last run [s]"] == 1.1
    assert table.loc["fuel_opt", "Last computed (finished, UTC)"] == "not recorded"
    # the conftest's DOE: 60 samples and the baseline, first asked for by the doe step
    assert table.loc["doe", "Simulated for it (stored)"] == 61
    study = dict(next(t for t in doc.tables() if t.name == "study_timings").frame.itertuples(index=False))
    elapsed = "Study elapsed time (sum of each step's wall time when last computed)"
    assert study[elapsed].startswith("not recorded")
    assert study["Last run: elapsed"] == "1 h 02 min 03 s"        # the summary's started/finished stamps
    for entry in steps.values():
        entry.setdefault("last_computed", _lc("2026-12-12T09:00:00Z", 10.0))
    data = collect_from_records(load_study_info(c.study_file), c.summary, c.records, c.results)
    study = dict(next(t for t in build_document(data).tables() if t.name == "study_timings")
                 .frame.itertuples(index=False))
    n_other = len(steps) - 2
    expected = 276.5 + 176.5 + 10.0 * n_other
    minutes, seconds = divmod(round(expected), 60)
    assert study[elapsed] == f"{minutes} min {seconds:02d} s"
