r"""Changes of variable of Eq. (21): u = cot θ, z = (1 + iu)/2 (Eqs. 22, 23) and t = tan(θ/2) (24).

Everything starts from the *derived* coefficients of (21) (:mod:`.reduction`), written
:math:`b'' + P(\theta) b' + Q(\theta) b = 0`. For a new variable s(θ),

.. math::

    b_{ss} + \frac{s'' + P s'}{s'^2}\, b_s + \frac{Q}{s'^2}\, b = 0,

and the coefficients are rewritten as rational functions of s by exact algebra (for u = cot θ:
:math:`\sin\theta = 1/w`, :math:`\cos\theta = u/w`, :math:`w^2 = 1 + u^2`, with w eliminated).

Examples
--------
>>> p, q = heun_form_coefficients()
>>> sp.factor(p)
-(t**2 - 3)/(t*(t**2 + 1))
"""

from __future__ import annotations

from dataclasses import dataclass
from functools import cache
from pathlib import Path

import sympy as sp

from ..errors import DerivationError
from . import kinematics as k
from ._trig import _angle_symbols, normal
from .reduction import second_order_coefficients
from .stamp import digest_line

__all__ = [
    "RIEMANN_PATH",
    "HeunParameters",
    "cot_form_coefficients",
    "general_heun_parameters",
    "generate_riemann_source",
    "heun_form_coefficients",
    "heun_polynomial_form",
    "heun_singular_points",
    "hypergeometric_parameters",
    "riemann_exponents",
    "stored_riemann_exponents",
    "write_riemann",
    "z_form_coefficients",
]

u, z, t, s = sp.symbols("u z t s")
gamma, delta = k.gamma, k.delta
th = k.theta
_S, _C = _angle_symbols(th)


def _in_gamma_delta(Q: sp.Expr) -> sp.Expr:
    # Q = -(gamma + delta cot θ) is *checked* (not assumed): we solve for the two numbers
    from .reduction import delta_expr, gamma_expr

    cot = sp.Symbol("cot")
    q0 = sp.cancel(normal(Q, [th]).subs({_C: cot * _S}))
    # Q is affine in cot θ: Q = A + B cot θ with A, B free of θ
    A = sp.cancel(q0.subs(cot, 0))
    B = sp.cancel(sp.diff(q0, cot))
    if sp.cancel(q0 - A - B * cot) != 0 or A.has(_S) or B.has(_S):
        raise DerivationError("Q of (21) is not affine in cot(theta)")
    if sp.cancel(A + gamma_expr) != 0 or sp.cancel(B + delta_expr) != 0:
        raise DerivationError("Q of (21) is not -(gamma + delta cot theta)")
    return -(gamma + delta * sp.cot(th))


@cache
def _PQ() -> tuple[sp.Expr, sp.Expr]:
    P, Q = second_order_coefficients()
    return P, _in_gamma_delta(Q)


