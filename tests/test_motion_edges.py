"""The motion at the edges of its domain (issue 20, section 4): starts at theta0 = pi/2.

References are independent of heundisk.motion: the values of issue 20 (a 30-42-digit
Newton-Euler integration) and mpmath's Taylor integration of (5)-(12) here
(tests/_motion_reference.py), with the events located on its dense solution.
"""

import functools

import mpmath
import pytest
from _motion_reference import constants, crossing, trajectory

from heundisk import Disk, InitialState
from heundisk.cli import main
from heundisk.equations._numeric import time_rhs_mp
from heundisk.motion import Motion


def _rel(a, b):
    return abs(mpmath.mpf(a) - mpmath.mpf(b)) / abs(mpmath.mpf(b))


@functools.cache
def _upright_moving_down():
    """euler-toy from pi/2 moving down (theta_dot0 = -0.1, b0 = 0.3, v0 = 1) at 16 digits: one
    Motion for the three tests of this state (its summary costs seconds; at() builds on it)."""
    return Motion(Disk.euler_toy(), InitialState("pi/2", "0.3", "1", theta_dot0="-0.1"), dps=16)


def test_from_the_upright_moving_down_the_way_goes_to_theta_min_and_back():
    # regression: theta_dot0 < 0 at theta0 = pi/2 gave reaches_upright with time_to_end 0.0
    s = _upright_moving_down().summary()
    assert s.kind == "reaches_upright"
    # issue 20: an independent 30-42-digit Newton-Euler integration (15 digits given)
    ref = {
        "time_to_end": "4.64938297915048",
        "theta_min": "1.2140611469",
        "normal_force_min": "0.953912299218931",
        "friction_ratio_max": "0.0953159955456786",
    }
    digits = {"time_to_end": 15, "theta_min": 10, "normal_force_min": 15}
    digits["friction_ratio_max"] = 15
    for key, value in ref.items():
        got = getattr(s, key)
        # the reference is given to `digits` digits: half a unit of its last digit, 4x margin
        bound = 4 * 5 * mpmath.mpf(10) ** -digits[key]
        assert _rel(got, value) <= bound, (key, mpmath.nstr(got, 17), value)


def test_from_the_upright_moving_down_the_time_series_follows_the_integration():
    # regression: --t failed ("the inversion of t(sigma) did not converge")
    ser = _upright_moving_down().at(["0", "1", "2.3", "4"])
    # the reference at 20 digits: its error (~1e-19) is far below the tolerance 1e-14
    with mpmath.workdps(20):
        f = trajectory(Disk.euler_toy(), mpmath.pi / 2, "-0.1", "0.3", "1")
        for i, t in enumerate((0, 1, "2.3", 4)):
            y = f(mpmath.mpf(t))
            for col, k in (("theta", 0), ("phi", 1), ("psi", 2), ("theta_dot", 3)):
                err = abs(ser.columns[col][i] - y[k])
                # dps 16: the series' estimated error is 1e-16 of the size of the values
                assert err <= 1e-14, (col, t, mpmath.nstr(err, 3))
            for col, k in (("x1", 6), ("x2", 7)):
                assert abs(ser.columns[col][i] - y[k]) <= 1e-14, (col, t)


def test_from_the_upright_at_rest_tipping_outwards_ends_at_once(capsys):
    # regression: ZeroDivisionError in quadrature.time_to_end; here the tilt's acceleration at
    # pi/2 is positive: the disk tips onto its second rim at t = 0
    disk = Disk.euler_toy()
    with mpmath.workdps(30):
        a, bt, e = constants(disk)
        y = (mpmath.pi / 2, 0, 0, 0, mpmath.mpf(3), mpmath.mpf("0.3"), 0, 0)
        accel = time_rhs_mp(0, y, a, bt, e)[3]
    assert accel > 0, accel
    mo = Motion(disk, InitialState("pi/2", 3, "0.3", theta_dot0=0), dps=16)
    s = mo.summary()
    assert (s.kind, s.time_to_end) == ("reaches_upright", 0)
    # Newton's law for the centre, at rest at pi/2: N = 1 + z'' = 1 - (e/2) theta''
    with mpmath.workdps(30):
        N = 1 - e / 2 * accel
    assert _rel(s.normal_force_min, N) <= 1e-15, (s.normal_force_min, N)
    ser = mo.at(["0", "1"])
    assert [float(t) for t in ser.columns["t"]] == [0.0]
    assert ser.event_time == 0
    assert (
        main(
            [
                "motion",
                "--disk",
                "euler-toy",
                "--theta0",
                "pi/2",
                "--theta-dot0",
                "0",
                "--b0",
                "3",
                "--v0",
                "0.3",
                "--t",
                "0,1",
            ]
        )
        == 0
    )
    capsys.readouterr()


