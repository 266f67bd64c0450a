r"""Kimura's theorem for the Riemann form (23): when b(θ) is Liouvillian.

The theorem
-----------
T. Kimura, *On Riemann's equations which are solvable by quadratures*, Funkcial. Ekvac. **12**
(1969) 269–281 (also J. J. Morales-Ruiz, *Differential Galois Theory and Non-Integrability of
Hamiltonian Systems*, Birkhäuser 1999, §2.8, Theorem 2.9). A Riemann equation (second order,
Fuchsian, three singular points) with exponent differences λ, μ, ν has Liouvillian solutions
(equivalently: the identity component of its differential Galois group is solvable; for a
second-order equation one nonzero Liouvillian solution makes every solution Liouvillian, by
d'Alembert's reduction) if and only if

(A) at least one of λ + μ + ν, −λ + μ + ν, λ − μ + ν, λ + μ − ν is an odd integer, or

(B) some triple (ε₁ x₁, ε₂ x₂, ε₃ x₃), with (x₁, x₂, x₃) a permutation of (λ, μ, ν) and arbitrary
    signs εᵢ = ±1, equals a row of Schwarz's table (:data:`SCHWARZ_TABLE`) plus integers
    (l, m, q). In row 1 the third entry is an arbitrary complex number; in the rows without an
    entry 1/2 Kimura requires l + m + q even. (In the rows with an entry 1/2 the parity is free
    anyway: −(1/2 + l) = 1/2 + (−1 − l) flips it. So "up to signs, permutations and adding
    integers with even sum" is the same statement.)

Both conditions depend only on λ², μ², ν² (each is invariant under every sign change), so they
are decided here from the squares, which are exact numbers of the field Q(γ, δ, i).

The exponent differences of (23)
--------------------------------
From the sympy derivation of (22) (:func:`heundisk.equations.transforms.riemann_exponents`, which
starts from the Lagrangian, not from the printed formula; its result is generated into
``heundisk/equations/_riemann.py`` and read back by
:func:`~heundisk.equations.transforms.stored_riemann_exponents`, a slow test checking the file is
current) the exponents at z = 0, 1, ∞ are
3/4 ∓ ¼√(9 − 4γ − 4iδ), 3/4 ∓ ¼√(9 − 4γ + 4iδ) and {−2, 0}, so

.. math::

    \lambda^2 = \tfrac94 - \gamma - i\delta, \qquad \mu^2 = \tfrac94 - \gamma + i\delta,
    \qquad \nu = 2 .

How the decision is exact
-------------------------
(A): the eight signed sums ±λ ± μ ± ν are the roots of
:math:`R(x) = \prod (x^2 - (\lambda \pm \mu \pm \nu)^2)`, a polynomial in x², λ², μ², ν² with
integer coefficients (:func:`signed_sum_polynomial`). Its rational roots are found by exact
factorisation over the number field of its coefficients (sympy ``factor_list``); no number is
rounded. (B): an exponent difference can be rational only if its square is a rational number
(decided by its minimal polynomial) whose numerator and denominator are perfect squares (integer
square roots); the table is then matched in exact rational arithmetic.

The Liouvillian region of Eq. (21)
----------------------------------
With ν = 2, every row of the table except row 1 has only non-integer entries, so (B) holds iff
λ, μ ∈ ½ + Z; then λ + μ and λ − μ are integers of opposite parity, so (A) holds too: **(B)
implies (A)** for (23). (A) holds iff ±λ ± μ = n for an odd integer n; squaring twice,
:math:`n^4 - 2(\lambda^2 + \mu^2) n^2 + (\lambda^2 - \mu^2)^2 = 0`, i.e.

.. math::

    \gamma = \frac{9 - n^2}{4} + \frac{\delta^2}{n^2}, \qquad n = 1, 3, 5, \dots

(:func:`family`; conversely on that parabola λ = n/2 − iδ/n, μ = n/2 + iδ/n satisfy both squares
and λ + μ = n). For a disk, γ − 2 − δ² = 16αβ(β + 1)/D² > 0, while every parabola has
γ ≤ 2 + δ² (n = 1) or γ ≤ δ²/9 (n ≥ 3): **no disk with α, β > 0, planar or thick, has a
Liouvillian b(θ)**. See ``docs/integrability.md`` for the proof and the closed forms.

Examples
--------
>>> v = kimura((6, 2))
>>> v.liouvillian, v.condition, v.closed_form
(True, 'A', 'exp(-2*theta)/sin(theta)**2')
>>> from heundisk import Disk
>>> kimura(Disk.thin()).liouvillian
False
"""

