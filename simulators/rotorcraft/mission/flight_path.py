"""March a mission's task elements into time steps: per-step flight conditions along a 3-D WGS84 path.

Thesis (Goulos 2012), section 6.2.3 and 7.2.4: each MTE is broken into segments of a static time step
``dt`` (5 s) in trimmed flight, and of a finer dynamic step for take-off and landing; the aircraft is in
trim during each segment. Here every segment (step) carries the conditions at its mid-time (midpoint
rule: second-order accurate integration of fuel and position), and the last step of each piece is
shortened so that every element ends exactly where its parameters say (altitude, waypoint, number of
turns). The ground track is planned first (``route.py``: legs, fly-over turns, orbits); along a transit
to a fixed point (a landing site, an orbit, a search datum, a located idle/hover), take-off, climb,
descent and landing take the ground distance their vertical profile needs, and the cruise absorbs the
rest, so that the descent and landing end on the site. All sampling is vectorised per piece.

Wind (optional, steady): the aircraft crabs to hold its track; ground speed = along-track wind +
sqrt(V_h^2 - crosswind^2). For accelerating pieces (take-off, landing) the wind at the piece's initial
track is used. Flat terrain: the height is above the ground at the origin's elevation.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from simulators.rotorcraft.mission.elements import HOVER_HEIGHT_M
from simulators.rotorcraft.mission.geodesy import Geodesy
from simulators.rotorcraft.mission.mission_file import Element, Mission, Point
from simulators.rotorcraft.mission.route import Arc, Line, Route, build_route, orbit_join, turn_radius_m
from simulators.rotorcraft.units import FPM_TO_M_S

#: engine rating whose power is available in each kind of element (all engines operating)
TAKE_OFF, MAX_CONTINUOUS = 0, 1
_RATING = {"take-off": TAKE_OFF, "landing": TAKE_OFF, "hover": TAKE_OFF, "hover-ige": TAKE_OFF,
           "hover-oge": TAKE_OFF, "vertical-climb": TAKE_OFF, "vertical-descent": TAKE_OFF, "climb": TAKE_OFF}
_STATIONARY = {"idle", "hover", "hover-ige", "hover-oge", "vertical-climb", "vertical-descent", "payload"}
_FIXED_DISTANCE = {"take-off", "climb", "descent", "landing"}


class MissionGeometryError(ValueError):
    """The mission's elements cannot be laid out (e.g. too little distance to descend before a site).
    A property of the design: the adapter reports it as infeasible with this message."""


@dataclass(frozen=True)
class FlightPath:
    """Per-step arrays (all of one length); conditions at each step's mid-time."""

    time_s: np.ndarray
    dt_s: np.ndarray
    lat_deg: np.ndarray
    lon_deg: np.ndarray
    height_m: np.ndarray            # above the (flat) ground
    airspeed_m_s: np.ndarray        # true airspeed along the flight path
    climb_rate_m_s: np.ndarray
    heading_rad: np.ndarray         # aircraft heading (track + crab)
    track_rad: np.ndarray
    bank_rad: np.ndarray
    flight_path_angle_rad: np.ndarray
    ground_distance_m: np.ndarray   # ground distance flown during the step
    element_index: np.ndarray
    payload_kg: np.ndarray
    idle: np.ndarray                # bool: ground idle (power from the idle rule, no trim)
    rating: np.ndarray              # TAKE_OFF / MAX_CONTINUOUS
    idle_power_fraction: np.ndarray  # per-step fraction of max contingency (nan: the data's idle rule)
    element_ids: tuple[str, ...]
    elevation_m: float

    @property
    def n_steps(self) -> int:
        return int(self.time_s.size)

    @property
    def mission_time_s(self) -> float:
        return float(self.dt_s.sum())

    @property
    def range_m(self) -> float:
        return float(self.ground_distance_m.sum())