@pytest.mark.parametrize("rate", ["0", "-0.1"])
def test_from_the_upright_with_no_precession_is_legal(rate):
    # regression: exit 1, "a value cancels ... (is it 0 there?)": b0 = 0 at the rounded pi/2
    mo = Motion(Disk.euler_toy(), InitialState("pi/2", 0, 1, theta_dot0=rate), dps=16)
    s = mo.summary()
    assert s.kind == "reaches_upright"
    if rate == "0":
        # at rest upright with spin 1 and no precession, the tilt's acceleration is positive
        assert s.time_to_end == 0
        return
    # the reference at 24 digits: its error (~1e-22) is far below the tolerance 1e-15
    with mpmath.workdps(24):
        f = trajectory(Disk.euler_toy(), mpmath.pi / 2, rate, 0, 1)
        t_min = crossing(f, 3, 0, s.time_to_end / 2)
        theta_min = f(t_min)[0]
        t_end = crossing(f, 0, mpmath.pi / 2, s.time_to_end)
    assert _rel(s.theta_min, theta_min) <= 1e-15, (s.theta_min, theta_min)
    assert _rel(s.time_to_end, t_end) <= 1e-15, (s.time_to_end, t_end)


# --- a centrifugal barrier: b = p b1 + q b2 with q != 0 turns the tilt before theta = 0


def test_a_part_in_b2_is_a_barrier_the_motion_is_a_nutation():
    # regression: printed falls_flat; issue 20 (independent integration): theta_min ~ 3.536e-10
    mo = Motion(Disk.thin(), InitialState("1e-6", 1, 1, theta_dot0=0), dps=16)
    s = mo.summary()
    assert s.kind == "nutation"
    assert abs(s.theta_min - mpmath.mpf("3.536e-10")) <= mpmath.mpf("0.0005e-10"), s.theta_min
    assert _rel(s.theta_max, "1e-6") <= 1e-20, s.theta_max


def _tiny_part_in_b2():
    # b0 = 1e-12 puts a part q ~ 8.4e-16 of b2 in b
    return Motion(Disk.thin(), InitialState("0.3", "1e-12", 0, theta_dot0="-0.1"), dps=16)


def test_a_tiny_part_in_b2_is_a_barrier_too():
    # regression: printed falls_flat. What decides the kind: the barrier and the turning points
    # (the summary's quadratures down to theta ~ 2e-15 take seconds: the slow test below)
    from heundisk.motion.turning_points import turning_points

    mo = _tiny_part_in_b2()
    assert mo.pot.barrier(20) != 0
    tp = turning_points(mo.pot, digits=2 * mo.dps + 20)
    assert tp.kind == "nutation"
    assert 0 < tp.theta_min < mpmath.mpf("1e-12"), tp.theta_min


@pytest.mark.slow
def test_a_tiny_part_in_b2_is_a_barrier_in_the_summary():
    s = _tiny_part_in_b2().summary()
    assert s.kind == "nutation"
    assert 0 < s.theta_min < mpmath.mpf("1e-12"), s.theta_min


def test_no_part_in_b2_falls_flat():
    mo = Motion(Disk.euler_toy(), InitialState("0.5", 0, 0, theta_dot0=0), dps=16)
    assert mo.pot.barrier(20) == 0
    assert mo.summary().kind == "falls_flat"


@pytest.mark.slow
def test_the_barrier_nutation_agrees_with_the_time_integration():
    # mpmath's Taylor integration over one period (~45 s): theta(T/2) = theta_min, theta(T) =
    # theta_max, and the advances of phi, psi and of the contact point
    mo = Motion(Disk.thin(), InitialState("1e-6", 1, 1, theta_dot0=0), dps=16)
    s = mo.summary()
    with mpmath.workdps(18):
        f = trajectory(Disk.thin(), mpmath.mpf("1e-6"), 0, 1, 1)
        half, full = f(s.period / 2), f(s.period)
    # 16 digits asked: 1e-16 relative, a 4x margin on the last printed digit
    assert _rel(s.theta_min, half[0]) <= 4e-16, (s.theta_min, half[0])
    for got, want in (
        (s.delta_phi, full[1]),
        (s.delta_psi, full[2]),
        (s.contact_displacement.real, full[6]),
        (s.contact_displacement.imag, full[7]),
    ):
        assert _rel(got, want) <= 4e-15, (got, want)


# --- falling flat (q = 0): the time to theta = 0 (new key time_to_flat)


def _pendulum(disk, theta0):
    """b = v0 = 0: the disk pivots about its fixed contact point, a compound pendulum.

    The centre is at height z = sin(theta) + (e/2) cos(theta); the moment of inertia about the
    pivot is J = alpha + 1 + e^2/4. Returns (E, time from theta0 at rest to theta = 0).
    """
    a, _, e = constants(disk)
    J = a + 1 + e * e / 4

    def z(t):
        return mpmath.sin(t) + e / 2 * mpmath.cos(t)

    E = z(theta0)
    return E, mpmath.quad(lambda t: 1 / mpmath.sqrt(2 * (E - z(t)) / J), [0, theta0])


