"""The float64 table path against the ball path at 25 digits on the same double θ."""

import mpmath
import numpy as np
import pytest

from heundisk import Disk, ParameterError
from heundisk.frobenius import evaluate, evaluate_float64


@pytest.mark.parametrize("disk", [Disk.euler_toy(), Disk.thin(), Disk.cylinder(2)])
@pytest.mark.parametrize("pq", [(1.0, 0.0), (0.7, -0.3)])
def test_float64_matches_mp_path(disk, pq):
    th = np.concatenate([np.geomspace(1e-8, 0.1, 40), np.linspace(0.1, np.pi / 2, 300)])
    b, db = evaluate_float64(disk, th, *pq)
    ref = evaluate(
        disk, [mpmath.mpf(float(x)) for x in th], mpmath.mpf(pq[0]), mpmath.mpf(pq[1]), dps=25
    )
    rb = np.array([float(r[0]) for r in ref])
    rd = np.array([float(r[1]) for r in ref])
    # relative to the size of the terms combined, |p b1| + |q b2| (near a zero crossing of b
    # the float64 rounding of tan(θ/2) alone is worth an ulp of that size, not of b)
    mths = [mpmath.mpf(float(x)) for x in th]
    r1 = evaluate(disk, mths, 1, 0, dps=20)
    r2 = evaluate(disk, mths, 0, 1, dps=20)
    p, q = pq
    pairs = list(zip(r1, r2, strict=True))
    sb = np.array([abs(p * float(a[0])) + abs(q * float(c[0])) for a, c in pairs])
    sd = np.array([abs(p * float(a[1])) + abs(q * float(c[1])) for a, c in pairs])
    assert np.max(np.abs(b - rb) / sb) <= 1e-15
    assert np.max(np.abs(db - rd) / sd) <= 1e-15
    if pq[1] == 0:  # b1 > 0 has no zero: plain relative error
        assert np.max(np.abs(b - rb) / np.abs(rb)) <= 1e-15


def test_float64_shape_order_and_bad_input():
    disk = Disk.euler_toy()
    th = np.array([[1.5, 0.01], [0.3, np.pi / 2]])
    b, _ = evaluate_float64(disk, th)
    b2, _ = evaluate_float64(disk, th.ravel()[::-1].copy())
    assert b.shape == (2, 2) and np.array_equal(b.ravel()[::-1], b2)
    for bad in ([0.0], [2.0], [np.nan]):
        with pytest.raises(ParameterError):
            evaluate_float64(disk, np.array(bad))
