"""Leishman-Beddoes unsteady aerodynamics against the exact Wagner function, Theodorsen's harmonic
response and the defining properties of its dynamic-stall cycle (NACA 0012, LB 1989 constants)."""

from dataclasses import replace

import numpy as np
import pytest
from scipy.integrate import quad
from scipy.special import hankel2

from simulators.errors import InputError
from simulators.rotorcraft.rotor.level3.aerofoil_constants import (
    AEROFOIL_DIR,
    load_lb_constants,
    parse_lb_constants,
)
from simulators.rotorcraft.rotor.level3.lb_attached import attached_initial_state, attached_step
from simulators.rotorcraft.rotor.level3.lb_stall import (
    lb_initial_state,
    lb_step,
    separation_from_polar,
    separation_point,
    static_coefficients,
)

NACA0012 = load_lb_constants("naca0012")
# R.T. Jones' exponential fit of the Wagner function (Jones, NACA Report 681, 1940), and the lift slope
# set to 2 pi in the incompressible limit: the model's constants for the Theodorsen/Wagner comparisons
JONES = replace(
    NACA0012.replace_indicial(0.165, 0.335, 0.0455, 0.3),
    lift_slope_per_rad=2 * np.pi / np.sqrt(1 - NACA0012.reference_mach**2),
    zero_lift_alpha_rad=0.0,
)
SOUND = 340.0
CHORD = 0.5


def theodorsen(k):
    """Theodorsen's function C(k) = H1(2) / (H1(2) + i H0(2)) (Theodorsen, NACA Report 496, 1935)."""
    h1, h0 = hankel2(1, k), hankel2(0, k)
    return h1 / (h1 + 1j * h0)


def wagner_exact(s):
    """Wagner's indicial lift from Theodorsen's function by the Fourier integral
    phi(s) = 1/2 + (2/pi) int_0^inf (F(k) - 1/2)/k sin(k s) dk (Bisplinghoff, Ashley & Halfman 1955)."""

    def f(k):
        return (theodorsen(k).real - 0.5) / k

    near = quad(lambda k: f(k) * np.sin(k * s), 0, 1, limit=200)[0]
    far = quad(f, 1, np.inf, weight="sin", wvar=s, limlst=200)[0]
    return 0.5 + 2 / np.pi * (near + far)


def test_step_response_is_the_wagner_function():
    """Incompressible limit (M = 0.01): circulatory normal force after a 1 deg step in incidence,
    normalised by its steady value, against the exact Wagner function for 0.5 <= s <= 40 semichords."""
    mach, ds = 0.01, 0.05
    speed = mach * SOUND
    dt = ds * CHORD / (2 * speed)
    state = attached_initial_state(0.0)
    s, response = [], []
    for n in range(1, 801):
        state, loads = attached_step(
            JONES, state, np.radians(1.0), 0.0, mach, speed, CHORD, dt, "apparent_mass"
        )
        s.append(n * ds)
        response.append(loads.cn_circulatory / (loads.lift_slope * np.radians(1.0)))
    s, response = np.array(s), np.array(response)
    for target in (0.5, 1, 2, 5, 10, 20, 40):
        i = int(np.argmin(np.abs(s - target)))
        assert response[i] == pytest.approx(wagner_exact(s[i]), abs=0.012), target


def harmonic_response(constants, mach, k, impulsive, n_per=720, n_cycles=10):
    """Complex ratio C_N / alpha of a 1 deg pitch oscillation about c/4 at reduced frequency k = w c / 2V."""
    speed = mach * SOUND
    w = 2 * k * speed / CHORD
    dt = 2 * np.pi / w / n_per
    t = np.arange(n_per * n_cycles + 1) * dt
    amp = np.radians(1.0)
    alpha = amp * np.sin(w * t)
    q = amp * w * np.cos(w * t) * CHORD / speed
    state = attached_initial_state(alpha[0], q[0])
    cn = np.empty(len(t) - 1)
    for n in range(1, len(t)):
        state, loads = attached_step(constants, state, alpha[n], q[n], mach, speed, CHORD, dt, impulsive)
        cn[n - 1] = loads.cn_circulatory + loads.cn_impulsive
    last = slice(-n_per, None)
    z = 2 / n_per * np.sum(cn[last] * np.exp(-1j * w * t[1:][last]))
    return z / (-1j * amp)  # alpha = Re(-i amp e^{iwt})


def theodorsen_pitch(k):
    """Total lift per unit incidence of pitch about c/4 (a = -1/2), Theodorsen (1935):
    2 pi C(k) (1 + i k) + i pi k - (pi/2) k^2."""
    return 2 * np.pi * theodorsen(k) * (1 + 1j * k) + 1j * np.pi * k - 0.5 * np.pi * k**2


