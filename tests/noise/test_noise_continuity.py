"""Continuity of the noise model in the design variables (issue 12): source levels across the former
quantisation of the flight condition, the duration correction's 10 dB-down ends, and EPNL of a flyover
under small speed steps against its analytic scaling."""

import numpy as np
import pytest

from simulators.rotorcraft.noise.bands import N_BANDS
from simulators.rotorcraft.noise.epnl import ten_db_down_edge_weight as edge_weight
from simulators.rotorcraft.noise.hemisphere import HemisphereDatabase
from simulators.rotorcraft.noise.mission_noise import mission_noise
from simulators.rotorcraft.noise.settings import parse_noise_settings


def _linear_database():
    """Levels linear in airspeed (0.5 dB per m/s) and flight-path angle (20 dB per rad), the same in
    every direction and band: bilinear interpolation reproduces them exactly."""
    v = np.array([0.0, 40.0, 80.0])
    g = np.array([-0.2, 0.0, 0.2])
    spl = 60.0 + 0.5 * v[:, None] + 20.0 * g[None, :]
    return HemisphereDatabase(
        airspeed_m_s=v, flight_path_angle_rad=g, elevation_rad=np.radians([0.0, 45.0, 90.0]),
        azimuth_rad=np.radians(np.arange(0, 360, 90.0)),
        spl_db=np.broadcast_to(spl[:, :, None, None, None], (3, 3, 3, 4, N_BANDS)).copy(),
        thrust_N=np.full((3, 3), 2.0e4), thrust_slope_db=np.zeros((3, 3, N_BANDS)), reference_radius_m=1.0)


@pytest.mark.parametrize("centre", [25.725, 30.025, 12.3])
def test_source_levels_are_continuous_in_airspeed(centre):
    # 25.725 and 30.025 m/s lie on 0.05 m/s quantum boundaries of the former rounding (a 0.025 dB step
    # there: 0.5 dB per m/s x 0.05 m/s); the levels must follow 60 + 0.5 V to rounding on both sides.
    db = _linear_database()
    v = centre + np.array([-1e-9, 0.0, 1e-9, 1e-4, 0.013])
    out = db.spectra(v, 0.0, np.radians(30.0), np.radians(10.0))
    np.testing.assert_allclose(out, (60.0 + 0.5 * v)[:, None] * np.ones(N_BANDS), rtol=0, atol=1e-9)


def test_source_levels_are_continuous_in_flight_path_angle():
    db = _linear_database()
    quantum = np.radians(0.02)
    g = 3.5 * quantum + np.array([-1e-12, 1e-12, 1e-7])        # a former rounding boundary
    out = db.spectra(30.0, g, np.radians(60.0), 0.0)[:, 0]
    np.testing.assert_allclose(out, 60.0 + 15.0 + 20.0 * g, rtol=0, atol=1e-9)


def test_edge_weight_interpolates_the_closest_record_rule():
    # A36.4.5.5: the record closest to PNLTM - 10 bounds the interval; its linear interpolation in the
    # crossing's place x: weight 1 - x of the record outside, 1 when it reaches the threshold.
    assert edge_weight(90.0, 80.0, 80.0) == pytest.approx(1.0)
    assert edge_weight(80.0, 70.0, 80.0) == pytest.approx(0.0)
    assert edge_weight(90.0, 79.0, 80.0) == pytest.approx(1.0 - 1.0 / 11.0)
    assert edge_weight(90.0, 70.0, 80.0) == pytest.approx(0.5)


def test_flyover_epnl_is_smooth_in_speed_and_follows_minus_10_log_v(omni_database, straight_trajectory):
    # A direction- and condition-independent source on a fixed straight path: flying it at speed V
    # compresses the time history by V, so EPNL = const - 10 log10 V (exactly, but for the reception
    # delay r / c, which does not scale with V: it matters for the far microphones, so the slope is checked
    # within 700 m of the track). Over steps h = 1e-3 m/s at 40 m/s the first difference must be
    # -10 h / (ln 10 V) to 10 % and the second difference within 10 x its analytic value
    # 10 h^2 / (ln 10 V^2) = 2.7e-9 dB:
    # no steps (the former float32 spectra, quantised conditions, stride switches and 10 dB-down
    # records entering whole gave second differences of 3e-6 .. 6e-6 dB here).
    db = omni_database(90.0 - 0.5 * np.abs(np.arange(N_BANDS) - 12.0))
    mics = [{"name": f"m{k}", "lat_deg": 59.3, "lon_deg": 18.0 + 0.004 * k, "height_m": 1.2}
            for k in range(6)]
    settings = parse_noise_settings({"microphones": mics}, None, "noise")
    v0, h = 40.0, 1e-3
    epnl = np.array([[r.microphones[m["name"]]["epnl_db"] for m in mics] for r in (
        mission_noise(None, straight_trajectory(height_m=150.0, speed_m_s=v0 + i * h, duration_s=400.0, n=81),
                      settings, database=db) for i in range(9))])
    slope = -10.0 / (np.log(10.0) * v0)
    curvature = 10.0 / (np.log(10.0) * v0**2)
    first, second = np.diff(epnl, axis=0), np.diff(epnl, 2, axis=0)
    print("max |2nd diff|", np.abs(second).max(), "bound", 10 * curvature * h**2)
    np.testing.assert_allclose(first[:, :4] / h, slope, rtol=0.1)
    assert np.abs(second).max() <= 10.0 * curvature * h**2
