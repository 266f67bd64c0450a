"""Hℓ far out (|z| up to 1e100), the refusal beyond, and how inputs are echoed (issue 21).

Reference: DLMF 31.7.1, Hℓ(2, αβ; α, β, γ, α+β−2γ+1; z) = 2F1(α/2, β/2; γ; z(2 − z)); for z
on the negative axis or the positive imaginary axis the image path z(2 − z) stays off 2F1's
cut [1, ∞) (it runs along (−∞, 0], resp. the parabola t² + 2it), so mpmath.hyp2f1 at 40
digits is the reference. Tolerance: 4·10^(1-dps) relative (test_heun_function.py's model).
"""

from __future__ import annotations

from fractions import Fraction

import mpmath
import pytest
from flint import acb, arb

from heundisk.cli import main
from heundisk.core.balls import working_precision
from heundisk.errors import ParameterError
from heundisk.heun import heung, heung_path
from heundisk.heun.continuation import Continuation, step_size
from heundisk.heun.equation import Exact, HeunEquation

PARS = (2, "3/4", "1/2", "3/2", "1/3", "7/3")
CLI = ["--a", "2", "--q", "3/4", "--alpha", "1/2", "--beta", "3/2", "--gamma", "1/3"]
CLI += ["--delta", "7/3"]


def _ref(z: str) -> mpmath.mpc:
    with mpmath.workdps(40):
        x = mpmath.mpmathify(z)
        return mpmath.hyp2f1(mpmath.mpf(1) / 4, mpmath.mpf(3) / 4, mpmath.mpf(1) / 3, x * (2 - x))


@pytest.mark.parametrize(
    ("z", "dps"),
    [
        ("-1e8", 16),
        ("1e8j", 16),
        pytest.param("-1e40", 20, marks=pytest.mark.slow),
        pytest.param("1e100j", 20, marks=pytest.mark.slow),
    ],
)
def test_far_out_against_2f1(z, dps):
    v = heung(*PARS, z, dps=dps)
    with mpmath.workdps(40):
        err = abs(v - _ref(z)) / abs(_ref(z))
    assert err < 4 * 10.0 ** (1 - dps), f"Hl({z}) = {v}: relative error {mpmath.nstr(err, 3)}"


def _terms(R: float) -> int:
    """The Taylor order one step needs at the centre -R (a planned step, 64 bits)."""
    eq = HeunEquation.read(*PARS)
    c = Exact(Fraction(-int(R)))
    with working_precision(80):
        cont = Continuation(eq, 64)
        h = step_size(eq, c)[1]
        ((coeffs, _tv, _td),) = cont.series(c, [(acb(1), acb(0))], arb(h))
    return len(coeffs)


def test_far_steps_need_a_bounded_order():
    """The order per step must not grow with |z| (it grew like sqrt|z|: 800 terms at 1e7).

    With steps a fixed fraction of the distance to the singular points, the number of steps
    grows like log|z|; then a bounded order per step makes the cost grow like log|z| too.
    """
    near, far = _terms(1e3), _terms(1e12)
    assert far <= 2 * near, f"order per step: {near} at |c| = 1e3, {far} at |c| = 1e12"


@pytest.mark.parametrize(
    ("kwargs", "name", "echo"),
    [
        ({"z": "-1e300"}, "z", "-1e300"),
        ({"z": "1e300j"}, "z", "1e300j"),
        ({"z": "1e400"}, "z", "1e400"),
        ({"a": "1e400"}, "a", "1e400"),
        ({"q": 10**101}, "q", "1.0e+101"),
    ],
)
def test_huge_inputs_are_refused_in_one_line(kwargs, name, echo):
    args = dict(zip(("a", "q", "alpha", "beta", "gamma", "delta"), PARS, strict=True))
    z = kwargs.pop("z", "0.5")
    args.update(kwargs)
    with pytest.raises(ParameterError) as info:
        heung(*args.values(), z)
    msg = str(info.value)
    assert msg == f"{name} must satisfy |{name}| <= 1e100, got {echo}", msg


def test_the_cli_refuses_a_huge_z_with_exit_2(capsys):
    assert main(["heun", *CLI, "--z", "0.5,1e400"]) == 2
    err = capsys.readouterr().err.strip()
    assert err == "heundisk: error: --z[1] must satisfy |z| <= 1e100, got 1e400", err


def test_messages_echo_the_input():
    with pytest.raises(ParameterError, match=r"got 1\.50$"):
        heung(*PARS, " 1.50")  # on the cut: the user's text, not 3/2
    with pytest.raises(ParameterError, match=r"got 1\.0e\+99$"):
        heung(*PARS, Fraction(10**99))  # no text: a short form, not a 100-digit integer


def test_path_prints_real_values_as_z_does(capsys):
    assert main(["heun", *CLI, "--path", "0.5,0.9,0.2", "--derivative"]) == 0
    path = capsys.readouterr().out.splitlines()
    assert main(["heun", *CLI, "--z", "0.5,0.9,0.2", "--derivative"]) == 0
    at_z = capsys.readouterr().out.splitlines()
    assert path == at_z and "j" not in "".join(path), (path, at_z)


def test_a_path_off_the_axis_stays_complex():
    v = heung_path(*PARS, ["0.3+0.3j", "0.5"])
    assert isinstance(v, mpmath.mpc), repr(v)
    assert isinstance(heung_path(*PARS, ["0.3", "0.5"]), mpmath.mpf)
