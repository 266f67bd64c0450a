r"""The way to the end of the model: θ(t), φ(t), ψ(t), the contact point and N(t) up to the event.

For a thick disk whose tilt reaches θ = π/2 (kind ``reaches_upright``: the second rim touches
the table) the tilt is monotone between θ0, at most one turning point θ_r and the end X = π/2.
The same holds for a disk with b ≡ 0 (b0 = v00 = 0) that falls flat (``falls_flat``, X = 0):
U is regular at θ = 0 and θ̇ finite there; the node at θ = 0 itself is the state b = v0 = 0
with U(0) from the energy (solve is not called there).
One smooth variable σ ∈ [−1, 1], increasing with time, covers every order of the way:

* with a turning point θ_r on the far side of θ0 (θ_min, reached first when θ̇0 < 0):
  :math:`\theta = \theta_r + (X - \theta_r)\,\sigma^2`, σ < 0 before the turning point, σ > 0
  after, the start at :math:`\sigma_0 = \mp\sqrt{(\theta_0 - \theta_r)/(X - \theta_r)}`
  (− when the tilt first moves towards θ_r). Then
  :math:`dt/d\sigma = 2|X - \theta_r|\,|\sigma|/\sqrt{F(\theta)}` with
  :math:`F = 2(E - U)/J` is analytic: F has a simple root at θ_r, so F/σ² does not vanish (at
  σ = 0 its limit is :math:`|F'(\theta_r)|\,|X - \theta_r|`, with F' = −2U'/J);
* without one (the way is θ0 → X directly):
  :math:`\theta = \theta_0 + (X - \theta_0)(1 + \sigma)/2`, start at σ = −1.

dt/dσ, b dt/dσ, v0 dt/dσ, the contact velocity :math:`-v_0 e^{i\varphi}\,dt/d\sigma` and N are
interpolated at the Chebyshev–Lobatto points :math:`\sigma_j = \cos(j\pi/N)` (coefficients by a
DCT through :func:`heundisk.motion.series.fft`; the tilts at ±σ coincide and are sampled once in
one :func:`heundisk.solve` call per level) and integrated term by term, so t(σ), φ(σ), ψ(σ)
and x(σ) are Chebyshev series. N doubles from 16 to 2048 until the time, precession, rolling
angle and contact displacement of the whole way agree between N/2 and N to 10^-(dps+2) of their size
(*estimated*), else :class:`~heundisk.errors.PrecisionLossError`. A time t is found by Newton's
method safeguarded by bisection on t(σ) (dt/dσ > 0).
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from fractions import Fraction

import mpmath
import numpy as np

from ..core.balls import mpf_from_fraction
from ..errors import PrecisionLossError
from .forces import contact_forces
from .potential import EffectivePotential
from .series import fft, ifft
from .turning_points import TurningPoints

__all__ = ["Chebyshev", "EventPath", "event_path"]

_N_MIN = 16
_N_MAX = 2048


class Chebyshev:
    r"""A Chebyshev series :math:`\sum_{k=0}^{n} a_k T_k(\sigma)` on [−1, 1] (mpmath numbers).

    Examples
    --------
    >>> with mpmath.workdps(30):
    ...     xs = [mpmath.cos(j * mpmath.pi / 32) for j in range(33)]
    ...     f = Chebyshev.from_lobatto([mpmath.exp(x) for x in xs])
    ...     F = f.integral()
    ...     err = abs(F(1) - F(-1) - (mpmath.e - 1 / mpmath.e))
    >>> err < 1e-25
    True
    """

    def __init__(self, coeffs: list):
        self.a = coeffs

    @classmethod
    def from_lobatto(cls, values: list) -> Chebyshev:
        """The interpolant of values at σ_j = cos(jπ/n), j = 0..n (a DCT-I by a 2n-point FFT)."""
        n = len(values) - 1
        ext = list(values) + list(values[n - 1 : 0 : -1])
        X = fft(ext)
        real = all(not isinstance(v, mpmath.mpc) for v in values)
        a = [(x.real if real else x) / n for x in X[: n + 1]]
        a[0] /= 2
        a[n] /= 2
        return cls(a)

    def integral(self) -> Chebyshev:
        """An antiderivative (its value at σ = −1 is not fixed: use differences)."""
        a = [*self.a, 0, 0]
        n = len(self.a)
        C = [mpmath.mpf(0)] * (n + 1)
        C[1] = a[0] - a[2] / 2
        for k in range(2, n + 1):
            C[k] = (a[k - 1] - a[k + 1]) / (2 * k)
        return Chebyshev(C)

    def __call__(self, x):
        """Clenshaw's recurrence at x."""
        b1 = b2 = 0
        x2 = 2 * x
        for c in reversed(self.a[1:]):
            b1, b2 = c + x2 * b1 - b2, b1
        return self.a[0] + x * b1 - b2

    def at_lobatto(self) -> list:
        """Real values at cos(jπ/n), j = 0..n, of a real series of degree n + 1 (an inverse DCT)."""
        n = len(self.a) - 2  # the values at cos(jπ/n), j = 0..n, of a series of degree n + 1
        Y = [mpmath.mpf(0)] * (2 * n)
        Y[0] = self.a[0]
        for k in range(1, n):
            Y[k] = Y[2 * n - k] = self.a[k] / 2
        Y[n] = self.a[n]
        v = [2 * n * z.real for z in ifft(Y)]
        top = self.a[n + 1]
        # T_{n+1}(cos(jπ/n)) = (−1)^j cos(jπ/n)
        return [
            z + (-1) ** j * top * mpmath.cospi(mpmath.mpf(j) / n) for j, z in enumerate(v[: n + 1])
        ]


