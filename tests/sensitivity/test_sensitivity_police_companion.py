"""studies/police-robustness.yaml is studies/police.yaml plus the sensitivity and uncertainty steps:
same name (so the same results folder), adapter, variables, outputs and the police pipeline's steps in
order, so `study run` of it reuses the police campaign and artifacts and adds only its own steps."""

from __future__ import annotations

from pathlib import Path

import yaml

STUDIES = Path(__file__).resolve().parents[2] / "studies"


def test_companion_study_repeats_the_police_study_and_adds_only_its_steps():
    police = yaml.safe_load((STUDIES / "police.yaml").read_text())
    companion = yaml.safe_load((STUDIES / "police-robustness.yaml").read_text())
    for key in ("name", "adapter", "variables", "outputs"):
        assert companion[key] == police[key], key
    own = [s for s in police["pipeline"] if s["step"] != "report"]
    added = [s for s in companion["pipeline"] if s not in police["pipeline"]]
    assert [s for s in companion["pipeline"] if s in own] == own
    assert {s["step"] for s in added} == {"sensitivity", "uncertainty"}
    assert companion["pipeline"][-1] == next(s for s in police["pipeline"] if s["step"] == "report")
    assert set(companion) - set(police) == {"uncertain"}
