"""Mission noise of the Bo105 (physics source model): certification-style checks and behaviour."""

import numpy as np
import pytest

from simulators.errors import InputError
from simulators.rotorcraft.noise.mission_noise import mission_noise
from simulators.rotorcraft.noise.observers import LocalFrame
from simulators.rotorcraft.noise.settings import parse_noise_settings

LAT0, LON0 = 59.30, 18.00


def _settings(**extra):
    config = {
        "microphones": [
            {"name": "centre", "lat_deg": LAT0, "lon_deg": LON0, "height_m": 1.2},
            {
                "name": "side",
                "lat_deg": LAT0,
                "lon_deg": float(LocalFrame(LAT0, LON0).to_latlon(150.0, 0.0)[1]),
                "height_m": 1.2,
            },
        ],
        "areas": [{"name": "town", "lat_deg": LAT0, "lon_deg": LON0, "radius_m": 500.0}],
        "ground": "hard",
        "humidity_pct": 70,
        "temperature_C": 25,
    }
    config.update(extra)
    return parse_noise_settings(config, None, "noise")


def _fly(
    bo105,
    db,
    straight_trajectory,
    trimmed_flight,
    speed_kt,
    height_m,
    gamma_deg=0.0,
    east_m=0.0,
    settings=None,
    duration_s=160.0,
):
    state = trimmed_flight(speed_kt, gamma_deg)
    traj = straight_trajectory(
        height_m=height_m,
        speed_m_s=state["speed_m_s"],
        duration_s=duration_s,
        lat0=LAT0,
        lon0=LON0,
        east_offset_m=east_m,
        gamma_rad=state["gamma_rad"],
        thrust_n=state["thrust_n"],
        pitch_rad=state["pitch_rad"],
        roll_rad=state["roll_rad"],
    )
    return mission_noise(bo105, traj, settings or _settings(), database=db)


def test_level_overflight_at_150_m_is_in_the_light_twin_band(
    bo105, bo105_database, straight_trajectory, trimmed_flight
):
    # ICAO Annex 16 Vol I Chapter 8 overflight: 150 m, level, microphone on the track. The band is
    # [80, 93] EPNdB. Upper end (published): the Chapter 8 overflight limit at 2 500 kg, 8.4.1.2:
    # 108 EPNdB at 80 000 kg, -3 EPNdB per halving of mass -> 93 (Annex 16 Vol I text, amendment of
    # 24/11/05, transcribed at http://www.aero.cn/2010/0717/10715_22.html). For comparison, the 14 CFR 36
    # H36.305 Stage 3 flyover limit (104 EPNdB at 80 000 kg, -3 per halving -> 89 at 2 500 kg; trade-offs
    # of at most 3 EPNdB at one point, 4 in sum; http://www.faraim.org/faa/far/14CFR/vol1/part36/69/pdf.txt)
    # and the French 1982 rule (105 -> 90 at 2 500 kg; arrete du 13 avril 1982, art. 3, in
    # etalab/lois-non-codifiees-et-reglements-francais). Lower end 80 = Stage 3 limit less 9 dB: still
    # engineering judgement: no certificated level of the Bo105, EC135, BK117 or A109 (EASA TCDSN
    # database, FAA AC 36-1H) was found in any stored public source (docs/validation.md).
    r = _fly(bo105, bo105_database, straight_trajectory, trimmed_flight, 110.0, 150.0)
    epnl = r.microphones["centre"]["epnl_db"]
    print(
        f"overflight 150 m 110 kt: centre {epnl:.1f}, 150 m side {r.microphones['side']['epnl_db']:.1f} EPNdB"
    )
    assert 80.0 <= epnl <= 93.0, epnl
    assert r.microphones["side"]["epnl_db"] < epnl


def test_epnl_under_the_track_falls_as_height_rises(
    bo105, bo105_database, straight_trajectory, trimmed_flight
):
    values = [
        _fly(bo105, bo105_database, straight_trajectory, trimmed_flight, 80.0, h).microphones["centre"][
            "epnl_db"
        ]
        for h in (150.0, 300.0, 600.0)
    ]
    print("EPNL at 150/300/600 m:", np.round(values, 1))
    assert values[0] > values[1] + 2.0 > values[2] + 4.0, values


def test_moving_the_track_1_km_sideways_lowers_the_area_epnl(
    bo105, bo105_database, straight_trajectory, trimmed_flight
):
    over = _fly(bo105, bo105_database, straight_trajectory, trimmed_flight, 80.0, 300.0)
    aside = _fly(bo105, bo105_database, straight_trajectory, trimmed_flight, 80.0, 300.0, east_m=1000.0)
    print(f"area EPNL over {over.area_epnl_db['town']:.1f}, 1 km aside {aside.area_epnl_db['town']:.1f}")
    assert aside.area_epnl_db["town"] < over.area_epnl_db["town"] - 3.0
    assert aside.area_sel_db["town"] < over.area_sel_db["town"]
    assert over.area_epnl_energy_db["town"] >= over.area_epnl_db["town"]