@dataclass
class EventPath:
    """The motion from θ0 to the end of the model as Chebyshev series in σ (dimensionless).

    ``series`` maps ``t, phi, psi, x`` (antiderivatives, use differences from ``sigma0``) and
    ``g, b, v0, N`` to :class:`Chebyshev`; ``duration`` is the time from θ0 to the end, and
    ``error`` the estimated absolute errors (N/2 against N nodes).
    """

    theta_root: mpmath.mpf | None
    theta_end: mpmath.mpf
    theta0: mpmath.mpf
    sigma0: mpmath.mpf
    duration: mpmath.mpf
    nodes: int
    work: int
    series: dict
    error: dict

    def theta(self, s):
        """The tilt at σ."""
        if self.theta_root is None:
            return self.theta0 + (self.theta_end - self.theta0) * (1 + s) / 2
        return self.theta_root + (self.theta_end - self.theta_root) * s * s

    def theta_dot(self, s):
        """dθ/dt = (dθ/dσ)/(dt/dσ)."""
        if self.theta_root is None:
            return (self.theta_end - self.theta0) / 2 / self.series["g"](s)
        return 2 * (self.theta_end - self.theta_root) * s / self.series["g"](s)

    def time(self, s):
        """The time from θ0 (σ0) to σ."""
        T = self.series["t"]
        return T(s) - T(self.sigma0)

    def invert(self, tau):
        """σ with time(σ) = τ, 0 ≤ τ ≤ duration (Newton's method, bisection safeguard)."""
        if tau == self.duration:
            return mpmath.mpf(1)  # the end exactly (at θ = 0 the series' rounding is all of θ)
        lo, hi = self.sigma0, mpmath.mpf(1)
        g = self.series["g"]
        s = lo + (hi - lo) * tau / self.duration
        tol = mpmath.mpf(10) ** (-mpmath.mp.dps + 8)
        for _ in range(200):
            f = self.time(s) - tau
            if f > 0:
                hi = s
            else:
                lo = s
            new = s - f / g(s)
            if not lo <= new <= hi:
                new = (lo + hi) / 2
            if abs(new - s) < tol:
                return new
            s = new
        raise PrecisionLossError("the inversion of t(sigma) did not converge")

    def fast(self, taus, dtype) -> dict:
        """The motion at times `taus` (each in [0, duration]) in a numpy floating type.

        Vectorised Newton's method with a bisection safeguard and Clenshaw's recurrence on the
        coefficients rounded to `dtype`. Returns arrays ``sigma, theta, theta_dot, phi, psi, x1,
        x2, N, b, v0``.
        """
        from .series import _to_np

        def co(name, part=None):
            a = self.series[name].a
            if part == "imag":
                return np.array([_to_np(mpmath.mpc(c).imag, dtype) for c in a], dtype=dtype)
            return np.array([_to_np(mpmath.mpc(c).real, dtype) for c in a], dtype=dtype)

        S = {k: co(k) for k in ("g", "t", "phi", "psi", "N", "b", "v0")}
        Wr, Wi = co("W"), co("W", "imag")
        s0 = np.full(1, _to_np(self.sigma0, dtype), dtype=dtype)
        r = np.array([_to_np(x, dtype) for x in taus], dtype=dtype)
        T0 = _clenshaw(S["t"], s0)[0]
        lo = np.full_like(r, s0[0])
        hi = np.ones_like(r)
        sg = lo + (hi - lo) * r / _to_np(self.duration, dtype)
        eps = np.finfo(dtype).eps
        for _ in range(200):
            f = _clenshaw(S["t"], sg) - T0 - r
            hi = np.where(f > 0, sg, hi)
            lo = np.where(f > 0, lo, sg)
            new = sg - f / _clenshaw(S["g"], sg)
            done = np.abs(new - sg) <= 64 * eps
            bad = ~((lo <= new) & (new <= hi)) & ~done
            sg = np.where(bad, (lo + hi) / 2, new)
            if done.all():
                break
        else:
            raise PrecisionLossError("the inversion of t(sigma) did not converge")
        sg = np.where(r == 0, s0[0], sg)  # the start exactly
        sg = np.where(r == r.dtype.type(_to_np(self.duration, dtype)), 1, sg)  # the end exactly
        g = _clenshaw(S["g"], sg)
        end, th0 = _to_np(self.theta_end, dtype), _to_np(self.theta0, dtype)
        if self.theta_root is None:
            theta = th0 + (end - th0) * (1 + sg) / 2
            td = (end - th0) / 2 / g
        else:
            root = _to_np(self.theta_root, dtype)
            theta = root + (end - root) * sg * sg
            td = 2 * (end - root) * sg / g
        theta = np.where(r == 0, th0, theta)  # θ0 itself at t = 0
        P0 = self.series["phi"](self.sigma0)
        c, sn = _to_np(mpmath.cos(P0), dtype), _to_np(mpmath.sin(P0), dtype)
        dWr = _clenshaw(Wr, sg) - _clenshaw(Wr, s0)[0]
        dWi = _clenshaw(Wi, sg) - _clenshaw(Wi, s0)[0]
        return {
            "sigma": sg,
            "theta": theta,
            "theta_dot": td,
            "phi": _clenshaw(S["phi"], sg) - _clenshaw(S["phi"], s0)[0],
            "psi": _clenshaw(S["psi"], sg) - _clenshaw(S["psi"], s0)[0],
            "x1": -(c * dWr + sn * dWi),
            "x2": -(c * dWi - sn * dWr),
            "N": _clenshaw(S["N"], sg),
            "b": _clenshaw(S["b"], sg),
            "v0": _clenshaw(S["v0"], sg),
        }