@functools.cache
def _flat25():
    """euler-toy 0.5, 0, 0, 0 at 25 digits (the compound pendulum), shared by two tests."""
    return Motion(Disk.euler_toy(), InitialState("0.5", 0, 0, theta_dot0=0), dps=25).summary()


def test_the_time_to_fall_flat():
    # regression: there was no time to the end for falls_flat; issue 20: t = 1.2367017395...
    disk = Disk.euler_toy()
    s = _flat25()
    with mpmath.workdps(40):
        E, t = _pendulum(disk, mpmath.mpf("0.5"))
    assert _rel(s.energy, E) <= 1e-25, (s.energy, E)
    assert _rel(s.time_to_flat, "1.2367017395") <= 4e-11, s.time_to_flat
    # 25 digits asked (estimated): 4x margin
    assert _rel(s.time_to_flat, t) <= 4e-25, (mpmath.nstr(s.time_to_flat, 30), t)
    assert s.time_to_end is None


def test_the_time_to_fall_flat_is_a_new_key_after_the_others(capsys):
    import json
    from decimal import Decimal

    from heundisk.cli.motion import SUMMARY_KEYS

    assert SUMMARY_KEYS[15] == "time_to_flat"  # new keys come after it (issue 22)
    main(
        [
            "motion",
            "--disk",
            "euler-toy",
            "--theta0",
            "0.5",
            "--theta-dot0",
            "0",
            "--b0",
            "0",
            "--v0",
            "0",
            "--format",
            "json",
        ]
    )
    d = json.loads(capsys.readouterr().out, parse_float=Decimal)["summary"]
    assert list(d)[: len(SUMMARY_KEYS)] == list(SUMMARY_KEYS)
    assert str(d["time_to_flat"]).startswith("1.236701739521677")


# --- what the summary names: the turning points visited, the grazing contact at pi/2
# (reaches_upright: tests/test_motion_event.py, theta_min only on the falling way)


def test_falls_flat_names_only_a_turning_point_it_visits():
    # regression: theta_max was the orbit's upper turning point even for a disk moving straight
    # down; b = v0 = 0 is the compound pendulum: theta_max is where sin + (e/2) cos = E again
    disk = Disk.euler_toy()
    down = Motion(disk, InitialState("0.5", 0, 0, theta_dot0="-0.1"), dps=8).summary()
    assert down.kind == "falls_flat" and down.theta_max is None, down.theta_max
    up = Motion(disk, InitialState("0.5", 0, 0, theta_dot0="0.1"), dps=8)
    _, _, e = constants(disk)
    with mpmath.workdps(20):
        J = constants(disk)[0] + 1 + e * e / 4
        E = mpmath.sin(0.5) + e / 2 * mpmath.cos(0.5) + J * mpmath.mpf("0.1") ** 2 / 2
        top = mpmath.findroot(lambda t: mpmath.sin(t) + e / 2 * mpmath.cos(t) - E, 0.51)
    s = up.summary()
    assert s.kind == "falls_flat" and _rel(s.theta_max, top) <= 4e-8, (s.theta_max, top)


def test_a_start_upright_falling_back_grazes_the_second_rim():
    disk = Disk.euler_toy()
    with mpmath.workdps(30):
        a, bt, e = constants(disk)
        accel = time_rhs_mp(0, (mpmath.pi / 2, 0, 0, 0, mpmath.mpf("0.3"), 1, 0, 0), a, bt, e)[3]
    assert accel < 0, accel  # the tilt falls back from pi/2: theta_max = pi/2, both rims touch
    mo = Motion(disk, InitialState("pi/2", "0.3", 1, theta_dot0=0), dps=8)
    assert len(mo.notes()) == 1 and "both rims" in mo.notes()[0], mo.notes()
    # no note for a planar disk (regular upright) or a nutation below pi/2
    assert Motion(Disk.thin(), InitialState("pi/2", "0.3", 1, theta_dot0=0), dps=8).notes() == []
    assert Motion(disk, InitialState("1.0", "1", "-2", theta_dot0=0), dps=8).notes() == []


@pytest.mark.slow
def test_the_grazing_note_on_the_command_line(capsys):
    import json

    args = ["motion", "--disk", "euler-toy", "--theta0", "pi/2", "--theta-dot0", "0"]
    assert main([*args, "--b0", "0.3", "--v0", "1", "--format", "json", "--dps", "8"]) == 0
    out = capsys.readouterr()
    assert "heundisk: note: theta_max = pi/2: both rims" in out.err
    doc = json.loads(out.out)
    assert doc["summary"]["kind"] == "nutation" and "both rims" in doc["meta"]["notes"][0]


