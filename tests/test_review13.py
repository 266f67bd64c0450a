"""Regressions found in the review of issue 13 (the speed work): each failed before its fix."""

import copy
import dataclasses
import pickle

import mpmath

from heundisk import Disk
from heundisk._numbers import exact_tilt
from heundisk.solve import solve


def _huge_affine_tilt():
    """A tilt a + b·π in (0, 1) with a and b near 10^400 (too large for a float)."""
    with mpmath.workdps(1100):
        a = int(mpmath.floor(mpmath.pi * 10**400)) + 1
        value = a - mpmath.pi * 10**400
    tilt = exact_tilt(f"{a}-1e400*pi")
    assert tilt is not None and 0 < value < 1
    return tilt, value


def test_a_grid_point_with_huge_coefficients_passes_the_domain_check():
    # the ode method's domain check estimated a + b·π in floats and raised OverflowError
    tilt, value = _huge_affine_tilt()
    got = solve(Disk.euler_toy(), [tilt], method="ode", dps=12)
    with mpmath.workdps(60):
        ref = solve(Disk.euler_toy(), [+value], method="heun", dps=30)
    assert abs(got.b[0] - ref.b[0]) < 1e-11 * abs(ref.b[0])


def test_a_table_pickles_and_copies_with_its_error_bounds():
    # Table.errors forms its bounds lazily from flint balls, which neither pickle nor deepcopy
    # (copied before anything reads the bounds: reading them forms a plain dict)
    fresh = [solve(Disk.thin(), ["0.5", "pi/2"], dps=20) for _ in range(4)]
    copies = [
        pickle.loads(pickle.dumps(fresh[0])),
        copy.deepcopy(fresh[1]),
        dataclasses.asdict(fresh[2]),
    ]
    want = {k: list(v) for k, v in fresh[3].errors.items()}
    for other in copies[:2]:
        assert {k: list(v) for k, v in other.errors.items()} == want
        assert other.rows() == fresh[3].rows()
    assert copies[2]["errors"] == want
