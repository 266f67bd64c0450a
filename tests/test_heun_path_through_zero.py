"""heung_path through z = 0, where Hℓ is analytic (fix21b's report: it failed with "the
continuation steps became too small").

Reference: the same value along a path homotopic to it (off the cuts) that goes around 0 at a
small distance, computed by actual continuation near 0; and heung on the principal branch.
Both are proven to DPS digits: 4·10^(1−DPS) of the value allowed.
"""

from fractions import Fraction

import mpmath
import pytest

from heundisk.cli import main
from heundisk.errors import ParameterError
from heundisk.heun import heung, heung_path
from heundisk.heun.continuation import meets_cut
from heundisk.heun.equation import Exact, HeunEquation

DPS = 20
TOL = 4 * mpmath.mpf(10) ** (1 - DPS)
PARS = (2, "0.3", "0.5", "1.5", "0.25", "0.7")
COMPLEX = ("0.3+1.1j", "-0.7+0.2j", "2.5", "-1.3+0.4j", "1.7", "0.6-0.3j")


def _close(x, y) -> bool:
    return abs(x - y) <= TOL * abs(y)


@pytest.mark.parametrize(
    ("through", "around", "pars"),
    [
        (["0.5", "-3"], ["0.5", "0.01j", "-3"], PARS),
        (["-0.5", "0", "0.5"], ["-0.5", "-0.01j", "0.5"], PARS),
        (["0.4j", "-0.4j", "0.6"], ["0.4j", "0.02", "-0.4j", "0.6"], COMPLEX),
    ],
    ids=["across", "via-0", "complex"],
)
def test_through_zero_is_the_path_around_it(through, around, pars):
    a = heung_path(*pars, through, dps=DPS)
    b = heung_path(*pars, around, dps=DPS)
    assert _close(a, b), (a, b)
    assert _close(a, heung(*pars, through[-1], dps=DPS)), a  # and the principal value


def test_ending_at_zero_gives_one():
    assert heung_path(*PARS, ["0.5+0.5j", "0"], dps=DPS) == 1


def test_through_zero_after_a_cut_is_refused(capsys):
    loop = ["0.5", "1+0.5j", "1.5", "1-0.5j", "0.5", "-0.5"]  # around 1, then across 0
    with pytest.raises(ParameterError) as info:
        heung_path(*PARS, loop, dps=DPS)
    assert info.value.name == "path" and "through 0" in str(info.value)
    argv = ["heun", *_options(PARS), "--path", ",".join(loop)]
    assert main(argv) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and "--path must satisfy legs through 0" in err[0], err


def _options(pars):
    names = ("--a", "--q", "--alpha", "--beta", "--gamma", "--delta")
    return [x for n, v in zip(names, pars, strict=True) for x in (n, str(v))]


def test_without_the_cut_check_the_winding_path_is_not_refused(monkeypatch):
    # the check can fail: with meets_cut blind, the path around 1 then across 0 is accepted
    import heundisk.heun.function as f

    monkeypatch.setattr(f, "meets_cut", lambda eq, s, e: False)
    loop = ["0.5", "1+0.5j", "1.5", "1-0.5j", "0.5", "-0.5"]
    value = heung_path(*PARS, loop, dps=15)  # silently the principal value: wrong branch
    assert abs(value - heung(*PARS, "-0.5", dps=15)) < 1e-14


def _x(re, im=0):
    return Exact(Fraction(re), Fraction(im))


@pytest.mark.parametrize(
    ("s", "e", "meets"),
    [
        (_x("1.5", 1), _x("1.5", -1), True),  # across [1, inf)
        (_x("0.5", 1), _x("0.5", -1), False),  # across (0, 1)
        (_x("0.5"), _x("1.5"), True),  # along the real axis onto the cut
        (_x(-1), _x("0.9"), False),  # along the axis, short of 1
        (_x(1), _x(1, 1), True),  # from the branch point
        (_x(3, 1), _x(3, -1), True),  # across a [1, inf) = [2, inf) and [1, inf)
        (_x(-3, 1), _x(-3, -1), False),
    ],
)
def test_meets_cut_exactly(s, e, meets):
    eq = HeunEquation.read(*PARS)  # a = 2
    assert meets_cut(eq, s, e) is meets
    assert meets_cut(eq, e, s) is meets
