"""Lagrangian modal solution of rotating blades (Goulos 2012 section 3.2.2, Eqs. 3.30-3.38, Appendix B)
against independent references."""

import math
from pathlib import Path

import numpy as np
import pytest

from simulators.rotorcraft.modal import (
    blade_modes,
    lagrange_matrices,
    load_blade,
    mass_orthogonality,
    parse_blade,
)
from simulators.rotorcraft.modal.matrices import centrifugal_tension_per_omega2

DATA = Path(__file__).parent / "data"

# Uniform rotating cantilever (hub radius 0), flapwise bending: non-dimensional frequencies
# omega * sqrt(m L^4 / EI) against the rotation parameter lambda = Omega * sqrt(m L^4 / EI).
# Source: Wright, Smith, Thresher & Wang, "Vibration modes of centrifugally stiffened beams",
# J. Appl. Mech. 49 (1982) 197-202 (Frobenius series), identical to Hodges & Rutkowski, "Free vibration
# analysis of rotating beams by a variable-order finite-element method", AIAA J. 19 (1981) 1459-1466,
# Table 1; tabulated again in Banerjee, J. Sound Vib. 233 (2000) 857-875, Table 1.
#  lambda   mode 1    mode 2    mode 3
_WRIGHT_TABLE = """\
   0    3.5160   22.0345   61.6972
   1    3.6816   22.1810   61.8418
   2    4.1373   22.6149   62.2732
   3    4.7973   23.3203   62.9850
   4    5.5850   24.2734   63.9668
   5    6.4495   25.4461   65.2050
   6    7.3604   26.8091   66.6840
   7    8.2996   28.3341   68.3860
   8    9.2568   29.9954   70.2930
   9   10.2257   31.7705   72.3867
  10   11.2023   33.6404   74.6493
  11   12.1843   35.5887   77.0638
  12   13.1702   37.6031   79.6145
"""
WRIGHT_1982 = {int(row[0]): tuple(float(v) for v in row[1:])
               for row in (line.split() for line in _WRIGHT_TABLE.splitlines())}


def uniform_blade(support, e, *, ei_flap=3.0, ei_lag=3.0, mass=2.0, radius=1.0, spring=None, speed=1.0):
    hub = {"support": support}
    if spring is not None:
        hub["spring_N_m_per_rad"] = spring
    return parse_blade(
        {
            "blade_structure": {
                "radius_m": radius,
                "rotor_speed_rad_s": speed,
                "offset": e,
                "flap": hub,
                "lag": dict(hub),
                "stations": {
                    "r_over_R": [0.0, 1.0],
                    "mass_kg_per_m": [mass, mass],
                    "ei_flap_N_m2": [ei_flap] * 2,
                    "ei_lag_N_m2": [ei_lag] * 2,
                },
            }
        }
    )


def test_modal_non_rotating_uniform_cantilever_reproduces_bernoulli_euler():
    """Section 3.3.1 / Fig. 3.3: relative error in beta below 1e-4 for the first modes."""
    blade = load_blade(DATA / "uniform-cantilever.yaml")
    flap = blade_modes(blade, 0.0, n_modes=4)["flap"]
    beta_l = (flap.frequencies_rad_s * math.sqrt(2.0 / 3.0)) ** 0.5  # beta^4 = m omega^2 / EI, L = 1
    np.testing.assert_allclose(beta_l, [1.87510, 4.69409, 7.85476, 10.99554], rtol=1e-4)