def _clenshaw(a: np.ndarray, x: np.ndarray) -> np.ndarray:
    b1 = np.zeros_like(x)
    b2 = np.zeros_like(x)
    x2 = 2 * x
    for c in a[:0:-1]:
        b1, b2 = c + x2 * b1 - b2, b1
    return a[0] + x * b1 - b2


def _work(dps: int) -> int:
    # the node next to σ = 0 has θ − θ_r ≈ span·(π/N)²: E − U cancels there by about
    # 2 log10(N_MAX) digits, and the root (known to 2·dps + 20 digits) costs nothing more
    return dps + 15 + math.ceil(2 * math.log10(_N_MAX))


class _Nodes:
    def __init__(self, pot: EffectivePotential, tp: TurningPoints, work: int):
        self.pot, self.work = pot, work
        end = tp.theta_end
        # to θ = 0 only for b ≡ 0 (b0 = v00 = 0): U is regular there and θ̇ finite; the node at
        # θ = 0 itself, where solve refuses, is the state b = v0 = 0 at the centre's height
        self.flat = end == 0
        if end is None or (self.flat and (pot.state.b0 != 0 or pot.state.v0 != 0)):
            raise PrecisionLossError("the way to theta -> 0 is not computed")
        with mpmath.workdps(work):
            self.end = +end
            self.theta0 = +tp.theta0
            td0 = pot.theta_dot0
            # the side of the end is that of the end itself (θ0 may be the end, θ0 = π/2)
            root = tp.theta_min if tp.upward else tp.theta_max
            towards = (td0 > 0) == tp.upward
            if (
                root is not None
                and td0 != 0
                and towards
                and abs(tp.theta0 - root) > abs(end - root) / 4
            ):
                root = None  # far from the root on the way out: the linear map is better
            if root is not None and td0 == 0:
                root = +tp.theta0  # θ0 is the turning point itself
            self.root = None if root is None else +root
            self.E = pot.energy(work)
            self.J = pot.constants(work)[3]
            if self.root is None:
                self.sigma0 = mpmath.mpf(-1)
            else:
                x = mpmath.sqrt(max((self.theta0 - self.root) / (self.end - self.root), 0))
                self.sigma0 = x if towards and td0 != 0 else -x
        self.cache: dict[Fraction, tuple] = {}

    def theta(self, f: Fraction):
        s = mpmath.cospi(mpf_from_fraction(f))
        if self.root is None:
            if f == 0:
                return s, +self.end
            if f == 1:
                return s, +self.theta0
            return s, self.theta0 + (self.end - self.theta0) * (1 + s) / 2
        if f == 0 or f == 1:
            return s, +self.end
        if f == Fraction(1, 2):
            return mpmath.mpf(0), +self.root
        return s, self.root + (self.end - self.root) * s * s

    def _flat_node(self) -> tuple:
        """(θ, U, U', b, v0) at θ = 0 for b ≡ 0 (U' is not needed: θ = 0 is not a root)."""
        from ..equations._numeric import energy_mp

        z = mpmath.mpf(0)
        a, bt, e, _ = self.pot.constants(self.work)
        return z, energy_mp((z, z, z, z, z, z, z, z), a, bt, e), None, z, z

    def level(self, n: int) -> list[tuple]:
        """(σ, θ, g = dt/dσ, θ̇, b, v0) at σ_j = cos(jπ/n), j = 0..n."""
        with mpmath.workdps(self.work):
            fr = [Fraction(j, n) for j in range(n + 1)]
            # the tilt at −σ is the tilt at σ for the quadratic map: key by the σ ≥ 0 twin
            key = (lambda f: f) if self.root is None else (lambda f: min(f, 1 - f))
            new = sorted({key(f) for f in fr} - set(self.cache))
            if self.flat and Fraction(0) in new:
                new.remove(Fraction(0))
                self.cache[Fraction(0)] = self._flat_node()
            if new:
                pts = [self.theta(f) for f in new]
                smp = self.pot.sample([th for _, th in pts], self.work)
                for i, f in enumerate(new):
                    self.cache[f] = (pts[i][1], smp.U[i], smp.dU[i], smp.b[i], smp.v0[i])
            out = []
            for f in fr:
                th, U, dU, b, v = self.cache[key(f)]
                s, _ = self.theta(f)
                F = 2 * (self.E - U) / self.J
                if self.root is None:
                    span = self.end - self.theta0
                    if F <= 0:
                        raise PrecisionLossError("E - U vanishes on the way to the end")
                    g = abs(span) / 2 / mpmath.sqrt(F)
                    td = mpmath.sign(span) * mpmath.sqrt(F)
                else:
                    span = self.end - self.root
                    # at σ = 0 the limit of F/σ² (F' = −2U'/J at the root)
                    q = abs(2 * dU / self.J) * abs(span) if f == Fraction(1, 2) else F / (s * s)
                    if q <= 0:
                        raise PrecisionLossError("E - U vanishes on the way to the end")
                    g = 2 * abs(span) / mpmath.sqrt(q)
                    td = 2 * span * s / g
                out.append((s, th, g, td, b, v))
        return out


