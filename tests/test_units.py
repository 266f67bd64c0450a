"""SI in, SI out: against values converted by hand from the dimensionless convention."""

import csv
import io
import json
from fractions import Fraction

import mpmath
import pytest

from heundisk import Disk, ParameterError, Units, solve
from heundisk.cli import main
from heundisk.solving.front import InitialState

R, G, M = "0.0381", "9.81", "0.2"  # the Euler's Disk toy's rim radius, a g, a mass (kg)


def hand(expr_r_g_m, dps=40):
    """A scale r^a g^b M^c evaluated by hand at `dps` digits."""
    with mpmath.workdps(dps):
        r, g, m = mpmath.mpf(R), mpmath.mpf(G), mpmath.mpf(M)
        return expr_r_g_m(r, g, m)


@pytest.mark.parametrize(
    ("kind", "scale"),
    [
        ("rate", lambda r, g, m: mpmath.sqrt(g / r)),
        ("time", lambda r, g, m: mpmath.sqrt(r / g)),
        ("length", lambda r, g, m: r),
        ("velocity", lambda r, g, m: mpmath.sqrt(g * r)),
        ("acceleration", lambda r, g, m: g),
        ("angular_accel", lambda r, g, m: g / r),
        ("force", lambda r, g, m: m * g),
        ("energy", lambda r, g, m: m * g * r),
        ("mass", lambda r, g, m: m),
        ("angle", lambda r, g, m: mpmath.mpf(1)),
    ],
)
def test_each_kind_converts_by_its_hand_computed_factor(kind, scale):
    u = Units(radius=R, g=G, mass=M)
    want = hand(scale)
    with mpmath.workdps(40):
        got = u.from_dimensionless("1.5", kind, dps=30)
        assert abs(got - 1.5 * want) <= abs(want) * mpmath.mpf(10) ** -29
        back = u.to_dimensionless(got, kind, dps=30)
        assert abs(back - mpmath.mpf("1.5")) <= mpmath.mpf(10) ** -29
    assert Units().from_dimensionless("1.5", kind, dps=30) == mpmath.mpf("1.5")


def test_forces_in_si_need_a_mass():
    with pytest.raises(ParameterError, match="mass must satisfy given"):
        Units(radius=R, g=G).from_dimensionless(1, "force")


@pytest.mark.parametrize(
    ("kwargs", "fragment"),
    [
        ({"g": G}, "radius must satisfy given with g"),
        ({"mass": M}, "radius must satisfy given with mass"),
        ({"radius": "-1", "g": G}, "radius must satisfy radius > 0"),
        ({"radius": R, "g": "0"}, "g must satisfy g > 0"),
    ],
)
def test_bad_units(kwargs, fragment):
    with pytest.raises(ParameterError, match=fragment):
        Units(**kwargs)


def test_a_radius_alone_means_standard_gravity():
    # 9.80665 m/s^2 exactly (CGPM 1901), written here, not read from heundisk.units
    assert Units(radius=R).g == Units(radius=R, g="9.80665").g == Fraction(980665, 100000)
    assert Units.si(R).g_over_r == Fraction(980665, 100000) / Fraction(R)
    assert Units().g_over_r == 1


def test_a_basis_table_is_the_same_in_si(capsys):
    # b1, b2 are dimensionless solutions of the linear Eq. (21): no factor in SI
    grid = ["--theta", "30deg,1.2,pi/2", "--dps", "20", "--format", "json"]
    for solution in ("regular", "log"):
        assert main(["table", "--solution", solution, *grid]) == 0
        plain = json.loads(capsys.readouterr().out)
        assert main(["table", "--solution", solution, "--radius", R, "--g", G, *grid]) == 0
        si = json.loads(capsys.readouterr().out)
        assert si["rows"] == plain["rows"]
        cols = si["meta"]["units"]["columns"]
        assert (cols["theta"], cols["b"], cols["db_dtheta"], cols["v0"]) == ("rad", "1", "1", "1")
        assert si["meta"]["units"]["system"] == "SI"


def test_a_state_table_in_si_names_rad_per_s(capsys):
    args = ["--theta0", "1.2", "--b0", "-2.5", "--v0", "30", "--theta", "1", "--format", "json"]
    assert main(["table", "--radius", R, *args]) == 0
    cols = json.loads(capsys.readouterr().out)["meta"]["units"]["columns"]
    assert (cols["b"], cols["db_dtheta"], cols["v0"]) == ("rad/s", "rad/s", "rad/s")
    assert main(["table", *args]) == 0
    cols = json.loads(capsys.readouterr().out)["meta"]["units"]["columns"]
    assert (cols["b"], cols["v0"]) == ("sqrt(g/r)", "sqrt(g/r)")


