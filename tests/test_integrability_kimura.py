"""Kimura's verdict on (23): exact decisions, the Liouvillian parabolas, their closed forms.

References are independent of the code under test: the exponents of (23) from the numerical
Riemann scheme (heundisk.hypergeometric.exponents), the residual of (21) with the coefficients
*derived* from the Lagrangian (heundisk.equations.transforms), and the three solvers of
heundisk.solve.
"""

from __future__ import annotations

from fractions import Fraction

import mpmath
import pytest
import sympy as sp

from heundisk import PRESETS, Disk
from heundisk.errors import ParameterError, PrecisionLossError
from heundisk.integrability import kimura
from heundisk.integrability.kimura import (
    case_a,
    case_b,
    closed_form,
    exponent_difference_squares,
    family,
    theta,
)

TINY = sp.Rational(1, 10**30)


def _unchecked_disk(alpha, beta, e) -> Disk:
    """A Disk with the given (α, β, e), outside the physical range: no physical disk lies on a
    Liouvillian parabola (the theorem under test), so the solvers are run on its continuation."""
    d = object.__new__(Disk)
    for key, value in (("alpha", alpha), ("beta", beta), ("e", e), ("name", "continuation")):
        object.__setattr__(d, key, Fraction(value) if key != "name" else value)
    return d


# one member of each family: (n, (alpha, beta, e)), with its (gamma, delta)
MEMBERS = [
    (1, (0, Fraction(1, 2), 1)),  # gamma = 6, delta = 2
    (3, (-5, 1, 6)),  # gamma = 1, delta = -3
    (5, (Fraction(-3, 5), 1, 2)),  # gamma = -3, delta = -5
    (5, (Fraction(-1, 12), 1, 0)),  # planar: gamma = -4, delta = 0
]


# ------------------------------------------------------------------ exponent differences


@pytest.mark.parametrize("gd", [(Fraction(94, 29), Fraction(6, 29)), (Fraction(10, 3), 0), (-3, 5)])
def test_exponent_differences_match_the_riemann_scheme(gd):
    from heundisk.hypergeometric.exponents import exponents_from_constants

    L, M, N = exponent_difference_squares(*gd)
    ex = exponents_from_constants(*gd, dps=40)
    with mpmath.workdps(40):
        pairs = [(ex.a1 - ex.a2, L), (ex.b1 - ex.b2, M), (ex.c1 - ex.c2, N)]
        for diff, sq in pairs:
            re, im = sp.re(sq), sp.im(sq)
            exact = mpmath.mpc(mpmath.mpf(re.p) / re.q, mpmath.mpf(im.p) / im.q)
            err = abs(diff**2 - exact)
            assert err < mpmath.mpf(10) ** -35, f"exponent difference squared off by {err}"


# ------------------------------------------------------------------ the general theorem


def test_case_a_and_b_on_the_table():
    F = Fraction
    # Schwarz rows with integers of even sum, signs and a permutation
    assert case_b((F(25, 9), F(1, 9), F(1, 9))) is None  # (5/3, 1/3, 1/3): odd sum, row 3 fails
    assert case_b((F(64, 9), F(1, 9), F(1, 9))) == 3  # (8/3, 1/3, 1/3) = (2/3+2, 1/3, 1/3)
    assert case_b((F(1, 25), F(1, 9), F(9, 25))) == 10  # (1/5, 1/3, 3/5) permuted
    assert case_b((F(1, 4), F(1, 9), F(1, 16))) == 4
    assert case_b((F(4, 25),) * 3) == 11
    assert case_b((F(1, 4), F(9, 4), sp.Integer(-7))) == 1  # row 1: third entry arbitrary
    assert case_b((F(1, 4), F(1, 9), 4)) is None
    # (A): 1/2 + 1/2 + 2 = 3; a generic triple has no odd signed sum
    assert case_a((F(1, 4), F(1, 4), 4)) == 1
    assert case_a((F(1, 9), F(1, 9), 4)) is None
    assert case_a((F(1, 9), F(1, 9), F(1, 9) + TINY)) is None


@pytest.mark.parametrize("name", sorted(PRESETS))
def test_physical_presets_are_not_liouvillian(name):
    v = kimura(Disk.preset(name))
    assert v.liouvillian is False
    assert v.condition is None and v.closed_form is None and v.family is None
    assert v.exponent_differences[2] == "2"


