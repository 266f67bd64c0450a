"""The motion at given times: initial values, periodicity, precision paths, units."""

import mpmath
import numpy as np
import pytest
from _time_integration import integrate

from heundisk import Disk, HeundiskError, InitialState, ParameterError
from heundisk.motion import Motion
from heundisk.solving.front import solve
from heundisk.units import Units

# float64 and long-double results: `make test-portable` runs them under another CPU dispatch
pytestmark = pytest.mark.float_sensitive

STATE = ("1.0", "-0.3", "-1/3", "-2")


@pytest.fixture(scope="module")
def toy16():
    return Motion(
        Disk.euler_toy(), InitialState(STATE[0], STATE[2], STATE[3], theta_dot0=STATE[1]), dps=16
    )


@pytest.fixture(scope="module")
def toy25():
    return Motion(
        Disk.euler_toy(), InitialState(STATE[0], STATE[2], STATE[3], theta_dot0=STATE[1]), dps=25
    )


def test_initial_values(toy25):
    c = toy25.at(["0"]).columns
    with mpmath.workdps(30):
        assert c["theta"][0] == 1 and abs(c["theta_dot"][0] + mpmath.mpf("0.3")) < 1e-28
    assert all(c[k][0] == 0 for k in ("phi", "psi", "x1", "x2"))


def test_one_period_later_theta_repeats_and_phi_advances(toy25):
    s = toy25.summary()
    with mpmath.workdps(30):
        t = mpmath.mpf("0.37")
        a, b = (toy25.at([x]).columns for x in (t, t + s.period))
        tol = mpmath.mpf(10) ** -23
        assert abs(a["theta"][0] - b["theta"][0]) < tol
        assert abs(a["theta_dot"][0] - b["theta_dot"][0]) < tol
        assert abs(b["phi"][0] - a["phi"][0] - s.delta_phi) < tol
        assert abs(b["psi"][0] - a["psi"][0] - s.delta_psi) < tol * 10


def test_float_paths_agree_with_the_mpmath_path(toy16, toy25):
    times = ["0.1", "2.5", "77.7", "123456.789"]
    fast = toy16.at(times).columns  # numpy float64 or long double
    slow = toy25.at(times).columns  # mpmath
    for key in ("theta", "theta_dot", "phi", "psi", "x1", "x2", "normal_force"):
        for f, s in zip(fast[key], slow[key], strict=True):
            assert abs(f - s) <= 1e-14 * max(1, abs(s)), key


def test_precession_rate_at_a_late_time_is_b_of_theta(toy25):
    # phi(t) from the quadratures, differentiated numerically, against b(theta(t)) from solve:
    # the bridge from the particular solution to the motion, at t = 10^6
    with mpmath.workdps(35):
        t, h = mpmath.mpf("1e6"), mpmath.mpf("1e-6")
        c = toy25.at([t - h, t, t + h]).columns
        rate = (c["phi"][2] - c["phi"][0]) / (2 * h)
        theta = c["theta"][1]
    b = solve(Disk.euler_toy(), [theta], solution=InitialState("1.0", "-1/3", "-2"), dps=25).b[0]
    assert abs(rate - b) < 1e-9


def test_gravity_ratio_rescales_time(toy16):
    # with g/r = 4 the same motion runs twice as fast: rates doubled, times halved
    s1 = toy16.summary()
    fast = Motion(
        Disk.euler_toy(),
        InitialState("1.0", "-2/3", "-4", theta_dot0="-0.6"),
        units=Units(radius=1, g=4),
        dps=16,
    )
    s4 = fast.summary()
    assert abs(s4.period - s1.period / 2) < 1e-14
    assert abs(s4.delta_phi - s1.delta_phi) < 1e-14
    assert abs(s4.energy - 4 * s1.energy) < 1e-13


def test_negative_time_is_refused(toy16):
    with pytest.raises(ParameterError, match="t must satisfy"):
        toy16.at(["-1"])


def test_a_motion_that_falls_flat_has_no_time_series(monkeypatch):
    # the way to theta -> 0 is computed only for b = v0 = 0 (tests/test_motion_edges.py);
    # other such states are rare (no centrifugal barrier), so the kind is imposed here
    from heundisk.motion.turning_points import TurningPoints

    mo = Motion(Disk.euler_toy(), InitialState("1.0", "1", "-2", theta_dot0="-0.3"), dps=16)
    tp = TurningPoints("falls_flat", mpmath.mpf(1), None, None, mpmath.mpf(0), 30, mpmath.mpf(0))
    monkeypatch.setattr(mo, "_turning", lambda: tp)
    monkeypatch.setattr(mo, "summary", lambda: type("S", (), {"time_to_end": None})())
    # a result the code cannot give, not bad input (review: it used to be a ParameterError, exit 2)
    with pytest.raises(HeundiskError, match="falls_flat") as info:
        mo.at(["1"])
    assert not isinstance(info.value, ParameterError)


