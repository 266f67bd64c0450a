"""Closed-form b1, b2 (2F1 at θ = 0's local variable) against the Frobenius series + odefun."""

from fractions import Fraction

import mpmath
import pytest
from _hypergeometric_reference import frobenius_reference
from conftest import DISKS

from heundisk import Disk, ParameterError
from heundisk.hypergeometric import (
    connection_matrix,
    evaluate,
    frobenius_via_basis,
    log_coefficient,
    log_solution,
    regular_solution,
)
from heundisk.hypergeometric.closed import ClosedForms

# four tilts: next to 0, inside, next to and at π/2 (the slow test below takes 50)
FAST_THETAS = ["1e-6", "0.3", "1.3", "pi/2"]


def _mp(theta, dps):
    from heundisk.tilt import parse_theta

    return parse_theta(theta, dps)


def _reference(disk, thetas, dps=75):
    n = disk.numeric(dps + 10)
    ths = [_mp(t, dps + 10) for t in thetas]
    ref = frobenius_reference(n.gamma, n.delta, ths, dps)
    return [ref[t] for t in ths]


def _rel(a, b):
    with mpmath.workdps(70):
        return abs(a - b) / abs(b)


def _worst(disk, thetas, dps=50, ref_dps=75):
    """Largest relative difference of b1, b1', b2, b2' at `dps` digits from the independent
    reference (at `ref_dps` digits)."""
    ref = _reference(disk, thetas, ref_dps)
    worst = mpmath.mpf(0)
    for theta, ((r1, dr1), (r2, dr2)) in zip(thetas, ref, strict=True):
        b1, db1 = regular_solution(disk, theta, dps=dps)
        b2, db2 = log_solution(disk, theta, dps=dps)
        for got, want in ((b1, r1), (db1, dr1), (b2, r2), (db2, dr2)):
            worst = max(worst, _rel(got, want))
    return worst


# Up to θ = 1 the reference is the t-series alone (cheap at any precision): 1e-6 and 0.3 are
# checked at all 50 digits. Beyond, it continues the series with mpmath.odefun, whose cost grows
# steeply with the digits (75 digits: ~6 s per disk, 40: ~0.5 s): 1.3 and π/2 are checked at 30
# digits by default (the same closed forms and connection; 10^-25 is 10^-(dps-5) as at 50 digits),
# and the slow test below takes 50 tilts up to π/2 at 50 digits.
@pytest.mark.parametrize("name", ["euler-toy", "thin"])
def test_closed_forms_match_frobenius_fast(name):
    worst = _worst(DISKS[name], FAST_THETAS[:2])
    assert worst < mpmath.mpf(10) ** -45, mpmath.nstr(worst, 3)
    worst = _worst(DISKS[name], FAST_THETAS[2:], dps=30, ref_dps=40)
    assert worst < mpmath.mpf(10) ** -25, mpmath.nstr(worst, 3)


@pytest.mark.slow
@pytest.mark.parametrize("name", sorted(DISKS))
def test_closed_forms_match_frobenius_50_thetas(name):
    # 50 tilts spread over (0, π/2], from 10⁻⁶ to π/2 itself
    with mpmath.workdps(80):
        thetas = [mpmath.mpf(10) ** -6] + [mpmath.pi / 2 * mpmath.mpf(k) / 49 for k in range(1, 50)]
        thetas = [mpmath.nstr(t, 70) for t in thetas[:-1]] + ["pi/2"]
    assert _worst(DISKS[name], thetas) < mpmath.mpf(10) ** -45


@pytest.mark.parametrize(
    "disk",
    [Disk(10, 1, 0), Disk(7, 1, 3)],
    ids=["planar-real-exponents", "very-thick"],
)
def test_closed_forms_where_the_radicand_is_positive(disk):
    # γ < 9/4: Re(9/16 − (γ+iδ)/4) > 0, s (nearly) real; the other side of the branch discussion
    assert disk.gamma < Fraction(9, 4)
    assert _worst(disk, ["0.2", "0.9"]) < mpmath.mpf(10) ** -45


