"""`heundisk heun`: columns, number formats (read back by complex() and mpmath), exit statuses.

The printed digits are compared with DLMF 31.7.1's 2F1 reference (mpmath.hyp2f1 at 40 digits):
a value printed with 20 digits must agree to 4·10^-19 relative (see test_heun_function.py).
"""

from __future__ import annotations

import json

import mpmath
import pytest

from heundisk.cli import main

PARS = ["--a", "2", "--q", "3/4", "--alpha", "1/2", "--beta", "3/2", "--gamma", "1/3"]
PARS += ["--delta", "7/3"]


def run(capsys, *argv):
    code = main(list(argv))
    out, err = capsys.readouterr()
    return code, out, err


def _ref(z: complex | str) -> mpmath.mpc:
    with mpmath.workdps(40):
        x = mpmath.mpmathify(z)
        return mpmath.hyp2f1(mpmath.mpf(1) / 4, mpmath.mpf(3) / 4, mpmath.mpf(1) / 3, x * (2 - x))


def test_csv_columns_and_digits(capsys):
    code, out, _ = run(capsys, "heun", *PARS, "--z", "0.5,-3,0.5+2j", "--dps", "20")
    lines = out.splitlines()
    assert code == 0 and lines[0] == "z,value" and len(lines) == 4
    for line in lines[1:]:
        z, value = line.split(",")
        with mpmath.workdps(40):
            v = mpmath.mpmathify(value)
            err = abs(v - _ref(z)) / abs(_ref(z))
        assert err < 4e-19, f"z = {z}: printed {value}, relative error {mpmath.nstr(err, 3)}"
        assert complex(value) == pytest.approx(complex(_ref(z)), rel=1e-15)
    assert "j" not in lines[1] and "j" not in lines[2]  # real values print as plain numbers
    assert lines[3].split(",")[1].endswith("j")


def test_derivative_column_and_json(capsys):
    code, out, _ = run(
        capsys, "heun", *PARS, "--z", "1.5+1e-12j", "--derivative", "--format", "json"
    )
    doc = json.loads(out)
    assert code == 0 and list(doc) == ["meta", "rows"]
    (row,) = doc["rows"]
    assert list(row) == ["z", "value", "derivative"]
    assert {"version", "function", "parameters", "branch", "dps", "guarantee"} <= set(doc["meta"])
    assert row["z"] == {"re": 1.5, "im": 1e-12}  # complex: parts, as meta.complex says
    assert row["value"]["im"] < 0  # the upper edge of the cut from 1 (checked in 2F1)
    assert set(row["derivative"]) == {"re", "im"}


def test_markdown_and_output_file(tmp_path, capsys):
    path = tmp_path / "h.md"
    code, out, _ = run(capsys, "heun", *PARS, "--z", "0.5", "--output", str(path))
    assert code == 0 and out == ""
    assert path.read_text().startswith("| z | value |")


@pytest.mark.parametrize(
    "argv, option",
    [
        (["--z", "1.5"], "--z[0]"),
        (["--z", "0.5,2"], "--z[1]"),
        (["--z", "0.5", "--dps", "0"], "--dps"),
        (["--z", "x"], "--z[0]"),
        (["--z", "0.5,"], "--z"),
    ],
)
def test_bad_input_is_one_line_and_exit_2(capsys, argv, option):
    code, out, err = run(capsys, "heun", *PARS, *argv)
    assert code == 2 and out == ""
    assert err.count("\n") == 1 and f"error: {option} must satisfy" in err, err


def test_bad_parameter_names_the_option(capsys):
    argv = ["heun", "--a", "1", *PARS[2:], "--z", "0.5"]
    code, _, err = run(capsys, *argv)
    assert code == 2 and "error: --a must satisfy" in err, err


# -- the second solution, paths and the connection matrix -----------------------------------


