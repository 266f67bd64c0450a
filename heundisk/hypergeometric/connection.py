r"""The connection problem in closed form: the Frobenius solutions b1, b2 through Gauss 2F1.

Local variable at θ = 0
-----------------------
On the physical line, 1/z = 1 − e^{2iθ} =: x and 1 − 1/z = e^{2iθ} =: ζ, and with
t = tan(θ/2), x = −4it/(1 − it)². Put α = a1 + b1 = A and β = a2 + b1 = A − C + 1 (β is complex
even for the planar disk). The local solution of (23) at z = ∞ of exponent c1 = 0 is
z^{a1}(1−z)^{b1} z^{−A} 2F1(A, A−C+1; A−B+1; 1/z), and on the line
z^{a1}(1−z)^{b1} z^{−A} = e^{−2 i b1 (π/2 − θ)}. Normalised by b1(0) = 1:

.. math::

    b_1(\theta) = e^{2 i b_1 \theta}\; {}_2F_1(\alpha, \beta; 3; 1 - e^{2i\theta})

(b1 in the exponent is the exponent b1 = conj(a1); the value is real, by Pfaff's transformation
x ↦ x/(x−1) = conj(x)). No cancellation: the series in x converges for θ < π/6 and mpmath's
continuation covers θ ∈ [π/6, π/2]; at θ = π/2, x = 2 lies on the cut of 2F1 and the limit from
Im x < 0 is meant, so x is formed as 2 sin²θ − 2i sinθ |cosθ| (never on the wrong side).

The logarithmic solution
------------------------
The solution of exponent c2 = −2 at z = ∞ is degenerate (A − B + 1 = 3 and B − A + 1 = −1). Take
instead the local solution at ζ = 0 (z = 1), Y(θ) = e^{2 i b1 θ} 2F1(α, β; α+β−2; e^{2iθ}), whose
expansion at ζ = 1 (A&S 15.3.12 with m = 2, checked numerically) is

.. math::

    {}_2F_1(\alpha,\beta;\alpha+\beta-2;\zeta) = G_1\, x^{-2}\,[1 - (\alpha-2)(\beta-2)\,x]
    - \tfrac{G_2}{2}\Big[{}_2F_1(\alpha,\beta;3;x)\ln x + \sum_{n\ge0}
    \tfrac{2(\alpha)_n(\beta)_n}{n!(n+2)!}\, x^n\,
    (\psi(\alpha+n)+\psi(\beta+n)-\psi(n+1)-\psi(n+3))\Big],

G1 = Γ(α+β−2)/(Γ(α)Γ(β)), G2 = Γ(α+β−2)/(Γ(α−2)Γ(β−2)). Matching powers of t gives
Y = λ b2 + μ b1 with

.. math::

    \lambda = -\frac{G_1}{16}, \qquad
    \mu = \lambda\,(8k - 8kp - 2p^2 + 8p - 6)
          - \frac{G_2}{2}\Big(\ln 4 - \frac{i\pi}{2}
          + \psi(\alpha) + \psi(\beta) - \psi(1) - \psi(3)\Big),

p = 2 b1 (the exponent), k = (α−2)(β−2), so that

.. math::

    b_2(\theta) = \frac{Y(\theta) - \mu\, b_1(\theta)}{\lambda}.

Two identities of this matching are checked by the tests: the log coefficient
−G2/(2λ) = 8 G2/G1 equals 2(γ − 2 − δ²) (the paper's C), and the t⁻¹ term equals −2δ λ
(d1 = −2δ). The normalisation d2 = 0 fixes μ.

Precision
---------
The closed forms above do not cancel as θ → 0 (b1 → 1 directly; Y ~ λ t⁻², μ b1 = O(1)). The
single-tilt functions (:func:`regular_solution`, :func:`log_solution`) evaluate them at dps + 15
and dps + 30 digits, which must agree (else the guard is doubled, then PrecisionLossError).
:func:`evaluate`, the hypergeometric method's engine, evaluates with mpmath once (dps + 15 digits;
b1 region by region, :mod:`.checked`) and checks every value against an independent enclosure by
python-flint's ``acb_hypgeom_2f1`` (:mod:`.flint_backend`, :mod:`.checked`).

The alternative route through the real basis y1, y2 of
:mod:`~heundisk.hypergeometric.solutions` (:func:`frobenius_via_basis`) does cancel: y1, y2 grow
like (2θ)⁻² |P| with |connection coefficients| ~ 1, so b1 = p1 y1 + p2 y2 ~ 1 loses about
2·log10(1/θ) + 1 digits; that route adds ``ceil(2 log10(1/θ)) + 2`` guard digits to the usual 15.
"""