@pytest.mark.parametrize("name", sorted(DISKS))
def test_log_coefficient_and_t_minus_one_term(name):
    # the matching constants: −G2/(2λ) must be C = 2(γ − 2 − δ²) exactly as the recurrence forces,
    # and the t⁻¹ term of Y equals −2δλ (d1 = −2δ)
    disk = DISKS[name]
    c = ClosedForms(disk, 60)
    C = log_coefficient(disk)
    with mpmath.workdps(60):
        # G2 = Γ(α+β−2)/(Γ(α−2)Γ(β−2)), the coefficient of the log term (connection's docstring)
        al, be = c.al, c.be
        g2 = mpmath.gamma(al + be - 2) * mpmath.rgamma(al - 2) * mpmath.rgamma(be - 2)
        assert abs(-g2 / (2 * c.lam) - mpmath.mpf(C.numerator) / C.denominator) < 1e-55
        p, k = 2 * c.b1, (c.al - 2) * (c.be - 2)
        n = disk.numeric(60)
        assert abs(1j * (2 * p - 4 + 4 * k) + 2 * n.delta) < 1e-55
    assert 2 * (disk.gamma - 2 - disk.delta**2) == C


@pytest.mark.parametrize("theta", ["1e-6", "0.02", "pi/6", "pi/2"])
def test_route_through_real_basis_agrees(theta):
    # an independent 2F1 route: M·(y1, y2) with the z = 0 solutions; cancels as θ → 0 and needs
    # the extra 2·log10(1/θ) guard digits to keep all 50
    disk = Disk.euler_toy()
    (u1, du1), (u2, du2) = frobenius_via_basis(disk, theta, dps=50)
    b1, db1 = regular_solution(disk, theta, dps=50)
    b2, db2 = log_solution(disk, theta, dps=50)
    for got, want in ((u1, b1), (du1, db1), (u2, b2), (du2, db2)):
        assert _rel(got, want) < 1e-49


def test_connection_matrix_is_invertible_and_real():
    M = connection_matrix(Disk.cylinder("0.3"), dps=40)
    with mpmath.workdps(40):
        det = M[0][0] * M[1][1] - M[0][1] * M[1][0]
    assert all(isinstance(x, mpmath.mpf) for row in M for x in row)
    assert abs(det) > 1e-3


def test_evaluate_combines_and_shares():
    disk = Disk.euler_toy()
    thetas = ["0.1", "pi/6", "pi/2"]
    rows = evaluate(disk, thetas, p="1/3", q=2, dps=40)
    for theta, (b, db) in zip(thetas, rows, strict=True):
        r, dr = regular_solution(disk, theta, dps=45)
        s, ds = log_solution(disk, theta, dps=45)
        with mpmath.workdps(50):
            want = r / 3 + 2 * s, dr / 3 + 2 * ds
        assert _rel(b, want[0]) < 1e-39
        assert _rel(db, want[1]) < 1e-39
    assert evaluate(disk, ["0.5"], dps=20)[0] == regular_solution(disk, "0.5", dps=20)


def test_bad_input_names_the_parameter():
    disk = Disk.thin()
    with pytest.raises(ParameterError, match="theta"):
        regular_solution(disk, "2.0")
    with pytest.raises(ParameterError, match="backend"):
        log_solution(disk, "0.5", backend="scipy")
    with pytest.raises(ParameterError, match="dps"):
        regular_solution(disk, "0.5", dps=0)
    with pytest.raises(ParameterError, match="q"):
        evaluate(disk, ["0.5"], q="nan")


def test_planar_limit_of_closed_form():
    # e -> 0+: b1 of the thin cylinder tends to the planar one (continuous branch, no basis jump)
    planar = regular_solution(Disk.cylinder(0), "pi/3", dps=30)[0]
    for k in (4, 8):
        thick = regular_solution(Disk.cylinder(Fraction(1, 10**k)), "pi/3", dps=30)[0]
        assert _rel(thick, planar) < 10 ** (-k + 1)
