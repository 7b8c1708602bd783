"""A short straight hop (take-off, one cruise leg north, landing) as a mission file's text: the small
mission of the level-3 deck tests and benchmarks."""

from __future__ import annotations

import os
import tempfile
from pathlib import Path


def hop_mission(airspeed_kt: float, altitude_ft: float, north_deg: float, *, payload_kg: float = 0.0,
                name: str = "hop") -> str:
    """Take-off at ``airspeed_kt`` (at most 60 kt), a cruise at ``airspeed_kt`` and ``altitude_ft``
    ``north_deg`` of latitude north of the origin, a landing at 30 kt (40 kt after a faster cruise)."""
    return f"""name: {name}
description: a short hop at {airspeed_kt:g} kt
origin: {{lat_deg: 59.2960, lon_deg: 18.4420, elevation_m: 0}}
payload_kg: {payload_kg:g}
fuel: {{initial_guess_kg: 0, reserve_kg: 0, tolerance: 1.0e-4}}
atmosphere: {{isa_dev_K: 0}}
turns: {{law: bank, max_bank_deg: 30}}
elements:
  - {{id: takeoff, mte: take-off, airspeed_kt: {min(airspeed_kt, 60.0):g}, altitude_ft: {altitude_ft:g}}}
  - {{id: cruise1, mte: cruise, airspeed_kt: {airspeed_kt:g}, altitude_ft: {altitude_ft:g},
     waypoints: [{{lat_deg: {59.2960 + north_deg:.4f}, lon_deg: 18.4420}}]}}
  - {{id: land, mte: landing, airspeed_kt: {30 if airspeed_kt <= 40 else 40}}}
"""


def reduced_level3_folder(nodes: int, prefix: str, mission: str) -> Path:
    """A fresh folder holding ``hop.yaml`` (``mission``), with the level-3 correction grid reduced to
    ``nodes`` advance ratios and a deck cache of its own unless ROTORSTUDY_CACHE_DIR is set (benchmarks)."""
    os.environ.setdefault("ROTORSTUDY_CACHE_DIR", tempfile.mkdtemp(prefix="rotorstudy-cache-"))
    from simulators.rotorcraft.rotor.level3 import performance_deck

    performance_deck.CORRECTION_NODES = {"cw": 1, "mu": nodes, "lc": 1, "mtip": 1}
    folder = Path(tempfile.mkdtemp(prefix=prefix))
    (folder / "hop.yaml").write_text(mission)
    return folder