from __future__ import annotations

import math
from collections.abc import Iterable
from fractions import Fraction

import mpmath

from ..core.balls import mpf_from_fraction
from ..core.numbers import check_dps
from ..errors import ParameterError, PrecisionLossError
from ..parameters import Disk
from ..state import wronskian_projection
from ..tilt import parse_theta
from ._precision import GUARD, stable
from .closed import ClosedForms
from .solutions import _complex_at

__all__ = [
    "connection_matrix",
    "evaluate",
    "frobenius_via_basis",
    "log_coefficient",
    "log_connection",
    "log_solution",
    "regular_solution",
]

BACKENDS = ("mpmath", "flint")


def log_coefficient(disk: Disk) -> Fraction:
    """The exact coefficient C = 2(γ − 2 − δ²) of b1·ln t in b2 (forced by the recurrence).

    Examples
    --------
    >>> log_coefficient(Disk.thin())
    Fraction(8, 3)
    """
    return disk.log_coefficient


def _check_backend(backend: str) -> None:
    if backend not in BACKENDS:
        raise ParameterError("backend", repr(backend), "one of " + ", ".join(BACKENDS))


def _flint_pair(disk: Disk, theta: object, dps: int, which: str) -> tuple[mpmath.mpf, mpmath.mpf]:
    from .flint_backend import solution_mpf

    return solution_mpf(disk, theta, dps=dps, which=which)


def regular_solution(
    disk: Disk, theta: object, *, dps: int = 30, backend: str = "mpmath"
) -> tuple[mpmath.mpf, mpmath.mpf]:
    r"""The Frobenius solution b1 (b1 → 1 as θ → 0) and db1/dθ, from its 2F1 closed form.

    b1(θ) = e^{2 i b1 θ} 2F1(a1 + b1, a2 + b1; 3; 1 − e^{2iθ}), with b1 = conj(a1) the exponent of
    (23) at z = 1 (see the module docstring).

    Parameters
    ----------
    disk : Disk
    theta : str, int, Fraction or mpmath.mpf
        Tilt in (0, π/2].
    dps : int
        Digits wanted in b1 and in db1/dθ.
    backend : {"mpmath", "flint"}
        mpmath (checked at two working precisions) or python-flint balls (certified).

    Returns
    -------
    (b1, db1/dθ) : mpmath.mpf

    Raises
    ------
    PrecisionLossError
        If the requested digits cannot be certified.

    Examples
    --------
    Against the Frobenius series 1 + (2δ/3) t + (γ/2 + δ²/6) t² + ... at small t:

    >>> toy = Disk.euler_toy()
    >>> b, db = regular_solution(toy, "1e-4", dps=30)
    >>> with mpmath.workdps(30):
    ...     t = mpmath.tan(mpmath.mpf("1e-4") / 2)
    ...     g, d = toy.numeric(30).gamma, toy.numeric(30).delta
    ...     series = 1 + 2 * d / 3 * t + (g / 2 + d**2 / 6) * t**2
    ...     abs(b - series) < 1e-11
    True
    """
    check_dps(dps)
    _check_backend(backend)
    if backend == "flint":
        return _flint_pair(disk, theta, dps, "regular")

    def compute(wp: int) -> tuple[mpmath.mpf, mpmath.mpf]:
        val, der = ClosedForms(disk, wp).regular(parse_theta(theta, wp))
        return mpmath.re(val), mpmath.re(der)

    b, db = stable(compute, dps, GUARD, "regular solution b1")
    return b, db


