"""Noise-source database of an aircraft with changed data-file parameters (uncertainty studies),
interpolated in those parameters between databases at fixed nodes.

An ``uncertainty`` step samples, e.g., the fuselage flat-plate area: every sample row is another
aircraft, and its source database (a trim and the rotors' radiation on the whole flight-condition grid,
about 45 s CPU for the Bo105) would be rebuilt per row. Parameters the database does not depend on
never rebuild it (:mod:`simulators.rotorcraft.noise.source_inputs`). For a parameter it does depend on,
with file value p0, the databases are built at the nodes p0 (1 + k s), k integer (``s``: the relative
``step``, the adapter's ``numerics.source_parameter_step``), cached like any database, and the one at p
is the linear (for several parameters, multilinear) interpolation of the band levels, thrust and thrust
slopes between the nodes that bracket p. A sample of any size over [1.0, 1.4] m^2 of a 1.2 m^2 file
value then costs the five databases at 0.96 ... 1.44 m^2 with s = 0.1. The interpolation error, measured
against databases built at the parameter, is in docs/sensitivity.md. ``step`` 0 (or a file value 0, or
more than :data:`MAX_PARAMETERS` such parameters at once) builds the database at p itself, and so does
a parameter one of whose bracketing nodes the data file's loader refuses (a node beyond the key's schema
range, e.g. 1.164 for a tip-loss factor 0.97 at 0.99 with s = 0.2: the range is [0.85, 1]): that
parameter is then not interpolated (exact, at the cost of one more database).
"""

from __future__ import annotations

import itertools
import math
from collections.abc import Callable, Mapping

import numpy as np

from simulators.errors import InputError
from simulators.rotorcraft.noise.hemisphere import HemisphereDatabase
from simulators.rotorcraft.noise.source_inputs import source_aircraft

#: most parameters interpolated at once (2^n node databases per cell)
MAX_PARAMETERS = 3
_BLENDED = ("spl_db", "thrust_N", "thrust_slope_db")


def nodes(p0: float, p: float, step: float) -> tuple[tuple[float, float], ...]:
    """(node value, weight) of the linear interpolation at ``p`` on the nodes p0 (1 + k step)."""
    h = step * abs(p0)
    if not h > 0:
        return ((p, 1.0),)
    k = math.floor((p - p0) / h + 1e-9)
    low = p0 + k * h
    w = (p - low) / h
    if w <= 1e-9:
        return ((low, 1.0),)
    return ((low, 1.0 - w), (p0 + (k + 1) * h, w))


def _loadable_nodes(aircraft_at: Callable[[Mapping[str, float]], object], values: Mapping[str, float],
                    key: str, axis: tuple[tuple[float, float], ...]) -> tuple[tuple[float, float], ...]:
    """``axis`` if the loader accepts the aircraft at each of its nodes, else the value itself."""
    for node, _ in axis:
        try:
            aircraft_at({**values, key: node})
        except InputError:
            return ((values[key], 1.0),)
    return axis


def interpolated_database(aircraft_at: Callable[[Mapping[str, float]], object],
                          file_values: Mapping[str, float], values: Mapping[str, float],
                          database: Callable[[object], HemisphereDatabase], step: float
                          ) -> HemisphereDatabase:
    """The source database at the parameter ``values`` {key path: value}, interpolated between node
    databases (``file_values``: the same keys' values in the file; ``aircraft_at(values)``: the aircraft
    with those values; ``database(aircraft)``: its cached source database)."""
    here = source_aircraft(aircraft_at(values)).definition()
    relevant = [k for k in values if values[k] != file_values[k]
                and source_aircraft(aircraft_at({**values, k: file_values[k]})).definition() != here]
    if not relevant or not step > 0 or len(relevant) > MAX_PARAMETERS:
        return database(aircraft_at(values))
    axes = [_loadable_nodes(aircraft_at, values, k, nodes(file_values[k], values[k], step)) for k in relevant]
    blended = [k for k, axis in zip(relevant, axes, strict=True) if len(axis) > 1]
    if not blended:
        return database(aircraft_at(values))
    total: dict[str, np.ndarray] = {}
    first = None
    for corner in itertools.product(*axes):
        weight = math.prod(w for _, w in corner)
        db = database(aircraft_at({**values, **{k: v for k, (v, _) in zip(relevant, corner, strict=True)}}))
        first = first or db
        arrays = db.to_arrays()
        for key in _BLENDED:
            total[key] = total.get(key, 0.0) + weight * np.asarray(arrays[key], dtype=float)
    arrays = {**first.to_arrays(), **total,
              "source": np.array(f"{first.source} (interpolated in {', '.join(blended)})")}
    return HemisphereDatabase.from_arrays(arrays)
