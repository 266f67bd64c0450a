r"""The second local solution of Heun's equation at z = 0 (exponent 1 − γ), logarithmic or not.

**γ not an integer.** The exponents 0 and 1 − γ at z = 0 do not differ by an integer, and
(DLMF 31.3.2)

.. math::

    y_2(z) = z^{1-\gamma}\, H\ell\big(a, (a\delta + \epsilon)(1-\gamma) + q;\
        \alpha + 1 - \gamma, \beta + 1 - \gamma, 2 - \gamma, \delta; z\big)

is a second solution (ε is unchanged by the shift), with the principal power
:math:`z^{1-\gamma} = \exp((1-\gamma)\,\mathrm{Log}\, z)` and Hℓ on its principal branch: the
continuation of the Frobenius solution along [0, z], analytic in the plane cut along
(−∞, 0] and the cuts of Hℓ. :math:`W(H\ell, y_2) = (1-\gamma)\, w(z)`, with
:math:`w(z) = z^{-\gamma} (1-z)^{-\delta} (1 - z/a)^{-\epsilon}` (Abel's formula, normalised
at 0).

**γ = 0, −1, −2, ….** Hℓ does not exist (DLMF 31.3.1), but the same formula does: 2 − γ ≥ 2,
and :math:`z^{1-\gamma}` is an integer power, so y2 is analytic at 0 and has no cut on
(−∞, 0]. It is then the solution regular at 0; the other one is logarithmic (it is
:math:`z^{1-\gamma}` times the logarithmic solution below of the shifted equation).

**γ = n + 1, n = 0, 1, 2, … (the logarithmic case).** The exponents 0 and −n differ by an
integer and the second solution has, in general, a logarithm (DLMF 31.3 and the Frobenius
method with log terms). By reduction of order, with w(z) as above,

.. math::

    y = H\ell(z)\, v(z), \quad v' = \frac{w}{H\ell^2} = z^{-n-1} \varphi(z), \quad
    \varphi(z) = \frac{(1-z)^{-\delta} (1-z/a)^{-\epsilon}}{H\ell(z)^2}
    = \sum_{k \ge 0} \varphi_k z^k \ (\varphi_0 = 1),

so :math:`v = \varphi_n \log z + \sum_{k \ne n} \varphi_k z^{k-n}/(k-n)`. The solution
returned is normalised like Frobenius's:

.. math::

    y_2 = \kappa\, H\ell(z) \log z + z^{-n} \sum_{j \ge 0} e_j z^j, \qquad e_0 = 1,\ e_n = 0
    \ (n \ge 1); \qquad y_2 = H\ell(z) \log z + \sum_{j \ge 1} e_j z^j\ (n = 0),

that is :math:`y_2 = \lambda H\ell\, v - t\, H\ell` with λ = −n (λ = 1 for n = 0) and t the
constant term of :math:`\lambda H\ell\,(v - \varphi_n \log z)`; then :math:`\kappa = \lambda
\varphi_n` (it may vanish: then y2 has no logarithm) and :math:`W(H\ell, y_2) = \lambda\, w(z)`
— for n ≥ 1 the same (1 − γ) w(z) as in the non-integer case. The principal branch uses
Log z, and is continued along [0, z] like Hℓ: analytic in the plane cut along (−∞, 0] and the
cuts of Hℓ.

*Proof of the digits.* The φ_k are computed in ball arithmetic from the balls of the Maclaurin
coefficients of Hℓ (power series exp, log and inverse of balls, so every φ_k is enclosed). For
the tail, choose :math:`\rho \le \min(1, |a|)/2` with
:math:`S = \sum_{m \ge 1} |c_m| \rho^m < 1` (the c_m summed in balls up to N, beyond N by the
proven majorant of :mod:`heundisk.heun.series`). Then on :math:`|z| \le \rho`,
:math:`|H\ell| \ge 1 - S`, :math:`|(1-z)^{-\delta}| = e^{-\Re(\delta \mathrm{Log}(1-z))}
\le e^{|\delta| \cdot (-\log(1-\rho))}`, likewise for :math:`(1-z/a)^{-\epsilon}` with
:math:`\rho/|a|`, so :math:`|\varphi| \le M = e^{|\delta| L_1 + |\epsilon| L_a}/(1-S)^2` and
by Cauchy :math:`|\varphi_k| \le M \rho^{-k}`. At
:math:`|z| \le \eta\rho`, η < 1, the tails beyond N (N ≥ n) are

.. math::

    \Big|\sum_{k > N} \frac{\varphi_k z^{k-n}}{k-n}\Big|
    \le \frac{M \rho^{-n} \eta^{N+1-n}}{1-\eta}, \qquad
    \Big|\sum_{k > N} \varphi_k z^{k-n-1}\Big| \le \frac{M \rho^{-n-1} \eta^{N-n}}{1-\eta}.

They are added to the balls of v and v' at a point x0 of [0, z] with
:math:`|x_0| \le \eta\rho`; Hℓ(x0) and Hℓ'(x0) come from
:func:`~heundisk.heun.series.maclaurin_values` (proven), and the state (y2, y2') at x0 is
continued to z by the certified steps of :mod:`.continuation` (y2 solves the same equation).
Every digit returned is proven, as for :func:`~heundisk.heun.function.heung`.

**Along a path.** :func:`second_solution_path` starts from the local state at a point x0 of
the first leg (principal Log there) and continues it along the polygon, which may wind around
0, 1 and a: the multivalued second solution (Motygin's ``HeunSmv``).
"""

