"""Duration correction, EPNL and A-weighted metrics against their definitions (14 CFR 36 A36.3.7,
A36.4.5; Annex 16 Appendix 4)."""

import numpy as np
import pytest

from simulators.rotorcraft.noise import epnl


def test_constant_pnlt_lasting_exactly_10_s_gives_zero_duration_correction():
    pnlt = np.full(80, 60.0)
    pnlt[20:40] = 95.0               # 20 records of 0.5 s = 10 s; the rest 35 dB down
    assert epnl.duration_correction_db(pnlt, 0.5) == pytest.approx(0.0, abs=1e-12)
    assert epnl.epnl_from_pnlt_db(pnlt, 0.5) == pytest.approx(95.0)


def test_duration_correction_20_s_is_3_db():
    pnlt = np.full(100, 60.0)
    pnlt[20:60] = 90.0
    assert epnl.duration_correction_db(pnlt, 0.5) == pytest.approx(10 * np.log10(2.0))


def test_records_between_10_db_down_points_all_count():
    # Two 5 s plateaux separated by a 9 dB dip: the dip lies between the 10 dB-down points and counts.
    pnlt = np.full(60, 40.0)
    pnlt[10:20] = 90.0
    pnlt[20:30] = 81.0
    pnlt[30:40] = 90.0
    expected = 10 * np.log10((10 * 0.5 + 10 * 0.5 * 10 ** -0.9 + 10 * 0.5) / 10.0)
    assert epnl.duration_correction_db(pnlt, 0.5) == pytest.approx(expected)
    # Records more than 10 dB down outside the first/last points are excluded.
    pnlt2 = pnlt.copy()
    pnlt2[:10] = 79.0
    assert epnl.duration_correction_db(pnlt2, 0.5) == pytest.approx(expected)


def test_shoulders_less_than_10_db_down_count_and_those_more_do_not():
    # A36.4.5.1: the integral runs between the 10 dB-down points, so a 5 s shoulder 8 dB below a 10 s
    # plateau adds 5 s x 10^-0.8 to the 10 s; a 5 s shoulder 12 dB down on the other side adds nothing.
    pnlt = np.full(80, 40.0)
    pnlt[10:20] = 82.0               # 5 s, 8 dB down: counts
    pnlt[20:40] = 90.0               # 10 s at PNLTM
    pnlt[40:50] = 78.0               # 5 s, 12 dB down: does not count
    expected = 10 * np.log10((10.0 + 5.0 * 10 ** -0.8) / 10.0)
    assert epnl.duration_correction_db(pnlt, 0.5) == pytest.approx(expected, abs=1e-12)
    assert epnl.epnl_from_pnlt_db(pnlt, 0.5) == pytest.approx(90.0 + expected, abs=1e-12)


def test_slow_response_coefficient_of_a36_3_7():
    la = np.zeros(3) - np.inf
    la[0] = 80.0
    ls = epnl.slow_response_db(la, 0.5)
    # Ls(1) = 10 log10(0.60653 * 10^(Ls(0)/10)); Ls(0) = 10 log10(0.39347 * 10^8)
    assert ls[0] == pytest.approx(80 + 10 * np.log10(0.39347), abs=1e-4)
    assert ls[1] - ls[0] == pytest.approx(10 * np.log10(0.60653), abs=1e-4)


def test_sel_of_constant_level_for_10_s():
    la = np.full(200, 30.0)
    la[50:70] = 80.0                 # 10 s at 80 dB(A), far above the background
    assert epnl.sel_db(la, 0.5) == pytest.approx(80.0 + 10.0, abs=0.05)
    assert epnl.lamax_db(la, 0.5) == pytest.approx(80.0, abs=0.01)
    assert epnl.laeq_db(np.full(10, 70.0), 0.5) == pytest.approx(70.0)


def test_vectorised_over_observers():
    pnlt = np.full((2, 80), 50.0)
    pnlt[0, 20:40] = 90.0
    pnlt[1, 20:60] = 80.0
    np.testing.assert_allclose(epnl.epnl_from_pnlt_db(pnlt), [90.0, 80.0 + 10 * np.log10(2.0)])


def test_spectrum_metrics_of_a_1khz_plateau():
    spl = np.full((60, 24), -np.inf)
    spl[10:30, 13] = 60.0            # 60 dB at 1 kHz alone: 4 noy -> PNL 60, 10 s
    m = epnl.spectrum_metrics(spl, 0.5)
    assert m.pnltm_db == pytest.approx(60.0, abs=1e-3)
    assert m.epnl_db == pytest.approx(60.0, abs=1e-3)