@pytest.mark.parametrize("support,spring", [("hingeless", None), ("hinged", None), ("spring-hinged", 7.5)])
def test_modal_non_rotating_uniform_ten_modes_fig_3_3(support, spring):
    """Fig. 3.3: with the exact uniform-beam modes as assumed functions, the Lagrangian frequency
    parameters of the first 10 modes match Bernoulli-Euler theory (error below 1e-4); for the
    spring-hinged blade this checks the hub-spring matrix f_ij (Eq. 3.15c) as well. Reference roots:
    clamped-free (2k - 1) pi / 2 asymptotics, pinned-free (4k + 1) pi / 4, and the root-spring equation
    2 (1 + cos bl cosh bl) = (2 bl / kappa)(sin bl cosh bl - cos bl sinh bl) (the A.18 determinant
    expanded by hand) solved here independently."""
    from scipy.optimize import brentq

    blade = uniform_blade(support, 0.0, spring=spring)  # m = 2, EI = 3, L = 1
    flap = blade_modes(blade, 0.0, n_modes=10, n_assumed=12)["flap"]
    beta_l = (flap.frequencies_rad_s * math.sqrt(2.0 / 3.0)) ** 0.5
    if support == "hingeless":
        first = [1.87510407, 4.69409113, 7.85475744, 10.99554073]
        expected = first + [(2 * k - 1) * math.pi / 2 for k in range(5, 11)]
    elif support == "hinged":
        expected = [0.0, 3.92660231, 7.06858275, 10.21017612] + [
            (4 * k + 1) * math.pi / 4 for k in range(4, 10)
        ]
    else:
        kappa = spring * 1.0 / 3.0  # K L / EI

        def equation(x):  # det of Eq. (A.18) divided by -2 cosh(x): 1/cosh + cos - (x/kappa)(sin - cos tanh)
            return 1 / math.cosh(x) + math.cos(x) - x / kappa * (math.sin(x) - math.cos(x) * math.tanh(x))

        grid = np.linspace(0.05, 35.0, 7000)
        values = [equation(x) for x in grid]
        expected = [
            brentq(equation, a, b)
            for a, b, fa, fb in zip(grid[:-1], grid[1:], values[:-1], values[1:], strict=True)
            if fa * fb < 0
        ][:10]
    np.testing.assert_allclose(beta_l, expected, rtol=1e-4)


@pytest.mark.parametrize("lam", sorted(WRIGHT_1982))
def test_modal_rotating_uniform_cantilever_against_wright_1982(lam):
    blade = load_blade(DATA / "uniform-cantilever.yaml")  # m = 2 kg/m, EI = 3 N m^2, L = 1 m
    reference_rad_s = math.sqrt(3.0 / 2.0)  # sqrt(EI / (m L^4))
    flap = blade_modes(blade, lam * reference_rad_s, n_modes=3)["flap"]
    np.testing.assert_allclose(flap.frequencies_rad_s / reference_rad_s, WRIGHT_1982[lam], rtol=5e-3)
    # the method is in fact much closer than the 0.5 % asked for
    np.testing.assert_allclose(flap.frequencies_rad_s / reference_rad_s, WRIGHT_1982[lam], rtol=1e-4)


def test_modal_lag_is_flap_minus_one_per_rev_squared_for_equal_stiffness():
    """Eq. (3.28b): the lag centrifugal term is the flap one minus Omega^2 m_ij, so for equal EI the
    classical relation omega_lag^2 = omega_flap^2 - Omega^2 holds mode by mode."""
    blade = load_blade(DATA / "uniform-cantilever.yaml")
    speed = 6.0
    modes = blade_modes(blade, speed, n_modes=4)
    np.testing.assert_allclose(
        modes["lag"].frequencies_rad_s ** 2, modes["flap"].frequencies_rad_s ** 2 - speed**2, rtol=1e-10
    )


@pytest.mark.parametrize("e", [0.02, 0.05, 0.1, 0.2])
def test_modal_hinged_blade_with_offset_rigid_results(e):
    """Stiff uniform hinged blade: flap sqrt(1 + 3e/(2(1-e))) /rev, lag sqrt(3e/(2(1-e))) /rev (classical
    rigid-blade results, e.g. Johnson, Helicopter Theory, sections 9.3-9.4). "Stiff": first elastic mode
    at about 1500 /rev (EI = m L^4 (100 Omega)^2); a still stiffer blade only adds round-off, since the
    eigen-solution's absolute error scales with the largest stiffness entry."""
    blade = uniform_blade("hinged", e, ei_flap=2e4, ei_lag=2e4, speed=1.0)
    modes = blade_modes(blade, n_modes=2)
    assert modes["flap"].per_rev[0] == pytest.approx(math.sqrt(1 + 1.5 * e / (1 - e)), rel=1e-4)
    assert modes["lag"].per_rev[0] == pytest.approx(math.sqrt(1.5 * e / (1 - e)), rel=1e-4)


def test_modal_spring_hinged_rigid_blade_with_hub_spring():
    """Stiff uniform blade on a hub spring K: omega^2 = Omega^2 (1 + 3e/(2(1-e))) + K / I_h (flap) and
    Omega^2 3e/(2(1-e)) + K / I_h (lag), I_h = m l^3 / 3 about the hinge (rigid-blade theory)."""
    e, mass, radius, speed, spring = 0.05, 8.0, 6.0, 27.0, 4.0e4
    blade = uniform_blade(
        "spring-hinged", e, ei_flap=1e11, ei_lag=1e11, mass=mass, radius=radius, spring=spring, speed=speed
    )
    modes = blade_modes(blade, n_modes=2)
    inertia = mass * (radius * (1 - e)) ** 3 / 3
    flap = math.sqrt(speed**2 * (1 + 1.5 * e / (1 - e)) + spring / inertia)
    lag = math.sqrt(speed**2 * 1.5 * e / (1 - e) + spring / inertia)
    assert modes["flap"].frequencies_rad_s[0] == pytest.approx(flap, rel=1e-4)
    assert modes["lag"].frequencies_rad_s[0] == pytest.approx(lag, rel=1e-4)