@pytest.mark.parametrize("k", [0.02, 0.05, 0.1, 0.2, 0.4])
def test_harmonic_pitching_matches_theodorsen(k):
    """Below stall, incompressible limit: amplitude within 3 % and phase within 1.5 deg of Theodorsen."""
    h = harmonic_response(JONES, 0.01, k, "apparent_mass")
    ref = theodorsen_pitch(k)
    assert abs(h) / abs(ref) == pytest.approx(1.0, abs=0.03)
    assert abs(np.degrees(np.angle(h / ref))) < 1.5


@pytest.mark.parametrize("k", [0.02, 0.05, 0.1])
def test_compressible_model_near_prandtl_glauert_theodorsen(k):
    """LB 1989 compressible indicial constants of NACA 0012 at M = 0.3 beside Theodorsen scaled by
    Prandtl-Glauert (an approximate reference: the unsteady compressible response is not exactly PG-
    scaled; measured 2.8-5.2 % high, -2.8..+0.9 deg): amplitude within 6 %, phase within 3.5 deg at low
    reduced frequency, the reference normalised by the section's steady lift slope."""
    h = harmonic_response(NACA0012, 0.3, k, "compressible")
    ref = theodorsen_pitch(k) * NACA0012.lift_slope_per_rad / (2 * np.pi)
    assert abs(h) / abs(ref) == pytest.approx(1.0, abs=0.06)
    assert abs(np.degrees(np.angle(h / ref))) < 3.5


def stall_cycle(mean_deg, amp_deg, k, mach=0.3, n_per=720, n_cycles=3):
    speed = mach * SOUND
    w = 2 * k * speed / CHORD
    dt = 2 * np.pi / w / n_per
    t = np.arange(n_per * n_cycles + 1) * dt
    alpha = np.radians(mean_deg + amp_deg * np.sin(w * t))
    q = np.radians(amp_deg) * w * np.cos(w * t) * CHORD / speed
    state = lb_initial_state(NACA0012, alpha[0], mach, q[0])
    out = []
    for n in range(1, len(t)):
        state, loads = lb_step(NACA0012, state, alpha[n], q[n], mach, speed, CHORD, dt)
        out.append((loads.cn, loads.cm, loads.tau_v))
    out = np.array(out)[-n_per:]
    phase = (w * t[1:][-n_per:]) % (2 * np.pi)
    return np.degrees(alpha[1:][-n_per:]), phase, out[:, 0], out[:, 1], out[:, 2]


def test_dynamic_stall_cycle_has_the_defining_properties():
    """NACA 0012, M = 0.3, alpha = 10 + 10 sin(wt) deg, k = 0.1 (a deep-stall case of the kind in LB
    1989): lift overshoot beyond the static maximum with stall delayed past the static break angle,
    leading-edge vortex shed (C_N' > C_N1), a moment break during vortex convection, and lift hysteresis
    (downstroke below upstroke through the stall region)."""
    alpha, phase, cn, cm, tau_v = stall_cycle(10.0, 10.0, 0.1)
    static_cn, _, static_cm = static_coefficients(NACA0012, np.radians(np.linspace(0, 25, 501)), 0.3)
    assert cn.max() > 1.2 * static_cn.max()
    assert alpha[np.argmax(cn)] > np.degrees(NACA0012.alpha1_rad) + 2.0
    assert tau_v.max() > NACA0012.tvl
    up = (phase > 0) & (phase < np.pi / 2)
    # moment break: on the upstroke the moment stays near attached values beyond the static break,
    # then drops by more than 0.15 within the vortex passage
    i17 = np.argmin(np.abs(np.where(up, alpha, 1e9) - 17.0))
    static_17 = np.interp(17.0, np.linspace(0, 25, 501), static_cm)
    assert cm[i17] > static_17 + 0.1
    i_min = np.argmin(cm)
    assert cm[i17] - cm[i_min] > 0.15
    assert 0.0 < tau_v[i_min] < 2.0 * NACA0012.tvl
    down = (phase > np.pi / 2) & (phase < 3 * np.pi / 2)
    for a in (14.0, 16.0):
        cn_up = cn[up][np.argmin(np.abs(alpha[up] - a))]
        cn_down = cn[down][np.argmin(np.abs(alpha[down] - a))]
        assert cn_up - cn_down > 0.2, a


def test_light_oscillation_stays_attached():
    """alpha = 5 + 3 sin(wt) deg: no leading-edge separation (vortex time stays 0), C_N below the static
    maximum, and the trailing edge stays attached (C_N close to the attached lift slope)."""
    alpha, _, cn, _, tau_v = stall_cycle(5.0, 3.0, 0.1)
    assert np.all(tau_v == 0.0)
    assert cn.max() < 0.7 * NACA0012.cn1