def log_solution(
    disk: Disk, theta: object, *, dps: int = 30, backend: str = "mpmath"
) -> tuple[mpmath.mpf, mpmath.mpf]:
    r"""The log Frobenius solution b2 = C b1 ln t + t⁻² Σ d_n tⁿ (d0 = 1, d2 = 0), and db2/dθ.

    b2 = (Y − μ b1)/λ with Y = e^{2 i b1 θ} 2F1(α, β; α+β−2; e^{2iθ}) and the constants λ, μ of
    :func:`log_connection` (closed forms in Γ and ψ; see the module docstring).

    Parameters
    ----------
    disk : Disk
    theta : str, int, Fraction or mpmath.mpf
        Tilt in (0, π/2].
    dps : int
        Digits wanted in b2 and in db2/dθ.
    backend : {"mpmath", "flint"}

    Returns
    -------
    (b2, db2/dθ) : mpmath.mpf

    Examples
    --------
    The leading terms t⁻² − 2δ t⁻¹ + C ln t at small t (t = tan(θ/2)):

    >>> toy = Disk.euler_toy()
    >>> b, _ = log_solution(toy, "1e-3", dps=30)
    >>> with mpmath.workdps(30):
    ...     t = mpmath.tan(mpmath.mpf("1e-3") / 2)
    ...     d = toy.numeric(30).delta
    ...     C = 2 * (toy.numeric(30).gamma - 2 - d**2)
    ...     abs(b - (t**-2 - 2 * d / t + C * mpmath.log(t))) < 1e-2
    True
    """
    check_dps(dps)
    _check_backend(backend)
    if backend == "flint":
        return _flint_pair(disk, theta, dps, "log")

    def compute(wp: int) -> tuple[mpmath.mpf, mpmath.mpf]:
        val, der = ClosedForms(disk, wp).log(parse_theta(theta, wp))
        return mpmath.re(val), mpmath.re(der)

    b, db = stable(compute, dps, GUARD, "logarithmic solution b2")
    return b, db


def log_connection(disk: Disk, dps: int = 30) -> tuple[mpmath.mpc, mpmath.mpc]:
    r"""The constants (λ, μ) of Y = λ b2 + μ b1, Y(θ) = e^{2 i b1 θ} 2F1(α, β; α+β−2; e^{2iθ}).

    Examples
    --------
    >>> lam, mu = log_connection(Disk.thin(), dps=20)
    >>> mpmath.nstr(lam, 8)
    '(-0.055805758 + 0.027918845j)'
    """
    check_dps(dps)

    def compute(wp: int) -> tuple[mpmath.mpc, mpmath.mpc]:
        c = ClosedForms(disk, wp)
        return c.lam, c.mu

    lam, mu = stable(compute, dps, GUARD, "connection constants")
    return lam, mu


def connection_matrix(disk: Disk, dps: int = 30) -> tuple[tuple[mpmath.mpf, ...], ...]:
    r"""The real matrix M with (b1, b2) = M (y1, y2) for the real basis of :func:`real_basis`.

    Computed from Wronskians at θ = π/2 (they are θ-independent up to Abel's common factor):
    M = [[W(b1, y2), W(y1, b1)], [W(b2, y2), W(y1, b2)]] / W(y1, y2).

    Examples
    --------
    >>> M = connection_matrix(Disk.thin(), dps=20)
    >>> len(M), len(M[0])
    (2, 2)
    """
    check_dps(dps)

    def compute(wp: int) -> tuple[mpmath.mpf, ...]:
        th = parse_theta("pi/2", wp)
        ya, dya = _complex_at(disk, th, wp, second=False)
        closed = ClosedForms(disk, wp)
        r = closed.regular(th)
        lg = closed.log(th, r)
        with mpmath.workdps(wp):
            y1, d1, y2, d2 = mpmath.re(ya), mpmath.re(dya), mpmath.im(ya), mpmath.im(dya)
            out: list[mpmath.mpf] = []
            for f, df in ((mpmath.re(r[0]), mpmath.re(r[1])), (mpmath.re(lg[0]), mpmath.re(lg[1]))):
                out += wronskian_projection(f, df, y1, d1, y2, d2)
            return tuple(out)

    m = stable(compute, dps, GUARD, "connection matrix")
    return (m[0], m[1]), (m[2], m[3])


