"""Continuation of a level-3 free-flight trim from a converged neighbour (issue 13: the thesis
configuration's mu = 0.36 deck node in retreating-blade stall). Newton from level 1's trim and level 1's
Jacobian can leave the basin of a Leishman-Beddoes trim in stall (measured: the Bo105-like node at mu 0.36,
C_W / sigma 0.098, wanders to 15.6-17.7 deg of collective and stops at a residual of 1e-2 of the weight,
while the trim at 14.0 deg exists); stepping the flight condition from a converged neighbour, each step
started from the previous trim and its periodic march (``trim_physical``'s ``start`` and ``march_from``),
stays in it (natural-parameter continuation: Allgower & Georg, *Introduction to Numerical Continuation
Methods*, SIAM 2003, ch. 1). Every step is a full trim (same residual and periodicity tests), so a
continued trim is accepted on the same terms as a direct one.
"""

from __future__ import annotations

import dataclasses

import numpy as np

from simulators.rotorcraft.aircraft import Aircraft

from .aircraft_rotor import AircraftRotor
from .free_flight_trim import FreeFlightSolution, TrimError, trim_physical

#: the largest step of the advance ratio (airspeed / tip speed) between continuation trims (0.03 steps
#: from mu 0.30 reach the mu 0.36 node above, measured)
MAX_ADVANCE_RATIO_STEP = 0.04


def blend(c_from, c_to, fraction: float):
    """The physical condition ``(1 - fraction) c_from + fraction c_to`` (level 1's one-point condition;
    no per-condition fuselage inflow)."""
    fields = {}
    for f in dataclasses.fields(c_to):
        a, b = getattr(c_from, f.name), getattr(c_to, f.name)
        if a is None or b is None:
            if a is not None or b is not None:
                raise ValueError(f"cannot blend conditions with and without {f.name}")
            fields[f.name] = None
            continue
        fields[f.name] = (1.0 - fraction) * np.asarray(a, dtype=float) + fraction * np.asarray(b, dtype=float)
    return type(c_to)(**fields)


def continued_trim(aircraft: Aircraft, rotor: AircraftRotor, c_from, solution: FreeFlightSolution,
                   c_to) -> FreeFlightSolution:
    """The trim at ``c_to`` reached from the converged ``solution`` at ``c_from`` in equal steps of the
    condition, none longer than ``MAX_ADVANCE_RATIO_STEP`` in advance ratio; raises :class:`TrimError`
    naming the step that failed."""
    dmu = abs(float(c_to.airspeed[0]) - float(c_from.airspeed[0])) / aircraft.main_rotor.tip_speed_m_s
    steps = max(1, int(np.ceil(dmu / MAX_ADVANCE_RATIO_STEP - 1e-9)))
    sol = solution
    for k in range(1, steps + 1):
        c = blend(c_from, c_to, k / steps)
        try:
            sol = trim_physical(aircraft, rotor.model, c, rotor.grid, steps_per_rev=rotor.steps_per_rev,
                                start=sol.x, march_from=sol.evaluation)
        except TrimError as error:
            raise TrimError(f"continuation from {float(c_from.airspeed[0]):.1f} m/s failed at step "
                            f"{k}/{steps} ({float(c.airspeed[0]):.1f} m/s): {error}") from error
    return sol