@pytest.mark.parametrize("speed_kt", [60.0, 70.0, 80.0])
def test_six_degree_descent_is_louder_than_level_flight_bvi(
    bo105, bo105_database, straight_trajectory, trimmed_flight, speed_kt
):
    level = _fly(bo105, bo105_database, straight_trajectory, trimmed_flight, speed_kt, 150.0, duration_s=60.0)
    descent = _fly(
        bo105,
        bo105_database,
        straight_trajectory,
        trimmed_flight,
        speed_kt,
        150.0,
        gamma_deg=-6.0,
        duration_s=60.0,
    )
    d, lv = descent.microphones["centre"]["epnl_db"], level.microphones["centre"]["epnl_db"]
    print(f"{speed_kt} kt: level {lv:.1f}, 6 deg descent {d:.1f} EPNdB")
    assert d > lv + 1.0


def test_area_epnl_is_smooth_in_altitude_and_lateral_position(
    bo105, bo105_database, straight_trajectory, trimmed_flight
):
    heights = np.linspace(300.0, 320.0, 11)
    by_height = [
        _fly(bo105, bo105_database, straight_trajectory, trimmed_flight, 80.0, h).area_epnl_db["town"]
        for h in heights
    ]
    offsets = np.linspace(0.0, 100.0, 11)
    by_offset = [
        _fly(bo105, bo105_database, straight_trajectory, trimmed_flight, 80.0, 300.0, east_m=x).area_epnl_db[
            "town"
        ]
        for x in offsets
    ]
    print("max steps height/offset:", np.max(np.abs(np.diff(by_height))), np.max(np.abs(np.diff(by_offset))))
    assert np.max(np.abs(np.diff(by_height))) <= 0.1, np.diff(by_height)
    assert np.max(np.abs(np.diff(by_offset))) <= 0.1, np.diff(by_offset)
    assert by_height[0] > by_height[-1]  # and they do respond


def test_area_metric_is_converged_to_0_1_db(bo105, bo105_database, straight_trajectory, trimmed_flight):
    flight = (bo105, bo105_database, straight_trajectory, trimmed_flight, 80.0, 300.0)
    coarse = _fly(*flight, east_m=300.0)
    fine = _fly(*flight, east_m=300.0, settings=_settings(area_points=1024))
    assert abs(coarse.area_epnl_db["town"] - fine.area_epnl_db["town"]) <= 0.1


def test_grid_fields_for_contours(bo105, bo105_database, straight_trajectory, trimmed_flight):
    r = _fly(bo105, bo105_database, straight_trajectory, trimmed_flight, 80.0, 300.0,
             settings=_settings(grid={"n_lat": 12, "n_lon": 9, "margin_m": 1000}))
    assert r.grid["epnl_db"].shape == (12, 9) and r.grid["lat_deg"].shape == (12, 9)
    row = r.grid["epnl_db"][6]
    assert np.argmax(row) in (3, 4, 5)  # loudest near the track (grid centre column)


@pytest.mark.parametrize(
    "edit,key",
    [
        (lambda t: t.pop("mass_kg"), "trajectory.mass_kg"),
        (lambda t: t.__setitem__("height_m", t["height_m"] - 1000.0), "trajectory.height_m"),
        (lambda t: t.__setitem__("time_s", t["time_s"][::-1].copy()), "trajectory.time_s"),
        (lambda t: t.__setitem__("airspeed_m_s", t["airspeed_m_s"][:-1]), "trajectory.airspeed_m_s"),
    ],
)
def test_bad_trajectories_raise_input_error(bo105, bo105_database, straight_trajectory, edit, key):
    traj = straight_trajectory()
    edit(traj)
    with pytest.raises(InputError) as info:
        mission_noise(bo105, traj, _settings(), database=bo105_database)
    assert info.value.key == key


def test_adaptive_stride_agrees_with_full_evaluation(bo105, bo105_database, straight_trajectory,
                                                     trimmed_flight, monkeypatch):
    from simulators.rotorcraft.noise import exposure

    settings = _settings(grid={"n_lat": 15, "n_lon": 15, "margin_m": 4000})
    fast = _fly(bo105, bo105_database, straight_trajectory, trimmed_flight, 90.0, 300.0, settings=settings,
                duration_s=400.0)
    monkeypatch.setattr(exposure, "STRIDE_DIVISOR", 1e9)      # every sample, 0.5 s records everywhere
    monkeypatch.setattr(exposure, "MAX_RECORD_STRIDE", 1)
    full = _fly(bo105, bo105_database, straight_trajectory, trimmed_flight, 90.0, 300.0, settings=settings,
                duration_s=400.0)
    # rows of observers abeam the middle of the flight (not where the trajectory starts or stops)
    # (observers abeam the ends of a trajectory that starts and stops in mid-air differ more: the
    # truncated history is sampled differently there)
    rows = slice(5, 11)
    for metric, tolerance in (("epnl_db", 0.15), ("sel_db", 0.15), ("lamax_db", 0.25)):
        diff = np.abs(fast.grid[metric] - full.grid[metric])[rows]
        print(metric, "max |strided - full|", float(np.nanmax(diff)))
        assert np.nanmax(diff) <= tolerance, metric


def test_two_ray_ground_lies_between_free_field_and_pressure_doubling(bo105, bo105_database,
                                                                      straight_trajectory, trimmed_flight):
    levels = {g: _fly(bo105, bo105_database, straight_trajectory, trimmed_flight, 80.0, 150.0,
                      settings=_settings(ground=g)).microphones["centre"]["epnl_db"]
              for g in ("none", "two_ray", "hard")}
    print("EPNL by ground model:", levels)
    assert levels["hard"] - levels["none"] == pytest.approx(6.0, abs=1.0)   # +6.02 dB in every band
    assert levels["none"] < levels["two_ray"] < levels["hard"] + 0.5