def _edges(duration_s: float, step_s: float) -> np.ndarray:
    """Step boundaries 0, dt, 2 dt, ..., duration (the last step shortened to end exactly)."""
    n = max(int(np.ceil(duration_s / step_s - 1e-9)), 1)
    e = np.arange(n + 1) * step_s
    e[-1] = duration_s
    return e


class _Builder:
    def __init__(self, mission: Mission, geo: Geodesy, step_s: float, dynamic_step_s: float) -> None:
        self.m, self.geo, self.step, self.dyn = mission, geo, step_s, dynamic_step_s
        self.cols: dict[str, list[np.ndarray]] = {k: [] for k in (
            "t", "dt", "lat", "lon", "h", "v", "vz", "hdg", "trk", "bank", "ds", "elem", "payload", "idle",
            "rating", "idle_frac")}
        self.t = 0.0
        self.pos = mission.origin
        self.heading: float | None = None     # deg; None = free (at rest)
        self.h = 0.0
        self.v = 0.0
        self.payload = mission.payload_kg
        wind_to = np.radians(mission.wind_from_deg + 180.0)
        self.wind = mission.wind_speed_m_s
        self.wind_to = wind_to

    # ------------------------------------------------------------------ output
    def _emit(self, edges_s, *, lat, lon, h, v, vz, trk_deg, bank, ds, index, idle=False, rating=TAKE_OFF,
              idle_frac=np.nan, vh=None):
        dt = np.diff(edges_s)
        keep = dt > 1e-9
        n = int(keep.sum())
        if n == 0:
            return
        def arr(x):
            return np.broadcast_to(np.asarray(x, dtype=float), dt.shape)[keep]
        trk = np.radians(arr(trk_deg))
        hdg = trk.copy()
        if self.wind > 0 and vh is not None:
            vh_a = np.maximum(arr(vh), 1e-6)
            cross = self.wind * np.sin(self.wind_to - trk)
            hdg = trk - np.arcsin(np.clip(cross / vh_a, -1.0, 1.0)) * (vh_a > 1.0)
        c = self.cols
        c["t"].append(self.t + 0.5 * (edges_s[:-1] + edges_s[1:])[keep])
        c["dt"].append(dt[keep])
        for key, x in (("lat", lat), ("lon", lon), ("h", h), ("v", v), ("vz", vz), ("bank", bank),
                       ("ds", ds)):
            c[key].append(arr(x))
        c["hdg"].append(hdg % (2 * np.pi))
        c["trk"].append(trk % (2 * np.pi))
        c["elem"].append(np.full(n, index))
        c["payload"].append(np.full(n, self.payload))
        c["idle"].append(np.full(n, bool(idle)))
        c["rating"].append(np.full(n, rating))
        c["idle_frac"].append(np.full(n, idle_frac))
        self.t += float(edges_s[-1])

    def stationary(self, duration, index, *, vz=0.0, idle=False, idle_frac=np.nan, step=None,
                   rating=TAKE_OFF):
        if duration <= 0:
            return
        e = _edges(duration, step or self.step)
        mid = 0.5 * (e[:-1] + e[1:])
        h = self.h + vz * mid
        trk = self.heading if self.heading is not None else 0.0
        self._emit(e, lat=self.pos.lat_deg, lon=self.pos.lon_deg, h=h, v=0.0, vz=vz, trk_deg=trk, bank=0.0,
                   ds=0.0, index=index, idle=idle, rating=rating, idle_frac=idle_frac)
        self.h += vz * duration
        self.v = 0.0

    def _ground_speed(self, vh, trk_deg):
        if self.wind <= 0:
            return vh
        trk = np.radians(trk_deg)
        along = self.wind * np.cos(self.wind_to - trk)
        cross = self.wind * np.sin(self.wind_to - trk)
        return along + np.sqrt(np.maximum(vh**2 - cross**2, 0.0))

    def moving(self, route: Route, s0, index, *, v, vz, duration=None, length=None, accel=0.0, step=None,
               rating=MAX_CONTINUOUS):
        """A piece along ``route`` from ``s0``: horizontal speed v_h(t) = v_h0 + accel t, climb rate vz;
        ends after ``duration`` or ``length``. Returns the distance along the route at its end."""
        vh0 = float(np.sqrt(max(v * v - vz * vz, 0.0))) if accel == 0.0 else float(v)
        step = step or self.step
        if accel != 0.0 or self.wind <= 0:
            trk0 = route.sample(np.array([s0]))[2][0] if route.length_m > 0 else (self.heading or 0.0)
            w_along = (self._ground_speed(1e3, trk0) - 1e3) if self.wind > 0 else 0.0
            if duration is None:   # distance-determined (constant speed only)
                duration = length / max(vh0 + w_along, 1e-6)
            e = _edges(duration, step)
            dist = (vh0 + w_along) * e + 0.5 * accel * e**2
            mid = 0.5 * (e[:-1] + e[1:])
            s_mid = s0 + (vh0 + w_along) * mid + 0.5 * accel * mid**2
            vh_mid = vh0 + accel * mid
        else:  # constant airspeed in wind: t(s) = integral ds / V_g(track(s))
            guess = length if length is not None else vh0 * duration * 1.5 + 2 * self.wind * duration + 100.0
            grid = s0 + np.linspace(0.0, guess, max(int(guess / 20.0), 50))
            vg = self._ground_speed(vh0, route.sample(grid)[2])
            if np.any(vg <= 0.5):
                raise MissionGeometryError("wind stronger than the airspeed")
            t_grid = np.concatenate([[0.0], np.cumsum(np.diff(grid) * 0.5 * (1 / vg[1:] + 1 / vg[:-1]))])
            if duration is None:
                duration = float(t_grid[-1])
            e = _edges(duration, step)
            dist = np.interp(e, t_grid, grid) - s0
            mid = 0.5 * (e[:-1] + e[1:])
            s_mid = np.interp(mid, t_grid, grid)
            vh_mid = np.full(mid.shape, vh0)
        lat, lon, trk, curv = route.sample(s_mid)
        vz_arr = np.full(mid.shape, vz)
        airspeed = np.hypot(vh_mid, vz_arr) if accel != 0.0 else np.full(mid.shape, v)
        bank = np.arctan(airspeed**2 * curv / 9.80665)
        self._emit(e, lat=lat, lon=lon, h=self.h + vz * mid, v=airspeed, vz=vz, trk_deg=trk, bank=bank,
                   ds=np.diff(dist), index=index, rating=rating, vh=vh_mid)
        s_end = s0 + float(dist[-1])
        self.h += vz * float(e[-1])
        self.v = float(airspeed[-1]) if airspeed.size else self.v
        if route.length_m > 0:
            lat_e, lon_e, trk_e, _ = route.sample(np.array([s_end]))
            self.pos, self.heading = Point(float(lat_e[0]), float(lon_e[0])), float(trk_e[0])
        return s_end


