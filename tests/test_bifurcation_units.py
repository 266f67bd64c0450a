"""The energy–momentum data and figure in SI (issue 19: ``units=`` on every physics function).

The reference is the dimensionless table times the unit of each column, written here by hand:
with r = 0.1 m and g = 10 m/s², sqrt(g/r) = 10 rad/s exactly and g r = 1 J/kg, so the SI grid
b_max = v0_max = 40 rad/s holds exactly the motions of the dimensionless grid 4, 4 (no rounding
of an irrational factor between the two).
"""

import mpmath
import pytest

from heundisk import Disk
from heundisk.cli import main
from heundisk.errors import ParameterError
from heundisk.integrability.bifurcation import COLUMNS, bifurcation
from heundisk.units import Units

DPS = 12
SI = Units.si("0.1", "10", mass="2")
# the SI value of one dimensionless unit of each column: rate 10 rad/s, omega2 100 /s^2,
# energy M g r = 2 J
FACTOR = {"theta": 1, "b": 10, "v0": 10, "p": 10, "q": 10, "energy": 2, "omega2": 100}
# both tables print DPS digits: each value is off by <= 1 unit in the last digit relative to its
# leading digit (10**(1-DPS)); two of them, times 4 and more
RTOL = mpmath.mpf(10) ** (2 - DPS)


@pytest.fixture(scope="module", params=["thin", "euler-toy"])
def pair(request):
    disk = Disk.thin() if request.param == "thin" else Disk.euler_toy()
    kw = {"points": 3, "tilts": ("pi/6", "pi/3"), "dps": DPS}
    one = bifurcation(disk, b_max=4, v0_max=4, **kw)
    si = bifurcation(disk, b_max=40, v0_max=40, units=SI, **kw)
    return one, si


def _close(a: str, b: str, k) -> float:
    x, y = mpmath.mpf(a) * k, mpmath.mpf(b)
    return 0.0 if x == y == 0 else float(abs(x - y) / max(abs(x), abs(y)))


def test_the_si_table_is_the_dimensionless_one_times_its_units(pair):
    one, si = pair
    assert len(one.rows) == len(si.rows) > 10
    worst = 0.0
    for r1, r2 in zip(one.rows, si.rows, strict=True):
        assert (r1.family, r1.stable) == (r2.family, r2.stable)
        for c in COLUMNS[1:-1]:
            worst = max(worst, _close(getattr(r1, c), getattr(r2, c), FACTOR[c]))
    assert worst < RTOL, worst
    for p1, p2 in zip(one.points, si.points, strict=True):
        for c in ("theta", "b", "v0", "p", "q", "energy"):
            err = _close(getattr(p1, c), getattr(p2, c), FACTOR[c])
            assert err < RTOL, (p1.name, c, err)


def test_the_units_of_the_columns(pair):
    one, si = pair
    assert [si.unit(c) for c in COLUMNS] == [
        "1", "rad", "rad/s", "rad/s", "rad/s", "rad/s", "J", "rad^2/s^2", "1",
    ]  # fmt: skip
    assert (one.unit("p"), one.unit("energy"), one.unit("omega2")) == (
        "sqrt(g/r)", "M g r", "g/r",
    )  # fmt: skip
    with pytest.raises(ParameterError, match="column"):
        si.unit("spin")


def test_the_default_range_is_four_sqrt_g_over_r_in_any_units():
    d = bifurcation(Disk.thin(), points=2, tilts=("pi/4",), units=SI, dps=8)
    top = max(mpmath.mpf(r.b) for r in d.rows)
    assert top == 40, top  # 4 sqrt(g/r) = 40 rad/s: the last point of the b grid


def test_the_figure_reads_its_units_from_the_data(pair):
    from heundisk.plots import bifurcation_figure

    _, si = pair
    fig = bifurcation_figure(data=si)
    assert fig.axes[0].get_xlabel() == "p (rad/s)" and fig.axes[1].get_ylabel() == "energy E (J)"
    with pytest.raises(ParameterError, match="the units of the data"):
        bifurcation_figure(data=si, units=Units())


def test_steady_bifurcation_takes_the_radius(capsys):
    import json

    argv = ["steady", "--disk", "thin", "--bifurcation", "--points", "2", "--dps", "8"]
    assert main([*argv, "--radius", "0.1", "--g", "10", "--format", "json"]) == 0
    doc = json.loads(capsys.readouterr().out)
    assert doc["meta"]["units"]["p"] == "rad/s" and doc["meta"]["units"]["energy"] == "J/kg"
    rest = doc["meta"]["points"][0]
    assert rest["energy"] == 1.0  # the thin disk upright at rest: E = g r = 1 J/kg here
    assert main([*argv, "--radius", "0.1", "--g", "10", "--format", "markdown"]) == 0
    line = capsys.readouterr().out.splitlines()[-1]
    assert line == "Units: theta in rad; b, v0, p, q in rad/s; energy in J/kg; omega2 in 1/s^2."
    assert doc["meta"]["units"]["omega2"] == "1/s^2"  # as steady's other modes say