from __future__ import annotations

import functools
import math
from collections.abc import Sequence
from fractions import Fraction
from typing import Any

from flint import acb, acb_series, arb

from ..core.balls import bits_for, working_precision
from ..core.majorants import tail_bounds, terms_for
from ..core.numbers import check_dps
from ..errors import ParameterError, PrecisionLossError
from .continuation import Continuation, State, on_segment, plan_leg
from .equation import Exact, HeunEquation, exact_complex, shown
from .function import _certified, _to_mp
from .series import (
    error_ball,
    maclaurin_coefficients,
    maclaurin_majorant,
    maclaurin_radius,
    maclaurin_values,
)

__all__ = [
    "log_series_bounds",
    "second_solution",
    "second_solution_parameters",
    "second_solution_path",
]

_BOUND_PREC = 64
_ONE = Exact(Fraction(1))
_ZERO = Exact(Fraction(0))


def second_solution_parameters(eq: HeunEquation) -> HeunEquation:
    """The parameters of the Hℓ in y2 (module docstring), exactly.

    Examples
    --------
    >>> eq = HeunEquation.read(2, 0, 1, 1, "1/2", 1)
    >>> p = second_solution_parameters(eq)
    >>> p.q.re, p.alpha.re, p.gamma.re
    (Fraction(7, 4), Fraction(3, 2), Fraction(3, 2))
    """
    g1 = _ONE - eq.gamma
    return HeunEquation(
        a=eq.a,
        q=(eq.a * eq.delta + eq.epsilon) * g1 + eq.q,
        alpha=eq.alpha + g1,
        beta=eq.beta + g1,
        gamma=_ONE + g1,
        delta=eq.delta,
    )


def _integer_gamma(g: Exact) -> int | None:
    return int(g.re) if g.im == 0 and g.re.denominator == 1 else None


def _read(
    a: object, q: object, alpha: object, beta: object, gamma: object, delta: object
) -> HeunEquation:
    """The equation; γ = 0, −1, … allowed here (y2 exists, Hℓ does not)."""
    g = exact_complex(gamma, "gamma")
    if _integer_gamma(g) is not None and g.re <= 0:
        # HeunEquation.read refuses these gammas (no Hl); y2 lives in the shifted equation
        ok = HeunEquation.read(a, q, alpha, beta, 1, delta)
        return HeunEquation(ok.a, ok.q, ok.alpha, ok.beta, g, ok.delta)
    return HeunEquation.read(a, q, alpha, beta, gamma, delta)


