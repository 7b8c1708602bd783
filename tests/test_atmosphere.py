"""ISA against the tabulated standard atmosphere (ICAO Doc 7488 / ISO 2533)."""

import numpy as np
import pytest

from simulators.rotorcraft.atmosphere import isa


@pytest.mark.parametrize(
    "h_m, T_K, p_Pa, rho",
    [
        (0.0, 288.15, 101325.0, 1.2250),
        (1000.0, 281.65, 89874.6, 1.1117),
        (5000.0, 255.65, 54019.9, 0.73612),
        (11000.0, 216.65, 22632.1, 0.36392),
        (15000.0, 216.65, 12044.6, 0.19367),
    ],
)
def test_isa_table(h_m, T_K, p_Pa, rho):
    atm = isa(h_m)
    assert atm.temperature_K == pytest.approx(T_K, abs=0.01)
    assert atm.pressure_Pa == pytest.approx(p_Pa, rel=2e-4)
    assert atm.density_kg_m3 == pytest.approx(rho, rel=5e-4)


def test_isa_deviation_keeps_pressure_and_lowers_density():
    std, hot = isa(1000.0), isa(1000.0, isa_dev_K=20.0)
    assert hot.temperature_K == pytest.approx(281.65 + 20.0, abs=1e-9)   # ISA + 20 K at 1 000 m
    assert hot.speed_of_sound_m_s == pytest.approx(np.sqrt(1.4 * 287.05287 * 301.65), rel=1e-9)
    assert hot.pressure_Pa == pytest.approx(std.pressure_Pa)
    assert hot.density_kg_m3 == pytest.approx(std.density_kg_m3 * std.temperature_K / hot.temperature_K)


def test_isa_vectorised_and_range():
    atm = isa(np.array([0.0, 3000.0]), isa_dev_K=np.array([0.0, 10.0]))
    assert atm.speed_of_sound_m_s.shape == (2,)
    assert atm.speed_of_sound_m_s[0] == pytest.approx(340.294, abs=0.01)
    with pytest.raises(ValueError):
        isa(25000.0)
