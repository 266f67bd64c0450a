"""The printed Frobenius coefficients of the erratum section (after Eq. 24), checked two ways:
against the recurrence, and by substituting the truncated series into (24) with sympy."""

from fractions import Fraction

import pytest
import sympy as sp

from heundisk import Disk
from heundisk.frobenius import (
    log_coefficient,
    log_coefficients_exact,
    regular_coefficients_exact,
)
from heundisk.frobenius.recurrence import log_series, regular_series

g, d, u = sp.symbols("gamma delta u")
K = g - 2 - d**2

# the paper, erratum section:
# b1 = a0 (1 + 2/3 δ u + (γ/2 + δ²/6) u² + (−2/9 δ + 11/45 γδ + δ³/45) u³)
PRINTED_B1 = [1, 2 * d / 3, g / 2 + d**2 / 6, -2 * d / 9 + sp.Rational(11, 45) * g * d + d**3 / 45]


def printed_b2_terms(Ca0, c2):
    """Coefficients of u^-2, u^-1, u^0, u^1, u^2 of the non-log part of the printed b2."""
    return [
        Ca0 / (2 * K),
        -Ca0 * d / K,
        c2,
        sp.Rational(2, 3) * d * c2 - Ca0 * d * (20 * g - 19 - 8 * d**2) / (9 * K),
        -sp.Rational(3, 8) * Ca0 * (g + d**2 / 3)
        + (g + d**2 / 3) * c2 / 2
        - Ca0 * (9 - 14 * d**2 + 10 * d**2 * g - 4 * d**4) / (18 * K),
    ]


def heun24(b):
    return sp.expand(
        u * (1 + u**2) ** 2 * sp.diff(b, u, 2)
        + (3 - u**2) * (1 + u**2) * sp.diff(b, u)
        - (4 * g * u - 2 * d * u**2 + 2 * d) * b
    )


def test_regular_coefficients_match_printed_b1():
    c = regular_series(g, d, 4, sp.Integer(1))
    assert all(sp.simplify(a - b) == 0 for a, b in zip(c, PRINTED_B1, strict=True))


def test_printed_b2_terms_match_recurrence_with_normalisation_mapped():
    # d0 = 1 means C a0 / (2K) = 1, i.e. C a0 = 2K = our C; the paper's free c2 is our d2 = 0
    C, dd = log_series(g, d, 5, regular_series(g, d, 5, sp.Integer(1)), sp.Integer(1))
    assert sp.simplify(C - 2 * K) == 0
    printed = printed_b2_terms(2 * K, 0)
    assert all(sp.simplify(a - b) == 0 for a, b in zip(dd, printed, strict=True))


def test_printed_c2_is_the_free_multiple_of_b1():
    # with c2 != 0 the printed b2 differs from ours by c2 * b1, term by term
    c2 = sp.Symbol("c2")
    diff = [
        sp.simplify(a - b)
        for a, b in zip(printed_b2_terms(2 * K, c2), printed_b2_terms(2 * K, 0), strict=True)
    ]
    assert diff[:2] == [0, 0]
    assert all(sp.simplify(x - c2 * y) == 0 for x, y in zip(diff[2:], PRINTED_B1, strict=False))


# n = 5 cancels four powers identically in γ, δ; n = 7 (six powers) costs about 10 s of sympy
@pytest.mark.parametrize("n", [5, pytest.param(7, marks=pytest.mark.slow)])
def test_truncated_series_satisfy_24_symbolically(n):
    c = regular_series(g, d, n, sp.Integer(1))
    b1 = sum(ck * u**k for k, ck in enumerate(c))
    r1 = heun24(b1)
    # the truncation error starts at u^(n-1): every lower power cancels identically
    assert all(sp.simplify(r1.coeff(u, k)) == 0 for k in range(n - 1))
    C, dd = log_series(g, d, n, c, sp.Integer(1))
    b2 = C * b1 * sp.log(u) + sum(dk * u ** (k - 2) for k, dk in enumerate(dd))
    r2 = sp.expand(sp.simplify(heun24(b2)))
    r2 = sp.expand(r2.subs(sp.log(u), 0))  # the log terms cancel with L[b1] = O(u^(n-1))
    assert all(sp.simplify(r2.coeff(u, k)) == 0 for k in range(-3, n - 3))
    # and the check has teeth: a wrong C leaves a nonzero u^-1 coefficient
    wrong = sp.expand(
        heun24((C + 1) * b1 * sp.log(u) + sum(dk * u ** (k - 2) for k, dk in enumerate(dd)))
    )
    assert sp.simplify(wrong.subs(sp.log(u), 0).coeff(u, -1)) != 0


def test_exact_api_and_normalisation():
    gam, dl = Fraction(94, 29), Fraction(6, 29)
    c = regular_coefficients_exact(gam, dl, 4)
    assert c[0] == 1 and c[1] == 2 * dl / 3
    C, dd = log_coefficients_exact(gam, dl, 6)
    assert dd[0] == 1 and dd[2] == 0 and dd[1] == -2 * dl
    assert C == 2 * (gam - 2 - dl**2) == log_coefficient(Disk.euler_toy())
