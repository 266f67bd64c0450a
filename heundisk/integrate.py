r"""Direct integration of the (b, v0) system (17)–(18), in θ.

The paper's (17)–(18) are solved explicitly for db/dθ and dv0/dθ; the right-hand side is
generated from the symbolic derivation (:mod:`heundisk.equations.codegen`), never typed by hand.
The system is linear, :math:`(b, v_0)' = M(\theta)\,(b, v_0)`, and its only singular points on
the real line are the zeros of sin θ (the determinant of (17)–(18) is :math:`\tfrac14 D \sin^2
\theta`).

Two integrators, both independent of the 2F1 forms and of the analytic continuation of (24):

* arbitrary precision — :func:`evaluate`, a Taylor method in ball arithmetic
  (:mod:`heundisk.taylor`) with a **proven** bound on the truncation error (a majorant of the
  system's coefficients from their partial fractions, see :mod:`heundisk.taylor`), read off
  the nearest expansion centre at every tilt (dense output), so every returned digit is proven
  (guarantee :data:`GUARANTEE`). It integrates the system in the variable t = tan(θ/2), in
  which :math:`M\,d\theta/dt = 2M/(1+t^2)` is rational with poles only at t = 0, ±i
  (:func:`rational_system` builds it exactly from the generated right-hand side);
* float64 — :func:`evaluate_float64`, scipy's ``solve_ivp`` (DOP853 at rtol 3e-14), forward and
  backward from θ0; the values at the tilts asked for come from ``t_eval``, which scipy fills by
  interpolating its dense output between steps (they are not points where a step ended);
  estimated, not proven.

The canonical solutions b1 and b2 are defined by their behaviour at the singular point θ = 0;
:func:`seed` starts them at :data:`SEED_T` (t = 1/8, θ ≈ 0.2487) from their Frobenius series
in t at θ = 0 with its proven tail bound (:mod:`heundisk.frobenius.series`: the local theory of
(21) itself), not from another method's values.

Integrating towards θ = 0 the logarithmic mode grows like θ⁻² relative to the regular one, so
a relative error at the start is amplified by up to (θ0/θ)² (θ⁻³ in db/dθ); :func:`evaluate`
adds that many guard digits, and the balls see the actual amplification.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass
from fractions import Fraction
from functools import lru_cache

import mpmath
import numpy as np

from .core.balls import arb_from_fraction, mpf_from_fraction, mpf_prec, round_midpoints
from .core.numbers import check_dps
from .errors import ParameterError, PrecisionLossError
from .parameters import Disk
from .tilt import THETA_MIN_ODE, Domain, parse_theta, theta_ball

__all__ = [
    "ATTEMPTS",
    "GUARANTEE",
    "SEED_T",
    "THETA_MIN",
    "SeedPoint",
    "enclose",
    "evaluate",
    "evaluate_float64",
    "rational_system",
    "seed",
    "seed_point",
]

GUARANTEE = "proven"
"""What :func:`evaluate` guarantees: every digit it returns is enclosed by a proven ball."""

SEED_T = Fraction(1, 8)
"""t = tan(θs/2) of the point where b1 and b2 start (from their Frobenius series at θ = 0)."""

ATTEMPTS = 5
"""Working precisions :func:`evaluate` tries before it raises (the guard digits double)."""

THETA_MIN = THETA_MIN_ODE
"""Smallest tilt (and θ0) the ODE path accepts (:data:`heundisk.tilt.THETA_MIN_ODE`)."""

_DOMAIN = Domain(THETA_MIN, True)


class _Rat:
    """A rational function num/den over Q (fmpq_poly), in lowest terms.

    For reading the generated right-hand side as a rational function of t:
    sin θ = 2t/(1+t²), cos θ = (1−t²)/(1+t²).
    """

    def __init__(self, num, den=None):
        from flint import fmpq_poly

        num = num if isinstance(num, fmpq_poly) else fmpq_poly([num])
        den = fmpq_poly([1]) if den is None else den
        g = num.gcd(den)
        if g.degree() != 0:
            num, den = num // g, den // g
        lead = den.coeffs()[-1]
        self.num, self.den = num / lead, den / lead

    @staticmethod
    def _of(x) -> _Rat:
        return x if isinstance(x, _Rat) else _Rat(_fmpq(x))

    def __add__(self, o):
        o = _Rat._of(o)
        return _Rat(self.num * o.den + o.num * self.den, self.den * o.den)

    __radd__ = __add__

    def __neg__(self):
        return _Rat(-self.num, self.den)

    def __sub__(self, o):
        return self + (-_Rat._of(o))

    def __rsub__(self, o):
        return _Rat._of(o) - self

    def __mul__(self, o):
        o = _Rat._of(o)
        return _Rat(self.num * o.num, self.den * o.den)

    __rmul__ = __mul__

    def __truediv__(self, o):
        o = _Rat._of(o)
        return _Rat(self.num * o.den, self.den * o.num)

    def __rtruediv__(self, o):
        return _Rat._of(o) / self

    def __pow__(self, n: int):
        out = _Rat(_fmpq(1))
        for _ in range(n):
            out = out * self
        return out


def _fmpq(x):
    from flint import fmpq

    if isinstance(x, Fraction):
        return fmpq(x.numerator, x.denominator)
    return fmpq(x)


class _HalfAngle:
    """θ = 2 atan(t) for the generated functions, which only call ``theta.sin()``/``.cos()``."""

    def __init__(self, t):
        self.t = t

    def sin(self):
        return 2 * self.t / (1 + self.t * self.t)

    def cos(self):
        return (1 - self.t * self.t) / (1 + self.t * self.t)


class _Angle:
    """A tilt ball whose sine and cosine are computed once (the generated functions call both)."""

    def __init__(self, theta):
        self._sc = theta.sin_cos()

    def sin(self):
        return self._sc[0]

    def cos(self):
        return self._sc[1]


@lru_cache(maxsize=32)
def rational_system(alpha: Fraction, beta: Fraction, e: Fraction):
    r"""The system (17)–(18) in t = tan(θ/2): d(b, v0)/dt = (P(t)/Q(t)) (b, v0), exactly.

    Read from the generated right-hand side (:func:`heundisk.equations._numeric.theta_rhs_arb`)
    evaluated on rational functions of t, times dθ/dt = 2/(1+t²).

    Examples
    --------
    The denominator is t (1 + t²)² (poles at θ = 0 and t = ±i only):

    >>> sysm = rational_system(Fraction(1, 4), Fraction(1, 2), Fraction(0))
    >>> sysm.a, sysm.b
    (1, 2)
    """
    from flint import fmpq_poly

    from .equations._numeric import theta_rhs_arb
    from .taylor import RationalSystem

    t = _Rat(fmpq_poly([0, 1]))
    th = _HalfAngle(t)
    a, b, e_ = (_Rat(_fmpq(x)) for x in (alpha, beta, e))
    dtheta = 2 / (1 + t * t)
    c0 = theta_rhs_arb(th, 1, 0, a, b, e_)
    c1 = theta_rhs_arb(th, 0, 1, a, b, e_)
    entries = [[c0[0] * dtheta, c1[0] * dtheta], [c0[1] * dtheta, c1[1] * dtheta]]
    Q = fmpq_poly([1])
    for row in entries:
        for x in row:
            Q = Q * x.den // Q.gcd(x.den)
    P = tuple(tuple(x.num * (Q // x.den) for x in row) for row in entries)
    return RationalSystem(P, Q)


def _params_arb(disk: Disk):

    return tuple(arb_from_fraction(q) for q in (disk.alpha, disk.beta, disk.e))


@dataclass(frozen=True)
class SeedPoint:
    """The start of b1 or b2: θs = 2 atan(t) (t exact), state from the Frobenius series.

    Returned by :func:`seed` as its θ; :func:`evaluate` given a SeedPoint as ``theta0``
    recomputes the state at every working precision it tries (ignoring ``b0``, ``v00``).
    """

    solution: str
    t: Fraction = SEED_T

    def __str__(self) -> str:
        return f"2*atan({self.t})"

    def theta(self, dps: int) -> mpmath.mpf:
        """θs as an mpf at `dps` digits."""
        with mpmath.workdps(dps):
            return 2 * mpmath.atan(mpf_from_fraction(self.t))


def _seed_balls(disk: Disk, point: SeedPoint, bits: int):
    """(b, v0) at the seed point as balls, from the Frobenius series of (24) at t = 0."""
    from flint import arb

    from .equations._numeric import v0_from_db_arb
    from .frobenius.series import frobenius_centre

    t = arb_from_fraction(point.t)
    centre = frobenius_centre(
        arb_from_fraction(disk.gamma), arb_from_fraction(disk.delta), t, bits + 10
    )
    p, q = (arb(1), arb(0)) if point.solution == "regular" else (arb(0), arb(1))
    b, db_dt = centre.evaluate(t, p, q)
    db = db_dt * (1 + t * t) / 2
    return b, v0_from_db_arb(_HalfAngle(t), b, db, *_params_arb(disk))


def _check_low(value: object, name: str) -> mpmath.mpf:
    """The tilt at 20 digits, refused (first, before any work) below :data:`THETA_MIN`."""
    _DOMAIN.check([(value, name)], False, "ode")
    return parse_theta(value, 20, name)


def _lowest(thetas: Sequence[object]) -> mpmath.mpf:
    """The smallest tilt at 20 digits, every tilt validated (refused below THETA_MIN).

    Exact binary tilts (mpf) are checked through the smallest and the largest alone: the domain
    is an interval. Any failure is reported as the tilt-by-tilt check reports it (the first
    offending tilt). A ball (flint.arb) counts by its midpoint, unchecked: the front end that
    made it has checked the exact tilt against the bound (a ball of the tilt 1e-20 reaches a
    little below 1e-20).
    """
    import flint

    from .core.balls import arb_to_mpf

    with mpmath.workdps(20):
        low = [+arb_to_mpf(t.mid()) for t in thetas if isinstance(t, flint.arb)]
    rest = [t for t in thetas if not isinstance(t, flint.arb)]
    exact = [t for t in rest if isinstance(t, mpmath.mpf) and mpmath.isfinite(t)]
    if rest and len(exact) == len(rest):
        with mpmath.workdps(20):
            lo, hi = min(exact), max(exact)
            try:
                _check_low(hi, "theta")
                return min([_check_low(lo, "theta"), *low])
            except ParameterError:
                pass
    return min([_check_low(t, "theta") for t in rest] + low)


def _integrate(
    disk: Disk,
    thetas: Sequence[object],
    theta0: object,
    b0: object,
    v00: object,
    dps: int,
    initial_digits: int | None,
    requested: int | None,
    slope: bool,
    certify: bool = True,
) -> tuple[list, list, list]:
    """Balls of b, db/dθ (if `slope`, else an empty list) and v0, each certified to `dps` digits.

    The working precision is raised (:data:`ATTEMPTS` tries) until every ball certifies; at the
    last try a ball that holds 0 and is below 10^-dps of the size of the state there is a zero
    (an exact 0). Then PrecisionLossError. With ``certify=False`` the first try is returned.
    """
    import flint

    from .core.balls import bits_for, certifies, working_precision
    from .equations._numeric import theta_rhs_arb
    from .taylor import taylor_solve

    lowest = _lowest(thetas)
    with mpmath.workdps(20):
        start = theta0.theta(20) if isinstance(theta0, SeedPoint) else _check_low(theta0, "theta0")
        # an error at theta0 grows towards 0 like (theta0/theta)^3 in db/dtheta (b2' ~ theta^-3
        # against b1' ~ theta^0 or theta); one more power as margin
        growth = float(4 * mpmath.log10(start / lowest)) if lowest < start else 0.0
    # towards π/2 nothing grows like that: those targets need the guard digits alone
    extra_up = 5
    extra = math.ceil(growth) + extra_up
    system = rational_system(disk.alpha, disk.beta, disk.e)
    work = dps
    for attempt in range(ATTEMPTS):
        work = dps + extra
        bits = bits_for(work)
        with working_precision(bits + 10), mpmath.workdps(work):
            thb = [theta_ball(t, checked=True) for t in thetas]
            targets = [(x / 2).tan() for x in thb]
            if isinstance(theta0, SeedPoint):
                x0 = arb_from_fraction(theta0.t)
                y0 = list(_seed_balls(disk, theta0, bits + 10))
            else:
                x0 = (theta_ball(theta0, "theta0") / 2).tan()
                y0 = [_ball(b0, "b0", initial_digits), _ball(v00, "v00", initial_digits)]
            ys = taylor_solve(system, x0, y0, targets, (bits_for(dps + extra_up) + 4, bits + 4))
            a, bt, e = _params_arb(disk)
            size = max(1, (a + bt + e + 1) ** 2 / (bt * e**2 + 4 * a * (bt + 1)))
            bs, dbs, vs, ok = [], [], [], True
            for x, (b, v) in zip(thb, ys, strict=True):
                db = None
                if slope:
                    # db/dθ = m_b b + m_v v; where the two cancel exactly (at a state's own θ0
                    # with a zero slope) the ball only ever shrinks around 0: a zero of db/dθ
                    angle = _Angle(x)
                    m_b = theta_rhs_arb(angle, 1, 0, a, bt, e)[0]
                    m_v = theta_rhs_arb(angle, 0, 1, a, bt, e)[0]
                    db = m_b * b + m_v * v
                    # the size of the terms inside m_b, m_v (they are ratios of polynomials in
                    # α, β, e of this size over D tan θ, D sin θ), for an exact zero of db/dθ
                    # that comes out of cancelling terms as a ball around 0 at every precision
                    scale = ((abs(b) + abs(v)) * size / angle.sin()).upper()
                    if db.contains(0) and db.rad() <= scale * flint.arb(10) ** -(work - 5):
                        db = flint.arb(0)
                if attempt == ATTEMPTS - 1:
                    # last try: a ball that still holds 0 and is below 10^-dps of the size of
                    # the state there is a zero (a root of b or v0 on the grid, to all digits)
                    zsize = abs(b) + abs(v) + (abs(db) if db is not None else 0)
                    zsize = zsize.upper() * flint.arb(10) ** -dps
                    b, v = (_zero_if_below(z, zsize) for z in (b, v))
                ok = ok and certifies(b, dps) and certifies(v, dps)
                if db is not None:
                    ok = ok and certifies(db, dps)
                    dbs.append(db)
                bs.append(b)
                vs.append(v)
        if ok or not certify:
            return bs, dbs, vs
        extra, extra_up = extra * 2 + 10, extra_up * 2 + 10
    asked = dps if requested is None else requested
    raise PrecisionLossError(
        f"the ode method could not prove the {asked} digits asked for in b, db/dθ and v0 "
        f"(working precision raised to {work} digits; a zero of b, db/dθ or v0 on the grid?)"
    )


def evaluate(
    disk: Disk,
    thetas: Sequence[object],
    theta0: object,
    b0: object,
    v00: object,
    *,
    dps: int = 30,
    initial_digits: int | None = None,
    requested: int | None = None,
) -> tuple[list[mpmath.mpf], list[mpmath.mpf], list[mpmath.mpf]]:
    r"""b, db/dθ and v0 at every tilt, from b(θ0) = b0, v0(θ0) = v00, every digit proven.

    Parameters
    ----------
    disk : Disk
    thetas : sequence of str, number or mpf
        Tilts in [1e-20, π/2], on either side of `theta0`; each is enclosed in a ball from its
        exact expression (``"pi/6"`` is π/6, not its rounding).
    theta0 : str, number, mpf or SeedPoint
        Where the state is given; a :class:`SeedPoint` (from :func:`seed`) means b1 or b2.
    b0, v00 : number, str, Fraction, mpf or flint.arb
        Precession rate b = dφ/dt and rolling rate v0 = dψ/dt at `theta0`, taken as exact (an
        arb as the enclosure it is).
    dps : int
        Digits wanted; every returned digit is proven by the balls (else raises).
    initial_digits : int, optional
        If the state is itself a computed value correct to this many digits, its error enters the
        balls, so that its amplification (towards θ = 0 the logarithmic mode grows like θ⁻² in b
        and θ⁻³ in db/dθ) is seen rather than assumed.
    requested : int, optional
        The digits the user asked for, when `dps` includes a caller's guard digits: the error
        message then speaks of those.

    Returns
    -------
    (list of mpf, list of mpf, list of mpf)
        b, db/dθ (from the right-hand side at the computed (b, v0)) and v0, integrated together,
        each rounded once to `dps` digits.

    Raises
    ------
    ParameterError
        For a tilt below :data:`THETA_MIN` (checked before anything is computed).
    PrecisionLossError
        If the balls stay wider than 10^-dps relative after raising the precision
        :data:`ATTEMPTS` − 1 times (by 15, 45, 105, 225 guard digits: enough for a value
        10^-100 of the size of its terms, as b is next to one of its zeros).

    Examples
    --------
    Integrate forward from 0.4 to 1.2, then back from the state reached: b0 = 1 comes back.

    >>> disk = Disk.euler_toy()
    >>> (b1,), _, (v1,) = evaluate(disk, ["1.2"], "0.4", 1, "0.5", dps=30)
    >>> (b0,), _, (v0,) = evaluate(disk, ["0.4"], "1.2", b1, v1, dps=30)
    >>> abs(b0 - 1) < mpmath.mpf(10) ** -28, abs(v0 - mpmath.mpf("0.5")) < mpmath.mpf(10) ** -28
    (True, True)
    """
    check_dps(dps)
    if not thetas:
        return [], [], []
    bs, dbs, vs = _integrate(
        disk, thetas, theta0, b0, v00, dps, initial_digits, requested, slope=True
    )
    prec = mpf_prec(dps)
    b_out, db_out, v_out = (round_midpoints(col, prec) for col in (bs, dbs, vs))
    return b_out, db_out, v_out


def enclose(
    disk: Disk,
    thetas: Sequence[object],
    theta0: object,
    b0: object,
    v00: object,
    *,
    dps: int = 30,
    initial_digits: int | None = None,
    certify: bool = True,
) -> tuple[list, list]:
    """Balls of b and v0 at every tilt (as :func:`evaluate`, without db/dθ and the rounding).

    Each ball is certified to `dps` digits or is an exact 0 (a value that vanishes to all
    digits at the last working precision tried, as in :func:`evaluate`). For a caller that
    works in balls (the ode method, whose front end forms db/dθ itself from b and v0).

    A tilt may also be a ball (flint.arb) that contains the true tilt: its values are then
    enclosed over the whole ball (the series is evaluated on the ball of t = tan(θ/2), with
    its proven tail at the ball's farthest point), so a caller need not enclose the rounding
    of its tilts itself. Such a ball is as wide as the tilt's makes it at any precision:
    with ``certify=False`` the balls of one working precision (`dps` plus guard digits) are
    returned as they are, for a caller that checks every value itself and asks again.

    Examples
    --------
    >>> (b,), (v,) = enclose(Disk.euler_toy(), [mpmath.mpf("1.25")], "0.4", 1, "0.5", dps=30)
    >>> ref, _, _ = evaluate(Disk.euler_toy(), ["1.25"], "0.4", 1, "0.5", dps=40)
    >>> from heundisk.core.balls import arb_from_mpf
    >>> b.overlaps(arb_from_mpf(ref[0])), b.rad() < abs(b) * 1e-30
    (True, True)
    """
    check_dps(dps)
    if not thetas:
        return [], []
    bs, _, vs = _integrate(
        disk, thetas, theta0, b0, v00, dps, initial_digits, None, slope=False, certify=certify
    )
    return bs, vs


def _ball(x: object, name: str, digits: int | None):
    """x as an arb: exact for numbers and strings, with a relative radius 10^-digits if given."""
    import flint

    from .core.balls import arb_from_number, widen_relative

    if isinstance(x, flint.arb):
        return x
    try:
        z = arb_from_number(x)
    except ParameterError as exc:
        raise ParameterError(name, exc.value, exc.allowed) from None
    return widen_relative(z, digits)


def _zero_if_below(z, size):
    import flint

    return flint.arb(0) if z.contains(0) and z.rad() <= size else z


def evaluate_float64(
    disk: Disk,
    thetas: np.ndarray,
    theta0: float,
    b0: float,
    v00: float,
    *,
    rtol: float = 3e-14,
) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """b, db/dθ and v0 at every tilt by scipy's DOP853, forward and backward from θ0 (estimated).

    The values at `thetas` come through ``t_eval``: scipy interpolates them from its dense
    output (DOP853's 7th-order interpolant) between the steps it takes; they are not values
    at actual steps. The error is estimated by the tolerance, not proven.

    Parameters
    ----------
    disk : Disk
    thetas : array of float
        Tilts in (0, π/2].
    theta0, b0, v00 : float
        The state: tilt, precession rate, rolling rate.
    rtol : float
        Relative tolerance of the steps (the absolute one is ``rtol * 1e-6 * |state|``); the
        default is close to the smallest DOP853 accepts (100 machine epsilons). Towards θ = 0
        the error of b1 grows like (θ0/θ)²: about 1e-12 at θ = θ0/20.

    Returns
    -------
    (ndarray, ndarray, ndarray)

    Examples
    --------
    >>> th = np.array([0.3, 0.9, 1.5])
    >>> b, db, v0 = evaluate_float64(Disk.thin(), th, 0.9, 1.0, 0.5)
    >>> float(b[1]), float(v0[1])
    (1.0, 0.5)
    """
    from scipy.integrate import solve_ivp

    from .equations._numeric import theta_rhs_np

    th = np.asarray(thetas, dtype=float)
    if th.ndim != 1 or not np.all(np.isfinite(th)) or np.any(th <= 0) or np.any(th > np.pi / 2):
        raise ParameterError("thetas", "array", "finite tilts in 0 < theta <= pi/2")
    if not 0 < theta0 <= np.pi / 2:
        raise ParameterError("theta0", theta0, "0 < theta <= pi/2")
    for name, x in (("b0", b0), ("v00", v00)):
        if not (np.isfinite(x) and abs(x) < 1e300):
            raise ParameterError(name, x, "a finite float of magnitude below 1e300")
    a, bt, e = (float(q) for q in (disk.alpha, disk.beta, disk.e))

    def rhs(x, y):
        return np.asarray(theta_rhs_np(x, y[0], y[1], a, bt, e))

    out = np.empty((2, th.size))
    scale = max(abs(b0), abs(v00), 1e-300)
    for mask, end in ((th >= theta0, np.pi / 2), (th < theta0, float(th.min(initial=theta0)))):
        if not mask.any():
            continue
        order = np.argsort(th[mask]) if end > theta0 else np.argsort(-th[mask])
        pts = th[mask][order]
        if end == theta0:
            vals = np.repeat([[b0], [v00]], pts.size, axis=1)
        else:
            sol = solve_ivp(
                rhs,
                (theta0, end),
                [b0, v00],
                method="DOP853",
                t_eval=pts,
                rtol=rtol,
                atol=rtol * 1e-6 * scale,
            )
            if not sol.success:
                raise PrecisionLossError(f"solve_ivp failed: {sol.message}")
            vals = sol.y
        idx = np.flatnonzero(mask)[order]
        out[:, idx] = vals
    b, v0 = out
    db = np.asarray(theta_rhs_np(th, b, v0, a, bt, e)[0])
    return b, db, v0


def seed(
    disk: Disk, solution: str, *, dps: int, down_to: object | None = None
) -> tuple[SeedPoint, object, object, int]:
    """Initial state (θs, b, v0, digits) of b1 or b2 at θs = 2 atan(1/8), from the ODE itself.

    b1 and b2 are defined by their behaviour at the singular point θ = 0 of (21); the state is
    their Frobenius series in t = tan(θ/2) at t = 0 (the recurrence of (24)) summed at t = 1/8
    with its proven tail bound (:func:`heundisk.frobenius.series.frobenius_centre`), and v0
    from the linear relation (17). No value of another method enters.

    The θ returned is a :class:`SeedPoint`: :func:`evaluate` recomputes the state from it at
    whatever working precision it needs. b and v0 are returned as balls (flint.arb) at `dps`
    digits for inspection; ``digits`` is `dps`.

    Raises
    ------
    ParameterError
        If `solution` is unknown, or `down_to` is below :data:`THETA_MIN` (at once, before any
        work is done).

    Examples
    --------
    >>> th, b, v0, digits = seed(Disk.thin(), "regular", dps=20)
    >>> mpmath.nstr(th.theta(20), 10), str(th)
    ('0.2487099891', '2*atan(1/8)')
    >>> from heundisk.frobenius import regular_solution
    >>> ref, _ = regular_solution(Disk.thin(), th.theta(40), dps=30)
    >>> b.contains(ref)
    True
    """
    from .core.balls import bits_for, working_precision

    point = seed_point(solution, dps=dps, down_to=down_to)
    with working_precision(bits_for(dps) + 10):
        b, v0 = _seed_balls(disk, point, bits_for(dps) + 10)
    return point, b, v0, dps


def seed_point(solution: str, *, dps: int, down_to: object | None = None) -> SeedPoint:
    """The start of b1 or b2 as :func:`seed` validates it, without computing the state there.

    :func:`evaluate` and :func:`enclose` given the :class:`SeedPoint` compute the state from the
    Frobenius series at their own working precision; this is for a caller that needs nothing
    else (the ode method).

    Raises
    ------
    ParameterError
        As :func:`seed`.

    Examples
    --------
    >>> str(seed_point("log", dps=20))
    '2*atan(1/8)'
    """
    if solution not in ("regular", "log"):
        raise ParameterError("solution", repr(solution), "'regular' or 'log'")
    check_dps(dps)
    if down_to is not None:
        _check_low(down_to, "theta")
    return SeedPoint(solution)
