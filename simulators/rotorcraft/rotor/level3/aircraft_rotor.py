"""The level-3 rotor model of an aircraft file (``rotor_model: level3``, options ``rotor_level3``):
blade stations on level 1's quadrature (:func:`simulators.rotorcraft.rotor.level1.blade_element.rotor_grid`),
quasi-steady level-1 sections, and either the rigid level-1 flap mode (``flap_modes: 0``) or the lowest
chapter-3 elastic flap modes of the file's ``blade_structure`` (:mod:`simulators.rotorcraft.modal`) with
their root moments and the modal-curvature moment coefficients (:mod:`.bending_moments`). With the
fuselage interference on, the grid carries the panel model's inflow at the stations (the march adds it,
:mod:`.free_flight_inflow`).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from simulators.errors import InputError
from simulators.rotorcraft.aircraft import Aircraft
from simulators.rotorcraft.rotor.level1.aircraft_grid import aircraft_grid
from simulators.rotorcraft.rotor.level1.blade_element import RotorGrid

from .flap_modes import elastic_flap_modes, rigid_flap_mode
from .rotor_march import RotorModel, rotor_model


@dataclass(frozen=True, eq=False)
class AircraftRotor:
    """The model, its level-1 grid, and for elastic modes the modal solution and blade structure."""

    model: RotorModel
    grid: RotorGrid
    steps_per_rev: int
    modal_solution: object = None
    blade: object = None


def aircraft_rotor(aircraft: Aircraft) -> AircraftRotor:
    opts = aircraft.rotor_level3
    mr = aircraft.main_rotor
    grid = aircraft_grid(aircraft, n_radial=opts.radial_stations, n_azimuth=opts.steps_per_rev)
    if opts.flap_modes == 0:
        modes, solution, blade = rigid_flap_mode(mr, grid.r), None, None
    else:
        from simulators.rotorcraft.modal import blade_modes, load_blade

        blade = load_blade(aircraft.source_file)
        solution = blade_modes(blade, rotor_speed_rad_s=mr.omega_rad_s, n_modes=opts.flap_modes)["flap"]
        if solution.frequencies_rad_s.size < opts.flap_modes or not np.all(
                np.isfinite(solution.frequencies_rad_s)):
            raise InputError(aircraft.source_file, "rotor_level3.flap_modes",
                             f"at most {solution.frequencies_rad_s.size} (modes solved)", got=opts.flap_modes)
        modes = elastic_flap_modes(solution, mr, grid.r, opts.flap_modes, file=str(aircraft.source_file),
                                   blade=blade)
    model = rotor_model(mr, modes, grid.r, grid.weight, grid.lifting)
    return AircraftRotor(model, grid, opts.steps_per_rev, solution, blade)
