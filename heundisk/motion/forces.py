r"""The contact force along the motion: the normal force N and the friction the rolling needs.

N and the horizontal force :math:`F_h = F_u u + F_n n` come from
:mod:`heundisk.equations.forces` (Newton's law for the centre of mass, checked against Euler's
law for the angular momentum). The rolling model holds while N ≥ 0; the table must supply a
friction coefficient of at least :math:`|F_h|/N`. Over a nutation both are smooth periodic
functions of the phase u of :mod:`heundisk.motion.quadrature`; :func:`extremes` finds the
minimum of N and the maximum of :math:`|F_h|/N` on their interpolants.

Zero policy (as in :func:`heundisk.solve`): a force extreme that vanishes to within 10^-dps of
the size of the contact force (max |F| = max √(N² + |F_h|²) over the part of the motion computed)
is reported as an exact 0, not as rounding noise; :func:`floor` and :func:`floor_ratio` apply it.
"""

from __future__ import annotations

import mpmath

from .potential import EffectivePotential
from .series import Periodic, ifft

__all__ = ["contact_forces", "extremes", "extremum_along", "floor", "floor_ratio", "path_size"]


def floor(value, scale, dps: int):
    """`value`, or an exact 0 where ``|value| <= 10^-dps * |scale|`` (the zero policy).

    Examples
    --------
    >>> floor(mpmath.mpf("1e-40"), 2, 30) == 0, floor(mpmath.mpf("1e-20"), 2, 16) == 0
    (True, True)
    >>> floor(mpmath.mpf("1e-20"), 2, 30) == mpmath.mpf("1e-20")
    True
    """
    if value is None:
        return None
    if abs(value) <= mpmath.mpf(10) ** -dps * abs(scale):
        return mpmath.mpf(0)
    return value


def floor_ratio(ratio, dps: int):
    """The friction ratio r = |F_h|/N, or an exact 0 where |F_h| <= 10^-dps |F| at its maximum.

    With N > 0, |F| = N √(1 + r²), so the test needs only r.

    Examples
    --------
    >>> floor_ratio(mpmath.mpf("4.3e-82"), 30) == 0, floor_ratio(mpmath.mpf("0.03"), 30) > 0
    (True, True)
    """
    if ratio is None:
        return None
    return floor(ratio, mpmath.sqrt(1 + ratio * ratio), dps)


def contact_forces(pot: EffectivePotential, theta, theta_dot, b, v0, work: int) -> tuple:
    """(N, F_u, F_n) in units of M g at one state (dimensionless rates), at `work` digits.

    Examples
    --------
    >>> from heundisk import Disk
    >>> from heundisk import InitialState

    At rest upright the table carries the weight and no friction is needed:

    >>> pot = EffectivePotential(Disk.thin(), InitialState("pi/2", 0, 0, theta_dot0=0))
    >>> with mpmath.workdps(20):
    ...     N, fu, fn = contact_forces(pot, mpmath.pi / 2, 0, 0, 0, 20)
    >>> mpmath.nstr(N, 10), abs(fu) + abs(fn) < 1e-18
    ('1.0', True)
    """
    from ..equations._numeric_forces import friction_force_mp, normal_force_mp

    with mpmath.workdps(work):
        a, bt, e, _ = pot.constants(work)
        N = normal_force_mp(theta, theta_dot, b, v0, a, bt, e)
        fu, fn = friction_force_mp(theta, theta_dot, b, v0, a, bt, e)
        return N, fu, fn


def path_size(pot: EffectivePotential, pieces, work: int):
    """max |F| = max √(N² + F_u² + F_n²) over the sampled states of ``(sign, states)`` pieces.

    The size the zero policy measures a force extreme along a path against (:func:`floor`).
    """
    with mpmath.workdps(work):
        return max(
            mpmath.sqrt(sum(x * x for x in contact_forces(pot, th, td, b, v, work)))
            for _, states in pieces
            for th, td, b, v in states
        )


def _fine_grid(series: Periodic, factor: int) -> list:
    """Values of the interpolant on a grid `factor` times finer (zero-padded inverse FFT)."""
    K = series.K
    n = factor * 2 * (K + 1)
    Y = [mpmath.mpc(0)] * n
    for k in range(-K, K + 1):
        Y[k % n] = series.c[k + K] * n
    return [z.real for z in ifft(Y)]


