r"""A Taylor integrator for linear systems y' = A(t) y with rational A, with a proven error bound.

The system is given as :math:`A = P/Q`: a matrix of polynomials P over one polynomial Q, with
rational coefficients, :math:`Q = \ell\, t^a (1+t^2)^b`, so that the only singular points are
t = 0 and t = ±i (:class:`RationalSystem` checks this form exactly). At a centre c the Taylor
coefficients of y follow, row by row, from :math:`D_i(c+x)\, y_i'(x) = \sum_j N_{ij}(c+x)\,
y_j(x)` (:math:`D_i` the least common denominator of row i of A in lowest terms, of the same
form as Q, the row scaled to integer coefficients: at a short dyadic centre every coefficient
of the recurrence is then exact and short, and a product with it cheap), a recurrence of
``deg D_i + 1`` terms, computed in ball arithmetic (python-flint ``arb``), so rounding is
accounted for rigorously; every value read off the truncated series has the proven bound of
the truncation error below added to its radius.

**The majorant.** Each entry of A, in lowest terms, is its polynomial part plus its principal
parts at its poles p ∈ {0, i, −i}:
:math:`A_{ij}(t) = E_{ij}(t) + \sum_{p,k} c_{ij,p,k}\,(t-p)^{-k}`, the :math:`c_{ij,p,k}`
enclosed once per system (Laurent coefficients, in balls; those at −i are the conjugates of those
at i). At a real centre c let :math:`d_p \le |c - p|` (:math:`d_0 = |c|`,
:math:`d_{\pm i} = \sqrt{1+c^2}`) and :math:`0 < \rho \le \min_p d_p`. The coefficient of
:math:`x^m` in :math:`(c - p + x)^{-k}` has modulus :math:`\binom{m+k-1}{k-1} |c-p|^{-k-m} \le
\beta_k(\rho/d_p)\, d_p^{-k} \rho^{-m}`, with :math:`\beta_k(r) = \max_{m \ge 0}
\binom{m+k-1}{k-1} r^m` (:math:`\beta_1(r) = 1` for r ≤ 1; for k ≥ 2 finite only for r < 1),
and the polynomial part has :math:`|e_{ij,m}| \le (\max_l |e_{ij,l}| \rho^l)\, \rho^{-m}`.
So the Taylor coefficients of A at c obey :math:`\|A_m\|_\infty \le B \rho^{-m}`
(:math:`\|\cdot\|_\infty` the maximum row sum) with

.. math::

    B = \max_i \sum_j \Big(\max_l |e_{ij,l}| \rho^l
        + \sum_{p,k} |c_{ij,p,k}|\, \beta_k(\rho/d_p)\, d_p^{-k}\Big).

Unlike Cauchy's estimate on a circle inside the disc of convergence, ρ may be the whole
distance to a simple pole (here t = 0, the nearest singular point of every real centre), and
Bρ is then about the size of the residues, not R/(R − ρ) times it.

**Claim.** Let :math:`y_0, \dots, y_N` be the computed coefficients (balls containing the true
ones), s ≥ 0 an integer with

.. math::

    B\rho \Big(\frac{1}{s+1} + \frac{1}{N+1}\Big) \le 1,

and :math:`K = \max_{m \le N} \|y_m\|_\infty \rho^m (m+1)^{-s}`. Then
:math:`\|y_m\|_\infty \le K (m+1)^s \rho^{-m}` for every m.

*Proof.* True for m ≤ N by the choice of K. If it holds up to n ≥ N, the recurrence
:math:`(n+1) y_{n+1} = \sum_{k=0}^{n} A_k y_{n-k}` (the coefficient of :math:`x^n` in y' = A y)
gives

.. math::

    \|y_{n+1}\| \le \frac{1}{n+1} \sum_{k=0}^{n} B \rho^{-k} K (n-k+1)^s \rho^{k-n}
    = \frac{B K \rho^{-n}}{n+1} \sum_{j=1}^{n+1} j^s
    \le B K \rho^{-n} (n+1)^s \Big(\frac{1}{s+1} + \frac{1}{n+1}\Big),

using :math:`\sum_{j=1}^{m} j^s \le m^{s+1}/(s+1) + m^s`. By the condition (whose left side
decreases in n) this is at most :math:`K (n+1)^s \rho^{-n-1} \le K (n+2)^s \rho^{-(n+1)}`. ∎

**Tail.** Hence at :math:`|x| \le \eta\rho` (η < 1) every component of
:math:`\sum_{m>n} y_m x^m` (any n ≤ N: the majorant holds for every coefficient) is at most
:math:`K (n+2)^s \eta^{n+1} / (1 - ((n+3)/(n+2))^s \eta)`, the bound of
:func:`heundisk.core.majorants.tail_bounds` (same majorant form). Nothing is fitted or
estimated; a wrong input (a radius ρ beyond the nearest pole, a circle inside the step, too few
terms) either makes the bound infinite or makes it large, never silently small: the tests check
both, that B bounds the Taylor coefficients of A computed independently (and fails to when a
principal part is dropped), and that the bound contains the true error measured against an
independent evaluation at twice the precision.

**Steps and dense output.** The ball recurrence of row i divides by :math:`D_i(c)`, so the radii
grow at most like :math:`u_*^{-n}`, :math:`\sum_{k\ge1} |d_{i,k}| u_*^k = |d_{i,0}|` (smallest
over the rows). The step h is the smaller of ``step`` R and 0.8 :math:`u_*`, so that both the
series and its rounding errors decay along the step; ρ is the candidate in (1.2h, R] that
predicts the fewest terms. Every target is read off the series of its nearest centre (so at
|x| ≲ h/2; the last centre of a side takes every target within h), one centre serving the
targets on both sides of the start. A target is summed to a predicted number of terms
(rounded up to a multiple of ``_GROUP``, shared by the targets that predict it), kept only if
the proven tail at the largest |x| of that group is below the tolerance, else the whole
series with its proven tail there; the series is summed in full for the next centre, at
distance h. The order N is chosen per centre from the wanted bits (about
bits·ln 2/ln(ρ/h) terms) and raised until the proven tail there is below
:math:`2^{-\text{bits}}` of the state at the centre.
"""

