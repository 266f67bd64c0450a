"""The normal force and the friction along a motion; a state whose normal force goes negative.

Reference for N(t): the height h of the centre of mass along a scipy trajectory, differentiated
twice numerically (N = M g + M h''), independent of the symbolic forces and of the quadratures.
"""

import json
import subprocess
import sys

import numpy as np
import pytest
from scipy.integrate import solve_ivp

from heundisk import Disk, InitialState
from heundisk.equations._numeric import time_rhs_np
from heundisk.motion import Motion

LIFTING = ("0.8", "0", "3", "-1")  # an ordinary-looking state of the toy: N < 0 near theta_min
TOY = (7 / 27, 0.5, 1 / 3)


@pytest.fixture(scope="module")
def lifting():
    return Motion(
        Disk.euler_toy(),
        InitialState(LIFTING[0], LIFTING[2], LIFTING[3], theta_dot0=LIFTING[1]),
        dps=16,
    )


def _newton_normal_force(ts, y0, t_end):
    sol = solve_ivp(
        time_rhs_np, (0, t_end), y0, args=TOY, rtol=1e-13, atol=1e-14, dense_output=True
    )
    e = TOY[2]

    def height(t):
        th = sol.sol(t)[0]
        return np.sin(th) + e / 2 * np.cos(th)

    h = 1e-4
    return [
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


def test_a_negative_normal_force_is_reported(lifting):
    s = lifting.summary()
    assert s.lifts_off is True
    assert s.normal_force_min < 0
    assert s.friction_ratio_max is None  # no friction coefficient can hold a disk that lifts


def test_normal_force_along_the_motion_is_newtons(lifting):
    T = float(lifting.summary().period)
    ts = np.linspace(0.05, 2 * T, 9)
    ours = [float(x) for x in lifting.at([repr(float(t)) for t in ts]).columns["normal_force"]]
    ref = _newton_normal_force(ts, [0.8, 0, 0, 0.0, 3.0, -1.0, 0, 0], 2 * T + 1)
    assert np.max(np.abs(np.array(ours) - ref)) < 1e-5
    assert min(ref) < 0  # the negative force is real, not an artefact of the quadratures


def test_minimum_normal_force_is_the_minimum_over_the_period(lifting):
    s = lifting.summary()
    T = float(s.period)
    ts = np.linspace(0, T, 2001)
    N = np.array(
        [float(x) for x in lifting.at([repr(float(t)) for t in ts]).columns["normal_force"]]
    )
    assert float(s.normal_force_min) <= N.min() + 1e-12
    assert N.min() - float(s.normal_force_min) < 1e-6  # sampled minimum close to the true one


def test_command_line_warns_on_stderr_and_still_succeeds():
    theta0, thd, b0, v0 = LIFTING
    proc = subprocess.run(
        [
            sys.executable,
            "-m",
            "heundisk",
            "motion",
            "--theta0",
            theta0,
            "--theta-dot0",
            thd,
            "--b0",
            b0,
            "--v0",
            v0,
            "--format",
            "json",
        ],
        capture_output=True,
        text=True,
    )
    assert proc.returncode == 0, proc.stderr
    assert proc.stderr.startswith("heundisk: warning: the normal force becomes negative")
    doc = json.loads(proc.stdout)["summary"]
    assert doc["lifts_off"] is True and float(doc["normal_force_min"]) < 0


def test_no_warning_when_the_disk_stays_on_the_table(capsys):
    from heundisk.cli import main

    argv = ["motion", "--theta0", "1.0", "--theta-dot0", "0", "--b0", "1", "--v0", "-2"]
    assert main([*argv, "--format", "json"]) == 0
    out, err = capsys.readouterr()
    assert err == ""
    doc = json.loads(out)["summary"]
    assert doc["lifts_off"] is False and 0 < float(doc["friction_ratio_max"]) < 1