def frobenius_via_basis(
    disk: Disk, theta: object, *, dps: int = 30
) -> tuple[tuple[mpmath.mpf, mpmath.mpf], tuple[mpmath.mpf, mpmath.mpf]]:
    """((b1, b1'), (b2, b2')) as M·(y1, y2): an independent route through the z = 0 solutions.

    The combination for b1 cancels as θ → 0 (y1, y2 ~ θ⁻², b1 → 1), so
    ``ceil(2 log10(1/θ)) + 2`` digits are added to the guard.

    Examples
    --------
    >>> (b, _), _ = frobenius_via_basis(Disk.thin(), "0.01", dps=25)
    >>> r, _ = regular_solution(Disk.thin(), "0.01", dps=25)
    >>> abs(b - r) < 1e-24
    True
    """
    check_dps(dps)
    with mpmath.workdps(20):
        th0 = parse_theta(theta, 20)
        extra = max(0, math.ceil(2 * float(mpmath.log10(1 / th0)))) + 2

    def compute(wp: int) -> tuple[mpmath.mpf, ...]:
        th = parse_theta(theta, wp)
        pi2 = parse_theta("pi/2", wp)
        closed = ClosedForms(disk, wp)
        ya0, dya0 = _complex_at(disk, pi2, wp, second=False)
        r0 = closed.regular(pi2)
        l0 = closed.log(pi2, r0)
        ya, dya = _complex_at(disk, th, wp, second=False)
        with mpmath.workdps(wp):
            y1, d1, y2, d2 = mpmath.re(ya0), mpmath.re(dya0), mpmath.im(ya0), mpmath.im(dya0)
            u1, e1, u2, e2 = mpmath.re(ya), mpmath.re(dya), mpmath.im(ya), mpmath.im(dya)
            out = []
            for f, df in (
                (mpmath.re(r0[0]), mpmath.re(r0[1])),
                (mpmath.re(l0[0]), mpmath.re(l0[1])),
            ):
                p, q = wronskian_projection(f, df, y1, d1, y2, d2)
                out += [p * u1 + q * u2, p * e1 + q * e2]
            return tuple(out)

    v = stable(compute, dps, GUARD + extra, "Frobenius solutions via the real basis")
    return (v[0], v[1]), (v[2], v[3])


def evaluate(
    disk: Disk,
    thetas: Iterable[object],
    p: object = 1,
    q: object = 0,
    *,
    dps: int = 30,
    guard: int = GUARD,
) -> list[tuple[mpmath.mpf, mpmath.mpf]]:
    r"""p·b1 + q·b2 and its θ-derivative at many θ, by mpmath's hyp2f1, checked by flint.

    Every value is computed twice, independently: by mpmath's ``hyp2f1`` at dps + `guard`
    working digits (for b1 alone region by region, :mod:`.checked`; with b2 the closed forms of
    :mod:`.forms`), and by python-flint's ``acb.hypgeom_2f1`` in balls that contain the exact
    value. The mpmath value is returned, rounded to `dps` digits, only if it lies within
    10^−(dps+1) (relative) of every point of the flint ball: the guarantee is "checked". Where
    it does not, both are recomputed with more digits (mpmath with 2, 4, 8, 16 times `guard`
    guard digits, flint with as many more bits); then PrecisionLossError.

    Parameters
    ----------
    disk : Disk
    thetas : iterable of str, int, Fraction or mpmath.mpf
        Tilts in (0, π/2].
    p, q : number or str
        Coefficients of b1 and b2 (read exactly; strings like "1/3").
    dps : int
        Digits wanted in every value (relative).
    guard : int
        Working digits beyond `dps` of the first evaluation (default 15). A value that cancels
        (db1/dθ ~ θ of a planar disk at a tiny tilt: its O(1) terms cancel to O(θ)) needs about
        log10(1/θ) more.

    Returns
    -------
    list of (b, db/dθ) : mpmath.mpf

    Raises
    ------
    PrecisionLossError
        If a point cannot be checked (e.g. b vanishes there to within 10^-dps).

    Examples
    --------
    >>> rows = evaluate(Disk.thin(), ["0.1", "pi/6", "pi/2"], dps=20)
    >>> rows[1] == regular_solution(Disk.thin(), "pi/6", dps=20)
    True
    """
    from ..core.numbers import to_fraction

    check_dps(dps)
    pq = to_fraction(p, "p"), to_fraction(q, "q")
    thetas = list(thetas)
    wp = dps + guard
    points = [parse_theta(t, wp) for t in thetas]
    main = _main_values(disk, points, pq, wp)
    balls = _check_balls(disk, thetas, pq, _bits(dps, guard))
    out: list[tuple[mpmath.mpf, mpmath.mpf]] = []
    for i, theta in enumerate(thetas):
        m, ball = main[i], balls[i]
        g = 2 * guard
        for _ in range(_RETRIES):
            if _within(m, ball, dps):
                break
            m = _main_values(disk, [parse_theta(theta, dps + g)], pq, dps + g, general=True)[0]
            ball = _check_balls(disk, [theta], pq, _bits(dps, g))[0]
            g *= 2
        else:
            if not _within(m, ball, dps):
                raise PrecisionLossError(
                    f"p*b1 + q*b2 at theta={theta!r}: mpmath's hyp2f1 (up to {dps + g // 2} "
                    f"digits) and flint's acb_hypgeom_2f1 do not agree to {dps} digits"
                )
        with mpmath.workdps(dps):
            out.append((+m[0], +m[1]))
    return out


