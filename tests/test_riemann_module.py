"""The generated exponents of (22) (heundisk/equations/_riemann.py): current, and right.

The fast checks are independent of the derivation that writes the file: Fuchs' relation, and
Riemann's reduction. With a1, b1 exponents at z = 0, 1 and c1, c2 at infinity,
z^a1 (1 - z)^b1 2F1(a1 + b1 + c1, a1 + b1 + c2; 1 + a1 - a2; z) solves the Riemann equation, so,
with z = (1 + i cot θ)/2, it must solve (21) with the coefficients of the generated
heundisk.equations._numeric (a separate generated file: b'' = -Q b - P b', exact Fractions),
evaluated by mpmath (hyp2f1, numerical differentiation) at 40 digits.
"""

from __future__ import annotations

import itertools

import mpmath
import pytest
import sympy as sp

from heundisk import Disk
from heundisk.equations import kinematics as k
from heundisk.equations._numeric import theta_coefficients_q
from heundisk.equations.transforms import (
    RIEMANN_PATH,
    generate_riemann_source,
    stored_riemann_exponents,
)

DPS = 40
# hyp2f1 and mpmath.diff (its default step, extra precision) are good to about the working
# precision; b'' is a second difference, which loses a few digits more: 10^-30 of the terms
# leaves a margin of 10^6 or more
TOL = mpmath.mpf(10) ** -30


@pytest.mark.slow  # runs the derivation (tens of seconds)
def test_generated_riemann_module_is_current():
    assert RIEMANN_PATH.read_text() == generate_riemann_source(), "run scripts/generate_riemann.py"


def test_stored_exponents_satisfy_fuchs_relation():
    ex = stored_riemann_exponents()
    assert set(ex) == {"0", "1", "infinity"}
    total = sp.expand(sum(sum(pair) for pair in ex.values()))
    assert total == 1, f"the six exponents of a Riemann equation sum to 1, got {total}"


def _residual(ex, disk: Disk, theta: mpmath.mpf, pick: tuple[int, int]) -> mpmath.mpf:
    """|b'' + P b' + Q b| / (|b''| + |P b'| + |Q b|) for the 2F1 solution built from `ex`."""
    g, d = disk.gamma, disk.delta
    subs = {k.gamma: sp.Rational(g.numerator, g.denominator)}
    subs[k.delta] = sp.Rational(d.numerator, d.denominator)

    def num(expr):  # exact sympy -> mpc, rounded once from DPS + 10 digits
        v = sp.N(expr.subs(subs), DPS + 10)
        return mpmath.mpc(str(sp.re(v)), str(sp.im(v)))

    a1, a2 = (num(x) for x in (ex["0"][pick[0]], ex["0"][1 - pick[0]]))
    b1 = num(ex["1"][pick[1]])
    c1, c2 = (num(x) for x in ex["infinity"])
    A, B, C = a1 + b1 + c1, a1 + b1 + c2, 1 + a1 - a2

    def b(th):
        z = (1 + 1j * mpmath.cot(th)) / 2
        return z**a1 * (1 - z) ** b1 * mpmath.hyp2f1(A, B, C, z)

    coef = theta_coefficients_q(disk.alpha, disk.beta, disk.e)

    def value(name):
        basis = (
            1 / mpmath.sin(theta),
            1,
            mpmath.cot(theta),
            mpmath.cos(theta),
            mpmath.sin(theta),
        )
        return mpmath.fsum(
            mpmath.mpf(c.numerator) / c.denominator * f
            for c, f in zip(coef[name], basis, strict=True)
        )

    b0, b1d, b2d = (mpmath.diff(b, theta, n) for n in (0, 1, 2))
    Pb, Qb = -value("ddb_db") * b1d, -value("ddb_b") * b0
    return abs(b2d + Pb + Qb) / (abs(b2d) + abs(Pb) + abs(Qb))


@pytest.mark.parametrize("name", ["euler_toy", "thin"])
def test_stored_exponents_give_solutions_of_21(name):
    disk = getattr(Disk, name)()
    ex = stored_riemann_exponents()
    with mpmath.workdps(DPS):
        for pick in itertools.product((0, 1), repeat=2):
            for theta in (mpmath.mpf("1.2"), mpmath.mpf("2.1")):  # |z| = 1/(2 sin θ) < 1
                r = _residual(ex, disk, theta, pick)
                assert r < TOL, f"relative residual of (21) {mpmath.nstr(r, 5)} at {theta}"


def test_the_2f1_check_can_fail():
    # the exponents at z = 1 with the sign of i delta flipped (those of z = 0): wrong for
    # delta != 0, as the toy has
    ex = dict(stored_riemann_exponents())
    ex["1"] = tuple(x.subs(k.delta, -k.delta) for x in ex["1"])
    with mpmath.workdps(DPS):
        r = _residual(ex, Disk.euler_toy(), mpmath.mpf("1.2"), (0, 0))
    assert r > mpmath.mpf(10) ** -3, f"a wrong exponent passed: residual {mpmath.nstr(r, 5)}"