from __future__ import annotations

import functools
import math
from collections.abc import Sequence
from contextlib import AbstractContextManager
from dataclasses import dataclass

from flint import acb, acb_poly, acb_series, arb, arb_poly, arb_series, fmpq, fmpq_poly, fmpz

from .core.balls import working_precision
from .core.majorants import tail_bounds, terms_for
from .errors import ParameterError, PrecisionLossError

__all__ = ["Expansion", "RationalSystem", "expand", "taylor_solve"]

_BOUND_PREC = 64
_PART_PREC = 128  # the principal parts: only upper bounds of their moduli are used
_GROUP = 12  # dense output: targets summed to the same count of terms, in steps of this


def _factor(den: fmpq_poly) -> tuple[fmpq, int, int]:
    """(lead, a, b) with den = lead t^a (1+t^2)^b exactly, or ParameterError."""
    t, one_t2 = fmpq_poly([0, 1]), fmpq_poly([1, 0, 1])
    given = den
    a = b = 0
    while den.degree() > 0 and den.coeffs()[0] == 0:
        den, a = den // t, a + 1
    while den.degree() >= 2 and (den % one_t2).is_zero():
        den, b = den // one_t2, b + 1
    if den.degree() != 0:
        raise ParameterError("the denominator Q", str(given), "a constant times t^a (1+t^2)^b")
    return den.coeffs()[0], a, b


