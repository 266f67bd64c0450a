"""The quadrature motion against independent time integrations of (5)-(12).

* scipy DOP853 (tests/_time_integration.integrate_motion) over 10 periods (default) and 100 periods
  (slow, rtol 1e-13): theta, phi, psi, theta_dot and the contact point to <= 1e-9;
* mpmath's Taylor integrator (mpmath.odefun) on the generated mpmath right-hand side at 40
  digits, over one period: the period, precession and spin advance and the contact displacement
  at 30 digits (slow).
"""

import mpmath
import numpy as np
import pytest
from _time_integration import integrate_motion

from heundisk import Disk, InitialState, PrecisionLossError
from heundisk.motion import Motion

# float64 and long-double results: `make test-portable` runs them under another CPU dispatch
pytestmark = pytest.mark.float_sensitive

# (disk, theta0, theta_dot0, b0, v0): generic nutations
STATES = [
    (Disk.euler_toy(), "1.0", "-0.3", "-1/3", "-2"),
    (Disk.thin(), "0.8", "0.2", "1.5", "-1"),
    (Disk.cylinder("0.3"), "1.2", "-0.2", "0.8", "-3"),
]
IDS = ["toy", "thin", "cylinder"]


def _f(x: str) -> float:
    from fractions import Fraction

    return float(Fraction(x))


def _compare(state, periods, rtol, samples):
    disk, th, thd, b, v = state
    mo = Motion(disk, InitialState(th, b, v, theta_dot0=thd), dps=16)
    s = mo.summary()
    assert s.kind == "nutation"
    T = float(s.period)
    m = integrate_motion(
        disk, _f(th), _f(b), _f(v), _f(thd), t_end=periods * T, samples=samples, rtol=rtol
    )
    ser = mo.at([repr(float(t)) for t in m.t])
    cols = ("theta", "phi", "psi", "theta_dot", "x1", "x2")
    q = np.array([[float(x) for x in ser.columns[c]] for c in cols])
    y = m.y[[0, 1, 2, 3, 6, 7]]
    return np.max(np.abs(q - y), axis=1), m, mo


@pytest.mark.parametrize("state", STATES, ids=IDS)
def test_ten_periods_agree_with_scipy(state):
    err, _, _ = _compare(state, 10, 1e-12, 101)
    assert np.all(err <= 1e-9), err


def test_the_comparison_sees_a_wrong_precession_advance():
    # break the quadrature motion once: a precession advance wrong by 1e-8 per period
    state = STATES[0]
    disk, th, thd, b, v = state
    mo = Motion(disk, InitialState(th, b, v, theta_dot0=thd), dps=16)
    nut = mo.nutation()
    nut.delta_phi += mpmath.mpf("1e-8")
    T = float(mo.summary().period)
    m = integrate_motion(disk, 1.0, -1 / 3, -2.0, -0.3, t_end=10 * T, samples=21, rtol=1e-12)
    phi = np.array([float(x) for x in mo.at([repr(float(t)) for t in m.t]).columns["phi"]])
    assert np.max(np.abs(phi - m.y[1])) > 5e-8


def test_precession_follows_b_of_theta_and_energy_is_conserved():
    _, m, _ = _compare(STATES[0], 3, 1e-12, 31)
    assert m.energy_drift() < 1e-10
    assert m.theta_domain_mismatch() < 1e-9


@pytest.mark.slow
@pytest.mark.parametrize("state", STATES, ids=IDS)
def test_hundred_periods_agree_with_scipy(state):
    err, _, _ = _compare(state, 100, 1e-13, 201)
    assert np.all(err <= 1e-9), err


def _taylor_one_period(state, T, digits=40):
    from heundisk.equations._numeric import time_rhs_mp

    disk, th, thd, b, v = state
    with mpmath.workdps(digits):
        a, bt, e = (
            mpmath.mpf(q.numerator) / q.denominator for q in (disk.alpha, disk.beta, disk.e)
        )

        def rd(x):
            from fractions import Fraction

            q = Fraction(x)
            return mpmath.mpf(q.numerator) / q.denominator

        y0 = [rd(th), 0, 0, rd(thd), rd(b), rd(v), 0, 0]
        f = mpmath.odefun(lambda t, y: list(time_rhs_mp(t, y, a, bt, e)), 0, y0)
        return (f(T), y0) if T is not None else (y0, f)


@pytest.mark.slow
@pytest.mark.parametrize("state", STATES[:2], ids=IDS[:2])
def test_period_and_advances_at_30_digits_against_a_taylor_integration(state):
    disk, th, thd, b, v = state
    s = Motion(disk, InitialState(th, b, v, theta_dot0=thd), dps=32).summary()
    y, y0 = _taylor_one_period(state, s.period)
    tol = mpmath.mpf(10) ** -30
    with mpmath.workdps(40):
        # after one period the state returns, advanced by the quadratures' increments
        assert abs(y[0] - y0[0]) < tol  # theta
        assert abs(y[3] - y0[3]) < tol  # theta_dot: a wrong T would show here
        assert abs(y[1] - s.delta_phi) < tol
        assert abs(y[2] - s.delta_psi) < tol
        assert abs(y[6] - s.contact_displacement.real) < tol
        assert abs(y[7] - s.contact_displacement.imag) < tol
    # the check can fail: a period wrong in its 26th digit does not bring theta_dot back
    _, f = _taylor_one_period(state, None)
    with mpmath.workdps(40):
        off = f(s.period * (1 + mpmath.mpf("1e-26")))
        assert abs(off[3] - y0[3]) > tol


def test_quadrature_refuses_to_guess_when_the_rules_disagree(monkeypatch):
    from heundisk.motion import quadrature

    monkeypatch.setattr(quadrature, "_N_MAX", 32)  # too few nodes for 30 digits
    disk, th, thd, b, v = STATES[0]
    with pytest.raises(PrecisionLossError):
        Motion(disk, InitialState(th, b, v, theta_dot0=thd), dps=30).summary()


SWEEP = [
    # random ordinary states (seeded sweep): disk, theta0, theta_dot0, b0, v0
    (Disk.thin(), "0.970", "-0.739", "3.328", "-0.208"),
    (Disk.thin(), "0.501", "-0.697", "3.407", "-0.881"),
    (Disk.euler_toy(), "1.073", "-0.872", "2.066", "0.729"),
    (Disk.hoop(), "1.453", "-0.732", "-1.076", "-3.713"),
    (Disk.hoop(), "0.482", "0.931", "-0.511", "1.013"),
    (Disk.cylinder("0.3"), "0.747", "0.667", "0.592", "0.273"),  # theta_min = 0.015
    (Disk.cylinder("0.3"), "0.215", "-0.170", "0.640", "-3.840"),
]


@pytest.mark.slow
@pytest.mark.parametrize("state", SWEEP)
def test_sweep_of_ordinary_states_at_30_digits_against_scipy(state):
    disk, th, thd, b, v = state
    mo = Motion(disk, InitialState(th, b, v, theta_dot0=thd), dps=30)
    s = mo.summary()
    assert s.kind == "nutation"
    T = float(s.period)
    m = integrate_motion(disk, _f(th), _f(b), _f(v), _f(thd), t_end=2 * T, samples=5, rtol=1e-13)
    c = mo.at([repr(float(t)) for t in m.t]).columns
    for key, row in (("theta", 0), ("phi", 1), ("psi", 2), ("x1", 6), ("x2", 7)):
        err = max(abs(float(a) - y) for a, y in zip(c[key], m.y[row], strict=True))
        assert err < 1e-9, key