def _follow_through_the_upright(state, periods, rtol, tol):
    mo = Motion(
        Disk.thin(), InitialState(state[0], state[2], state[3], theta_dot0=state[1]), dps=16
    )
    s = mo.summary()
    assert s.kind == "nutation" and s.theta_min < mpmath.pi / 2 < s.theta_max
    T = float(s.period)
    times = np.linspace(0.0, periods * T, 4 * periods + 1)
    y = integrate(Disk.thin(), *(float(mpmath.mpf(x)) for x in state), times, rtol)
    ser = mo.at([repr(float(t)) for t in times]).columns
    # theta, theta_dot, phi, psi and the contact point, as the issue asks
    errors = {}
    for key, row in (("theta", 0), ("theta_dot", 3), ("phi", 1), ("psi", 2), ("x1", 6), ("x2", 7)):
        errors[key] = max(abs(float(a) - b) for a, b in zip(ser[key], y[row], strict=True))
    # the check can fail: the same comparison with a period wrong by 1e-8 (relative)
    wrong = [repr(float(t) * (1 + 1e-8)) for t in times]
    drift = max(abs(float(a) - b) for a, b in zip(mo.at(wrong).columns["phi"], y[1], strict=True))
    assert drift > tol
    return s, errors


def test_thin_disk_wobbles_through_the_upright_for_10_periods():
    # a planar disk is regular at theta = pi/2: the motion goes through it and comes back
    s, errors = _follow_through_the_upright(("1.4", "0.3", "0.2", "-1"), 10, 1e-12, 1e-9)
    assert max(errors.values()) < 1e-9, errors
    assert s.theta_max - s.theta_min > mpmath.mpf("0.4")  # a wobble, not a steady motion


@pytest.mark.slow
def test_thin_disk_wobbles_through_the_upright_for_100_periods():
    # the "followed for 100 periods", on a wide wobble (0.55 < theta < 3.0)
    s, errors = _follow_through_the_upright(("1.4", "0.8", "0.5", "-0.3"), 100, 1e-13, 1e-9)
    assert max(errors[k] for k in ("theta", "theta_dot", "phi", "psi")) < 1e-9, errors
    # the contact point: scipy's own error is the limit here (its x2 at t = 100 T moves by
    # 4e-9 between rtol 1e-13 and 2.2e-14, about 1e-8 from the truth, while the quadratures at
    # 16 and 25 digits agree in every printed digit): 1e-9 holds over 10 periods (the default
    # test), 5e-8 is asked here
    assert max(errors["x1"], errors["x2"]) < 5e-8, errors
    assert s.theta_max > 3  # past the upright, close to the other face


def test_a_planar_state_past_the_upright_is_the_mirror_image():
    # the half-turn about a diameter (e = 0): (theta, theta_dot, b, v0) -> (pi - theta, -theta_dot,
    # b, -v0) is the same motion seen with the axis reversed (heundisk.steady.read_tilt)
    up = Motion(
        Disk.thin(), InitialState("pi-1.4", "0.2", "1", theta_dot0="-0.3"), dps=16
    ).summary()
    down = Motion(Disk.thin(), InitialState("1.4", "0.2", "-1", theta_dot0="0.3"), dps=16).summary()
    with mpmath.workdps(16):
        assert abs(up.theta_max - (mpmath.pi - down.theta_min)) < 1e-13
        assert abs(up.period - down.period) < 1e-13
        assert abs(up.delta_phi - down.delta_phi) < 1e-13
        assert abs(up.delta_psi + down.delta_psi) < 1e-13


def test_a_thick_disk_refuses_a_tilt_past_the_upright():
    with pytest.raises(ParameterError, match="theta0 must satisfy 0 < theta <= pi/2"):
        Motion(Disk.euler_toy(), InitialState("2.0", 1, -2, theta_dot0=0))


def test_a_start_at_a_turning_point_keeps_every_digit():
    # theta_dot0 = 0: theta0 is a turning point and sin u0 = -1 exactly; reading u0 with asin
    # from the rounded m and h gave the time origin to only about half the working digits (at
    # 30 digits theta(1) was wrong from the 27th digit on). Reference: the same state at 45 digits.
    state = InitialState("1.0", "1", "-2", theta_dot0="0")
    c30 = Motion(Disk.euler_toy(), state, dps=30).at(["0", "1"]).columns
    c45 = Motion(Disk.euler_toy(), state, dps=45).at(["1"]).columns
    with mpmath.workdps(45):
        for key in ("theta", "theta_dot", "phi", "psi", "x1", "x2"):
            assert abs(c30[key][1] - c45[key][0]) < mpmath.mpf(10) ** -29 * max(1, abs(c45[key][0]))
    assert mpmath.nstr(c30["theta_dot"][0], 30) == "0.0"


def test_long_double_values_become_mpf_exactly():
    # the fast path's long doubles are read back by the width of their own significand (64 bits
    # for x87, 113 for binary128), never truncated to a fixed 64
    from fractions import Fraction

    from heundisk.motion.trajectory import _fast_dtype, _to_mpf

    a = np.array([1, -7, 1e-30, 3e200], dtype=np.longdouble) / 3
    with mpmath.workprec(300):
        for x, got in zip(a, _to_mpf(a, np.longdouble), strict=True):
            p, q = Fraction(*x.as_integer_ratio()).as_integer_ratio()
            assert got == mpmath.mpf(p) / q, (x, got)
    wide = np.finfo(np.longdouble).nmant in (63, 112)
    assert _fast_dtype(17) == (np.longdouble if wide else None)
    assert _fast_dtype(15) == np.float64 and _fast_dtype(19) is None