def test_thick_and_planar_disks_miss_every_parabola_symbolically():
    # gamma - 2 - delta**2 = 16 alpha beta (beta + 1) / D**2 (> 0 for a disk): the identity
    from heundisk.equations.reduction import D_expr, alpha, beta, delta_expr, gamma_expr

    gap = sp.cancel(gamma_expr - 2 - delta_expr**2 - 16 * alpha * beta * (beta + 1) / D_expr**2)
    assert gap == 0
    # and on a grid of disks the exact verdict agrees
    for a, b, e in [
        ("1/4", "1/2", 0),
        ("1/2", 1, 0),
        ("7/27", "1/2", "1/3"),
        (1, 2, 5),
        ("1/100", "1/50", 40),
    ]:
        assert kimura(Disk(a, b, e)).liouvillian is False


@pytest.mark.parametrize(
    "gd,n",
    [
        ((6, 2), 1),
        ((2, 0), 1),
        ((0, 0), 3),
        ((1, 3), 3),
        ((-3, 5), 5),
        ((-4, 0), 5),
        ((-10, 0), 7),
        ((Fraction(-486, 49), 2), 7),
        ((4, sp.sqrt(2)), 1),  # an algebraic delta
        ((2 + sp.Rational(1, 10**60), sp.Rational(1, 10**30)), 1),
    ],
)
def test_on_a_family_and_off_it_by_1e_30(gd, n):
    g, d = (
        sp.sympify(x) if not isinstance(x, Fraction) else sp.Rational(x.numerator, x.denominator)
        for x in gd
    )
    v = kimura((g, d))
    assert v.liouvillian is True and v.family == n and v.condition in ("A", "A and B")
    assert (v.condition == "A and B") == (d == 0)  # (B) needs real lambda, mu: delta = 0
    assert family(g, d) == n
    for off in [(g + TINY, d), (g - TINY, d), (g, d + TINY)]:
        w = kimura(off)
        assert w.liouvillian is False and w.condition is None, f"{off} judged Liouvillian"
        assert family(*off) is None


def test_bad_constants_are_refused():
    with pytest.raises(ParameterError, match="gamma"):
        kimura(("pi", 0))
    with pytest.raises(ParameterError, match="delta"):
        kimura((1, "x + 1"))
    with pytest.raises(ParameterError, match="disk_or_constants"):
        kimura(3)


# ------------------------------------------------------------------ closed forms


def _derived_residual(expr, g, d):
    """Residual of (21) with P, Q derived from the Lagrangian (not the module's own formula)."""
    from heundisk.equations import kinematics as k
    from heundisk.equations.transforms import _PQ

    P, Q = _PQ()
    P, Q = (c.subs({k.theta: theta, k.gamma: g, k.delta: d}) for c in (P, Q))
    return sp.diff(expr, theta, 2) + P * sp.diff(expr, theta) + Q * expr


CASES = [((6, 2), 1), ((1, -3), 3), ((-3, -5), 5), ((-4, 0), 5), ((Fraction(-486, 49), 2), 7)]


@pytest.mark.parametrize("gd,n", CASES)
def test_closed_form_solves_21_exactly_and_at_40_digits(gd, n):
    g, d = (
        sp.Rational(x.numerator, x.denominator) if isinstance(x, Fraction) else sp.Integer(x)
        for x in gd
    )
    b = sp.sympify(kimura((g, d)).closed_form, locals={"theta": theta})
    res = _derived_residual(b, g, d)
    assert sp.simplify(res) == 0
    # numerically at 40 digits, relative to the size of the terms of (21)
    f = sp.lambdify(theta, [res, sp.diff(b, theta, 2), sp.diff(b, theta), b], "mpmath")
    with mpmath.workdps(50):
        for t in ("0.3", "0.9", "1.4"):
            r, b2, b1, b0 = f(mpmath.mpf(t))
            scale = abs(b2) + 3 * abs(b1 / mpmath.tan(mpmath.mpf(t))) + (abs(g) + abs(d)) * abs(b0)
            assert abs(r) <= mpmath.mpf(10) ** -40 * scale, f"residual {abs(r / scale)} at {t}"


def test_the_residual_check_can_fail():
    # a wrong closed form (the sign of the exponential flipped) and the right one on constants
    # off the family by 1e-30: both caught, the second only at 40 digits
    b = sp.exp(2 * theta) / sp.sin(theta) ** 2
    assert sp.simplify(_derived_residual(b, 6, 2)) != 0
    good = sp.exp(-2 * theta) / sp.sin(theta) ** 2
    res = _derived_residual(good, 6 + TINY, 2)
    f = sp.lambdify(theta, [res, good], "mpmath")
    with mpmath.workdps(50):
        r, b0 = f(mpmath.mpf("0.9"))
        assert abs(r) > mpmath.mpf(10) ** -31 * abs(b0), "a 1e-30 change of gamma went unseen"


