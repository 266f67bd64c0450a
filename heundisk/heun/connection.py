r"""The connection matrix between the Frobenius bases of Heun's equation at z = 0 and z = 1.

At 0: :math:`y_1 = H\ell(a, q; \alpha, \beta, \gamma, \delta; z)` and y2 the second local
solution of :mod:`.local` — for γ ∉ ℤ, :math:`y_2 = z^{1-\gamma} H\ell(a,
(a\delta+\epsilon)(1-\gamma) + q; \alpha+1-\gamma, \beta+1-\gamma, 2-\gamma, \delta; z)`;
for γ = n + 1 = 1, 2, … the logarithmic solution :math:`\kappa H\ell \log z + z^{-n}(1 +
\dots)` normalised there (:func:`~heundisk.heun.local.second_solution`). At 1, by the
automorphism z → 1 − z of Heun's equation (0 ↔ 1, a → 1 − a, γ ↔ δ, ε and αβ unchanged,
q → αβ − q), u1 and u2 are the same two solutions of the transformed equation in 1 − z; for
δ ∉ ℤ:

.. math::

    u_1 = H\ell(1-a, \alpha\beta - q; \alpha, \beta, \delta, \gamma; 1-z), \qquad
    u_2 = (1-z)^{1-\delta}\, H\ell\big(1-a, ((1-a)\gamma + \epsilon)(1-\delta) + \alpha\beta - q;
        \alpha+1-\delta, \beta+1-\delta, 2-\delta, \gamma; 1-z\big),

with principal powers, and for δ = 1, 2, … u2 is the logarithmic solution in Log(1 − z). The
disk's Eq. (24) is such a case: γ_H = 3 (:mod:`.disk`). On the segment (0, 1) all four are
analytic (a ∉ (0, 1)), and
:math:`y_j = C_{1j} u_1 + C_{2j} u_2`. :func:`connection_matrix` solves, at z0 = 1/2, the
2 × 2 system with the values and derivatives of the u's (Cramer's rule, in balls): every entry
is proven to the requested digits, as in :func:`~heundisk.heun.function.heung`.

For the instance of DLMF 31.7.1 the first column is Gauss's connection of 2F1 at 1 (DLMF
15.8.4), which the tests use as reference; the matrix also gives eigenvalue conditions (a
solution regular at both 0 and 1 has :math:`C_{21} = 0`).
"""

from __future__ import annotations

from fractions import Fraction
from typing import Any

import mpmath
from flint import acb

from ..core.balls import bits_for, working_precision
from ..core.numbers import check_dps
from ..errors import ParameterError, PrecisionLossError
from .continuation import Continuation
from .equation import Exact, HeunEquation
from .function import _certified, _to_mp
from .local import second_solution_parameters, second_solution_state

__all__ = ["connection_matrix", "local_basis_at_one"]

_ONE = Exact(Fraction(1))


def local_basis_at_one(eq: HeunEquation) -> tuple[HeunEquation, HeunEquation]:
    """The Heun equations of u1 and of the Hℓ in u2 (module docstring), exactly.

    Examples
    --------
    >>> eq = HeunEquation.read(2, "3/4", "1/2", "3/2", "1/3", "7/3")
    >>> e1, e2 = local_basis_at_one(eq)
    >>> e1.a.re, e1.q.re, e1.gamma.re, e1.delta.re
    (Fraction(-1, 1), Fraction(0, 1), Fraction(7, 3), Fraction(1, 3))
    """
    ab = eq.alpha * eq.beta
    e1 = HeunEquation(
        a=_ONE - eq.a, q=ab - eq.q, alpha=eq.alpha, beta=eq.beta, gamma=eq.delta, delta=eq.gamma
    )
    return e1, second_solution_parameters(e1)


def connection_matrix(
    a: object,
    q: object,
    alpha: object,
    beta: object,
    gamma: object,
    delta: object,
    *,
    dps: int = 15,
) -> list[list[Any]]:
    r"""C with y_j = C[0][j] u_1 + C[1][j] u_2 (module docstring); γ, δ ∉ {0, −1, −2, …}.

    γ = 1, 2, … (δ = 1, 2, …) take the logarithmic second solution at 0 (at 1). At γ = 0,
    −1, … Hℓ does not exist (DLMF 31.3.1), nor u1 at δ = 0, −1, …: refused.

    Returns
    -------
    list of two lists of two mpmath numbers, all digits proven.

    Examples
    --------
    For DLMF 31.7.1's instance, C[0][0] is Gauss's Γ(c)Γ(c−a−b)/(Γ(c−a)Γ(c−b)) for
    2F1(1/4, 3/4; 1/3; ·):

    >>> C = connection_matrix(2, "3/4", "1/2", "3/2", "1/3", "7/3", dps=20)
    >>> with mpmath.workdps(30):
    ...     a, b, c = mpmath.mpf(1) / 4, mpmath.mpf(3) / 4, mpmath.mpf(1) / 3
    ...     g = mpmath.gamma
    ...     ref = g(c) * g(c - a - b) / (g(c - a) * g(c - b))
    ...     abs(C[0][0] - ref) < 1e-19 * abs(ref)
    True

    The logarithmic case γ = 1 (2F1(1/4, 5/8; 1; z(2 − z)), a logarithm in y2 at 0): the first
    column is still Gauss's.

    >>> C = connection_matrix(2, "5/8", "1/2", "5/4", 1, "3/4", dps=20)
    >>> with mpmath.workdps(30):
    ...     a, b, c = mpmath.mpf(1) / 4, mpmath.mpf(5) / 8, mpmath.mpf(1)
    ...     ref = g(c) * g(c - a - b) / (g(c - a) * g(c - b))
    ...     abs(C[0][0] - ref) < 1e-19 * abs(ref)
    True
    """
    dps = check_dps(dps)
    eq = HeunEquation.read(a, q, alpha, beta, gamma, delta)
    if eq.a.im == 0 and 0 < eq.a.re < 1:
        raise ParameterError("a", str(eq.a), "a point off the segment (0, 1)")
    e1, _ = local_basis_at_one(eq)
    if e1.gamma.im == 0 and e1.gamma.re.denominator == 1 and e1.gamma.re <= 0:
        raise ParameterError("delta", str(eq.delta), "not 0, -1, -2, ...")
    half = Exact(Fraction(1, 2))
    bits = bits_for(dps) + 24
    for _ in range(5):
        with working_precision(bits + 16):
            y = [Continuation(eq, bits).principal(half), second_solution_state(eq, half, bits)]
            # u(z) = U(1 - z): u'(z) = -U'(1 - z); here 1 - z0 = z0 = 1/2
            k1, k1p = Continuation(e1, bits).principal(half)
            k2, k2p = second_solution_state(e1, half, bits)
            u1, u1p = k1, -k1p
            u2, u2p = k2, -k2p
            det = u1 * u2p - u2 * u1p
            C = [[acb(0), acb(0)], [acb(0), acb(0)]]
            for j, (v, vp) in enumerate(y):
                C[0][j] = (v * u2p - u2 * vp) / det
                C[1][j] = (u1 * vp - v * u1p) / det
            real = eq.is_real
            if real:
                C = [[acb(x.real) for x in row] for row in C]
            if all(_certified(x, dps, real) for row in C for x in row):
                with mpmath.workdps(dps):
                    return [[_to_mp(x, dps, real) for x in row] for row in C]
        bits = int(bits * 1.6) + 64
    raise PrecisionLossError(f"the connection matrix could not be certified to {dps} digits")
