"""Step options validated by their pydantic models (workflows/steps/step_options.py): one line naming
the file, the key path under ``pipeline.<step>``, what was expected and what was given; the checks
against the study (outputs, variables, earlier steps) come from the validation context."""

from __future__ import annotations

import pytest
from pydantic import ValidationError

from simulators.errors import InputError
from workflows.study import load_study

STUDY = """\
name: options
adapter: {name: analytic, config: {problem: zdt1, dimension: 2}}
variables:
  x1: {bounds: [0, 1]}
  x2: {bounds: [0, 1]}
outputs:
  f1: {sense: minimise}
  f2: {sense: minimise}
pipeline:
  - {name: doe, step: doe, samples: 20, seed: 1}
  - {name: rsm, step: surrogate, data: doe, method: rbf, validation: none}
  - {name: opt, step: optimise, surrogate: rsm, objective: f1, restarts: 0}
  - {name: front, step: pareto, surrogate: rsm, objectives: [f1, f2]}
"""


@pytest.mark.parametrize("entry, key, expected", [
    ("{name: d, step: doe, samples: 5, seed: -1}", "pipeline.d.seed", "a non-negative integer"),
    ("{name: d, step: doe, samples: 5, sed: 1}", "pipeline.d.sed", "one of the keys method, samples"),
    ("{name: d, step: doe}", "pipeline.d.samples", "required key is missing"),
    ("{name: s, step: sensitivity, method: sobol, surrogate: doe}", "pipeline.s.surrogate",
     "an earlier surrogate step (rsm)"),
    ("{name: s, step: sensitivity, method: morris, samples: 8}", "pipeline.s.samples", "morris options"),
    ("{name: m, step: pareto_model, pareto: opt}", "pipeline.m.pareto", "an earlier pareto step (front)"),
    ("{name: r, step: report, contour: {x: x1, y: x9}}", "pipeline.r.contour.y", "variable (x1, x2)"),
    ("{name: r, step: report, formats: [html, pdf]}", "pipeline.r.formats", "html, md, csv, parquet"),
    ("{name: u, step: uncertainty, designs: [baseline, nope]}", "pipeline.u.designs", "(baseline, opt)"),
    ("{name: u, step: uncertainty, designs: [baseline, {mine: {x9: 1}}]}", "pipeline.u.designs.mine.x9",
     "a design variable"),
    ("{name: u, step: uncertainty, percentiles: [5, 50, 95]}", "pipeline.u.percentiles",
     "two increasing percentiles"),
    ("{name: u, step: uncertainty, literal: {}}", "pipeline.u.literal", "a known key"),
])
def test_bad_step_options_name_the_key_and_the_expectation(tmp_path, entry, key, expected):
    path = tmp_path / "study.yaml"
    path.write_text(STUDY + f"  - {entry}\n")
    with pytest.raises(InputError) as error:
        load_study(path)
    text = str(error.value)
    assert "study.yaml" in text and f"{key}:" in text and expected in text and "\n" not in text


def test_valid_options_are_frozen_models_with_the_study_checked(tmp_path):
    path = tmp_path / "study.yaml"
    (tmp_path / "model.yaml").write_text("offset: 0.0\n")   # an uncertainty step needs uncertain: (hostile10)
    study_text = STUDY.replace("dimension: 2}", "dimension: 2, data: model.yaml}").replace(
        "pipeline:\n", "uncertain:\n  s: {parameter: 'data:offset', distribution: uniform, lower: 0, "
        "upper: 1}\npipeline:\n")
    path.write_text(study_text + "  - {name: u, step: uncertainty, designs: [baseline, {mine: {x1: 0.3}}], "
                    "reference: mine}\n  - {name: r, step: report, formats: 'html,md'}\n")
    study = load_study(path)
    u = study.step("u").options
    assert u.designs == ("baseline", "mine") and u.literal == {"mine": {"x1": 0.3}}
    assert study.step("r").options.formats == ("html", "md")
    with pytest.raises(ValidationError):   # frozen
        u.samples = 3