def test_closed_form_refuses_constants_off_the_family():
    with pytest.raises(ParameterError, match="n must satisfy"):
        closed_form(6, 2, 3)


def _compare_with_solver(n, abe, method):
    disk = _unchecked_disk(*abe)
    g, d = disk.gamma, disk.delta
    expr = sp.sympify(kimura(disk).closed_form, locals={"theta": theta})
    assert kimura(disk).family == n
    f = sp.lambdify(theta, [expr, sp.diff(expr, theta)], "mpmath")
    tilts = ["1/3", "3/4", "3/2"] if disk.e > 0 else ["1/3", "3/4", "5/2"]
    # one call per tilt (each call is independent); the state at the first tilt fixes (p, q)
    rows = []
    for t in tilts:
        r = solve(disk, [t], method=method, dps=30)
        s = solve(disk, [t], method=method, dps=30, solution="log")
        rows.append((r.b[0], r.db_dtheta[0], s.b[0], s.db_dtheta[0]))
    with mpmath.workdps(45):
        b1, db1, b2, db2 = rows[0]
        x = mpmath.mpf(1) / 3
        bx, dbx = f(x)
        W = b1 * db2 - b2 * db1
        p, q = (bx * db2 - b2 * dbx) / W, (b1 * dbx - bx * db1) / W
        for t, (b1, _, b2, _) in zip(tilts[1:], rows[1:], strict=True):
            tf = Fraction(t)
            exact = f(mpmath.mpf(tf.numerator) / tf.denominator)[0]
            err = abs(p * b1 + q * b2 - exact) / (abs(p * b1) + abs(q * b2) + abs(exact))
            # 30 correct digits of each value: error model 10^-29 relative, margin 10
            assert err < mpmath.mpf(10) ** -28, (
                f"{method}: closed form off by {err} at {t} ({g}, {d})"
            )


def solve(*args, **kwargs):
    from heundisk.solving import solve as _solve

    return _solve(*args, **kwargs)


_MEMBER_IDS = ["n1-thick", "n3-thick", "n5-thick", "n5-planar"]
# heun on n5-thick: ~6 s of setup for that disk (gamma = -3, delta = -5), slow; by default the
# family n = 5 is checked with heun on n5-planar and with hypergeometric on n5-thick
_SOLVER_CASES = [
    pytest.param(
        method,
        n,
        abe,
        id=f"{method}-{name}",
        marks=[pytest.mark.slow] if (method, name) == ("heun", "n5-thick") else [],
    )
    for method in ("heun", "hypergeometric")
    for (n, abe), name in zip(MEMBERS, _MEMBER_IDS, strict=True)
]


@pytest.mark.parametrize(("method", "n", "abe"), _SOLVER_CASES)
def test_closed_forms_against_two_solvers(method, n, abe):
    _compare_with_solver(n, abe, method)


_ODE_MEMBERS = [
    pytest.param(*MEMBERS[0], id="n1-thick"),
    pytest.param(*MEMBERS[1], id="n3-thick"),
    pytest.param(*MEMBERS[2], id="n5-thick"),
    pytest.param(
        *MEMBERS[3],
        id="n5-planar",
        marks=pytest.mark.xfail(
            raises=PrecisionLossError,
            strict=True,
            reason="ode refuses b at theta = 5/2 (reflected) on this continuation disk: open",
        ),
    ),
]


@pytest.mark.slow
@pytest.mark.parametrize("n,abe", _ODE_MEMBERS)
def test_closed_forms_against_the_ode_solver(n, abe):
    _compare_with_solver(n, abe, "ode")


def test_solver_comparison_can_fail():
    # the closed form of one family against the solver on the next family's member: it must fail
    disk = _unchecked_disk(*MEMBERS[1][1])
    wrong = sp.exp(-2 * theta) / sp.sin(theta) ** 2
    f = sp.lambdify(theta, [wrong, sp.diff(wrong, theta)], "mpmath")
    r = [solve(disk, [t], method="heun", dps=30) for t in ("1/3", "3/4")]
    s = [solve(disk, [t], method="heun", dps=30, solution="log") for t in ("1/3", "3/4")]
    with mpmath.workdps(45):
        x = mpmath.mpf(1) / 3
        bx, dbx = f(x)
        W = r[0].b[0] * s[0].db_dtheta[0] - s[0].b[0] * r[0].db_dtheta[0]
        p = (bx * s[0].db_dtheta[0] - s[0].b[0] * dbx) / W
        q = (r[0].b[0] * dbx - bx * r[0].db_dtheta[0]) / W
        err = abs(p * r[1].b[0] + q * s[1].b[0] - f(mpmath.mpf(3) / 4)[0])
        assert err > mpmath.mpf(10) ** -3
