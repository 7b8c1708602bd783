"""Closed-form matrices of the Peters-He finite-state induced-flow model (Peters & He, "Correlation of
measured induced velocities with a finite-state wake model", J. AHS 36(3) 1991 59-70; Peters & He,
"Finite state induced flow models part II: three-dimensional rotor disk", J. Aircraft 32(2) 1995
323-333; used by Goulos 2012, section 4.2.4, with 9 harmonics and radial polynomials up to r^12).

Notation (Peters & He 1991): harmonic ``m``, radial index ``n`` with ``n - m`` odd (``n >= m + 1``);
``H_n^m = (n+m-1)!! (n-m-1)!! / ((n+m)!! (n-m)!!)``; radial shape functions

    phi_n^m(r) = sqrt((2n+1) H_n^m)
                 sum_{q=m,m+2..n-1} r^q (-1)^((q-m)/2) (n+q)!! / ((q-m)!! (q+m)!! (n-q-1)!!)

(polynomials of degree n - 1); apparent mass ``K_n^m = (2/pi) H_n^m``; and the influence-coefficient
matrix ``Gamma_{jn}^{rm}`` (row ``(r, j)``, column ``(m, n)``)

    r + m even:  (-1)^((n+j-2r)/2) 2 sqrt((2n+1)(2j+1)) / (sqrt(H_n^m H_j^r) (n+j)(n+j+2)((n-j)^2-1))
    r + m odd, |n - j| = 1:  (pi/2) sign(r - m) / (sqrt(H_n^m H_j^r) sqrt((2n+1)(2j+1)))
    otherwise 0,

combined with the wake-skew parameter ``X = tan(chi/2)`` into the cosine and sine L-matrices

    L^c: row r = 0: X^m Gamma;  r > 0: (X^|m-r| + (-1)^min(r,m) X^(m+r)) Gamma
    L^s (r, m >= 1): (X^|m-r| - (-1)^min(r,m) X^(m+r)) Gamma.
"""

from __future__ import annotations

from dataclasses import dataclass
from math import pi, sqrt

import numpy as np


def double_factorial(n: int) -> int:
    """``n!!`` with ``0!! = (-1)!! = 1``."""
    out = 1
    for k in range(n, 0, -2):
        out *= k
    return out


def h_coefficient(m: int, n: int) -> float:
    """``H_n^m`` of Peters & He (1991)."""
    return double_factorial(n + m - 1) * double_factorial(n - m - 1) / (
        double_factorial(n + m) * double_factorial(n - m)
    )


def shape_coefficients(m: int, n: int) -> np.ndarray:
    """Polynomial coefficients (increasing powers, length n) of ``phi_n^m(r)``."""
    coeffs = np.zeros(n)
    for q in range(m, n, 2):
        coeffs[q] = (-1) ** ((q - m) // 2) * double_factorial(n + q) / (
            double_factorial(q - m) * double_factorial(q + m) * double_factorial(n - q - 1)
        )
    return sqrt((2 * n + 1) * h_coefficient(m, n)) * coeffs


