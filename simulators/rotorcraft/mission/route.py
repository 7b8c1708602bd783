"""Horizontal route geometry: straight legs and circular arcs on the ellipsoid, sampled by distance.

A route is a chain of primitives (``Line``: a leg leaving a point on an azimuth; ``Arc``: a coordinated turn
or an orbit about a centre). Turns at waypoints are fly-over turns (the aircraft passes over the waypoint,
turns at a constant radius, then flies direct to the next point along the tangent), the heading at the
end of the turn being set exactly onto the new leg: the "fine tuning of the orientation" of the thesis
(Goulos 2012, section 6.3.5). Turn radius: ``R = V / omega`` for a constant turn rate, or
``R = V^2 / (g tan(phi))`` with bank ``phi`` = heading change, at most ``max_bank`` (section 7.2.1).
Orbits (loiters) are joined along the tangent from the previous point.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from simulators.rotorcraft.mission.geodesy import Geodesy
from simulators.rotorcraft.mission.mission_file import Point, TurnLaw
from simulators.rotorcraft.units import G0_M_S2


@dataclass(frozen=True)
class Line:
    """Leg from (lat, lon) leaving on ``azimuth_deg``, ``length_m`` long."""

    lat_deg: float
    lon_deg: float
    azimuth_deg: float
    length_m: float

    def sample(self, geo: Geodesy, s: np.ndarray):
        lat, lon, az = geo.line(self.lat_deg, self.lon_deg, self.azimuth_deg, s)
        return lat, lon, az, np.zeros_like(s)

    def end(self, geo: Geodesy) -> tuple[Point, float]:
        lat, lon, az, _ = self.sample(geo, np.array([self.length_m]))
        return Point(float(lat[0]), float(lon[0])), float(az[0])


@dataclass(frozen=True)
class Arc:
    """Circular arc about (lat, lon) of ``radius_m``, starting at bearing ``theta0_deg`` from the centre,
    sweeping ``sweep_deg`` (> 0 clockwise = right turn, < 0 counter-clockwise)."""

    lat_deg: float
    lon_deg: float
    radius_m: float
    theta0_deg: float
    sweep_deg: float

    @property
    def length_m(self) -> float:
        return abs(np.radians(self.sweep_deg)) * self.radius_m

    @property
    def sign(self) -> float:
        return 1.0 if self.sweep_deg >= 0.0 else -1.0

    def sample(self, geo: Geodesy, s: np.ndarray):
        theta = np.radians(self.theta0_deg) + self.sign * np.asarray(s) / self.radius_m
        lat, lon = geo.offset(self.lat_deg, self.lon_deg, self.radius_m * np.sin(theta),
                              self.radius_m * np.cos(theta))
        heading = np.degrees(theta) + 90.0 * self.sign
        return lat, lon, heading % 360.0, np.full_like(np.asarray(s, dtype=float), self.sign / self.radius_m)

    def end(self, geo: Geodesy) -> tuple[Point, float]:
        lat, lon, hdg, _ = self.sample(geo, np.array([self.length_m]))
        return Point(float(lat[0]), float(lon[0])), float(hdg[0])


class Route:
    """A chain of primitives with cumulative distance; ``sample(s)`` -> lat, lon, track (deg), curvature
    (1/m, > 0 turning right), vectorised over ``s``."""

    def __init__(self, geo: Geodesy, primitives: list, marks: dict[str, float] | None = None) -> None:
        self.geo = geo
        self.primitives = [p for p in primitives if p.length_m > 1e-6]
        self.starts = np.concatenate([[0.0], np.cumsum([p.length_m for p in self.primitives])])
        self.marks = dict(marks or {})  # name -> distance along the route (e.g. waypoint positions)

    @property
    def length_m(self) -> float:
        return float(self.starts[-1])

    def sample(self, s: np.ndarray):
        s = np.clip(np.asarray(s, dtype=float), 0.0, self.length_m)
        out = [np.empty_like(s) for _ in range(4)]
        if not self.primitives:
            raise ValueError("sampling an empty route")
        index = np.clip(np.searchsorted(self.starts, s, side="right") - 1, 0, len(self.primitives) - 1)
        for i, prim in enumerate(self.primitives):
            mask = index == i
            if np.any(mask):
                for arr, val in zip(out, prim.sample(self.geo, s[mask] - self.starts[i]), strict=True):
                    arr[mask] = val
        return tuple(out)


def turn_radius_m(airspeed_m_s: float, heading_change_deg: float, law: TurnLaw) -> float:
    """Radius of a coordinated turn (thesis 6.3.5: constant rate; 7.2.1: bank = heading change <= 30 deg)."""
    v = max(airspeed_m_s, 1.0)
    if law.law == "rate":
        return v / np.radians(law.rate_deg_s)
    bank = np.radians(min(max(abs(heading_change_deg), 1.0), law.max_bank_deg))
    return v * v / (G0_M_S2 * np.tan(bank))


def _wrap(angle_deg: float) -> float:
    return (angle_deg + 180.0) % 360.0 - 180.0


def flyover_turn(geo: Geodesy, at: Point, heading_deg: float, target: Point, airspeed_m_s: float,
                 law: TurnLaw) -> Arc | None:
    """The fly-over turn at ``at`` from ``heading_deg`` onto the tangent towards ``target``; None if the
    heading change is below 0.01 deg."""
    dist, bearing, _ = geo.inverse(at.lat_deg, at.lon_deg, target.lat_deg, target.lon_deg)
    change = _wrap(bearing - heading_deg)
    if abs(change) < 1e-2 or dist < 1e-3:
        return None
    sign = 1.0 if change > 0 else -1.0
    tx, ty = dist * np.sin(np.radians(bearing)), dist * np.cos(np.radians(bearing))
    radius = turn_radius_m(airspeed_m_s, change, law)
    arc = None
    for _ in range(4):   # the bank law's radius depends on the heading change the geometry gives
        h = np.radians(heading_deg + 90.0 * sign)
        cx, cy = radius * np.sin(h), radius * np.cos(h)      # turn centre, local frame at ``at``
        d = np.hypot(tx - cx, ty - cy)
        if d <= radius * 1.0001:
            radius = 0.45 * d / 1.0001 if d > 0 else radius
            continue
        b_t = np.degrees(np.arctan2(tx - cx, ty - cy))
        alpha = np.degrees(np.arccos(radius / d))
        theta_x = b_t - sign * alpha                        # tangent point bearing from the centre
        theta_w = (heading_deg - 90.0 * sign) % 360.0       # bearing of ``at`` from the centre
        sweep = ((theta_x - theta_w) * sign) % 360.0
        clat, clon = geo.offset(at.lat_deg, at.lon_deg, cx, cy)
        arc = Arc(float(clat), float(clon), float(radius), theta_w, sign * sweep)
        new_radius = turn_radius_m(airspeed_m_s, sweep, law)
        if abs(new_radius - radius) < 1e-3 * radius:
            break
        radius = new_radius
    return arc


# 1 mm: far above the geodesy's rounding (~1e-9 m), far below any position that matters in a mission
ON_ORBIT_TOLERANCE_M = 1e-3


def orbit_join(geo: Geodesy, frm: Point, centre: Point, radius_m: float,
               clockwise: bool) -> tuple[Point, float]:
    """Point where the tangent from ``frm`` joins the orbit (and its bearing from the centre, deg).

    From outside, the tangent point is at bearing b +- arccos(r / d) from the centre. A point on the
    circle (within ``ON_ORBIT_TOLERANCE_M``) joins where it is: arccos(r / d) has an infinite slope at
    d = r, so the rounding of a transit that ends on the orbit (|d - r| ~ 1e-9 m) would otherwise turn
    the orbit's start by ~1e-6 rad and move the mission's later legs by ~1e-4 m."""
    ex, ey = geo.local_xy(centre.lat_deg, centre.lon_deg, frm.lat_deg, frm.lon_deg)
    d = float(np.hypot(ex, ey))
    if d <= radius_m + ON_ORBIT_TOLERANCE_M:   # inside or on the orbit: join at the nearest point
        theta = float(np.degrees(np.arctan2(ex, ey))) if d > 0 else 0.0
    else:
        b = float(np.degrees(np.arctan2(ex, ey)))
        alpha = float(np.degrees(np.arccos(radius_m / d)))
        theta = b + alpha if clockwise else b - alpha
    lat, lon = geo.offset(centre.lat_deg, centre.lon_deg, radius_m * np.sin(np.radians(theta)),
                          radius_m * np.cos(np.radians(theta)))
    return Point(float(lat), float(lon)), theta % 360.0


def build_route(geo: Geodesy, start: Point, heading_deg: float | None,
                vertices: list[tuple[Point, float, str]],
                law: TurnLaw, orbit: tuple[Point, float, bool] | None = None) -> tuple[Route, float | None]:
    """Route from ``start`` through ``vertices`` [(point, turn airspeed, mark name)], each reached by a
    fly-over turn then a straight leg; ``orbit`` (centre, radius, clockwise) makes the last leg the
    tangent joining that orbit. Returns the route and the heading at its end (None if it has no length)."""
    prims: list = []
    marks: dict[str, float] = {}
    here, hdg = start, heading_deg
    targets = list(vertices)
    if orbit is not None:
        targets.append((orbit[0], targets[-1][1] if targets else 0.0, "__orbit__"))
    for k, (point, speed, name) in enumerate(targets):
        is_orbit = orbit is not None and k == len(targets) - 1
        target = orbit_join(geo, here, orbit[0], orbit[1], orbit[2])[0] if is_orbit else point
        arc = None
        for _ in range(3 if is_orbit else 1):
            arc = flyover_turn(geo, here, hdg, target, speed, law) if hdg is not None else None
            leg_start = arc.end(geo)[0] if arc is not None else here
            if is_orbit:
                target = orbit_join(geo, leg_start, orbit[0], orbit[1], orbit[2])[0]
        if arc is not None:
            prims.append(arc)
        dist, az, _ = geo.inverse(leg_start.lat_deg, leg_start.lon_deg, target.lat_deg, target.lon_deg)
        if dist > 1e-3:
            line = Line(leg_start.lat_deg, leg_start.lon_deg, az, dist)
            prims.append(line)
            hdg = line.end(geo)[1]
        here = target
        marks[name] = float(sum(p.length_m for p in prims))
    route = Route(geo, prims, marks)
    return route, hdg
