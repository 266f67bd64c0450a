"""What `solve` takes as tilts, and how tilts are judged: exactly, whatever the precision."""

from fractions import Fraction

import mpmath
import numpy as np
import pytest

from heundisk import Disk, ParameterError, solve
from heundisk.core.numbers import DPS_MAX, check_dps, working_precisions
from heundisk.tilt import as_tilts, parse_theta

THIN = Disk.thin()


def b_at(theta, dps=20):
    return solve(THIN, theta, dps=dps).b[0]


@pytest.mark.parametrize(
    "value",
    [
        0.5,
        np.float64(0.5),
        np.float32(0.5),
        np.longdouble(0.5),
        np.array(0.5),
        np.array([0.5]),
        Fraction(1, 2),
        "1/2",
        "0.5",
        mpmath.mpf(0.5),
    ],
    ids=repr,
)
def test_every_kind_of_one_half_gives_the_value_of_the_string_one_half(value):
    # 1/2 is exact in binary: every representation must give the same b as the exact decimal
    assert b_at(value) == b_at("0.5")


def test_a_float_is_its_exact_binary_value_not_the_decimal():
    exact = Fraction(0.3)  # 5404319552844595/18014398509481984
    assert exact != Fraction(3, 10)
    assert b_at(0.3, dps=30) == b_at(f"{exact.numerator}/{exact.denominator}", dps=30)
    assert b_at(0.3, dps=30) != b_at("0.3", dps=30)
    # float32(0.3) is yet another binary number
    f32 = Fraction(*np.float32(0.3).as_integer_ratio())
    assert b_at(np.float32(0.3), dps=30) == b_at(f"{f32.numerator}/{f32.denominator}", dps=30)


def test_longdouble_keeps_its_extra_bits():
    x = np.longdouble(1) / 3
    exact = Fraction(*x.as_integer_ratio())
    assert exact != Fraction(float(x))  # more bits than a double
    assert as_tilts(x) == [exact]


def test_a_bare_string_is_one_tilt_and_a_generator_is_its_items():
    assert len(solve(THIN, "0.3").theta) == 1
    t = solve(THIN, (s for s in ["0.3", "pi/4", 1]), dps=16)
    assert [mpmath.nstr(x, 5) for x in t.theta] == ["0.3", "0.7854", "1.0"]


def test_numpy_arrays_of_tilts():
    grid = np.linspace(0.2, np.pi / 2, 5)
    t = solve(THIN, grid, dps=16)
    assert np.array_equal(t.to_numpy()[:, 0], grid)  # the exact doubles came through
    with pytest.raises(ParameterError, match="a 0-d or 1-d array"):
        solve(THIN, grid.reshape(5, 1))


def test_numpy_integer_dps():
    assert solve(THIN, "pi/4", dps=np.int64(20)).rows() == solve(THIN, "pi/4", dps=20).rows()


# ids by position where repr would hold a memory address (xdist needs the same ids in each worker)
@pytest.mark.parametrize(
    "bad",
    [True, None, object(), b"0.3", [None], ["0.3", [0.1]]],
    ids=["True", "None", "object", "bytes", "[None]", "nested"],
)
def test_what_is_not_a_tilt_is_one_clear_error(bad):
    with pytest.raises(ParameterError) as info:
        solve(THIN, bad)
    assert "thetas" in str(info.value)


@pytest.mark.parametrize("dps", [10, 50, 400, 600])
def test_the_domain_does_not_depend_on_dps(dps):
    with pytest.raises(ParameterError, match="0 < theta <= pi/2"):
        parse_theta("pi/2+1e-400", dps)
    with pytest.raises(ParameterError, match="0 < theta <= pi/2"):
        parse_theta("1e-400 - 1e-401*10 - 1e-999", dps)  # -1e-999: below 0 by a hair
    got = parse_theta("pi/2-1e-400", dps)
    with mpmath.workdps(dps + 420):
        want = mpmath.pi / 2 - mpmath.mpf(10) ** -400
        assert abs(got - want) <= want * mpmath.mpf(10) ** -(dps - 1)
    # decimals within 10^-999 of π/2, on either side: decided in balls of growing precision
    with mpmath.workdps(1010):
        digits = mpmath.nstr(mpmath.pi / 2, 1005, strip_zeros=False)[:1001]  # 1000 decimals
    up = str(int(digits.replace(".", "")) + 1)  # one unit more in the last of 1000 decimals
    below, above = digits, up[0] + "." + up[1:]
    assert parse_theta(below, dps) > 0
    with pytest.raises(ParameterError, match="0 < theta <= pi/2"):
        parse_theta(above, dps)
    # π/2 exactly, written in other ways: rational functions of π identical to π/2
    for text in ("90deg", "24*pi/48", "(pi/2+1e-400)-1e-400", "pi*pi/(2*pi)", "pi/2 rad"):
        with mpmath.workdps(dps):
            assert parse_theta(text, dps) == mpmath.pi / 2, text


def test_degrees():
    with mpmath.workdps(40):
        assert parse_theta("30deg", 40) == mpmath.pi / 6
        assert parse_theta("85 deg", 40) == 85 * mpmath.pi / 180
        assert parse_theta("30°", 40) == mpmath.pi / 6
    with pytest.raises(ParameterError, match="0 < theta <= 90deg, got 95deg"):
        parse_theta("95deg", 30)
    with pytest.raises(ParameterError, match="unit suffix deg"):
        parse_theta("30grad", 30)


def test_documented_precision_range_is_the_accepted_one():
    assert check_dps(DPS_MAX) == DPS_MAX
    with pytest.raises(ParameterError, match=r"\[1, 10000\]"):
        check_dps(DPS_MAX + 1)
    with pytest.raises(ParameterError, match=r"\[1, 10000\]"):
        solve(THIN, "0.5", dps=DPS_MAX + 1)
    # a front end's guard digits above DPS_MAX are accepted by the routines it calls
    with working_precisions():
        assert check_dps(DPS_MAX + 30) == DPS_MAX + 30
        assert parse_theta("0.5", DPS_MAX + 30) == mpmath.mpf("0.5")
    with pytest.raises(ParameterError):
        check_dps(DPS_MAX + 30)  # and nowhere else


@pytest.mark.slow
def test_dps_10000_runs_on_the_command_line(tmp_path):
    # the documented maximum, end to end (θ tiny: the Frobenius series converges in few terms)
    import subprocess
    import sys

    out = tmp_path / "b.csv"
    cmd = [sys.executable, "-m", "heundisk", "table", "--theta", "1e-20", "--dps", "10000"]
    proc = subprocess.run([*cmd, "--output", str(out)], capture_output=True, text=True)
    assert proc.returncode == 0, proc.stderr
    b = out.read_text().splitlines()[1].split(",")[1]
    # against 60 digits of the same point by the hypergeometric method
    ref = solve(Disk.euler_toy(), "1e-20", method="hypergeometric", dps=60)
    assert b[:55] == ref.rows()[0][1][:55]  # 1.000...(20 zeros)69...: 30 digits that vary
    assert len(b.replace(".", "").lstrip("0")) >= 9990
