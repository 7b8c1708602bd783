"""Careless option values that `study validate` once accepted (found by a hostile-input pass): each is
refused by the optimise/pareto/select option models with the usual one-line error, exit 2."""

from __future__ import annotations

import pytest

from tests.study_texts import analytic_adapter, study_text
from workflows.cli import main

DIMENSIONLESS = '{units: "-", sense: minimise}'
STUDY = study_text("option-defects", analytic_adapter("zdt1", 3), dict.fromkeys(["x1", "x2", "x3"]),
                   outputs={"f1": DIMENSIONLESS, "f2": DIMENSIONLESS}, pipeline="""\
  - {name: doe, step: doe, method: lhs, samples: 10, seed: 1}
  - {name: rsm, step: surrogate, data: doe, method: rbf}
  - {name: f2_opt, step: optimise, surrogate: rsm, objective: f2}
  - {name: front, step: pareto, surrogate: rsm, objectives: [f1, f2], points: 5, verify: 2}
  - {name: front_model, step: pareto_model, pareto: front}
  - {name: pick, step: select, pareto_model: front_model, trade: 0.4}
""")

DEFECTS = [
    # a tie-break listing one output twice (the second ranks nothing)
    ("tie_break with a duplicate", "objective: f2}", "objective: f2, tie_break: [f1, f1]}"),
    # a refinement budget of a billion simulations (doe samples are capped; budgets are not)
    ("optimise refine budget 1e9", "objective: f2}", "objective: f2, refine: {budget: 1000000000}}"),
    ("pareto refine budget 1e9", "verify: 2}", "verify: 2, refine: {budget: 1000000000}}"),
    # a key that says percent given an absolute value in kg: taken as 5 % without a word
    ("accept_f1_increase_pct of 5kg", "trade: 0.4}", "accept_f1_increase_pct: 5kg}"),
    # a unit that is not the objective's (f1 is dimensionless): the unit text is dropped, 5 is kept
    ("accept_increase in the wrong unit", "trade: 0.4}", "accept_increase: {f1: 5kg}}"),
]


@pytest.mark.parametrize("label, old, new", DEFECTS, ids=[d[0] for d in DEFECTS])
def test_careless_option_is_refused(label, old, new, tmp_path, capsys):
    assert old in STUDY
    path = tmp_path / "study.yaml"
    path.write_text(STUDY.replace(old, new, 1))
    code = main(["validate", str(path)])
    err = capsys.readouterr().err.strip().splitlines()
    assert code == 2 and len(err) == 1 and ": error: " in err[0], (label, code, err)


def test_the_study_above_is_valid(tmp_path, capsys):
    """The expected failures above fail because of their one change, not a broken study."""
    path = tmp_path / "study.yaml"
    path.write_text(STUDY)
    assert main(["validate", str(path)]) == 0, capsys.readouterr().err


@pytest.mark.parametrize("value, key_unit, expected", [
    ("5kg", None, (5.0, False)), ("5KG", None, (5.0, False)), (5, "kg", (5.0, False)),
    ("3%", None, (3.0, True)), (3, "pct", (3.0, True)), ("3 %", "pct", (3.0, True)),
    ("5lb", None, None), ("5dB", None, None), ("5kg", "pct", None), ("5%", "kg", None), (5, "lb", None),
])
def test_an_increase_in_a_unit_not_the_objectives_is_refused(value, key_unit, expected):
    """The unit of an accepted increase is % or the objective's own (the suffix of ``fuel_kg``), as
    `study select --accept-fuel-increase 5lb` and the step's options read it: never dropped."""
    from simulators.errors import InputError
    from workflows.steps.select_options import parse_increase

    if expected is None:
        with pytest.raises(InputError):
            parse_increase(value, None, "accept_fuel_increase", objective="fuel_kg", key_unit=key_unit)
    else:
        assert parse_increase(value, None, "k", objective="fuel_kg", key_unit=key_unit) == expected


def test_a_plain_number_is_the_only_absolute_increase_of_an_output_without_a_unit():
    from simulators.errors import InputError
    from workflows.steps.select_options import parse_increase

    assert parse_increase("0.2", None, "k", objective="f1") == (0.2, False)
    with pytest.raises(InputError):
        parse_increase("0.2kg", None, "k", objective="f1")
