"""An arbitrary-precision Taylor integrator for linear systems y' = M(x) y, in ball arithmetic.

Independent of the series solutions of (24): it expands the *coefficients* M(x) of the system
around each step's centre (python-flint ``arb_series``, so sin, cos and division of power series
are done in C) and solves for the Taylor coefficients of y by Picard iteration, one order per
iteration. Rounding errors are tracked rigorously by the balls. The truncation error is an
*estimate*, not a proof: a Cauchy bound |y_n| <= K R^-n with R the known radius of convergence
(the distance from the centre to the nearest singular point of M), K fitted to the last quarter
of the computed coefficients, times a safety factor 8, is added to the radius. What backs the
integrator's digits beyond that estimate is its agreement with the two special-function
methods (tests/test_three_methods_agree.py).
"""

from __future__ import annotations

import math
from collections.abc import Callable, Sequence

import flint

__all__ = ["MatrixSeries", "taylor_solve"]

MatrixSeries = Callable[[flint.arb_series], Sequence[Sequence[flint.arb_series]]]
"""Given the series ``x = c + s``, return the matrix ``M(c + s)`` as arb_series entries."""


def _step_series(
    matrix: MatrixSeries, centre: flint.arb, y0: list[flint.arb], order: int
) -> list[flint.arb_series]:
    old_cap = flint.ctx.cap
    try:
        # series functions (sin, 1/x, ...) truncate at ctx.cap, not at their argument's length
        flint.ctx.cap = order
        x = flint.arb_series([centre, 1], prec=order)
        M = matrix(x)
    finally:
        flint.ctx.cap = old_cap
    dim = len(y0)
    Mc = [
        [M[i][j].coeffs() + [flint.arb(0)] * (order - M[i][j].length()) for j in range(dim)]
        for i in range(dim)
    ]
    # (n+1) y_{n+1} = sum_k M_k y_{n-k}: each coefficient once, so ball radii do not compound
    Y = [[v] for v in y0]
    for n in range(order - 1):
        for i in range(dim):
            acc = flint.arb(0)
            for j in range(dim):
                mij, yj = Mc[i][j], Y[j]
                acc += sum((mij[k] * yj[n - k] for k in range(n + 1)), flint.arb(0))
            Y[i].append(acc / (n + 1))
    return [flint.arb_series(c, prec=order) for c in Y]


def _evaluate(series: flint.arb_series, s: flint.arb) -> tuple[flint.arb, flint.arb]:
    poly = flint.arb_poly(series.coeffs())
    return poly(s), poly.derivative()(s)


def taylor_solve(
    matrix: MatrixSeries,
    x0: flint.arb,
    y0: Sequence[flint.arb],
    targets: Sequence[flint.arb],
    radius: Callable[[flint.arb], float],
    digits: int,
    ratio: float = 0.5,
) -> list[list[flint.arb]]:
    """Solve y' = M(x) y from y(x0) = y0 and return y at every target (in the given order).

    Parameters
    ----------
    matrix : callable
        ``matrix(x)`` with ``x`` an arb_series ``c + s``: the matrix M(c + s) as a nested sequence
        of arb_series, built with arb_series arithmetic and functions (sin, cos, ...).
    x0 : flint.arb
        Start.
    y0 : sequence of flint.arb
        Initial values.
    targets : sequence of flint.arb
        Where y is wanted, on either side of `x0`.
    radius : callable
        ``radius(c)``: a lower bound of the distance from c to the nearest singular point of M.
    digits : int
        Decimal digits of the truncation error, relative to the size of y (the caller adds guard
        digits for the growth of y).
    ratio : float
        Step length as a fraction of the radius; the truncation error is about ``ratio**order``.

    Returns
    -------
    list of list of flint.arb
        ``y`` at each target. Balls include the rounding errors and the truncation bound.

    Examples
    --------
    y1' = y2/sin x, y2' = -y1/sin x has the solution (cos L, -sin L), L = log tan(x/2):

    >>> import flint, math
    >>> from heundisk._flint import flint_context
    >>> with flint_context(40):
    ...     M = lambda x: [[0 * x, 1 / x.sin()], [-1 / x.sin(), 0 * x]]
    ...     L = lambda x: (x / 2).tan().log()
    ...     x0 = flint.arb(1)
    ...     (y,) = taylor_solve(M, x0, [L(x0).cos(), -L(x0).sin()], [flint.arb("0.01")],
    ...                         radius=lambda c: float(c.mid()), digits=35)
    ...     err = abs(y[0] - L(flint.arb("0.01")).cos())
    >>> float(err.mid()) < 1e-33
    True
    """
    order = math.ceil((digits + 3) / math.log10(1 / ratio)) + 4
    y0 = list(y0)
    results: dict[int, list[flint.arb]] = {}
    for direction in (1, -1):
        idx = [i for i, t in enumerate(targets) if (t > x0 if direction > 0 else not t > x0)]
        idx.sort(key=lambda i: float(targets[i].mid()) * direction)
        centre, y = x0, y0
        k = 0
        while k < len(idx):
            h = ratio * radius(centre)
            series = _step_series(matrix, centre, y, order)
            # every target within this step is read off the series (dense output for free)
            while k < len(idx) and abs(float((targets[idx[k]] - centre).mid())) <= h:
                s = targets[idx[k]] - centre
                results[idx[k]] = [_bounded(ser, s, h, ratio) for ser in series]
                k += 1
            if k == len(idx):
                break
            step = flint.arb(direction * h)
            centre = centre + step
            y = [_bounded(ser, step, h, ratio) for ser in series]
    return [results[i] for i in range(len(targets))]


def _bounded(series: flint.arb_series, s: flint.arb, h: float, ratio: float) -> flint.arb:
    """Value of the truncated series at s, its radius widened by a bound on the tail.

    With the radius of convergence R = h/ratio, Cauchy's estimate |y_n| <= K R^-n is fitted to
    the last computed coefficients (K from the largest |y_n| R^n over the last quarter), so the
    tail beyond `order` is at most K (|s|/R)^order / (1 - |s|/R).
    """
    coeffs = series.coeffs()
    n = len(coeffs)
    R = flint.arb(h / ratio)
    K = flint.arb(0)
    for j in range(max(0, 3 * n // 4), n):
        # in arb, not float: the coefficients reach 10^±300 and beyond at high precision
        K = K.union(abs(coeffs[j]).upper() * R**j) if j else K
    q = abs(s.mid()) / R
    tail = (K.upper() * q**n / (1 - q) * 8).upper()  # factor 8: slack for the fit of K
    value = flint.arb_poly(coeffs)(s)
    return value + flint.arb(0, tail)
