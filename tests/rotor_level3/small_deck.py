"""The small level-1 deck grid of the level-3 deck tests: three thrust coefficients about ``mass_kg``'s
at the deck's reference altitude, ``mu`` as given, three inflow ratios, two tip Mach numbers."""

from __future__ import annotations

import numpy as np

from simulators.rotorcraft.atmosphere import isa
from simulators.rotorcraft.rotor.level1 import rotor_deck as level1_deck
from simulators.rotorcraft.units import G0_M_S2

ALTITUDE_M = level1_deck.REFERENCE_ALTITUDE_M   # the deck's density: nodes are physical conditions here


def small_axes(aircraft, mass_kg: float, mu: np.ndarray) -> dict[str, np.ndarray]:
    """Deck axes (cw, mu, lc, mtip) of the small grid for ``aircraft`` at ``mass_kg``."""
    mr = aircraft.main_rotor
    vt = mr.tip_speed_m_s
    atm = isa(ALTITUDE_M)
    cw = mass_kg * G0_M_S2 / (float(atm.density_kg_m3) * mr.area_m2 * vt * vt)
    mtip = vt / float(atm.speed_of_sound_m_s)
    return {"cw": np.array([0.8, 1.0, 1.2]) * cw, "mu": np.asarray(mu, dtype=float),
            "lc": np.array([-0.01, 0.0, 0.01]), "mtip": np.array([0.97, 1.0]) * mtip}