_RETRIES = 4


def _bits(dps: int, guard: int) -> int:
    """flint's working precision for `dps` digits with `guard` guard digits.

    10 guard digits fewer than mpmath (the ball needs only dps + 1 digits, and its radius says
    whether it has them), and dps/8 more: the radius of acb_hypgeom_2f1 grows with the number of
    terms summed (measured: 3 digits of 60, 27 of 510 at θ = 1.2).
    """
    return int((dps + max(guard - 10, 5) + dps // 8) * 3.33) + 16


def _within(m: tuple, ball: tuple, dps: int) -> bool:
    """True if each mpmath value is within 10^-(dps+1)·|value| of every point of its ball.

    An exact 0 from mpmath passes if its ball contains 0 (the caller treats an exact 0 as a
    value it could not resolve, and asks again with more digits).
    """
    import flint

    from ..core.balls import arb_from_mpf

    tol = flint.arb(10) ** (-dps - 1)
    for u, z in zip(m, ball, strict=True):
        if not (mpmath.isfinite(u) and z.is_finite()):
            return False
        mu = arb_from_mpf(u)
        if u == 0:
            if not z.contains(0):
                return False
            continue
        if not abs(mu - z).upper() <= (abs(mu) * tol).lower():
            return False
    return True


def _main_values(disk: Disk, points: list, pq: tuple, wp: int, general: bool = False) -> list:
    """mpmath's values of p·b1 + q·b2 and d/dθ at exact tilts, at `wp` working digits."""
    from .checked import regular_values

    with mpmath.workdps(wp):
        P, Q = mpf_from_fraction(pq[0]), mpf_from_fraction(pq[1])
    if not Q and not general:
        with mpmath.workdps(wp):
            return [(P * b, P * db) for b, db in regular_values(disk, points, wp)]
    closed = ClosedForms(disk, wp)
    out = []
    for th in points:
        r = closed.regular(th)
        lg = closed.log(th, r) if Q else None
        with mpmath.workdps(wp):
            val, der = P * mpmath.re(r[0]), P * mpmath.re(r[1])
            if lg is not None:
                val, der = val + Q * mpmath.re(lg[0]), der + Q * mpmath.re(lg[1])
        out.append((val, der))
    return out


def _check_balls(disk: Disk, thetas: list, pq: tuple, bits: int) -> list:
    """flint's balls of p·b1 + q·b2 and d/dθ (acb_hypgeom_2f1; rigorous enclosures)."""
    from ..core.balls import arb_from_fraction, working_precision
    from .checked import regular_balls
    from .flint_backend import solution_ball

    with working_precision(bits):
        P, Q = arb_from_fraction(pq[0]), arb_from_fraction(pq[1])
    if pq[1] == 0:
        with working_precision(bits):
            return [(P * b, P * db) for b, db in regular_balls(disk, thetas, bits)]
    out = []
    for theta in thetas:
        b, db = solution_ball(disk, theta, bits=bits, which="regular")
        c, dc = solution_ball(disk, theta, bits=bits, which="log")
        with working_precision(bits):
            out.append((P * b.real + Q * c.real, P * db.real + Q * dc.real))
    return out
