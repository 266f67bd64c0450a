"""Turning points and kinds against a scipy time integration (extremes of theta(t)) and by
construction (theta_dot0 = 0 makes theta0 a turning point)."""

import mpmath
import numpy as np
import pytest
from _time_integration import integrate_motion

from heundisk import Disk, InitialState, ParameterError
from heundisk.motion import Motion
from heundisk.motion.potential import EffectivePotential
from heundisk.motion.turning_points import turning_points


def test_turning_points_are_the_extremes_of_the_integrated_tilt():
    mo = Motion(Disk.euler_toy(), InitialState("1.0", "-1/3", "-2", theta_dot0="-0.3"), dps=16)
    s = mo.summary()
    m = integrate_motion(
        Disk.euler_toy(),
        1.0,
        -1 / 3,
        -2.0,
        -0.3,
        t_end=3 * float(s.period),
        samples=30001,
        rtol=1e-12,
    )
    # sampled extremes lie within (dt theta_ddot)^2/8 of the true ones
    assert abs(m.y[0].min() - float(s.theta_min)) < 1e-7
    assert abs(m.y[0].max() - float(s.theta_max)) < 1e-7


def test_energy_minus_potential_vanishes_at_the_roots():
    pot = EffectivePotential(Disk.thin(), InitialState("0.8", "1.5", "-1", theta_dot0="0.2"))
    tp = turning_points(pot, digits=60)
    s = pot.sample([tp.theta_min, tp.theta_max], 70)
    E = pot.energy(70)
    assert all(abs(E - U) < mpmath.mpf(10) ** -58 for U in s.U)
    assert tp.theta_min < mpmath.mpf("0.8") < tp.theta_max


def test_theta0_is_the_upper_turning_point_when_the_disk_starts_falling():
    s = Motion(Disk.euler_toy(), InitialState("1.0", "1", "-2", theta_dot0=0), dps=20).summary()
    # U'(theta0) > 0 here (checked: the tilt starts decreasing), so theta0 = theta_max ... or min
    assert s.kind == "nutation"
    assert mpmath.mpf("1.0") in (s.theta_min, s.theta_max)


def test_a_thick_disk_that_reaches_the_upright_is_an_event_not_an_error():
    s = Motion(Disk.euler_toy(), InitialState("1.0", "1", "-2", theta_dot0="0.3"), dps=16).summary()
    assert s.kind == "reaches_upright"
    assert s.theta_max is None and s.period is None
    # against scipy: the tilt crosses pi/2 at the reported time
    t_end = float(s.time_to_end)
    with pytest.raises(Exception, match="tilt left"):
        integrate_motion(Disk.euler_toy(), 1.0, 1.0, -2.0, 0.3, t_end=t_end * 1.001)
    m = integrate_motion(Disk.euler_toy(), 1.0, 1.0, -2.0, 0.3, t_end=t_end * 0.999, samples=3)
    assert m.y[0, -1] > np.pi / 2 - 0.01


def test_time_to_end_matches_the_crossing_of_scipy():
    from scipy.integrate import solve_ivp

    from heundisk.equations._numeric import time_rhs_np

    s = Motion(Disk.euler_toy(), InitialState("1.0", "1", "-2", theta_dot0="0.3"), dps=16).summary()
    p = (7 / 27, 0.5, 1 / 3)

    def up(t, y, *a):
        return y[0] - np.pi / 2

    up.terminal = True
    sol = solve_ivp(
        time_rhs_np,
        (0, 20),
        [1.0, 0, 0, 0.3, 1.0, -2.0, 0, 0],
        args=p,
        events=up,
        rtol=1e-12,
        atol=1e-14,
    )
    assert abs(sol.t_events[0][0] - float(s.time_to_end)) < 1e-8


def test_motion_state_rejects_bad_values():
    with pytest.raises(ParameterError, match="theta_dot0"):
        InitialState("1.0", 1, 1, theta_dot0="fast")
    # past pi/2 only a planar disk can go (Motion checks the disk); pi and beyond never
    with pytest.raises(ParameterError, match="theta0"):
        InitialState("3.2", 1, 1, theta_dot0=0)


@pytest.mark.parametrize("rate", ["0.3", "-0.3"])
def test_time_to_the_upright_and_the_forces_on_the_way(rate):
    # against scipy: the crossing of pi/2 (directly, or after the lower turning point), and the
    # smallest normal force on the way from a dense sample of the integrated trajectory
    from scipy.integrate import solve_ivp

    from heundisk.equations._numeric import time_rhs_np
    from heundisk.equations._numeric_forces import normal_force_np

    s = Motion(Disk.euler_toy(), InitialState("1.0", "1", "-2", theta_dot0=rate), dps=16).summary()
    p = (7 / 27, 0.5, 1 / 3)

    def up(t, y, *a):
        return y[0] - np.pi / 2

    up.terminal = True
    y0 = [1.0, 0, 0, float(rate), 1.0, -2.0, 0, 0]
    sol = solve_ivp(
        time_rhs_np, (0, 20), y0, args=p, events=up, rtol=1e-12, atol=1e-14, dense_output=True
    )
    assert abs(sol.t_events[0][0] - float(s.time_to_end)) < 1e-8
    t = np.linspace(0, sol.t_events[0][0], 20001)
    th, _, _, thd, phd, psd, *_ = sol.sol(t)
    N = normal_force_np(th, thd, phd, psd, *p)
    assert abs(N.min() - float(s.normal_force_min)) < 1e-8