def extremes(series: dict, dps: int) -> tuple:
    """min N(u) and max |F_h|/N over the period, from the interpolants ``N, Fu, Fn``.

    The best point of a grid 8 times finer than the nodes, then the secant method on the
    analytic derivative of the interpolant. The ratio is None where N ≤ 0 somewhere (the model
    does not hold there). *Estimated*: as accurate as the interpolants. Both are an exact 0
    where they vanish to within 10^-dps of max |F| over the period (:func:`floor`,
    :func:`floor_ratio`).
    """
    sN, sFu, sFn = series["N"], series["Fu"], series["Fn"]
    N8, Fu8, Fn8 = (_fine_grid(sr, 8) for sr in (sN, sFu, sFn))
    size = max(mpmath.sqrt(a * a + b * b + c * c) for a, b, c in zip(N8, Fu8, Fn8, strict=True))
    step = 2 * mpmath.pi / len(N8)
    j = min(range(len(N8)), key=N8.__getitem__)
    u = _secant(lambda u: sN.derivative(u).real, j * step, step)
    nmin = floor(min(sN.value(u).real, N8[j]), size, dps)
    if nmin <= 0:
        return nmin, None
    if (
        max(a * a + b * b for a, b in zip(Fu8, Fn8, strict=True))
        <= (mpmath.mpf(10) ** -dps * size) ** 2
    ):
        # no friction to within dps digits of the force: the secant method would chase noise
        return nmin, mpmath.mpf(0)

    def ratio(u):
        return mpmath.sqrt(sFu.value(u).real ** 2 + sFn.value(u).real ** 2) / sN.value(u).real

    def dratio(u):
        fu, fn, N = sFu.value(u).real, sFn.value(u).real, sN.value(u).real
        dfu, dfn, dN = (sr.derivative(u).real for sr in (sFu, sFn, sN))
        F = mpmath.sqrt(fu * fu + fn * fn)
        return (fu * dfu + fn * dfn) / (F * N) - F * dN / (N * N)

    r8 = [mpmath.sqrt(a * a + b * b) / c for a, b, c in zip(Fu8, Fn8, N8, strict=True)]
    j = max(range(len(r8)), key=r8.__getitem__)
    u = _secant(dratio, j * step, step)
    return nmin, floor_ratio(max(ratio(u), r8[j]), dps)


def _secant(df, u, width):
    """A zero of the derivative `df` near u (secant iteration kept within ±width)."""
    try:
        r = mpmath.findroot(df, (u - width / 4, u + width / 4), solver="secant")
    except (ValueError, ZeroDivisionError):
        return u
    return r if abs(r - u) <= width else u


def extremum_along(f, pieces, state, dps: int, direction: int) -> list:
    """The extreme value of f(state) on each monotone piece of a path in θ (*estimated*).

    Parameters
    ----------
    f : callable
        ``f((θ, θ̇, b, v0)) -> mpf``.
    pieces : list of (sign, states)
        Each piece's direction of travel and sampled states sorted by θ.
    state : callable
        ``state(θ, sign) -> (θ, θ̇, b, v0)``, a new state on the path (one solve call).
    dps : int
        Digits wanted: golden-section search until the bracket is below 10^-(dps/2 + 2)
        (the value is then good to about dps digits, the function being flat there).
    direction : {1, -1}
        Maximum or minimum.

    Returns
    -------
    list of mpf
        One extreme value per piece.
    """
    out = []
    ratio = (mpmath.sqrt(5) - 1) / 2
    tol = mpmath.mpf(10) ** -(dps // 2 + 2)
    for sign, states in pieces:
        vals = [direction * f(st) for st in states]
        j = max(range(len(vals)), key=vals.__getitem__)
        if j in (0, len(vals) - 1):  # at an end of the piece (its nodes crowd the ends)
            out.append(direction * vals[j])
            continue
        a, b = states[j - 1][0], states[j + 1][0]
        c, d = b - ratio * (b - a), a + ratio * (b - a)
        fc, fd = direction * f(state(c, sign)), direction * f(state(d, sign))
        while b - a > tol * (1 + abs(a)):
            if fc > fd:
                b, d, fd = d, c, fc
                c = b - ratio * (b - a)
                fc = direction * f(state(c, sign))
            else:
                a, c, fc = c, d, fd
                d = a + ratio * (b - a)
                fd = direction * f(state(d, sign))
        out.append(direction * max(fc, fd, vals[j]))
    return out
