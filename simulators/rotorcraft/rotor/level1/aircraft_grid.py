"""The level-1 blade-element grid of an aircraft: :func:`~.blade_element.rotor_grid` and, with the
fuselage interference switched on (``Aircraft.fuselage_interference``), the panel model's inflow at
its elements (:class:`simulators.rotorcraft.fuselage.level1.Level1Interference`; Goulos 2012 sec.
5.2.2), built once per geometry and grid size.
"""

from __future__ import annotations

import dataclasses
from functools import lru_cache

from simulators.rotorcraft.aircraft import Aircraft, MainRotor
from simulators.rotorcraft.fuselage.config import FuselageGeometry
from simulators.rotorcraft.rotor.level1.blade_element import RotorGrid, rotor_grid


def aircraft_grid(aircraft: Aircraft, n_radial: int = 8, n_azimuth: int = 12) -> RotorGrid:
    """The grid the trims of ``aircraft`` use (level 1's default size unless given)."""
    if not aircraft.fuselage_interference or aircraft.fuselage_geometry is None:
        return rotor_grid(aircraft.main_rotor, n_radial=n_radial, n_azimuth=n_azimuth)
    return _with_fuselage(aircraft.main_rotor, aircraft.fuselage_geometry, n_radial, n_azimuth)


@lru_cache(maxsize=8)
def _with_fuselage(rotor: MainRotor, geometry: FuselageGeometry, n_radial: int, n_azimuth: int) -> RotorGrid:
    from simulators.rotorcraft.fuselage.level1 import Level1Interference

    grid = rotor_grid(rotor, n_radial=n_radial, n_azimuth=n_azimuth)
    return dataclasses.replace(grid, fuselage=Level1Interference(geometry, grid.r, grid.psi))
