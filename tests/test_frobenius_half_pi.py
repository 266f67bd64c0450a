"""θ = π/2 (t = 1, on the circle of convergence of the t = 0 series): the continued values against
direct summation at a nearby θ (t = 1/2, well inside) followed by mpmath's Taylor ODE integrator
(odefun) on Eq. (21) up to π/2."""

import mpmath
import pytest
from _frobenius_reference import direct_sum, mp_const

from heundisk import Disk
from heundisk.frobenius import evaluate, log_solution, regular_solution

DPS = 30


def reference_at_half_pi(disk, p, q):
    with mpmath.workdps(DPS + 15):
        g, d = mp_const(disk.gamma), mp_const(disk.delta)
        t0 = mpmath.mpf("0.5")
        b, bt = direct_sum(disk, t0, DPS + 15, p, q)
        th0 = 2 * mpmath.atan(t0)
        db = bt * (1 + t0 * t0) / 2

        def F(th, y):
            cot = mpmath.cot(th)
            return [y[1], -3 * cot * y[1] + (g + d * cot) * y[0]]

        sol = mpmath.odefun(F, th0, [b, db])
        return sol(mpmath.pi / 2)


@pytest.mark.parametrize(
    "disk, pq",
    [(Disk.euler_toy(), (1, 0)), (Disk.euler_toy(), (0, 1)), (Disk.thin(), ("0.7", "-0.3"))],
)
def test_half_pi_against_summation_plus_ode(disk, pq):
    ref_b, ref_db = reference_at_half_pi(disk, *pq)
    ((b, db),) = evaluate(disk, ["pi/2"], *pq, dps=DPS)
    tol = mpmath.mpf(10) ** (-DPS + 1)
    assert abs(b - ref_b) <= tol * abs(ref_b)
    assert abs(db - ref_db) <= tol * abs(ref_db)


def test_single_point_api_at_half_pi_and_tiny_and_pi_6():
    toy = Disk.euler_toy()
    for th in ("pi/2", "1e-8", "pi/6"):
        b1, db1 = regular_solution(toy, th, dps=25)
        b2, db2 = log_solution(toy, th, dps=25)
        with mpmath.workdps(25):
            x = mpmath.mpf(th) if "pi" not in th else mpmath.pi / (2 if th == "pi/2" else 6)
        # Abel: W sin^3 θ = −8 (see test_frobenius_wronskian) — a cheap consistency check here
        with mpmath.workdps(25):
            W = (b1 * db2 - b2 * db1) * mpmath.sin(x) ** 3
        assert abs(W + 8) < mpmath.mpf(10) ** -15