@dataclass(frozen=True)
class PartialFractions:
    """num/den = E(t) + sum c_{p,k} (t - p)^-k: E exactly, upper bounds of |c_{p,k}|.

    ``parts`` holds (pole, k, bound) with pole 0 for t = 0 and 1 for each of t = i and t = -i
    (conjugate coefficients: one bound serves both).
    """

    parts: tuple[tuple[int, int, arb], ...]
    poly: fmpq_poly | None

    @classmethod
    def of(cls, num: fmpq_poly, den: fmpq_poly, form: tuple[fmpq, int, int]) -> PartialFractions:
        """The decomposition of num/den, den = lead t^a (1+t^2)^b, num coprime to den."""
        lead, a, b = form
        if num.is_zero():
            return cls((), None)
        poly = num // den if num.degree() >= den.degree() else None
        parts: list[tuple[int, int, arb]] = []
        with working_precision(_PART_PREC):
            if a:
                # num / (lead (1+t^2)^b) at t = 0: its coefficient of t^(a-k) is c_{0,k}
                at0 = arb_series(arb_poly(num).coeffs(), prec=a) / arb_series(
                    (arb_poly(fmpq_poly([1, 0, 1]) ** b) * arb(lead)).coeffs(), prec=a
                )
                real = at0.coeffs() + [arb(0)] * a
                parts += [(0, k, arb(abs(real[a - k]).upper())) for k in range(1, a + 1)]
            if b:
                # num / (lead t^a (t+i)^b) at t = i + u: its coefficient of u^(b-k) is c_{i,k}
                shift = acb_poly([acb(0, 1), 1])
                top = acb_poly(num)(shift)
                bottom = (acb_poly([acb(0, 1), 1]) ** a) * (acb_poly([acb(0, 2), 1]) ** b)
                at_i = acb_series(top.coeffs(), prec=b) / acb_series(
                    (bottom * acb(lead)).coeffs(), prec=b
                )
                cplx = at_i.coeffs() + [acb(0)] * b
                parts += [(1, k, arb(abs(cplx[b - k]).upper())) for k in range(1, b + 1)]
        return cls(tuple(parts), poly)


