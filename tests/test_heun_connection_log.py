"""The connection matrix in the logarithmic cases: γ = 1, 2, … at 0 and δ = 1, 2, … at 1.

References, none of them computed by the code under test:

- γ = 1, DLMF 31.7.1's instance Hℓ(2, αβ; α, β, 1, α+β−1; z) = 2F1(α/2, β/2; 1; z(2 − z)): the
  first column is Gauss's connection (DLMF 15.8.4), as for γ ∉ ℤ (y1 is regular at 0; the
  logarithm is in y2).
- δ = 1, the same instance with α + β = 2γ, so that 2F1(A, B; A + B; w) has a logarithm at
  w = 1 = z: by DLMF 15.8.10, with 1 − w = (1 − z)² and u1 = 1 + O(1 − z),
  u2 = u1 Log(1 − z) + O(1 − z) (the normalisation of heundisk.heun.local, n = 0):
  C11 = Γ(A+B)/(Γ(A)Γ(B)) (−2γ_E − ψ(A) − ψ(B)), C21 = −2 Γ(A+B)/(Γ(A)Γ(B)).
- Abel: W(y1, y2) = λ0 w(z) and W(u1, u2) = −λ1 w1(1 − z) (w, w1 the weights of the two
  equations, λ = 1 − γ, or 1 when γ = 1), so for real a > 1
  det C = −(λ0/λ1) ((a − 1)/a)^(−ε), whatever the parameters.
- The relation y_j = C_1j u_1 + C_2j u_2 at points other than the matching point 1/2, with the
  public second_solution and heung there.

Tolerance: the entries are proven to dps digits (relative); 4·10^(1−dps) allowed, and the
relation at other points to 10^(3−dps) of the values (a few entries' errors times |u|/|y|).
"""

from __future__ import annotations

import mpmath
import pytest

from heundisk.heun import heung
from heundisk.heun.connection import connection_matrix, local_basis_at_one
from heundisk.heun.equation import Exact, HeunEquation, exact_complex
from heundisk.heun.local import second_solution

DPS = 25
TOL = 4 * mpmath.mpf(10) ** (1 - DPS)
GAMMA_ONE = (2, "5/8", "1/2", "5/4", 1, "3/4")  # 2F1(1/4, 5/8; 1; w)
DELTA_ONE = (2, "7/12", "1/2", "7/6", "5/6", 1)  # 2F1(1/4, 7/12; 5/6; w), A + B = C
# both exponent differences integers (n = 2 at 0, n = 1 at 1), generic q, real and complex
BOTH = (3, "0.4", "1.3", "0.7", 3, 2)
COMPLEX = ("0.3+1.1j", "-0.7+0.2j", "2.5", "-1.3+0.4j", 2, "0.6-0.3j")


def _rel(x, ref):
    return abs(x - ref) / abs(ref)


def test_gamma_one_first_column_is_gauss():
    C = connection_matrix(*GAMMA_ONE, dps=DPS)
    with mpmath.workdps(DPS + 20):
        A, B, c = mpmath.mpf(1) / 4, mpmath.mpf(5) / 8, mpmath.mpf(1)
        g, s = mpmath.gamma, c - A - B
        ref = [g(c) * g(s) / (g(c - A) * g(c - B)), g(c) * g(-s) / (g(A) * g(B))]
        errs = [_rel(C[0][0], ref[0]), _rel(C[1][0], ref[1])]
    assert max(errs) < TOL, errs


def test_delta_one_first_column_is_dlmf_15_8_10():
    C = connection_matrix(*DELTA_ONE, dps=DPS)
    with mpmath.workdps(DPS + 20):
        A, B = mpmath.mpf(1) / 4, mpmath.mpf(7) / 12
        k = mpmath.gamma(A + B) / (mpmath.gamma(A) * mpmath.gamma(B))
        ref = [k * (-2 * mpmath.euler - mpmath.digamma(A) - mpmath.digamma(B)), -2 * k]
        errs = [_rel(C[0][0], ref[0]), _rel(C[1][0], ref[1])]
    assert max(errs) < TOL, errs


def _lam(g) -> mpmath.mpf:
    return mpmath.mpf(1) if g == 1 else 1 - mpmath.mpf(g)


