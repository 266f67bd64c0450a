"""Residuals of Eq. (21) in θ and of Eq. (24) in t at 50 digits, the derivatives taken
numerically (central differences at higher precision), so independent of the series."""

import mpmath
import pytest
from _frobenius_reference import mp_const

from heundisk import Disk
from heundisk.frobenius import evaluate

CASES = [(1, 0), (0, 1), ("0.7", "-0.3")]
THETAS = ["0.05", "0.3", "pi/6", "1.2", "1.5"]


@pytest.mark.parametrize("pq", CASES)
def test_residual_21(pq):
    disk = Disk.euler_toy()
    f = lambda th: evaluate(disk, [th], *pq, dps=110)[0]  # noqa: E731
    with mpmath.workdps(50):
        g, d = mp_const(disk.gamma), mp_const(disk.delta)
        for th in THETAS:
            x = mpmath.mpf(th) if th != "pi/6" else mpmath.pi / 6
            b, db = f(x)
            h = mpmath.mpf("1e-25")
            d1 = mpmath.diff(lambda y: f(y)[0], x, h=h)
            d2 = mpmath.diff(lambda y: f(y)[1], x, h=h)
            res = d2 + 3 * mpmath.cot(x) * db - (g + d * mpmath.cot(x)) * b
            scale = abs(d2) + abs(3 * mpmath.cot(x) * db) + abs((g + d * mpmath.cot(x)) * b)
            assert abs(res) <= mpmath.mpf(10) ** -45 * scale
            assert abs(d1 - db) <= mpmath.mpf(10) ** -45 * (abs(db) + abs(b))


@pytest.mark.parametrize("pq", CASES)
def test_residual_24(pq):
    disk = Disk.cylinder("0.3")

    def b_of_t(t):
        with mpmath.workdps(120):
            return evaluate(disk, [2 * mpmath.atan(t)], *pq, dps=110)[0][0]

    with mpmath.workdps(50):
        g, d = mp_const(disk.gamma), mp_const(disk.delta)
        for t in ("0.1", "0.45", "0.8", "0.99"):
            t = mpmath.mpf(t)
            h = mpmath.mpf("1e-20")
            b = b_of_t(t)
            b1 = mpmath.diff(b_of_t, t, 1, h=h)
            b2 = mpmath.diff(b_of_t, t, 2, h=h)
            terms = [
                t * (1 + t * t) ** 2 * b2,
                (3 - t * t) * (1 + t * t) * b1,
                -(4 * g * t - 2 * d * t * t + 2 * d) * b,
            ]
            assert abs(sum(terms)) <= mpmath.mpf(10) ** -35 * sum(abs(x) for x in terms)
