"""PNL and A-weighting against the definitions of 14 CFR 36 A36.4.2 / Table A36-3 and IEC 61672-1."""

import numpy as np
import pytest

from simulators.rotorcraft.noise import bands, pnl


def _single(band_index, level):
    spl = np.full(24, -np.inf)
    spl[band_index] = level
    return spl


def test_40_db_at_1khz_alone_is_one_noy_and_pnl_40():
    spl = _single(13, 40.0)                       # band 14 = 1 kHz
    n = pnl.noy(spl)
    assert n[13] == pytest.approx(1.0, abs=1e-12)
    assert np.all(n[np.arange(24) != 13] == 0.0)
    assert pnl.pnl(spl) == pytest.approx(40.0, abs=1e-9)


def test_noy_branch_values_at_the_table_break_points():
    # At SPL(b) n = 1, at SPL(e) n = 0.3, at SPL(d) n = 0.1, below SPL(d) n = 0 (Table A36-3 formulas).
    for i in range(24):
        assert pnl.noy(_single(i, pnl.SPL_B[i]))[i] == pytest.approx(1.0)
        assert pnl.noy(_single(i, pnl.SPL_E[i]))[i] == pytest.approx(0.3)
        assert pnl.noy(_single(i, pnl.SPL_D[i]))[i] == pytest.approx(0.1)
        assert pnl.noy(_single(i, pnl.SPL_D[i] - 0.01))[i] == 0.0


def test_table_a36_3_is_continuous_at_its_break_points():
    """The noy curves of Table A36-3 are continuous: each slope is fixed by the break points it joins,
    M(d) = log10(0.3 / 0.1) / (SPL(e) - SPL(d)), M(e) = log10(1 / 0.3) / (SPL(b) - SPL(e)) and, where
    the M(c) branch exists, M(b) (SPL(a) - SPL(b)) = M(c) (SPL(a) - SPL(c)). The standard prints the
    slopes to 6 digits, so a mistyped break point or slope of any band shows here (the test above only
    reads the tables back through the formulas)."""
    span_de = pnl.SPL_E - pnl.SPL_D
    span_eb = pnl.SPL_B - pnl.SPL_E
    np.testing.assert_allclose(pnl.M_D, np.log10(3.0) / span_de, rtol=2e-5)
    np.testing.assert_allclose(pnl.M_E, (1.0 - np.log10(3.0)) / span_eb, rtol=2e-5)
    mc = np.isfinite(pnl.SPL_A)
    np.testing.assert_allclose(pnl.M_B[mc] * (pnl.SPL_A[mc] - pnl.SPL_B[mc]),
                               pnl.M_C[mc] * (pnl.SPL_A[mc] - pnl.SPL_C[mc]), atol=1e-3)
    assert mc.nonzero()[0].tolist() == [0, 1, 2, 3, 4, 5, 6, 7, 8, 22, 23]   # 50-315 Hz, 8 and 10 kHz
    # and the noy function itself is continuous through SPL(e), SPL(b) and SPL(a) in every band
    for i in range(24):
        for edge in (pnl.SPL_E[i], pnl.SPL_B[i], pnl.SPL_A[i]):
            if np.isfinite(edge):
                below, above = pnl.noy(_single(i, edge - 1e-7))[i], pnl.noy(_single(i, edge))[i]
                assert above == pytest.approx(below, rel=1e-3), (i, edge)   # 6-digit slopes


def test_noy_doubles_every_10_db_above_40_at_1khz_and_pnl_follows():
    # M(b) = 0.030103 = log10(2)/10: +10 dB doubles the noisiness; PNL rises 10 PNdB.
    assert pnl.noy(_single(13, 50.0))[13] == pytest.approx(2.0, rel=1e-4)
    assert pnl.pnl(_single(13, 50.0)) == pytest.approx(50.0, abs=1e-3)


def test_low_band_high_level_uses_mc_branch():
    # 50 Hz at 100 dB >= SPL(a) = 91: n = 10^(0.030103 (100 - 52)).
    assert pnl.noy(_single(0, 100.0))[0] == pytest.approx(10 ** (0.030103 * 48.0))


def test_total_noisiness_combination():
    n = np.zeros(24)
    n[[5, 10, 15]] = [1.0, 2.0, 4.0]
    assert pnl.total_noisiness(n) == pytest.approx(0.85 * 4.0 + 0.15 * 7.0)


def test_a_weighting_matches_iec_61672_table():
    # IEC 61672-1:2013 Table 3, A-weighting at the nominal frequencies (rounded to 0.1 dB).
    table = [-30.2, -26.2, -22.5, -19.1, -16.1, -13.4, -10.9, -8.6, -6.6, -4.8, -3.2, -1.9, -0.8, 0.0,
             0.6, 1.0, 1.2, 1.3, 1.2, 1.0, 0.5, -0.1, -1.1, -2.5]
    np.testing.assert_allclose(bands.A_WEIGHT_DB, table, atol=0.051)


def test_band_frequencies():
    assert bands.EXACT_HZ[13] == pytest.approx(1000.0)
    np.testing.assert_allclose(bands.EXACT_HZ, bands.NOMINAL_HZ, rtol=0.03)
