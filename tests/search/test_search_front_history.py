"""The pareto step's front and the pick made on it do not depend on the campaign's history (issue 12,
"Reproducible"): the step recomputed on a campaign that also holds other simulations under its name
(those of a run with other options) gives the clean campaign's front, screening and selection to 1e-9
relative, because its refits and its screen read only the simulations of the computation itself
(:class:`workflows.steps.recording_context.RecordingContext`)."""

from __future__ import annotations

import shutil
import textwrap

import numpy as np

from tests.study_texts import two_objective_study
from workflows.campaign import Campaign
from workflows.pipeline import RunOptions, run_pipeline
from workflows.study import load_study

PIPELINE = """\
  - {{name: doe, step: doe, samples: 24, seed: 5}}
  - {{name: rsm, step: surrogate, data: doe, method: rbf}}
  - {{name: front, step: pareto, surrogate: rsm, objectives: [f1, f2], points: {points}, verify: {points},
     refine: {{budget: 7, per_round: all}}}}
  - {{name: front_model, step: pareto_model, pareto: front}}
  - {{name: pick, step: select, pareto_model: front_model, trade: 0.4}}
"""
OPTIONS = RunOptions(jobs=1, quiet=True, progress=False)


def run(folder, points: int) -> dict:
    """The study (ZDT1 on three variables; the front with ``points`` subproblems, all simulated and
    refined) run in ``folder``: its summary's steps."""
    path = folder / "study.yaml"
    path.write_text(textwrap.dedent(two_objective_study("front-history", PIPELINE.format(points=points))),
                    encoding="utf-8")
    return run_pipeline(load_study(path), folder / "r", OPTIONS)["steps"]


def figures(steps) -> np.ndarray:
    """Every number the designer reads on the front and the pick: each point's design, prediction
    and simulation, whether it is kept, the front's hypervolume, the pick's design and simulation."""
    values = []
    for p in steps["front"]["points"]:
        values += [*p["design"].values(), *p["predicted_objectives"].values(),
                   *(p.get("simulated") or {}).values(), p["excluded"] is None]
    values += [steps["front"]["kept_points"], steps["front"]["indicators"]["hypervolume_simulated"]]
    values += [*steps["pick"]["design"].values(), *steps["pick"]["simulated"].values()]
    return np.array(values, dtype=float)


def front_requests(folder) -> set[str]:
    with Campaign(folder / "r") as campaign:
        return {r.key for r in campaign.records(step="front")}


def test_front_and_pick_recomputed_on_a_campaign_with_other_front_simulations(tmp_path):
    clean = tmp_path / "clean"
    clean.mkdir()
    reference = run(clean, 7)
    resumed = tmp_path / "resumed"
    shutil.copytree(clean, resumed)
    run(resumed, 5)              # another front (other options) adds its simulations under "front"
    others = front_requests(resumed) - front_requests(clean)
    assert others, "the run with 5 points simulated no design the clean run had not"
    again = run(resumed, 7)      # the options changed back: the step is computed again
    assert again["front"]["refinement"]["rounds"] == reference["front"]["refinement"]["rounds"]
    np.testing.assert_allclose(figures(again), figures(reference), rtol=1e-9, atol=1e-12)
