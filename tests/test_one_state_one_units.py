"""Issue 19, the first "Done when": one script, one state, one way to give units.

One :class:`heundisk.InitialState` built by keyword is solved at 20 digits and in float64,
followed with :class:`heundisk.motion.Motion` and asked of :func:`heundisk.steady.from_v0`,
once dimensionless and once with ``units=Units.si(...)``: every SI value must be the
dimensionless one times its unit.

The units are written here by hand at 50 digits (√(g/r), √(r/g), r, M g, M g r), not read from
:mod:`heundisk.units`. The SI state is the dimensionless one with its rates times √(g/r), given to
45 digits: a relative change of 1e-45, far below the digits compared. Each side is correct to
``dps`` significant digits (proven for solve and steady, estimated for the quadratures), so the
two differ by at most two units in the dps-th digit: 2·10^(1-dps) relative (of the column's
size for the time series, whose values are known to dps digits of their largest value).

The other half of that bullet (``len``, ``to_numpy()``, ``to_pandas()`` on every result) is the
result protocol of issue 19, another task: :func:`test_every_result_has_the_result_protocol`
is written and skips until it lands.
"""

from __future__ import annotations

from fractions import Fraction

import mpmath
import numpy as np
import pytest
from _float_model import largest_table, value_model, within

from heundisk import Disk, InitialState, ParameterError, solve, steady
from heundisk.motion import Motion
from heundisk.units import Units

R, G, M = "0.0381", "9.81", "0.2"  # the Euler's Disk toy's rim (m), a g (m/s^2), a mass (kg)
TOY = Disk.euler_toy()
DPS = 20
MOTION_DPS = 16
THETAS = ["0.5", "1.0", "1.4"]
GRID = np.array([float(t) for t in THETAS])
TIMES = ["0.7", "1.9"]  # dimensionless; in s they are these times sqrt(r/g)
# a nutation of the toy (slow: its quadratures take seconds)
NUTATION = {"theta0": "1.0", "b0": "1", "v0": "-2", "theta_dot0": "0.25"}


def _steady_state() -> dict[str, str]:
    """The script's one state: a steady circle of the toy at θ0 = 1.2 with b0 = 0.8.

    Its v0 (from the closed form, 45 digits) makes the Motion fast (kind ``steady``) and gives
    steady.from_v0 a known answer: one of its two circles is b = b0.
    """
    m = steady.from_b(TOY, "1.2", "0.8", dps=45)
    return {"theta0": "1.2", "b0": "0.8", "v0": mpmath.nstr(m.v0, 45), "theta_dot0": "0"}


STATE = _steady_state()


def hand() -> dict[str, mpmath.mpf]:
    """The SI value of each dimensionless unit, by hand at 50 digits."""
    with mpmath.workdps(50):
        r, g, m = (mpmath.mpf(x) for x in (R, G, M))
        return {
            "1": mpmath.mpf(1),
            "rate": mpmath.sqrt(g / r),
            "rate2": g / r,
            "time": mpmath.sqrt(r / g),
            "length": r,
            "force": m * g,
            "energy": m * g * r,
        }


def scaled(value: object, kind: str) -> str:
    """A dimensionless input in SI, to 45 digits."""
    with mpmath.workdps(50):
        return mpmath.nstr(mpmath.mpf(value) * hand()[kind], 45)


def close(si, dim, kind: str, dps: int, size=None) -> None:
    """si = dim · unit to `dps` digits (of `size`, when given: the column's largest value)."""
    with mpmath.workdps(50):
        want = mpmath.mpf(dim) * hand()[kind]
        scale = abs(want) if size is None else mpmath.mpf(size) * hand()[kind]
        err = abs(mpmath.mpf(si) - want)
        tol = 2 * mpmath.mpf(10) ** (1 - dps) * scale
        assert err <= tol, f"{kind}: SI {si} vs {mpmath.nstr(want, dps + 2)}, error {err}"


@pytest.fixture(scope="module")
def si() -> Units:
    return Units.si(radius=R, g=G, mass=M)


