"""heundisk.heun.fast.heung_float64: float64 values with a proven bound of each error.

Reference: heung at 30 proven digits (the ball path; its error, below 10^-29 relative, is
negligible against the float64 bounds, which are at least 2^-53 of the terms). The check is
the bound itself: |value − reference| ≤ bound at every point, with no margin (the bound claims
to be proven); and the bound must be useful, below 10^-12 relative on these points, where the
terms do not cancel. A coefficient off by 10^-10 relative is caught.
"""

from __future__ import annotations

import mpmath
import numpy as np
import pytest

from heundisk.errors import ParameterError
from heundisk.heun import fast, heung
from heundisk.heun.fast import heung_float64

DLMF = (2, "3/4", "1/2", "3/2", "1/3", "7/3")
COMPLEX = ("0.3+1.1j", "-0.7+0.2j", "2.5", "-1.3+0.4j", "1.7", "0.6-0.3j")
CHEAP = [0.3, -0.4 + 0.2j, 0.99 + 0.01j, -3, 0.5j, *(np.linspace(-1, 0.9, 5) + 0.5j)]
# next to z = 1, both edges of a cut, far out, the segment of the benchmark
HARD = [0.999, 1.5 + 1e-12j, 1.5 - 1e-12j, 2.5 - 1.5j, 30j, -50, *(np.linspace(-3, 3, 12) + 0.5j)]
CLUSTER = 0.3 + 0.01 * np.arange(10) * (1 + 1j)  # served by one or two centres


def _check(pars, zs):
    values, bounds = heung_float64(*pars, zs)
    ref = heung(*pars, [complex(z) for z in zs], dps=30)
    with mpmath.workdps(30):
        err = np.array(
            [float(abs(mpmath.mpmathify(complex(v)) - r)) for v, r in zip(values, ref, strict=True)]
        )
    return values, bounds, err


@pytest.mark.parametrize(
    "pars, zs",
    [
        pytest.param(DLMF, CHEAP, id="dlmf"),
        pytest.param(COMPLEX, CHEAP[:5], id="complex"),
        pytest.param(DLMF, HARD, id="dlmf-hard", marks=pytest.mark.slow),
        pytest.param(COMPLEX, HARD[:6], id="complex-hard", marks=pytest.mark.slow),
    ],
)
def test_errors_within_the_proven_bounds(pars, zs):
    zs = np.array(zs)
    values, bounds, err = _check(pars, zs)
    worst = int(np.argmax(err / bounds))
    assert np.all(err <= bounds), f"z = {zs[worst]}: error {err[worst]:.3e} > {bounds[worst]:.3e}"
    rel = bounds / np.abs(values)
    assert np.all(rel < 1e-12), f"a useless bound: {rel.max():.2e} relative"


def test_points_share_centres():
    """The fast path is fast because nearby points share one expansion."""
    import heundisk.heun.fast as f

    made = []
    good = f._Centre.__init__

    def counting(self, cont, c):
        made.append(c)
        good(self, cont, c)

    try:
        f._Centre.__init__ = counting  # type: ignore[method-assign]
        heung_float64(*DLMF, CLUSTER)
    finally:
        f._Centre.__init__ = good  # type: ignore[method-assign]
    assert len(made) <= 3, len(made)


def test_zero_and_real_axis():
    values, bounds = heung_float64(*DLMF, [0.0, 0.5, -2.0])
    assert values[0] == 1 and bounds[0] == 0
    assert np.all(values.imag == 0)  # real parameters, real z off the cuts: exactly real


def test_a_wrong_coefficient_is_caught(monkeypatch):
    good = fast._Centre.__init__

    def broken(self, cont, c):
        good(self, cont, c)
        self.coef[1] *= 1 + 1e-10
        self.absc = np.abs(self.coef)

    _values, bounds, err = _check(DLMF, CLUSTER)
    assert np.all(err <= bounds)  # unbroken: within the bounds
    monkeypatch.setattr(fast._Centre, "__init__", broken)
    _values, bounds, err = _check(DLMF, CLUSTER)
    assert np.any(err > bounds), "a wrong coefficient went unnoticed"


@pytest.mark.parametrize(
    "z, name", [([0.5, 1.5], "z[1]"), ([4.0], "z[0]"), ([float("nan")], "z[0]"), ("x", "z")]
)
def test_bad_input(z, name):
    with pytest.raises(ParameterError) as info:
        heung_float64(*DLMF, z)
    assert info.value.name == name
