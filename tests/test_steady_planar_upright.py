"""A planar disk upright, spinning about its vertical diameter: ``from_b`` at θ = π/2 exactly.

There A = C = 0 exactly (sympy, below), so every b is steady with v0 = 0, and the centre of mass
is at rest: v0, the contact and centre radii and the spin Ω3 are exact zeros, which no ball
certifies relatively (``from_b`` raised PrecisionLossError before). The reference: the general
formula at the nearby tilt π/2 − 10⁻³⁰, where nothing vanishes exactly (continuity), and the
symbolic A, C.
"""

import mpmath
import pytest

from heundisk import Disk, steady
from heundisk.cli import main

DPS = 20


@pytest.mark.parametrize("b", ["1", "-3/2", "4"])
@pytest.mark.parametrize("theta", ["pi/2", "90deg"])
def test_every_b_is_steady_with_v0_exactly_zero(theta, b):
    m = steady.from_b(Disk.thin(), theta, b, dps=DPS)
    assert (m.v0, m.contact_radius, m.cm_radius, m.spin) == (0, 0, 0, 0), m
    with mpmath.workdps(DPS + 40):
        near = steady.from_b(Disk.thin(), mpmath.pi / 2 - mpmath.mpf(10) ** -30, b, dps=DPS)
    # ω² is continuous in θ: at 1e-30 from the upright it agrees to DPS digits
    rel = abs(m.omega2 - near.omega2) / abs(near.omega2)
    assert rel <= mpmath.mpf(10) ** (1 - DPS), rel
    assert abs(near.v0) < 1e-29 and abs(near.cm_radius) < 1e-29, near


def test_a_and_c_vanish_at_the_planar_upright_in_balls():
    # the fast sibling of the symbolic check: the generated forms at 300 digits, θ a ball of π/2
    import flint

    from heundisk.core.balls import flint_context
    from heundisk.steady import _closed_forms as F

    with flint_context(300):
        A, B, C = F.steady_coefficients_arb(
            flint.arb.pi() / 2, flint.arb(1) / 4, flint.arb(1) / 2, flint.arb(0)
        )
        tiny = flint.arb(10) ** -290
        assert A.contains(0) and C.contains(0) and abs(A).upper() < tiny and abs(C).upper() < tiny
        assert not B.contains(0)


@pytest.mark.slow
def test_a_and_c_vanish_at_the_planar_upright():
    import sympy as sp

    from heundisk.equations.steady import steady_coefficients

    A, B, C = steady_coefficients()
    sym = {s.name: s for s in A.free_symbols | B.free_symbols | C.free_symbols}
    at = {sym["theta"]: sp.pi / 2, sym["e"]: 0}
    assert sp.simplify(A.subs(at)) == 0 and sp.simplify(C.subs(at)) == 0
    assert sp.simplify(B.subs(at)) != 0


def test_a_thick_disk_at_its_straight_tilt_is_not_taken_for_it():
    # the exact zeros are the planar disk's: a thick disk at pi/2 has v0 = -(A b^2 + C)/(B b) != 0
    m = steady.from_b(Disk.euler_toy(), "pi/2", "4", dps=DPS)
    assert m.v0 != 0 and m.cm_radius > 0, m


def test_the_cli_prints_the_upright_spin(capsys):
    assert main(["steady", "--disk", "thin", "--theta", "pi/2", "--b", "1", "--dps", "8"]) == 0
    out = capsys.readouterr().out.splitlines()
    assert out[1].split(",")[2:3] == ["0.0"], out  # v0