def _build(nodes: _Nodes, n: int, pot, forces: bool) -> EventPath:
    pts = nodes.level(n)
    work = nodes.work
    with mpmath.workdps(work):
        g = [p[2] for p in pts]
        sg = Chebyshev.from_lobatto(g)
        sgb = Chebyshev.from_lobatto([p[2] * p[4] for p in pts])
        sgv = Chebyshev.from_lobatto([p[2] * p[5] for p in pts])
        T, P, Q = sg.integral(), sgb.integral(), sgv.integral()
        phase = P.at_lobatto()
        w = Chebyshev.from_lobatto(
            [p[2] * p[5] * mpmath.expj(ph) for p, ph in zip(pts, phase, strict=True)]
        )
        W = w.integral()
        series = {
            "g": sg,
            "t": T,
            "phi": P,
            "psi": Q,
            "W": W,
            "b": Chebyshev.from_lobatto([p[4] for p in pts]),
            "v0": Chebyshev.from_lobatto([p[5] for p in pts]),
        }
        if forces:
            series["N"] = Chebyshev.from_lobatto(
                [contact_forces(pot, p[1], p[3], p[4], p[5], work)[0] for p in pts]
            )
        s0 = nodes.sigma0
        path = EventPath(
            theta_root=nodes.root,
            theta_end=nodes.end,
            theta0=nodes.theta0,
            sigma0=s0,
            duration=T(1) - T(s0),
            nodes=n,
            work=work,
            series=series,
            error={},
        )
    return path