# -- the logarithmic case -------------------------------------------------------------------


@functools.lru_cache(maxsize=32)
def log_series_bounds(eq: HeunEquation) -> tuple[arb, arb]:
    """(ρ, M): a radius ρ ≤ min(1, |a|)/2 and M ≥ |φ| on |z| ≤ ρ (module docstring), proven.

    ρ is halved until the proven bound S of Σ_{m≥1} |c_m| ρ^m is below 1/2 (Hℓ has no zero
    in the closed disc); :class:`~heundisk.errors.PrecisionLossError` if that needs ρ < 2^-60.
    Computed at 64 bits whatever the working precision (bounds only), hence cached.

    Examples
    --------
    >>> rho, M = log_series_bounds(HeunEquation.read(2, 0, 0, 0, 1, 0))  # Hl = 1, phi = 1
    >>> float(rho), float(M)
    (0.5, 1.0)
    """
    with working_precision(_BOUND_PREC):
        p = eq.balls()
        absa = abs(p["a"])
        r = arb(arb(1).min(absa).lower())
        n_coef = 40
        coeffs = maclaurin_coefficients(eq, n_coef + 1, p)
        maj = None
        while maj is None and n_coef < 5000:
            n_coef = 2 * n_coef
            coeffs = maclaurin_coefficients(eq, n_coef + 1, p)
            maj = maclaurin_majorant(eq, coeffs)
        if maj is None:
            raise PrecisionLossError("no majorant of the Maclaurin series of Hl was proven")
        rho = r / 2
        for _ in range(60):
            eta = arb((rho / r).upper())
            S = arb(0)
            rm = arb(1)
            for c in coeffs[1:]:
                rm = rm * rho
                S += arb(abs(c).upper()) * rm
            tv, _td = tail_bounds(maj.K, maj.s, len(coeffs) - 1, eta, r)
            S = arb((S + tv).upper())
            if S < 0.5:
                L1 = -arb(arb(1 - rho).lower()).log()
                La = -arb(arb(1 - rho / arb(absa.lower())).lower()).log()
                expo = abs(p["delta"]) * L1 + abs(p["epsilon"]) * La
                M = arb((expo.exp() / (1 - S) ** 2).upper())
                return arb(rho.lower()), M
            rho = rho / 2
    raise PrecisionLossError("Hl has a zero too close to 0 for the logarithmic solution")


def _phi(eq: HeunEquation, p: dict[str, acb], N: int) -> list[acb]:
    """φ_0, ..., φ_N (module docstring) in balls, by power-series arithmetic."""
    import flint

    c = maclaurin_coefficients(eq, N + 1, p)
    with working_precision(flint.ctx.prec, cap=N + 1):  # flint's series length is ctx.cap
        H = acb_series(c, prec=N + 1)
        log1 = acb_series([acb(1), acb(-1)], prec=N + 1).log()  # Log(1 - z)
        loga = acb_series([acb(1), -1 / p["a"]], prec=N + 1).log()  # Log(1 - z/a)
        f = (-p["delta"] * log1 - p["epsilon"] * loga).exp() * H.inv() ** 2
        phi = list(f.coeffs())[: N + 1]
    return phi + [acb(0)] * (N + 1 - len(phi))  # trailing zero coefficients are dropped


