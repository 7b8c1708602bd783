"""Reading a row's JSON columns twice (an optimise step's refits read the DOE's rows every round):
the remembered parse gives equal, independent dicts, and damaged text is still refused."""

from __future__ import annotations

from pathlib import Path

import pytest

from simulators.errors import InputError
from workflows.campaign_rows import json_column


def test_a_remembered_parse_is_a_fresh_dict_each_time():
    text = '{"fuel_kg": 228.5, "epnl_db": null, "n": 3}'
    first = json_column(Path("."), "k1", "outputs", text, numbers=True)
    first["fuel_kg"] = -1.0
    first["added"] = 2.0
    again = json_column(Path("."), "k2", "outputs", text, numbers=True)
    assert again == {"fuel_kg": 228.5, "epnl_db": None, "n": 3}
    assert again is not first


@pytest.mark.parametrize("text", ['{"a": "x"}', '[1, 2]', '{"a": true}', "not json", "7"])
def test_damaged_text_is_refused_every_time(text):
    for _ in range(2):  # the second read comes from the remembered parse
        with pytest.raises(InputError, match="outputs"):
            json_column(Path("."), "k", "outputs", text, numbers=True)


def test_inputs_may_hold_nested_values_and_are_parsed_anew():
    text = '{"mission": {"waypoints": [1, 2]}, "x": "a"}'
    first = json_column(Path("."), "k", "inputs", text, numbers=False)
    first["mission"]["waypoints"].append(3)
    assert json_column(Path("."), "k", "inputs", text, numbers=False)["mission"]["waypoints"] == [1, 2]
