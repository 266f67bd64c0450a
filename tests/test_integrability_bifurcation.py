"""The energy–momentum data: steady motions are critical points of the reduced potential on
their level set of (p, q), minima exactly where the steady module says ω² > 0."""

import mpmath
import pytest

from heundisk import Disk, InitialState, ParameterError
from heundisk.integrability.bifurcation import bifurcation
from heundisk.motion import EffectivePotential


@pytest.fixture(scope="module", params=[Disk.thin(), Disk.euler_toy()], ids=["thin", "toy"])
def data(request):
    return bifurcation(request.param, points=4, tilts=("pi/6", "5*pi/12"), dps=15)


def test_families_and_marked_points(data):
    fams = {r.family for r in data.rows}
    assert fams == {"circles", "straight", "spinning"}
    rest, crit = data.points
    disk = data.disk
    with mpmath.workdps(30):
        t = mpmath.mpf(rest.theta)
        height = mpmath.sin(t) + disk.e * mpmath.cos(t) / 2  # the centre of mass, independent
        assert abs(mpmath.mpf(rest.energy) - height) < mpmath.mpf(10) ** -13
    straight = [r for r in data.rows if r.family == "straight"]
    vc = float(crit.v0)
    for r in straight:  # straight rolling changes stability at the critical spin
        assert r.stable == (float(r.v0) > vc), r.cells()
    for r in data.rows:
        assert r.stable == (float(r.omega2) > 0)


def test_steady_rows_are_critical_points_of_the_reduced_potential(data):
    # independent of the steady module: U(theta) along the state's own invariant curve
    # (heundisk.solve through EffectivePotential), its slope at the steady tilt vanishes and its
    # curvature has the sign of omega2
    rows = [r for r in data.rows if r.family == "circles"][::3]
    h = mpmath.mpf(10) ** -6
    for r in rows:
        pot = EffectivePotential(data.disk, InitialState(r.theta, r.b, r.v0, theta_dot0=0))
        with mpmath.workdps(30):
            t = mpmath.mpf(r.theta)
            s = pot.sample([t - h, t, t + h], dps=30)
            scale = abs(s.dU[0]) + abs(s.dU[2])
            assert abs(s.dU[1]) < mpmath.mpf(10) ** -12 * (1 + scale / h), r.cells()
            curvature = (s.dU[2] - s.dU[0]) / (2 * h)
            assert (curvature > 0) == r.stable, (r.cells(), mpmath.nstr(curvature, 5))


def test_the_check_can_fail():
    # a circle's b with the v0 of another tilt is not steady: its slope U' is far from 0
    d = bifurcation(Disk.euler_toy(), points=2, tilts=("pi/6", "pi/3"), dps=15)
    circles = [r for r in d.rows if r.family == "circles"]
    a, b = circles[0], circles[-1]  # tilts pi/6 and pi/3
    pot = EffectivePotential(d.disk, InitialState(a.theta, a.b, b.v0, theta_dot0=0))
    with mpmath.workdps(30):
        s = pot.sample([mpmath.mpf(a.theta)], dps=30)
        assert abs(s.dU[0]) > mpmath.mpf(10) ** -3


@pytest.mark.parametrize(("kw", "name"), [({"points": 1}, "points"), ({"b_max": 0}, "b_max")])
def test_bad_arguments(kw, name):
    with pytest.raises(ParameterError, match=name):
        bifurcation(Disk.thin(), **kw)
