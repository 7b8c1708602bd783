"""The same study file and seeds give the same optima, front and selection, to 1e-9 relative, with
``--jobs 1`` and ``--jobs 2``, on the joblib and the dask backend, and from a clean campaign or a
resumed one (the DOE run first with ``until: doe``, the searches later)."""

from __future__ import annotations

import textwrap

import numpy as np
import pytest

from tests.study_texts import two_objective_study
from workflows.pipeline import RunOptions, run_pipeline
from workflows.study import load_study

STUDY = two_objective_study('zdt-reproducible', """\
  - {name: doe, step: doe, samples: 24, seed: 5}
  - {name: rsm, step: surrogate, data: doe, method: rbf}
  - {name: f2_opt, step: optimise, surrogate: rsm, objective: f2, restarts: 1,
     refine: {budget: 4, polish_budget: 4}}
  - {name: front, step: pareto, surrogate: rsm, objectives: [f1, f2], points: 7, verify: 7,
     refine: {budget: 7, per_round: all}}
  - {name: front_model, step: pareto_model, pareto: front}
  - {name: pick, step: select, pareto_model: front_model, trade: 0.4}
""")


def figures(summary) -> np.ndarray:
    """Every number the designer reads: the optimum, the front's points, the selection."""
    s = summary["steps"]
    values = [*s["f2_opt"]["design"].values(), *s["f2_opt"]["simulated"].values()]
    for p in s["front"]["points"]:
        values += [*p["design"].values(), *(p.get("simulated") or {}).values()]
    values += [*s["pick"]["design"].values(), *s["pick"]["simulated"].values()]
    return np.array(values, dtype=float)


def run(tmp_path, name, options: RunOptions, resumed: bool = False):
    folder = tmp_path / name
    folder.mkdir()
    path = folder / "study.yaml"
    path.write_text(textwrap.dedent(STUDY), encoding="utf-8")
    if resumed:
        run_pipeline(load_study(path), folder / "r", RunOptions(jobs=options.jobs, quiet=True,
                                                                progress=False, until="doe"))
    return figures(run_pipeline(load_study(path), folder / "r", options))


@pytest.fixture(scope="module")
def reference(tmp_path_factory):
    return run(tmp_path_factory.mktemp("ref"), "serial", RunOptions(jobs=1, quiet=True, progress=False))


def test_two_jobs_and_resumed_campaign_give_the_same_figures(reference, tmp_path):
    two = run(tmp_path, "two", RunOptions(jobs=2, quiet=True, progress=False))
    np.testing.assert_allclose(two, reference, rtol=1e-9, atol=1e-12)
    resumed = run(tmp_path, "resumed", RunOptions(jobs=1, quiet=True, progress=False), resumed=True)
    np.testing.assert_allclose(resumed, reference, rtol=1e-9, atol=1e-12)


@pytest.mark.timeout(240)
def test_dask_backend_gives_the_same_figures(reference, tmp_path):
    from workflows.evaluator import local_cluster  # dask[distributed] is a test dependency

    with local_cluster(2) as cluster:
        backend = cluster.scheduler_address          # tcp://127.0.0.1:PORT (RunOptions.backend)
        on_dask = run(tmp_path, "dask", RunOptions(jobs=2, backend=backend, quiet=True, progress=False))
    np.testing.assert_allclose(on_dask, reference, rtol=1e-9, atol=1e-12)
