r"""Check of the Frobenius coefficients printed in the paper's erratum section (after Eq. 24).

The paper prints b1 through u³ and the non-logarithmic part of b2 from u⁻² to u², in the
normalisation :math:`b_2 = C a_0 b_1 \ln u + \frac{C a_0}{2(\gamma-2-\delta^2)} u^{-2} + \dots
+ c_2 + \dots`, with a free constant :math:`c_2` (a multiple of b1). Mapped to ours
(:math:`d_0 = 1` means :math:`C a_0 = 2(\gamma - 2 - \delta^2)`; :math:`c_2 = 0` is our
:math:`d_2 = 0`), every printed term agrees with the recurrence of :mod:`.recurrence`
symbolically in γ and δ. For the registry of the paper's equations.
"""

from __future__ import annotations

__all__ = ["check_printed_coefficients"]


def check_printed_coefficients() -> dict[str, bool]:
    """Whether each printed group of coefficients equals the recurrence's (sympy, exact in γ, δ).

    Examples
    --------
    >>> check_printed_coefficients()
    {'b1 through u^3': True, 'b2 u^-2..u^2 (C a0 = 2(γ-2-δ²), c2 = 0)': True, 'C = 2(γ-2-δ²)': True}
    """
    import sympy as sp

    from .recurrence import log_series, regular_series

    g, d = sp.symbols("gamma delta")
    K = g - 2 - d**2
    b1 = [1, 2 * d / 3, g / 2 + d**2 / 6, -2 * d / 9 + sp.Rational(11, 45) * g * d + d**3 / 45]
    Ca0 = 2 * K
    b2 = [
        Ca0 / (2 * K),
        -Ca0 * d / K,
        0,
        -Ca0 * d * (20 * g - 19 - 8 * d**2) / (9 * K),
        -sp.Rational(3, 8) * Ca0 * (g + d**2 / 3)
        - Ca0 * (9 - 14 * d**2 + 10 * d**2 * g - 4 * d**4) / (18 * K),
    ]
    c = regular_series(g, d, 5, sp.Integer(1))
    C, dd = log_series(g, d, 5, c, sp.Integer(1))

    def same(xs: list, ys: list) -> bool:
        return all(sp.simplify(x - y) == 0 for x, y in zip(xs, ys, strict=False))

    return {
        "b1 through u^3": same(c[:4], b1),
        "b2 u^-2..u^2 (C a0 = 2(γ-2-δ²), c2 = 0)": same(dd, b2),
        "C = 2(γ-2-δ²)": sp.simplify(C - 2 * K) == 0,
    }
