"""A planar disk falling onto its other face (θ → π): summary and time series (issue 20 left it).

b = v0 = 0: the disk pivots about its fixed contact point, a compound pendulum with the centre
at height sin θ and J = α + 1 about the pivot (tests/test_motion_edges.py has the same model
for θ → 0). References, independent of heundisk's quadratures and of the mirror image it uses:
the time to π by mpmath.quad, θ(t) by mpmath.odefun (Taylor series) of J θ̈ = −cos θ, and the
normal force N = 1 + d²(sin θ)/dt² = 1 − cos²θ/J − sin θ θ̇².
"""

import mpmath
import pytest

from heundisk import Disk, InitialState
from heundisk.cli import main
from heundisk.motion import Motion

DPS = 20
TOL = 4 * mpmath.mpf(10) ** -DPS  # 20 digits asked (estimated): 4x margin
J = mpmath.mpf(5) / 4  # thin disk: alpha = 1/4


def _time_to_pi(theta0, rate0):
    """The time to θ = π, with sin a − sin θ = 2 cos((a + θ)/2) sin((a − θ)/2) (no cancellation
    near the turning point a) and θ = a + u² there (a smooth integrand for tanh-sinh)."""
    with mpmath.workdps(2 * DPS + 20):
        t0, w0 = mpmath.mpf(theta0), mpmath.mpf(rate0)
        E = J * w0**2 / 2 + mpmath.sin(t0)
        a = t0 if w0 == 0 else mpmath.pi - mpmath.asin(E)  # the turning point (from rest: t0)

        def dt(u):  # dθ/θ̇ with θ = a + u², dθ = 2u du
            gap = -2 * mpmath.cos(a + u * u / 2) * mpmath.sin(u * u / 2)  # sin a − sin θ
            return 2 * u / mpmath.sqrt(2 * gap / J)

        total = mpmath.quad(dt, [0, mpmath.sqrt(mpmath.pi - a)])
        if w0 < 0:  # down to the turning point first
            total += mpmath.quad(dt, [0, mpmath.sqrt(t0 - a)])
        return total


def _pendulum(theta0, rate0, times):
    with mpmath.workdps(DPS + 15):
        f = mpmath.odefun(
            lambda t, y: [y[1], -mpmath.cos(y[0]) / J], 0, [mpmath.mpf(theta0), mpmath.mpf(rate0)]
        )
        return [f(mpmath.mpf(t)) for t in times]


@pytest.mark.parametrize(("theta0", "rate0"), [("2.5", 0), ("2", "-0.3")], ids=["rest", "down"])
def test_the_time_to_the_other_face(theta0, rate0):
    s = Motion(Disk.thin(), InitialState(theta0, 0, 0, theta_dot0=rate0), dps=DPS).summary()
    assert s.kind == "falls_flat" and s.theta_max is None, s
    ref = _time_to_pi(theta0, rate0)
    assert abs(s.time_to_flat - ref) <= TOL * ref, (s.time_to_flat, ref)


def test_the_time_series_is_the_pendulum():
    mo = Motion(Disk.thin(), InitialState("2", 0, 0, theta_dot0="-0.3"), dps=DPS)
    times = ["0.4", "1.1", "1.7"]
    ts = mo.at([*times, "50"])
    assert len(ts) == 3, ts  # no row after the end
    assert abs(ts.event_time - mo.summary().time_to_flat) <= TOL * ts.event_time, ts.event_time
    for k, (theta, rate) in enumerate(_pendulum("2", "-0.3", times)):
        assert abs(ts.theta[k] - theta) <= TOL * 4, (k, ts.theta[k], theta)
        assert abs(ts.theta_dot[k] - rate) <= TOL * 4 * max(1, abs(rate)), (k, ts.theta_dot[k])
        with mpmath.workdps(DPS + 10):
            N = 1 - mpmath.cos(theta) ** 2 / J - mpmath.sin(theta) * rate**2
        assert abs(ts.normal_force[k] - N) <= TOL * 4, (k, ts.normal_force[k], N)
        assert ts.phi[k] == ts.psi[k] == ts.x1[k] == ts.x2[k] == 0


def test_the_command_line_names_the_other_face(capsys):
    argv = ["motion", "--disk", "thin", "--theta0", "2.5", "--b0", "0", "--v0", "0",
            "--theta-dot0", "0", "--dps", "10", "--t", "0,0.5,9"]  # fmt: skip
    assert main(argv) == 0
    out, err = capsys.readouterr()
    assert len(out.strip().splitlines()) == 3, out  # header, t = 0 and 0.5
    assert "lies flat on its other face (theta = pi)" in err, err
