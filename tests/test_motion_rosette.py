"""Rotation numbers and the rosette of the contact path (heundisk.motion.rosette).

The reference is independent of the quadratures: scipy's DOP853 on the Newton-Euler equations
(5)-(12) of the generated right-hand side, with the contact point's velocity integrated from
(11)-(12) (tests/_time_integration.integrate), sampled at t = kT. Off resonance the contact
points x(kT) must be c (1 - e^{ik Δφ}) (on the circle of centre c through the start, each turned
by Δφ) and the path must stay within the annulus one period sweeps; at resonance (the thin
disk's symmetric wobble through the upright, Δφ = 0) x(kT) = k D, the drift D/T.

Tolerance: the same integrations (DOP853, rtol 1e-12) follow these motions' contact points to
1e-9 over 10 periods (tests/test_motion_vs_time_integration.py,
tests/test_motion_time_series.py); 4e-9 here.
"""

from __future__ import annotations

import json
import math
from decimal import Decimal
from fractions import Fraction

import mpmath
import numpy as np
import pytest
from _time_integration import integrate

from heundisk import Disk, InitialState
from heundisk.cli import main
from heundisk.cli.motion import SUMMARY_KEYS
from heundisk.motion import Motion
from heundisk.motion.rosette import rosette

pytestmark = pytest.mark.float_sensitive

TOL = 4e-9
PERIODS = 10
# off resonance: the Euler toy of the README (Δφ/2π ≈ 0.0577)
TOY = (Disk.euler_toy(), ("1.0", "-0.3", "-1/3", "-2"))
# resonance: the thin disk wobbling symmetrically through the upright, b0 = 0 (Δφ = 0 exactly)
WOBBLE = (Disk.thin(), ("pi/2", "0.3", "0", "-1"))


def _float(x: str) -> float:
    return math.pi / 2 if x == "pi/2" else float(Fraction(x))


def _points(case, periods, per_period):
    disk, state = case
    s = Motion(
        disk, InitialState(state[0], state[2], state[3], theta_dot0=state[1]), dps=16
    ).summary()
    assert s.kind == "nutation"
    T = float(s.period)
    times = np.linspace(0.0, periods * T, periods * per_period + 1)
    y = integrate(disk, *(_float(x) for x in state), times)
    return s, times, y[6] + 1j * y[7], per_period


@pytest.fixture(scope="module")
def toy():
    return _points(TOY, 10, 40)


@pytest.fixture(scope="module")
def wobble():
    return _points(WOBBLE, 6, 1)


def _stroboscope_error(s, z, centre, dphi):
    k = np.arange(len(z))
    expected = centre * (1 - np.exp(1j * k * dphi))
    return float(np.max(np.abs(z - expected)))


def test_contact_points_at_kT_lie_on_the_rosette_circle_and_turn_by_delta_phi(toy):
    s, _, z, every = toy
    z = z[::every]
    assert s.resonant is False and s.drift_velocity == 0
    c, dphi = complex(s.rosette_centre), float(s.delta_phi)
    err = _stroboscope_error(s, z, c, dphi)
    assert err < TOL, f"x(kT) off c (1 - e^(ik dphi)) by {err}"
    radius = np.abs(z - c)
    assert np.max(np.abs(radius - float(s.rosette_radius))) < TOL
    assert abs(float(s.mean_precession) - dphi / float(s.period)) < 1e-15
    assert abs(float(s.rotation_number_phi) * 2 * np.pi - dphi) < 1e-15


def test_the_rosette_check_sees_the_wrong_sense_of_rotation(toy):
    # the centre of a rosette turning the other way, D/(1 - e^{-i dphi}): must be rejected
    s, _, z, every = toy
    z = z[::every]
    D, dphi = complex(s.contact_displacement), float(s.delta_phi)
    wrong = D / (1 - np.exp(-1j * dphi))
    assert _stroboscope_error(s, z, wrong, -dphi) > 1e-3
    # and a centre off by 1e-7 of its size
    c = complex(s.rosette_centre) * (1 + 1e-7)
    assert _stroboscope_error(s, z, c, dphi) > 10 * TOL


def test_off_resonance_the_path_stays_in_the_annulus_of_one_period(toy):
    s, _, z, every = toy
    c = complex(s.rosette_centre)
    first = np.abs(z[: every + 1] - c)  # one period
    later = np.abs(z - c)
    assert np.max(later) <= np.max(first) + TOL
    assert np.min(later) >= np.min(first) - 2 * np.max(np.abs(np.diff(first)))  # sampled min


def test_at_resonance_the_rosette_drifts_with_mean_velocity_D_over_T(wobble):
    s, times, z, _ = wobble
    assert s.delta_phi == 0 and s.resonant is True
    assert s.rosette_centre is None and s.rosette_radius is None
    D, T = complex(s.contact_displacement), float(s.period)
    k = np.arange(len(z))
    err = float(np.max(np.abs(z - k * D)))
    assert err < TOL, f"x(kT) off k D by {err}"
    v = complex(s.drift_velocity)
    assert abs(v - D / T) < 1e-15
    assert abs(z[-1] / times[-1] - v) < TOL / times[-1]
    assert abs(v) > 0.5  # a real drift, about one radius per unit time