from __future__ import annotations

import itertools
import math
from dataclasses import dataclass
from fractions import Fraction
from functools import cache
from typing import Any

import sympy as sp

from ..core.numbers import to_fraction
from ..errors import DerivationError, ParameterError
from ..parameters import Disk, DiskConstants

__all__ = [
    "SCHWARZ_TABLE",
    "KimuraVerdict",
    "case_a",
    "case_b",
    "closed_form",
    "exponent_difference_squares",
    "family",
    "kimura",
    "signed_sum_polynomial",
]

theta = sp.Symbol("theta", real=True)
_x = sp.Symbol("x")
_y = sp.Symbol("y")

_F = Fraction
SCHWARZ_TABLE: tuple[tuple[Fraction, Fraction, Fraction | None], ...] = (
    (_F(1, 2), _F(1, 2), None),  # None: an arbitrary complex number
    (_F(1, 2), _F(1, 3), _F(1, 3)),
    (_F(2, 3), _F(1, 3), _F(1, 3)),
    (_F(1, 2), _F(1, 3), _F(1, 4)),
    (_F(2, 3), _F(1, 4), _F(1, 4)),
    (_F(1, 2), _F(1, 3), _F(1, 5)),
    (_F(2, 5), _F(1, 3), _F(1, 3)),
    (_F(2, 3), _F(1, 5), _F(1, 5)),
    (_F(1, 2), _F(2, 5), _F(1, 5)),
    (_F(3, 5), _F(1, 3), _F(1, 5)),
    (_F(2, 5), _F(2, 5), _F(2, 5)),
    (_F(2, 3), _F(1, 3), _F(1, 5)),
    (_F(4, 5), _F(1, 5), _F(1, 5)),
    (_F(1, 2), _F(2, 5), _F(1, 3)),
    (_F(3, 5), _F(2, 5), _F(1, 3)),
)
"""Schwarz's table as Kimura states it (Morales-Ruiz, Table 2.2): rows 1–15, in this order."""


@dataclass(frozen=True)
class KimuraVerdict:
    """The verdict of Kimura's theorem on the Riemann form (23) of one Eq. (21).

    Attributes
    ----------
    gamma, delta : sympy.Expr
        The exact constants of (21).
    liouvillian : bool
        True iff (21) has a nonzero Liouvillian solution (then every solution is Liouvillian).
    exponent_differences : tuple of str
        λ, μ, ν of (23) as exact sympy expressions (principal square roots; signs are immaterial).
    condition : str or None
        ``"A"``, ``"B"`` or ``"A and B"``: which case of the theorem holds; None if neither.
    detail : str
        The witness: the odd integer of (A), the row of (B), or why neither holds.
    closed_form : str or None
        One nonzero solution b(θ) of (21), a sympy-readable expression in ``theta``; None when
        b is not Liouvillian.
    family : int or None
        The odd n of the parabola γ = (9 − n²)/4 + δ²/n² that the constants lie on.
    """

    gamma: sp.Expr
    delta: sp.Expr
    liouvillian: bool
    exponent_differences: tuple[str, str, str]
    condition: str | None
    detail: str
    closed_form: str | None
    family: int | None

    def to_dict(self) -> dict[str, Any]:
        """The verdict as the JSON contract (keys below), all values JSON-ready.

        ``liouvillian``, ``exponent_differences``, ``condition``, ``closed_form``, and
        ``gamma``, ``delta``, ``detail``, ``family``.
        """
        return {
            "gamma": str(self.gamma),
            "delta": str(self.delta),
            "liouvillian": self.liouvillian,
            "exponent_differences": list(self.exponent_differences),
            "condition": self.condition,
            "detail": self.detail,
            "closed_form": self.closed_form,
            "family": self.family,
        }


# --------------------------------------------------------------------------------------------
# exact numbers