def test_steady_upright_of_a_thick_disk_says_both_rims_touch(capsys):
    import json

    assert main(["steady", "--disk", "euler-toy", "--theta", "pi/2", "--v0", "1"]) == 0
    assert "heundisk: note: theta = pi/2: both rims" in capsys.readouterr().err
    main(["steady", "--disk", "euler-toy", "--theta", "pi/2", "--v0", "1", "--format", "json"])
    assert "both rims" in json.loads(capsys.readouterr().out)["meta"]["notes"][0]
    for disk, theta in (("thin", "pi/2"), ("euler-toy", "1.2")):
        assert main(["steady", "--disk", disk, "--theta", theta, "--v0", "1"]) == 0
        assert "note" not in capsys.readouterr().err


# --- a nearly steady state: the steady b rounded to 13 digits is a tiny nutation


def test_a_rounded_steady_state_is_its_small_nutation():
    # regression: exit 1, "no certified positive value of E - U next to theta0" (the other
    # turning point, ~1e-14 away, lay inside the scan's first step of 1e-12)
    from heundisk import steady

    disk = Disk.euler_toy()
    mo = Motion(disk, InitialState("1.2", "0.0474621792975", -3, theta_dot0=0), dps=12)
    s = mo.summary()
    assert s.kind == "nutation"
    # the independent references: the steady module's closed-form omega^2 at this tilt (ball
    # arithmetic) and the tilt's acceleration at the start from the Newton-Euler equations
    (st,) = [m for m in steady.from_v0(disk, "1.2", -3, dps=30) if m.b < 1]
    with mpmath.workdps(40):
        a, bt, e = constants(disk)
        y = (mpmath.mpf("1.2"), 0, 0, 0, mpmath.mpf("0.0474621792975"), mpmath.mpf(-3), 0, 0)
        accel = time_rhs_mp(0, y, a, bt, e)[3]
        omega = mpmath.sqrt(st.omega2)
        # the period -> 2 pi/omega as the amplitude -> 0: here the amplitude is 1e-14 and b0 is
        # 2.4e-14 from the steady b (a relative change of that order in omega), below 1e-12
        assert _rel(s.period, 2 * mpmath.pi / omega) <= 4e-12, (s.period, 2 * mpmath.pi / omega)
        # the other turning point at theta0 + 2 theta''/omega^2 (to first order in the amplitude)
        other = (s.theta_min if accel < 0 else s.theta_max) - mpmath.mpf("1.2")
        want = 2 * accel / st.omega2
        assert abs(want) < 1e-13, want
        # first order: the relative error is O(d U'''/U'') ~ 1e-14; a 100x margin
        assert _rel(other, want) <= 1e-12, (other, want)


# --- huge spin and tilts below 1e-8 (issue 20: refused, "no certified positive value ...")


def test_a_huge_spin_has_two_turning_points():
    # regression: refused; the gyroscopic stiffness (U'' ~ 3e12) puts the other turning point
    # 2.7e-13 from theta0, inside the scan's first step (the fast sibling of the next test)
    tp = Motion(Disk.euler_toy(), InitialState("1.0", 0, "1e6", theta_dot0=0), dps=8)._turning()
    assert tp.kind == "nutation" and tp.theta_max == 1, tp
    assert 1e-13 < 1 - tp.theta_min < 1e-12, tp.theta_min


@pytest.mark.slow
def test_a_huge_spin_is_a_fast_tiny_nutation():
    # the period, the amplitude and the advances against the Newton-Euler integration (~7 s)
    disk = Disk.euler_toy()
    s = Motion(disk, InitialState("1.0", 0, "1e6", theta_dot0=0), dps=16).summary()
    assert s.kind == "nutation"
    with mpmath.workdps(36):  # theta - 1 ~ 1e-13 to 16 digits of itself: 29 digits of theta
        f = trajectory(disk, mpmath.mpf(1), 0, 0, "1e6")
        half, full = f(s.period / 2), f(s.period)
        # the amplitude (2.7e-13) to 16 digits of theta0 at least, and relative to itself
        assert abs(half[0] - s.theta_min) <= 4e-16 * abs(1 - s.theta_min), (half[0], s.theta_min)
        assert abs(full[0] - 1) <= 4e-16 * abs(1 - s.theta_min), full[0]
        # 16 digits asked (estimated): 4x margin on the psi advance and the displacement
        assert _rel(s.delta_psi, full[2]) <= 4e-16, (s.delta_psi, full[2])
        assert _rel(s.contact_displacement.real, full[6]) <= 4e-16, (s.contact_displacement, full)


def test_a_tilt_below_1e_minus_8_is_a_nutation_behind_its_barrier():
    # regression: refused (the scan started at 1e-8, above theta0): the fast sibling of the
    # two slow tests below (the turning points only)
    mo = Motion(Disk.thin(), InitialState("1e-9", 1, 1, theta_dot0=0), dps=8)
    tp = mo._turning()
    assert tp.kind == "nutation" and _rel(tp.theta_max, "1e-9") <= 1e-25, tp.theta_max
    assert 0 < tp.theta_min < mpmath.mpf("1e-13"), tp.theta_min


