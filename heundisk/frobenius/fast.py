r"""Vectorized float64 tables of b = p b1 + q b2, db/dθ and the rolling rate v0 (polynomials in θ).

Eq. (21), :math:`b'' + 3\cot\theta\, b' - (\gamma + \delta\cot\theta)\, b = 0`, has no singular
point in θ but θ = kπ: around a centre θ0 in (0, π/2] its solutions are power series in
y = θ − θ0 of radius θ0. The float64 path therefore evaluates, on each of some 210 regions
:math:`|\theta - \theta_0| \le \min(\kappa\,\theta_0, w)` (κ = :data:`KAPPA`,
w = :data:`HALF_WIDTH`; :func:`region_design`) between θ = :data:`THETA_FROBENIUS` and π/2,
three polynomials in y with float64 coefficients:

* b itself, from the Taylor recurrence of (21) multiplied by sin θ (:func:`theta_series`),
  :math:`\sin\theta\, b'' + 3\cos\theta\, b' - (\gamma\sin\theta + \delta\cos\theta)\, b = 0`,
  run in balls (128 bits) from b and db/dθ given by the ball path at the series' centre
  (:func:`~heundisk.frobenius.solutions.evaluate_enclosures`, proven enclosures);
* db/dθ, the derivative of that series;
* v0, from the generated linear relation ``v0_from_db`` of :mod:`heundisk.equations._numeric`,
  :math:`v_0 = A\, b\cos\theta + B\, b\sin\theta + C\, b_\theta\sin\theta`
  (:func:`spin_coefficients`), formed as a product of series in balls: no sine, cosine, tangent
  or division per point.

The series (of b1 and of b2 separately) are computed at some 47 centres, one per run of
neighbouring regions (:func:`expansion_groups`), to terms below :math:`2^{-72}`, re-expanded at
each region's centre by an exact polynomial shift in balls, and economized on the region
(Chebyshev: the degree is lowered while the dropped Chebyshev coefficients, plus an estimate of
the Taylor tail, stay below :math:`2^{-56}` of the size of the terms :math:`\sum_k |a_k| h^k`, h
the region's half-width): 7 to 13 coefficients remain, 8.2 per point on average over a uniform
grid. A solution p b1 + q b2 combines the two tables in float64, so its truncation is within
:math:`2^{-56}` of :math:`|p| S_1 + |q| S_2`, and a new state costs no ball arithmetic. Sorted
tilts are cut into regions by one ``searchsorted`` (others are sorted first, then put back); a
point then costs the powers :math:`y^k` of a cache-sized block and its share of one matrix
product of those powers with the 3 × (n + 1) coefficients. y = θ − θ0 is exact in float64
(Sterbenz: θ/θ0 lies in [1/2, 2]), so the only roundings are those of the coefficients and of
the sums (a few ulp of the size of the terms; measured against the 50-digit path in the tests
and the benchmark, not proven).

Below θ = :data:`THETA_FROBENIUS` (0.5 % of a uniform grid) the Frobenius form in t = tan(θ/2)
is evaluated with its logarithm explicitly, from the exact coefficients of
:mod:`~heundisk.frobenius.recurrence`, and v0 from its own exact series
(:func:`frobenius_spin_rows`): the relation's terms, each ~1/β, cancel to O(1) in float64.

A state's tables p·M1 + q·M2 are combined in float64 but for their constant terms, combined
from 106-bit values and the exact p, q (:func:`_combine`): v0 of b1 and b2 are ~1/β and nearly
constant for a small β, and a state's v0 of order 1 cancels there; for the same reason the v0
polynomials are cut relative to their terms in y, not to their constant. A state is evaluated
scaled by a power of two (|p|, |q| ≤ 1) and scaled back exactly: a value beyond float64's
range raises :class:`~heundisk.errors.ParameterError`, never an inf.

When a disk's tables are built they are **checked**: at both ends of every region,
and at two points of the Frobenius region, the float64 tables of b1 and b2 are compared with the
ball path (an independent method: the continuation in t of
:mod:`~heundisk.frobenius.continuation`), and a disagreement above :math:`2^{-49}` of the size
of the terms raises :class:`~heundisk.errors.InternalError`: a table wrong at the ends of a
region (where a truncated series errs most) is never used. Between the ends the tables are not
compared: a wrong coefficient whose error vanished at both ends would go unseen by this check
(the tests compare the float64 path with the 40-digit path inside the regions).

Float64 cannot hold b2 ≈ 4/θ² and its derivative ≈ −8/θ³ below θ ≈ 1e-102: a solution with a
b2 part (q ≠ 0) is refused below θ = 1e-100 (:class:`~heundisk.errors.ParameterError`), never
returned as a NaN or an overflow.
"""

from __future__ import annotations

import math
from fractions import Fraction
from functools import cache, lru_cache
from typing import Any

import mpmath
import numpy as np
from flint import arb, arb_mat, arb_poly, fmpq, fmpq_mat

from ..core.balls import arb_from_fraction, working_precision
from ..core.numbers import to_fraction
from ..errors import DerivationError, InternalError, ParameterError
from ..parameters import Disk
from .recurrence import log_series, regular_series