def _exact(value: object, name: str) -> sp.Expr:
    """An exact real algebraic number from a rational input or a sympy expression (string)."""
    if isinstance(value, sp.Basic):
        expr = sp.sympify(value)
    else:
        try:
            return sp.Rational(*_ratio(to_fraction(value, name)))
        except ParameterError:
            if not isinstance(value, str):
                raise
            try:
                expr = sp.sympify(value, rational=True)
            except (sp.SympifyError, SyntaxError, TypeError) as exc:
                raise ParameterError(name, repr(value), "an exact real algebraic number") from exc
    if expr.free_symbols or expr.atoms(sp.Float) or expr.is_real is not True:
        raise ParameterError(name, repr(value), "an exact real algebraic number")
    if expr.is_algebraic is not True:
        raise ParameterError(name, repr(value), "an exact real algebraic number (no pi, exp)")
    return expr


def _ratio(q: Fraction) -> tuple[int, int]:
    return q.numerator, q.denominator


def _as_rational(value: sp.Expr) -> sp.Rational | None:
    """`value` as a Rational if the algebraic number is rational, else None (exact)."""
    value = sp.sympify(value)
    if value.is_Rational:
        return value
    v = sp.expand(value)
    if v.is_Rational:
        return v
    poly = sp.Poly(sp.minimal_polynomial(v, _y), _y)
    if poly.degree() == 1:
        c1, c0 = poly.all_coeffs()
        return sp.Rational(-c0, c1)
    return None


def _rational_sqrt(square: sp.Expr) -> Fraction | None:
    """The nonnegative rational r with r² = `square`, if there is one (exact integer roots)."""
    q = _as_rational(square)
    if q is None or q < 0:
        return None
    p, d = int(q.p), int(q.q)
    rp, rd = math.isqrt(p), math.isqrt(d)
    if rp * rp == p and rd * rd == d:
        return Fraction(rp, rd)
    return None


# --------------------------------------------------------------------------------------------
# the exponent differences of (23), from the derivation


@cache
def _derived_squares() -> tuple[tuple[sp.Expr, sp.Expr], ...]:
    """(sum, difference²) of the two exponents at z = 0, 1, ∞, from the sympy derivation.

    Read from the generated ``_riemann.py`` (the derivation itself takes tens of seconds).
    """
    from ..equations.transforms import stored_riemann_exponents

    ex = stored_riemann_exponents()
    out = []
    for point in ("0", "1", "infinity"):
        r1, r2 = ex[point]
        out.append((sp.expand(r1 + r2), sp.expand((r1 - r2) ** 2)))
    return tuple(out)


def exponent_difference_squares(gamma: object, delta: object) -> tuple[sp.Expr, sp.Expr, sp.Expr]:
    """λ², μ², ν² of (23) at z = 0, 1, ∞, exact, from the sympy derivation of (22).

    Examples
    --------
    >>> exponent_difference_squares(sp.Rational(10, 3), 0)
    (-13/12, -13/12, 4)
    """
    from ..equations import kinematics as k

    g, d = _exact(gamma, "gamma"), _exact(delta, "delta")
    L, M, N = (sp.expand(sq.subs({k.gamma: g, k.delta: d})) for _, sq in _derived_squares())
    return L, M, N


