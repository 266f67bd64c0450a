r"""Hℓ in float64 at many points, each value with a **proven** bound of its error.

:func:`heung_float64` returns complex128 values and, for each, a float64 number B with
:math:`|\text{value} - H\ell(z)| \le B` (absolute). It is the fast path of
:func:`~heundisk.heun.function.heung` for plotting and tabulating: the points share Taylor
expansions, computed in ball arithmetic, and only the polynomials are evaluated in float64.

**Method.** Points are served, in the given order, by *centres* c: a centre is a point (the
first one it serves) whose state (Hℓ(c), Hℓ'(c)) is computed on the principal branch by the
ball path (:meth:`~heundisk.heun.continuation.Continuation.principal`), with its Taylor
coefficients :math:`c_k` up to N and the proven tail :math:`t` beyond N on :math:`|x| \le h`
(:meth:`~heundisk.heun.continuation.Continuation.series`, h the step of
:func:`~heundisk.heun.continuation.step_size` rounded down to a power of two: at most half the
distance to the nearest singular point); the polynomial is stored in t = x/h (coefficients
:math:`d_k = c_k h^k`, exact scaling, no overflow; t = fl(x)/h exactly). A point z is served
by a centre with :math:`|\hat x| \le h (1 - 2^{-40})`,
:math:`\hat x = \mathrm{fl}(z - c)`, and whose triangle (0, c, z) holds neither 1 nor a
(decided exactly): then [0, c] ∪ [c, z] is homotopic to [0, z] and the value is the principal
one. Otherwise z becomes a new centre.

**The bound** (u = 2⁻⁵³, IEEE double, round to nearest, numpy's complex product without
FMA, whose relative error is at most √5 u [Brent, Percival, Zimmermann, Math. Comp. 76
(2007)]). In the variable t, with :math:`S = \sum |\hat d_k| |\hat t|^k` and
:math:`T = \sum k |\hat d_k| |\hat t|^k`
(evaluated in float64; sums of positive terms, relative error ≤ (2N + 2)u),

* the tail: t (proven, in balls);
* the coefficients: :math:`|\hat d_k - d_k| \le r_k + 2u |d_k|` (the ball radius r_k and
  the conversion of each part of the midpoint to a double, within one ulp), at most
  :math:`\sum_k r_k + 2.02\, u S` (as :math:`|t|^k \le |\hat t|^k (1 + 2u)^k`);
* the argument: :math:`|\hat t - t| \le u |t|` (one rounding of each part of z − c), so
  :math:`|p(\hat t) - p(t)| \le u |t| \max |p'| \le 1.01\, u\, T`;
* Horner's scheme: each of its N steps multiplies and adds, a relative error of at most
  :math:`(1 + \sqrt5 u)(1 + u)` per step and term, hence
  :math:`|\mathrm{fl}(\hat p(\hat t)) - \hat p(\hat t)| \le 1.01\, N (\sqrt5 + 1) u\, S`
  (N (√5 + 1) u < 10⁻³ here);

and B is their sum, rounded up by a factor 1 + 2⁻⁴⁰ plus 10⁻³⁰⁰ (subnormal results). Nothing
is estimated; the tests check the bound against heung's proven 30 digits, and a wrong
coefficient is caught.

**Limits.** Values only (no derivative); z must be finite and off the cuts (z = 0 gives 1,
exactly); a value beyond
10³⁰⁰ in modulus raises :class:`~heundisk.errors.ParameterError` (use :func:`heung`). The
bound is absolute: near a zero of Hℓ the relative error is large, as it must be in float64.
"""

from __future__ import annotations

import math
from fractions import Fraction
from typing import Any

import numpy as np
from flint import arb

from ..core.balls import working_precision
from ..errors import ParameterError
from .continuation import Continuation, step_size
from .equation import Exact, HeunEquation

__all__ = ["heung_float64"]

_U = 2.0**-53
_BITS = 96
_BOUND_PREC = 64


