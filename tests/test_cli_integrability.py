"""`heundisk integrability`: Kimura's verdict on the command line, its JSON contract, its errors.

The closed form printed is checked against Eq. (21) with the coefficients *derived* from the
Lagrangian (heundisk.equations.transforms), not the formula the verdict module uses: exactly
(sympy simplifies the residual to 0) and at 40 digits (mpmath, relative to the terms of (21)).
The verdicts are independent of the code under test in the sense that the parabola of each
Liouvillian case is chosen by hand (γ = (9 − n²)/4 + δ²/n², docs/integrability.md) and the
disks are the presets, which the docs prove are not Liouvillian.
"""

from __future__ import annotations

import json
import subprocess
import sys

import mpmath
import pytest
import sympy as sp
from _cli import in_a_process, run_cli

from heundisk.cli import main

theta = sp.Symbol("theta", real=True)


def run(*args):
    return subprocess.run(
        [sys.executable, "-m", "heundisk", *args], capture_output=True, text=True, check=False
    )


def verdict(tmp_path, *args) -> dict:
    """The JSON verdict of `heundisk integrability ARGS`, read back with json.load."""
    out = tmp_path / "v.json"
    assert main(["integrability", *args, "--output", str(out)]) == 0
    with out.open() as f:
        doc = json.load(f)
    assert set(doc) == {"meta", "verdict"}
    return {**doc["verdict"], "meta": doc["meta"]}


def derived_residual(expr, g, d):
    """b'' + P b' + Q b of (21), with P, Q derived from the Lagrangian."""
    from heundisk.equations import kinematics as k
    from heundisk.equations.transforms import _PQ

    P, Q = _PQ()
    P, Q = (c.subs({k.theta: theta, k.gamma: g, k.delta: d}) for c in (P, Q))
    return sp.diff(expr, theta, 2) + P * sp.diff(expr, theta) + Q * expr


def check_solves_21(closed_form: str, g, d) -> None:
    """`closed_form` (a string) solves (21) for (g, d): exactly, and at 40 digits."""
    b = sp.sympify(closed_form, locals={"theta": theta})
    assert b.free_symbols == {theta}, closed_form
    res = derived_residual(b, g, d)
    f = sp.lambdify(theta, [res, sp.diff(b, theta, 2), sp.diff(b, theta), b], "mpmath")
    with mpmath.workdps(60):
        for t in ("0.3", "0.9", "1.4", "2.5"):
            r, b2, b1, b0 = f(mpmath.mpf(t))
            scale = abs(b2) + 3 * abs(b1 / mpmath.tan(mpmath.mpf(t))) + (abs(g) + abs(d)) * abs(b0)
            assert b0 != 0, f"b({t}) = 0: not a nonzero solution"
            assert abs(r) <= mpmath.mpf(10) ** -40 * scale, f"residual {abs(r / scale)} at {t}"
    assert sp.simplify(res) == 0, f"residual of {closed_form}: {sp.simplify(res)}"


@pytest.mark.parametrize("preset", ["thin", "euler-toy"])
def test_a_preset_is_not_liouvillian(preset, tmp_path):
    doc = verdict(tmp_path, "--disk", preset, "--format", "json")
    assert doc["liouvillian"] is False
    assert doc["condition"] is None and doc["closed_form"] is None
    assert len(doc["exponent_differences"]) == 3
    assert doc["meta"]["disk"]["name"] == preset


def test_exponent_differences_are_exact_expressions(tmp_path):
    # the thin disk: gamma = 10/3, delta = 0, so lambda^2 = mu^2 = 9/4 - 10/3 = -13/12, nu = 2
    doc = verdict(tmp_path, "--disk", "thin", "--format", "json")
    lam, mu, nu = (sp.sympify(x) for x in doc["exponent_differences"])
    assert sp.expand(lam**2) == sp.Rational(-13, 12) and sp.expand(mu**2) == sp.Rational(-13, 12)
    assert nu == 2


# the parabola n = 3 is gamma = delta^2/9; n = 1: gamma = 2 + delta^2; n = 5: -4 + delta^2/25
ON_A_PARABOLA = [
    (("4/9", "2"), 3, sp.Rational(4, 9), sp.Integer(2)),
    (("1/4", "-3/2"), 3, sp.Rational(1, 4), sp.Rational(-3, 2)),
    (("6", "2"), 1, sp.Integer(6), sp.Integer(2)),
    (("-3", "5"), 5, sp.Integer(-3), sp.Integer(5)),
]


