r"""Trigonometric interpolation of smooth periodic functions at any precision.

A smooth 2π-periodic function sampled at N equispaced points :math:`u_j = 2\pi j/N` is
represented by its interpolating trigonometric polynomial :math:`\sum_{|k|<N/2} c_k e^{iku}`
(the Nyquist term is dropped: it is of the size of the interpolation error). For a function
analytic in a strip the coefficients and the trapezoidal rule :math:`2\pi c_0` converge
geometrically in N. The coefficients come from a radix-2 FFT in mpmath; evaluation uses Horner's
rule in :math:`z = e^{iu}`, in mpmath or, vectorised, in a numpy floating type.
"""

from __future__ import annotations

from collections.abc import Sequence

import mpmath
import numpy as np

from ..core.balls import arb_from_mpf, arb_to_mpf, flint_context

__all__ = ["Periodic", "fft", "ifft"]


def _to_acb(v):
    import flint

    z = mpmath.mpc(v)
    return flint.acb(arb_from_mpf(z.real), arb_from_mpf(z.imag))


def _from_acb(z):
    return mpmath.mpc(arb_to_mpf(z.real), arb_to_mpf(z.imag))


def fft(x: Sequence, inverse: bool = False) -> list:
    r"""Discrete Fourier transform :math:`X_k = \sum_j x_j e^{-2\pi i jk/N}` at mpmath's precision.

    Computed by flint's ``acb.dft`` (in a local flint precision context); midpoints returned.

    Examples
    --------
    >>> [complex(v) for v in fft([1, 0, 0, 0])]
    [(1+0j), (1+0j), (1+0j), (1+0j)]
    """
    import flint

    with flint_context(mpmath.mp.dps + 5):
        X = flint.acb.dft([_to_acb(v) for v in x], inverse)
    return [_from_acb(z) for z in X]


def ifft(X: Sequence) -> list:
    r"""Inverse of :func:`fft`: :math:`x_j = \frac1N\sum_k X_k e^{2\pi i jk/N}`."""
    return fft(X, inverse=True)