@pytest.mark.slow
def test_a_tilt_below_1e_minus_8_at_a_quarter_period():
    # the motion at a quarter period against the Newton-Euler integration (~15 s): the time
    # series uses the period and the series of t(u), a wrong quadrature moves theta there
    disk = Disk.thin()
    mo = Motion(disk, InitialState("1e-9", 1, 1, theta_dot0=0), dps=16)
    s = mo.summary()
    ser = mo.at([s.period / 4])
    with mpmath.workdps(22):
        y = trajectory(disk, mpmath.mpf("1e-9"), 0, 1, 1)(s.period / 4)
    # dps 16, relative to the size of each angle over the period (phi and psi change mostly
    # near theta_min, where b ~ 1e10): 4x margin
    for col, k, size in (
        ("theta", 0, s.theta_max),
        ("phi", 1, s.delta_phi),
        ("psi", 2, s.delta_psi),
    ):
        err = abs(ser.columns[col][0] - y[k])
        assert err <= 4e-16 * abs(size), (col, ser.columns[col][0], y[k])


@pytest.mark.slow
def test_a_tilt_below_1e_minus_8_reaches_its_theta_min_at_half_the_period():
    # the Newton-Euler integration through the barrier (b ~ 1e10 there; ~40 s)
    disk = Disk.thin()
    s = Motion(disk, InitialState("1e-9", 1, 1, theta_dot0=0), dps=16).summary()
    with mpmath.workdps(22):
        half = trajectory(disk, mpmath.mpf("1e-9"), 0, 1, 1)(s.period / 2)
    assert _rel(s.theta_min, half[0]) <= 4e-16, (s.theta_min, half[0])


# --- falling flat: the friction ratio's supremum is its theta -> 0 limit


def test_falls_flat_prints_the_supremum_of_the_friction_ratio():
    # regression: printed 5.606069027829611999532674, the maximum over [theta_c, theta0] with a
    # cut-off theta_c ~ 3e-9; issue 20: the supremum is 5.606069091844779098 (the theta -> 0
    # limit), and the generated force functions at theta = 0 (another transcription of the
    # sympy forces than the closed form in Motion._flat_limit) give it to 25 digits
    from heundisk.equations._numeric_forces import friction_force_mp, normal_force_mp

    disk = Disk.euler_toy()
    s = _flat25()
    assert _rel(s.friction_ratio_max, "5.606069091844779098") <= 4 * 5e-19, s.friction_ratio_max
    with mpmath.workdps(40):
        a, bt, e = constants(disk)
        E, _ = _pendulum(disk, mpmath.mpf("0.5"))
        J = a + 1 + e * e / 4
        td = -mpmath.sqrt(2 * (E - e / 2) / J)
        N = normal_force_mp(0, td, 0, 0, a, bt, e)
        fu, fn = friction_force_mp(0, td, 0, 0, a, bt, e)
        ref = mpmath.sqrt(fu * fu + fn * fn) / N
    assert _rel(s.friction_ratio_max, ref) <= 4e-25, (s.friction_ratio_max, ref)
    assert s.normal_force_min <= N * (1 + mpmath.mpf(10) ** -25), (s.normal_force_min, N)


@pytest.mark.slow
def test_the_flat_limit_of_the_forces_from_the_sympy_derivation():
    # Motion._flat_limit's closed form against heundisk.equations.forces (~70 s to derive)
    import sympy as sp

    from heundisk.equations import forces
    from heundisk.equations import kinematics as k

    w = sp.Symbol("w", positive=True)
    sub = {k.theta: 0, k.phid: 0, k.psid: 0, k.thetad: sp.sqrt(w)}
    J = k.alpha + 1 + k.e**2 / 4
    N0 = (4 * k.alpha + k.e**2) / (4 * J) - k.e * w / 2
    assert sp.simplify(forces.normal_force().subs(sub) - N0) == 0
    Fu, Fn = forces.friction_force()
    assert sp.simplify(Fu.subs(sub)) == 0
    assert sp.simplify(Fn.subs(sub) - (w - k.e / (2 * J))) == 0


# --- near the separatrix of the unstable upright (thin disk, b0 = 0, v0 = 0.5: omega^2 = -0.2)


def _upright(eps, dps=16):
    return Motion(Disk.thin(), InitialState("pi/2", 0, "0.5", theta_dot0=eps), dps=dps)