@pytest.mark.parametrize(
    ("args", "n", "g", "d"), ON_A_PARABOLA, ids=[str(c[0]) for c in ON_A_PARABOLA]
)
def test_constants_on_a_parabola_are_liouvillian_and_the_closed_form_solves_21(
    args, n, g, d, tmp_path
):
    doc = verdict(tmp_path, "--gamma", args[0], "--delta", args[1], "--format", "json")
    assert doc["liouvillian"] is True
    assert doc["condition"] in ("A", "A and B")
    assert doc["family"] == n
    # the exponent differences: lambda^2 = 9/4 - gamma - i delta, mu^2 its conjugate, nu = 2
    lam, mu, nu = (sp.sympify(x) for x in doc["exponent_differences"])
    assert {sp.expand(lam**2), sp.expand(mu**2)} == {
        sp.Rational(9, 4) - g - sp.I * d,
        sp.Rational(9, 4) - g + sp.I * d,
    }
    assert nu == 2
    check_solves_21(doc["closed_form"], g, d)


def test_constants_off_the_parabola_by_1e_30_are_not_liouvillian(tmp_path):
    # gamma = delta^2/9 + 1e-30 with delta = 2 (n = 3), and delta changed by 1e-30 instead
    for args in (
        ["--gamma", "0.444444444444444444444444444444444445", "--delta", "2"],  # not 4/9
        ["--gamma", "4/9+1e-30", "--delta", "2"],
        ["--gamma", "4/9", "--delta", "2.000000000000000000000000000001"],
    ):
        doc = verdict(tmp_path, *args, "--format", "json")
        assert doc["liouvillian"] is False, args
        assert doc["condition"] is None and doc["closed_form"] is None and doc["family"] is None


def test_the_closed_form_check_can_fail():
    # b = exp(k theta) solves (21) iff k^2 + 3k cot - gamma - delta cot = 0: k = delta/3, and
    # gamma = k^2. For (4/9, 2) the solution exp(2 theta/3) passes; the sign of the exponent
    # flipped fails, and so does the right form on constants 1e-30 off (only at 40 digits)
    check_solves_21("exp(2*theta/3)", sp.Rational(4, 9), 2)
    with pytest.raises(AssertionError, match="residual"):
        check_solves_21("exp(-2*theta/3)", sp.Rational(4, 9), 2)
    tiny = sp.Rational(1, 10**30)
    with pytest.raises(AssertionError, match="residual"):
        check_solves_21("exp(2*theta/3)", sp.Rational(4, 9) + tiny, 2)


def test_csv_is_quantity_value(capsys):
    assert main(["integrability", "--disk", "thin", "--format", "csv"]) == 0
    lines = capsys.readouterr().out.splitlines()
    assert lines[:2] == ["quantity,value", "liouvillian,false"]


def test_markdown_is_the_default(capsys):
    assert main(["integrability", "--gamma", "6", "--delta", "2"]) == 0
    out = capsys.readouterr().out
    lines = out.splitlines()
    assert lines[0] == "| quantity | value |"
    assert "| liouvillian | true |" in lines
    assert "| condition | A |" in lines
    assert "| closed_form | exp(-2*theta)/sin(theta)**2 |" in lines


BAD_INPUT = [
    (["--gamma", "abc", "--delta", "1"], "--gamma must satisfy an exact real algebraic"),
    (["--gamma", "1", "--delta", "pi"], "--delta must satisfy an exact real algebraic number"),
    (["--gamma", "nan", "--delta", "1"], "--gamma must satisfy an exact real algebraic"),
    (["--gamma", "1"], "--delta must satisfy given with --gamma"),
    (["--delta", "1"], "--gamma must satisfy given with --delta"),
    (["--gamma", "1", "--delta", "1", "--disk", "thin"], "--disk must satisfy not given with"),
    (["--gamma", "1", "--delta", "1", "--alpha", "1/4"], "--alpha must satisfy not given"),
    (["--disk", "penny"], "disk must satisfy one of"),
    (["--alpha", "1/4", "--beta", "0.6"], "beta must satisfy 0 < beta <= 2*alpha = 1/2"),
    (["--format", "xml"], "argument --format: invalid choice: 'xml'"),
    (["--format", "csv", "--output", "v.json"], "--format must satisfy the format"),
]


def _refused(proc, message):
    assert proc.returncode == 2, proc.stderr
    lines = proc.stderr.strip().splitlines()
    assert len(lines) == 1, proc.stderr
    assert lines[0].startswith("heundisk: error: ") and message in lines[0], lines[0]
    assert proc.stdout == ""


@pytest.mark.parametrize(
    ("args", "message"), BAD_INPUT, ids=lambda a: " ".join(a) if isinstance(a, list) else ""
)
def test_bad_input_one_line_exit_2(args, message):
    _refused(run_cli("integrability", *args), message)


# the same through `python -m heundisk`: the first case by default, every case in the slow suite
@pytest.mark.parametrize(
    ("args", "message"),
    in_a_process(BAD_INPUT),
    ids=lambda a: " ".join(a) if isinstance(a, list) else "",
)
def test_bad_input_one_line_exit_2_in_a_process(args, message):
    _refused(run("integrability", *args), message)