class _Centre:
    """One Taylor expansion: float64 coefficients, their moduli and the proven error parts."""

    def __init__(self, cont: Continuation, c: Exact):
        y = cont.principal(c)
        _R, h = step_size(cont.eq, c)
        # the radius rounded down to a power of two: t = x / h is then exact in float64, and
        # the scaled coefficients c_k h^k cannot overflow (|c_k| h^k <= K (k+1)^s 2^-k)
        self.h = 2.0 ** math.floor(math.log2(h))
        self.c = complex(c)
        with working_precision(_BOUND_PREC):
            reach = arb(self.h)
        ((coeffs, tv, _td),) = cont.series(c, [y], reach)
        scaled = [x * arb(self.h) ** k for k, x in enumerate(coeffs)]  # exact: h is 2^m
        self.coef = np.array([complex(float(x.real.mid()), float(x.imag.mid())) for x in scaled])
        with working_precision(_BOUND_PREC):
            fixed = tv
            for x in scaled:  # the ball radii, summed at |t| <= 1
                fixed += arb(x.real.rad()) + arb(x.imag.rad())
            self.fixed = float(arb(fixed.upper()).mid()) * (1 + 2.0**-40)
        self.absc = np.abs(self.coef)

    def evaluate(self, x: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """Values at the offsets x (float64, |x| <= h) and the bound of each (module docstring)."""
        t = x / self.h  # exact: a power of two
        n = len(self.coef) - 1
        p = np.full(t.shape, self.coef[n], dtype=complex)
        at = np.abs(t)
        S = np.full(t.shape, self.absc[n])
        T = np.full(t.shape, n * self.absc[n])
        for k in range(n - 1, -1, -1):
            p = p * t + self.coef[k]
            S = S * at + self.absc[k]
            T = T * at + k * self.absc[k]
        T = T * at  # T was sum k |d_k| |t|^(k-1)
        sums = 1 + (2 * n + 4) * _U  # the float sums of positive terms, rounded up
        horner = 1.01 * n * (math.sqrt(5) + 1) * _U
        bound = self.fixed + (S * sums) * (2.02 * _U + horner) + 1.01 * _U * T * sums
        return p, bound * (1 + 2.0**-40) + 1e-300


def heung_float64(
    a: object,
    q: object,
    alpha: object,
    beta: object,
    gamma: object,
    delta: object,
    z: Any,
) -> tuple[np.ndarray, np.ndarray]:
    r"""Hℓ(a, q; α, β, γ, δ; z) in float64 at every z, and a proven bound of each error.

    Parameters
    ----------
    a, q, alpha, beta, gamma, delta : number or str
        As for :func:`~heundisk.heun.function.heung` (read exactly).
    z : array_like of complex
        The points (a float is its exact binary value), off the cuts [1, ∞) and a·[1, ∞).

    Returns
    -------
    values : numpy.ndarray of complex128
        Hℓ on the principal branch.
    bounds : numpy.ndarray of float64
        Proven: ``abs(values - Hl(z)) <= bounds`` (module docstring).

    Examples
    --------
    >>> import mpmath, numpy as np
    >>> from heundisk.heun import heung
    >>> zs = np.linspace(-3, 3, 7) + 0.5j
    >>> v, b = heung_float64(2, "3/4", "1/2", "3/2", "1/3", "7/3", zs)
    >>> ref = heung(2, "3/4", "1/2", "3/2", "1/3", "7/3", list(zs), dps=30)
    >>> all(abs(complex(r) - x) <= e for r, x, e in zip(ref, v, b))
    True
    >>> bool(np.all(b < 1e-13 * np.abs(v)))
    True
    """
    eq = HeunEquation.read(a, q, alpha, beta, gamma, delta)
    try:
        zs = np.atleast_1d(np.asarray(z, dtype=complex))
    except (TypeError, ValueError):
        raise ParameterError("z", repr(z), "an array of complex numbers") from None
    if zs.ndim != 1:
        raise ParameterError("z", f"an array of shape {zs.shape}", "a 1-d array")
    exact = []
    for i, w in enumerate(zs):
        if not (math.isfinite(w.real) and math.isfinite(w.imag)):
            raise ParameterError(f"z[{i}]", repr(complex(w)), "a finite complex number")
        x = Exact(Fraction(float(w.real)), Fraction(float(w.imag)))
        if eq.on_cut(x):
            raise ParameterError(f"z[{i}]", str(x), "a point off the cuts [1,inf), a*[1,inf)")
        exact.append(x)
    values = np.empty(len(zs), dtype=complex)
    bounds = np.empty(len(zs))
    with working_precision(_BITS + 16):
        cont = Continuation(eq, _BITS)
        centres: list[_Centre] = []
        exacts: list[Exact] = []
        owner = np.empty(len(zs), dtype=int)
        where = np.empty(0, dtype=complex)
        reach = np.empty(0)
        for i, x in enumerate(exact):
            if x.abs2() == 0:  # Hl(0) = 1; 0 is a singular point, no centre there
                owner[i] = -1
                continue
            k = -1
            if len(centres):
                d = np.abs(zs[i] - where)
                for j in np.flatnonzero(d <= reach)[np.argsort(d[d <= reach])][:3].tolist():
                    if cont._fan_ok([exacts[j], x]):
                        k = j
                        break
            if k < 0:
                centres.append(_Centre(cont, x))
                exacts.append(x)
                where = np.append(where, centres[-1].c)
                reach = np.append(reach, centres[-1].h * (1 - 2.0**-40))  # |x| <= h
                k = len(centres) - 1
            owner[i] = k
    for k, centre in enumerate(centres):
        idx = np.flatnonzero(owner == k)
        off = zs[idx] - centre.c
        values[idx], bounds[idx] = centre.evaluate(off)
    values[owner == -1], bounds[owner == -1] = 1.0, 0.0
    big = ~(np.abs(values) < 1e300) | ~np.isfinite(bounds)
    if np.any(big):
        i = int(np.flatnonzero(big)[0])
        raise ParameterError(f"z[{i}]", repr(complex(zs[i])), "a point where |Hl| < 1e300")
    return values, bounds