def test_second_solution_logarithmic_closed_form(capsys):
    """γ = 1, δ = 1/2, αβ = q = 0: y2 = Log(4 (1 − √(1 − z))/(1 + √(1 − z))) (docs/heun.md)."""
    pars = ["--a", "2", "--q", "0", "--alpha", "0", "--beta", "1/2", "--gamma", "1"]
    pars += ["--delta", "1/2", "--solution", "second", "--dps", "20"]
    code, out, _ = run(capsys, "heun", *pars, "--z", "0.75,-2+1j")
    lines = out.splitlines()
    assert code == 0 and lines[0] == "z,value" and len(lines) == 3
    for line in lines[1:]:
        z, value = line.split(",")
        with mpmath.workdps(40):
            s = mpmath.sqrt(1 - mpmath.mpmathify(z))
            ref = mpmath.log(4 * (1 - s) / (1 + s))
            err = abs(mpmath.mpmathify(value) - ref) / abs(ref)
        assert err < 4e-19, f"z = {z}: printed {value}, relative error {mpmath.nstr(err, 3)}"


def _around_one(direction: int) -> mpmath.mpc:
    """2F1's connection at x = 1 (DLMF 15.8.4) for the instance of PARS at z = 1/2, with the
    (1 − z)^(1 − δ) term continued once around z = 1 (direction −1: clockwise)."""
    with mpmath.workdps(40):
        a, b, c = mpmath.mpf(1) / 4, mpmath.mpf(3) / 4, mpmath.mpf(1) / 3
        x = mpmath.mpf(3) / 4
        g = mpmath.gamma
        t1 = g(c) * g(c - a - b) / (g(c - a) * g(c - b)) * mpmath.hyp2f1(a, b, a + b - c + 1, 1 - x)
        t2 = (1 - x) ** (c - a - b) * g(c) * g(a + b - c) / (g(a) * g(b))
        t2 *= mpmath.hyp2f1(c - a, c - b, c - a - b + 1, 1 - x)
        one_minus_delta = 2 * (c - a - b)
        return t1 + t2 * mpmath.exp(2j * mpmath.pi * one_minus_delta * direction)


def test_path_rows_and_the_monodromy_around_one(capsys):
    loop = "0.5,1+0.5j,1.5,1-0.5j,0.5"  # clockwise around z = 1
    code, out, _ = run(capsys, "heun", *PARS, "--path", loop, "--dps", "20")
    lines = out.splitlines()
    assert code == 0 and lines[0] == "z,value" and len(lines) == 6
    with mpmath.workdps(40):
        first, last = (mpmath.mpmathify(lines[i].split(",")[1]) for i in (1, 5))
        assert abs(first - _ref("0.5")) < 4e-19 * abs(_ref("0.5"))  # the first vertex
        ref = _around_one(-1)
        err = abs(last - ref) / abs(ref)
        wrong_way = abs(last - _around_one(+1)) / abs(ref)
    assert err < 4e-19, f"after the loop: {lines[5]}, relative error {mpmath.nstr(err, 3)}"
    assert wrong_way > 1e-3  # the orientation matters: the check can fail


def test_connection_matrix_table(capsys):
    code, out, _ = run(capsys, "heun", *PARS, "--connection", "--dps", "20")
    lines = out.splitlines()
    assert code == 0 and lines[0] == "row,y1,y2"
    assert [x.split(",")[0] for x in lines[1:]] == ["u1", "u2"]
    with mpmath.workdps(30):
        a, b, c = mpmath.mpf(1) / 4, mpmath.mpf(3) / 4, mpmath.mpf(1) / 3
        g = mpmath.gamma
        gauss = g(c) * g(c - a - b) / (g(c - a) * g(c - b))  # DLMF 15.8.4, the u1 part of Hl
        c11 = mpmath.mpmathify(lines[1].split(",")[1])
        assert abs(c11 - gauss) < 4e-19 * abs(gauss)


@pytest.mark.parametrize(
    "argv, needle",
    [
        (["--connection", "--derivative"], "--connection must satisfy"),
        (["--z", "0.5", "--path", "0.5"], "not allowed with"),
        ([], "one of the arguments --z --path --connection is required"),
        (["--path", "0.5,1"], "--path"),
        (["--solution", "second", "--z", "0.5,-0.5"], "--z[1]"),
    ],
)
def test_usage_errors(capsys, argv, needle):
    with pytest.raises(SystemExit) as info:
        code = main(["heun", *PARS, *argv])
        raise SystemExit(code)
    _out, err = capsys.readouterr()
    assert info.value.code == 2 and needle in err and len(err.splitlines()) == 1, err