def _log_state(eq: HeunEquation, x: Exact, bits: int) -> State:
    """(y2, y2') at x, |x| ≤ ρ/2 (the logarithmic case, γ = n + 1), proven."""
    n = int(eq.gamma.re) - 1
    rho, M = log_series_bounds(eq)
    xb = x.ball()
    with working_precision(_BOUND_PREC):
        eta = arb((arb(abs(xb).upper()) / rho).upper())
        if not eta < 1:
            raise PrecisionLossError("the logarithmic series was asked beyond its disc")
        ratio = float(eta.mid())
    p = eq.balls()
    lam = -n if n >= 1 else 1
    N = n + max(2, terms_for(bits + 8, max(ratio, 1e-300), 0))
    for _ in range(60):
        with working_precision(_BOUND_PREC):
            tv = M * rho ** (-n) * eta ** (N + 1 - n) / (1 - eta)
            td = M * rho ** (-n - 1) * eta ** (N - n) / (1 - eta)
            if tv * rho**n <= arb(2) ** -bits and td * rho ** (n + 1) <= arb(2) ** -bits:
                break
        N = int(N * 1.15) + 8
    else:
        raise PrecisionLossError("the logarithmic series tail was not bounded")
    phi = _phi(eq, p, N)
    c = maclaurin_coefficients(eq, n + 1, p)
    on_axis = eq.is_real and x.is_real  # then x > 0 and everything is real
    # v - phi_n Log x and its derivative, summed by Horner in x (x^-n factored out)
    num = [phi[k] / (k - n) if k != n else acb(0) for k in range(N + 1)]
    B = acb(0)
    for k in range(N, -1, -1):
        B = B * xb + num[k]
    B = B / xb**n if n else B
    dB = acb(0)
    for k in range(N, -1, -1):
        dB = dB * xb + (phi[k] if k != n else acb(0))
    dB = dB / xb ** (n + 1)
    B += error_ball(tv.abs_upper(), on_axis)
    dB += error_ball(td.abs_upper(), on_axis)
    t = sum((c[j] * phi[n - j] / (-j) for j in range(1, n + 1)), acb(0)) * lam
    L = xb.log()
    v = (phi[n] * L + B) * lam - t
    dv = (phi[n] / xb + dB) * lam
    ((h, h1),) = maclaurin_values(eq, [xb], bits, p)
    return h * v, h1 * v + h * dv


def _local_state(eq: HeunEquation, x: Exact, bits: int) -> State:
    """(y2, y2') at a point x near 0 (inside the disc of the series), any γ, proven."""
    g = _integer_gamma(eq.gamma)
    if g is not None and g >= 1:
        return _log_state(eq, x, bits)
    eq2 = second_solution_parameters(eq)
    ((h, h1),) = maclaurin_values(eq2, [x.ball()], bits, eq2.balls())
    return _power_times(eq, x, h, h1)


def _power_times(eq: HeunEquation, x: Exact, h: acb, h1: acb) -> State:
    """(z^(1−γ) h, (z^(1−γ) h)') at x from h = Hℓ(eq2)(x), h1 = its derivative."""
    zb = x.ball()
    g1 = (_ONE - eq.gamma).ball()
    g = _integer_gamma(eq.gamma)
    if g is not None:  # g <= 0: an integer power, exact at negative z as well
        power = zb ** (1 - g)
        return power * h, power * h1 + ((1 - g) * zb ** (-g) * h if g < 1 else acb(0))
    power = (zb.log() * g1).exp()
    return power * h, power * (g1 * h / zb + h1)


def _start_on(eq: HeunEquation, first: Exact) -> Exact:
    """A point x0 of the segment [0, first], exactly on it, well inside the local discs."""
    rho = min(maclaurin_radius(eq), maclaurin_radius(second_solution_parameters(eq)))
    g = _integer_gamma(eq.gamma)
    if g is not None and g >= 1:
        rho = min(rho, 0.5 * float(log_series_bounds(eq)[0].mid()) * (1 - 2.0**-20))
    n1 = math.sqrt(float(first.abs2()))
    if n1 <= rho:
        return first
    return first.scale(Fraction(rho / n1))


def _finish(v: acb, dps: int, real: bool) -> Any:
    """The value rounded once to dps digits if its ball certifies them, else None."""
    if real:
        if not v.imag.contains(0):  # cannot happen; never drop a part
            raise PrecisionLossError("a value expected real has an imaginary part")
        v = acb(v.real)
    if _certified(v, dps, real):
        import mpmath

        with mpmath.workdps(dps):
            return _to_mp(v, dps, real)
    return None