__all__ = [
    "HALF_WIDTH",
    "KAPPA",
    "THETA_FROBENIUS",
    "THETA_MIN_LOG",
    "evaluate_float64",
    "evaluate_float64_spin",
    "expansion_groups",
    "frobenius_spin_rows",
    "region_design",
    "spin_coefficients",
    "theta_series",
]

#: Half-width of a region over its centre θ0 (the distance to the singular point θ = 0).
KAPPA = 1 / 16
#: The widest region (half-width in θ): higher up, regions are narrower than κ θ0 and their
#: polynomials shorter, so that the points of a uniform grid cost fewer multiplications.
HALF_WIDTH = 1 / 256
#: Below this tilt the Frobenius form in t = tan(θ/2) is used (its log and 1/t² explicit).
THETA_FROBENIUS = 1 / 128
#: Below this tilt a solution with a b2 part overflows float64 (db2/dθ ≈ −8/θ³).
THETA_MIN_LOG = 1e-100
_PREC = 128
_BITS = 56  # truncation of every series, relative to the size of its terms
_SERIES_BITS = 72  # where the Taylor series are cut before economization
_CHECK_BITS = 49  # the build's check against the ball path
_CHECK_DPS = 30
_FROB_TERMS = 40  # exact Frobenius coefficients computed (t <= 0.004: t^40 < 1e-95)
_BLOCK = 16384
_HALF_PI = math.pi / 2  # the double just below π/2: the largest tilt accepted


@lru_cache(maxsize=1)
def region_design() -> tuple[tuple[float, float, float], ...]:
    """(lo, hi, θ0) of every ordinary region, from THETA_FROBENIUS up to the double below π/2.

    From the top down, θ0 = hi/(1 + κ) and lo = 2θ0 − hi, so that each region has
    |θ − θ0| <= κ θ0, but at most HALF_WIDTH (θ0 = hi − HALF_WIDTH higher up); the last one
    ends at THETA_FROBENIUS. A point belongs to the region with lo < θ <= hi; θ − θ0 is exact
    in float64 there (Sterbenz: θ/θ0 lies in [1/2, 2]).

    Examples
    --------
    >>> d = region_design()
    >>> d[0][0] == THETA_FROBENIUS and d[-1][1] == math.pi / 2
    True
    >>> all(max(hi - c, c - lo) <= KAPPA * c * (1 + 1e-8) for lo, hi, c in d)
    True
    """
    out = []
    hi = _HALF_PI
    while hi > THETA_FROBENIUS:
        if hi <= THETA_FROBENIUS * (1 + KAPPA) / (1 - KAPPA):
            c, lo = (hi + THETA_FROBENIUS) / 2, THETA_FROBENIUS
        else:
            c = max(hi / (1 + KAPPA), hi - HALF_WIDTH)
            lo = max(2 * c - hi, THETA_FROBENIUS)
        out.append((lo, hi, c))
        hi = lo
    return tuple(reversed(out))


def _spin_exact(disk: Disk) -> tuple[Fraction, Fraction, Fraction]:
    """(A, B, C) of :func:`spin_coefficients` as exact Fractions."""
    from ..state import relation

    rel = relation(disk)
    spin_coefficients(disk.alpha, disk.beta, disk.e)  # checks the form of the relation
    return rel.exact["v0_b"][3], rel.exact["v0_b"][4], rel.exact["v0_db"][4]


@lru_cache(maxsize=32)
def spin_coefficients(alpha: Fraction, beta: Fraction, e: Fraction) -> tuple[arb, arb, arb]:
    """(A, B, C) with v0 = A b cos θ + B b sin θ + C (db/dθ) sin θ (:mod:`heundisk.state`).

    The exact coefficients of the relation (17) are combinations of (1/sin θ, 1, cot θ, cos θ,
    sin θ); this form is checked here (every other weight is 0), so a relation of another form
    raises instead of being misread.

    Examples
    --------
    >>> A, B, C = spin_coefficients(Fraction(1, 4), Fraction(1, 2), Fraction(0))
    >>> A, B, C  # the thin disk: v0 = (db/dθ) sin θ / 2
    (0, 0, 0.500000000000000)
    """
    from ..state import Relation

    rel = Relation(alpha, beta, e)
    kb, kd = rel.exact["v0_b"], rel.exact["v0_db"]
    if any(kb[:3]) or any(kd[:4]):
        raise DerivationError("v0 is no longer linear in (b cos, b sin, db sin)")
    with working_precision(_PREC):
        return arb_from_fraction(kb[3]), arb_from_fraction(kb[4]), arb_from_fraction(kd[4])


def _sin_cos_series(theta0: arb, n: int) -> tuple[list[arb], list[arb]]:
    """The first n Taylor coefficients in y of sin(θ0 + y) and cos(θ0 + y)."""
    s0, c0 = theta0.sin(), theta0.cos()
    cyc_s, cyc_c = (s0, c0, -s0, -c0), (c0, -s0, -c0, s0)
    s, c = [], []
    fact = arb(1)
    for k in range(n):
        if k:
            fact *= k
        s.append(cyc_s[k % 4] / fact)
        c.append(cyc_c[k % 4] / fact)
    return s, c