def both(state: dict[str, str]) -> tuple[InitialState, InitialState]:
    """The state by keyword, dimensionless and in SI (its rates times sqrt(g/r))."""
    rates = {k: scaled(state[k], "rate") for k in ("b0", "v0", "theta_dot0")}
    return InitialState(**state), InitialState(theta0=state["theta0"], **rates)


@pytest.fixture(scope="module")
def states():
    return both(STATE)


@pytest.fixture(scope="module")
def motions(states, si):
    dim, in_si = states
    return Motion(TOY, dim, dps=MOTION_DPS), Motion(TOY, in_si, units=si, dps=MOTION_DPS)


@pytest.fixture(scope="module")
def nutations(si):
    dim, in_si = both(NUTATION)
    return Motion(TOY, dim, dps=MOTION_DPS), Motion(TOY, in_si, units=si, dps=MOTION_DPS)


def test_solve_at_20_digits_gives_rates_in_rad_per_s(states, si):
    dim, in_si = states
    a = solve(TOY, THETAS, solution=dim, dps=DPS)
    b = solve(TOY, THETAS, solution=in_si, dps=DPS, units=si)
    assert b.theta == a.theta
    for col in ("b", "db_dtheta", "v0"):
        for x, y in zip(getattr(b, col), getattr(a, col), strict=True):
            close(x, y, "rate", DPS)
        assert (a.unit(col), b.unit(col)) == ("sqrt(g/r)", "rad/s")


def test_solve_in_float64_gives_rates_in_rad_per_s(states, si):
    # each float64 value within the error model of heundisk.methods.float64 (relative to the
    # value, no cancellation at these tilts) of the 20-digit ball value (an independent path)
    dim, in_si = states
    model = value_model(largest_table(TOY))
    ref = solve(TOY, THETAS, solution=in_si, dps=DPS, units=si)
    f_si = solve(TOY, THETAS, solution=in_si, dps=None, units=si)
    f_dim = solve(TOY, THETAS, solution=dim, dps=None)
    k = float(hand()["rate"])
    assert (f_si.unit("b"), f_dim.unit("b")) == ("rad/s", "sqrt(g/r)")
    for col in ("b", "db_dtheta", "v0"):
        want = np.array([float(x) for x in getattr(ref, col)])
        got = getattr(f_si, col)
        within(np.abs(got - want) / np.abs(want), model, f"float64 SI {col}", GRID)
        # and the dimensionless float64 table times sqrt(g/r): two roundings of the model
        # each, and the product
        err = np.abs(getattr(f_dim, col) * k - got) / np.abs(want)
        within(err, 2 * model + 2.0**-52, f"float64 dimensionless {col} x sqrt(g/r)", GRID)


def test_a_basis_is_dimensionless_in_every_system(si):
    a = solve(TOY, THETAS, solution="log", dps=DPS)
    b = solve(TOY, THETAS, solution="log", dps=DPS, units=si)
    assert (a.b, a.db_dtheta, a.v0) == (b.b, b.db_dtheta, b.v0)
    assert b.unit("b") == b.unit("v0") == "1" and b.unit("theta") == "rad"


def test_steady_motion_in_si_is_the_dimensionless_one_times_its_units(motions):
    dim, in_si = motions
    a, b = dim.summary(), in_si.summary()
    assert a.kind == b.kind == "steady" and a.lifts_off == b.lifts_off
    n = MOTION_DPS
    for name, kind in (
        ("energy", "energy"),
        ("normal_force_min", "force"),
        ("friction_ratio_max", "1"),
    ):
        close(getattr(b, name), getattr(a, name), kind, n)
    x = dim.at(TIMES).columns
    y = in_si.at([scaled(t, "time") for t in TIMES]).columns
    kinds = {"theta": "1", "phi": "1", "psi": "1", "x1": "length", "x2": "length"}
    kinds.update(phi_dot="rate", psi_dot="rate", normal_force="force")
    for col, kind in kinds.items():
        size = max(abs(v) for v in x[col])
        for u, v in zip(y[col], x[col], strict=True):
            close(u, v, kind, n, size=size)
    assert y["theta_dot"] == x["theta_dot"] == [0, 0]
    units = {k: in_si.unit(k) for k in ("t", "energy", "x1", "normal_force", "phi", "psi_dot")}
    assert units == {
        "t": "s",
        "energy": "J",
        "x1": "m",
        "normal_force": "N",
        "phi": "rad",
        "psi_dot": "rad/s",
    }