@dataclass(frozen=True)
class RationalSystem:
    """y' = (P/Q) y: P a square matrix of polynomials, Q = lead t^a (1+t^2)^b (checked).

    Each entry P_ij/Q is also kept in lowest terms (``reduced``), with its partial fractions
    (``fractions``) for the majorant: a common factor left in numerator and denominator would
    count a pole that is not there. ``rows`` holds the recurrence of each row in lowest terms,
    (D_i, (N_i1, ..., N_in)) with A_ij = N_ij / D_i, all with integer coefficients: fewer terms
    than over Q, and at a short dyadic centre every coefficient of the recurrence is short.

    Examples
    --------
    y' = y/t (solution y = t):

    >>> sys1 = RationalSystem(((fmpq_poly([1]),),), fmpq_poly([0, 1]))
    >>> sys1.a, sys1.b, sys1.fractions[0][0].parts[0][:2]
    (1, 0, (0, 1))
    """

    P: tuple[tuple[fmpq_poly, ...], ...]
    Q: fmpq_poly
    a: int = 0
    b: int = 0
    reduced: tuple = ()
    fractions: tuple[tuple[PartialFractions, ...], ...] = ()
    rows: tuple[tuple[fmpq_poly, tuple[fmpq_poly, ...]], ...] = ()

    def __post_init__(self) -> None:
        _, a, b = _factor(self.Q)
        object.__setattr__(self, "a", a)
        object.__setattr__(self, "b", b)
        red, fracs, rows = [], [], []
        for row in self.P:
            out = []
            for p in row:
                if p.is_zero():
                    out.append((p, fmpq_poly([1]), (fmpq(1), 0, 0)))
                    continue
                g = p.gcd(self.Q)
                num, den = p // g, self.Q // g
                out.append((num, den, _factor(den)))
            red.append(tuple(out))
            fracs.append(tuple(PartialFractions.of(*entry) for entry in out))
            lcm = fmpq_poly([1])
            for _num, den, _form in out:
                lcm = lcm * den // lcm.gcd(den)
            # den divides lcm exactly, so N_ij / D_i is num/den; the row is then scaled to
            # integer coefficients, exact and short at a dyadic centre (cheap products)
            nums = [num * (lcm // den) for num, den, _ in out]
            scale = fmpz(1)
            for poly in (lcm, *nums):
                scale = scale * poly.denom() // scale.gcd(poly.denom())
            rows.append((lcm * scale, tuple(num * scale for num in nums)))
        object.__setattr__(self, "reduced", tuple(red))
        object.__setattr__(self, "fractions", tuple(fracs))
        object.__setattr__(self, "rows", tuple(rows))

    @property
    def dim(self) -> int:
        """Size of the system."""
        return len(self.P)

    def singular_distance(self, c: arb) -> arb:
        """A lower bound of the distance from the real centre c to the singular points."""
        with _low():
            d = arb("inf")
            if self.a:
                d = arb(abs(c).lower())
            if self.b:
                d = d.min(arb((1 + c * c).sqrt().lower()))
            return arb(d.lower())


def _low() -> AbstractContextManager[None]:
    """Bounds are evaluated at a low precision (every value is an upper or lower bound)."""
    return working_precision(_BOUND_PREC)


def _shift(poly: fmpq_poly, c: arb) -> list[arb]:
    """Coefficients of poly(c + x), as balls at the current precision."""
    return arb_poly(poly)(arb_poly([c, 1])).coeffs() or [arb(0)]


Rows = list[tuple[list[arb], list[list[arb] | None]]]


def _shifted_rows(system: RationalSystem, c: arb) -> Rows:
    """Each row's (D_i(c+x), N_ij(c+x)) coefficients (None for a zero entry)."""
    return [
        (_shift(den, c), [None if num.is_zero() else _shift(num, c) for num in nums])
        for den, nums in system.rows
    ]


def _growth_radius(q: list[arb]) -> float:
    """u* with sum_{k>=1} |q_k| u^k = |q_0| (where the ball radii of the recurrence grow)."""
    mags = [float(abs(x).mid()) for x in q]

    def f(u: float) -> float:
        return sum(m * u**k for k, m in enumerate(mags) if k)

    if not mags[0] > 0:
        return 0.0
    if len(mags) == 1 or not any(mags[1:]):
        return math.inf  # a constant denominator: no growth
    # bracket [lo, hi] by halving/doubling (u* is about t0 near t = 0: far below 2^-50)
    hi = 1.0
    while f(hi) < mags[0]:
        hi *= 2
    lo = hi / 2
    while f(lo) >= mags[0]:
        hi, lo = lo, lo / 2
    for _ in range(40):
        mid = (lo + hi) / 2
        if f(mid) < mags[0]:
            lo = mid
        else:
            hi = mid
    return lo


@dataclass
class Expansion:
    """Taylor coefficients of y at a centre, with the majorant K (m+1)^s rho^-m."""

    centre: arb
    coeffs: list[list[arb]]
    N: int
    s: int
    K: arb
    rho: arb
    tol: arb | None = None  # the truncation error aimed at (None: every sum runs to N)
    _polys: list[arb_poly] | None = None
    _predict: tuple | None = None

    def tail(self, reach: arb, n: int | None = None) -> arb:
        """Upper bound of every component's error at |x| <= reach when summed to index n <= N.

        The majorant holds for every coefficient, so a shorter sum has the same form of bound.
        """
        with _low():
            eta = arb(reach.upper()) / arb(self.rho.lower())
            if not eta < 1:
                return arb("inf")
            tv, _ = tail_bounds(self.K, self.s, self.N if n is None else n, eta, self.rho)
            return tv

    def polys(self) -> list[arb_poly]:
        """The truncated series of each component, as polynomials in x."""
        if self._polys is None:
            self._polys = [arb_poly(c) for c in self.coeffs]
        return self._polys

    def values(self, x: arb, tail: arb, n: int | None = None) -> list[arb]:
        """y(centre + x) as balls: the series summed to index n (default N), plus [-tail, tail]."""
        err = arb(0, tail) if tail.is_finite() else arb("nan")
        polys = self.polys()
        if n is None or n >= self.N:
            return [poly(x) + err for poly in polys]
        return [poly.truncate(n + 1)(x) + err for poly in polys]

    def _prediction(self) -> tuple[float, float] | None:
        """(1/rho, ln(K/tol)) as floats, for predicting term counts (None: always N)."""
        if self._predict is None:
            if self.tol is None or not (self.tol > 0 and self.K > 0 and self.K.is_finite()):
                self._predict = ()
            else:
                with _low():
                    inv_rho = float((1 / arb(self.rho.lower())).mid())
                    need = float((self.K / self.tol).log().mid())
                self._predict = (inv_rho, max(need, 0.0))
        return self._predict or None

    def terms_for(self, reach: float) -> int:
        """An index n <= N at which the proven tail at |x| <= reach should be below ``tol``.

        A prediction from the majorant's form, rounded up to a multiple of a group size so that
        targets share truncations; the caller proves the tail at the n it uses.
        """
        pred = self._prediction()
        if pred is None:
            return self.N
        eta = reach * pred[0]
        if eta <= 0:
            return 0
        if not eta < 0.9:
            return self.N
        est = float(self.N)
        log_eta = -math.log(eta)
        for _ in range(4):
            est = (pred[1] + self.s * math.log(est + 2) + 1) / log_eta
            if not est <= self.N:
                return self.N
        n = max(1, math.ceil(est) + 2)
        return min(self.N, _GROUP * math.ceil(n / _GROUP))

    def values_at(self, xs: Sequence[arb]) -> list[list[arb]]:
        """y(centre + x) at every x, each with as few terms as keep the proven tail below tol.

        Dense output: the x that need the same count of terms share one truncation and one tail
        bound, proven at the largest |x| among them; where a shorter sum cannot be proven within
        ``tol`` the full series is used, with its proven tail at that |x|.
        """
        reaches = [x.abs_upper() for x in xs]
        groups: dict[int, list[int]] = {}
        for i, r in enumerate(reaches):
            groups.setdefault(self.terms_for(float(r.mid())), []).append(i)
        out: list[list[arb]] = [[] for _ in xs]
        for n, members in groups.items():
            reach = reaches[members[0]]
            for i in members[1:]:
                reach = reach.max(reaches[i])
            use = n
            tail = self.tail(reach, n) if n < self.N else arb("inf")
            if not (n < self.N and self.tol is not None and tail <= self.tol):
                use, tail = self.N, self.tail(reach)
            polys = self.polys() if use >= self.N else [p.truncate(use + 1) for p in self.polys()]
            err = arb(0, tail) if tail.is_finite() else arb("nan")
            for i in members:
                x = xs[i]
                out[i] = [poly(x) + err for poly in polys]
        return out


def _peak(k: int, r: arb) -> arb:
    """An upper bound of beta_k(r) = max_{m>=0} binom(m+k-1, k-1) r^m (inf if unbounded)."""
    r = arb(r.upper())
    if k == 1:
        return arb(1) if r <= 1 else arb("inf")
    if not r < 1:
        return arb("inf")
    # the ratio of consecutive terms, (m+k) r/(m+1), decreases in m: the terms rise, then fall;
    # the running maximum of the upper bounds covers the peak also where a ratio is unresolved
    term, best, m = arb(1), arb(1), 0
    while not (m + k) * r <= m + 1:
        term *= (m + k) * r / (m + 1)
        best = best.max(arb(term.upper()))
        m += 1
        if m > 100_000:
            return arb("inf")
    return arb(best.upper())


def _majorant(system: RationalSystem, c: arb, rho: arb) -> arb:
    """An upper bound B of ||A_m||_inf rho^m over all m at the centre c (module docstring)."""
    with _low():
        dist = (arb(abs(c).lower()), arb((1 + c * c).sqrt().lower()))
        r = arb(rho.upper())
        if not r > 0:
            return arb("inf")
        B = arb(0)
        for row in system.fractions:
            total = arb(0)
            for frac in row:
                for pole, k, size in frac.parts:
                    d = dist[pole]
                    if not d > 0:
                        return arb("inf")
                    w = size * _peak(k, r / d) / d**k
                    total += 2 * w if pole else w  # the pair ±i: one bound for each
                if frac.poly is not None:
                    coeffs = _shift(frac.poly, c)
                    total += functools.reduce(
                        arb.max, ((abs(e) * r**m).upper() for m, e in enumerate(coeffs))
                    )
            B = B.max(total)
        return arb(B.upper())


def expand(
    system: RationalSystem,
    c: arb,
    y0: Sequence[arb],
    bits: int,
    reach: arb,
    rho: arb,
    order: int | None = None,
    rows: Rows | None = None,
) -> Expansion:
    """The Taylor expansion at c of the solution with y(c) = y0, good to 2^-bits at |x| <= reach.

    Parameters
    ----------
    system : RationalSystem
    c : arb
        The centre (a ball is allowed: every coefficient then encloses all centres in it).
    y0 : sequence of arb
        y(c).
    bits : int
        Wanted truncation error, relative to ``max |y0|``.
    reach : arb
        Largest |x| at which the series will be evaluated.
    rho : arb
        Radius of the majorant ρ^-m (at most the distance to the nearest pole; beyond it, or
        at it for a pole of order two or more, the bound is infinite).
    order : int, optional
        Fixed number of coefficients (N + 1); by default chosen and raised until the proven tail
        meets `bits`.
    rows : optional
        The shifted row recurrences at c (:func:`_shifted_rows`), if already computed.

    Returns
    -------
    Expansion

    Examples
    --------
    y' = y/t from y(1) = 1 is y = t = 1 + x: two coefficients, then zeros.

    >>> sys1 = RationalSystem(((fmpq_poly([1]),),), fmpq_poly([0, 1]))
    >>> e = expand(sys1, arb(1), [arb(1)], 50, reach=arb("0.3"), rho=arb("0.6"))
    >>> [float(c.mid()) for c in e.coeffs[0][:4]], e.tail(arb("0.3")) < 2.0**-50
    ([1.0, 1.0, 0.0, 0.0], True)
    """
    dim = system.dim
    rows = _shifted_rows(system, c) if rows is None else rows
    with _low():
        B = _majorant(system, c, rho)
        scale = max((abs(v).upper() for v in y0), default=arb(0))
        tol = arb(scale) * arb(2) ** (-bits)
        ratio = arb(reach.upper()) / arb(rho.lower())
        eta = float(ratio.mid())
        if eta == 0 and reach > 0 and ratio < 1:
            # a reach below float's range (a target 1e-400 from the centre: the leg from π/2
            # to π/2 − 1e-400 of a planar disk) is no reason to give up: η only plans the
            # number of terms (few), the tail is proven in balls
            eta = _TINY_ETA
    Y = [[v] for v in y0]
    Z = [[arb(0)] for _ in y0]  # Z[i][m] = m y_i[m]
    hopeless = not (0 < eta < 1) or not B.is_finite() or not all(v.is_finite() for v in y0)
    if order is not None:
        N = max(order - 1, 0)
    elif hopeless:
        N = 1  # no bound can be proven (or the state is already lost): a NaN-wide result
    else:
        # the exponent the induction will need (about B rho); raised below if too few
        N = terms_for(bits, eta, max(0, math.ceil(float(B.mid() * rho.mid())) - 1))
    # the terms of each row: (coefficients, series) pairs, the denominator's with a minus sign
    terms = []
    for i, (d, nums) in enumerate(rows):
        row = [(num, Y[j]) for j, num in enumerate(nums) if num is not None]
        terms.append((row, [-x for x in d], Z[i], d[0]))
    n = 0
    # a cap on the order: past it the expansion is returned with its (large) proven tail, which
    # the caller sees as a wide ball, rather than searched for ever
    n_cap = 8 * N + 1000
    zero = arb(0)
    while True:
        while n < N:
            new = []
            m = n + 1
            for row, negd, zi, d0 in terms:
                acc = zero
                for num, yj in row:
                    for k in range(min(n, len(num) - 1) + 1):
                        acc += num[k] * yj[n - k]
                for k in range(1, min(m, len(negd) - 1) + 1):
                    acc += negd[k] * zi[m - k]
                # one division by a short number (d0 is exact at a dyadic centre)
                new.append(acc / (d0 * m))
            n = m
            for i in range(dim):
                Y[i].append(new[i])
                Z[i].append(new[i] * m)
        exp = Expansion(c, Y, N, *_exponent_and_constant(B, rho, Y, N), rho, tol)
        if order is not None or hopeless:
            return exp
        if exp.tail(reach) <= tol or n_cap <= N:
            return exp
        N = min(int(N * 1.06) + 4, n_cap)


_TINY_ETA = 1e-300  # η for planning when reach/ρ underflows float (the bound uses the balls)


def _predicted_terms(Brho: float, eta: float, bits: int) -> float:
    """N with (N+2)^s eta^(N+1) ~ 2^-bits for s ~ B rho (the cost of a choice of rho)."""
    if not (0 < eta < 1 and math.isfinite(Brho)):
        return math.inf
    N = bits * math.log(2) / -math.log(eta)
    for _ in range(5):
        N = (bits * math.log(2) + (Brho + 1) * math.log(N + 2)) / -math.log(eta)
    return N


def _best_rho(system: RationalSystem, c: arb, h: float, R: arb, bits: int) -> arb:
    """The radius of the majorant that needs the fewest terms for a step h.

    A larger rho makes eta = h/rho smaller but B (the bound of A's coefficients times rho^m)
    larger, and the exponent s ~ B rho of the majorant costs s log N terms: a few candidates up
    to R itself (allowed at a simple pole) are tried.
    """
    best, best_n = R, math.inf
    r = float(R.mid())
    for frac in (1.0, 0.9, 0.8, 0.7, 0.6, 0.5):
        rho = R if frac == 1.0 else arb(frac * r)
        if not frac * r > 1.2 * h:
            continue
        B = _majorant(system, c, rho)
        n = _predicted_terms(float((B * rho).mid()), h / (frac * r), bits)
        if n < best_n:
            best, best_n = rho, n
    return best


def _exponent_and_constant(B: arb, rho: arb, Y: list[list[arb]], N: int) -> tuple[int, arb]:
    """The smallest s closing the induction at N, and K over the computed coefficients."""
    with _low():
        Brho = B * rho
        if not (Brho.is_finite() and Brho < N + 1):
            return 0, arb("inf")
        s = max(0, math.ceil(float((Brho / (1 - Brho / (N + 1))).upper())) - 1)
        while not Brho * (arb(1) / (s + 1) + arb(1) / (N + 1)) <= 1:
            s += 1
        K = arb(0)
        rm = arb(1)
        for m in range(N + 1):
            size = Y[0][m].abs_upper()
            for Yi in Y[1:]:
                size = size.max(Yi[m].abs_upper())
            K = K.max(size * rm / arb(m + 1) ** s)
            rm *= rho
        return s, arb(K.upper())


def _dyadic(x: arb) -> arb:
    """A short dyadic number near the midpoint of x (an exact next centre)."""
    v = float(x.mid())
    e = math.frexp(v)[1] - 30
    return arb((round(v * 2.0**-e), e)) if v else arb(0)


def taylor_solve(
    system: RationalSystem,
    x0: arb,
    y0: Sequence[arb],
    targets: Sequence[arb],
    bits: int | tuple[int, int],
    *,
    step: float = 0.35,
    order: int | None = None,
    rho_ratio: float | None = None,
) -> list[list[arb]]:
    """Solve y' = A(x) y from y(x0) = y0 and return enclosures of y at every target.

    Parameters
    ----------
    system : RationalSystem
    x0 : arb
        Start (a ball is allowed).
    y0 : sequence of arb
        Initial values (balls: their radii are carried along).
    targets : sequence of arb
        Where y is wanted, on either side of `x0`, all on one side of the singular point 0.
    bits : int or (int, int)
        Truncation error per step, relative to the state there; a pair gives it for the
        targets above `x0` and for those below (where an error may be amplified more).
    step : float
        Step length as a fraction of the singular distance R (before the cap by u*).
    order : int, optional
        A fixed number of Taylor coefficients per centre (for tests: too few are caught by
        the bound, which then makes the balls wide).
    rho_ratio : float, optional
        Use ρ = rho_ratio·R for the majorant instead of the best candidate (for tests: a ρ at
        or below the step makes the bound infinite).

    Returns
    -------
    list of list of flint.arb
        y at each target; each ball contains the exact solution's value (rounding and
        truncation included), or is infinite/NaN if no bound could be proven.

    Examples
    --------
    y1' = y2/x, y2' = -y1/x has the solution (cos log x, -sin log x):

    >>> from heundisk.core.balls import working_precision
    >>> one, zero = fmpq_poly([1]), fmpq_poly([0])
    >>> sys2 = RationalSystem(((zero, one), (-one, zero)), fmpq_poly([0, 1]))
    >>> with working_precision(140):
    ...     (y,) = taylor_solve(sys2, arb(1), [arb(1), arb(0)], [arb("0.01")], bits=130)
    ...     ok = (y[0] - arb("0.01").log().cos()).contains(0) and y[0].rad() < 1e-35
    >>> ok
    True
    """
    y0 = list(y0)
    up_bits, down_bits = (bits, bits) if isinstance(bits, int) else bits
    results: list[list[arb]] = [[] for _ in targets]
    where = [float(t.mid()) for t in targets]  # for planning only: every bound uses the balls
    sides = []
    for direction in (1, -1):
        idx = [i for i, t in enumerate(targets) if (t > x0 if direction > 0 else not t > x0)]
        idx.sort(key=lambda i: where[i] * direction)
        if idx:
            sides.append((direction, idx))
    if not sides:
        return []

    def assign(idx: list[int], k: int, centre: arb, h: float, direction: int) -> tuple[int, bool]:
        """End of the run idx[k:j] read off this centre (the nearest), and whether it is all."""
        c = float(centre.mid())
        if (where[idx[-1]] - c) * direction <= h:
            return len(idx), True
        j = k
        while j < len(idx) and (where[idx[j]] - c) * direction <= h / 2:
            j += 1
        return j, False

    def visit(centre: arb, y: list[arb], jobs: list, nbits: int) -> list:
        """Expand at `centre`, read off its targets; the states at the next centres."""
        R = system.singular_distance(centre)
        rows = _shifted_rows(system, centre)
        h = min(step * float(R.mid()), 0.8 * min(_growth_radius(d) for d, _ in rows))
        if not h > 0:
            raise PrecisionLossError(
                f"the Taylor integrator cannot step from t = {float(centre.mid()):.3g}"
            )
        rho = (
            arb(rho_ratio) * R if rho_ratio is not None else _best_rho(system, centre, h, R, nbits)
        )
        mine: list[int] = []
        onward = []
        reach = arb(0)
        for direction, idx, k in jobs:
            j, last = assign(idx, k, centre, h, direction)
            mine += idx[k:j]
            if not last:
                nxt = _dyadic(centre + direction * h)
                onward.append((direction, idx, j, nxt))
                reach = reach.max(arb(abs(nxt - centre).upper()))
        xs = [targets[i] - centre for i in mine]
        for x in xs:
            reach = reach.max(arb(abs(x).upper()))
        exp = expand(system, centre, y, nbits, reach, rho, order, rows)
        for i, v in zip(mine, exp.values_at(xs), strict=True):
            results[i] = v
        out = []
        for direction, idx, j, nxt in onward:
            x = nxt - centre
            out.append((direction, idx, j, nxt, exp.values(x, exp.tail(arb(abs(x).upper())))))
        return out

    def side_bits(direction: int) -> int:
        return up_bits if direction > 0 else down_bits

    # the first centre serves both sides
    first = visit(x0, y0, [(d, idx, 0) for d, idx in sides], max(side_bits(d) for d, _ in sides))
    for direction, idx, k, centre, y in first:
        more = [(direction, idx, k, centre, y)]
        while more:
            ((_, _, k, centre, y),) = more
            more = visit(centre, y, [(direction, idx, k)], side_bits(direction))
    return results
