r"""Turning points of the tilt: the roots of E − U(θ) that bracket θ0, and the kind of motion.

The tilt moves where :math:`E - U(\theta) \ge 0`. Starting from θ0 the search walks away on
each side on a grid that is geometric in the distance to θ0 (from 10⁻¹² min(1, θ0) to the end
of the domain, 10⁻⁸ or θ0/2 below, two nodes per octave, all in one batched evaluation; below
θ0 = 10⁻⁸ at 4 log10(2/θ0) more digits, the terms of U growing like θ⁻⁴ against E − U with a
centrifugal barrier) and stops at the first node where
E − U is negative by more than its error bound (b and v0 come certified from
:func:`heundisk.solve`; the rounding of U computed from them is bounded by an *estimate*,
10^(3-work) times the size of the terms of E and U). Such a sign change shows a root in the
bracket; that it is the only one is *checked* (on the grid), not proven. The root is then
refined by Newton's method on E − U with U' = −Jθ̈ (safeguarded by bisection), the precision
doubling with each step, to ``digits`` digits. The quadratures need about twice the digits
of their result (an endpoint error ε changes them by about √ε), see
:mod:`heundisk.motion.quadrature`.

A nearly steady state (θ̇0 = 0, U'(θ0) small: a steady state rounded, or a huge rolling rate whose
gyroscopic stiffness makes U'' large) has its other turning point closer to θ0 than the
scan's first node: it is placed from U'/U'' at θ0 (θ0 − 2U'/U''), its bracket certified at
2 log10(1/amplitude) more digits, and the roots carry log10(θ0/amplitude) more digits, so that
the amplitude itself has ``digits`` digits (the period tends to 2π/ω of the steady motion).

Kinds (:data:`KINDS`):

``nutation``
    two simple roots θ_min < θ_max: θ is periodic;
``steady``
    θ̇0 = 0 and U'(θ0) = 0 to the requested digits: θ stays at θ0;
``reaches_upright``
    no root above θ0 before θ = π/2: for a thick disk (e > 0) the second rim touches the table
    there (the end of the model); the motion stops at that event;
``falls_flat``
    no root below θ0: the axis reaches the vertical (θ → 0), the disk lies on its face (for a
    planar disk followed through the upright, also θ → π).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import mpmath

from ..errors import MotionKindError, PrecisionLossError
from .potential import EffectivePotential, read_theta0

__all__ = ["KINDS", "TurningPoints", "turning_points", "upper_limit"]

KINDS = ("nutation", "steady", "reaches_upright", "falls_flat")

_SCAN_DPS = 25
_NEAREST = 12  # the scan starts 10^-12 from θ0
_LOWEST = mpmath.mpf(10) ** -8  # the scan's lowest tilt (θ0/2 below it)


@dataclass
class TurningPoints:
    """Result of :func:`turning_points`: the kind and the roots (None where there is none).

    ``theta_min``/``theta_max`` are correct to ``digits`` digits (checked by the size of the
    last Newton step); where a side has no root, the motion reaches ``theta_end`` on that side.
    """

    kind: str
    theta0: mpmath.mpf
    theta_min: mpmath.mpf | None
    theta_max: mpmath.mpf | None
    energy: mpmath.mpf
    digits: int
    theta_end: mpmath.mpf | None = None

    @property
    def upward(self) -> bool:
        """Whether the end of the model that the motion reaches is the upper one (θ_end > 0).

        Decided by the end itself, not by comparing it with θ0: a start at the end (θ0 = π/2)
        may still first move away from it.
        """
        return self.theta_end is not None and self.theta_end != 0

    def bounds(self) -> tuple[mpmath.mpf, mpmath.mpf]:
        """(θ_min, θ_max) of a nutation or a steady motion; MotionKindError for the other kinds."""
        if self.theta_min is None or self.theta_max is None:
            raise MotionKindError(f"a motion of kind {self.kind!r} has no two turning points")
        return self.theta_min, self.theta_max


def upper_limit(pot: EffectivePotential, dps: int) -> mpmath.mpf:
    """The upper end of the tilt: π/2 for a thick disk (the second rim touches down there).

    A planar disk (e = 0) is regular at π/2 and its wobble goes through the upright, as far as
    :func:`heundisk.solve` follows it (solve takes a planar disk's tilts in (0, π)): π minus
    10⁻⁸.
    """
    with mpmath.workdps(dps):
        if pot.disk.e == 0:
            return mpmath.pi - mpmath.mpf(10) ** -8
        return mpmath.pi / 2


def _scale(E, U, b, v, disk_size) -> mpmath.mpf:
    return abs(E) + abs(U) + (1 + b * b + v * v) * disk_size


def _scan_nodes(theta0, lo, hi) -> tuple[list, list]:
    """Tilts above and below θ0, geometric in the distance to θ0, in walking order.

    The nearest at 10^-12 of θ0 (relative below θ0 = 1: a tiny tilt is resolved as well).
    """
    up: list = []
    down: list = []
    for side, end in ((up, hi), (down, lo)):
        span = abs(end - theta0)
        if span <= 0:
            continue
        d = mpmath.mpf(10) ** -_NEAREST * min(1, abs(theta0))
        while d < span:
            for f in (1, mpmath.mpf(3) / 2):
                x = theta0 + (d * f if end > theta0 else -d * f)
                if (x - theta0) * (end - x) > 0:
                    side.append(x)
            d *= 2
        side.append(end)
    return up, down


def turning_points(pot: EffectivePotential, *, digits: int) -> TurningPoints:
    """Find and classify the turning points of the tilt of one state.

    Parameters
    ----------
    pot : EffectivePotential
    digits : int
        Digits wanted in the roots (callers ask for about twice the digits of their result).

    Returns
    -------
    TurningPoints

    Raises
    ------
    PrecisionLossError
        If Newton's method does not converge (a double root: the motion approaches a steady
        motion asymptotically and the period is infinite), or the scan finds no certified sign.

    Examples
    --------
    >>> from heundisk import Disk
    >>> from heundisk import InitialState
    >>> state = InitialState("1.0", "-1/3", "-2", theta_dot0="-0.3")
    >>> pot = EffectivePotential(Disk.euler_toy(), state)
    >>> tp = turning_points(pot, digits=30)
    >>> tp.kind, tp.theta_min < 1 < tp.theta_max
    ('nutation', True)
    """
    work = _SCAN_DPS
    with mpmath.workdps(work):
        theta0 = read_theta0(pot.state.theta0, work, pot.disk)
    if theta0 < _LOWEST:
        # below 10^-8 the scan goes down to θ0/2 (further down: the barrier's walk), and the
        # terms of U grow like θ^-4 against E - U (see _barrier_bracket): 4 log10(1/θ) digits
        work += 4 * math.ceil(-float(mpmath.log10(theta0 / 2)))
    with mpmath.workdps(work):
        theta0 = read_theta0(pot.state.theta0, work, pot.disk)
        E = pot.energy(work)
        a, bt, e, _ = pot.constants(work)
        size = 2 + a + bt + e * e
        lo = min(_LOWEST, theta0 / 2)
        hi = upper_limit(pot, work)
        up, down = _scan_nodes(theta0, lo, hi)
    s = pot.sample([theta0, *up, *down], work)
    tol = mpmath.mpf(10) ** (3 - work)

    def sign(i):
        F = E - s.U[i]
        err = tol * _scale(E, s.U[i], s.b[i], s.v0[i], size)
        return 0 if abs(F) <= err else (1 if F > 0 else -1)

    td0 = pot.theta_dot0
    dU0 = s.dU[0]
    with mpmath.workdps(work):
        small_slope = abs(dU0) <= tol * _scale(E, s.U[0], s.b[0], s.v0[0], size)
    if td0 == 0 and small_slope:
        return _steady(pot, digits)

    brackets: dict[str, tuple | None] = {}
    last: dict[str, object] = {}
    for name, nodes, offset in (("up", up, 1), ("down", down, 1 + len(up))):
        prev = theta0 if td0 != 0 else None  # F(θ0) > 0 exactly when θ̇0 ≠ 0
        found = None
        for j, x in enumerate(nodes):
            sg = sign(offset + j)
            if sg > 0:
                prev = x
            elif sg < 0:
                found = (prev, x)
                break
        brackets[name] = found
        last[name] = prev
    extra = 0  # digits the roots need beyond `digits` (a tiny amplitude)
    if td0 == 0:
        # θ0 is a root itself, exactly: the upper one where U rises (the motion goes down)
        brackets["up" if dU0 > 0 else "down"] = (theta0, theta0)
        falling = "down" if dU0 > 0 else "up"
        br = brackets[falling]
        if br is not None and br[0] is None:
            # E - U < 0 already at the scan's first node: a nearly steady state, whose other
            # turning point lies closer to θ0 than 10^-12
            a, c, extra = _small_nutation(pot, size)
            brackets[falling] = (a, c)
    if brackets["down"] is None and last["down"] is not None and pot.barrier(20) != 0:
        # b has a part q b2 ~ 4q/θ²: a centrifugal barrier below the scan's 10^-8
        brackets["down"] = _barrier_bracket(pot, E, last["down"], size)

    roots: dict[str, mpmath.mpf | None] = {}
    for name, br in brackets.items():
        if br is None:
            roots[name] = None
        elif br[0] == br[1]:
            roots[name] = br[0]
        else:
            if br[0] is None:
                raise PrecisionLossError("no certified positive value of E - U next to theta0")
            roots[name] = _refine(pot, E, br[0], br[1], digits + extra, extra)
    digits += extra
    with mpmath.workdps(digits):
        # θ0 itself, where it is a root, at the full precision (not the scan's)
        theta0 = read_theta0(pot.state.theta0, digits, pot.disk)
        for name in roots:
            br = brackets[name]
            if br is not None and br[0] == br[1]:
                roots[name] = theta0
        E_hi = pot.energy(digits)
        tmin = roots["down"]
        tmax = roots["up"]
        if tmin is not None and tmax is not None:
            return TurningPoints("nutation", +theta0, +tmin, +tmax, E_hi, digits)
        top = upper_limit(pot, digits)
        # the upper end is the upright (π/2) for a thick disk; for a planar disk followed
        # through it, the other face (θ → π): the disk falls flat there
        up_kind = "reaches_upright" if top <= mpmath.pi / 2 else "falls_flat"
        if tmax is None and tmin is not None:
            return TurningPoints(up_kind, +theta0, +tmin, None, E_hi, digits, top)
        if tmin is None and tmax is not None:
            return TurningPoints("falls_flat", +theta0, None, +tmax, E_hi, digits, mpmath.mpf(0))
        kind = up_kind if td0 > 0 else "falls_flat"
        end = top if td0 > 0 else mpmath.mpf(0)
        return TurningPoints(kind, +theta0, None, None, E_hi, digits, end)


def _barrier_bracket(pot: EffectivePotential, E, start, size) -> tuple:
    """A bracket (a, c), F(a) > 0 > F(c), of the turning point below `start` (F(start) > 0).

    With q ≠ 0 the terms of U grow like b² ~ θ⁻⁴ while E − U is of size θ⁻² at most: the sign
    at θ is taken at 25 + 4 log10(1/θ) digits. The walk goes down a decade at a time (a batch
    of 8 per solve call) to 10^-1000 at most (θ_min is about |q|/√E).
    """
    prev = start
    k = 0
    while k < 1000:
        with mpmath.workdps(30):
            xs = [start * mpmath.mpf(10) ** -(k + j) for j in range(1, 9)]
            work = _SCAN_DPS + 4 * math.ceil(-float(mpmath.log10(xs[-1])))
        s = pot.sample(xs, work)
        with mpmath.workdps(work):
            E_w = pot.energy(work)
            tol = mpmath.mpf(10) ** (3 - work)
            for i, x in enumerate(xs):
                F = E_w - s.U[i]
                if abs(F) <= tol * _scale(E_w, s.U[i], s.b[i], s.v0[i], size):
                    continue
                if F > 0:
                    prev = x
                else:
                    return (prev, x)
        k += 8
    raise PrecisionLossError("no turning point above 10^-1000 below the centrifugal barrier")


def _small_nutation(pot: EffectivePotential, size) -> tuple:
    r"""A bracket (a, c), F(a) > 0 > F(c), of the turning point next to θ0 of a tiny nutation.

    θ̇0 = 0 and θ0 is the upper root on the side where U falls; the other root is, to first
    order, at :math:`\theta_0 + d` with :math:`d = -2U'(\theta_0)/U''(\theta_0)` (U'' from
    U' at θ0 ± 10⁻⁸, an estimate that only places the bracket). E − U is of size U''d² there
    while the terms of U are of size 1: the signs at θ0 + d/2 (≈ U''d²/8 > 0) and θ0 + 2d
    (≈ −U''d² < 0) are taken at 25 + 2 log10(1/|d|) digits. Returns (a, c, extra), extra the
    digits the roots need beyond the relative `digits` asked (log10 |θ0/d|, so that the
    amplitude itself has them).

    Raises PrecisionLossError where U'' ≤ 0 or a sign is not certified.
    """
    work = _SCAN_DPS + 10
    with mpmath.workdps(work):
        th0 = read_theta0(pot.state.theta0, work, pot.disk)
        delta = mpmath.mpf(10) ** -8 * max(1, abs(th0))
        s = pot.sample([pot.state.theta0, th0 - delta, th0 + delta], work)
        curv = (s.dU[2] - s.dU[1]) / (2 * delta)
        if curv <= 0 or s.dU[0] == 0:
            raise PrecisionLossError("no certified positive value of E - U next to theta0")
        d = -2 * s.dU[0] / curv
        digits_d = math.ceil(-float(mpmath.log10(abs(d))))
    work = _SCAN_DPS + 2 * max(digits_d, 0) + 5
    with mpmath.workdps(work):
        th0 = read_theta0(pot.state.theta0, work, pot.disk)
        xs = [th0 + d / 2, th0 + 2 * d]
        s = pot.sample(xs, work)
        E = pot.energy(work)
        tol = mpmath.mpf(10) ** (3 - work)
        F = [E - U for U in s.U]
        err = [tol * _scale(E, s.U[i], s.b[i], s.v0[i], size) for i in range(2)]
        if not (F[0] > err[0] and F[1] < -err[1]):
            raise PrecisionLossError(
                "no certified positive value of E - U next to theta0 (a nearly steady state: "
                f"the other turning point, about {mpmath.nstr(d, 3)} away, is not resolved at "
                f"{work} digits)"
            )
    extra = max(0, math.ceil(float(mpmath.log10(abs(th0) / abs(d)))))
    return xs[0], xs[1], extra


def _steady(pot: EffectivePotential, digits: int) -> TurningPoints:
    with mpmath.workdps(digits):
        theta0 = read_theta0(pot.state.theta0, digits, pot.disk)
        return TurningPoints("steady", theta0, theta0, theta0, pot.energy(digits), digits)


def _refine(pot: EffectivePotential, E, a, c, digits: int, extra: int = 0) -> mpmath.mpf:
    """The root of E − U in the bracket (a, c) (F(a) > 0 > F(c)), to `digits` digits.

    Newton's method, a bisection step whenever it would leave the bracket; at each precision
    until the step is below 10^-(prec-8) relative, then at twice the precision (each time from
    the scan's certified bracket: the signs that shrank it at the lower precision may be noise).
    `extra` digits are added to every evaluation (a root within 10^-extra of θ0, where E − U
    is of size 10^-extra times its slope near the root).
    """
    prec = _SCAN_DPS
    with mpmath.workdps(prec):
        x = (a + c) / 2
    bracket = (a, c)  # certified by the scan
    while True:
        # signs near the root are noise at the previous precision: start from the scan's bracket
        a, c = bracket
        for _ in range(80):
            with mpmath.workdps(prec + 10 + extra):
                s = pot.sample([x], prec + 10 + extra)
                F, dF = pot.energy(prec + 10 + extra) - s.U[0], -s.dU[0]
                if F > 0:
                    a = x
                else:
                    c = x
                new = x - F / dF if dF != 0 else (a + c) / 2
                if not (new - a) * (c - new) >= 0:
                    new = (a + c) / 2
                rel = abs(new - x) / abs(x)
                x = new
            if rel < mpmath.mpf(10) ** -(prec - 8):
                break
        else:
            raise PrecisionLossError(
                "Newton's method did not converge to a turning point (a double root: the "
                "motion approaches a steady motion asymptotically and its period is infinite)"
            )
        if prec >= digits + 8:
            with mpmath.workdps(digits):
                return +x
        prec = min(2 * prec, digits + 10)