def _rationalize_w(expr: sp.Expr, w: sp.Symbol, w2: sp.Expr) -> sp.Expr:
    """Eliminate w from a rational function of (x, w) with w**2 = w2, if it is even in w."""

    def red(p: sp.Expr) -> tuple[sp.Expr, sp.Expr]:
        P = sp.Poly(sp.expand(p), w)
        a, b = sp.S.Zero, sp.S.Zero
        for (m,), c in zip(P.monoms(), P.coeffs(), strict=True):
            if m % 2:
                b += c * w2 ** (m // 2)
            else:
                a += c * w2 ** (m // 2)
        return sp.expand(a), sp.expand(b)

    n, d = sp.fraction(sp.together(expr))
    na, nb = red(n)
    da, db = red(d)
    # (na + nb w)/(da + db w) * (da - db w)/(da - db w)
    num_a = sp.expand(na * da - nb * db * w2)
    num_b = sp.expand(nb * da - na * db)
    den = sp.expand(da**2 - db**2 * w2)
    if sp.cancel(num_b) != 0:
        raise DerivationError("expression is odd in the square root")
    return sp.cancel(num_a / den)


def _transform(new: sp.Symbol, sprime: sp.Expr, sdd: sp.Expr, sc_of: dict) -> tuple:
    P, Q = _PQ()
    p = (sdd + P * sprime) / sprime**2
    q = Q / sprime**2
    out = []
    for c in (p, q):
        c = sp.together(normal(c, [th]).xreplace(sc_of))
        out.append(c)
    return tuple(out)


@cache
def cot_form_coefficients() -> tuple[sp.Expr, sp.Expr]:
    r"""(p, q) of :math:`b_{uu} + p b_u + q b = 0`, u = cot θ (the unnumbered form before (22)).

    Examples
    --------
    >>> p, q = cot_form_coefficients()
    >>> sp.factor(p), sp.factor(q)
    (-u/(u**2 + 1), -(delta*u + gamma)/(u**2 + 1)**2)
    """
    w = sp.Symbol("w", positive=True)
    sprime = -1 / sp.sin(th) ** 2
    sdd = 2 * sp.cos(th) / sp.sin(th) ** 3
    p, q = _transform(u, sprime, sdd, {_S: 1 / w, _C: u / w})
    return tuple(sp.factor(_rationalize_w(c, w, 1 + u**2)) for c in (p, q))


@cache
def z_form_coefficients() -> tuple[sp.Expr, sp.Expr]:
    r"""(p, q) of (22): :math:`b_{zz} + p\, b_z + q\, b = 0` for z = (1 + iu)/2.

    Examples
    --------
    >>> p, q = z_form_coefficients()
    >>> p
    -(2*z - 1)/(2*z*(z - 1))
    """
    pu, qu = cot_form_coefficients()
    uz = sp.I * (1 - 2 * z)  # u(z)
    du = sp.diff(uz, z)
    # b_z = b_u du, b_zz = b_uu du**2 (linear map)
    p = sp.factor(sp.expand(pu.subs(u, uz) * du))
    q = sp.factor(sp.expand(qu.subs(u, uz) * du**2))
    return p, q


def _indicial(p: sp.Expr, q: sp.Expr, x: sp.Symbol, point) -> list[sp.Expr]:
    rho = sp.Symbol("rho")
    if point is sp.oo:
        p0 = sp.limit(sp.cancel(x * p), x, sp.oo)
        q0 = sp.limit(sp.cancel(x**2 * q), x, sp.oo)
        poly = rho * (rho + 1) - p0 * rho + q0  # b ~ x**(-rho)
    else:
        p0 = sp.cancel((x - point) * p).subs(x, point)
        q0 = sp.cancel((x - point) ** 2 * q).subs(x, point)
        poly = rho * (rho - 1) + p0 * rho + q0
    return sp.solve(sp.expand(poly), rho)


@cache
def riemann_exponents() -> dict[str, tuple[sp.Expr, sp.Expr]]:
    r"""Exponents of (22) at z = 0, 1, ∞ (the paper's (a1, a2), (b1, b2), (c1, c2)).

    At infinity the exponent c means :math:`b \sim z^{-c}`.

    Examples
    --------
    >>> ex = riemann_exponents()
    >>> ex["infinity"]
    (-2, 0)
    >>> sp.expand(sum(ex["0"]) + sum(ex["1"]) + sum(ex["infinity"]))
    1
    """
    p, q = z_form_coefficients()
    out = {}
    for name, pt in (("0", 0), ("1", 1), ("infinity", sp.oo)):
        roots = _indicial(p, q, z, pt)
        out[name] = tuple(sorted(roots, key=sp.default_sort_key))
    return out


RIEMANN_PATH = Path(__file__).with_name("_riemann.py")
_POINTS = ("0", "1", "infinity")

_RIEMANN_HEADER = '''"""The exponents of (22) at z = 0, 1, infinity -- GENERATED, do not edit.

Written by ``scripts/generate_riemann.py`` from the sympy derivation
(:func:`heundisk.equations.transforms.riemann_exponents`: the Lagrangian, the reduction to (21),
the change of variable z = (1 + i cot theta)/2 and the indicial equations), which takes tens of
seconds; :func:`heundisk.equations.transforms.stored_riemann_exponents` reads this file back.
Each exponent is stored as the ``sympy.srepr`` of the exact expression in the symbols ``gamma``
and ``delta`` (its ``str`` in the comment above it). A slow test checks that the file is current;
its last line, the digest of the derivation (:mod:`heundisk.equations.stamp`), a fast one.
"""

__all__ = ["EXPONENTS"]

EXPONENTS = {
'''


def generate_riemann_source() -> str:
    """The text of ``_riemann.py``: :func:`riemann_exponents` as exact ``srepr`` strings.

    Runs the derivation (tens of seconds).
    """
    ex = riemann_exponents()
    lines = [_RIEMANN_HEADER.rstrip("\n")]
    for point in _POINTS:
        lines.append(f"    {point!r}: (")
        for r in ex[point]:
            lines.append(f"        # {r}")
            lines.append(f"        {sp.srepr(r)!r},")
        lines.append("    ),")
    lines.append("}")
    return "\n".join(lines) + "\n\n\n" + digest_line()


def write_riemann(path: Path | None = None) -> Path:
    """Write :func:`generate_riemann_source` to `path` (default: the package's ``_riemann.py``)."""
    path = RIEMANN_PATH if path is None else Path(path)
    path.write_text(generate_riemann_source())
    return path


@cache
def stored_riemann_exponents() -> dict[str, tuple[sp.Expr, sp.Expr]]:
    r"""The exponents of (22) at z = 0, 1, ∞ as :func:`riemann_exponents` gives them, read back.

    From the generated ``heundisk/equations/_riemann.py`` (exact sympy expressions in
    ``k.gamma``, ``k.delta``), in milliseconds instead of the derivation's tens of seconds. A
    slow test checks that the file is the current derivation; a fast one that the stored
    exponents give a solution of (21) (Riemann's reduction to 2F1, evaluated by mpmath, against
    the generated coefficients of (21) from :mod:`heundisk.equations._numeric`).

    Examples
    --------
    >>> ex = stored_riemann_exponents()
    >>> ex["infinity"]
    (-2, 0)
    >>> sp.expand(sum(ex["0"]) + sum(ex["1"]) + sum(ex["infinity"]))  # Fuchs' relation
    1
    """
    from ._riemann import EXPONENTS

    names = {"gamma": gamma, "delta": delta}
    out = {}
    for point in _POINTS:
        pair = tuple(sp.sympify(text, locals=names) for text in EXPONENTS[point])
        if len(pair) != 2 or not pair[0].free_symbols | pair[1].free_symbols <= {gamma, delta}:
            raise DerivationError(f"_riemann.py: a malformed exponent pair at z = {point}")
        out[point] = (pair[0], pair[1])
    return out


def hypergeometric_parameters(a1, a2, b1, b2, c1, c2) -> tuple[sp.Expr, sp.Expr, sp.Expr]:
    r"""(a, b, c) of the 2F1 with :math:`b = z^{a_1}(1-z)^{b_1}\,{}_2F_1(a, b; c; z)` solving (23).

    Riemann's reduction: a = a1 + b1 + c1, b = a1 + b1 + c2, c = 1 + a1 - a2 (requires the
    Fuchs relation a1 + a2 + b1 + b2 + c1 + c2 = 1, checked in the tests).

    Examples
    --------
    For (23), c1 = 0 and c2 = -2, so b = a - 2:

    >>> x1, x2, y1, y2 = sp.symbols("a1 a2 b1 b2")
    >>> hypergeometric_parameters(x1, x2, y1, y2, 0, -2)
    (a1 + b1, a1 + b1 - 2, a1 - a2 + 1)
    """
    return a1 + b1 + c1, a1 + b1 + c2, 1 + a1 - a2


@cache
def heun_form_coefficients() -> tuple[sp.Expr, sp.Expr]:
    r"""(p, q) of (24): :math:`b_{tt} + p\, b_t + q\, b = 0` for t = tan(θ/2).

    Examples
    --------
    >>> p, q = heun_form_coefficients()
    >>> sp.factor(q)
    2*(delta*t**2 - delta - 2*gamma*t)/(t*(t**2 + 1)**2)
    """
    sprime = 1 / (1 + sp.cos(th))  # dt/dθ = (1 + t**2)/2 = 1/(1 + cos θ)
    sdd = sp.sin(th) / (1 + sp.cos(th)) ** 2
    p, q = _transform(t, sprime, sdd, {_S: 2 * t / (1 + t**2), _C: (1 - t**2) / (1 + t**2)})
    return sp.factor(sp.cancel(p)), sp.factor(sp.cancel(q))


def heun_polynomial_form() -> tuple[sp.Expr, sp.Expr, sp.Expr]:
    r"""Polynomial coefficients of (24): :math:`A_2 b_{tt} + A_1 b_t + A_0 b = 0`.

    Normalized so that :math:`A_2 = t(1+t^2)^2`.

    Examples
    --------
    >>> A2, A1, A0 = heun_polynomial_form()
    >>> sp.expand(A1 - (3 - t**2) * (1 + t**2)), sp.expand(A0 + 4*gamma*t - 2*delta*t**2 + 2*delta)
    (0, 0)
    """
    p, q = heun_form_coefficients()
    A2 = t * (1 + t**2) ** 2
    return A2, sp.factor(sp.cancel(p * A2)), sp.expand(sp.cancel(q * A2))


@cache
def heun_singular_points() -> dict[object, tuple[sp.Expr, sp.Expr]]:
    r"""The singular points of (24) (0, i, -i, ∞, all regular) and their exponents.

    Examples
    --------
    >>> ex = heun_singular_points()
    >>> ex[0], ex[sp.oo]
    ((-2, 0), (-2, 0))
    """
    p, q = heun_form_coefficients()
    return {
        pt: tuple(sorted(_indicial(p, q, t, pt), key=sp.default_sort_key))
        for pt in (0, sp.I, -sp.I, sp.oo)
    }


@dataclass(frozen=True)
class HeunParameters:
    r"""The map of (24) to the general Heun equation.

    :math:`b(t) = (1 - s)^{\sigma_1}(1 + s)^{\sigma_2}\, w(s)` with :math:`t = i s`, and
    :math:`w'' + \left(\frac{\gamma_H}{s} + \frac{\delta_H}{s-1} + \frac{\epsilon_H}{s-a}\right) w'
    + \frac{\alpha_H\beta_H s - q_H}{s(s-1)(s-a)} w = 0`, a = -1.
    """

    a: sp.Expr
    q: sp.Expr
    alpha: sp.Expr
    beta: sp.Expr
    gamma: sp.Expr
    delta: sp.Expr
    epsilon: sp.Expr
    sigma1: sp.Expr
    sigma2: sp.Expr


@cache
def general_heun_parameters() -> HeunParameters:
    r"""Parameters of the standard general Heun equation equivalent to (24).

    The singular points t = 0, i, -i, ∞ go to s = 0, 1, -1, ∞ under t = i s, and the factor
    :math:`(1-s)^{\sigma_1}(1+s)^{\sigma_2}` (σ1, σ2 exponents of (24) at t = i, -i) moves one
    exponent to 0 at s = ±1. The accessory parameter q is reduced with the indicial equations
    :math:`\sigma_1^2 - 3\sigma_1 + \gamma - i\delta = 0`, :math:`\sigma_2^2 - 3\sigma_2 +
    \gamma + i\delta = 0`, so the result is polynomial in σ1, σ2 (symbols ``sigma1, sigma2``;
    their values are the fields ``sigma1, sigma2``).

    Examples
    --------
    >>> H = general_heun_parameters()
    >>> H.a, H.gamma, H.delta, H.epsilon
    (-1, 3, 2*sigma1 - 2, 2*sigma2 - 2)
    >>> H.alpha, H.beta
    (sigma1 + sigma2, sigma1 + sigma2 - 2)
    >>> H.q
    -2*I*delta - 3*sigma1 + 3*sigma2
    """
    ex = heun_singular_points()
    g1, g2 = sp.symbols("sigma1 sigma2")
    rel = {g1: g1**2 - 3 * g1 + gamma - sp.I * delta, g2: g2**2 - 3 * g2 + gamma + sp.I * delta}
    # the indicial relations are the ones of (24) at t = i and t = -i
    for pt, g in ((sp.I, g1), (-sp.I, g2)):
        for root in ex[pt]:
            if sp.expand(rel[g].subs(g, root)) != 0:
                raise DerivationError("exponent relation of (24) not satisfied")

    def red(expr: sp.Expr) -> sp.Expr:
        expr = sp.expand(expr)
        for g in (g1, g2):
            expr = sp.rem(sp.Poly(expr, g), sp.Poly(rel[g], g)).as_expr()
        return sp.expand(expr)

    A2, A1, A0 = heun_polynomial_form()
    # b = (1 - s)**g1 (1 + s)**g2 w(s), t = i s; with W = w'/w etc. the logarithmic derivative
    # of the prefactor is lp = -g1/(1 - s) + g2/(1 + s)
    lp = -g1 / (1 - s) + g2 / (1 + s)
    lpp = sp.diff(lp, s)
    # d/dt = -i d/ds:  b_t/pref = -i (w' + lp w),  b_tt/pref = -(w'' + 2 lp w' + (lp' + lp**2) w)
    A2s, A1s, A0s = (c.subs(t, sp.I * s) for c in (A2, A1, A0))
    c2 = -A2s
    c1 = -2 * lp * A2s - sp.I * A1s
    c0 = -(lpp + lp**2) * A2s - sp.I * lp * A1s + A0s
    p1 = sp.cancel(c1 / c2)
    res = {pt: red(sp.cancel(sp.limit((s - pt) * p1, s, pt))) for pt in (0, 1, -1)}
    P0 = sp.cancel(c0 / c2 * s * (s - 1) * (s + 1))
    n0, d0 = sp.fraction(sp.together(P0))
    n0 = red(sp.expand(n0))
    frac = sp.cancel(n0 / d0)
    num, den = sp.fraction(frac)
    # reduce num modulo the relations and retry the division by the denominator
    qpoly, rpoly = sp.div(sp.Poly(red(num), s), sp.Poly(den, s))
    if red(rpoly.as_expr()) != 0:
        raise DerivationError("the transformed equation is not of Heun form")
    lin = sp.Poly(red(qpoly.as_expr()), s)
    if lin.degree() > 1:
        raise DerivationError("the transformed equation is not of Heun form")
    ab = red(lin.coeff_monomial(s))
    qH = red(-lin.coeff_monomial(1))
    alpha_H, beta_H = g1 + g2, g1 + g2 - 2
    if red(alpha_H * beta_H - ab) != 0:
        raise DerivationError("exponents at infinity do not match alpha*beta")
    return HeunParameters(
        a=sp.Integer(-1),
        q=sp.factor_terms(qH),
        alpha=alpha_H,
        beta=beta_H,
        gamma=res[0],
        delta=res[1],
        epsilon=res[-1],
        sigma1=ex[sp.I][0],
        sigma2=ex[-sp.I][0],
    )