def test_near_the_separatrix_the_saddle_is_found_and_mapped():
    # the sinh map's centre and width: by the mirror symmetry of the planar disk the maximum of
    # U is at pi/2; there E - U = J eps^2/2 (the start) and U'' = J omega^2 with the steady
    # module's omega^2 = -0.2 (closed form, ball arithmetic): delta = eps/sqrt(0.2)
    from heundisk import steady
    from heundisk.motion.quadrature import _Nodes, _saddle

    (st,) = steady.from_v0(Disk.thin(), "pi/2", "0.5", dps=20)
    mo = _upright("0.001", dps=8)
    tp = mo._turning()
    (theta_s, delta), extra = _saddle(_Nodes(mo.pot, tp, 40))
    with mpmath.workdps(30):
        assert abs(theta_s - mpmath.pi / 2) <= 1e-25, theta_s
        want = mpmath.mpf("0.001") / mpmath.sqrt(-st.omega2)
    # U'' by a central difference of step 10^-10 at 40 digits: error ~ 1e-20; the secant
    # stops within 10^-32 of pi/2 (the cubic term of U' is 0 by symmetry): 4x on 1e-20
    assert _rel(delta, want) <= 4e-20, (delta, want)
    assert extra >= 6, extra  # E - U(pi/2) ~ 1e-6 of U: six digits cancel


@pytest.mark.slow
@pytest.mark.parametrize("eps", ["0.01", "0.001"])
def test_near_the_separatrix_the_motion_follows_the_integration(eps):
    # regression: "did not converge ... with 4096 nodes" (0.001; 0.01 took 32 s of CPU); the
    # time series (float64 path) and the quarter period against the Newton-Euler integration
    mo = _upright(eps)
    s = mo.summary()
    assert s.kind == "nutation" and mo.nutation().saddle is not None
    times = [s.period / 4, s.period * 3 / 8, s.period / 2]
    ser = mo.at(times)
    with mpmath.workdps(20):
        f = trajectory(Disk.thin(), mpmath.pi / 2, eps, 0, "0.5")
        ys = [f(t) for t in times]
    # theta_max at a quarter period (the start at pi/2 is the middle of the rising half)
    assert _rel(ys[0][0], s.theta_max) <= 4e-16, (ys[0][0], s.theta_max)
    for i, y in enumerate(ys):
        for col, k in (("theta", 0), ("phi", 1), ("psi", 2), ("x1", 6), ("x2", 7)):
            # dps 16 of the size of the values over a period (|x| <= the path length)
            err = abs(ser.columns[col][i] - y[k])
            assert err <= 4e-16 * max(1, abs(s.delta_psi)), (col, i, ser.columns[col][i], y[k])


@pytest.mark.slow
def test_near_the_separatrix_the_period_grows_like_log_one_over_eps():
    # T(eps) = (4/lambda) log(1/eps) + C + O(eps^2 log eps) with lambda = sqrt(-omega^2) =
    # sqrt(0.2) (the linearisation at the saddle): the difference of two periods is known
    T6, T9 = (_upright(e).summary().period for e in ("1e-6", "1e-9"))
    with mpmath.workdps(30):
        want = 4 / mpmath.sqrt(mpmath.mpf("0.2")) * mpmath.log(1000)
    # O(eps^2 log eps) ~ 1e-11 at eps = 1e-6: 4x
    assert abs((T9 - T6) - want) <= 4e-11 * want, (T9 - T6, want)


# --- the precision range of heundisk motion (the quadratures' 4096 nodes)


def test_a_failure_to_converge_names_the_range():
    # the message of an ordinary nutation that runs out of nodes states the documented range
    from heundisk.motion.quadrature import _N_MAX, _not_converged

    class Plain:  # the samples of an ordinary nutation: G of one size
        def __init__(self):
            self.cache = {k: (1, mpmath.mpf(1 + k / 10), 0, 0, 1) for k in range(8)}

    nodes = Plain()
    text = _not_converged(nodes, 3000)
    assert f"3000 digits with {_N_MAX} nodes" in text and "--dps up to about 800" in text
    nodes.cache[3] = (mpmath.mpf("1.57"), mpmath.mpf("1e-9"), 0, 0, 1)
    assert "separatrix" in _not_converged(nodes, 16)


@pytest.mark.slow
def test_the_nodes_per_digit_of_the_documented_range():
    # README and --dps help: about 5 nodes per digit on the README's state, so 4096 nodes reach
    # about 800 digits; measured at 100 digits (512 nodes), a power of two above 5 per digit
    mo = Motion(Disk.euler_toy(), InitialState("1.0", "-1/3", "-2", theta_dot0="-0.3"), dps=100)
    assert mo.nutation().nodes <= 8 * 100, mo.nutation().nodes


# --- the time series of a disk that falls flat, and the times of the turning points visited
# (review of issues 20/21, items 2 and 3)