def theta_series(
    s: list[arb], c: list[arb], gamma: arb, delta: arb, b0: arb, db0: arb, n: int
) -> list[arb]:
    r"""Taylor coefficients :math:`a_0..a_{n-1}` in y = θ − θ0 of the solution of (21) with b0, db0.

    From (21) times sin θ, the coefficient of :math:`y^m`,

    .. math::

        \sum_{k=0}^{m} \big[s_k (j+2)(j+1) a_{j+2} + 3 c_k (j+1) a_{j+1}
        - (\gamma s_k + \delta c_k) a_j\big]_{j=m-k} = 0,

    solved for :math:`a_{m+2}` (its factor is :math:`s_0 (m+2)(m+1)`, s0 = sin θ0 > 0);
    `s`, `c` are the coefficients of sin(θ0 + y), cos(θ0 + y).

    Examples
    --------
    The thin disk (γ = 10/3, δ = 0) at θ0 = π/2 with b = 1, b' = 0: b'' = γ b there.

    >>> from flint import arb
    >>> s, c = _sin_cos_series(arb.pi() / 2, 4)
    >>> a = theta_series(s, c, arb(10) / 3, arb(0), arb(1), arb(0), 4)
    >>> round(float((2 * a[2]).mid()), 12)
    3.333333333333
    """
    g = [gamma * s[k] + delta * c[k] for k in range(n)]
    a = [b0, db0]
    d1 = [arb(0), db0]  # j a_j
    d2 = [arb(0), arb(0)]  # j (j-1) a_j
    for m in range(n - 2):
        acc = sum((g[k] * a[m - k] for k in range(m + 1)), arb(0))
        acc -= 3 * sum((c[k] * d1[m - k + 1] for k in range(m + 1)), arb(0))
        acc -= sum((s[k] * d2[m - k + 2] for k in range(1, m + 1)), arb(0))
        j = m + 2
        am = acc / (s[0] * (j * (j - 1)))
        a.append(am)
        d1.append(j * am)
        d2.append(acc / s[0])
    return a[:n]


def _times(u: list[arb], v: list[arb], n: int) -> list[arb]:
    """The first n coefficients of the product of two series."""
    c = (arb_poly(u) * arb_poly(v)).coeffs()
    return [*c[:n], *([arb(0)] * max(0, n - len(c)))]


