"""The connection matrix between the Frobenius bases at 0 and 1 (heundisk.heun.connection).

Reference: for DLMF 31.7.1's instance Hℓ(2, αβ; α, β, γ, α+β−2γ+1; z) = 2F1(A, B; C; w),
w = z(2 − z), A = α/2, B = β/2, the second solution at 0 is
y2 = 2^(C−1) w^(1−C) 2F1(A−C+1, B−C+1; 2−C; w) (normalised as z^(1−γ)(1 + …)), and near z = 1,
1 − w = (1 − z)^2: Gauss's connection (DLMF 15.8.4) gives all four entries in closed form, with
σ = C − A − B:

    C11 = Γ(C)Γ(σ)/(Γ(C−A)Γ(C−B)),          C21 = Γ(C)Γ(−σ)/(Γ(A)Γ(B)),
    C12 = 2^(C−1) Γ(2−C)Γ(σ)/(Γ(1−A)Γ(1−B)), C22 = 2^(C−1) Γ(2−C)Γ(−σ)/(Γ(A−C+1)Γ(B−C+1)).

Tolerance: each entry is proven to dps digits (relative); 4·10^(1−dps) allowed.
"""

from __future__ import annotations

import mpmath
import pytest

from heundisk.errors import ParameterError
from heundisk.heun import connection, heung
from heundisk.heun.connection import connection_matrix, local_basis_at_one
from heundisk.heun.equation import Exact, HeunEquation, exact_complex
from heundisk.heun.local import second_solution

REAL = (2, "3/4", "1/2", "3/2", "1/3", "7/3")


def gauss(dps):
    with mpmath.workdps(dps + 20):
        A, B, C = mpmath.mpf(1) / 4, mpmath.mpf(3) / 4, mpmath.mpf(1) / 3
        g, s = mpmath.gamma, C - A - B
        k = mpmath.mpf(2) ** (C - 1)
        return [
            [g(C) * g(s) / (g(C - A) * g(C - B)), k * g(2 - C) * g(s) / (g(1 - A) * g(1 - B))],
            [g(C) * g(-s) / (g(A) * g(B)), k * g(2 - C) * g(-s) / (g(A - C + 1) * g(B - C + 1))],
        ]


@pytest.mark.parametrize("dps", [20, 60])
def test_against_gauss_connection(dps):
    C = connection_matrix(*REAL, dps=dps)
    ref = gauss(dps)
    for i in range(2):
        for j in range(2):
            err = abs(C[i][j] - ref[i][j]) / abs(ref[i][j])
            assert err < 4 * mpmath.mpf(10) ** (1 - dps), f"C[{i}][{j}]: {mpmath.nstr(err, 3)}"


def test_a_wrong_local_basis_is_caught(monkeypatch):
    """Without the swap γ ↔ δ at z = 1 the basis there is wrong, and so is the matrix."""

    def broken(eq):
        e1 = HeunEquation(
            Exact(1) - eq.a, eq.alpha * eq.beta - eq.q, eq.alpha, eq.beta, eq.gamma, eq.delta
        )
        return e1, connection.second_solution_parameters(e1)

    monkeypatch.setattr(connection, "local_basis_at_one", broken)
    C = connection_matrix(*REAL, dps=20)
    assert abs(C[0][0] - gauss(20)[0][0]) > 1e-6, f"the broken basis went unnoticed: {C}"


COMPLEX = ("0.3+1.1j", "-0.7+0.2j", "2.5", "-1.3+0.4j", "1.7", "0.6-0.3j")


@pytest.mark.parametrize("z", ["0.25", "0.8", "0.6+0.1j"])
def test_relation_holds_away_from_the_matching_point(z):
    """y_j = C_1j u_1 + C_2j u_2 at points other than z0 = 1/2 (complex parameters)."""
    dps = 30
    C = connection_matrix(*COMPLEX, dps=dps)
    eq = HeunEquation.read(*COMPLEX)
    e1, e2 = local_basis_at_one(eq)

    def pars(e):
        return tuple(str(getattr(e, k)) for k in ("a", "q", "alpha", "beta", "gamma", "delta"))

    with mpmath.workdps(dps + 10):
        zx = exact_complex(z, "z")
        x, zeta = zx.mp(), Exact(1) - zx  # 1 - z exactly
        ys = [heung(*COMPLEX, z, dps=dps), second_solution(*COMPLEX, z, dps=dps)]
        u1 = heung(*pars(e1), zeta, dps=dps)
        u2 = mpmath.power(1 - x, 1 - eq.delta.mp()) * heung(*pars(e2), zeta, dps=dps)
        for j in range(2):
            d = ys[j] - (C[0][j] * u1 + C[1][j] * u2)
            assert abs(d) < 1e-27 * abs(ys[j]), f"y{j + 1} at z = {z}: {mpmath.nstr(d, 3)}"


@pytest.mark.parametrize(
    "args, name",
    [
        ((2, 1, 1, 1, 0, "0.5"), "gamma"),  # Hl does not exist (DLMF 31.3.1)
        ((2, 1, 1, 1, "0.5", -2), "delta"),  # nor u1 at 1
        (("0.5", 1, 1, 1, "0.5", "0.5"), "a"),
    ],
)
def test_bad_input(args, name):
    with pytest.raises(ParameterError) as info:
        connection_matrix(*args)
    assert info.value.name == name