def _pendulum_state(disk, theta0, theta_dot0, t):
    """The compound pendulum (b = v0 = 0) at time t: (theta, theta_dot, N), by its quadrature.

    Independent of heundisk.motion: t(theta) = int dtheta / sqrt(2(E - z)/J) from theta0 down to
    theta, inverted by the secant method; N = 1 + z'' (the centre's vertical acceleration, M = g
    = 1) with z'' = z'(theta) theta'' + z''(theta) theta_dot^2 and J theta'' = -z'(theta).
    Only for a disk moving down from theta0 (theta_dot0 <= 0).
    """
    a, _, e = constants(disk)
    J = a + 1 + e * e / 4

    w0 = J * mpmath.mpf(theta_dot0) ** 2 / 2

    def rate_below(dl):
        # E - z(theta0 - dl) by the difference formulas of sin and cos (no cancellation)
        c = mpmath.cos(theta0 - dl / 2) - e / 2 * mpmath.sin(theta0 - dl / 2)
        return mpmath.sqrt(2 * (w0 + 2 * mpmath.sin(dl / 2) * c) / J)

    def time(x):
        # y = theta0 - (theta0 - x) u^2 takes out the sqrt singularity of a start at rest
        d = theta0 - x
        return mpmath.quad(lambda u: 2 * d * u / rate_below(d * u * u), [0, 1])

    th = mpmath.findroot(lambda x: time(x) - t, (theta0 * (1 - t / 2), theta0 * (1 - t)))
    td = -rate_below(theta0 - th)
    dz = mpmath.cos(th) - e / 2 * mpmath.sin(th)
    ddz = -mpmath.sin(th) - e / 2 * mpmath.cos(th)
    return th, td, 1 + dz * (-dz / J) + ddz * td * td


def test_falls_flat_has_its_time_series_up_to_theta_0():
    # regression: at() raised MotionKindError for falls_flat ("the quadratures do not reach
    # theta = 0") although time_to_flat is a quadrature to theta = 0
    disk = Disk.euler_toy()
    mo = Motion(disk, InitialState("0.5", 0, 0, theta_dot0=0), dps=16)
    with mpmath.workdps(40):
        _, t_flat = _pendulum(disk, mpmath.mpf("0.5"))
        times = ["0.5", "1.2", mpmath.nstr(t_flat, 25), "2"]
    ser = mo.at(times)
    with mpmath.workdps(25):
        # the rows stop at the event (as for reaches_upright): t = 2 > time_to_flat has none
        assert len(ser) == 3 and _rel(ser.event_time, t_flat) <= 4e-16, ser.event_time
        for i, t in enumerate(times[:2]):
            th, td, N = _pendulum_state(disk, mpmath.mpf("0.5"), 0, mpmath.mpf(t))
            for col, want in (("theta", th), ("theta_dot", td), ("normal_force", N)):
                # dps 16 (estimated): 1e-16 of the size, a 4x margin on the last digit
                assert _rel(ser.columns[col][i], want) <= 4e-16, (col, t, ser.columns[col][i])
        # at theta = 0: theta_dot^2 = 2(E - e/2)/J (the centre at height e/2 on the face)
        a, _, e = constants(disk)
        J = a + 1 + e * e / 4
        E = mpmath.sin(0.5) + e / 2 * mpmath.cos(0.5)
        assert abs(ser.theta[2]) <= 4e-16, ser.theta[2]
        assert _rel(ser.theta_dot[2], -mpmath.sqrt(2 * (E - e / 2) / J)) <= 4e-16
        for col in ("phi", "psi", "x1", "x2", "phi_dot", "psi_dot"):
            assert all(v == 0 for v in ser.columns[col]), col  # b = v0 = 0: planar, no rolling


def test_falls_flat_time_series_at_more_digits_follows_the_newton_euler_integration():
    # the mpmath path (dps > 18) against mpmath's Taylor integration of (5)-(12) at 25 digits
    disk = Disk.euler_toy()
    ser = Motion(disk, InitialState("0.5", 0, 0, theta_dot0="0.1"), dps=20).at(["0.7", "1.2"])
    with mpmath.workdps(25):
        f = trajectory(disk, mpmath.mpf("0.5"), "0.1", 0, 0)
        for i, t in enumerate(("0.7", "1.2")):
            y = f(mpmath.mpf(t))
            for col, k in (("theta", 0), ("theta_dot", 3)):
                err = _rel(ser.columns[col][i], y[k])
                assert err <= 4e-20, (col, t, mpmath.nstr(err, 3))


def test_falls_flat_time_series_on_the_command_line(capsys):
    import json
    from decimal import Decimal

    args = ["motion", "--disk", "euler-toy", "--theta0", "0.5", "--theta-dot0", "0"]
    args += ["--b0", "0", "--v0", "0", "--t", "0.5,1.2,2"]
    assert main(args) == 0
    out = capsys.readouterr()
    rows = out.out.strip().splitlines()
    assert rows[0].startswith("t,theta") and len(rows) == 3, out.out
    assert rows[2].startswith("1.2,0.0304748832875510"), rows[2]
    assert "lies flat (theta = 0) at t = 1.236701739521677; the series stops" in out.err
    assert main([*args, "--format", "json"]) == 0
    meta = json.loads(capsys.readouterr().out, parse_float=Decimal)["meta"]
    assert meta["event"] == "falls_flat" and str(meta["event_time"]).startswith("1.2367017395")