def test_rosette_resonance_is_decided_to_the_digits_asked():
    with mpmath.workdps(60):
        D, T = mpmath.mpc(1, 2), mpmath.mpf(3)
        near = 2 * mpmath.pi * (1 + mpmath.mpf(10) ** -30)
        r = rosette(D, near, T, 16)
        assert r.resonant and r.centre is None and r.drift_velocity == D / T
        off = 2 * mpmath.pi + mpmath.mpf(10) ** -10
        r = rosette(D, off, T, 16)
        assert not r.resonant and r.drift_velocity == 0
        # c (1 - e^{i dphi}) = D, the direct form at 60 digits (the code uses the half angle)
        back = r.centre * (1 - mpmath.expj(off))
        assert abs(back - D) < mpmath.mpf(10) ** -45 * abs(D)
        assert abs(r.radius - abs(D) / (2 * abs(mpmath.sin(off / 2)))) < 1e-40 * r.radius
        # its error estimate carries the 1/|1 - rho| ~ 1e10 of the conditioning
        r = rosette(D, off, T, 16, error_delta_phi=mpmath.mpf(10) ** -20)
        assert r.error > mpmath.mpf(10) ** -11 * r.radius


def test_a_centre_short_of_digits_is_flagged_by_its_error_estimate(toy):
    # the fast sibling of the next test: the estimate asks for the recomputation
    s = toy[0]
    D, dphi, err = s.contact_displacement, s.delta_phi, s.errors["delta_phi"]
    r = rosette(D, dphi, 1, 8, error_delta_phi=mpmath.mpf(10) ** -5)
    assert r.error > mpmath.mpf(10) ** -9 * r.radius
    r = rosette(D, dphi, 1, 8, error_delta_phi=err)
    assert r.error <= mpmath.mpf(10) ** -17 * r.radius


@pytest.mark.slow
def test_a_centre_short_of_digits_is_recomputed_at_more_digits(toy):
    ref = toy[0].rosette_centre  # 16 digits
    disk, state = TOY
    mo = Motion(disk, InitialState(state[0], state[2], state[3], theta_dot0=state[1]), dps=8)
    nut = mo.nutation()
    nut.error["delta_phi"] = mpmath.mpf(10) ** -5  # pretend Δφ is known to 5 digits only
    s = mo.summary()
    err = abs(s.rosette_centre - ref)
    assert err < mpmath.mpf(10) ** -8 * abs(ref), err
    assert s.errors["rosette_centre"] < mpmath.mpf(10) ** -9 * s.rosette_radius


def test_the_new_keys_come_after_the_old_ones_in_order():
    old = SUMMARY_KEYS[: SUMMARY_KEYS.index("time_to_flat") + 1]
    assert len(old) == 16
    assert SUMMARY_KEYS[len(old) :] == (
        "mean_precession",
        "rotation_number_phi",
        "rotation_number_psi",
        "resonant",
        "rosette_centre_x1",
        "rosette_centre_x2",
        "rosette_radius",
        "drift_velocity_x1",
        "drift_velocity_x2",
    )


def test_json_keys_and_the_si_drift_in_metres_per_second(capsys):
    r, g = "0.0381", "9.81"
    with mpmath.workdps(40):
        rate = mpmath.sqrt(mpmath.mpf(g) / mpmath.mpf(r))
        si = ["--theta-dot0", mpmath.nstr(mpmath.mpf("0.3") * rate, 35)]
        si += ["--v0", mpmath.nstr(-rate, 35), "--radius", r, "--g", g]
    base = ["motion", "--disk", "thin", "--theta0", "pi/2", "--b0", "0", "--dps", "12"]
    base += ["--format", "json"]
    assert main([*base, "--theta-dot0", "0.3", "--v0", "-1"]) == 0
    d = json.loads(capsys.readouterr().out, parse_float=Decimal)["summary"]
    assert list(d) == list(SUMMARY_KEYS)
    assert d["resonant"] is True and d["rosette_centre_x1"] is None
    assert main([*base, *si]) == 0
    s = json.loads(capsys.readouterr().out, parse_float=Decimal)["summary"]
    # 12 printed digits of two estimated values: 10^-10 leaves a margin of 5
    with mpmath.workdps(40):
        for key in ("drift_velocity_x1", "drift_velocity_x2"):
            want = mpmath.mpf(str(d[key])) * mpmath.mpf(r) * rate  # r/T: metres per second
            assert abs(mpmath.mpf(str(s[key])) - want) < 1e-10 * abs(want), key


@pytest.mark.slow  # mpmath's Taylor integrator at 30 digits, a few periods (about 30 s)
@pytest.mark.parametrize("case", [TOY, WOBBLE], ids=["toy", "wobble"])
def test_rosette_against_the_30_digit_taylor_integration(case):
    # tests/_motion_reference.py: mpmath.odefun on the Newton-Euler equations at 30 digits; the
    # summary at 25 digits (its centre good to about 10^-24 of |c| ~ 10): 10^-22 leaves 100
    from _motion_reference import trajectory

    disk, state = case
    s = Motion(
        disk, InitialState(state[0], state[2], state[3], theta_dot0=state[1]), dps=25
    ).summary()
    with mpmath.workdps(30):
        th0 = mpmath.pi / 2 if state[0] == "pi/2" else mpmath.mpf(state[0])
        f = trajectory(disk, th0, *(Fraction(x) for x in state[1:]))
        for k in (1, 2, 3):
            y = f(k * s.period)
            x = mpmath.mpc(y[6], y[7])
            if s.resonant:
                want = k * s.contact_displacement
            else:
                want = s.rosette_centre * (1 - mpmath.expj(k * s.delta_phi))
            err = abs(x - want)
            assert err < mpmath.mpf(10) ** -22 * max(abs(want), 1), (k, mpmath.nstr(err, 5))
