r"""The rosette of the contact path over many nutations: its centre, radius and drift.

The contact point moves by :math:`\dot x = -v_0\,e^{i\varphi}` (x = x1 + i x2, φ counted
counterclockwise from the x1 axis: a steady motion with b > 0 runs counterclockwise round its
circle). Over one period T the tilt, b and v0 repeat while φ advances by Δφ, so
:math:`\dot x(t + T) = \rho\,\dot x(t)` with :math:`\rho = e^{i\Delta\varphi}`: every period
is the previous one turned by Δφ about the point where it starts. With x(0) = 0 and D = x(T)
(the contact displacement of one period), for t = nT + τ, 0 ≤ τ < T,

.. math::

    x(t) = D\,(1 + \rho + \dots + \rho^{n-1}) + \rho^n x(\tau).

*Off resonance* (ρ ≠ 1, Δφ ∉ 2πZ) put :math:`c = D/(1 - \rho)`; then

.. math::

    x(t) - c = \rho^n\,(x(\tau) - c),

so :math:`|x(t) - c| = |x(\tau) - c|`: the whole path stays in the annulus about c that one
period sweeps, for all time, and its mean velocity :math:`\lim x(t)/t` is 0. The points
x(kT) lie on the circle of centre c through the start, radius :math:`|c| = |D|/(2|\sin(\Delta
\varphi/2)|)`, each turned by Δφ from the previous one; the path closes after q periods when
Δφ/2π = p/q is rational (p/q in lowest terms, q > 1) and fills the annulus densely when it is
irrational. *At resonance* (ρ = 1) :math:`x(t) = nD + x(\tau)`: the rosette drifts with mean
velocity D/T (unbounded unless D = 0). Near resonance |c| grows like 1/|Δφ − 2πk|: over times
short compared with 2π/|Δφ − 2πk| periods the path looks like a drift with velocity D/T.

Resonance is decided to the digits asked: Δφ with :math:`|\Delta\varphi - 2\pi k| \le
10^{-\mathrm{dps}}|\Delta\varphi|` for the nearest integer k (this includes the exact 0 of the
zero policy, Δφ = 0 being reported only below 10^-dps of ∮|b| dt) counts as resonant. Elsewhere
the centre is conditioned by :math:`|\Delta\varphi|/|1 - \rho|` (relative error of c per
relative error of Δφ), which :meth:`~heundisk.motion.Motion.summary` covers by recomputing the
quadratures at more digits when needed.
"""

from __future__ import annotations

from dataclasses import dataclass

import mpmath

__all__ = ["Rosette", "rosette"]


@dataclass(frozen=True)
class Rosette:
    """The long-time picture of the contact path of a nutation (lengths in r, times as T).

    Attributes
    ----------
    resonant : bool
        Δφ ∈ 2πZ to the digits asked.
    centre : mpmath.mpc or None
        c = D/(1 − e^{iΔφ}), the centre the rosette turns about (None at resonance).
    radius : mpmath.mpf or None
        |c|: the circle through the contact points at t = kT (None at resonance).
    drift_velocity : mpmath.mpc
        The mean velocity lim x(t)/t: 0 off resonance, D/T at resonance.
    error : mpmath.mpf
        Estimated absolute error of the centre (first order in the errors of D and Δφ); 0 at
        resonance.
    """

    resonant: bool
    centre: mpmath.mpc | None
    radius: mpmath.mpf | None
    drift_velocity: mpmath.mpc
    error: mpmath.mpf


def rosette(
    displacement: object,
    delta_phi: object,
    period: object,
    dps: int,
    *,
    error_displacement: object = 0,
    error_delta_phi: object = 0,
) -> Rosette:
    r"""The centre, radius and mean velocity of the rosette of one nutation (see the module).

    Parameters
    ----------
    displacement : complex or mpmath.mpc
        D = x(T) − x(0), the contact displacement of one period.
    delta_phi : real
        Δφ, the precession advance of one period.
    period : real
        T (the drift velocity is D/T in the units of T).
    dps : int
        Digits asked: resonance is Δφ ∈ 2πZ to 10^-dps of |Δφ| (an exact 0 included).
    error_displacement, error_delta_phi : real
        Estimated absolute errors of D and Δφ, propagated to the centre.

    Returns
    -------
    Rosette
        At the current mpmath precision.

    Examples
    --------
    >>> import mpmath
    >>> r = rosette(mpmath.mpc(1, 0), mpmath.pi / 2, 2, 15)  # a quarter turn per period
    >>> r.resonant, mpmath.nstr(r.centre, 15), mpmath.nstr(r.radius, 15)
    (False, '(0.5 + 0.5j)', '0.707106781186548')
    >>> rosette(mpmath.mpc(1, 0), 0, 2, 15).drift_velocity  # resonance: D/T
    mpc(real='0.5', imag='0.0')
    """
    D = mpmath.mpc(displacement)
    dphi = mpmath.mpf(delta_phi)
    T = mpmath.mpf(period)
    two_pi = 2 * mpmath.pi
    k = mpmath.nint(dphi / two_pi)
    off = dphi - k * two_pi
    if abs(off) <= mpmath.mpf(10) ** -dps * abs(dphi):
        return Rosette(True, None, None, D / T, mpmath.mpf(0))
    # 1 − e^{iΔφ} = −2i sin(δ/2) e^{iδ/2} with δ = Δφ − 2πk: no cancellation near resonance
    one_minus_rho = -2j * mpmath.sin(off / 2) * mpmath.expj(off / 2)
    c = D / one_minus_rho
    gap = abs(one_minus_rho)
    err = (mpmath.mpf(error_displacement) + abs(c) * mpmath.mpf(error_delta_phi)) / gap
    return Rosette(False, c, abs(c), mpmath.mpc(0), err)
