r"""Certified analytic continuation of solutions of Heun's equation along polygonal paths.

**One step.** At a centre c (not 0, 1, a) with :math:`z = c + x` and :math:`w = \sum y_n x^n`,
the coefficient of :math:`x^n` in :math:`p_2 w'' + p_1 w' + p_0 w = 0`
(:mod:`heundisk.heun.equation`) gives, with :math:`p_i(c+x) = \sum_k P_{i,k} x^k`,

.. math::

    P_{2,0} (n+2)(n+1)\, y_{n+2} = -\sum_{k=1}^{3} P_{2,k} (n+2-k)(n+1-k)\, y_{n+2-k}
        - \sum_{k=0}^{2} P_{1,k} (n+1-k)\, y_{n+1-k} - \sum_{k=0}^{1} P_{0,k}\, y_{n-k},

computed in ``acb`` balls from the balls of :math:`(w(c), w'(c))`.

**The tail.** Write the equation as :math:`w'' = A w' + B w`,

.. math::

    A = -\Big(\frac{\gamma}{z} + \frac{\delta}{z-1} + \frac{\epsilon}{z-a}\Big), \qquad
    B = -\frac{\alpha\beta z - q}{z(z-1)(z-a)} = \sum_{p \in \{0, 1, a\}} \frac{b_p}{z-p}, \quad
    b_0 = \frac{q}{a},\ b_1 = \frac{q - \alpha\beta}{1-a},\ b_a = \frac{q - \alpha\beta a}{a(a-1)}

(the residues :math:`b_p = -(\alpha\beta p - q)/p_2'(p)`; the poles are simple, and B has no
polynomial part since it decays like :math:`z^{-2}`). With :math:`d_p \le |c-p|` and
:math:`R = \min_p d_p`, the coefficient of :math:`x^k` in :math:`1/(c-p+x)` has modulus
:math:`|c-p|^{-k-1} \le d_p^{-1} R^{-k}`, so :math:`|A_k| \le M_A R^{-k}`,
:math:`|B_k| \le M_B R^{-k}` with :math:`M_A = |\gamma|/d_0 + |\delta|/d_1 + |\epsilon|/d_a`,
:math:`M_B = \sum_p |b_p|/d_p`. The ordinary-point induction of
:mod:`heundisk.core.majorants` then proves :math:`|y_m| \le K (m+1)^s R^{-m}` for every m, and
its tail bounds for the value and the derivative at :math:`|x| \le \eta R` are added to the
radii. Every constant is an upper bound evaluated in balls; nothing is estimated.

**Far out.** There :math:`M_B R^2 \approx R \sum_p |b_p|` grows like R although B decays like
:math:`z^{-2}`, and the order where the induction closes grows like :math:`\sqrt R` (4.7e6
terms a step at |c| = 1e12). Since :math:`\sum_p b_p = 0` (B has no :math:`1/z` term at
infinity), :math:`B = \sum_{p \ne p_0} b_p (p - p_0) / ((z-p)(z-p_0))` for the nearest singular
point :math:`p_0`; the coefficient of :math:`x^k` in :math:`1/((c-p+x)(c-p_0+x))` is at most
:math:`(k+1) d_p^{-1} d_{p_0}^{-1} R^{-k} \le \tfrac43 d_p^{-1} d_{p_0}^{-1} (2R/3)^{-k}`
(:math:`\max_k (k+1)(2/3)^k = 4/3`). With R replaced by 2R/3 (A's bound holds there a fortiori)
this :math:`M_B R^2` stays bounded; it is used where it is 4 times smaller than the other one and
the step stays within half of 2R/3. Then the order per step is bounded, and as the steps are a
fixed fraction of R the cost grows like log|z| (times the working precision, which the loss of
about log2|z| bits far out raises).

**Steps.** The rounding errors of a ball recurrence propagate like the recurrence in absolute
values, which grows like :math:`u_*^{-n}`, :math:`\sum_{k \ge 1} |P_{2,k}| u_*^k = |P_{2,0}|`
(about R/4 when the three singular points are equally far): the step is
h = min(R/2, 0.45 u_*), so that the series and its rounding errors both decay (as in
:mod:`heundisk.taylor`). Steps are therefore sized by the distance to the nearest singular point:
a target next to z = 1 is approached geometrically, a target at |z| = 50 is reached in a few
dozen steps of growing length.

**Paths.** Every centre lies exactly on a leg of the path (a dyadic fraction of the leg), so
the continuation follows the given polygon exactly. A leg that passes close to a singular point
p (closer than a quarter of the distance of its ends to p) is replaced by two legs through a
point on the same side of p (:func:`plan_leg`); this does not change the result, since the
triangle it sweeps is checked, exactly, to contain no singular point (the homotopy).
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass, field
from fractions import Fraction

from flint import acb, acb_poly, arb

from ..core.balls import working_precision
from ..core.majorants import (
    majorant_constant,
    tail_bounds,
    terms_for,
)
from ..errors import ParameterError, PrecisionLossError
from .equation import Exact, HeunEquation
from .series import error_ball, maclaurin_radius, maclaurin_values

__all__ = ["Continuation", "meets_cut", "on_segment", "plan_leg", "step_size"]

_BOUND_PREC = 64
# the far form of B: (k+1) R^-k <= C (R/λ)^-k with λ = 3/2 and C = max_k (k+1) λ^-k = 4/3
_FAR_SHRINK = arb(2) / 3
_FAR_CONSTANT = arb(4) / 3
_FAR_ETA = arb(1) / 2
_ZERO = Exact(Fraction(0))
_ONE = Exact(Fraction(1))
State = tuple[acb, acb]


def _cross(u: Exact, v: Exact) -> Fraction:
    """Im(conj(u) v): positive when v points to the left of u."""
    return u.re * v.im - u.im * v.re


def _float_orientations(p: Exact, a: Exact, b: Exact, c: Exact) -> list[float] | None:
    """The three orientations in floats, or None where one is too small to trust its sign.

    Each float product carries a relative error of a few units of 2^-53 of the largest
    coordinate product; a margin of 2^-30 of that scale leaves the sign certain.
    """
    P, A, B, C = complex(p), complex(a), complex(b), complex(c)
    out = []
    scale = max(abs(P), abs(A), abs(B), abs(C)) ** 2
    for u, v, w in ((A, B, P), (B, C, P), (C, A, P)):
        d, e = v - u, w - u
        o = d.real * e.imag - d.imag * e.real
        if not abs(o) > 2.0**-30 * scale:
            return None
        out.append(o)
    return out


def in_triangle(p: Exact, a: Exact, b: Exact, c: Exact) -> bool:
    """Whether p lies in the closed triangle abc (decided exactly; degenerate ones included).

    Floats decide when every orientation is far from 0 relative to the rounding; otherwise
    exact rational arithmetic.
    """
    fo = _float_orientations(p, a, b, c)
    if fo is not None:
        return all(o > 0 for o in fo) or all(o < 0 for o in fo)
    o1, o2, o3 = _cross(b - a, p - a), _cross(c - b, p - b), _cross(a - c, p - c)
    if (o1 >= 0 and o2 >= 0 and o3 >= 0) or (o1 <= 0 and o2 <= 0 and o3 <= 0):
        if o1 == 0 and o2 == 0 and o3 == 0:  # collinear: p on the hull of the three points?
            xs = sorted(x.re for x in (a, b, c))
            ys = sorted(x.im for x in (a, b, c))
            return xs[0] <= p.re <= xs[2] and ys[0] <= p.im <= ys[2]
        return True
    return False


def on_segment(p: Exact, s: Exact, e: Exact) -> bool:
    """Whether p lies on the closed segment [s, e] (exactly)."""
    d = e - s
    if _cross(d, p - s) != 0:
        return False
    t = (p - s) * d.conj()
    return 0 <= t.re <= d.abs2()


def meets_cut(eq: HeunEquation, s: Exact, e: Exact) -> bool:
    """Whether the closed segment [s, e] meets a cut of Hℓ, [1, ∞) or a·[1, ∞) (exactly).

    Off the cuts the plane is star-shaped about 0, so a polygon from 0 that never meets them
    carries the principal Hℓ (:func:`heundisk.heun.function.heung_path` uses this to pass
    through 0, where Hℓ is analytic).

    Examples
    --------
    >>> eq = HeunEquation.read(2, 1, 1, 1, "1/2", 1)
    >>> h = Exact(Fraction(1, 2))
    >>> meets_cut(eq, Exact(Fraction(3, 2), Fraction(1)), Exact(Fraction(3, 2), Fraction(-1)))
    True
    >>> meets_cut(eq, Exact(h.re, Fraction(1)), Exact(h.re, Fraction(-1)))
    False
    """
    d = e - s
    for p in (_ONE, eq.a):
        pp = p.abs2()
        c = _cross(d, p)
        if c == 0:  # the leg is parallel to the ray's line
            if _cross(s, p) == 0 and max(_dot(s, p), _dot(e, p)) >= pp:
                return True
            continue
        u = _cross(p, s) / c  # s + u d lies on the line through 0 and p
        if 0 <= u <= 1 and _dot(s + d.scale(u), p) >= pp:
            return True
    return False


def _dot(u: Exact, v: Exact) -> Fraction:
    return u.re * v.re + u.im * v.im


def _dyadic(x: float) -> Fraction:
    return Fraction(x)


def plan_leg(eq: HeunEquation, s: Exact, e: Exact, depth: int = 4) -> list[Exact]:
    """Waypoints after s that reach e by legs homotopic to [s, e] avoiding 1 and a, ending in e.

    A leg passing a singular point p at less than a quarter of min(|s - p|, |e - p|) goes
    through v = p + D n instead (n the unit normal from p towards the leg, D half that
    minimum), provided the closed triangle (s, v, e) holds neither 1 nor a (checked exactly).

    Examples
    --------
    >>> eq = HeunEquation.read(2, 1, 1, 1, 1, 1)
    >>> s, e = Exact(Fraction(1, 2)), Exact(Fraction(3, 2), Fraction(1, 10**12))
    >>> [complex(round(complex(v).real, 6), round(complex(v).imag, 6)) for v in plan_leg(eq, s, e)]
    [(1+0.25j), (1.5+0j)]
    """
    if _clearly_clear(eq, s, e):
        return [e]
    d = e - s
    if d.abs2() == 0:
        return [e]
    best = None
    for p in (_ONE, eq.a):
        if on_segment(p, s, e):
            raise ParameterError(
                "path", f"a leg from {s} to {e}", "legs that avoid the singular points 1 and a"
            )
        t = (p - s) * d.conj()
        if not 0 < t.re < d.abs2():
            continue
        cr = _cross(d, p - s)
        dist2 = cr * cr / d.abs2()
        m2 = min((s - p).abs2(), (e - p).abs2())
        if dist2 * 16 < m2 and (best is None or dist2 / m2 < best[0]):
            best = (dist2 / m2, p, cr, m2)
    if best is None or depth == 0:
        return [e]
    _, p, cr, m2 = best
    L = math.sqrt(float(d.abs2()))
    sign = -1.0 if cr > 0 else 1.0  # the left normal i d points to p's side when cr > 0
    nx, ny = sign * -float(d.im) / L, sign * float(d.re) / L
    D = 0.5 * math.sqrt(float(m2))
    dist = math.sqrt(float(cr * cr / d.abs2()))
    for _ in range(6):
        v = Exact(p.re + _dyadic(D * nx), p.im + _dyadic(D * ny))
        ok = _cross(d, v - s) * cr < 0 and not any(in_triangle(x, s, v, e) for x in (_ONE, eq.a))
        if ok:
            return plan_leg(eq, s, v, depth - 1) + plan_leg(eq, v, e, depth - 1)
        D = dist + (D - dist) / 2
    return [e]


def _clearly_clear(eq: HeunEquation, s: Exact, e: Exact) -> bool:
    """Whether floats show that no singular point is near the leg [s, e] (else: decide exactly).

    Near means within half the detour threshold of :func:`plan_leg` (a quarter of the distance
    to the ends), so the rounding of the floats (relative 2^-50 here) cannot change the answer.
    """
    S, E = complex(s), complex(e)
    D = E - S
    L2 = abs(D) ** 2
    if not L2 > 0:
        return False
    for p in (1.0, complex(eq.a)):
        w = (p - S) * D.conjugate()
        t = w.real / L2
        m = min(abs(S - p), abs(E - p))
        if 0 < t < 1 and abs(w.imag) / math.sqrt(L2) < 0.5 * m:
            return False
        if m < 1e-9 * max(1.0, abs(S), abs(E)):
            return False
    return True


def _distances2(eq: HeunEquation, c: Exact) -> list[Fraction]:
    return [(c - p).abs2() for p in eq.singular_points]


def step_size(eq: HeunEquation, c: Exact) -> tuple[float, float]:
    """(R, h): the distance to the nearest singular point and the planned step at c (floats).

    Examples
    --------
    >>> eq = HeunEquation.read(2, 1, 1, 1, 1, 1)
    >>> R, h = step_size(eq, Exact(Fraction(1, 2)))
    >>> R, round(h, 3)
    (0.5, 0.173)
    """
    cf = complex(c)
    d = [abs(cf - complex(p)) for p in eq.singular_points]
    if min(d) < 1e-6 * max(1.0, abs(cf)):  # near a singular point: the float c is not enough
        d = [math.sqrt(float(x)) for x in _distances2(eq, c)]
    R = min(d)
    # |P_{2,k}|: p2(c) = c (c-1)(c-a), p2'(c), p2''(c)/2 = 3c - (1 + a), exactly then rounded
    af = complex(eq.a)
    p1 = abs((cf - 1) * (cf - af) + cf * (cf - af) + cf * (cf - 1))
    p2 = abs(3 * cf - 1 - af)  # for planning only: float rounding is harmless here
    p0 = d[0] * d[1] * d[2]
    lo, hi = 0.0, R
    for _ in range(60):
        u = 0.5 * (lo + hi)
        if (p1 + (p2 + u) * u) * u < p0:
            lo = u
        else:
            hi = u
    return R, min(0.5 * R, 0.45 * lo)


@dataclass
class _Residues:
    """Upper bounds of |γ|, |δ|, |ε| and of |b_0|, |b_1|, |b_a| (low precision)."""

    A: tuple[arb, arb, arb]
    B: tuple[arb, arb, arb]
    far: tuple[tuple[arb, arb, arb], ...] = ()

    @classmethod
    def of(cls, eq: HeunEquation) -> _Residues:
        with working_precision(_BOUND_PREC):
            p = eq.balls()
            a, q, ab = p["a"], p["q"], p["ab"]
            A = tuple(arb(abs(p[k]).upper()) for k in ("gamma", "delta", "epsilon"))
            B = (q / a, (q - ab) / (1 - a), (q - ab * a) / (a * (a - 1)))
            pts = (acb(0), acb(1), a)
            # |b_p| |p - p0| for each reference point p0 (the far form of B, module docstring)
            far = tuple(
                tuple(arb(abs(B[i] * (pts[i] - pts[j])).upper()) for i in range(3))
                for j in range(3)
            )
            return cls(
                A,  # type: ignore[arg-type]
                tuple(arb(abs(b).upper()) for b in B),  # type: ignore[arg-type]
                far,  # type: ignore[arg-type]
            )


def _local_polys(p: dict[str, acb], c: acb) -> tuple[list[acb], list[acb], list[acb]]:
    """Taylor coefficients at c of p2, p1, p0 (module docstring of :mod:`.equation`)."""
    a, ga, de, ep, ab, q = p["a"], p["gamma"], p["delta"], p["epsilon"], p["ab"], p["q"]
    onea = 1 + a
    c2 = c * c
    P2 = [c * (c - 1) * (c - a), 3 * c2 - 2 * onea * c + a, 3 * c - onea, acb(1)]
    s2 = ga + de + ep
    s1 = ga * onea + de * a + ep
    P1 = [s2 * c2 - s1 * c + ga * a, 2 * s2 * c - s1, s2]
    P0 = [ab * c - q, ab]
    return P2, P1, P0


def _induction_start(MAR: arb, MBR2: arb) -> tuple[int, int]:
    """(n0, s): an order where the ordinary-point induction closes, and its exponent.

    n0 is taken a few times MAR + sqrt(MBR2), where the exponent is within a few units of
    its least value; s is solved for in floats and then checked (and raised) in balls by the
    condition of :mod:`heundisk.core.majorants`.
    """
    ma, mb = float(MAR.upper()), float(MBR2.upper())
    n0 = max(4, math.ceil(4 * ma + 2 * math.sqrt(mb)) + 4)
    rhs = (n0 - ma - mb / (n0 + 1)) / (n0 + 1)
    s = max(0, math.ceil((ma + mb / (n0 + 1)) / rhs) - 2)
    with working_precision(_BOUND_PREC):
        while True:
            lhs = MAR * (arb(1) / (s + 2) + arb(1) / (n0 + 1)) + MBR2 / (n0 + 1) * (
                arb(1) / (s + 1) + arb(1) / (n0 + 1)
            )
            if lhs <= arb(n0) / (n0 + 1):
                return n0, s
            s += 1
            if s > 100 * (n0 + 10):
                raise PrecisionLossError("the majorant induction does not close")


class _Coefficients:
    """The Taylor coefficients y_0, y_1, ... at one centre, extended on demand."""

    def __init__(self, polys: tuple[list[acb], list[acb], list[acb]], y0: acb, y1: acb):
        P2, P1, P0 = polys
        self.P2, self.P1, self.P0 = P2, P1, P0
        self.inv = 1 / P2[0]
        self.y = [y0, y1]

    def extend(self, count: int) -> list[acb]:
        y, (_, a1, a2, a3), (b0, b1, b2), (c0, c1) = self.y, self.P2, self.P1, self.P0
        zero = acb(0)
        while len(y) < count:
            n = len(y) - 2
            ym1 = y[n - 1] if n >= 1 else zero
            t = y[n + 1] * ((n + 1) * (a1 * n + b0))
            t += y[n] * (a2 * (n * (n - 1)) + b1 * n + c0)
            if n >= 1:
                t += ym1 * (a3 * ((n - 1) * (n - 2)) + b2 * (n - 1) + c1)
            y.append(-t * self.inv / ((n + 2) * (n + 1)))
        return y[:count]


@dataclass
class Continuation:
    """Continue Hℓ (or another solution) along paths at `bits` bits, caching principal states.

    ``states`` keeps every centre visited with its state and the polygon it was reached by;
    a state is *principal* when each fan triangle (0, v_i, v_{i+1}) of that polygon holds
    neither 1 nor a, so the polygon is homotopic to [0, c] in the plane minus the singular
    points (Hℓ is analytic at 0, which may be crossed freely).
    """

    eq: HeunEquation
    bits: int
    params: dict[str, acb] = field(default_factory=dict)
    cache: list[tuple[Exact, State, complex]] = field(default_factory=list)

    def __post_init__(self) -> None:
        self.params = self.eq.balls()
        self.res = _Residues.of(self.eq)
        self.real = self.eq.is_real
        self.expansions = 0
        self._poles = [p.ball() for p in self.eq.singular_points]
        self._where: list[complex] = []

    # -- one expansion -------------------------------------------------------------------
    def expand(self, c: Exact, y: State, xs: Sequence[Exact]) -> list[State]:
        """The state (w, w') at c + x for every x, from the state y at c (proven tails)."""
        return self.expand_many(c, [y], xs)[0]

    def expand_many(self, c: Exact, ys: Sequence[State], xs: Sequence[Exact]) -> list[list[State]]:
        """:meth:`expand` for several initial states at one centre (the bounds shared)."""
        with working_precision(_BOUND_PREC):
            reach = arb(0)
            for x in xs:
                # abs of the correctly rounded complex(x): a few ulps, well inside the factor
                reach = reach.max(arb(abs(complex(x)) * (1 + 2.0**-40)))
        xbs = [x.ball() for x in xs]
        on_axis = self.real and c.is_real
        out = []
        for coeffs, tv, td in self.series(c, ys, reach):
            poly = acb_poly(coeffs)
            dpoly = poly.derivative()
            ev, ed = error_ball(tv, on_axis), error_ball(td, on_axis)
            out.append([(poly(x) + ev, dpoly(x) + ed) for x in xbs])
        return out

    def series(self, c: Exact, ys: Sequence[State], reach: arb) -> list[tuple[list[acb], arb, arb]]:
        """For each state y at c: Taylor coefficients y_0..y_N and the proven tails tv, td.

        |Σ_{m>N} y_m x^m| ≤ tv and |Σ_{m>N} m y_m x^(m−1)| ≤ td at every |x| ≤ `reach`
        (an upper bound, below the distance to the nearest singular point); N is raised until
        both are below 2^-bits of the state's scale.
        """
        self.expansions += len(ys)
        cb = c.ball()
        with working_precision(_BOUND_PREC):
            # |c - p| from the balls of c and p (they contain the exact numbers)
            d = [arb(abs(cb - pb).lower()) for pb in self._poles]
            R = d[0].min(d[1]).min(d[2])
            if not R > 0:
                raise PrecisionLossError("a continuation step reached a singular point")
            MA = sum((self.res.A[i] / d[i] for i in range(3)), arb(0))
            MAR = MA * R
            MBR2 = sum((self.res.B[i] * R * R / d[i] for i in range(3)), arb(0))
            # far from the singular points M_B R^2 grows like R, and with it the order where
            # the induction closes; the far form of B (module docstring) keeps it bounded
            j = min(range(3), key=lambda i: float(d[i].mid()))
            Rf = R * _FAR_SHRINK
            MBf = sum((self.res.far[j][i] / (d[i] * d[j]) for i in range(3) if i != j), arb(0))
            MBR2f = _FAR_CONSTANT * MBf * Rf * Rf
            if reach < Rf * _FAR_ETA and MBR2f * 4 < MBR2:
                R, MAR, MBR2 = Rf, MA * Rf, MBR2f
            MAR, MBR2 = arb(MAR.upper()), arb(MBR2.upper())
            eta = arb((reach / R).upper())
            h = float(reach.mid())
        if not eta < 1:
            raise PrecisionLossError("a continuation step reaches beyond the nearest singularity")
        polys = _local_polys(self.params, cb)
        # the induction starts at a low order n0, where the balls are still narrow (their
        # radii grow like u*^-m, faster than R^-m): K over y_0..y_n0 bounds every later y_m
        n0, s = _induction_start(MAR, MBR2)
        out = []
        for y in ys:
            with working_precision(_BOUND_PREC):
                scale = arb(abs(y[0]).upper()).max(arb(abs(y[1]).upper()) * reach)
                tol = arb((scale * arb(2) ** -self.bits).upper())
            coeffs = _Coefficients(polys, y[0], y[1])
            K = majorant_constant(coeffs.extend(n0 + 1), R, s)
            N = max(n0, terms_for(self.bits, float(eta.mid()), s) if h > 0 else 2)
            for _ in range(60):
                tv, td = tail_bounds(K, s, N, eta, R)
                with working_precision(_BOUND_PREC):
                    if tv <= tol and td * reach <= tol:
                        break
                N = int(N * 1.15) + 8
            else:
                raise PrecisionLossError("the Taylor tail of a continuation step was not bounded")
            out.append((coeffs.extend(N + 1), tv, td))
        return out

    def transfer(self, c: Exact, x: Exact) -> tuple[acb, acb, acb, acb]:
        """The transfer matrix [[u, v], [u', v']] from c to c + x, with proven tails.

        u and v are the solutions with (u, u') = (1, 0) and (v, v') = (0, 1) at c.
        """
        ((u,), (v,)) = self.expand_many(c, [(acb(1), acb(0)), (acb(0), acb(1))], [x])
        return u[0], v[0], u[1], v[1]

    def along_leg(self, s: Exact, y: State, e: Exact, trail: list[Exact], principal: bool) -> State:
        """The state at e from the state y at s, by steps exactly on the segment [s, e].

        The steps' transfer matrices are multiplied first and applied to y once per leg: the
        radii of a state carried step by step would grow by the wrapping effect of balls at
        every step, those of the product only by the rounding and tails of each factor.
        """
        d = e - s
        L = math.sqrt(float(d.abs2()))
        if step_size(self.eq, s)[1] >= L:  # one step: the state itself, one series
            (y,) = self.expand(s, y, [d])
            return y
        t = Fraction(0)
        c = s
        m00, m01, m10, m11 = acb(1), acb(0), acb(0), acb(1)
        # the polygon 0, trail..., s is principal if its fan triangles are free of 1 and a;
        # then each centre c on the leg needs only the last triangle (0, s, c) checked
        principal = principal and self._fan_ok(trail)
        while True:
            _R, h = step_size(self.eq, c)
            remaining = float(1 - t) * L  # exact difference: t may be within 1e-30 of 1
            last = remaining <= h
            if last:
                nxt, t_next = e, Fraction(1)
            else:
                t_next = t + Fraction(h / L)  # exact: a float sum would stall near t = 1
                if t_next <= t:
                    raise PrecisionLossError("the continuation steps became too small to progress")
                nxt = s + d.scale(t_next)
            a00, a01, a10, a11 = self.transfer(c, nxt - c)
            m00, m01, m10, m11 = (
                a00 * m00 + a01 * m10,
                a00 * m01 + a01 * m11,
                a10 * m00 + a11 * m10,
                a10 * m01 + a11 * m11,
            )
            state = (m00 * y[0] + m01 * y[1], m10 * y[0] + m11 * y[1])
            if last:
                return state
            c, t = nxt, t_next
            if principal and not any(in_triangle(p, _ZERO, s, c) for p in (_ONE, self.eq.a)):
                self._remember(c, state)

    def _remember(self, c: Exact, state: State) -> None:
        """Cache a principal state, unless c's denominators are long.

        (A chain of cached starts would make the exact geometry ever slower.)
        """
        if c.re.denominator.bit_length() + c.im.denominator.bit_length() < 600:
            self.cache.append((c, state, complex(c)))
            self._where.append(complex(c))

    def _fan_ok(self, poly: list[Exact]) -> bool:
        """Each fan triangle (0, v_i, v_{i+1}) of the polygon 0, v_1, ..., free of 1 and a."""
        pts = [_ZERO, *poly]
        for i in range(1, len(pts) - 1):
            for p in (_ONE, self.eq.a):
                if in_triangle(p, _ZERO, pts[i], pts[i + 1]):
                    return False
        return True

    def from_origin(self, waypoints: list[Exact], principal: bool) -> State:
        """Hℓ and Hℓ' at the last waypoint, continued from 0 through the waypoints."""
        first = waypoints[0]
        rho0 = maclaurin_radius(self.eq)
        n1 = math.sqrt(float(first.abs2()))
        if n1 <= rho0:
            (y,) = maclaurin_values(self.eq, [first.ball()], self.bits, self.params)
            start, rest = first, waypoints[1:]
        else:
            start = first.scale(Fraction(rho0 / n1))
            (y,) = maclaurin_values(self.eq, [start.ball()], self.bits, self.params)
            rest = waypoints
        trail = [start]
        c = start
        for w in rest:
            y = self.along_leg(c, y, w, trail, principal)
            trail.append(w)
            c = w
        return y

    def principal(self, z: Exact) -> State:
        """(Hℓ, Hℓ') at z on the principal branch: continuation along [0, z] (with detours)."""
        if z.abs2() == 0:
            return acb(1), self.params["q"] / (self.params["a"] * self.params["gamma"])
        start = self._cached_start(z)
        if start is not None:
            c, y, legs = start
            for w in legs:
                y = self.along_leg(c, y, w, [], False)
                c = w
        else:
            y = self.from_origin(plan_leg(self.eq, _ZERO, z), principal=True)
        self._remember(z, y)  # principal by construction: a start for the next targets
        return y

    def _cached_start(self, z: Exact) -> tuple[Exact, State, list[Exact]] | None:
        """A cached principal state near z from which a checked path reaches z."""
        if not self.cache:
            return None
        import numpy as np

        zf = complex(z)
        n0 = abs(zf)
        dist = np.abs(np.asarray(self._where) - zf)
        k = min(3, len(dist))
        near = np.argpartition(dist, k - 1)[:k]
        for i in sorted(near.tolist(), key=lambda j: dist[j]):
            c, y, cf = self.cache[i]
            if abs(cf - zf) >= n0:
                return None  # starting afresh from 0 is no longer than this
            try:
                legs = plan_leg(self.eq, c, z)
            except ParameterError:  # the leg from c to z would cross 1 or a
                continue
            if self._fan_ok([c, *legs]):
                return c, y, legs
        return None
