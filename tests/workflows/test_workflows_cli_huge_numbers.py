"""Huge numbers on the command line: `study trim --mass-kg 1e308` used to trim (overflow warnings on
stderr, a negative rotor thrust printed as a result, exit 0); a mass far above the aircraft's MTOW is
now bad input (one line, exit 2), while a mass just above MTOW is still trimmed and reported
infeasible with its reason."""

from __future__ import annotations

import json
from pathlib import Path

import pytest

from tests.one_line_errors import assert_one_line_error
from workflows.cli import main

BO105 = Path(__file__).resolve().parents[2] / "studies" / "aircraft" / "bo105.yaml"
MTOW_KG = 2500.0     # Bo105 (studies/aircraft/bo105.yaml mass.mtow_kg)


@pytest.mark.parametrize("mass", ["1e308", "1e6", str(10 * MTOW_KG + 1)])
def test_a_mass_far_above_mtow_is_bad_input(mass, capsys):
    code = main(["trim", str(BO105), "--mass-kg", mass, "--airspeed-kt", "80"])
    assert_one_line_error(capsys, code, "--mass-kg", "MTOW", "25000 kg")


def test_a_mass_above_mtow_is_still_trimmed_and_infeasible(capsys):
    code = main(["trim", str(BO105), "--mass-kg", str(MTOW_KG + 100), "--airspeed-kt", "80", "--json"])
    captured = capsys.readouterr()
    point = json.loads(captured.out)
    assert code == 0 and not point["feasible"] and "MTOW" in point["reason"], captured.err
    assert captured.err == ""                                  # no overflow warnings
