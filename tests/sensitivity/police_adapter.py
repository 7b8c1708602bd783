"""The police mission adapter the data-file parameter tests share (Bo105, the police mission of
``studies/``, coarse time steps, no decks): checked and set up, as a worker would have it."""

from __future__ import annotations

from pathlib import Path
from typing import Any

from simulators.rotorcraft.mission_adapter import MissionAdapter

STUDIES = Path(__file__).resolve().parents[2] / "studies"


def police_adapter(**config: Any) -> MissionAdapter:
    """The adapter of the shipped Bo105 police mission, with ``config`` keys added (e.g. ``noise``)."""
    full = {"aircraft": "aircraft/bo105.yaml", "mission": "missions/police.yaml", **config,
            "numerics": {"time_step_s": 10, "dynamic_time_step_s": 2, "decks": False}}
    adapter = MissionAdapter(full, base_dir=STUDIES, source="test")
    adapter.check()
    adapter.setup()
    return adapter