# ------------------------------------------------------------------------------------ element profiles

def _vertical_profile(e: Element, h0: float, v0: float):
    """Phases [(kind, v, vz, duration, accel)] of a fixed-distance element, from height h0 and speed v0.
    kind: 'move' (along the route) or 'hover' (stationary)."""
    p = e.params
    if e.kind in ("climb", "descent"):
        rate = p["climb_rate"] if e.kind == "climb" else p["descent_rate"]
        dh = p["altitude"] - h0
        if abs(dh) < 1e-9:
            return []
        vz = np.sign(dh) * rate
        return [("move", p["airspeed"], vz, abs(dh) / rate, 0.0)]
    if e.kind == "take-off":
        phases = [("hover", 0.0, 0.0, p["hover_duration"], 0.0)]
        v, a = p["airspeed"], p["acceleration"]
        dh = p["altitude"] - max(h0, p["hover_height"])
        t_acc = v / a
        vz = p["climb_rate"]
        vz_acc = min(vz, max(dh, 0.0) / t_acc)
        phases.append(("move", 0.0, vz_acc, t_acc, a))
        rest = dh - vz_acc * t_acc
        if rest > 1e-9:
            phases.append(("move", v, vz, rest / vz, 0.0))
        return phases
    if e.kind == "landing":
        v_app, a, rate = p["airspeed"], p["deceleration"], p["descent_rate"]
        flare, hover = p["flare_height"], p["hover_height"]
        phases = []
        h = h0
        vh0 = v0 if v0 > 0 else v_app
        if abs(vh0 - v_app) > 1e-6:   # speed change to the approach speed, descending
            t = abs(vh0 - v_app) / a
            vz = -min(rate, max(h - flare, 0.0) / t)
            phases.append(("move", vh0, vz, t, -np.sign(vh0 - v_app) * a))
            h += vz * t
        if h - flare > 1e-9:
            phases.append(("move", v_app, -rate, (h - flare) / rate, 0.0))
            h = flare
        t_dec = v_app / a
        phases.append(("move", v_app, -(max(h - hover, 0.0)) / t_dec, t_dec, -a))
        phases.append(("hover", 0.0, 0.0, p["hover_duration"], 0.0))
        return phases
    raise AssertionError(e.kind)


