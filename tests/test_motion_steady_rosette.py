"""The rosette keys of a steady motion (issue 22 left them null): the contact circle itself.

For a steady motion ẋ = −v0 e^{i b t}: the contact point runs round the circle of centre
c = −i v0/b through the origin (b ≠ 0), or drifts with −v0 along x1 (b = 0). References: the
circle through three points of the motion's own time series (``Motion.at``, the closed form of
x(t) there), its slope x1(t)/t for straight rolling, and the SI values as the dimensionless
ones times r (m) and r sqrt(g/r) (m/s), with r = 0.1 m, g = 10 m/s^2 (sqrt(g/r) = 10 exactly,
so the SI state is exactly steady as well).
"""

import mpmath
import pytest

from heundisk import Disk, InitialState
from heundisk.motion import Motion
from heundisk.units import Units

DPS = 15
TOL = mpmath.mpf(10) ** (2 - DPS)  # values printed to DPS digits, compared after arithmetic
# a thick disk at pi/2: A = C = 2e, B = -4(beta + 1), so v0 = e (b^2 + 1)/(2 (beta + 1) b),
# 10/27 for the Euler toy at b = 3: an exactly steady circle with rational numbers
TOY = (Disk.euler_toy(), ("pi/2", 3, "10/27"))
SI = Units.si("0.1", "10")


def _circumcentre(z1, z2, z3):
    # the centre of the circle through three points of the plane
    w = (z3 - z1) / (z2 - z1)
    return (z2 - z1) * (w - abs(w) ** 2) / (2j * w.imag) + z1


def test_a_steady_circle_is_its_own_rosette():
    disk, (t, b, v) = TOY
    mo = Motion(disk, InitialState(t, b, v, theta_dot0=0), dps=DPS)
    s = mo.summary()
    assert s.kind == "steady", s.kind
    ts = mo.at([0, "0.4", "1.3"])
    x = [mpmath.mpc(a, c) for a, c in zip(ts.x1, ts.x2, strict=True)]
    ref = _circumcentre(*x)
    assert abs(s.rosette_centre - ref) < TOL * abs(ref), (s.rosette_centre, ref)
    assert abs(s.rosette_radius - abs(ref)) < TOL * abs(ref), s.rosette_radius
    assert s.drift_velocity == 0 and s.mean_precession == 3
    assert (s.rotation_number_phi, s.resonant, s.period) == (None, None, None)


def test_straight_rolling_drifts_with_the_rolling_rate():
    mo = Motion(Disk.thin(), InitialState("pi/2", 0, 2, theta_dot0=0), dps=DPS)
    s = mo.summary()
    ts = mo.at(["1.5"])
    slope = mpmath.mpc(ts.x1[0], ts.x2[0]) / mpmath.mpf("1.5")
    assert abs(s.drift_velocity - slope) < TOL, (s.drift_velocity, slope)
    assert s.rosette_centre is None and s.rosette_radius is None and s.mean_precession == 0


# the same states in SI: rates times sqrt(g/r) = 10 rad/s, written exactly
SI_STATES = {"circle": (TOY[0], ("pi/2", 30, "100/27")), "straight": (Disk.thin(), ("pi/2", 0, 20))}
DIMLESS = {"circle": TOY, "straight": (Disk.thin(), ("pi/2", 0, 2))}


@pytest.mark.parametrize("case", ["circle", "straight"])
def test_si_is_the_dimensionless_value_times_its_unit(case):
    disk, (t, b, v) = DIMLESS[case]
    one = Motion(disk, InitialState(t, b, v, theta_dot0=0), dps=DPS).summary()
    disk, (t, b, v) = SI_STATES[case]
    mo = Motion(disk, InitialState(t, b, v, theta_dot0=0), units=SI, dps=DPS)
    si = mo.summary()
    assert si.kind == "steady", si.kind
    r, k = mpmath.mpf("0.1"), 10
    assert abs(si.drift_velocity - one.drift_velocity * r * k) < TOL * 10, si.drift_velocity
    assert abs(si.mean_precession - one.mean_precession * k) < TOL * 10, si.mean_precession
    assert (mo.unit("drift_velocity_x1"), mo.unit("rosette_radius")) == ("m/s", "m")
    if case == "circle":
        err = abs(si.rosette_centre - one.rosette_centre * r)
        assert err < TOL * abs(si.rosette_centre), (si.rosette_centre, one.rosette_centre)