def second_solution(
    a: object,
    q: object,
    alpha: object,
    beta: object,
    gamma: object,
    delta: object,
    z: object,
    derivative: int = 0,
    *,
    dps: int = 15,
) -> Any:
    r"""The second local solution y2 at 0 (module docstring), principal branch; proven digits.

    Parameters are as for :func:`~heundisk.heun.function.heung`, except that γ may be any
    complex number: γ ∉ ℤ gives z^(1−γ) Hℓ(…); γ = 1, 2, … the logarithmic solution;
    γ = 0, −1, … the power solution z^(1−γ) Hℓ(…) (analytic at 0). z is a single point off
    (−∞, 0] (except for γ = 0, −1, …) and the cuts of Hℓ.

    Examples
    --------
    With αβ = q = 0 the equation is first order in w': for γ = δ = 1/2 (ε = 0),
    w' ∝ z^(−1/2) (1 − z)^(−1/2), and the solution z^(1/2)(1 + …) is arcsin(√z):

    >>> import mpmath
    >>> v = second_solution(2, 0, 0, 0, "1/2", "1/2", "0.25", dps=30)
    >>> with mpmath.workdps(30):
    ...     abs(v - mpmath.asin(mpmath.sqrt(mpmath.mpf("0.25")))) < 1e-29
    True

    The logarithmic case γ = 1 with δ = 1/2, ε = 0: w' = 1/(z √(1 − z)), and
    y2 = Log z + O(z) is Log(4 (1 − √(1 − z))/(1 + √(1 − z))):

    >>> v = second_solution(2, 0, 0, "1/2", 1, "1/2", "0.75", dps=30)
    >>> with mpmath.workdps(40):
    ...     s = mpmath.sqrt(1 - mpmath.mpf("0.75"))
    ...     abs(v - mpmath.log(4 * (1 - s) / (1 + s))) < 1e-29
    True
    """
    dps = check_dps(dps)
    if isinstance(derivative, bool) or derivative not in (0, 1):
        raise ParameterError("derivative", repr(derivative), "0 or 1")
    eq = _read(a, q, alpha, beta, gamma, delta)
    x = exact_complex(z, "z")
    g = _integer_gamma(eq.gamma)
    if g is not None and g <= 0:
        if eq.on_cut(x):
            raise ParameterError("z", shown(z, x), "a point off [1,inf) and a*[1,inf)")
    elif (x.im == 0 and x.re <= 0) or eq.on_cut(x):
        raise ParameterError("z", shown(z, x), "a point off (-inf,0], [1,inf) and a*[1,inf)")
    real = eq.is_real and x.is_real
    bits = bits_for(dps) + 24
    for _ in range(5):
        with working_precision(bits + 16):
            if x.abs2() == 0:  # g <= 0 integer: y2(0) = 0, y2'(0) = 1 if gamma = 0
                y = (acb(0), acb(1 if g == 0 else 0))
            else:
                y = second_solution_state(eq, x, bits)
            out = _finish(y[derivative], dps, real)
            if out is not None:
                return out
        bits = int(bits * 1.6) + 64
    raise PrecisionLossError(f"y2 at z = {x} could not be certified to {dps} digits")


def second_solution_state(eq: HeunEquation, x: Exact, bits: int) -> State:
    """(y2, y2') at x ≠ 0 off the cuts, principal branch, as balls of about `bits` bits.

    A building block inside the package (not in ``__all__``: it takes balls and bits).

    The state :func:`second_solution` rounds (module docstring: logarithmic for γ = 1, 2, …,
    a power times Hℓ otherwise); for callers that combine it with other states
    (:func:`heundisk.heun.connection.connection_matrix`). Call it in a
    :func:`~heundisk.core.balls.working_precision` context of a few more bits.
    """
    g = _integer_gamma(eq.gamma)
    if g is not None and g >= 1:
        return _continued(eq, [x], bits, principal=True)
    eq2 = second_solution_parameters(eq)
    h, h1 = Continuation(eq2, bits).principal(x)
    return _power_times(eq, x, h, h1)


