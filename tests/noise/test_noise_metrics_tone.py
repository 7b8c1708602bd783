"""Tone correction (14 CFR 36 A36.4.3.1, Table A36-2) against the standard's own definitions."""

import numpy as np
import pytest

from simulators.rotorcraft.noise.tone_correction import table_a36_2, tone_correction_db


def test_flat_spectrum_gets_no_tone_correction():
    assert tone_correction_db(np.full(24, 70.0)) == 0.0


def test_smooth_sloping_spectrum_gets_no_tone_correction():
    assert tone_correction_db(np.linspace(80.0, 50.0, 24)) == pytest.approx(0.0, abs=1e-12)


# (band index, frequency row, F, expected C) for every row of Table A36-2. A single band protruding by
# F > 2.5 dB above a flat spectrum is encircled in step 3 and replaced by its neighbours' mean, so the
# level difference of step 8 is exactly F.
ROWS = [
    (7, "50-500 Hz", 2.7, 2.7 / 3 - 0.5),        # 250 Hz, 1.5 <= F < 3
    (7, "50-500 Hz", 10.0, 10.0 / 6),            # 3 <= F < 20
    (7, "50-500 Hz", 25.0, 10.0 / 3),            # F >= 20
    (13, "500-5000 Hz", 2.7, 2 * 2.7 / 3 - 1),   # 1 kHz
    (13, "500-5000 Hz", 10.0, 10.0 / 3),
    (13, "500-5000 Hz", 25.0, 20.0 / 3),
    (10, "500-5000 Hz", 10.0, 10.0 / 3),         # 500 Hz belongs to the middle row
    (20, "500-5000 Hz", 10.0, 10.0 / 3),         # 5 kHz belongs to the middle row
    (22, "5-10 kHz", 2.7, 2.7 / 3 - 0.5),        # 8 kHz
    (22, "5-10 kHz", 10.0, 10.0 / 6),
    (22, "5-10 kHz", 25.0, 10.0 / 3),
    (23, "5-10 kHz", 10.0, 10.0 / 6),            # 10 kHz: band 24 rule of step 4
]


@pytest.mark.parametrize("band,row,f_db,expected", ROWS)
def test_protruding_tone_gets_tabulated_correction(band, row, f_db, expected):
    spl = np.full(24, 70.0)
    spl[band] += f_db
    assert tone_correction_db(spl) == pytest.approx(expected, abs=1e-9)


def test_a_protrusion_whose_slope_change_is_5_db_or_less_is_not_encircled():
    # Step 2 encircles a slope only when it changes by MORE than 5 dB. A 2.4 dB bump at 1 kHz on a flat
    # spectrum changes the slope by 2.4, -4.8 and 2.4 dB: nothing is encircled, and the background of
    # steps 5-7 rises by s_bar(12) = 2.4 / 3 = 0.8 dB at bands 13-15, so step 8 gives F(14) = 1.6 dB and
    # C = 2 F / 3 - 1 = 1/15 dB (500-5 000 Hz row). At 2.6 dB the change is 5.2 > 5 and F = 2.6 exactly
    # (the ROWS above).
    spl = np.full(24, 70.0)
    spl[13] += 2.4
    assert tone_correction_db(spl) == pytest.approx(2 * 1.6 / 3 - 1, abs=1e-9)


def test_table_rows_directly_and_threshold():
    assert table_a36_2(1.4, 1000.0) == 0.0
    assert table_a36_2(1.5, 1000.0) == pytest.approx(0.0)
    assert table_a36_2(2.0, 100.0) == pytest.approx(2.0 / 3 - 0.5)
    assert table_a36_2(2.0, 2000.0) == pytest.approx(4.0 / 3 - 1)
    assert table_a36_2(19.0, 6300.0) == pytest.approx(19.0 / 6)
    assert table_a36_2(40.0, 3150.0) == pytest.approx(20.0 / 3)


def test_vectorised_over_time():
    spl = np.full((3, 24), 70.0)
    spl[1, 13] += 10.0
    np.testing.assert_allclose(tone_correction_db(spl), [0.0, 10.0 / 3, 0.0])


def test_bands_50_and_63_hz_are_not_tone_corrected():
    spl = np.full(24, 70.0)
    spl[0] += 20.0   # the procedure starts at band 3 (80 Hz)
    assert tone_correction_db(spl) == 0.0
