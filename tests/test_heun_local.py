"""The second local solution y2 = z^(1-γ) Hℓ(…) (heundisk.heun.local) and heung_path.

Reference: the Wronskian in closed form, W(Hℓ, y2) = (1−γ) z^(−γ) (1−z)^(−δ) (1−z/a)^(−ε)
(Abel's formula; the constant from the leading terms at 0), with mpmath's principal powers,
continuous along [0, z] for the points used. Tolerance: each of the four values has relative
error ≤ 0.8·10^(1−dps) (see tests/test_heun_function.py), so W is good to about 4·10^(1−dps)
relative (absent cancellation, which |W| ≈ |y1 y2'| here excludes); 2·10^(2−dps) allowed.
"""

from __future__ import annotations

import mpmath
import pytest

from heundisk.errors import ParameterError
from heundisk.heun import heung, local
from heundisk.heun.equation import HeunEquation, exact_complex
from heundisk.heun.local import second_solution

PARS = ("0.3+1.1j", "-0.7+0.2j", "2.5", "-1.3+0.4j", "1.7", "0.6-0.3j")
REAL = (2, "0.3", "0.5", "1.5", "0.4", "0.7")


def _wronskian_error(pars, z, dps):
    y1, y1p = heung(*pars, z, dps=dps), heung(*pars, z, 1, dps=dps)
    y2, y2p = second_solution(*pars, z, dps=dps), second_solution(*pars, z, 1, dps=dps)
    with mpmath.workdps(dps + 20):
        a, _q, al, be, ga, de = (mpmath.mpmathify(exact_complex(x, "p").mp()) for x in pars)
        ep = al + be + 1 - ga - de
        x = mpmath.mpmathify(exact_complex(z, "z").mp())
        ref = (1 - ga) * x ** (-ga) * (1 - x) ** (-de) * (1 - x / a) ** (-ep)
        return abs((y1 * y2p - y1p * y2) / ref - 1)


@pytest.mark.parametrize("pars", [PARS, REAL])
@pytest.mark.parametrize("z", ["0.4", "2.5-1.5j", "-0.5+0.1j", "0.9+0.2j"])
@pytest.mark.parametrize("dps", [20, 60])
def test_wronskian_closed_form(pars, z, dps):
    err = _wronskian_error(pars, z, dps)
    assert err < 2 * mpmath.mpf(10) ** (2 - dps), f"relative Wronskian error {mpmath.nstr(err, 3)}"


def test_a_wrong_accessory_parameter_is_caught(monkeypatch):
    """Without the (aδ + ε)(1 − γ) term of q, y2 is no solution: the Wronskian test fails."""
    good = local.second_solution_parameters

    def broken(eq: HeunEquation) -> HeunEquation:
        p = good(eq)
        return HeunEquation(p.a, eq.q, p.alpha, p.beta, p.gamma, p.delta)

    monkeypatch.setattr(local, "second_solution_parameters", broken)
    err = _wronskian_error(PARS, "0.4", 20)
    assert err > 1e-6, f"the broken parameter went unnoticed: {err}"


def test_real_solution_is_real():
    v = second_solution(*REAL, "0.5", dps=30)
    assert isinstance(v, mpmath.mpf)


@pytest.mark.parametrize(
    "gamma, z, name",
    # an integer gamma is allowed now (the logarithmic case, tests/test_heun_logarithmic.py)
    [("1", "-0.5", "z"), ("-2", "1.5", "z"), ("0.4", "-0.5", "z"), ("0.4", "0", "z")],
)
def test_bad_input(gamma, z, name):
    pars = list(REAL)
    pars[4] = gamma
    with pytest.raises(ParameterError) as info:
        second_solution(*pars, z)
    assert info.value.name == name