def _continued(eq: HeunEquation, pts: list[Exact], bits: int, principal: bool) -> State:
    """y2's state continued from x0 on [0, pts[0]] along the polygon pts (detours planned)."""
    x0 = _start_on(eq, pts[0])
    y = _local_state(eq, x0, bits)
    cont = Continuation(eq, bits)
    c = x0
    for w in pts:
        for leg in plan_leg(eq, c, w) if w != c else []:
            y = cont.along_leg(c, y, leg, [], False)
            c = leg
    return y


def second_solution_path(
    a: object,
    q: object,
    alpha: object,
    beta: object,
    gamma: object,
    delta: object,
    path: Sequence[object],
    derivative: int = 0,
    *,
    dps: int = 15,
) -> Any:
    r"""y2 continued from 0 along the polygon 0 → path[0] → … → path[-1] (any branch).

    The multivalued second solution (Motygin's ``HeunSmv``): the local y2 of
    :func:`second_solution` (principal Log / power on the first leg, near 0), continued
    along straight legs through the points, which may wind around 0, 1 and a (no leg may
    pass through them; a leading 0 in `path` is ignored). For a path homotopic to [0, z] in
    the plane cut along (−∞, 0] and the cuts of Hℓ, this is :func:`second_solution`.

    Examples
    --------
    Once around z = 0 (counter-clockwise): the logarithm gains 2πi, so y2 gains 2πi κ Hℓ —
    for γ = 1, κ = 1:

    >>> import mpmath
    >>> pars = (2, "0.3", "0.5", "1.5", 1, "0.7")
    >>> loop = ["0.5", "0.5j", "-0.5", "-0.5j", "0.5"]
    >>> from heundisk.heun import heung
    >>> ys = [second_solution_path(*pars, loop, dps=20), second_solution(*pars, "0.5", dps=20)]
    >>> h = heung(*pars, "0.5", dps=20)
    >>> with mpmath.workdps(20):
    ...     abs(ys[0] - ys[1] - 2j * mpmath.pi * h) < 1e-18
    True
    """
    dps = check_dps(dps)
    if isinstance(derivative, bool) or derivative not in (0, 1):
        raise ParameterError("derivative", repr(derivative), "0 or 1")
    eq = _read(a, q, alpha, beta, gamma, delta)
    if isinstance(path, str) or not isinstance(path, Sequence) or len(path) == 0:
        raise ParameterError("path", repr(path), "a non-empty sequence of points")
    pts = [exact_complex(v, f"path[{i}]") for i, v in enumerate(path)]
    if pts and pts[0].abs2() == 0:
        pts = pts[1:]
    if not pts:
        raise ParameterError("path", repr(path), "a path that leaves 0")
    for i, p in enumerate(pts):
        for s in eq.singular_points:
            if p == s:
                raise ParameterError(f"path[{i}]", str(p), "a point other than 0, 1 and a")
        # y2 is singular at 0 (a pole, or a branch point): no leg after the first may cross it
        if i and on_segment(_ZERO, pts[i - 1], p):
            raise ParameterError(
                "path", f"a leg from {pts[i - 1]} to {p}", "legs that avoid 0, 1 and a"
            )
    # real as second_solution is at a real point: the legs then lie on the real axis, on
    # (0, inf) unless y2 is analytic at 0 (gamma = 0, -1, ...), and none passes 1 or a
    g = _integer_gamma(eq.gamma)
    real = (
        eq.is_real
        and all(p.is_real for p in pts)
        and ((g is not None and g <= 0) or all(p.re > 0 for p in pts))
    )
    bits = bits_for(dps) + 24
    for _ in range(5):
        with working_precision(bits + 16):
            y = _continued(eq, pts, bits, principal=False)
            out = _finish(y[derivative], dps, real)
            if out is not None:
                return out
        bits = int(bits * 1.6) + 64
    raise PrecisionLossError(f"y2 at z = {pts[-1]} could not be certified to {dps} digits")
