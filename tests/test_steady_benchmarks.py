"""Physical benchmarks of the steady motions, each against a published or closed-form value.

Every value here comes from ball arithmetic in heundisk.steady; the references are the classical
results, evaluated independently (mpmath at higher precision), never the code under test.
"""

import flint
import mpmath
import pytest

from heundisk import Disk
from heundisk import steady as S
from heundisk.errors import ParameterError
from heundisk.units import Units

THIN, TOY, HOOP = Disk.thin(), Disk.euler_toy(), Disk.hoop()


def _close(x, y, digits):
    with mpmath.workdps(digits + 10):
        return abs(mpmath.mpf(x) - mpmath.mpf(y)) <= mpmath.mpf(10) ** -digits * max(1, abs(y))


def test_upright_thin_disk_critical_spin_is_g_over_3r():
    # Routh, Advanced Rigid Dynamics (6th ed., 1905), §244; McDonald & McDonald,
    # arXiv:physics/0008227 (2000): the upright uniform disk rolls stably iff ψ̇² > g/(3r)
    vc = S.critical_spin(THIN, dps=50)
    with mpmath.workdps(60):
        assert _close(vc, 1 / mpmath.sqrt(3), 49)
    # in physical units: g/r = 9.81 / 0.012 = 817.5 s⁻² (a 24 mm coin)
    vcs = S.critical_spin(THIN, units=Units.si(radius="0.012", g="9.81"), dps=30)
    with mpmath.workdps(40):
        assert _close(vcs, mpmath.sqrt(mpmath.mpf("817.5") / 3), 29)


def test_planar_critical_spin_alpha_over_beta_beta_plus_one():
    # the hoop: α = 1/2, β = 1: ψ̇c² = α/(β(β+1)) = 1/4
    assert _close(S.critical_spin(HOOP, dps=40), mpmath.mpf("0.5"), 39)


def test_thick_critical_spin_matches_the_printed_closed_form():
    # (4α(β+1) + βe²) √(4+e²) / (2β(β+1)(4(β+1) + e²)), evaluated here in mpmath at 60 digits;
    # the library evaluates its generated form at atan(2/e) in balls
    a, bt, e = (mpmath.mpf(q.numerator) / q.denominator for q in (TOY.alpha, TOY.beta, TOY.e))
    with mpmath.workdps(60):
        a, bt, e = (mpmath.mpf(q.numerator) / q.denominator for q in (TOY.alpha, TOY.beta, TOY.e))
        ref = (4 * a * (bt + 1) + bt * e**2) * mpmath.sqrt(4 + e**2)
        ref = mpmath.sqrt(ref / (2 * bt * (bt + 1) * (4 * (bt + 1) + e**2)))
    assert _close(S.critical_spin(TOY, dps=50), ref, 49)


def test_straight_rolling_changes_stability_at_the_critical_spin():
    vc = S.critical_spin(TOY, dps=30)
    with mpmath.workdps(30):
        below, above = vc * (1 - mpmath.mpf(10) ** -20), vc * (1 + mpmath.mpf(10) ** -20)
    assert not S.straight_rolling(TOY, below, dps=30).stable
    assert S.straight_rolling(TOY, above, dps=30).stable


@pytest.mark.parametrize("theta", ["0.2", "pi/6", "1.0", "1.5"])
def test_centre_of_mass_at_rest_moffatt_law_and_nutation(theta):
    # Moffatt, Nature 404 (2000) 833: Ω² sin θ = 4g/r for the uniform disk with its centre at
    # rest, i.e. b² = g/(α r sin θ); its nutation (ω/b)² = (3α − (3α − 1) sin²θ)/(α + 1)
    # (issue 12's quoted form; derived in test_steady_derivation), for α = 1/4: (3 + sin²θ)/5
    motions = S.centre_of_mass_at_rest(THIN, theta, dps=40)
    assert len(motions) == 2
    with mpmath.workdps(60):
        from heundisk.tilt import parse_theta

        t = parse_theta(theta, 60)
        b2 = 4 / mpmath.sin(t)
        ratio = (3 + mpmath.sin(t) ** 2) / 5
        for m in motions:
            assert _close(m.b**2, b2, 38)
            assert _close(m.v0 / m.b, -mpmath.cos(t), 38)
            assert _close(m.omega2 / m.b**2, ratio, 38)
            assert m.cm_radius == 0 and m.stable
        # the same motion reached from b alone (from_b) has its centre of mass at rest
        m = S.from_b(THIN, theta, mpmath.nstr(mpmath.sqrt(b2), 55), dps=30)
        assert abs(m.cm_radius) < mpmath.mpf(10) ** -25


def test_moffatt_law_with_the_wrong_inertia_fails():
    # the check above can fail: the hoop's α = 1/2 gives b² = 2/sin θ, not 4/sin θ
    m = S.centre_of_mass_at_rest(HOOP, "pi/6", dps=30)[0]
    assert not _close(m.b**2, 8, 5)
    assert _close(m.b**2, 4, 29)