def test_the_time_to_the_turning_point_visited_on_the_way_to_the_upright():
    # regression: theta_min was printed, time_to_theta_min empty. From pi/2 back to pi/2 the way
    # down and the way up take the same time (time reversal): half of issue 20's independent
    # return time 4.64938297915048 (15 digits given: half a unit of the last, 4x margin)
    s = _upright_moving_down().summary()
    assert s.theta_min is not None and s.time_to_theta_max is None
    half = mpmath.mpf("4.64938297915048") / 2
    assert _rel(s.time_to_theta_min, half) <= 4 * 5e-15, (s.time_to_theta_min, half)


@pytest.mark.slow
def test_the_time_to_the_turning_point_visited_follows_the_integration():
    # the Taylor integration's theta_dot = 0 locates the turning point (~8 s)
    mo = Motion(Disk.euler_toy(), InitialState("pi/2", "0.3", "1", theta_dot0="-0.1"), dps=16)
    s = mo.summary()
    assert s.time_to_theta_max is None
    with mpmath.workdps(25):
        f = trajectory(Disk.euler_toy(), mpmath.pi / 2, "-0.1", "0.3", "1")
        t_min = crossing(f, 3, 0, mpmath.mpf("2.32"))
        assert _rel(f(t_min)[0], s.theta_min) <= 4e-16
    # 16 digits asked: 4x margin on the last one
    assert _rel(s.time_to_theta_min, t_min) <= 4e-16, (s.time_to_theta_min, t_min)


def test_the_time_to_the_turning_point_of_a_disk_that_falls_flat():
    # regression: from rest at theta_max the time was empty (a nutation prints 0 there)
    disk = Disk.euler_toy()
    rest = Motion(disk, InitialState("0.5", 0, 0, theta_dot0=0), dps=8).summary()
    assert rest.theta_max == mpmath.mpf("0.5") and rest.time_to_theta_max == 0
    up = Motion(disk, InitialState("0.5", 0, 0, theta_dot0="0.1"), dps=16).summary()
    a, _, e = constants(disk)
    with mpmath.workdps(30):
        J = a + 1 + e * e / 4
        E = mpmath.sin(0.5) + e / 2 * mpmath.cos(0.5) + J * mpmath.mpf("0.1") ** 2 / 2

        def gap(x):
            return E - mpmath.sin(x) - e / 2 * mpmath.cos(x)

        top = mpmath.findroot(gap, 0.51)
        # the compound pendulum's time up to its turning point (the sqrt singularity at top
        # removed by x = top - (top - 0.5) u^2)
        d = top - mpmath.mpf("0.5")

        def below(dl):
            # E - z(top - dl) = z(top) - z(top - dl) by the difference formulas (no cancellation)
            c = mpmath.cos(top - dl / 2) - e / 2 * mpmath.sin(top - dl / 2)
            return 2 * mpmath.sin(dl / 2) * c

        t_top = mpmath.quad(lambda u: 2 * d * u / mpmath.sqrt(2 * below(d * u * u) / J), [0, 1])
    assert _rel(up.time_to_theta_max, t_top) <= 4e-16, (up.time_to_theta_max, t_top)


def test_a_disk_moving_straight_down_falls_flat_in_a_positive_time():
    # regression: with theta_dot0 < 0 (no turning point on the way) time_to_flat was the
    # negative of the time (-1.087585432426245 for this state): the rule's span was signed
    disk = Disk.euler_toy()
    mo = Motion(disk, InitialState("0.5", 0, 0, theta_dot0="-0.1"), dps=16)
    s = mo.summary()
    a, _, e = constants(disk)
    with mpmath.workdps(30):
        J = a + 1 + e * e / 4
        E = mpmath.sin(0.5) + e / 2 * mpmath.cos(0.5) + J * mpmath.mpf("0.1") ** 2 / 2

        def rate(x):
            return mpmath.sqrt(2 * (E - mpmath.sin(x) - e / 2 * mpmath.cos(x)) / J)

        t_flat = mpmath.quad(lambda x: 1 / rate(x), [0, 0.5])  # regular: rate > 0 on [0, 0.5]
        assert _rel(s.time_to_flat, t_flat) <= 4e-16, (s.time_to_flat, t_flat)
        ser = mo.at(["0.5", "5"])
        assert len(ser) == 1 and _rel(ser.event_time, t_flat) <= 4e-16
        th, td, N = _pendulum_state(disk, mpmath.mpf("0.5"), "-0.1", mpmath.mpf("0.5"))
        for col, want in (("theta", th), ("theta_dot", td), ("normal_force", N)):
            assert _rel(ser.columns[col][0], want) <= 4e-16, (col, ser.columns[col][0], want)