def _phase_distance(kind, v, vz, t, a):
    if kind == "hover":
        return 0.0
    if a != 0.0:
        return v * t + 0.5 * a * t * t
    return float(np.sqrt(max(v * v - vz * vz, 0.0))) * t


def build_flight_path(mission: Mission, geo: Geodesy, *, time_step_s: float = 5.0,
                      dynamic_time_step_s: float = 1.0) -> FlightPath:
    """The per-step flight conditions of ``mission`` (MissionGeometryError if it cannot be laid out)."""
    b = _Builder(mission, geo, time_step_s, dynamic_time_step_s)
    els = mission.elements
    i = 0
    while i < len(els):
        e = els[i]
        if e.kind in _STATIONARY:
            _check_at(b, e, geo)
            _stationary_element(b, e, i)
            i += 1
            continue
        if e.kind in ("loiter", "search-pattern"):
            _pattern_element(b, e, i, geo, mission)
            i += 1
            continue
        j = i
        while j < len(els) and els[j].kind in _FIXED_DISTANCE | {"cruise"}:
            j += 1
            if els[j - 1].kind == "landing":
                break
        _transit(b, els, i, j, geo, mission)
        i = j
    c = b.cols
    if not c["t"]:
        raise MissionGeometryError("the mission has no duration")
    cat = {k: np.concatenate(v) for k, v in c.items()}
    vz, v = cat["vz"], cat["v"]
    gamma = np.where(v > 1e-6, np.arcsin(np.clip(vz / np.maximum(v, 1e-6), -1, 1)),
                     np.sign(vz) * np.pi / 2)
    return FlightPath(
        time_s=cat["t"], dt_s=cat["dt"], lat_deg=cat["lat"], lon_deg=cat["lon"], height_m=cat["h"],
        airspeed_m_s=v, climb_rate_m_s=vz, heading_rad=cat["hdg"], track_rad=cat["trk"], bank_rad=cat["bank"],
        flight_path_angle_rad=gamma, ground_distance_m=cat["ds"], element_index=cat["elem"].astype(int),
        payload_kg=cat["payload"], idle=cat["idle"].astype(bool), rating=cat["rating"].astype(int),
        idle_power_fraction=cat["idle_frac"], element_ids=tuple(x.id for x in els),
        elevation_m=mission.elevation_m)


def _check_at(b: _Builder, e: Element, geo: Geodesy) -> None:
    loc = e.points.get("location")
    if loc is not None:
        d = geo.inverse(b.pos.lat_deg, b.pos.lon_deg, loc.lat_deg, loc.lon_deg)[0]
        if d > 50.0:
            raise MissionGeometryError(
                f"element {e.id}: its location is {d:.0f} m from where the aircraft is; fly there first")