def test_radius_alone_on_the_command_line_is_standard_gravity(capsys):
    args = ["table", "--theta0", "1.2", "--b0", "-2.5", "--v0", "30", "--theta", "0.4"]
    assert main([*args, "--radius", R]) == 0
    alone = capsys.readouterr().out
    assert main([*args, "--radius", R, "--g", "9.80665"]) == 0
    assert capsys.readouterr().out == alone
    assert main([*args, "--radius", R, "--format", "json"]) == 0
    assert json.loads(capsys.readouterr().out)["meta"]["units"]["g_m_per_s2"] == "9.80665"


def test_si_table_equals_the_dimensionless_table_converted_by_hand(capsys):
    b0, v0 = "-2.5", "30"  # rad/s
    si = ["--radius", R, "--g", G, "--theta0", "85deg", "--b0", b0, "--v0", v0]
    assert main(["table", *si, "--theta", "30deg,1.2,pi/2", "--dps", "25"]) == 0
    rows = list(csv.DictReader(io.StringIO(capsys.readouterr().out)))
    s = hand(lambda r, g, m: mpmath.sqrt(g / r), 60)
    with mpmath.workdps(60):
        state = InitialState("85*pi/180", mpmath.mpf(b0) / s, mpmath.mpf(v0) / s)
    ref = solve(Disk.euler_toy(), ["pi/6", "1.2", "pi/2"], solution=state, dps=40)
    for row, b, db, v in zip(rows, ref.b, ref.db_dtheta, ref.v0, strict=True):
        with mpmath.workdps(40):
            for text, value in ((row["b"], b), (row["db_dtheta"], db), (row["v0"], v)):
                want = value * s
                assert abs(mpmath.mpf(text) - want) <= abs(want) * mpmath.mpf(10) ** -24


def test_si_state_rows_give_back_the_state_at_theta0(capsys):
    # b(θ0) = b0 in rad/s: the conversion there and back loses no printed digit
    args = ["--radius", R, "--g", G, "--theta0", "1.2", "--b0", "-2.5", "--v0", "30"]
    assert main(["table", *args, "--theta", "1.2", "--dps", "30"]) == 0
    row = next(csv.DictReader(io.StringIO(capsys.readouterr().out)))
    assert (row["b"], row["v0"]) == ("-2.5", "30.0")


def test_json_meta_records_the_units(capsys):
    si = ["--radius", R, "--g", G, "--mass", M]
    assert main(["table", "--theta", "0.5", "--format", "json", *si]) == 0
    units = json.loads(capsys.readouterr().out)["meta"]["units"]
    assert units["system"] == "SI"
    assert (units["radius_m"], units["g_m_per_s2"], units["mass_kg"]) == (R, G, M)
    assert (units["rate"], units["time"], units["length"], units["force"]) == (
        "rad/s",
        "s",
        "m",
        "N",
    )
    assert main(["table", "--theta", "0.5", "--format", "json"]) == 0
    assert json.loads(capsys.readouterr().out)["meta"]["units"]["rate"] == "sqrt(g/r)"


@pytest.mark.parametrize(
    ("args", "fragment"),
    [
        (["--g", G], "--radius must satisfy given with --g"),
        (["--mass", M], "--radius must satisfy given with --mass"),
        (["--radius", "0", "--g", G], "--radius must satisfy radius > 0"),
        (["--theta", "30grad"], "--theta must satisfy a tilt in radians, or with a unit suffix"),
        (
            ["--theta", "95deg"],
            "--theta must satisfy 0 < theta <= 90deg for a thick disk (e > 0), got 95deg",
        ),
        (
            ["--theta0", "91deg", "--b0", "1", "--v0", "1"],
            "--theta0 must satisfy 0 < theta <= 90deg for a thick disk (e > 0), got 91deg",
        ),
    ],
)
def test_bad_units_on_the_command_line(capsys, args, fragment):
    assert main(["table", *args]) == 2
    captured = capsys.readouterr()
    assert captured.out == ""
    lines = captured.err.strip().splitlines()
    assert len(lines) == 1 and fragment in lines[0], captured.err