def _ends(path: EventPath) -> dict:
    s0 = path.sigma0
    S = path.series
    return {
        "duration": path.duration,
        "phi": S["phi"](1) - S["phi"](s0),
        "psi": S["psi"](1) - S["psi"](s0),
        "x": S["W"](1) - S["W"](s0),
    }


def contact(path: EventPath, s):
    """x1 + i x2 at σ, from x = 0 and φ = 0 at σ0 (ẋ = −v0 e^{iφ})."""
    W, P = path.series["W"], path.series["phi"]
    return -mpmath.expj(-P(path.sigma0)) * (W(s) - W(path.sigma0))


def event_path(pot: EffectivePotential, tp: TurningPoints, dps: int) -> EventPath:
    """The Chebyshev series of the way from θ0 to ``tp.theta_end``, to `dps` digits (estimated).

    Parameters
    ----------
    pot : EffectivePotential
    tp : TurningPoints
        Of kind ``reaches_upright``, or ``falls_flat`` to θ = 0 with b ≡ 0 (roots to about
        2·dps digits).
    dps : int

    Returns
    -------
    EventPath

    Raises
    ------
    PrecisionLossError
        If the N/2- and N-point results disagree at 2048 points, or the end is θ → 0 with
        b ≢ 0.

    Examples
    --------
    >>> from heundisk import Disk
    >>> from heundisk import InitialState
    >>> from heundisk.motion.turning_points import turning_points
    >>> state = InitialState("1.0", "1", "-2", theta_dot0="-0.6")
    >>> pot = EffectivePotential(Disk.euler_toy(), state)
    >>> tp = turning_points(pot, digits=52)
    >>> path = event_path(pot, tp, 16)
    >>> tp.kind, path.sigma0 < 0, mpmath.nstr(path.duration, 10)
    ('reaches_upright', True, '1.373534247')
    """
    nodes = _Nodes(pot, tp, _work(dps))
    prev = _build(nodes, _N_MIN, pot, False)
    n = _N_MIN
    while n < _N_MAX:
        n *= 2
        cur = _build(nodes, n, pot, False)
        with mpmath.workdps(cur.work):
            a, b = _ends(cur), _ends(prev)
            scale = {
                "duration": abs(a["duration"]),
                "phi": max(abs(a["phi"]), abs(a["duration"])),
                "psi": max(abs(a["psi"]), abs(a["duration"])),
                "x": max(abs(a["x"]), abs(a["duration"])),
            }
            diffs = {k: abs(a[k] - b[k]) for k in a}
            if all(diffs[k] <= mpmath.mpf(10) ** -(dps + 2) * scale[k] for k in a):
                final = _build(nodes, n, pot, True)
                final.error = diffs
                return final
        prev = cur
    raise PrecisionLossError(
        f"the way to the end of the model did not converge to {dps} digits with {_N_MAX} points"
    )