def _stationary_element(b: _Builder, e: Element, i: int) -> None:
    p = e.params
    if e.kind == "idle":
        if b.h > 1.0:
            raise MissionGeometryError(f"element {e.id}: idle needs the aircraft on the ground "
                                       f"(height {b.h:.0f} m)")
        b.h = 0.0
        b.stationary(p["duration"], i, idle=True, idle_frac=p.get("power_fraction", np.nan),
                     rating=TAKE_OFF)
    elif e.kind in ("hover", "hover-ige", "hover-oge"):
        target = p.get("altitude", b.h)
        if abs(target - b.h) > 1e-6:   # reach the hover height vertically, then hold
            rate = (500.0 if target > b.h else 300.0) * FPM_TO_M_S   # the vertical elements' defaults
            b.stationary(abs(target - b.h) / rate, i, vz=np.sign(target - b.h) * rate, step=b.dyn)
        b.h = target
        b.stationary(p["duration"], i)
    elif e.kind in ("vertical-climb", "vertical-descent"):
        rate = p["climb_rate"] if e.kind == "vertical-climb" else p["descent_rate"]
        dh = p["altitude"] - b.h
        b.stationary(abs(dh) / rate, i, vz=np.sign(dh) * rate, step=b.dyn)
        b.h = p["altitude"]
    elif e.kind == "payload":
        b.payload += p["change"]
        if b.payload < -1e-9:
            raise MissionGeometryError(f"element {e.id}: the payload would become negative")
        if p["duration"] > 0:
            if b.h <= 1.0:
                b.stationary(p["duration"], i, idle=True, rating=TAKE_OFF)
            else:
                b.stationary(p["duration"], i)


def _anchor(els, j, mission):
    """(kind, point, orbit) of the fixed point ending a transit whose elements are els[i:j]."""
    if j > 0 and els[j - 1].kind == "landing":
        return "site", els[j - 1].points.get("site", mission.origin), None
    if j < len(els):
        nxt = els[j]
        if nxt.kind == "loiter":
            return "orbit", nxt.points["centre"], (nxt.points["centre"], nxt.params["radius"],
                                                   nxt.options["direction"] == "right")
        if nxt.kind == "search-pattern":
            return "datum", nxt.points["start"], None
        if "location" in nxt.points:
            return "location", nxt.points["location"], None
    return None, None, None


def _transit_route(b: _Builder, els, group: list[int], geo: Geodesy, mission: Mission, kind, anchor,
                   orbit) -> Route:
    """The ground route of the elements ``group``: through their cruises' waypoints to the fixed point
    after them (``anchor``, or onto the ``orbit``); with neither, on along the current heading."""
    vertices = []
    for k in group:
        if els[k].kind == "cruise":
            for w, wp in enumerate(els[k].waypoints):
                vertices.append((wp, els[k].params["airspeed"], f"{k}:{w}"))
    first_speed = next((els[k].params.get("airspeed", 0.0) for k in group), 0.0)
    if kind is not None and orbit is None:
        vertices.append((anchor, first_speed if not vertices else vertices[-1][1], "__anchor__"))
    if not vertices and orbit is None:   # no fixed point: fly on along the current heading
        hdg = b.heading if b.heading is not None else 0.0
        return Route(geo, [Line(b.pos.lat_deg, b.pos.lon_deg, hdg, 1e6)])
    start_hdg = b.heading if b.v > 0.5 else None
    route, _ = build_route(geo, b.pos, start_hdg, vertices, mission.turns, orbit)
    return route


def _vertical_plans(b: _Builder, els, group: list[int]) -> dict:
    """Element index -> its vertical profile phases (``None`` for a cruise), walking the heights and
    speeds forward from the builder's current state: what gives the fixed-distance elements their
    ground distance."""
    h, v = b.h, b.v
    plans = {}
    for k in group:
        e = els[k]
        if e.kind == "cruise":
            h = e.params.get("altitude", h)
            v = e.params["airspeed"]
            plans[k] = None
            continue
        phases = _vertical_profile(e, h, v)
        plans[k] = phases
        for ph in phases:
            h += ph[2] * ph[3]
            v = (ph[1] + ph[4] * ph[3]) if ph[0] == "move" else 0.0
        if e.kind in ("climb", "descent", "take-off"):
            h = e.params["altitude"]
            v = e.params["airspeed"]
        if e.kind == "landing":
            h, v = 0.0, 0.0
    return plans