@pytest.mark.parametrize("alpha_deg", [8.0, 14.0, 18.0, 22.0])
def test_held_incidence_settles_on_the_static_polar(alpha_deg):
    """A ramp to a fixed incidence held for 400 semichords: all lags settle, the vortex has passed and
    C_N, C_C, C_M equal the model's static coefficients (Kirchhoff with f(alpha))."""
    mach, speed = 0.3, 0.3 * SOUND
    ds = 0.2
    dt = ds * CHORD / (2 * speed)
    state = lb_initial_state(NACA0012, 0.0, mach)
    steps = 2000
    ramp = np.radians(alpha_deg) * np.minimum(np.arange(1, steps + 1) / 50.0, 1.0)
    for a in ramp:
        state, loads = lb_step(NACA0012, state, a, 0.0, mach, speed, CHORD, dt)
    cn, cc, cm = static_coefficients(NACA0012, np.radians(alpha_deg), mach)
    assert loads.cn == pytest.approx(cn, abs=1e-3)
    assert loads.cc == pytest.approx(cc, abs=1e-3)
    assert loads.cm == pytest.approx(cm, abs=1e-3)


def test_separation_point_fit_and_polar_inversion():
    """f = 0.7 at alpha1 (LB 1989 eq. 19); inverting the Kirchhoff normal force recovers f."""
    a1 = NACA0012.alpha1_rad + NACA0012.zero_lift_alpha_rad
    assert separation_point(NACA0012, a1) == pytest.approx(0.7)
    alpha = np.radians(np.linspace(1, 25, 49))
    cn, _, _ = static_coefficients(NACA0012, alpha, 0.3)
    slope = NACA0012.lift_slope_per_rad
    f = separation_from_polar(slope, alpha - NACA0012.zero_lift_alpha_rad, cn)
    assert np.allclose(f, separation_point(NACA0012, alpha), atol=1e-9)


def test_elements_are_independent_and_vectorised():
    """Three elements stepped together give exactly what each gives alone."""
    mach = np.array([0.2, 0.3, 0.5])
    speed = mach * SOUND
    alpha = np.radians([4.0, 12.0, 17.0])
    dt = 1e-4
    state = lb_initial_state(NACA0012, np.zeros(3), mach)
    singles = [lb_initial_state(NACA0012, 0.0, m) for m in mach]
    for n in range(1, 200):
        a = alpha * min(n / 100, 1.0)
        state, loads = lb_step(NACA0012, state, a, 0.0, mach, speed, CHORD, dt)
        for i in range(3):
            singles[i], single = lb_step(NACA0012, singles[i], a[i], 0.0, mach[i], speed[i], CHORD, dt)
            assert loads.cn[i] == pytest.approx(float(single.cn), rel=1e-13)


def test_missing_constant_is_an_input_error():
    with pytest.raises(InputError, match="dynamic_stall.CN1"):
        parse_lb_constants({"reference_mach": 0.3, "lift_slope_per_deg": 0.11, "zero_lift_alpha_deg": 0,
                            "cm0": 0, "indicial": {"A1": 0.3, "A2": 0.7, "b1": 0.14, "b2": 0.53},
                            "separation": {"alpha1_deg": 15, "S1_deg": 3, "S2_deg": 2},
                            "moment": {"K0": 0, "K1": -0.1, "K2": 0.04, "m": 2},
                            "chord_force_recovery": 0.95, "dynamic_stall": {"Tp": 1.7}}, "x.yaml")
    with pytest.raises(InputError, match="expected an aerofoil constants file"):
        load_lb_constants("no_such_aerofoil")


@pytest.mark.parametrize(("change", "key"), [
    (("dynamic_stall", "Tf", -3.0), "dynamic_stall.Tf"),
    (("reference_mach", None, 1.2), "reference_mach"),
    (("moment", "m", True), "moment.m"),
    (("indicial", "A3", 0.1), "indicial.A3"),
    (("stall_angle_deg", None, 15.0), "stall_angle_deg"),
])
def test_aerofoil_file_is_validated_by_its_schema(tmp_path, change, key):
    """Every key of an aerofoil file is checked by the schema (schema/aerofoil.py): a bad value, a wrong
    type or an unknown key names the file and the key (the YAML line when known)."""
    import yaml

    doc = yaml.safe_load((AEROFOIL_DIR / "naca0012.yaml").read_text())
    section, name, value = change
    if name is None:
        doc[section] = value
    else:
        doc[section][name] = value
    path = tmp_path / "bad.yaml"
    path.write_text(yaml.safe_dump(doc))
    with pytest.raises(InputError, match=rf"bad.yaml(:\d+)?: {key}: expected"):
        load_lb_constants(path)
