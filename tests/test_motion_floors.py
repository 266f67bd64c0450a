"""Zeros are exact zeros, and every kind of motion reports its forces (review items 3 and 4).

References: exact zeros by symmetry or physics (the thin disk's nutation about the upright with
b0 = 0: b is odd about pi/2 and the nutation symmetric, so the precession advance is 0; a disk
rolling straight upright needs no friction), and, for a disk falling flat, Newton's law for the
centre of mass along a scipy trajectory (N = M g + M h''), independent of the symbolic forces.
"""

import json
import subprocess
import sys

import mpmath
import numpy as np
import pytest
from scipy.integrate import solve_ivp

from heundisk import Disk, InitialState
from heundisk.equations._numeric import time_rhs_np
from heundisk.motion import Motion

THIN = (0.25, 0.5, 0.0)
SYMMETRIC = ("pi/2", "0.1", "0", "1")  # thin disk nutating about the upright


@pytest.mark.parametrize("dps", [16, 30])
def test_symmetric_nutation_has_an_exact_zero_precession(dps):
    s = Motion(
        Disk.thin(),
        InitialState(SYMMETRIC[0], SYMMETRIC[2], SYMMETRIC[3], theta_dot0=SYMMETRIC[1]),
        dps=dps,
    ).summary()
    assert s.kind == "nutation"
    assert s.delta_phi == 0  # exactly: below 10^-dps of the integral of |b| over the period
    assert s.delta_psi > 1  # the floor is relative to the size: real values are untouched
    assert s.period > 4.9


def test_straight_upright_rolling_needs_exactly_no_friction():
    s = Motion(Disk.thin(), InitialState("pi/2", "0", "1", theta_dot0="0"), dps=30).summary()
    assert s.kind == "steady"
    assert s.friction_ratio_max == 0
    assert s.normal_force_min == 1 and s.lifts_off is False


def test_the_floor_keeps_a_small_value_above_it():
    from heundisk.motion.forces import floor, floor_ratio

    assert floor(mpmath.mpf("1e-25"), 1, 30) == mpmath.mpf("1e-25")
    assert floor(mpmath.mpf("1e-31"), 1, 30) == 0
    assert floor(mpmath.mpf("-1e-29"), 100, 30) == 0  # the floor scales with the size
    assert floor_ratio(mpmath.mpf("1e-29"), 30) != 0 and floor_ratio(None, 30) is None


def _fall(y0, theta_stop):
    """scipy trajectory until theta = theta_stop, and N(t) from Newton's law on it."""

    def hit(t, y, *_):
        return y[0] - theta_stop

    hit.terminal = True
    sol = solve_ivp(
        time_rhs_np,
        (0, 50),
        y0,
        args=THIN,
        rtol=1e-12,
        atol=1e-13,
        dense_output=True,
        events=hit,
    )
    t_end = sol.t_events[0][0]
    h = 1e-3 * t_end

    def height(t):
        return np.sin(sol.sol(t)[0])  # e = 0

    ts = np.linspace(2 * h, t_end - 2 * h, 801)
    return np.array(
        [
            1
            + (
                -height(t + 2 * h)
                + 16 * height(t + h)
                - 30 * height(t)
                + 16 * height(t - h)
                - height(t - 2 * h)
            )
            / (12 * h * h)
            for t in ts
        ]
    )


def test_falling_flat_with_a_negative_normal_force_is_reported():
    s = Motion(Disk.thin(), InitialState("1.0", "0", "0", theta_dot0="-5"), dps=16).summary()
    assert s.kind == "falls_flat"
    ref = _fall([1.0, 0, 0, -5.0, 0, 0, 0, 0], 0.05)
    assert ref.min() < -20  # Newton's law: the table would have to pull the disk down
    assert s.lifts_off is True and s.friction_ratio_max is None
    assert float(s.normal_force_min) <= ref.min() + 1e-4


def test_falling_flat_on_the_table_reports_its_minimum():
    s = Motion(Disk.thin(), InitialState("0.5", "0", "0", theta_dot0="-0.2"), dps=16).summary()
    assert s.kind == "falls_flat"
    assert s.lifts_off is False and s.friction_ratio_max > 0
    ref = _fall([0.5, 0, 0, -0.2, 0, 0, 0, 0], 1e-3)
    assert abs(float(s.normal_force_min) - ref.min()) < 1e-4


def test_command_line_warns_for_a_disk_that_falls_and_lifts():
    proc = subprocess.run(
        [
            sys.executable,
            "-m",
            "heundisk",
            "motion",
            "--disk",
            "thin",
            "--theta0",
            "1.0",
            "--theta-dot0",
            "-5",
            "--b0",
            "0",
            "--v0",
            "0",
            "--format",
            "json",
        ],
        capture_output=True,
        text=True,
    )
    assert proc.returncode == 0, proc.stderr
    assert proc.stderr.startswith("heundisk: warning: the normal force becomes negative")
    doc = json.loads(proc.stdout)["summary"]
    assert doc["lifts_off"] is True and float(doc["normal_force_min"]) < -20


def test_a_failure_names_the_digits_asked_for(monkeypatch):
    from heundisk.errors import PrecisionLossError
    from heundisk.motion import quadrature

    monkeypatch.setattr(quadrature, "_N_MAX", quadrature._N_MIN)  # no room to converge
    mo = Motion(Disk.thin(), InitialState("1.0", "1", "1", theta_dot0="0.1"), dps=30)
    with pytest.raises(PrecisionLossError, match="did not converge to 30 digits"):
        mo.summary()