def gamma_element(r: int, j: int, m: int, n: int) -> float:
    """``Gamma_{jn}^{rm}`` of Peters & He (1991) (module docstring)."""
    if (r + m) % 2 == 0:
        num = (-1) ** ((n + j - 2 * r) // 2) * 2.0 * sqrt((2 * n + 1) * (2 * j + 1))
        den = sqrt(h_coefficient(m, n) * h_coefficient(r, j)) * (n + j) * (n + j + 2) * ((n - j) ** 2 - 1)
        return num / den
    if abs(n - j) == 1:
        return (pi / 2) * float(np.sign(r - m)) / (
            sqrt(h_coefficient(m, n) * h_coefficient(r, j)) * sqrt((2 * n + 1) * (2 * j + 1))
        )
    return 0.0


@dataclass(frozen=True, eq=False)
class PetersHeBasis:
    """State layout and skew-independent matrices of a truncation: harmonics ``0..max_harmonic`` and
    radial polynomials up to ``r^max_power`` (``n <= max_power + 1``). ``cosine`` / ``sine`` are the
    ``(m, n)`` of each state; ``gamma_c``/``gamma_s`` the Gamma matrices; ``mass_c``/``mass_s`` the
    apparent-mass diagonals ``K_n^m``; ``shape_c``/``shape_s`` the polynomial coefficients (states x
    powers); ``exp_*`` the exponents of X in the L-matrix terms; ``sign_*`` the sign of the second term."""

    max_harmonic: int
    max_power: int
    cosine: tuple[tuple[int, int], ...]
    sine: tuple[tuple[int, int], ...]
    gamma_c: np.ndarray
    gamma_s: np.ndarray
    mass_c: np.ndarray
    mass_s: np.ndarray
    shape_c: np.ndarray
    shape_s: np.ndarray
    exp1_c: np.ndarray
    exp2_c: np.ndarray
    coef2_c: np.ndarray
    exp1_s: np.ndarray
    exp2_s: np.ndarray
    coef2_s: np.ndarray

    def l_matrices(self, skew_rad: float) -> tuple[np.ndarray, np.ndarray]:
        """Cosine and sine L-matrices at wake skew angle ``skew_rad`` (X = tan(chi/2))."""
        x = np.tan(0.5 * float(skew_rad))
        powers = x ** np.arange(2 * self.max_harmonic + 1)  # X^k once; the exponents are integers 0..2M
        lc = (powers[self.exp1_c.astype(int)] + self.coef2_c * powers[self.exp2_c.astype(int)]) * self.gamma_c
        ls = (powers[self.exp1_s.astype(int)] + self.coef2_s * powers[self.exp2_s.astype(int)]) * self.gamma_s
        return lc, ls

    def shape_functions(self, r: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """``phi`` of every cosine and sine state at radii ``r`` (``states x len(r)``)."""
        powers = np.asarray(r, dtype=float)[None, :] ** np.arange(self.max_power + 1)[:, None]
        return self.shape_c @ powers, self.shape_s @ powers


def _layout(max_harmonic: int, max_power: int, first: int) -> tuple[tuple[int, int], ...]:
    return tuple(
        (m, n) for m in range(first, max_harmonic + 1) for n in range(m + 1, max_power + 2, 2)
    )


def _skew_terms(states, cosine: bool):
    rows = np.array([s[0] for s in states])[:, None]
    cols = np.array([s[0] for s in states])[None, :]
    low = np.minimum(rows, cols)
    exp1 = np.abs(cols - rows).astype(float)
    exp2 = (cols + rows).astype(float)
    sign = (-1.0) ** low
    if cosine:
        coef2 = np.where(rows == 0, 0.0, sign)
        exp1 = np.where(rows == 0, cols, exp1).astype(float)
    else:
        coef2 = -sign
    return exp1, exp2, coef2


def peters_he_basis(max_harmonic: int = 8, max_power: int = 12) -> PetersHeBasis:
    """Matrices of the truncation (thesis default: harmonics 0..8, i.e. 9, and powers up to r^12)."""
    if max_harmonic < 0 or max_power < max_harmonic:
        raise ValueError(f"need 0 <= max_harmonic <= max_power, got {max_harmonic}, {max_power}")
    cos_states = _layout(max_harmonic, max_power, 0)
    sin_states = _layout(max_harmonic, max_power, 1)

    def gamma(states):
        return np.array([[gamma_element(r, j, m, n) for (m, n) in states] for (r, j) in states])

    def shapes(states):
        out = np.zeros((len(states), max_power + 1))
        for i, (m, n) in enumerate(states):
            out[i, :n] = shape_coefficients(m, n)
        return out

    def mass(states):
        return np.array([(2.0 / pi) * h_coefficient(m, n) for (m, n) in states])

    e1c, e2c, c2c = _skew_terms(cos_states, cosine=True)
    e1s, e2s, c2s = _skew_terms(sin_states, cosine=False)
    arrays = dict(
        gamma_c=gamma(cos_states), gamma_s=gamma(sin_states), mass_c=mass(cos_states),
        mass_s=mass(sin_states), shape_c=shapes(cos_states), shape_s=shapes(sin_states),
        exp1_c=e1c, exp2_c=e2c, coef2_c=c2c, exp1_s=e1s, exp2_s=e2s, coef2_s=c2s,
    )
    for a in arrays.values():
        a.setflags(write=False)
    return PetersHeBasis(max_harmonic, max_power, cos_states, sin_states, **arrays)