def _transit(b: _Builder, els, i, j, geo: Geodesy, mission: Mission) -> None:
    group = list(range(i, j))
    kind, anchor, orbit = _anchor(els, j, mission)
    route = _transit_route(b, els, group, geo, mission, kind, anchor, orbit)
    plans = _vertical_plans(b, els, group)
    dist = {k: sum(_phase_distance(*ph) for ph in plans[k]) for k in group if plans[k] is not None}
    cruises = [k for k in group if els[k].kind == "cruise"]
    total = route.length_m
    if cruises:
        post = sum(dist[k] for k in group if k > cruises[-1])
        last_end = total - post if (kind is not None or orbit is not None) else None
    elif kind is not None or orbit is not None:
        need = sum(dist.values())
        if abs(need - total) > max(5.0, 1e-3 * total):
            raise MissionGeometryError(
                f"elements {els[i].id}..{els[j - 1].id} cover {need:.0f} m but the fixed point after them is "
                f"{total:.0f} m away; add a cruise")
    s = 0.0
    for k in group:
        e = els[k]
        dyn = b.dyn if e.kind in ("take-off", "landing") else None
        rating = _RATING.get(e.kind, MAX_CONTINUOUS)
        if e.kind == "cruise":
            if e.params.get("altitude") is not None and abs(e.params["altitude"] - b.h) > 1.0:
                raise MissionGeometryError(
                    f"element {e.id}: cruise altitude {e.params['altitude']:.0f} m differs from the current "
                    f"height {b.h:.0f} m; put a climb or descent before it")
            if k == cruises[-1] and last_end is not None:
                end = last_end
            elif e.waypoints:
                end = route.marks[f"{k}:{len(e.waypoints) - 1}"]
            else:
                raise MissionGeometryError(f"element {e.id}: a cruise needs waypoints or a fixed point after "
                                           "it (landing site, orbit, search datum, located idle/hover)")
            length = end - s
            if length < -1.0:
                raise MissionGeometryError(
                    f"element {e.id}: the elements around it need {-length:.0f} m more ground distance than "
                    f"the route gives (move its waypoints or the fixed point)")
            if length > 1e-6:
                s = b.moving(route, s, k, v=e.params["airspeed"], vz=0.0, length=length, rating=rating)
            b.v = e.params["airspeed"]
            continue
        for kind_ph, v_ph, vz_ph, t_ph, a_ph in plans[k]:
            if kind_ph == "hover":
                if e.kind == "landing":
                    b.h = e.params["hover_height"]
                else:
                    b.h = max(b.h, e.params["hover_height"])
                b.stationary(t_ph, k, step=b.dyn, rating=TAKE_OFF)
            else:
                s = b.moving(route, s, k, v=v_ph, vz=vz_ph, duration=t_ph, accel=a_ph, step=dyn,
                             rating=rating)
        if e.kind in ("climb", "descent"):
            b.h = e.params["altitude"]
        if e.kind == "landing":
            b.h, b.v = 0.0, 0.0
            if kind == "site":
                b.pos = anchor
    if kind == "location" or kind == "datum":
        b.pos = anchor
    if orbit is not None:
        lat, lon, trk, _ = route.sample(np.array([route.length_m]))
        b.pos, b.heading = Point(float(lat[0]), float(lon[0])), float(trk[0])


