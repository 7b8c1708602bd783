"""The pareto step's front and the pick made on it do not depend on the campaign's history (issue 12,
"Reproducible"): the step recomputed on a campaign that also holds other simulations under its name
(those of a run with other options) gives the clean campaign's front, screening and selection to 1e-9
relative, because its refits and its screen read only the simulations of the computation itself
(:class:`workflows.steps.recording_context.RecordingContext`)."""

from __future__ import annotations

import shutil
import textwrap

import numpy as np

from tests.study_texts import python_adapter, study_text, two_objective_study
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
    text = two_objective_study("front-history", PIPELINE.format(points=points))
    path = folder / "study.yaml"
    path.write_text(textwrap.dedent(text), encoding="utf-8")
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


# ZDT1 (Zitzler, Deb & Thiele 2000) with its Pareto set moved inside the box: x2 = x3 = 0.3, x1 in
# [0, 1], front f2 = 1 - sqrt(f1). The surfaces' front lies near that set, not on it, so its simulated
# points are dominated by the true Pareto designs of the same f1.
MODEL = """
import math

def evaluate(design):
    g = 1 + 9 * ((design["x2"] - 0.3) ** 2 + (design["x3"] - 0.3) ** 2)
    f1 = design["x1"]
    return {"f1": f1, "f2": g * (1 - math.sqrt(f1 / g))}
"""
INTERIOR = study_text(
    "front-screen", python_adapter("interior_zdt1:evaluate", ["x1", "x2", "x3"], ["f1", "f2"]),
    {"x1": 0.5, "x2": 0.5, "x3": 0.5}, outputs={"f1": "minimise", "f2": "minimise"}, pipeline="""\
  - {name: doe, step: doe, samples: 24, seed: 5}
  - {name: rsm, step: surrogate, data: doe, method: rbf}
  - {name: front, step: pareto, surrogate: rsm, objectives: [f1, f2], points: POINTS, verify: POINTS}
  - {name: front_model, step: pareto_model, pareto: front}
  - {name: pick, step: select, pareto_model: front_model, trade: 0.4}
""")


def run_interior(folder, points: int) -> dict:
    (folder / "interior_zdt1.py").write_text(MODEL, encoding="utf-8")
    path = folder / "study.yaml"
    path.write_text(INTERIOR.replace("POINTS", str(points)), encoding="utf-8")
    return run_pipeline(load_study(path), folder / "r", OPTIONS)["steps"]


def test_the_screen_ignores_other_front_simulations_of_the_campaign(tmp_path):
    """Without refinement the step simulates only its verified points: the front is screened against
    those, not against designs simulated under the step's name by something else (here the true
    Pareto designs at the front points' f1, inserted through the campaign, which dominate them all)."""
    from workflows.pipeline import Context

    clean = tmp_path / "clean"
    clean.mkdir()
    reference = run_interior(clean, 7)
    assert all(p["excluded"] is None for p in reference["front"]["points"])
    resumed = tmp_path / "resumed"
    shutil.copytree(clean, resumed)
    pareto_set = np.array([[p["design"]["x1"], 0.3, 0.3] for p in reference["front"]["points"]])
    with Context(load_study(resumed / "study.yaml"), resumed / "r", OPTIONS) as ctx:
        inserted = ctx.evaluate(pareto_set, step="front")
    for rec, p in zip(inserted, reference["front"]["points"], strict=True):   # each dominates its point
        assert rec.outputs["f1"] == p["simulated"]["f1"] and rec.outputs["f2"] < p["simulated"]["f2"] - 1e-6
    reused = run_interior(resumed, 7)       # the front reused, screened again
    np.testing.assert_allclose(figures(reused), figures(reference), rtol=1e-9, atol=1e-12)
    run_interior(resumed, 5)
    again = run_interior(resumed, 7)        # the front computed again
    np.testing.assert_allclose(figures(again), figures(reference), rtol=1e-9, atol=1e-12)