class Periodic:
    r"""The trigonometric interpolant :math:`f(u) = \sum_{k=-K}^{K} c_k e^{iku}` of samples.

    Parameters
    ----------
    samples : sequence of mpf or mpc
        Values at :math:`u_j = 2\pi j/N`, N a power of 2, computed at the caller's precision.

    Examples
    --------
    >>> with mpmath.workdps(30):
    ...     f = Periodic([1 / (2 + mpmath.cos(2 * mpmath.pi * j / 64)) for j in range(64)])
    ...     err = abs(2 * mpmath.pi * f.mean - 2 * mpmath.pi / mpmath.sqrt(3))
    >>> err < 1e-25
    True
    """

    def __init__(self, samples: Sequence):
        n = len(samples)
        X = fft(samples)
        self.K = n // 2 - 1
        # c_k for k = -K..K, stored at index k + K
        self.c = [X[k % n] / n for k in range(-self.K, self.K + 1)]

    @property
    def mean(self):
        """c_0, the mean value (the trapezoidal rule over the period, divided by 2π)."""
        return self.c[self.K]

    def tail(self) -> mpmath.mpf:
        """max |c_k| over the upper quarter of the spectrum (a convergence indicator)."""
        K = self.K
        return max(abs(self.c[K + k]) + abs(self.c[K - k]) for k in range(K // 2, K + 1))

    def _horner(self, coeffs, z):
        acc = mpmath.mpc(0)
        for c in reversed(coeffs):
            acc = acc * z + c
        return acc

    def _laurent(self, coeffs, u, shift=0):
        # sum_k coeffs[k+K] e^{i(k+shift)u}
        z = mpmath.expj(u)
        return self._horner(coeffs, z) * mpmath.expj((shift - self.K) * u)

    def value(self, u):
        """f(u) (complex; take ``.real`` for a real function)."""
        return self._laurent(self.c, u)

    def derivative(self, u):
        """f'(u)."""
        K = self.K
        return self._laurent([1j * (k - K) * c for k, c in enumerate(self.c)], u)

    def periodic_integral(self, u):
        r"""The periodic part of the antiderivative, :math:`\sum_{k\ne0} c_k e^{iku}/(ik)`."""
        K = self.K
        coeffs = [c / (1j * (k - K)) if k != K else mpmath.mpc(0) for k, c in enumerate(self.c)]
        return self._laurent(coeffs, u)

    def shifted_integral(self, u, kappa):
        r"""An antiderivative of :math:`f(u) e^{i\kappa u}`.

        It is :math:`\sum_k c_k e^{i(k+\kappa)u}/(i(k+\kappa))`; a term with k + κ = 0
        contributes :math:`c_k u`.
        """
        K = self.K
        out = mpmath.mpc(0)
        coeffs = []
        for k, c in enumerate(self.c):
            q = k - K + kappa
            if abs(q) < mpmath.mpf(10) ** (-mpmath.mp.dps // 2):
                out += c * u
                coeffs.append(mpmath.mpc(0))
            else:
                coeffs.append(c / (1j * q))
        return out + self._laurent(coeffs, u, kappa)

    def resonant(self, kappa, tol=1e-12):
        """The sum of the c_k with |k + κ| < `tol`: the part of f(u) e^{iκu} that is constant.

        Its antiderivative is that sum times u, which :meth:`coefficients_np` leaves out of
        the ``shifted_integral`` coefficients (a caller adds it; mpmath's
        :meth:`shifted_integral` includes it).
        """
        K = self.K
        return mpmath.fsum(c for k, c in enumerate(self.c) if abs(k - K + kappa) < tol)

    def coefficients_np(self, dtype, kind: str = "value", kappa=0):
        """Coefficients as a numpy complex array of the given real dtype (cached).

        Those of :meth:`value`, :meth:`derivative`, :meth:`periodic_integral` or
        :meth:`shifted_integral` (``kind``), k from -K' to K': the orders whose coefficients are
        below the dtype's resolution relative to the largest one are dropped (K' <= K).
        """
        key = (np.dtype(dtype).str, kind, str(kappa))
        cache = self.__dict__.setdefault("_np_cache", {})
        if key in cache:
            return cache[key]
        K = self.K
        vals = []
        for k, c in enumerate(self.c):
            q = k - K + kappa
            if kind == "value":
                v = c
            elif kind == "derivative":
                v = 1j * q * c
            elif q == 0 or (kind == "shifted_integral" and abs(q) < 1e-12):
                v = mpmath.mpc(0)
            else:
                v = c / (1j * q)
            vals.append(v)
        big = max(abs(v) for v in vals)
        floor = big * float(np.finfo(dtype).eps) * 1e-3
        keep = K
        while keep > 0 and abs(vals[K + keep]) < floor and abs(vals[K - keep]) < floor:
            keep -= 1
        ctype = np.result_type(dtype, np.complex64)
        out = np.empty(2 * keep + 1, dtype=ctype)
        for i, v in enumerate(vals[K - keep : K + keep + 1]):
            out[i] = _to_np(v.real, dtype) + 1j * _to_np(v.imag, dtype)
        cache[key] = out
        return out


def _to_np(x, dtype):
    if dtype == np.float64:
        return np.float64(float(x))
    return dtype(mpmath.nstr(x, 25, min_fixed=1, max_fixed=0))


def horner_np(coeffs: np.ndarray, u: np.ndarray, K: int | None = None, shift=0.0) -> np.ndarray:
    r"""Vectorised :math:`\sum_k a_k e^{i(k-K+s)u}` (s = `shift`) by Horner's rule.

    For a numpy coefficient array of length 2K + 1 (K taken from the array when not given).
    """
    if K is None or len(coeffs) != 2 * K + 1:
        K = (len(coeffs) - 1) // 2
    z = np.exp(1j * u)
    acc = np.zeros_like(z)
    for c in coeffs[::-1]:
        acc = acc * z + c
    return acc * np.exp(1j * (shift - K) * u)