def test_modal_centrifugal_matrix_equals_the_double_integral_of_eqs_3_25_3_28a():
    blade = load_blade(DATA / "stepped-hingeless.yaml")
    mats = lagrange_matrices(blade, "flap", 6)
    r = np.linspace(blade.root_radius_m("flap"), blade.radius_m, 200001)
    dphi = mats.assumed_functions(r, 1)
    dr = r[1] - r[0]
    # a_ij(r) = int_eR^r phi_i' phi_j' (Eq. 3.25) by the cumulative trapezoidal rule, then Eq. (3.28a)
    products = dphi[:, None, :] * dphi[None, :, :]
    a = np.concatenate(
        [np.zeros((6, 6, 1)), np.cumsum(0.5 * (products[..., 1:] + products[..., :-1]) * dr, -1)], -1
    )
    integrand = blade.mass_per_length_kg_m(r) * r * a
    literal = np.trapezoid(integrand, r, axis=-1)
    np.testing.assert_allclose(
        mats.centrifugal_per_omega2, literal, rtol=1e-5, atol=1e-6 * np.abs(literal).max()
    )


def test_modal_centrifugal_tension_exact_for_uniform_blade():
    blade = uniform_blade("hingeless", 0.1, mass=5.0, radius=4.0)
    r = np.array([0.4, 1.0, 2.5, 4.0])
    np.testing.assert_allclose(centrifugal_tension_per_omega2(blade, r), 5.0 * (16.0 - r**2) / 2, rtol=1e-13)


@pytest.mark.parametrize("name", ["stepped-hingeless.yaml", "spring-hinged.yaml"])
def test_modal_convergence_with_number_of_assumed_modes(name):
    """Figs. 3.4/3.5: with more assumed functions the frequencies settle and never diverge. The bases
    are nested, so by the inclusion principle every frequency can only decrease as N grows."""
    blade = load_blade(DATA / name)
    counts = list(range(5, 31))
    table = {d: [] for d in ("flap", "lag")}
    for n in counts:
        modes = blade_modes(blade, n_modes=5, n_assumed=n)
        for d in table:
            table[d].append(modes[d].frequencies_rad_s)
    for d, values in table.items():
        values = np.array(values)
        steps = np.diff(values, axis=0)
        assert np.all(steps <= 1e-9 * values[1:]), f"{d} frequencies rose with N"
        settled = np.abs(values[-1] - values[-6]) / values[-1]
        assert np.all(settled[:3] < 5e-3), (d, settled)
        assert np.all(settled < 2e-2), (d, settled)


@pytest.mark.parametrize("name", ["stepped-hingeless.yaml", "spring-hinged.yaml", "uniform-cantilever.yaml"])
def test_modal_orthogonality_appendix_b(name):
    blade = load_blade(DATA / name)
    for solution in blade_modes(blade, n_modes=6).values():
        q = solution.eigenvectors
        m = solution.matrices.mass
        np.testing.assert_allclose(q.T @ m @ q, np.eye(6), atol=1e-12)  # Eqs. (3.33), (3.35): round-off
        gram = mass_orthogonality(solution, blade)  # Eqs. (3.37), (3.38) by an independent rule
        np.testing.assert_allclose(gram, np.eye(6), atol=5e-6)
        # Eq. (3.34): q^T G q = omega^2
        g = solution.matrices.stiffness(solution.rotor_speed_rad_s)
        np.testing.assert_allclose(np.diag(q.T @ g @ q), solution.frequencies_rad_s**2, rtol=1e-10)


def test_modal_mode_shapes_satisfy_root_conditions_and_tip_positive():
    blade = load_blade(DATA / "spring-hinged.yaml")
    modes = blade_modes(blade, n_modes=4)
    for d, solution in modes.items():
        r0 = blade.root_radius_m(d)
        np.testing.assert_allclose(solution.mode_shapes(np.array([r0]))[:, 0], 0.0, atol=1e-12)
        assert np.all(solution.mode_shapes(np.array([blade.radius_m]))[:, 0] > 0)
