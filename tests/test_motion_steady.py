"""Steady motions (theta constant): classification, forces and the contact circle.

References: the steady condition theta'' = 0 solved for the spin from the generated right-hand
side of (5)-(10), and the thin disk whose centre of mass is at
rest, b^2 = g/(alpha r sin theta), psi' = -b cos theta (closed form, exact in the model).
"""

import mpmath
import pytest

from heundisk import Disk, InitialState
from heundisk.motion import Motion

DIGITS = 60


def _steady_spin(disk, theta0, b0) -> str:
    """v0 with theta'' = 0 at (theta0, b0, theta_dot = 0), from the generated right-hand side
    of (5)-(10) (linear in v0): independent of the energy integral and the turning points."""
    from heundisk.equations._numeric import time_rhs_mp

    with mpmath.workdps(DIGITS + 10):
        a, bt, e = (
            mpmath.mpf(q.numerator) / q.denominator for q in (disk.alpha, disk.beta, disk.e)
        )
        th, b = mpmath.mpf(theta0), mpmath.mpf(b0)

        def acc(v):
            return time_rhs_mp(0, (th, 0, 0, 0, b, v, 0, 0), a, bt, e)[3]

        a0, a1 = acc(0), acc(1)
        return mpmath.nstr(-a0 / (a1 - a0), DIGITS)


def _thin_centre_at_rest(theta0: str):
    with mpmath.workdps(DIGITS + 5):
        th = mpmath.mpf(theta0)
        b = mpmath.sqrt(1 / (mpmath.mpf(1) / 4 * mpmath.sin(th)))
        return mpmath.nstr(b, DIGITS), mpmath.nstr(-b * mpmath.cos(th), DIGITS)


def test_thin_disk_with_its_centre_at_rest_is_steady():
    b0, v0 = _thin_centre_at_rest("1.0")
    s = Motion(Disk.thin(), InitialState("1.0", b0, v0, theta_dot0=0), dps=30).summary()
    assert s.kind == "steady"
    assert s.period is None
    assert s.theta_min == s.theta_max
    # the centre of mass at rest: the table carries the weight, no friction is needed
    assert abs(s.normal_force_min - 1) < mpmath.mpf(10) ** -28
    assert abs(s.friction_ratio_max) < mpmath.mpf(10) ** -28


def test_thin_disk_contact_point_circles_the_resting_centre():
    b0, v0 = _thin_centre_at_rest("1.0")
    mo = Motion(Disk.thin(), InitialState("1.0", b0, v0, theta_dot0=0), dps=30)
    ser = mo.at(["0", "0.7", "3.1", "1e6"])
    with mpmath.workdps(30):
        c = mpmath.mpc(0, mpmath.cos(1))  # the centre of mass: x + y = (0, cos theta) at t = 0
        for x1, x2, th in zip(
            ser.columns["x1"], ser.columns["x2"], ser.columns["theta"], strict=True
        ):
            assert abs(abs(mpmath.mpc(x1, x2) - c) - mpmath.cos(1)) < mpmath.mpf(10) ** -25
            assert th == mpmath.mpf(1)


def test_a_steady_motion_of_a_thick_disk():
    toy = Disk.euler_toy()
    v0 = _steady_spin(toy, "1.2", "2")
    s = Motion(toy, InitialState("1.2", "2", v0, theta_dot0=0), dps=30).summary()
    assert s.kind == "steady"
    assert abs(s.normal_force_min - 1) < mpmath.mpf(10) ** -28  # height constant: N = M g


@pytest.mark.parametrize("offset", ["1e-6", "-1e-3"])
def test_off_the_steady_spin_the_tilt_nutates(offset):
    # the check can fail: a spin off the steady one is not classified steady
    toy = Disk.euler_toy()
    v0 = _steady_spin(toy, "1.2", "2")
    with mpmath.workdps(DIGITS):
        v0 = mpmath.nstr(mpmath.mpf(v0) + mpmath.mpf(offset), DIGITS)
    s = Motion(toy, InitialState("1.2", "2", v0, theta_dot0=0), dps=16).summary()
    assert s.kind == "nutation"
    assert s.theta_min < s.theta_max


def test_agrees_with_the_steady_module_and_its_small_nutation_period():
    # heundisk.steady: closed forms of the steady condition and of the nutation omega^2 along
    # the invariant curve, in proven balls (an independent derivation)
    from heundisk.steady import from_b

    toy = Disk.euler_toy()
    m = from_b(toy, "1.0", "2", dps=40)
    v0 = mpmath.nstr(m.v0, 40)
    assert (
        Motion(toy, InitialState("1.0", "2", v0, theta_dot0=0), dps=30).summary().kind == "steady"
    )
    # small nutations about it: the period tends to 2 pi / omega, the defect ~ amplitude^2
    defect = {}
    for rate in ("1e-3", "1e-4"):
        s = Motion(toy, InitialState("1.0", "2", v0, theta_dot0=rate), dps=20).summary()
        assert s.kind == "nutation"
        with mpmath.workdps(40):
            defect[rate] = s.period * m.omega / (2 * mpmath.pi) - 1
    assert abs(defect["1e-4"]) < 1e-9
    assert 90 < defect["1e-3"] / defect["1e-4"] < 110  # the check can fail: it sees amplitude


def test_steady_contact_point_runs_on_the_circle_of_the_steady_module():
    from heundisk.steady import from_b

    toy = Disk.euler_toy()
    m = from_b(toy, "1.2", "0.8", dps=40)
    mo = Motion(toy, InitialState("1.2", "0.8", mpmath.nstr(m.v0, 40), theta_dot0=0), dps=30)
    c = mo.at(["0", "1.3", "2.9", "7.7"]).columns
    with mpmath.workdps(30):
        pts = [mpmath.mpc(a, b) for a, b in zip(c["x1"], c["x2"], strict=True)]
        # the circumcentre of three points, then all four at the steady module's radius
        z1, z2, z3 = pts[:3]
        w = (z3 - z1) / (z2 - z1)
        centre = z1 + (z2 - z1) * (w - abs(w) ** 2) / (w - mpmath.conj(w))
        for z in pts:
            assert abs(abs(z - centre) - m.contact_radius) < mpmath.mpf(10) ** -25
