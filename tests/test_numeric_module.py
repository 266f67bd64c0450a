"""The generated numeric module: current, sympy-free, and consistent along a trajectory."""

import subprocess
import sys

import mpmath
import numpy as np
import pytest
from scipy.integrate import solve_ivp

from heundisk.equations import _numeric as N

# float64 and long-double results: `make test-portable` runs them under another CPU dispatch
pytestmark = pytest.mark.float_sensitive

TOY = (7 / 27, 0.5, 1 / 3)


def test_importing_numeric_module_does_not_import_sympy():
    code = "import sys, heundisk.equations._numeric; print('sympy' in sys.modules)"
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True)
    assert out.stdout.strip() == "False"


@pytest.mark.slow  # re-derives every equation with sympy (about 20 s); the fast sibling is below
def test_numeric_module_is_current():
    from heundisk.equations.codegen import NUMERIC_PATH, generate_source

    assert NUMERIC_PATH.read_text() == generate_source(), "run scripts/generate_numeric.py"


@pytest.fixture(scope="module")
def trajectory():
    y0 = np.array([1.0, 0.3, 0.0, 0.1, 1.2, 3.0, 0.0, 0.0])
    sol = solve_ivp(N.time_rhs_np, (0, 10), y0, args=TOY, rtol=1e-12, atol=1e-12, dense_output=True)
    assert sol.status == 0
    return sol


def test_energy_is_conserved_along_time_integration(trajectory):
    E = N.energy_np(trajectory.y, *TOY)
    assert np.ptp(E) < 1e-9


def test_theta_system_matches_time_system(trajectory):
    # d b/d theta = phi'' / theta' and d v0/d theta = psi'' / theta' wherever theta' != 0
    y = trajectory.y
    d = N.time_rhs_np(0.0, y, *TOY)
    db, dv0 = N.theta_rhs_np(y[0], y[4], y[5], *TOY)
    m = np.abs(y[3]) > 0.05
    assert m.sum() > 10
    assert np.max(np.abs(d[4][m] / y[3][m] - db[m])) < 1e-10
    assert np.max(np.abs(d[5][m] / y[3][m] - dv0[m])) < 1e-10


def test_energy_integral_gives_theta_dot(trajectory):
    y = trajectory.y
    E0 = N.energy_np(y[:, 0], *TOY)
    assert np.max(np.abs(N.theta_dot_sq_np(y[0], y[4], y[5], E0, *TOY) - y[3] ** 2)) < 1e-8


def test_contact_acceleration_is_derivative_of_contact_velocity(trajectory):
    h = 1e-4
    for t in (1.0, 4.0, 7.5):

        def xdot(s):
            return np.array(N.time_rhs_np(0.0, trajectory.sol(s), *TOY)[6:8])

        fd = (xdot(t + h) - xdot(t - h)) / (2 * h)
        assert np.allclose(fd, N.contact_acceleration_np(trajectory.sol(t), *TOY), atol=1e-6)


def test_rolling_residual_vanishes_on_integrated_motion_and_not_when_sliding(trajectory):
    y = trajectory.y
    d = N.time_rhs_np(0.0, y, *TOY)
    rolling = np.array(N.contact_velocity_residual_np(np.vstack([y, d[6], d[7]]), *TOY))
    assert np.max(np.abs(rolling)) < 1e-12
    sliding = np.array(N.contact_velocity_residual_np(np.vstack([y, d[6] + 0.1, d[7]]), *TOY))
    assert np.allclose(sliding[0], 0.1)


def test_v0_and_db_are_inverse_maps_at_50_digits():
    with mpmath.workdps(50):
        a, b, e = mpmath.mpf(7) / 27, mpmath.mpf(1) / 2, mpmath.mpf(1) / 3
        th, bb = mpmath.mpf("0.4"), mpmath.mpf("1.5")
        db = N.db_from_v0_mp(th, bb, mpmath.mpf(2), a, b, e)
        assert abs(N.v0_from_db_mp(th, bb, db, a, b, e) - 2) < mpmath.mpf(10) ** -48
        # the first component of theta_rhs is the same map
        assert abs(N.theta_rhs_mp(th, bb, mpmath.mpf(2), a, b, e)[0] - db) < mpmath.mpf(10) ** -48


def test_mp_functions_follow_callers_precision():
    args = [mpmath.mpf(x) for x in (1.0, 0.3, 0.0, 0.1, 1.2, 3.0, 0.0, 0.0)]
    with mpmath.workdps(15):
        lo = N.time_rhs_mp(0, args, mpmath.mpf(7) / 27, mpmath.mpf(1) / 2, mpmath.mpf(1) / 3)[3]
    with mpmath.workdps(60):
        hi = N.time_rhs_mp(0, args, mpmath.mpf(7) / 27, mpmath.mpf(1) / 2, mpmath.mpf(1) / 3)[3]
        assert hi.context.prec > 150
        assert abs(hi - lo) < mpmath.mpf(10) ** -13
        assert abs(hi - lo) > mpmath.mpf(10) ** -40  # lo really was computed at 15 digits


def test_numpy_functions_vectorize():
    th = np.linspace(0.2, 1.5, 7)
    db, dv0 = N.theta_rhs_np(th, np.ones(7), 2 * np.ones(7), *TOY)
    assert db.shape == dv0.shape == (7,)
    for i, t in enumerate(th):
        assert db[i] == pytest.approx(N.theta_rhs_np(t, 1.0, 2.0, *TOY)[0], rel=1e-14)


def test_theta_rhs_is_regular_where_printed_19_20_divide_by_zero():
    # (19)-(20) divide by (beta+1) cos(theta) - (e/2) sin(theta): zero at tan(theta) = 2(beta+1)/e
    a, b, e = TOY
    th0 = np.arctan(2 * (b + 1) / e)
    assert 0 < th0 < np.pi / 2
    db, dv0 = N.theta_rhs_np(np.array([th0 - 1e-9, th0, th0 + 1e-9]), 1.0, 2.0, a, b, e)
    assert np.all(np.isfinite(db)) and np.all(np.isfinite(dv0))
    assert np.ptp(db) < 1e-7 and np.ptp(dv0) < 1e-7
    # and it agrees there with the time equations (phi'' / theta', psi'' / theta')
    y = np.array([th0, 0.0, 0.0, 0.3, 1.0, 2.0, 0.0, 0.0])
    d = N.time_rhs_np(0.0, y, a, b, e)
    assert d[4] / y[3] == pytest.approx(db[1], rel=1e-12)
    assert d[5] / y[3] == pytest.approx(dv0[1], rel=1e-12)