@cache
def _chebyshev(n: int, prec: int) -> tuple[arb_mat, arb_mat]:
    """(W, T) as ball matrices: W[i, k] with z^k = Σ_i W[i, k] T_i(z), T[k, i] = [z^k] T_i.

    Every entry is an integer or a dyadic rational, exact in balls of `prec` bits.
    """
    T = [[1], [0, 1]]
    for i in range(2, n):
        nxt = [0, *(2 * x for x in T[i - 1])]
        for k, x in enumerate(T[i - 2]):
            nxt[k] -= x
        T.append(nxt)
    W = [[fmpq(0)] * n for _ in range(n)]
    for k in range(n):
        for j in range(k // 2 + 1):
            i = k - 2 * j
            W[i][k] = fmpq(math.comb(k, j), 2 ** (k - 1) if i else 2**k)
    Tm = [[fmpq(T[i][k]) if k < len(T[i]) else fmpq(0) for i in range(n)] for k in range(n)]
    with working_precision(prec):
        return (
            arb_mat(fmpq_mat(n, n, [x for row in W for x in row])),
            arb_mat(fmpq_mat(n, n, [x for row in Tm for x in row])),
        )


def _economize(
    series: list[list[arb]], h: arb, tails: list[arb]
) -> tuple[list[list[arb]], list[float]]:
    """Each series lowered on |y| <= h within 2^-_BITS of its size: (coefficients in y, sizes).

    With z = y/h, the coefficients a_k h^k are written in Chebyshev polynomials T_i(z); the
    highest are dropped while their absolute sum, plus `tails` (an estimate of the Taylor tail
    beyond each series on the region), stays below 2^-_BITS of the size of the terms
    Σ |a_k| h^k. |T_i| <= 1 on the region.
    """
    n = max(len(a) for a in series)
    W, T = _chebyshev(n, _PREC)
    hp = [arb(1)]
    for _ in range(n - 1):
        hp.append(hp[-1] * h)
    cols = [[a[k] * hp[k] if k < len(a) else arb(0) for k in range(n)] for a in series]
    Q = arb_mat(n, len(series), [cols[j][k] for k in range(n) for j in range(len(series))])
    CH = W * Q
    keep = []
    sizes = []
    for j, a in enumerate(series):
        q = cols[j][: len(a)]
        size = sum((abs(x).upper() for x in q), arb(0))
        # v0 (every third series) is cut relative to its terms in y: its constant term, ~1/β
        # for b1 and b2, cancels in a state's p v0_1 + q v0_2 (:func:`_combine`), the rest not
        cut = sum((abs(x).upper() for x in q[1:]), arb(0)) if j % 3 == 2 else size
        limit = cut * arb(2) ** -_BITS
        rest, deg = tails[j], n - 1
        while deg > 0:
            nxt = rest + abs(CH[deg, j]).upper()
            if not nxt < limit:
                break
            rest, deg = nxt, deg - 1
        keep.append(deg)
        sizes.append(float(size.upper()))
    width = max(keep) + 1
    CHt = arb_mat(
        n,
        len(series),
        [CH[i, j] if i <= keep[j] else arb(0) for i in range(n) for j in range(len(series))],
    )
    Z = T * CHt
    out = [[Z[k, j] / hp[k] for k in range(width)] for j in range(len(series))]
    return out, sizes


def _series_terms(ratio: float) -> int:
    """Taylor terms on a region of half-width ratio·θ0 (ratio^n below 2^-_SERIES_BITS, plus 6)."""
    return math.ceil(_SERIES_BITS / math.log2(1 / ratio)) + 6


def expansion_groups(
    design: tuple[tuple[float, float, float], ...],
) -> list[tuple[int, int, float, float]]:
    """Runs of consecutive regions that share one Taylor expansion: (first, last, θm, reach).

    A run grows while its half-span stays within κ of its midpoint θm (the ratio every
    region's own expansion would have), so one series at θm covers it with as many terms;
    a region alone keeps its own centre.

    Examples
    --------
    >>> g = expansion_groups(region_design())
    >>> g[0][:2] == (0, 0) and g[-1][1] == len(region_design()) - 1
    True
    >>> all(reach <= KAPPA * tm * (1 + 1e-12) for _, _, tm, reach in g)
    True
    """
    out = []
    i = 0
    while i < len(design):
        lo, j = design[i][0], i
        while j + 1 < len(design) and design[j + 1][1] - lo <= KAPPA * (design[j + 1][1] + lo):
            j += 1
        hi = design[j][1]
        if i == j:
            tm = design[i][2]
            out.append((i, i, tm, max(hi - tm, tm - lo)))
        else:
            out.append((i, j, (lo + hi) / 2, (hi - lo) / 2))
        i = j + 1
    return out


def _series(theta0: arb, consts: tuple, start: list[tuple[arb, arb]], n: int) -> list[list[arb]]:
    """The Taylor series of b, db/dθ and v0 at θ0 for b1 and for b2 (from b, db/dθ at θ0)."""
    gamma, delta, A, B, C = consts
    s, c = _sin_cos_series(theta0, n)
    series = []
    for b0, db0 in start:
        a = theta_series(s, c, gamma, delta, b0, db0, n)
        da = [(k + 1) * a[k + 1] for k in range(n - 1)]
        bc, bs, ds = _times(a, c, n - 1), _times(a, s, n - 1), _times(da, s, n - 1)
        w = [A * bc[k] + B * bs[k] + C * ds[k] for k in range(n - 1)]
        series += [a, da, w]
    return series


def _region_polys(
    series: list[list[arb]], d: arb, h: arb
) -> tuple[list[list[list[arb]]], list[list[float]]]:
    """Economized b, db/dθ and v0 of b1 and b2 on the region |y| <= h centred d from θm.

    The series at θm are re-expanded at θm + d (exact polynomial shifts in balls); the tail
    beyond each is estimated by twice its last two terms at the reach |d| + h (the terms fall
    faster than by half).
    """
    reach = abs(d) + h
    shift = arb_poly([d, 1])
    n = max(len(a) for a in series)
    hp, rp = [arb(1)], [arb(1)]
    for _ in range(n - 1):
        hp.append(hp[-1] * h)
        rp.append(rp[-1] * reach)
    eps = arb(2) ** -_SERIES_BITS
    shifted, tails = [], []
    for i, a in enumerate(series):
        m = len(a)
        c = arb_poly(a)(shift).coeffs() if d != 0 else list(a)
        c = [*c, *([arb(0)] * (m - len(c)))]
        tail = 2 * (abs(a[-1]) * rp[m - 1] + abs(a[-2]) * rp[m - 2]).upper()
        # the top of the shifted series is far below 2^-_SERIES_BITS here: move it to the tail
        terms = [abs(x).upper() * hp[k] for k, x in enumerate(c)]
        limit = sum(terms[1:] if i % 3 == 2 else terms, arb(0)) * eps
        while len(c) > 3 and tail + terms[len(c) - 1] < limit:
            tail += terms[len(c) - 1]
            c.pop()
        shifted.append(c)
        tails.append(tail)
    polys, sizes = _economize(shifted, h, tails)
    return [polys[:3], polys[3:]], [sizes[:3], sizes[3:]]


def _floats(rows: list[list[arb]], width: int) -> np.ndarray:
    out = np.zeros((len(rows), width))
    for i, r in enumerate(rows):
        out[i, : len(r)] = [float(x.mid()) for x in r]
    return out


def _times_q(u: list[Fraction], v: list[Fraction], n: int) -> list[Fraction]:
    """The first n coefficients of the product of two series of Fractions (exact)."""
    out = [Fraction(0)] * n
    for i, x in enumerate(u[:n]):
        if x:
            for j, y in enumerate(v[: n - i]):
                out[i + j] += x * y
    return out


def frobenius_spin_rows(
    gamma: Fraction, delta: Fraction, spin: tuple[Fraction, Fraction, Fraction], n: int
) -> tuple[list[Fraction], list[Fraction]]:
    r"""Exact series E(t), F(t) with :math:`(1 + t^2)\, v_0 = w E + q\, t^{-2} F`.

    For b = w c(t) + q t^-2 D(t), w = p + q C ln t (:func:`_frobenius_table`) and
    v0 = A b cos θ + B b sin θ + C' (db/dθ) sin θ (:func:`spin_coefficients`), with
    cos θ = (1 − t²)/(1 + t²), sin θ = 2t/(1 + t²), db/dθ = (1 + t²)/2 · db/dt:
    :math:`(1+t^2) v_0 = P b + t Q\, b_t`, P = A(1 − t²) + 2Bt, Q = C'(1 + t²), so

    .. math::

        E = P c + t Q c', \qquad F = P D + Q (t D' - 2 D) + C\, t^2 Q c.

    Formed in exact rationals, so the cancellation of the terms of size 1/β of A and C' (for a
    small β, 2b cos θ + b' sin θ is O(β)) happens before any rounding.

    Examples
    --------
    The thin disk (v0 = (db/dθ) sin θ / 2) has b1 = 1 + (5/3) t² + …: E = t c'(1 + t²)/2.

    >>> E, F = frobenius_spin_rows(Fraction(10, 3), Fraction(0), (0, 0, Fraction(1, 2)), 4)
    >>> E[:3]
    [Fraction(0, 1), Fraction(0, 1), Fraction(5, 3)]
    """
    A, B, Cs = (Fraction(x) for x in spin)
    c = regular_series(gamma, delta, n)
    C, d = log_series(gamma, delta, n, c)
    dc = [k * x for k, x in enumerate(c)][1:]
    P, Q = [A, 2 * B, -A], [Cs, Fraction(0), Cs]
    tdc = [Fraction(0), *dc]  # t c'
    E = [x + y for x, y in zip(_times_q(P, c, n), _times_q(Q, tdc, n), strict=True)]
    inner = [k * x - 2 * x for k, x in enumerate(d)]  # t D' - 2 D
    t2c = [Fraction(0), Fraction(0), *(C * x for x in c)]
    F = [
        x + y + z
        for x, y, z in zip(
            _times_q(P, d, n), _times_q(Q, inner, n), _times_q(Q, t2c, n), strict=True
        )
    ]
    return E, F


def _frobenius_table(
    gamma: Fraction, delta: Fraction, spin: tuple[Fraction, Fraction, Fraction]
) -> tuple[np.ndarray, float, tuple[Fraction, Fraction]]:
    """[c, c', D, D', E, F] as float64 coefficients in t, truncated for t <= tan(THETA_FROBENIUS/2).

    b1 = c(t), b2 = C c(t) ln t + D(t)/t² with the exact coefficients of the recurrences, and
    the series E, F of v0 of :func:`frobenius_spin_rows`; each row is cut where its remaining
    terms at t_F fall below 2^-_BITS of the size of its terms (the coefficients grow at most
    like a power of k: the radius is 1, t_F ≈ 0.004).
    """
    c = regular_series(gamma, delta, _FROB_TERMS)
    C, d = log_series(gamma, delta, _FROB_TERMS, c)
    E, F = frobenius_spin_rows(gamma, delta, spin, _FROB_TERMS)
    rows = [
        c,
        [k * x for k, x in enumerate(c)][1:],
        d,
        [k * x for k, x in enumerate(d)][1:],
        E,
        F,
    ]
    tf = math.tan(THETA_FROBENIUS / 2) * (1 + 2**-20)
    cut = 1
    for r in rows:
        terms = [abs(float(x)) * tf**k for k, x in enumerate(r)]
        size, rest, n = sum(terms), 0.0, len(r) - 1
        while n > 0 and rest + terms[n] < 2.0**-_BITS * size:
            rest += terms[n]
            n -= 1
        cut = max(cut, n + 1)
    table = np.zeros((len(rows), cut))
    for i, r in enumerate(rows):
        m = min(cut, len(r))
        table[i, :m] = [float(x) for x in r[:m]]
    # E_0 and t^-2 F_2, the constant terms of v0 (each ~1/β), are added per state exactly
    table[4, 0] = table[5, 2] = 0.0
    return table, float(C), (E[0], F[2])


@lru_cache(maxsize=16)
def _basis_tables(disk: Disk) -> dict:
    """Float64 coefficients of b1 and of b2 on every region (each truncated by its own size).

    Built in balls, then checked against the ball path (:func:`_check_tables`).
    """
    from .solutions import evaluate_enclosures

    design = region_design()
    groups = expansion_groups(design)
    spin = spin_coefficients(disk.alpha, disk.beta, disk.e)
    centres = [mpmath.mpf(tm) for _, _, tm, _ in groups]
    start = [evaluate_enclosures(disk, centres, p, q, dps=_CHECK_DPS) for p, q in ((1, 0), (0, 1))]
    regions = []
    consts0: list[tuple] = []  # the constant terms to 106 bits: p b1 + q b2 may cancel there
    with working_precision(_PREC):
        g, dl = arb_from_fraction(disk.gamma), arb_from_fraction(disk.delta)
        consts = (g, dl, *spin)
        for k, (first, last, tm, reach) in enumerate(groups):
            n = _series_terms(reach * (1 + 2**-30) / tm)
            series = _series(arb(tm), consts, [start[0][k], start[1][k]], n)
            for lo, hi, c in design[first : last + 1]:
                h = arb(max(hi - c, c - lo)) * (1 + arb(2) ** -30)
                basis, sizes = _region_polys(series, arb(c) - arb(tm), h)
                width = max(len(p) for ps in basis for p in ps)
                M1, M2 = (_floats(ps, width) for ps in basis)
                regions.append((c, M1, M2, np.array(sizes)))
                consts0.append(tuple(tuple(_fraction(r[0]) for r in ps) for ps in basis))
    frob, C, frob_consts = _frobenius_table(disk.gamma, disk.delta, _spin_exact(disk))
    tables = {
        "lows": np.array([lo for lo, _, _ in design]),
        "C": C,
        "frob": frob,
        "frob_consts": frob_consts,
        "consts": consts0,
        "regions": regions,
        "spin": tuple(float(x.mid()) for x in spin),
    }
    _check_tables(disk, tables)
    return tables


def _check_tables(disk: Disk, tables: dict) -> None:
    """The float64 tables of b1 and b2 against the ball path at both ends of every region.

    Raises InternalError where b, db/dθ or v0 differ by more than 2^-_CHECK_BITS of the
    size of the terms of the region (in the Frobenius region: of |b| + |θ b'| for b,
    |b'| + |b/θ| for b'), so that a wrong table can never be used.
    """
    from .solutions import evaluate_enclosures

    design = region_design()
    pts = [THETA_FROBENIUS / 2, THETA_FROBENIUS * 0.99]
    owner = [-1, -1]
    for j, (lo, hi, _) in enumerate(design):
        pts += [math.nextafter(lo, 2.0), hi]  # a truncated series errs most at the ends
        owner += [j, j]
    th = np.array(pts)
    A, B, C = spin_coefficients(disk.alpha, disk.beta, disk.e)
    spin = tables["spin"]
    for k, (p, q) in enumerate(((1, 0), (0, 1))):
        ref = evaluate_enclosures(disk, [mpmath.mpf(x) for x in pts], p, q, dps=_CHECK_DPS)
        got = _evaluate(_combine(tables, float(p), float(q)), th, float(p), float(q))
        for i, (x, (b, db)) in enumerate(zip(pts, ref, strict=True)):
            with working_precision(_PREC):
                t = arb(x)
                v = A * b * t.cos() + B * b * t.sin() + C * db * t.sin()
            rb, rd, rv = (float(y.mid()) for y in (b, db, v))
            sizes: tuple[float, ...]
            if owner[i] < 0:
                sb, sd = abs(rb) + abs(x * rd), abs(rd) + abs(rb / x)
                sizes = (sb, sd, (abs(spin[0]) + abs(spin[1])) * sb + abs(spin[2]) * sd)
            else:
                sizes = tuple(tables["regions"][owner[i]][3][k])
            for g_, r_, s_ in zip(got[:, i], (rb, rd, rv), sizes, strict=True):
                if not abs(g_ - r_) <= 2.0**-_CHECK_BITS * s_:
                    raise InternalError(
                        f"float64 table of b{k + 1} disagrees with the ball path at "
                        f"theta = {x!r}: {g_!r} against {r_!r}"
                    )


def _fraction(x: arb) -> Fraction:
    """The midpoint of a ball to 106 bits (two doubles), exactly as a Fraction."""
    hi = float(x.mid())
    return Fraction(hi) + Fraction(float((x - arb(hi)).mid()))


def _combine(base: dict, p: object, q: object) -> dict:
    """The tables of p b1 + q b2: the basis tables combined in float64 (one rounding more).

    The constant terms (of b, db/dθ and v0 on every region, and v0's E_0, F_2 of the
    Frobenius form) are combined exactly from 106-bit values and the exact p, q, then rounded
    once: for a small β the v0 of b1 and of b2 are ~1/β, nearly constant, and a state's
    v0 = p v0_1 + q v0_2 of order 1 cancels there; the terms in y that remain are of order 1.
    """
    pq, qq = to_fraction(p, "p"), to_fraction(q, "q")
    pf, qf = float(pq), float(qq)
    regions = []
    for (t0, M1, M2, _), (k1, k2) in zip(base["regions"], base["consts"], strict=True):
        M = pf * M1 if qf == 0 else qf * M2 if pf == 0 else pf * M1 + qf * M2
        M[:, 0] = [float(pq * a + qq * b) for a, b in zip(k1, k2, strict=True)]
        used = np.flatnonzero(np.any(M != 0, axis=0))
        rows = int(used[-1]) + 1 if used.size else 1
        regions.append((t0, np.ascontiguousarray(M[:, :rows])))
    e0, f2 = base["frob_consts"]
    return {**base, "regions": regions, "frob_K": (float(pq * e0 + qq * f2), float(qq * e0))}


@lru_cache(maxsize=64)
def _tables(disk: Disk, p: object, q: object) -> dict:
    """The tables of p b1 + q b2 (cached per state; p, q floats or Fractions, read exactly).

    Each basis function was truncated within 2^-56 of the size of its own terms, so the
    combination is within 2^-56 of |p| S1 + |q| S2, the size of the terms of b.
    """
    return _combine(_basis_tables(disk), p, q)


def _powers_times(M: np.ndarray, x: np.ndarray, x0: float, V: np.ndarray, out: np.ndarray) -> None:
    """out = M @ [y^0, y^1, ...] with y = x − x0: all three polynomials in one matrix product.

    The powers are formed in `V` (a preallocated rows × len(x) buffer, row 0 equal to 1), so a
    polynomial of degree n costs n multiplications per point for all the rows of M together.
    """
    rows = M.shape[1]
    Vb = V[:rows, : x.size]
    y = Vb[1]
    np.subtract(x, x0, out=y)
    for k in range(2, rows):
        np.multiply(Vb[k - 1], y, out=Vb[k])
    np.matmul(M, Vb, out=out)


def _frobenius_block(
    tab: dict, th: np.ndarray, pf: float, qf: float, V: np.ndarray, out: np.ndarray
) -> None:
    """b, db/dθ and v0 on the Frobenius region (θ small), the logarithm explicit."""
    t = np.tan(0.5 * th)
    S = np.empty((6, t.size))  # c(t), c'(t), D(t), D'(t), E(t), F(t)
    _powers_times(tab["frob"], t, 0.0, V, S)
    v1, d1, vD, dD, vE, vF = S
    t2 = t * t
    K, qE0 = tab["frob_K"]  # p E_0 + q F_2 and q E_0, exact and rounded once
    if qf == 0.0:
        b, bt, wv = pf * v1, pf * d1, pf * vE + K
    else:
        inv = 1.0 / t
        lt = tab["C"] * np.log(t)
        w = pf + qf * lt
        b = w * v1 + qf * inv * inv * vD
        bt = w * d1 + qf * tab["C"] * v1 * inv + qf * inv * inv * (dD - 2 * inv * vD)
        wv = (K + qE0 * lt) + w * vE + qf * inv * inv * vF
    out[0] = b
    out[1] = bt * (1 + t2) * 0.5
    # v0 from its own series (frobenius_spin_rows): A b cos θ + … cancels like 1/β in float64
    out[2] = wv / (1 + t2)


def _is_sorted(th: np.ndarray) -> bool:
    return th.size < 2 or bool(np.all(th[1:] >= th[:-1]))


def _evaluate(
    tab: dict, th: np.ndarray, pf: float, qf: float, ordered: bool | None = None
) -> np.ndarray:
    """(3, n) array of b, db/dθ, v0 at the checked 1-d tilts `th` (`ordered`: known sorted)."""
    n = th.size
    # tables are usually sorted in θ: sort only when they are not (numpy's vectorized sort
    # and one gather beat a search of each tilt's region, whose branches mispredict)
    order = None
    if not (_is_sorted(th) if ordered is None else ordered):
        order = np.argsort(th)
        th = th[order]
    # region 0 is the Frobenius one; region r >= 1 holds lows[r-1] < θ <= lows[r]
    edges = [0, *np.searchsorted(th, tab["lows"], side="right").tolist(), n]
    out = np.empty((3, n))
    rows = max(tab["frob"].shape[1], *(M.shape[1] for _, M in tab["regions"]))
    V = np.empty((rows, min(_BLOCK, max(n, 1))))
    V[0] = 1.0
    for r in range(len(edges) - 1):
        for s0 in range(edges[r], edges[r + 1], _BLOCK):
            s1 = min(s0 + _BLOCK, edges[r + 1])
            if r == 0:
                _frobenius_block(tab, th[s0:s1], pf, qf, V, out[:, s0:s1])
            else:
                t0, M = tab["regions"][r - 1]
                _powers_times(M, th[s0:s1], t0, V, out[:, s0:s1])
    if order is not None:
        res = np.empty_like(out)
        for i in range(3):  # row by row: a 2-d fancy assignment is slower
            res[i][order] = out[i]
        out = res
    return out


def _check(disk: Any, thetas: Any, q: float) -> tuple[np.ndarray, bool]:
    """The tilts as a float64 array, and whether they are sorted, or ParameterError."""
    if not isinstance(disk, Disk):
        raise ParameterError("disk", repr(disk), "a heundisk.Disk")
    th = np.asarray(thetas, dtype=np.float64)
    flat = th.ravel()
    ordered = _is_sorted(flat)
    if flat.size:
        # a NaN makes a comparison false, so a sorted array with one is seen as unsorted
        lo, hi = (flat[0], flat[-1]) if ordered else (flat.min(), flat.max())
        if not (lo > 0 and hi <= _HALF_PI):
            ok = np.isfinite(flat) & (flat > 0) & (flat <= _HALF_PI)
            # a planar disk's (pi/2, pi) is reached by reflection in the ball path only
            raise ParameterError(
                "thetas",
                float(flat[~ok][0]),
                "0 < theta <= pi/2 (finite) in float64 (for a planar disk's pi/2 < theta < pi, "
                "pass dps)",
            )
        if q != 0 and lo < THETA_MIN_LOG:
            raise ParameterError(
                "thetas",
                float(lo),
                f"theta >= {THETA_MIN_LOG:g} in float64 for a solution with a b2 part "
                "(b2 ~ 4/theta^2 overflows; pass dps for smaller tilts)",
            )
    return th, ordered


def evaluate_float64_spin(
    disk: Disk, thetas: Any, p: object = 1.0, q: object = 0.0
) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    r"""b = p·b1 + q·b2, db/dθ and the rolling rate v0 in float64 at an array of θ in (0, π/2].

    Parameters
    ----------
    disk : Disk
    thetas : array_like of float
        Tilts, ``0 < theta <= pi/2`` (the double nearest π/2 is allowed); with q ≠ 0 also
        ``theta >= 1e-100`` (below, b2 and its derivative overflow float64).
    p, q : float, int, Fraction or str
        Coefficients of b1 and b2 (read exactly).

    Returns
    -------
    (ndarray, ndarray, ndarray)
        b, db/dθ and v0, each of the shape of `thetas`.

    Examples
    --------
    >>> import numpy as np
    >>> b, db, v0 = evaluate_float64_spin(Disk.euler_toy(), np.array([0.3, np.pi / 2]))
    >>> from heundisk.solving.front import solve
    >>> ref = solve(Disk.euler_toy(), ["0.3"], dps=20)
    >>> bool(abs(v0[0] / float(ref.v0[0]) - 1) < 1e-15)
    True
    """
    pq, qq = to_fraction(p, "p"), to_fraction(q, "q")
    th, ordered = _check(disk, thetas, float(qq != 0))
    # b is linear in (p, q): evaluate the state scaled by an exact power of two, |p|, |q| <= 1,
    # and scale back, so that no intermediate overflows for a representable result
    k = _scale_exponent(pq, qq)
    pf, qf = float(_ldexp_fraction(pq, -k)), float(_ldexp_fraction(qq, -k))  # |.| <= 1
    ps, qs = _ldexp_fraction(pq, -k), _ldexp_fraction(qq, -k)
    out = _evaluate(_tables(disk, ps, qs), th.ravel(), pf, qf, ordered)
    if k:
        out = _scale_back(out, k, th.ravel())
    shape = th.shape
    return out[0].reshape(shape), out[1].reshape(shape), out[2].reshape(shape)


def _scale_exponent(p: Fraction, q: Fraction) -> int:
    """k with max(|p|, |q|) in [2^(k-1), 2^k) (0 for p = q = 0): the state's binary scale."""
    m = max(abs(p), abs(q))
    if m == 0:
        return 0
    k = m.numerator.bit_length() - m.denominator.bit_length()
    return k + 1 if m >= Fraction(2) ** k else k


def _ldexp_fraction(x: Fraction, k: int) -> Fraction:
    return x * 2**k if k >= 0 else x / 2**-k


_NAMES = ("b", "db/dtheta", "v0")


def _scale_back(out: np.ndarray, k: int, th: np.ndarray) -> np.ndarray:
    """out * 2^k, exact but where the result leaves float64's range: ParameterError there."""
    with np.errstate(over="ignore", under="ignore"):
        res = np.ldexp(out, k)
    bad = ~np.isfinite(res)
    if bad.any():
        i, j = (int(x[0]) for x in np.nonzero(bad))
        # log10 |value| from the scaled one: the size of what does not fit
        size = math.log10(abs(out[i, j])) + k * math.log10(2)
        raise ParameterError(
            "solution",
            f"a state with |{_NAMES[i]}| = 10^{size:.1f} at theta = {float(th[j])!r}",
            "values within float64's range (|x| < 1.8e308) at every tilt in float64 "
            "(pass dps for larger ones)",
        )
    return res


def evaluate_float64(
    disk: Disk, thetas: np.ndarray, p: float = 1.0, q: float = 0.0
) -> tuple[np.ndarray, np.ndarray]:
    r"""B = p·b1 + q·b2 and db/dθ in float64 at an array of θ in (0, π/2].

    :func:`evaluate_float64_spin` without v0.

    Parameters
    ----------
    disk : Disk
    thetas : array_like of float
        Tilts, ``0 < theta <= pi/2`` (the double nearest π/2 is allowed).
    p, q : float, int, Fraction or str
        Coefficients of b1 and b2 (read exactly).

    Returns
    -------
    (ndarray, ndarray)
        b and db/dθ, same shape as `thetas`.

    Examples
    --------
    >>> import numpy as np
    >>> b, db = evaluate_float64(Disk.thin(), np.array([1e-8, np.pi / 6, np.pi / 2]))
    >>> from heundisk.frobenius import regular_solution
    >>> ref = regular_solution(Disk.thin(), "pi/6", dps=20)[0]
    >>> bool(abs(b[1] / float(ref) - 1) < 1e-15)
    True
    """
    b, db, _ = evaluate_float64_spin(disk, thetas, p, q)
    return b, db
