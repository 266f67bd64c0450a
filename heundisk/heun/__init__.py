r"""The general (local) Heun function Hℓ(a, q; α, β, γ, δ; z), certified, at any precision.

Modules: :mod:`.equation` (the equation, exact parameters), :mod:`.series` (Maclaurin series,
DLMF 31.3.3, with a proven tail), :mod:`.continuation` (certified Taylor steps along paths),
:mod:`.function` (:func:`heung`, :func:`heung_path`), :mod:`.local` (the second local solution
at 0), :mod:`.fast` (float64 values with proven error bounds), :mod:`.connection` (the
connection matrix between the bases at 0 and 1), :mod:`.disk` (the disk's Eq. (24) as a Heun
equation).

Examples
--------
>>> import mpmath
>>> heung(2, 0, 0, 1, 1, 1, "0.5")
mpf('1.0')
"""

from __future__ import annotations

from .connection import connection_matrix
from .fast import heung_float64
from .function import heung, heung_path
from .local import second_solution, second_solution_path

__all__ = [
    "connection_matrix",
    "heung",
    "heung_float64",
    "heung_path",
    "second_solution",
    "second_solution_path",
]
