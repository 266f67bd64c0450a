"""Planar disk (e = 0, δ = 0): (24) is invariant under t → −t, so b1 and the non-log part of b2
are even in t (odd coefficients vanish), and a thin cylinder tends to the planar disk."""

from fractions import Fraction

import mpmath
from _frobenius_reference import direct_sum

from heundisk import Disk
from heundisk.frobenius import evaluate, log_coefficients_exact, regular_coefficients_exact


def test_odd_coefficients_vanish_exactly():
    for disk in (Disk.thin(), Disk.hoop()):
        assert disk.delta == 0
        c = regular_coefficients_exact(disk.gamma, disk.delta, 30)
        _, d = log_coefficients_exact(disk.gamma, disk.delta, 30)
        assert all(x == 0 for x in c[1::2]) and all(x == 0 for x in d[1::2])
        assert all(x != 0 for x in c[0::2])


def test_thin_cylinder_tends_to_planar_disk():
    base = Disk.thin()
    prev = None
    for k in (3, 6, 9):
        e = Fraction(1, 10**k)
        near = Disk(base.alpha, base.beta, e)
        r_near = evaluate(near, ["0.3", "pi/2"], "0.7", "-0.3", dps=30)
        r_flat = evaluate(base, ["0.3", "pi/2"], "0.7", "-0.3", dps=30)
        gap = max(abs(a[0] - b[0]) for a, b in zip(r_near, r_flat, strict=True))
        assert (
            gap < 100 * mpmath.mpf(near.delta.numerator) / near.delta.denominator
        )  # first order in δ
        if prev is not None:
            assert gap < prev / 100
        prev = gap


def test_planar_values_against_direct_summation():
    disk = Disk.hoop()
    t = mpmath.mpf("0.4")
    with mpmath.workdps(40):
        th = 2 * mpmath.atan(t)
    ((b, db),) = evaluate(disk, [th], 1, "2/3", dps=35)
    ref_b, ref_bt = direct_sum(disk, t, 40, 1, Fraction(2, 3))
    with mpmath.workdps(40):
        assert abs(b - ref_b) < mpmath.mpf(10) ** -34 * abs(ref_b)
        assert abs(db - ref_bt * (1 + t * t) / 2) < mpmath.mpf(10) ** -34 * abs(db)
