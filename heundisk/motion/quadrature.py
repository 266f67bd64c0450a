r"""Quadratures of the nutation: period, advances Δφ (precession) and Δψ (rolling), contact shift.

Between the turning points θ_min < θ_max write :math:`\theta = m + h\sin u` (m the midpoint,
h the half-amplitude). Then :math:`\dot\theta^2 = F(\theta) = (\theta-\theta_{\min})
(\theta_{\max}-\theta)\,G(\theta)` with G smooth and positive, and

.. math::

    dt = \frac{du}{\sqrt{G(\theta(u))}} =: g(u)\,du,

the endpoint singularities of :math:`d\theta/\dot\theta` removed analytically. As u runs once
round the circle θ makes one full nutation (u ∈ (−π/2, π/2): rising, u ∈ (π/2, 3π/2): falling),
and g, b·g, v0·g are smooth 2π-periodic functions of u, so the trapezoidal rule on N equispaced
nodes converges geometrically:

.. math::

    T = \oint g\,du, \qquad \Delta\varphi = \oint b\,g\,du, \qquad \Delta\psi = \oint v_0\,g\,du.

The same samples give the trigonometric interpolants (:class:`~heundisk.motion.series.Periodic`)
whose antiderivatives are t(u), φ(u), ψ(u) in closed form, and the contact point
:math:`x_1 + i x_2 = -\int v_0\, e^{i\varphi}\,dt` as a sum of terms
:math:`e^{i(k+\kappa)u}` with κ = Δφ/2π. At the nodes u = ±π/2 (the turning points) G is the
limit :math:`\pm U'(\theta)/(J h)`.

Near a separatrix (a maximum θs of U between the turning points with E − U(θs) small, e.g. a
wobble through the unstable upright) E − U has a pair of complex zeros θs ± iδ next to the real
axis and g(u) a near-singularity there: the rule would need about 1/δ nodes. Where G dips
below 10⁻² of its largest value the map is θ = θs + δ sinh(m + h sin u) instead (θs by the
secant method on U', δ = √(2(E − U(θs))/|U''(θs)|)): the zeros move to Im x ≈ ±π/2 and the
nodes grow like log(1/δ) (the period grows like log(1/δ) too). A barrier (θ_max > 20 θ_min)
uses x = log θ.

Error estimate: every quantity is computed with N and N/2 nodes (nested rules: the samples of
N/2 are reused, all at one working precision; N doubling from 16 to 4096); the result is
accepted when the two agree to 10^-(dps+2) of its size and that difference is reported as the
error estimate (*estimated*, not proven). No agreement by 4096 nodes raises
:class:`~heundisk.errors.PrecisionLossError` (naming the digits asked for). The turning points
must be known to about twice the digits of the result: an error ε in them changes the
quadratures by about √ε (near the endpoint nodes G is a quotient by (θ − θ_min)).

Zero policy (as in :func:`heundisk.solve`): a quantity that vanishes to within 10^-dps of the
size of its integrand over the period is reported as an exact 0. The sizes are
:math:`\oint g\,du = T` for the times, :math:`\oint |b|\,g\,du` for Δφ,
:math:`\oint |v_0|\,g\,du` for Δψ and for each component of the contact displacement (the
length of the contact path over one period), and max |F| for the forces
(:mod:`heundisk.motion.forces`). Such a zero is accepted once the N- and N/2-node results are
both below that floor (a relative agreement of noise is not asked for).
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from fractions import Fraction

import mpmath

from ..errors import MotionKindError, PrecisionLossError
from .forces import contact_forces, extremes, floor
from .potential import EffectivePotential
from .series import Periodic, fft, ifft
from .turning_points import TurningPoints

__all__ = ["Nutation", "nutation", "path_to_end", "time_to_end"]

_N_MIN = 16
_N_MAX = 4096
_LOG_RATIO = 20  # the log map when θ_max > 20 θ_min


@dataclass
class Nutation:
    """The quadratures of one nutation and the interpolants that give the motion in time.

    All values at the working precision ``work``; ``error`` holds the estimated absolute errors
    (difference of the N- and N/2-node results). ``series`` maps ``g, gb, gv, w, N, Fu, Fn`` to
    :class:`~heundisk.motion.series.Periodic` interpolants in u.
    """

    m: mpmath.mpf
    h: mpmath.mpf
    u0: mpmath.mpf
    period: mpmath.mpf
    delta_phi: mpmath.mpf
    delta_psi: mpmath.mpf
    displacement: mpmath.mpc
    time_to_min: mpmath.mpf
    time_to_max: mpmath.mpf
    normal_force_min: mpmath.mpf
    friction_ratio_max: mpmath.mpf | None
    nodes: int
    work: int
    series: dict[str, Periodic] = field(repr=False)
    error: dict[str, mpmath.mpf] = field(default_factory=dict)
    scale: dict[str, mpmath.mpf] = field(default_factory=dict)
    log: bool = False
    """The map of the tilt: θ = exp(m + h sin u) (True), else θ = m + h sin u."""
    saddle: tuple | None = None
    """(θs, δ) of the sinh map θ = θs + δ sinh(m + h sin u) near a separatrix, else None."""

    def tilt(self, u):
        """θ at the phase u."""
        return _from_x(self.m + self.h * mpmath.sin(u), self.log, self.saddle)

    def dtheta_dx(self, u):
        """dθ/dx at the phase u (x = m + h sin u)."""
        return _dtheta_dx(self.m + self.h * mpmath.sin(u), self.log, self.saddle)

    def tilt_rate(self, u):
        """dθ/du at the phase u."""
        return self.h * mpmath.cos(u) * self.dtheta_dx(u)

    def phase(self, u):
        """φ̃(u): the antiderivative of b g (φ(u) = φ̃(u) − φ̃(u0))."""
        s = self.series["gb"]
        return s.mean.real * u + s.periodic_integral(u).real

    def contact(self, u):
        """x1 + i x2 at u (from x = 0 at u0, φ = 0 at u0)."""
        kappa = self.series["gb"].mean
        w = self.series["w"]
        S = w.shifted_integral(u, kappa) - w.shifted_integral(self.u0, kappa)
        return -mpmath.expj(-self.phase(self.u0)) * S


def _from_x(x, log: bool, saddle):
    """θ of the variable x of the quadratures: x, exp(x) or θs + δ sinh(x)."""
    if saddle is not None:
        return saddle[0] + saddle[1] * mpmath.sinh(x)
    return mpmath.exp(x) if log else x


def _to_x(theta, log: bool, saddle):
    """The inverse of :func:`_from_x`."""
    if saddle is not None:
        return mpmath.asinh((theta - saddle[0]) / saddle[1])
    return mpmath.log(theta) if log else theta


def _dtheta_dx(x, log: bool, saddle):
    if saddle is not None:
        return saddle[1] * mpmath.cosh(x)
    return mpmath.exp(x) if log else 1


def _work(dps: int, h) -> int:
    """Working digits for quadratures at `dps` with half-amplitude h.

    E − U is of size U''·h² between the turning points (2 log10(1/h) digits cancel against the
    size of U), and the quotient by (θ − θmin)(θmax − θ) at the node next to an endpoint of the
    finest rule loses about log10(2/(2π/N)²) more.
    """
    near = (2 * math.pi / _N_MAX) ** 2 / 2
    small = max(0.0, -math.log10(min(1.0, float(h))))
    return dps + 12 + math.ceil(-math.log10(near) + 2 * small)


class _Nodes:
    """Samples of G, b, v0 at the nodes u = 2πj/N, kept across N (the rules are nested)."""

    def __init__(
        self, pot: EffectivePotential, tp: TurningPoints, work: int, saddle: tuple | None = None
    ):
        self.pot, self.tp, self.work = pot, tp, work
        # near a separatrix (a maximum θs of U between the turning points, E − U(θs) small):
        # F has a pair of zeros θs ± iδ next to the real axis; in x = asinh((θ − θs)/δ) they
        # sit at Im x ≈ ±π/2 and F/(δ cosh x)² is smooth (the rule needs about log(1/δ) times
        # the nodes of an ordinary nutation, not 1/δ)
        self.saddle = saddle
        self.theta_min, self.theta_max = lo, hi = tp.bounds()
        # θ_min far below θ_max (a centrifugal barrier, b ~ q b2 ~ 4q/θ²): the singular point
        # θ = 0 lies within θ_min of the lower end, and the trapezoidal rule in u would need
        # about 1/√(θ_min/θ_max) nodes; in x = log θ it is at infinity (the nearest singularity
        # left is the other root of F, θ = −θ_min, at Im x = π)
        self.log = saddle is None and lo * _LOG_RATIO < hi
        with mpmath.workdps(work):
            lo, hi = _to_x(lo, self.log, saddle), _to_x(hi, self.log, saddle)
            self.x_min, self.x_max = lo, hi
            self.m = (hi + lo) / 2
            self.h = (hi - lo) / 2
            self.E = pot.energy(work)
            self.J = pot.constants(work)[3]
        self.cache: dict[Fraction, tuple] = {}

    def level(self, n: int) -> list[tuple]:
        """(u, θ, G, b, v0) at the n nodes, sampling the tilts not seen before in one call."""
        quarter = n // 4
        m, h = self.m, self.h
        with mpmath.workdps(self.work):
            new = [Fraction(j, n) for j in range(-quarter, quarter + 1)]
            new = [f for f in new if f not in self.cache]
            thetas = []
            for f in new:
                if f == Fraction(-1, 4):
                    thetas.append(+self.theta_min)
                elif f == Fraction(1, 4):
                    thetas.append(+self.theta_max)
                else:
                    x = m + h * mpmath.sin(2 * mpmath.pi * f)
                    thetas.append(_from_x(x, self.log, self.saddle))
            if new:
                s = self.pot.sample(thetas, self.work)
                for idx, f in enumerate(new):
                    th = thetas[idx]
                    # G = F/((x − x_min)(x_max − x)) with x = θ or log θ: at the turning points
                    # its limit ∓U'(θ) (dθ/dx)/(J h), with dθ/dx = θ for the log map
                    if f == Fraction(-1, 4):
                        dth = _dtheta_dx(self.x_min, self.log, self.saddle)
                    elif f == Fraction(1, 4):
                        dth = _dtheta_dx(self.x_max, self.log, self.saddle)
                    else:
                        x = m + h * mpmath.sin(2 * mpmath.pi * f)
                        dth = _dtheta_dx(x, self.log, self.saddle)
                    if f == Fraction(-1, 4):
                        Gj = -s.dU[idx] * dth / (self.J * h)
                    elif f == Fraction(1, 4):
                        Gj = s.dU[idx] * dth / (self.J * h)
                    else:
                        F = 2 * (self.E - s.U[idx]) / self.J
                        Gj = F / ((x - self.x_min) * (self.x_max - x))
                    if Gj <= 0:
                        raise PrecisionLossError(
                            "E - U changes sign between the turning points: they are not isolated"
                        )
                    self.cache[f] = (th, Gj, s.b[idx], s.v0[idx], dth)
            out = []
            for j in range(n):
                f = Fraction(j, n)
                # sin(π - u) = sin u: the falling half repeats the tilts of the rising half
                if f <= Fraction(1, 4):
                    rep = f
                elif f < Fraction(3, 4):
                    rep = Fraction(1, 2) - f
                else:
                    rep = f - 1
                th, Gj, b, v, dth = self.cache[rep]
                out.append((2 * mpmath.pi * f, th, Gj, b, v, dth))
        return out


def _level(nodes: _Nodes, n: int, forces: bool, floor_dps: int = 0) -> Nutation:
    pot, tp = nodes.pot, nodes.tp
    m, h, work = nodes.m, nodes.h, nodes.work
    pts = nodes.level(n)
    with mpmath.workdps(work):
        # dt/du = (dθ/dx)/√G: dθ/dx = θ for the log map
        g = [dth / mpmath.sqrt(G) for _, _, G, _, _, dth in pts]
        gb = [b * gj for gj, (_, _, _, b, _, _) in zip(g, pts, strict=True)]
        gv = [v * gj for gj, (_, _, _, _, v, _) in zip(g, pts, strict=True)]
        sg, sgb, sgv = Periodic(g), Periodic(gb), Periodic(gv)
        kappa = sgb.mean.real
        # the periodic part p(u) of the phase at the nodes: inverse FFT of c_k/(ik)
        X = fft(gb)
        Y = [mpmath.mpc(0)] * n
        for k in range(1, n // 2):
            Y[k] = X[k] / (1j * k)
            Y[n - k] = X[n - k] / (-1j * k)
        p = [z.real for z in ifft(Y)]
        series = {
            "g": sg,
            "gb": sgb,
            "gv": sgv,
            "w": Periodic([gv[j] * mpmath.expj(p[j]) for j in range(n)]),
        }
        if forces:
            cols = list(
                zip(
                    *(
                        contact_forces(pot, th, h * mpmath.cos(u) * dth / gj, b, v, work)
                        for gj, (u, th, _, b, v, dth) in zip(g, pts, strict=True)
                    ),
                    strict=True,
                )
            )
            series.update(N=Periodic(cols[0]), Fu=Periodic(cols[1]), Fn=Periodic(cols[2]))
        two_pi = 2 * mpmath.pi
        T, dphi, dpsi = two_pi * sg.mean.real, two_pi * kappa, two_pi * sgv.mean.real
        # the sizes of the integrands over the period (the zero policy's floor)
        path = two_pi * mpmath.fsum(abs(x) for x in gv) / n
        scale = {
            "period": T,
            "time_to_min": T,
            "time_to_max": T,
            "delta_phi": two_pi * mpmath.fsum(abs(x) for x in gb) / n,
            "delta_psi": path,
            "displacement": path,
        }
        # the start: θ0 = m + h sin u0 on the branch of the sign of θ̇0
        x0 = _to_x(tp.theta0, nodes.log, nodes.saddle)
        x = max(-1, min(1, (x0 - m) / h))
        u0 = mpmath.asin(x)
        if pot.theta_dot0 == 0:
            # θ0 is a turning point, sin u0 = ±1 exactly: asin at x = ±(1 - ε), with ε the
            # rounding of m and h, would give u0 (hence the time origin) to only √ε
            u0 = mpmath.pi / 2 if x > 0 else -mpmath.pi / 2
        elif pot.theta_dot0 < 0:
            u0 = mpmath.pi - u0
        if u0 >= 3 * mpmath.pi / 2:
            u0 -= two_pi

        def t_of(u):
            return (
                sg.mean.real * (u - u0) + (sg.periodic_integral(u) - sg.periodic_integral(u0)).real
            )

        u_max = mpmath.pi / 2 if u0 <= mpmath.pi / 2 else 5 * mpmath.pi / 2
        nut = Nutation(
            m=m,
            h=h,
            u0=u0,
            period=T,
            delta_phi=dphi,
            delta_psi=dpsi,
            displacement=mpmath.mpc(0),
            time_to_min=t_of(3 * mpmath.pi / 2) if u0 > -mpmath.pi / 2 else mpmath.mpf(0),
            time_to_max=t_of(u_max),
            normal_force_min=mpmath.mpf(0),
            friction_ratio_max=None,
            nodes=n,
            work=work,
            series=series,
            scale=scale,
            log=nodes.log,
            saddle=nodes.saddle,
        )
        nut.displacement = nut.contact(u0 + two_pi)
        if forces:
            nut.normal_force_min, nut.friction_ratio_max = extremes(series, floor_dps)
    return nut


_COMPARED = ("period", "delta_phi", "delta_psi", "displacement")


def nutation(pot: EffectivePotential, tp: TurningPoints, dps: int, *, guard: int = 0) -> Nutation:
    """The quadratures of a nutation to `dps` digits (estimated), or raise.

    Parameters
    ----------
    pot : EffectivePotential
    tp : TurningPoints
        Of kind ``nutation``, with roots to about 2·dps digits.
    dps : int
        Digits asked for: a result below 10^-dps of its size (see the module) is an exact 0.
    guard : int
        Extra digits the rules must agree to (``dps + guard``); errors still speak of `dps`.

    Returns
    -------
    Nutation

    Raises
    ------
    PrecisionLossError
        If the N- and N/2-node results do not agree by 4096 nodes.

    Examples
    --------
    >>> from heundisk import Disk
    >>> from heundisk import InitialState
    >>> from heundisk.motion.turning_points import turning_points
    >>> pot = EffectivePotential(Disk.euler_toy(), InitialState("0.5", "3", "1", theta_dot0="0.1"))
    >>> tp = turning_points(pot, digits=50)
    >>> nut = nutation(pot, tp, 20)
    >>> bool(nut.error["period"] < 1e-20 * nut.period)
    True
    """
    if tp.kind != "nutation":
        raise MotionKindError(f"nutation() needs two turning points, got kind {tp.kind!r}")
    digits = dps + guard
    lo, hi = tp.bounds()
    with mpmath.workdps(tp.digits):
        work = _work(digits, (hi - lo) / 2)
        nodes = _Nodes(pot, tp, work)
    near = _saddle(nodes)
    if near is not None:
        saddle, extra = near
        nodes = _Nodes(pot, tp, work + extra, saddle)
    prev = _level(nodes, _N_MIN, False)
    n = _N_MIN
    while n < _N_MAX:
        n *= 2
        cur = _level(nodes, n, False)
        with mpmath.workdps(cur.work):
            diffs = {}
            ok = True
            for key in _COMPARED:
                a, b = getattr(cur, key), getattr(prev, key)
                diffs[key] = abs(a - b)
                zero = mpmath.mpf(10) ** -dps * cur.scale[key]
                if abs(a) <= zero and abs(b) <= zero:
                    continue  # a zero by the zero policy: noise need not agree relatively
                if diffs[key] > mpmath.mpf(10) ** -(digits + 2) * abs(a):
                    ok = False
        if ok:
            final = _level(nodes, n, True, dps)
            final.error = diffs
            with mpmath.workdps(final.work):
                # the interpolant of N is as good as its highest coefficients
                final.error["normal_force_min"] = final.series["N"].tail()
                _apply_floor(final, dps)
            return final
        prev = cur
    raise PrecisionLossError(_not_converged(nodes, dps))


_DIP = mpmath.mpf("1e-2")  # the sinh map where G dips below 1e-2 of its largest value


def _saddle(nodes: _Nodes) -> tuple | None:
    """((θs, δ), extra digits) of a maximum of U between the turning points, or None.

    On 64 nodes of the plain map: where G (∝ E − U over the distance to the turning points)
    dips below 10^-2 of its largest value, θs is refined by the secant method on U' (U'' by a
    central difference there), and δ = √(2(E − U(θs))/|U''(θs)|) is the distance of the complex
    pair of zeros of E − U there. `extra` digits make up for the cancellation of E − U(θs)
    against U.
    """
    if nodes.log:
        return None
    pts = nodes.level(64)
    with mpmath.workdps(nodes.work):
        inner = [p for p in pts if nodes.theta_min < p[1] < nodes.theta_max]
        top = max(p[2] for p in pts)
        j = min(range(len(inner)), key=lambda i: inner[i][2])
        if not inner or inner[j][2] > _DIP * top:
            return None
        pot, work, E = nodes.pot, nodes.work, nodes.E
        x0 = inner[j][1]
        step = (nodes.theta_max - nodes.theta_min) / 64
        x1 = x0 + step / 8
        f0, f1 = (pot.sample([x], work).dU[0] for x in (x0, x1))
        slope = mpmath.mpf(0)
        for _ in range(60):
            if f1 == f0:
                break
            slope = (f1 - f0) / (x1 - x0)
            x0, f0 = x1, f1
            x1 = x1 - f1 / slope
            if not nodes.theta_min < x1 < nodes.theta_max:
                return None
            f1 = pot.sample([x1], work).dU[0]
            if abs(x1 - x0) < mpmath.mpf(10) ** (8 - work) * abs(x1):
                break
        # U'' by a central difference about θs (the secant's slope may span a wide step)
        eta = mpmath.mpf(10) ** -(work // 4) * max(1, abs(x1))
        d = pot.sample([x1 - eta, x1 + eta], work).dU
        slope = (d[1] - d[0]) / (2 * eta)
        U = pot.sample([x1], work).U[0]
        gap = E - U
        if slope >= 0 or gap <= mpmath.mpf(10) ** (4 - work) * (abs(E) + abs(U)):
            # a minimum of U, or E at the saddle's value to the working precision (the
            # separatrix itself: an infinite period)
            return None
        delta = mpmath.sqrt(2 * gap / -slope)
        extra = max(0, math.ceil(float(mpmath.log10((abs(E) + abs(U)) / gap))))
        return (x1, delta), extra


def _not_converged(nodes: _Nodes, dps: int) -> str:
    """Why the rules did not agree by 4096 nodes, as measured on the samples.

    A dip of G (∝ E − U between the turning points) far below its typical size is a complex
    pair of zeros of E − U next to the real axis (the orbit passes close to a maximum of U, an
    unstable steady motion: a separatrix); the trapezoidal rule in u then converges like
    exp(−N√(G_min/G_max)) (about), the period grows like log(G_max/G_min).
    """
    Gs = [x[1] for x in nodes.cache.values()]
    with mpmath.workdps(15):
        ratio = min(Gs) / max(Gs)
        th = min(nodes.cache.values(), key=lambda x: x[1])[0]
        if ratio < mpmath.mpf("1e-3"):
            return (
                f"the quadratures did not converge to {dps} digits with {_N_MAX} nodes: "
                f"E - U dips to {mpmath.nstr(ratio, 2)} of its size at theta ~ "
                f"{mpmath.nstr(th, 6)} (the orbit passes close to a maximum of U, an unstable "
                "steady motion: near a separatrix the rule needs about 1/sqrt of that ratio "
                "times more nodes; not supported yet)"
            )
    return (
        f"the quadratures did not converge to {dps} digits with {_N_MAX} nodes (an ordinary "
        f"nutation needs about 5 dps nodes: --dps up to about 800; or the turning points are "
        "too close to a singular point)"
    )


def _apply_floor(nut: Nutation, dps: int) -> None:
    """Replace the values below 10^-dps of their size by exact zeros (the zero policy)."""
    for key in ("period", "delta_phi", "delta_psi", "time_to_min", "time_to_max"):
        setattr(nut, key, floor(getattr(nut, key), nut.scale[key], dps))
    D, size = nut.displacement, nut.scale["displacement"]
    nut.displacement = mpmath.mpc(floor(D.real, size, dps), floor(D.imag, size, dps))


def _tanh_sinh(level: int, work: int) -> list[tuple]:
    """Nodes and weights of the tanh-sinh rule on [-1, 1] with step 2^-level.

    Truncated where the weights fall below 10^-work.
    """
    h = mpmath.mpf(2) ** -level
    half_pi = mpmath.pi / 2
    out = []
    tiny = mpmath.mpf(10) ** -work
    k = 0
    while True:
        t = k * h
        s = half_pi * mpmath.sinh(t)
        w = h * half_pi * mpmath.cosh(t) / mpmath.cosh(s) ** 2
        x = mpmath.tanh(s)
        if w < tiny or x == 1:
            break
        out.append((x, w))
        if k:
            out.append((-x, w))
        k += 1
    return out


def _bounce(pot: EffectivePotential, tp: TurningPoints) -> mpmath.mpf | None:
    """The turning point the way to the end of the model passes through, or None.

    The way goes straight to the end when θ̇0 points there (or when no turning point lies behind
    θ0); otherwise the tilt first runs to the turning point on the other side and comes back.
    """
    # the side of the end is that of the end itself: from θ0 = π/2 with θ̇0 < 0 the way runs
    # down to θ_min and back (comparing the end with θ0 would see a way of length 0)
    turn = tp.theta_min if tp.upward else tp.theta_max
    td0 = pot.theta_dot0
    towards = (td0 > 0) == tp.upward
    return None if turn is None or (towards and td0 != 0) else turn


def time_to_end(
    pot: EffectivePotential,
    tp: TurningPoints,
    dps: int,
    *,
    guard: int = 0,
    parts: list | None = None,
) -> tuple[mpmath.mpf, list]:
    r"""Time from θ0 until θ reaches ``tp.theta_end`` (the event that ends the model).

    Returns the time and, for each monotone piece of the way, the direction of travel and the
    states (θ, θ̇, b, v0) at the nodes of the accepted rule, sorted by θ (the forces along the
    way are located there and refined by :func:`heundisk.motion.forces.extremum_along`).

    If θ̇0 points away from the end, the time includes the way to the turning point and back.
    The tanh-sinh rule in σ with θ = θ_r + (X − θ_r)σ² about a turning point θ_r (no singularity
    left; the rule's clustering at the ends copes with E − U small near the end of the model),
    the step halving from 1/4 to 1/256 until two consecutive rules agree to
    10^-(dps+guard+1) (*estimated*); else :class:`~heundisk.errors.PrecisionLossError`, which
    names the `dps` digits asked for.

    A list passed as `parts` receives the time of each piece of the accepted rule, in order (the
    first is the time from θ0 to the turning point when the way passes through one).
    """
    digits = dps + guard
    work = digits + 15
    end = tp.theta_end
    if end is None or (end == 0 and pot.barrier(20) != 0):
        raise PrecisionLossError("the time to reach theta -> 0 is not computed")
    # to θ = 0 only for q = 0 (b = p b1, regular there): θ̇ stays finite, the time is finite
    theta0 = tp.theta0
    turn = _bounce(pot, tp)
    if theta0 == end and (turn is None or turn == end):
        # the start is the event: at θ0 = π/2 with θ̇0 > 0, or θ̇0 = 0 and θ̈ > 0 (the disk
        # tips onto its second rim at once); no way to integrate (each piece has length 0)
        with mpmath.workdps(work):
            s = pot.sample([theta0], work)
            rate = pot.state_rates(work)[0]
            if parts is not None:
                parts[:] = [mpmath.mpf(0)]
            return mpmath.mpf(0), [(1, [(s.theta[0], rate, s.b[0], s.v0[0])])]
    prev = None
    for level in range(2, 9):  # tanh-sinh, the step halving until two rules agree
        with mpmath.workdps(work):
            nodes = _tanh_sinh(level, work)
            pieces = []
            if turn is None:
                pieces.append((theta0, end, None))
            else:
                pieces.append((turn, theta0, turn))
                pieces.append((turn, end, turn))
            total = mpmath.mpf(0)
            E = pot.energy(work)
            J = pot.constants(work)[3]
            states = []
            times = []
            for lo, hi, root in pieces:
                before = total
                # the direction of travel on this piece: towards the turning point, then away
                sign = 1 if (hi > lo if root is None else (hi > root) == (lo == root)) else -1
                if root is None:
                    xs = [(lo + hi) / 2 + (hi - lo) / 2 * x for x, _ in nodes]
                    s = pot.sample(xs, work)
                    for (_, wt), U in zip(nodes, s.U, strict=True):
                        # |hi - lo|: a way down to θ = 0 runs from θ0 to a smaller end
                        total += wt * abs(hi - lo) / 2 / mpmath.sqrt(2 * (E - U) / J)
                else:
                    # θ = θr + span σ², σ = (1 + x)/2: dθ/√F = |span| σ dx / √F, finite at σ = 0
                    span = hi - root
                    sig = [(1 + x) / 2 for x, _ in nodes]
                    xs = [root + span * q * q for q in sig]
                    s = pot.sample(xs, work)
                    tiny = mpmath.mpf(10) ** -(work // 2)
                    for q, (_, wt), U, dU in zip(sig, nodes, s.U, s.dU, strict=True):
                        if q * q > tiny:
                            total += wt * abs(span) * q / mpmath.sqrt(2 * (E - U) / J)
                        else:
                            # next to the root E - U cancels: its limit, F ≈ F'(θr)(θ - θr)
                            total += wt * mpmath.sqrt(abs(span) * J / (2 * abs(dU)))
                times.append(total - before)
                piece = []
                for th, U, b, v in zip(xs, s.U, s.b, s.v0, strict=True):
                    F = 2 * (E - U) / J
                    piece.append((th, sign * mpmath.sqrt(max(F, 0)), b, v))
                states.append((sign, sorted(piece, key=lambda st: st[0])))
            if isinstance(total, mpmath.mpc):
                if total.imag != 0:
                    raise PrecisionLossError("E - U is negative on the way to the end")
                total = total.real
            tol = mpmath.mpf(10) ** -(digits + 1)
            if prev is not None and abs(total - prev) <= tol * abs(total):
                if parts is not None:
                    parts[:] = [mpmath.re(x) for x in times]
                return +total, states
            prev = total
    raise PrecisionLossError(f"the time to the end of the model did not converge to {dps} digits")


_PATH_NODES = 24


def path_to_end(pot: EffectivePotential, tp: TurningPoints, dps: int) -> list:
    """The states on the way from θ0 towards ``tp.theta_end``, for the forces along it.

    The same pieces as :func:`time_to_end` (through the turning point if θ̇0 points away from
    the end), each sampled on a Chebyshev grid of 25 tilts (one solve call per piece) that
    stops 10^-8 of the piece's span short of the end of the model (θ -> 0 is singular for the
    solver). Returns ``(sign, states)`` pieces, states (θ, θ̇, b, v0) sorted by θ, as
    :func:`heundisk.motion.forces.extremum_along` takes them. Nothing here is a time: this
    serves ``falls_flat``, whose time to the end is not computed.
    """
    work = dps + 15
    end = tp.theta_end
    if end is None:
        raise MotionKindError("path_to_end() needs a motion that reaches an end of the model")
    theta0 = tp.theta0
    turn = _bounce(pot, tp)
    with mpmath.workdps(work):
        legs = [(theta0, end)] if turn is None else [(theta0, turn), (turn, end)]
        E = pot.energy(work)
        J = pot.constants(work)[3]
        out = []
        for start, stop in legs:
            sign = 1 if stop > start else -1
            if stop == end:
                stop = end + (start - end) * mpmath.mpf(10) ** -8
            xs = [
                start + (stop - start) * (1 - mpmath.cospi(mpmath.mpf(k) / _PATH_NODES)) / 2
                for k in range(_PATH_NODES + 1)
            ]
            s = pot.sample(xs, work)
            piece = [
                (th, sign * mpmath.sqrt(max(2 * (E - U) / J, 0)), b, v)
                for th, U, b, v in zip(xs, s.U, s.b, s.v0, strict=True)
            ]
            out.append((sign, sorted(piece, key=lambda st: st[0])))
    return out