@pytest.mark.parametrize("args", [GAMMA_ONE, DELTA_ONE, BOTH], ids=["gamma1", "delta1", "both"])
def test_the_determinant_is_abels(args):
    C = connection_matrix(*args, dps=DPS)
    eq = HeunEquation.read(*args)
    with mpmath.workdps(DPS + 20):
        a = eq.a.mp()
        eps = eq.epsilon.mp()
        ref = -_lam(eq.gamma.mp()) / _lam(eq.delta.mp()) * ((a - 1) / a) ** (-eps)
        det = C[0][0] * C[1][1] - C[0][1] * C[1][0]
        err = _rel(det, ref)
    # det is a difference of two products of entries: its error is up to their sizes over |det|
    scale = (abs(C[0][0] * C[1][1]) + abs(C[0][1] * C[1][0])) / abs(ref)
    assert err < 3 * TOL * scale, (mpmath.nstr(err, 3), mpmath.nstr(scale, 3))


def _pars(e):
    return tuple(str(getattr(e, k)) for k in ("a", "q", "alpha", "beta", "gamma", "delta"))


@pytest.mark.parametrize(
    ("args", "z"),
    [(BOTH, "0.25"), (BOTH, "0.8"), (COMPLEX, "0.3"), (COMPLEX, "0.6+0.1j"), (GAMMA_ONE, "0.7")],
)
def test_relation_holds_away_from_the_matching_point(args, z):
    C = connection_matrix(*args, dps=DPS)
    e1, _ = local_basis_at_one(HeunEquation.read(*args))
    zeta = Exact(1) - exact_complex(z, "z")  # 1 - z exactly
    ys = [heung(*args, z, dps=DPS), second_solution(*args, z, dps=DPS)]
    us = [heung(*_pars(e1), zeta, dps=DPS), second_solution(*_pars(e1), zeta, dps=DPS)]
    with mpmath.workdps(DPS + 10):
        for j in range(2):
            d = ys[j] - (C[0][j] * us[0] + C[1][j] * us[1])
            size = abs(C[0][j] * us[0]) + abs(C[1][j] * us[1]) + abs(ys[j])
            assert abs(d) < mpmath.mpf(10) ** (3 - DPS) * size, (j, mpmath.nstr(d, 3))


def test_a_wrong_logarithm_is_caught(monkeypatch):
    """Drop the log term of y2 (κ → 0): the relation at another point no longer holds."""
    from heundisk.heun import local

    real = local._log_state

    def no_log(eq, x, bits):
        y, y1 = real(eq, x, bits)
        h, h1 = local.maclaurin_values(eq, [x.ball()], bits, eq.balls())[0]
        return y - h * x.ball().log(), y1 - h1 * x.ball().log() - h / x.ball()

    monkeypatch.setattr(local, "_log_state", no_log)
    C = connection_matrix(*BOTH, dps=15)
    monkeypatch.undo()
    good = connection_matrix(*BOTH, dps=15)
    assert abs(C[0][1] - good[0][1]) > 1e-6 * abs(good[0][1]), (C, good)


def test_the_disk_instance_has_a_matrix():
    # Eq. (24) as Heun's equation has gamma_H = 3 at s = 0 (heundisk.heun.disk): a log case
    from heundisk.heun.disk import disk_heun_parameters

    p = disk_heun_parameters("10/3", "1/2", 40)
    with mpmath.workdps(40):
        args = [mpmath.nstr(p[k], 40).strip("()").replace(" ", "") for k in
                ("a", "q", "alpha", "beta", "gamma", "delta")]  # fmt: skip
    C = connection_matrix(*args, dps=15)
    e1, _ = local_basis_at_one(HeunEquation.read(*args))
    ys = [heung(*args, "0.3", dps=15), second_solution(*args, "0.3", dps=15)]
    us = [heung(*_pars(e1), "0.7", dps=15), second_solution(*_pars(e1), "0.7", dps=15)]
    with mpmath.workdps(30):
        for j in range(2):
            d = ys[j] - (C[0][j] * us[0] + C[1][j] * us[1])
            assert abs(d) < 1e-12 * (abs(ys[j]) + abs(C[0][j] * us[0]) + abs(C[1][j] * us[1]))
