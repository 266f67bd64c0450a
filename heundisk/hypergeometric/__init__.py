"""The Riemann–Papperitz form (22)–(23) of Eq. (21): Gauss 2F1 solutions and their connection.

Modules: :mod:`.exponents` (Riemann scheme, continuous branch), :mod:`.solutions` (2F1 solutions
on the line Re z = 1/2, real basis), :mod:`.connection` (Frobenius b1, b2 in closed form),
:mod:`.flint_backend` (the same in rigorous Arb balls), :mod:`.checked` (b1 at many tilts by
mpmath's hyp2f1 region by region, and the flint balls that check it).

Checked against the printed text (re-derived with sympy in ``tests/test_hypergeometric_exponents``):
(22) is right as printed (sign and factor 4 of the b-coefficient included); (23) is (22) times
z²(z−1)², with the printed exponents and c1 c2 = 0; A, B, C are as printed, the "x" of
2F1(a, b; c; x) is z. The one defect is the branch: the printed principal roots give b1 = a1 for the
planar disk (radicand on the cut) instead of b1 = conj(a1), which every thick disk has; see
:mod:`.exponents`.
"""

from .connection import (
    connection_matrix,
    evaluate,
    frobenius_via_basis,
    log_coefficient,
    log_connection,
    log_solution,
    regular_solution,
)
from .exponents import Exponents, exponents, hypergeometric_parameters, infinity_parameters
from .flint_backend import Certificate, certified_digits
from .solutions import complex_solutions, real_basis, wronskian

__all__ = [
    "Certificate",
    "Exponents",
    "certified_digits",
    "complex_solutions",
    "connection_matrix",
    "evaluate",
    "exponents",
    "frobenius_via_basis",
    "hypergeometric_parameters",
    "infinity_parameters",
    "log_coefficient",
    "log_connection",
    "log_solution",
    "real_basis",
    "regular_solution",
    "wronskian",
]