@pytest.mark.slow
def test_nutation_summary_in_si_is_the_dimensionless_one_times_its_units(nutations):
    dim, in_si = nutations
    a, b = dim.summary(), in_si.summary()
    assert a.kind == b.kind == "nutation" and a.lifts_off == b.lifts_off
    n = MOTION_DPS
    for name, kind in (
        ("theta_min", "1"),
        ("theta_max", "1"),
        ("delta_phi", "1"),
        ("delta_psi", "1"),
        ("friction_ratio_max", "1"),
        ("period", "time"),
        ("time_to_theta_min", "time"),
        ("time_to_theta_max", "time"),
        ("energy", "energy"),
        ("normal_force_min", "force"),
    ):
        close(getattr(b, name), getattr(a, name), kind, n)
    D = a.contact_displacement
    for part in ("real", "imag"):
        close(getattr(b.contact_displacement, part), getattr(D, part), "length", n, size=abs(D))
    units = {k: in_si.unit(k) for k in ("period", "energy", "normal_force_min", "theta_min")}
    assert units == {"period": "s", "energy": "J", "normal_force_min": "N", "theta_min": "rad"}


@pytest.mark.slow
def test_nutation_time_series_in_si_is_the_dimensionless_one_times_its_units(nutations):
    dim, in_si = nutations
    a = dim.at(TIMES).columns
    b = in_si.at([scaled(t, "time") for t in TIMES]).columns
    kinds = {"theta": "1", "phi": "1", "psi": "1", "x1": "length", "x2": "length"}
    kinds.update(theta_dot="rate", phi_dot="rate", psi_dot="rate", normal_force="force")
    for col, kind in kinds.items():
        size = max(abs(x) for x in a[col])
        for x, y in zip(b[col], a[col], strict=True):
            close(x, y, kind, MOTION_DPS, size=size)
    for x, y in zip(b["t"], a["t"], strict=True):
        close(x, y, "time", 25)  # the times as given (45 digits, read at the working precision)


def test_without_a_mass_energy_is_per_kg_and_forces_in_m_g(states):
    mo = Motion(TOY, states[1], units=Units.si(radius=R, g=G))
    assert (mo.unit("energy"), mo.unit("normal_force"), mo.unit("t")) == ("J/kg", "M g", "s")


def test_steady_from_v0_in_si_is_the_dimensionless_one_times_its_units(states, si):
    dim, in_si = states
    a = steady.from_v0(TOY, dim.theta0, dim.v0, dps=DPS)
    b = steady.from_v0(TOY, in_si.theta0, in_si.v0, units=si, dps=DPS)
    assert len(a) == len(b) == 2
    # one of the two circles is the state's own (b = b0, in either system)
    i = min(range(2), key=lambda j: abs(a[j].b - mpmath.mpf("0.8")))
    close(a[i].b, "0.8", "1", DPS)
    close(b[i].b, "0.8", "rate", DPS)
    for x, y in zip(b, a, strict=True):
        assert x.theta == y.theta and x.stable == y.stable
        for name, kind in (
            ("b", "rate"),
            ("v0", "rate"),
            ("omega2", "rate2"),
            ("contact_radius", "length"),
            ("cm_radius", "length"),
            ("period", "time"),
        ):
            close(getattr(x, name), getattr(y, name), kind, DPS)
        assert (x.unit("b"), x.unit("contact_radius"), x.unit("period")) == ("rad/s", "m", "s")


