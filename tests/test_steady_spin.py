"""The spin about the axis Ω3 of a steady motion (``SteadyMotion.spin``, the ``spin`` column).

Ω3 is the third component of the body angular velocity Ω, with Ω̂ = A⁻¹ Ȧ. The reference here
differentiates the paper's rotation A(θ, φ, ψ) (heundisk.equations.kinematics.A_matrix, the
definition) numerically along the steady motion φ = b t, ψ = v0 t: no closed form of Ω, and
not the formula ψ̇ + φ̇ cos θ the steady code uses. That the motion is steady is checked too,
with the equations of motion in time (θ̈ = 0 at θ̇ = 0), not with the steady closed forms.
"""

import csv
import io
import json

import mpmath
import pytest
import sympy as sp

from heundisk import Disk, steady
from heundisk.cli import main
from heundisk.equations import kinematics as K
from heundisk.equations._numeric import time_rhs_mp

_A = sp.lambdify(K.ANGLES, K.A_matrix(), modules="mpmath")


def omega3_by_differentiation(theta, b, v0, dps=40):
    """Ω3 = (A^T dA/dt)[1, 0] at t = 0 along φ = π/2 + b t, ψ = π + v0 t (mpmath.diff)."""
    with mpmath.workdps(dps):
        th, bb, vv = mpmath.mpf(theta), mpmath.mpf(b), mpmath.mpf(v0)

        def entry(i, j):
            return lambda t: _A(th, mpmath.pi / 2 + bb * t, mpmath.pi + vv * t)[i, j]

        A0 = mpmath.matrix(_A(th, mpmath.pi / 2, mpmath.pi))
        dA = mpmath.matrix(3, 3)
        for i in range(3):
            for j in range(3):
                dA[i, j] = mpmath.diff(entry(i, j), 0)
        W = A0.T * dA
        return W[1, 0]


def test_toy_second_circle_spins_against_its_rolling_rate():
    # issue 19: euler-toy, θ = 1.2, v0 = −3, second circle: Ω3 = +2.51 while ψ̇ = −3
    toy = Disk.euler_toy()
    first, second = steady.from_v0(toy, "1.2", -3, dps=30)
    with mpmath.workdps(40):
        for m in (first, second):
            y = [m.theta, 0, 0, 0, m.b, m.v0, 0, 0]
            a, bt, e = (
                mpmath.mpf(q.numerator) / q.denominator for q in (toy.alpha, toy.beta, toy.e)
            )
            thetadd = time_rhs_mp(0, y, a, bt, e)[3]
            assert abs(thetadd) < mpmath.mpf(10) ** -25, f"not steady: theta'' = {thetadd}"
            ref = omega3_by_differentiation(m.theta, m.b, m.v0)
            # mpmath.diff at 40 digits: ~1e-35; m.spin carries 30 digits
            assert abs(m.spin - ref) < mpmath.mpf(10) ** -27 * abs(ref), (m.spin, ref)
    assert mpmath.nstr(second.spin, 3) == "2.51" and second.v0 == -3
    assert first.spin < 0 < second.spin


def test_planar_disk_with_its_centre_of_mass_at_rest_has_no_spin():
    # e = 0, centre of mass at rest: v0 = −b cos θ (Moffatt), so the axial spin vanishes
    for m in steady.centre_of_mass_at_rest(Disk.thin(), "pi/6", dps=20):
        assert m.spin == 0
        assert abs(omega3_by_differentiation(m.theta, m.b, m.v0)) < mpmath.mpf(10) ** -18


def test_a_thick_disk_with_its_centre_of_mass_at_rest_spins():
    for m in steady.centre_of_mass_at_rest(Disk.euler_toy(), "1.0", dps=20):
        ref = omega3_by_differentiation(m.theta, m.b, m.v0)
        assert abs(m.spin - ref) < mpmath.mpf(10) ** -18 * abs(ref), (m.spin, ref)
        assert m.spin != 0


def test_straight_rolling_spins_at_its_rolling_rate():
    m = steady.straight_rolling(Disk.euler_toy(), "0.5", dps=16)
    assert m.b == 0 and m.spin == m.v0


def _csv(capsys, *argv):
    assert main(list(argv)) == 0
    return list(csv.DictReader(io.StringIO(capsys.readouterr().out)))


def test_spin_is_the_last_column_in_csv_json_and_markdown(capsys):
    args = ["steady", "--disk", "euler-toy", "--theta", "1.2", "--v0", "-3", "--dps", "12"]
    rows = _csv(capsys, *args)
    assert list(rows[0]) == [*steady.COLUMNS[:-1], "spin"]
    assert [r["spin"] for r in rows] == ["-2.98280171129", "2.51167793914"]
    assert main([*args, "--format", "json"]) == 0
    doc = json.loads(capsys.readouterr().out)
    assert list(doc["motions"][1])[-1] == "spin" and doc["motions"][1]["spin"] == 2.51167793914
    assert main([*args, "--format", "markdown"]) == 0
    header = capsys.readouterr().out.splitlines()[0]
    assert header.replace(" ", "").strip("|").split("|")[-1] == "spin"


@pytest.mark.parametrize("option", ["--b", "--v0"])
def test_si_spin_is_the_dimensionless_one_in_rad_per_second(capsys, option):
    R, G = "0.0381", "9.81"
    with mpmath.workdps(30):
        w = mpmath.sqrt(mpmath.mpf(G) / mpmath.mpf(R))
        value = mpmath.nstr(-3 * w, 25)
    si = _csv(capsys, "steady", "--theta", "1.2", option, value, "--radius", R, "--g", G)
    dim = _csv(capsys, "steady", "--theta", "1.2", option, "-3", "--dps", "16")
    assert len(si) == len(dim) >= 1
    for s, d in zip(si, dim, strict=True):
        got, want = mpmath.mpf(s["spin"]), mpmath.mpf(d["spin"]) * w
        assert abs(got - want) <= 1e-14 * abs(want), (got, want)