@cache
def signed_sum_polynomial() -> sp.Poly:
    r"""R(x; L, M, N) = Π over signs of (x − (±√L ± √M ± √N)), a polynomial in x, L, M, N.

    Examples
    --------
    >>> L, M, N = sp.symbols("L M N")
    >>> sp.factor(signed_sum_polynomial().as_expr().subs({L: 1, M: 4, N: 9}))
    x**2*(x - 6)*(x - 4)*(x - 2)*(x + 2)*(x + 4)*(x + 6)
    """
    lam, mu, nu = sp.symbols("lam mu nu")
    L, M, N = sp.symbols("L M N")
    R = sp.Integer(1)
    for e2, e3 in itertools.product((1, -1), repeat=2):
        R *= _x**2 - (lam + e2 * mu + e3 * nu) ** 2
    R = sp.expand(R)
    # R is even in each of lam, mu, nu: write it in their squares (checked, not assumed)
    P = sp.Poly(R, lam, mu, nu)
    out = sp.Integer(0)
    for (i, j, m), c in P.terms():
        if i % 2 or j % 2 or m % 2:
            raise DerivationError("R is not even in the exponent differences")
        out += c * L ** (i // 2) * M ** (j // 2) * N ** (m // 2)
    return sp.Poly(out, _x, L, M, N)


def _rational_roots(expr: sp.Expr) -> list[sp.Rational]:
    """The rational roots of a polynomial in x with algebraic coefficients (exact)."""
    poly = sp.Poly(sp.expand(expr), _x, extension=True)
    if poly.is_zero:
        raise DerivationError("R vanishes identically")
    roots = []
    for factor, _mult in poly.factor_list()[1]:
        if factor.degree() != 1:
            continue
        c1, c0 = factor.all_coeffs()
        r = _as_rational(sp.sympify(-c0.as_expr() if hasattr(c0, "as_expr") else -c0) / c1)
        if r is not None:
            roots.append(r)
    return sorted(set(roots))


def case_a(squares: tuple[sp.Expr, sp.Expr, sp.Expr]) -> int | None:
    """Kimura's (A): the smallest positive odd integer among ±λ ± μ ± ν, or None.

    Examples
    --------
    >>> case_a((sp.Rational(1, 4), sp.Rational(1, 4), 4))  # 1/2 + 1/2 + 2 = 3
    1
    >>> case_a((sp.Rational(1, 9), sp.Rational(1, 9), 4)) is None
    True
    """
    L, M, N = sp.symbols("L M N")
    R = signed_sum_polynomial().as_expr().subs(dict(zip((L, M, N), squares, strict=True)))
    odd = [int(r) for r in _rational_roots(R) if r.q == 1 and r.p % 2 and r > 0]
    return min(odd) if odd else None


def case_b(squares: tuple[sp.Expr, sp.Expr, sp.Expr]) -> int | None:
    """Kimura's (B): the first row (1–15) of Schwarz's table matched, or None.

    Examples
    --------
    >>> case_b((sp.Rational(1, 4), sp.Rational(9, 4), 2))  # (1/2, 3/2, √2): row 1
    1
    >>> case_b((sp.Rational(4, 9), sp.Rational(1, 9), sp.Rational(1, 9)))  # (2/3, 1/3, 1/3)
    3
    >>> case_b((sp.Rational(25, 9), sp.Rational(1, 9), sp.Rational(1, 9))) is None  # odd sum
    True
    """
    roots = [_rational_sqrt(s) for s in squares]
    for number, row in enumerate(SCHWARZ_TABLE, start=1):
        for perm in itertools.permutations(range(3)):
            vals = [roots[i] for i in perm]
            if row[2] is None:
                if all(v is not None and (v - Fraction(1, 2)).denominator == 1 for v in vals[:2]):
                    return number
                continue
            if any(v is None for v in vals):
                continue
            for signs in itertools.product((1, -1), repeat=3):
                offs = [s * v - r for s, v, r in zip(signs, vals, row, strict=True)]  # type: ignore[operator]
                if all(o.denominator == 1 for o in offs) and sum(offs) % 2 == 0:
                    return number
    return None


def family(gamma: object, delta: object) -> int | None:
    r"""The odd n ≥ 1 with γ = (9 − n²)/4 + δ²/n² (the Liouvillian parabolas), or None.

    The derived form of Kimura's verdict for (23), independent of :func:`case_a`: n² is the
    nonnegative root of :math:`N^2 + (4\gamma - 9)N - 4\delta^2 = 0`.

    Examples
    --------
    >>> family(6, 2), family(0, 0), family(sp.Rational(10, 3), 0)
    (1, 3, None)
    """
    g, d = _exact(gamma, "gamma"), _exact(delta, "delta")
    N = sp.Symbol("N")
    for r in _rational_roots(sp.expand((N**2 + (4 * g - 9) * N - 4 * d**2).subs(N, _x))):
        if r > 0 and r.q == 1:
            n = math.isqrt(int(r))
            if n * n == int(r) and n % 2:
                return n
    return None


# --------------------------------------------------------------------------------------------
# the closed forms


def closed_form(gamma: object, delta: object, n: int) -> sp.Expr:
    r"""One nonzero solution b(θ) of (21) on the parabola of the odd integer `n`, exact.

    On the parabola λ = n/2 − iδ/n and μ = n/2 + iδ/n are exact exponent differences. For a choice
    of exponents a (z = 0), b (z = 1), c (z = ∞) with a + b + c = −N ≤ 0, Riemann's reduction
    gives :math:`z^a (1-z)^b {}_2F_1(-N, a + b + c'; 1 + a - a'; z)` (a polynomial 2F1), and on
    θ ∈ (0, π), where z = (1 + i cot θ)/2 = e^{i(π/2 − θ)}/(2 sin θ), the prefactor is a constant
    times sin^{−(a+b)} θ · e^{−i(a−b)θ}. The result is divided by one coefficient, which makes it
    real for real γ, δ.

    Raises
    ------
    ParameterError
        If (γ, δ) is not on the parabola of `n`.

    Examples
    --------
    >>> closed_form(-3, 5, 5)
    (2*sin(theta) + 3*cos(theta))*exp(theta)
    """
    from ..equations.transforms import hypergeometric_parameters

    g, d = _exact(gamma, "gamma"), _exact(delta, "delta")
    if n <= 0 or n % 2 == 0 or sp.expand(g - sp.Rational(9 - n * n, 4) - d**2 / n**2) != 0:
        raise ParameterError("n", n, "an odd n >= 1 with gamma = (9 - n**2)/4 + delta**2/n**2")
    L, M, _ = exponent_difference_squares(g, d)
    lam = sp.expand((n**2 + L - M) / (2 * n))
    mu = sp.expand((n**2 - L + M) / (2 * n))
    if sp.expand(lam**2 - L) != 0 or sp.expand(mu**2 - M) != 0 or sp.expand(lam + mu - n) != 0:
        raise DerivationError("the exponent differences of the parabola do not square back")
    (s0, _), (s1, _), (s_inf, nu2) = _derived_squares()
    c_pair = sorted(
        {sp.expand((s_inf + e * sp.sqrt(nu2)) / 2) for e in (1, -1)}, key=sp.default_sort_key
    )
    best = None
    for ea, eb, ci in itertools.product((1, -1), (1, -1), (0, 1)):
        a, a2 = sp.expand((s0 + ea * lam) / 2), sp.expand((s0 - ea * lam) / 2)
        b, b2 = sp.expand((s1 + eb * mu) / 2), sp.expand((s1 - eb * mu) / 2)
        c, c2 = c_pair[ci], c_pair[1 - ci]
        A, B, C = hypergeometric_parameters(a, a2, b, b2, c, c2)
        Aq, Cq = _as_rational(A), _as_rational(C)
        if Aq is None or Aq.q != 1 or Aq > 0:
            continue
        N = int(-Aq)
        if Cq is not None and Cq.q == 1 and -N < Cq <= 0:
            continue  # the polynomial 2F1 is not defined
        if best is None or best[0] > N:
            best = (N, a, b, sp.expand(A), sp.expand(B), sp.expand(C))
    if best is None:
        raise DerivationError("no terminating Riemann reduction on a Liouvillian parabola")
    N, a, b, A, B, C = best
    S, Co = sp.symbols("S C")
    poly = sp.Integer(0)
    term = sp.Integer(1)
    for j in range(N + 1):
        # sin^N θ · z^j with z = (S + i C)/(2 S): homogeneous of degree N in (S, C)
        poly += term * S ** (N - j) * ((S + sp.I * Co) / 2) ** j
        term = sp.expand(term * (A + j) * (B + j) / ((C + j) * (j + 1)))
    H = sp.Poly(sp.expand(poly), S, Co)
    lead = next(c for c in H.coeffs() if c != 0)
    coeffs = {m: sp.radsimp(sp.expand(c / lead)) for m, c in H.terms()}
    if all(c.is_Rational for c in coeffs.values()):
        # integer coefficients without a common factor (a constant factor is free)
        den = math.lcm(*(int(c.q) for c in coeffs.values()))
        num = math.gcd(*(int(c * den) for c in coeffs.values()))
        coeffs = {m: c * den / num for m, c in coeffs.items()}
    kappa = sp.expand(-sp.I * (a - b))
    power = sp.expand(-(a + b) - N)
    expr = sp.Integer(0)
    for (i, j), c in coeffs.items():
        expr += sp.expand_complex(c) * sp.sin(theta) ** i * sp.cos(theta) ** j
    return sp.factor(sp.exp(sp.expand_complex(kappa) * theta) * sp.sin(theta) ** power * expr)


def residual(expr: sp.Expr, gamma: object, delta: object) -> sp.Expr:
    r"""b'' + 3 cot θ b' − (γ + δ cot θ) b of Eq. (21) for b = `expr`, simplified exactly.

    Examples
    --------
    >>> residual(sp.exp(-2 * theta) / sp.sin(theta) ** 2, 6, 2)
    0
    """
    g, d = _exact(gamma, "gamma"), _exact(delta, "delta")
    res = (
        sp.diff(expr, theta, 2)
        + 3 * sp.cot(theta) * sp.diff(expr, theta)
        - (g + d * sp.cot(theta)) * expr
    )
    # divide out the exponential and clear sines, then reduce modulo sin² + cos² = 1
    S, C = sp.symbols("S C")
    kappa = [f.args[0] / theta for f in expr.atoms(sp.exp)]
    scale = sp.exp(-sum(kappa, sp.Integer(0)) * theta) if len(kappa) == 1 else 1
    r = sp.expand(sp.powsimp(sp.expand(res * scale)))
    r = r.rewrite(sp.sin).subs({sp.sin(theta): S, sp.cos(theta): C})
    r = sp.together(sp.expand(r.subs(sp.cot(theta), C / S)))
    num, _den = sp.fraction(r)
    if num.has(theta):
        return sp.simplify(res)
    return sp.expand(sp.rem(sp.Poly(sp.expand(num), C), sp.Poly(C**2 + S**2 - 1, C)).as_expr())


# --------------------------------------------------------------------------------------------
# the verdict


def _constants(disk_or_constants: object) -> tuple[sp.Expr, sp.Expr]:
    if isinstance(disk_or_constants, (Disk, DiskConstants)):
        g, d = disk_or_constants.gamma, disk_or_constants.delta
        if not (isinstance(g, Fraction) and isinstance(d, Fraction)):
            raise ParameterError("disk_or_constants", "rounded constants", "exact constants")
        return sp.Rational(g.numerator, g.denominator), sp.Rational(d.numerator, d.denominator)
    if isinstance(disk_or_constants, dict):
        return _exact(disk_or_constants["gamma"], "gamma"), _exact(
            disk_or_constants["delta"], "delta"
        )
    if isinstance(disk_or_constants, (tuple, list)) and len(disk_or_constants) == 2:
        return _exact(disk_or_constants[0], "gamma"), _exact(disk_or_constants[1], "delta")
    raise ParameterError(
        "disk_or_constants", repr(disk_or_constants), "a Disk or a pair (gamma, delta)"
    )


def _root_string(square: sp.Expr) -> str:
    return str(sp.sqrt(square))


def kimura(disk_or_constants: Disk | DiskConstants | tuple | dict) -> KimuraVerdict:
    """Kimura's verdict on (23) for a disk or for raw constants (γ, δ) of Eq. (21), exactly.

    Parameters
    ----------
    disk_or_constants : Disk, DiskConstants, (gamma, delta) or {"gamma": ..., "delta": ...}
        γ, δ as exact rationals (int, Fraction, ``"10/3"``, ``"1e-30"``; a float is its exact
        binary value) or real algebraic sympy numbers (``"sqrt(2)"``, ``sp.sqrt(2)``).

    Returns
    -------
    KimuraVerdict

    Raises
    ------
    ParameterError
        If a constant is not an exact real algebraic number.

    Examples
    --------
    >>> v = kimura(("1/9", "1"))
    >>> v.liouvillian, v.condition, v.family, v.closed_form
    (True, 'A', 3, 'exp(theta/3)')
    >>> kimura((sp.Rational(1, 9) + sp.Rational(1, 10**30), 1)).liouvillian  # off by 1e-30
    False
    """
    g, d = _constants(disk_or_constants)
    squares = exponent_difference_squares(g, d)
    diffs = tuple(_root_string(s) for s in squares)
    a = case_a(squares)
    b = case_b(squares)
    parts = []
    if a is not None:
        parts.append(f"(A): {a} = +-lambda +- mu +- nu is an odd integer")
    if b is not None:
        parts.append(f"(B): row {b} of Schwarz's table")
    condition = {(True, True): "A and B", (True, False): "A", (False, True): "B"}.get(
        (a is not None, b is not None)
    )
    n = family(g, d)
    if (condition is None) != (n is None):
        raise DerivationError("Kimura's theorem and the derived Liouvillian parabolas disagree")
    if condition is None or n is None:  # both or neither, checked just above
        detail = "neither (A) nor (B): no signed sum of lambda, mu, nu is an odd integer"
        return KimuraVerdict(g, d, False, diffs, None, detail, None, n)  # type: ignore[arg-type]
    form = closed_form(g, d, n)
    return KimuraVerdict(g, d, True, diffs, condition, "; ".join(parts), str(form), n)  # type: ignore[arg-type]
