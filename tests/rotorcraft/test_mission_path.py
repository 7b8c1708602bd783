"""Flight path marching against analytic geometry, exact WGS84 geodesics and the thesis' Table 7.5."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest
from geographiclib.geodesic import Geodesic

from simulators.rotorcraft.mission.flight_path import MissionGeometryError, build_flight_path
from simulators.rotorcraft.mission.geodesy import ThesisPolynomial, WGS84Geodesic, make_geodesy
from simulators.rotorcraft.mission.mission_file import load_mission, parse_mission

ROOT = Path(__file__).resolve().parents[2]
KT = 1852 / 3600
WGS84 = Geodesic.WGS84


def _mission(elements, **top):
    raw = {"name": "t", "origin": {"lat_deg": 59.30, "lon_deg": 18.40}, "elements": elements, **top}
    return parse_mission(raw)


def _path(mission, geodesy="wgs84", **kw):
    return build_flight_path(mission, make_geodesy(geodesy), **kw)


def _element(fp, element_id):
    return fp.element_ids.index(element_id)


TAKEOFF = {"id": "to", "mte": "take-off", "airspeed_kt": 65, "altitude_ft": 1000}
LANDING = {"id": "land", "mte": "landing", "airspeed_kt": 35}


@pytest.mark.parametrize("turns, radius_m", [(3, 800.0), (2.5, 1500.0)])
def test_loiter_of_n_circles_covers_2_pi_r_n(turns, radius_m):
    centre = {"lat_deg": 59.33, "lon_deg": 18.20}
    m = _mission([TAKEOFF, {"id": "c", "mte": "cruise", "airspeed_kt": 100},
                  {"id": "orbit", "mte": "loiter", "airspeed_kt": 60, "centre": centre, "radius_m": radius_m,
                   "turns": turns},
                  {"id": "back", "mte": "cruise", "airspeed_kt": 100}, LANDING])
    fp = _path(m)
    sel = fp.element_index == _element(fp, "orbit")
    expected = 2 * np.pi * radius_m * turns
    assert fp.ground_distance_m[sel].sum() == pytest.approx(expected, rel=1e-9)
    assert fp.dt_s[sel].sum() == pytest.approx(expected / (60 * KT), rel=1e-9)
    # every step lies on the circle (exact WGS84 distance from the centre), within 1 m
    d = [WGS84.Inverse(centre["lat_deg"], centre["lon_deg"], la, lo)["s12"]
         for la, lo in zip(fp.lat_deg[sel], fp.lon_deg[sel], strict=True)]
    assert np.max(np.abs(np.array(d) - radius_m)) < 1.0
    # coordinated-turn bank: tan(phi) = V^2 / (g r)
    assert np.degrees(fp.bank_rad[sel]).mean() == pytest.approx(
        np.degrees(np.arctan((60 * KT) ** 2 / (9.80665 * radius_m))), rel=1e-6)


def test_straight_mission_range_is_the_geodesic_distance_and_lands_on_site():
    site = {"lat_deg": 59.40, "lon_deg": 18.00}
    m = _mission([TAKEOFF, {"id": "climb", "mte": "climb", "airspeed_kt": 80, "altitude_ft": 1500},
                  {"id": "c", "mte": "cruise", "airspeed_kt": 120},
                  {"id": "d", "mte": "descent", "airspeed_kt": 100, "altitude_ft": 1000},
                  {**LANDING, "site": site}])
    fp = _path(m)
    exact = WGS84.Inverse(59.30, 18.40, site["lat_deg"], site["lon_deg"])["s12"]
    assert fp.range_m == pytest.approx(exact, abs=1.0)
    end = WGS84.Inverse(fp.lat_deg[-1], fp.lon_deg[-1], site["lat_deg"], site["lon_deg"])["s12"]
    assert end < 1.0 and fp.height_m[-1] < 2.0
    # climb: 500 ft at 1000 ft/min = 30 s; ground distance = sqrt(V^2 - vz^2) t
    sel = fp.element_index == _element(fp, "climb")
    vz, v = 1000 * 0.3048 / 60, 80 * KT
    assert fp.dt_s[sel].sum() == pytest.approx(30.0, rel=1e-9)
    assert fp.ground_distance_m[sel].sum() == pytest.approx(np.sqrt(v * v - vz * vz) * 30.0, rel=1e-6)
    assert np.all(fp.dt_s[sel] <= 5.0 + 1e-12)
    # take-off and landing use the finer dynamic step
    assert np.all(fp.dt_s[fp.element_index == _element(fp, "to")] <= 1.0 + 1e-12)


@pytest.mark.parametrize("law", ["rate", "bank"])
def test_coordinated_turn_at_a_waypoint(law):
    wp = {"lat_deg": 59.30, "lon_deg": 18.20}          # due west, then turn right to the north
    site = {"lat_deg": 59.40, "lon_deg": 18.20}
    m = _mission([TAKEOFF, {"id": "c", "mte": "cruise", "airspeed_kt": 100, "waypoints": [wp]},
                  {**LANDING, "site": site}], turns={"law": law})
    fp = _path(m)
    sel = (fp.element_index == _element(fp, "c")) & (fp.bank_rad > 1e-6)
    v = 100 * KT
    if law == "rate":   # 5 deg/s: tan(phi) = V omega / g
        assert np.degrees(fp.bank_rad[sel]).max() == pytest.approx(
            np.degrees(np.arctan(v * np.radians(5.0) / 9.80665)), rel=1e-6)
    else:               # bank = heading change (90 deg here), at most 30 deg
        assert np.degrees(fp.bank_rad[sel]).max() == pytest.approx(30.0, rel=1e-6)
    # after the turn the track points at the site (fine tuning of the heading)
    c = np.flatnonzero(fp.element_index == _element(fp, "c"))[-1]
    bearing = WGS84.Inverse(fp.lat_deg[c], fp.lon_deg[c], site["lat_deg"], site["lon_deg"])["azi1"]
    assert ((np.degrees(fp.track_rad[c]) - bearing + 180) % 360 - 180) == pytest.approx(0.0, abs=0.05)


def test_headwind_out_and_back_times():
    out = {"lat_deg": 59.30, "lon_deg": 18.00}
    m = _mission([{"id": "h", "mte": "hover", "duration_s": 0, "altitude_ft": 1000},
                  {"id": "go", "mte": "cruise", "airspeed_kt": 100, "altitude_ft": 1000, "waypoints": [out]},
                  {"id": "v", "mte": "hover", "duration_s": 1, "location": out}],
                 atmosphere={"wind": {"speed_kt": 20, "from_deg": 270}})
    fp = _path(m)
    d = WGS84.Inverse(59.30, 18.40, out["lat_deg"], out["lon_deg"])["s12"]
    az = WGS84.Inverse(59.30, 18.40, out["lat_deg"], out["lon_deg"])["azi1"]
    v, w = 100 * KT, 20 * KT
    sel = fp.element_index == _element(fp, "go")
    # flying west into a wind from 270 (nearly a pure headwind; small crosswind from the azimuth)
    head = w * np.cos(np.radians(270 - az))
    cross = w * np.sin(np.radians(270 - az))
    assert fp.dt_s[sel].sum() == pytest.approx(d / (np.sqrt(v * v - cross**2) - head), rel=2e-3)


def test_polynomial_minute_lengths_match_wgs84_radii():
    """Eqs. 6.1 / 6.2 against the WGS84 meridian and parallel radii (Torge, Geodesy)."""
    for lat in (0.0, 30.0, 52.5, 59.3, 70.0):
        mn_p, me_p = ThesisPolynomial().metres_per_degree(lat)
        mn_w, me_w = WGS84Geodesic().metres_per_degree(lat)
        assert mn_p == pytest.approx(mn_w, rel=5e-4)
        assert me_p == pytest.approx(me_w, rel=2e-3)


@pytest.mark.parametrize("name", ["police", "passenger", "sar", "oag"])
def test_polynomial_geodesy_range_error_on_study_missions(name):
    """The thesis reports 0.05-0.1 % range error of Eqs. 6.1/6.2 against Google Earth (section 6.3.5)."""
    m = load_mission(ROOT / "studies" / "missions" / f"{name}.yaml")
    exact, poly = _path(m, "wgs84"), _path(m, "polynomial")
    assert abs(poly.range_m / exact.range_m - 1) < 1e-3
    assert abs(poly.mission_time_s / exact.mission_time_s - 1) < 1e-3


@pytest.mark.parametrize("name", ["police", "passenger"])
def test_baseline_range_and_time_match_table_7_5(name, thesis_tables):
    ref = thesis_tables["chapter7"]["baseline_outputs"][name]
    fp = _path(load_mission(ROOT / "studies" / "missions" / f"{name}.yaml"))
    assert fp.range_m / 1e3 == pytest.approx(ref["range_km"], rel=0.01)
    assert fp.mission_time_s == pytest.approx(ref["mission_time_s"], rel=0.02)


@pytest.mark.parametrize("name", ["police", "passenger"])
def test_baseline_elements_follow_tables_7_3_7_4(name, thesis_tables):
    """Airspeeds and end-of-element altitudes of the study missions are those of Tables 7.3 / 7.4."""
    table = thesis_tables["chapter7"][f"{name}_baseline"]
    m = load_mission(ROOT / "studies" / "missions" / f"{name}.yaml")
    flown = [e for e in m.elements if e.kind != "payload"]
    assert len(flown) == len(table)
    fp = _path(m)
    for e, row in zip(flown, table, strict=True):
        assert e.params["airspeed"] == pytest.approx(row["airspeed_kt"] * KT)
        k = fp.element_ids.index(e.id)
        end_height = fp.height_m[fp.element_index == k][-1] + fp.climb_rate_m_s[fp.element_index == k][-1] * (
            0.5 * fp.dt_s[fp.element_index == k][-1])
        assert end_height == pytest.approx(row["altitude_ft"] * 0.3048, abs=2.0)


def test_too_short_a_leg_is_a_geometry_error():
    m = _mission([TAKEOFF, {"id": "climb", "mte": "climb", "airspeed_kt": 80, "altitude_ft": 1500},
                  {"id": "c", "mte": "cruise", "airspeed_kt": 120},
                  {"id": "d", "mte": "descent", "airspeed_kt": 100, "altitude_ft": 1000},
                  {**LANDING, "site": {"lat_deg": 59.305, "lon_deg": 18.40}}])
    with pytest.raises(MissionGeometryError, match="more ground distance"):
        _path(m)


def test_search_pattern_expanding_square_and_payload_stops():
    datum = {"lat_deg": 59.45, "lon_deg": 18.60}
    m = _mission([{"id": "idle", "mte": "idle", "duration_min": 5},
                  {"id": "hov", "mte": "hover-ige", "duration_s": 60},
                  {"id": "climb", "mte": "climb", "airspeed_m_s": 40, "altitude_m": 600, "climb_rate_m_s": 5},
                  {"id": "c", "mte": "cruise", "airspeed_m_s": 60},
                  {"id": "d", "mte": "descent", "airspeed_m_s": 50, "altitude_m": 60,
                   "descent_rate_m_s": 3.8},
                  {"id": "sp", "mte": "search-pattern", "airspeed_m_s": 30, "start": datum,
                   "track_spacing_m": 1000, "legs": 6},
                  {"id": "pick", "mte": "payload", "change_kg": 160},
                  {"id": "hold", "mte": "hover", "duration_s": 120}])
    fp = _path(m)
    sel = fp.element_index == _element(fp, "sp")
    # legs 1, 1, 2, 2, 3, 3 km with 5 quarter-circle corners of radius min(R_turn, spacing / 2)
    r = min(30.0 / np.radians(5.0), 500.0)
    expected = 12000.0 - 10 * r + 5 * 0.5 * np.pi * r
    assert fp.ground_distance_m[sel].sum() == pytest.approx(expected, rel=1e-9)
    assert fp.idle[fp.element_index == 0].all() and not fp.idle[fp.element_index != 0].any()
    assert fp.payload_kg[-1] == 160.0 and fp.payload_kg[0] == 0.0
    # stationary elements last as long as they say (hover-ige: 1.5 m lift-off at 500 ft/min first)
    assert fp.dt_s[fp.element_index == 0].sum() == pytest.approx(300.0)
    assert fp.dt_s[fp.element_index == 1].sum() == pytest.approx(60.0 + 1.524 / (500 * 0.00508))
    assert fp.dt_s[fp.element_index == 7].sum() == pytest.approx(120.0)


def test_racetrack_and_vertical_elements():
    datum = {"lat_deg": 59.40, "lon_deg": 18.40}
    m = _mission([{"id": "up", "mte": "vertical-climb", "altitude_ft": 500, "climb_rate_fpm": 500},
                  {"id": "c", "mte": "cruise", "airspeed_kt": 80, "altitude_ft": 500},
                  {"id": "rt", "mte": "search-pattern", "pattern": "racetrack", "airspeed_kt": 80,
                   "start": datum, "leg_length_km": 5, "track_spacing_m": 1000, "laps": 2},
                  {"id": "h", "mte": "hover-oge", "duration_s": 30},
                  {"id": "down", "mte": "vertical-descent", "altitude_ft": 0}])
    fp = _path(m)
    up = fp.element_index == _element(fp, "up")
    assert fp.dt_s[up].sum() == pytest.approx(60.0) and np.all(fp.ground_distance_m[up] == 0)
    assert np.all(fp.flight_path_angle_rad[up] == pytest.approx(np.pi / 2))
    rt = fp.element_index == _element(fp, "rt")
    assert fp.ground_distance_m[rt].sum() == pytest.approx(2 * (2 * 5000 + np.pi * 1000), rel=1e-9)
    down = fp.element_index == _element(fp, "down")
    assert fp.dt_s[down].sum() == pytest.approx(500 / 300 * 60)   # stated default 300 ft/min
    assert fp.height_m[down][-1] == pytest.approx(0.0, abs=1.0)


@pytest.mark.parametrize("name", ["police", "passenger"])
def test_every_design_of_the_study_space_can_be_laid_out(name):
    """Random designs within Tables 7.6 / 7.7 bounds (with the studies' corridors) give valid routes,
    and the corners of the altitude bounds too (no design is lost to the geometry)."""
    from workflows.design_space import DesignSpace
    from workflows.study import load_study

    study = load_study(ROOT / "studies" / f"{name}.yaml")
    space = DesignSpace.from_study(study)
    mission_file = study.base_dir / study.adapter.config["mission"]
    rng = np.random.default_rng(7)
    lo, hi = np.asarray(space.lower), np.asarray(space.upper)
    designs = [lo, hi] + [lo + rng.random(lo.size) * (hi - lo) for _ in range(60)]
    for x in designs:
        design = dict(zip(space.names, map(float, x), strict=True))
        fp = _path(load_mission(mission_file, space.inputs(design)))
        assert fp.n_steps > 0 and np.all(fp.dt_s > 0)


@pytest.mark.parametrize("radial_offset_m", [-1e-9, 0.0, 1e-9, 1e-6])
def test_a_point_on_the_orbit_joins_where_it_is(radial_offset_m):
    """A transit that ends on the orbit lands within rounding of the circle, on either side of it: the
    join must be the point itself, not the tangent point of arccos(r / d), whose infinite slope at d = r
    turns a 1e-9 m rounding into a 1e-4 deg start bearing (and later legs that move with it)."""
    from simulators.rotorcraft.mission.route import Point, orbit_join

    geo = make_geodesy("wgs84")
    centre, radius, bearing = Point(59.33, 18.20), 800.0, 37.0
    r = radius + radial_offset_m
    lat, lon = geo.offset(centre.lat_deg, centre.lon_deg, r * np.sin(np.radians(bearing)),
                          r * np.cos(np.radians(bearing)))
    for clockwise in (True, False):
        _, theta = orbit_join(geo, Point(float(lat), float(lon)), centre, radius, clockwise)
        assert theta == pytest.approx(bearing, abs=1e-8)


def test_orbit_start_does_not_amplify_a_tiny_change_of_the_cruise_speed():
    """The loiter joins at the tangent point of the inbound leg, which does not depend on the cruise speed:
    a 1e-11 relative change of that speed changes the orbit's track by rounding only (< 1e-11 rad), and the
    mission time by the cruise leg's own share, -T_cruise * 1e-11 (to rounding)."""
    centre = {"lat_deg": 59.33, "lon_deg": 18.20}

    def path(speed_kt):
        return _path(_mission([TAKEOFF, {"id": "c", "mte": "cruise", "airspeed_kt": speed_kt},
                               {"id": "orbit", "mte": "loiter", "airspeed_kt": 60, "centre": centre,
                                "radius_m": 800.0, "duration_min": 10},
                               {"id": "back", "mte": "cruise", "airspeed_kt": 100}, LANDING]))

    for speed in (97.0, 100.0, 103.0, 118.0):
        a, b = path(speed), path(speed * (1 + 1e-11))
        orbit = a.element_index == _element(a, "orbit")
        assert np.max(np.abs(b.track_rad[orbit] - a.track_rad[orbit])) < 1e-11
        t_cruise = a.dt_s[a.element_index == _element(a, "c")].sum()
        assert b.mission_time_s - a.mission_time_s == pytest.approx(-t_cruise * 1e-11, abs=1e-11)