def _pattern_element(b: _Builder, e: Element, i: int, geo: Geodesy, mission: Mission) -> None:
    """Loiter (orbit) or search pattern, starting where the aircraft is."""
    p = e.params
    v = p["airspeed"]
    if p.get("altitude") is not None and abs(p["altitude"] - b.h) > 1.0:
        raise MissionGeometryError(f"element {e.id}: altitude {p['altitude']:.0f} m differs from the current "
                                   f"height {b.h:.0f} m; put a climb or descent before it")
    clockwise = e.options.get("direction", "right") == "right"
    sign = 1.0 if clockwise else -1.0
    if e.kind == "loiter":
        centre, r = e.points["centre"], p["radius"]
        join, theta = orbit_join(geo, b.pos, centre, r, clockwise)
        if geo.inverse(b.pos.lat_deg, b.pos.lon_deg, join.lat_deg, join.lon_deg)[0] > max(50.0, 0.05 * r):
            raise MissionGeometryError(f"element {e.id}: the aircraft is not on its orbit; fly there first")
        n_turns = p.get("turns", 0.0)
        length = 2 * np.pi * r * n_turns if "turns" in p else None
        sweep = 360.0 * (n_turns if length is not None else (v * p["duration"] / (2 * np.pi * r) + 2.0))
        route = Route(geo, [Arc(centre.lat_deg, centre.lon_deg, r, theta, sign * sweep)])
        b.moving(route, 0.0, i, v=v, vz=0.0, length=length, duration=p.get("duration"))
        return
    # search pattern from the datum, on the arrival heading unless an axis is given
    axis = p.get("axis", b.heading if b.heading is not None else 0.0)
    sp = p["track_spacing"]
    r_turn = turn_radius_m(v, 90.0, mission.turns)
    prims, x, y, hdg = [], 0.0, 0.0, axis

    def add_line(length):
        nonlocal x, y
        lat, lon = geo.offset(b.pos.lat_deg, b.pos.lon_deg, x, y)
        prims.append(Line(float(lat), float(lon), hdg % 360.0, length))
        x += length * np.sin(np.radians(hdg))
        y += length * np.cos(np.radians(hdg))

    def add_arc(radius, sweep_deg):
        nonlocal x, y, hdg
        c_brg = np.radians(hdg + 90.0 * sign)
        cx, cy = x + radius * np.sin(c_brg), y + radius * np.cos(c_brg)
        lat, lon = geo.offset(b.pos.lat_deg, b.pos.lon_deg, cx, cy)
        theta0 = (hdg - 90.0 * sign) % 360.0
        prims.append(Arc(float(lat), float(lon), radius, theta0, sign * sweep_deg))
        th = np.radians(theta0 + sign * sweep_deg)
        x, y = cx + radius * np.sin(th), cy + radius * np.cos(th)
        hdg = hdg + sign * sweep_deg

    if e.options.get("pattern") == "racetrack":
        leg = p["leg_length"]
        laps = p.get("laps", (v * p.get("duration", 0.0)) / (2 * leg + np.pi * sp) + 2.0)
        for _ in range(int(np.ceil(laps))):
            add_line(leg)
            add_arc(0.5 * sp, 180.0)
            add_line(leg)
            add_arc(0.5 * sp, 180.0)
        length = laps * (2 * leg + np.pi * sp) if "laps" in p else None
    else:  # expanding square: legs sp, sp, 2 sp, 2 sp, ...; corners flown as arcs inside the corner
        rc = min(r_turn, 0.5 * sp)
        n_legs = int(p["legs"]) if "legs" in p else int(np.ceil(np.sqrt(v * p["duration"] / sp) * 2)) + 4
        total = 0.0
        for k in range(1, n_legs + 1):
            leg = sp * ((k + 1) // 2)
            straight = leg - (rc if k > 1 else 0.0) - (rc if k < n_legs else 0.0)
            add_line(max(straight, 0.0))
            total += max(straight, 0.0)
            if k < n_legs:
                add_arc(rc, 90.0)
                total += 0.5 * np.pi * rc
        length = total if "legs" in p else None
    route = Route(geo, prims)
    b.moving(route, 0.0, i, v=v, vz=0.0, length=length, duration=p.get("duration"))


__all__ = ["FlightPath", "MissionGeometryError", "build_flight_path", "TAKE_OFF", "MAX_CONTINUOUS",
           "HOVER_HEIGHT_M"]