def test_the_critical_speed_and_a_circle_in_si(si):
    # critical_spin: a rate; from_circle: the radius in m in and out
    a, b = steady.critical_spin(TOY, dps=DPS), steady.critical_spin(TOY, units=si, dps=DPS)
    close(b, a, "rate", DPS)
    ms = steady.from_circle(TOY, "1.2", "0.5", units=si, dps=DPS)
    ref = steady.from_circle(TOY, "1.2", Fraction("0.5") / Fraction(R), dps=DPS)  # in r
    for x, y in zip(ms, ref, strict=True):
        close(x.contact_radius, y.contact_radius, "length", DPS)
        close(x.b, y.b, "rate", DPS)


@pytest.mark.parametrize(
    ("call", "name"),
    [
        (lambda: Motion(TOY, ("1.0", 0, 1, -2)), "state"),
        (lambda: Motion(TOY, InitialState("1.0", 1, -2)), "theta_dot0"),
        (lambda: Motion(TOY, InitialState("1.0", 1, -2, theta_dot0=0), units="SI"), "units"),
        (lambda: solve(TOY, "1.0", units=9.81), "units"),
        (lambda: solve(TOY, "1.0", dps=None, units=9.81), "units"),
        (lambda: steady.from_v0(TOY, "1.2", -3, units={"radius": R}), "units"),
        (lambda: steady.critical_spin(TOY, units=R), "units"),
    ],
    ids=[
        "motion-tuple",
        "motion-no-rate",
        "motion-units",
        "solve",
        "solve-float64",
        "steady",
        "vc",
    ],
)
def test_a_wrong_type_is_a_parameter_error_naming_it(call, name):
    with pytest.raises(ParameterError) as info:
        call()
    assert info.value.name == name, str(info.value)


def test_the_deprecated_forms_warn_and_agree():
    import heundisk.motion

    with pytest.deprecated_call():
        old = heundisk.motion.MotionState("1.0", "0.25", "1", "-2")
    assert old == InitialState(**NUTATION)
    with pytest.deprecated_call():
        a = steady.from_v0(TOY, "1.2", "-6", g_over_r=4, dps=10)
    b = steady.from_v0(TOY, "1.2", "-6", units=Units(radius=1, g=4), dps=10)
    assert [(m.b, m.omega2) for m in a] == [(m.b, m.omega2) for m in b]
    with pytest.deprecated_call():
        old_integrals = heundisk.integrals(TOY, ("1.0", "0.25", "1", "-2"), dps=10)
    new_integrals = heundisk.integrals(TOY, InitialState(**NUTATION), dps=10)
    assert old_integrals.energy == new_integrals.energy
    with pytest.raises(ParameterError, match="g_over_r"), pytest.deprecated_call():
        steady.critical_spin(TOY, g_over_r=4, units=Units.si(R))


def test_integrals_in_si(states, si):
    import heundisk

    a = heundisk.integrals(TOY, states[0], dps=DPS)
    b = heundisk.integrals(TOY, states[1], dps=DPS, units=si)
    close(b.p, a.p, "rate", DPS)
    close(b.q, a.q, "rate", DPS)
    close(b.energy, a.energy, "energy", DPS)
    assert b.units == {"energy": "J", "p": "rad/s", "q": "rad/s"}


def test_every_result_has_the_result_protocol(states, motions, si):
    # the other half of the "Done when" bullet (results19): len, to_numpy(), to_pandas()
    results = [
        solve(TOY, THETAS, solution=states[1], dps=DPS, units=si),
        solve(TOY, THETAS, solution=states[1], dps=None, units=si),
        motions[1].at([scaled(t, "time") for t in TIMES]),
        motions[1].summary(),
        steady.from_v0(TOY, states[1].theta0, states[1].v0, units=si, dps=DPS),
    ]
    missing = [
        type(r).__name__
        for r in results
        if not all(hasattr(r, a) for a in ("__len__", "to_numpy", "to_pandas"))
    ]
    if missing:
        pytest.skip(f"the result protocol (issue 19, results19) is not there yet: {missing}")
    pytest.importorskip("pandas")
    for r in results:
        assert len(r) >= 1
        assert np.asarray(r.to_numpy()).size >= 1
        assert len(r.to_pandas()) >= 1
