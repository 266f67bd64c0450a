"""The first integrals E, p, q of a state: constant along a motion, and right against
independent evaluations (the hypergeometric basis, the mpmath energy)."""

from fractions import Fraction

import flint
import mpmath
import pytest

import heundisk
from heundisk import Disk, InitialState, ParameterError, solve
from heundisk.motion import EffectivePotential, Motion

DPS = 30
# a thick, a planar and a hoop nutation (the planar one crosses the upright, theta > pi/2)
MOTIONS = [
    (Disk.euler_toy(), InitialState("1.0", "1", "-2", theta_dot0=0)),
    (Disk.thin(), InitialState("1.2", "1", "-2", theta_dot0="0.3")),
    (Disk.hoop(), InitialState("1.2", "0.5", "1", theta_dot0="0.3")),
]
TIMES = ["0.7", "1.9", "3.3", "5.05"]


def _state(t):
    """A state written here as (θ0, θ̇0, b0, v0), as the one state type."""
    return InitialState(t[0], t[2], t[3], theta_dot0=t[1])


def _relative_changes(disk, states, ref):
    out = []
    for st in states:
        got = heundisk.integrals(disk, st if isinstance(st, InitialState) else _state(st), dps=DPS)
        with mpmath.workdps(80):
            out.append(
                max(
                    abs(mpmath.mpf(x.mid()) - mpmath.mpf(y.mid())) / abs(mpmath.mpf(y.mid()))
                    for x, y in zip(got.balls, ref.balls, strict=True)
                )
            )
    return out


@pytest.mark.parametrize(("disk", "state"), MOTIONS, ids=lambda x: str(x)[:30])
def test_integrals_are_constant_along_a_motion(disk, state):
    # states from the motion's own time series (40 digits), fed back in: E, p, q must agree with
    # those of the initial state to the 30 digits asked (the series' own error, 1e-40 relative,
    # is 1e10 times below the tolerance)
    mo = Motion(disk, state, dps=40)
    assert mo.summary().kind == "nutation"
    c = mo.at(TIMES).columns
    states = [
        (c["theta"][i], c["theta_dot"][i], c["phi_dot"][i], c["psi_dot"][i])
        for i in range(len(TIMES))
    ]
    ref = heundisk.integrals(disk, state, dps=DPS)
    changes = _relative_changes(disk, states, ref)
    assert max(changes) < mpmath.mpf(10) ** -DPS, [mpmath.nstr(x, 3) for x in changes]
    # the check can fail: the same state with theta_dot off by 1e-25 changes E beyond 1e-30
    th, td, b, v = states[1]
    off = _relative_changes(disk, [(th, td + mpmath.mpf(10) ** -25, b, v)], ref)[0]
    assert off > mpmath.mpf(10) ** -DPS, mpmath.nstr(off, 3)


@pytest.mark.parametrize(
    ("disk", "state"),
    [
        (Disk.euler_toy(), ("pi/5", "0.4", "1", "1/3")),
        (Disk.thin(), ("0.3", "-1", "-2", "0.7")),
        (Disk.thin(), ("2", "0", "1", "-1/2")),  # past the upright: the reflected basis
    ],
    ids=["thick", "planar", "planar-reflected"],
)
def test_p_q_rebuild_the_state_from_the_hypergeometric_basis(disk, state):
    # independent: b1, b2 from the hypergeometric method at 60 digits; p b1 + q b2 and its
    # derivative must give back b0 and the b'(theta0) of the state's own particular solution
    got = heundisk.integrals(disk, _state(state), dps=DPS)
    th0, _, b0, v0 = state
    one = solve(disk, [th0], solution="regular", method="hypergeometric", dps=60)
    two = solve(disk, [th0], solution="log", method="hypergeometric", dps=60)
    part = solve(disk, [th0], solution=InitialState(th0, b0, v0), method="hypergeometric", dps=60)
    with mpmath.workdps(60):
        p, q = (mpmath.mpf(z.mid()) for z in got.balls[1:])
        b = p * one.b[0] + q * two.b[0]
        db = p * one.db_dtheta[0] + q * two.db_dtheta[0]
        tol = mpmath.mpf(10) ** -(DPS - 2) * (abs(p * one.b[0]) + abs(q * two.b[0]))
        bq = Fraction(b0)
        assert abs(b - mpmath.mpf(bq.numerator) / bq.denominator) < tol, mpmath.nstr(b, 20)
        dtol = mpmath.mpf(10) ** -(DPS - 2) * (
            abs(p * one.db_dtheta[0]) + abs(q * two.db_dtheta[0])
        )
        assert abs(db - part.db_dtheta[0]) < dtol, mpmath.nstr(db - part.db_dtheta[0], 3)
    E = EffectivePotential(disk, _state(state)).energy(DPS + 5)
    with mpmath.workdps(DPS + 5):
        assert abs(E - mpmath.mpf(got.balls[0].mid())) < mpmath.mpf(10) ** -DPS * abs(E)


def test_balls_hold_the_digits_and_units_are_named():
    got = heundisk.integrals(Disk.hoop(), _state(("1.2", "0.3", "0.5", "1")), dps=25)
    for z in got.balls:
        assert z.rad() < abs(z) * flint.arb(10) ** -25
    assert got.units == {"energy": "M g r", "p": "sqrt(g/r)", "q": "sqrt(g/r)"}
    assert set(got.to_dict()) >= {"energy", "p", "q", "units"}


@pytest.mark.parametrize(
    ("state", "name"),
    [
        (lambda: InitialState("2.0", 1, 1, theta_dot0=0), "theta0"),
        (lambda: ("1", 0, 1), "state"),
        (lambda: InitialState("1", 1, 1), "theta_dot0"),
        (lambda: InitialState("1", 1, 1, theta_dot0="x"), "theta_dot0"),
    ],
    ids=["thick-past-upright", "not-a-state", "no-tilt-rate", "bad-tilt-rate"],
)
def test_bad_states_name_the_parameter(state, name):
    with pytest.raises(ParameterError, match=name):
        heundisk.integrals(Disk.euler_toy(), state(), dps=20)
