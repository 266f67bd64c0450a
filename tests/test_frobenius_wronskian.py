"""Abel's formula for Eq. (21): W = b1 b2' − b2 b1' obeys W' = −3 cot θ W, so W sin³θ is constant;
its value from the leading terms b1 ≈ 1, b2 ≈ t^-2 (t → 0) is −8 (W_t ≈ −2 t^-3,
dθ = 2 dt/(1+t²), sin θ = 2t/(1+t²))."""

import mpmath
import pytest

from heundisk import Disk
from heundisk.frobenius import evaluate

THETAS = ["1e-8", "1e-3", "0.1", "0.3", "pi/6", "0.9", "1.2", "1.5", "pi/2"]


@pytest.mark.parametrize("disk", [Disk.thin(), Disk.euler_toy(), Disk.cylinder(2)])
@pytest.mark.parametrize("dps", [20, 60])
def test_wronskian_times_sin_cubed_is_minus_eight(disk, dps):
    r1 = evaluate(disk, THETAS, 1, 0, dps=dps)
    r2 = evaluate(disk, THETAS, 0, 1, dps=dps)
    with mpmath.workdps(dps + 10):
        for th, (b1, d1), (b2, d2) in zip(THETAS, r1, r2, strict=True):
            x = mpmath.pi / 6 if th == "pi/6" else mpmath.pi / 2 if th == "pi/2" else mpmath.mpf(th)
            W = (b1 * d2 - b2 * d1) * mpmath.sin(x) ** 3
            # each factor carries dps digits; the products of the leading terms cancel little
            assert abs(W + 8) <= mpmath.mpf(10) ** (-dps + 3) * (abs(b1 * d2) + abs(b2 * d1)) * abs(
                mpmath.sin(x) ** 3
            )