@pytest.mark.parametrize("R", [100, 1000, 10000])
def test_coin_lean_on_a_large_circle(R):
    # A coin rolling on a large circle leans by χ (the angle of its plane from the vertical,
    # χ = π/2 − θ) with tan χ ≈ (3/2) v²/(g R), v the speed of its centre of mass and R the radius
    # of that centre's circle (McDonald & McDonald, arXiv:physics/0008227, §2.2; in general
    # (1 + β) v²/(g R)). The exact steady condition gives (1 + β) (1 + r sin χ/(6R)) for the thin
    # disk: the relative deviation is O(r/R).
    chi = mpmath.mpf("0.2")
    theta = mpmath.pi / 2 - chi
    motions = S.from_circle(THIN, mpmath.nstr(theta, 40), R, dps=30)
    leaning_in = [m for m in motions if m.cm_radius < R]  # the top leans towards the centre
    assert leaning_in
    m = leaning_in[0]
    with mpmath.workdps(30):
        v2 = (m.b * m.cm_radius) ** 2
        ratio = mpmath.tan(chi) / (mpmath.mpf(3) / 2 * v2 / m.cm_radius)
        dev = ratio - 1
        assert 0 < dev < 1 / (6 * m.cm_radius) * (1 + mpmath.mpf(10) ** -6)
        assert dev > 1 / (6 * m.cm_radius) * mpmath.sin(chi) * (1 - mpmath.mpf(10) ** -3)
        # and (1/2) instead of (3/2) (no centrifugal term) is far off: the check can fail
        assert abs(mpmath.tan(chi) / (v2 / m.cm_radius / 2) - 1) > 1


def test_every_v0_root_satisfies_the_steady_condition_independently():
    # from_v0 solves a quadratic; put each root back through from_b (v0 from b): same v0
    for m in S.from_v0(TOY, "1.2", -3, dps=40):
        again = S.from_b(TOY, "1.2", mpmath.nstr(m.b, 45), dps=35)
        assert _close(again.v0, m.v0, 33)
        assert _close(again.omega2, m.omega2, 33)


def test_circle_radius_round_trip():
    for m in S.from_circle(TOY, "1.3", "2.5", dps=30):
        assert _close(m.contact_radius, mpmath.mpf("2.5"), 29)
        assert _close(abs(m.v0 / m.b), mpmath.mpf("2.5"), 29)
        with mpmath.workdps(30):
            assert _close(m.period, 2 * mpmath.pi / abs(m.b), 29)


def test_stability_boundary_is_where_omega2_changes_sign():
    for bb in S.stability_boundary(TOY, "1.3", dps=30):
        with mpmath.workdps(30):
            lo, hi = bb * (1 - mpmath.mpf(10) ** -15), bb * (1 + mpmath.mpf(10) ** -15)
        s_lo = S.from_b(TOY, "1.3", mpmath.nstr(lo, 30), dps=20).stable
        s_hi = S.from_b(TOY, "1.3", mpmath.nstr(hi, 30), dps=20).stable
        assert s_lo != s_hi
    # at the straight-rolling tilt the boundary touches b = 0 (the critical point)
    assert S.stability_boundary(THIN, "pi/2", dps=20)[0] == 0


def test_precision_is_local_and_digits_agree():
    before = (mpmath.mp.dps, flint.ctx.prec)
    lo = S.from_b(TOY, "1.2", "0.8", dps=20)
    hi = S.from_b(TOY, "1.2", "0.8", dps=200)
    assert (mpmath.mp.dps, flint.ctx.prec) == before
    for x, y in ((lo.v0, hi.v0), (lo.omega2, hi.omega2), (lo.cm_radius, hi.cm_radius)):
        assert _close(x, y, 19)


def test_errors_name_the_parameter_and_the_tilt():
    with pytest.raises(S.NoSteadyMotionError, match=r"atan\(2/e\) = 1\.4056"):
        S.from_b(TOY, "1.2", 0)
    with pytest.raises(S.NoSteadyMotionError, match="theta = pi/2"):
        S.from_b(THIN, "1.2", 0)
    with pytest.raises(S.NoSteadyMotionError, match="every v0"):
        S.from_b(THIN, "pi/2", 0)
    with pytest.raises(S.NoSteadyMotionError, match=r"at least 0\.334117"):
        S.from_v0(TOY, "1.2", "0.1")
    with pytest.raises(ParameterError, match="contact_radius"):
        S.from_circle(TOY, "1.2", -1)
    with pytest.raises(ParameterError, match=r"units must satisfy a heundisk\.units\.Units"):
        S.from_b(TOY, "1.2", 1, units="SI")
    with pytest.raises(ParameterError, match="theta"):
        S.from_b(TOY, "2", 1)


def test_documented_maximum_precision():
    # dps = 10000 (beyond what parse_theta reads: the tilt expression is re-read at 10015 digits)
    hi = S.from_b(TOY, "pi/3", "0.8", dps=10000)
    lo = S.from_b(TOY, "pi/3", "0.8", dps=3000)
    assert _close(hi.v0, lo.v0, 2999) and _close(hi.omega2, lo.omega2, 2999)


def test_straight_tilt_given_exactly_for_e_2():
    # e = 2: tan θ = 2/e = 1 at θ = π/4, an expression the tilt reader knows exactly
    disk = Disk.cylinder(2)
    motions = S.from_v0(disk, "pi/4", 2, dps=30)
    straight = [m for m in motions if m.b == 0]
    assert len(straight) == 1 and mpmath.isinf(straight[0].contact_radius)
    assert _close(straight[0].omega2, S.straight_rolling(disk, 2, dps=30).omega2, 29)
    (circle,) = [m for m in motions if m.b != 0]
    with pytest.raises(S.NoSteadyMotionError, match="every circular steady motion"):
        S.from_circle(disk, "pi/4", 1)
    # a tilt 1e-40 away is not the straight tilt: no b = 0 root there
    assert all(m.b != 0 for m in S.from_v0(disk, "pi/4 + 1e-40", 2, dps=20))
    assert circle.contact_radius > 0
