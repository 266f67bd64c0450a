"""One front end for the three methods: b(θ), db/dθ and v0(θ) of a chosen solution.

A *solution* is the regular Frobenius solution ``"regular"`` (b1), the logarithmic one ``"log"``
(b2), or the particular solution of a physical state, :class:`InitialState`. A *method* is one of
:data:`METHODS`:

``"heun"``
    Frobenius series of the Heun form (24) with analytic continuation (:mod:`heundisk.frobenius`).
``"hypergeometric"``
    Gauss 2F1 through the Riemann form (23) (:mod:`heundisk.hypergeometric`).
``"ode"``
    Direct integration of the first-order system (17)–(18) in θ (:mod:`heundisk.integrate`).

For the special-function methods a physical state is turned into ``b = p b1 + q b2`` by matching
``b(θ0) = b0`` and ``db/dθ(θ0)`` from the v0-relation; the integrator starts from the state
itself. The spin ``v0`` is linear in ``(b, db/dθ)`` (the system (17)–(18) is linear), so its
condition number is known and the working precision is raised until ``v0`` too has every digit.
"""

from __future__ import annotations

from collections.abc import Callable, Sequence
from dataclasses import dataclass, field
from fractions import Fraction

import mpmath

from ._numbers import check_dps, parse_theta, to_fraction
from .errors import ParameterError
from .parameters import Disk

__all__ = ["GUARD_DIGITS", "METHODS", "SOLUTIONS", "InitialState", "Table", "solve"]

METHODS = ("heun", "hypergeometric", "ode")
SOLUTIONS = ("regular", "log")
GUARD_DIGITS = 10
_MAX_RETRIES = 3


@dataclass(frozen=True)
class InitialState:
    """A disk's state at one instant: tilt θ0, precession rate b0 = φ̇, spin v0 = ψ̇.

    Rates are in units of sqrt(g/r) (the equation for b(θ) is homogeneous, so any unit works
    for b0 and v0 alike). Values are kept exactly; strings such as ``"pi/3"`` are allowed for θ0.

    Examples
    --------
    >>> InitialState("pi/4", "0.5", "-1.2").b0
    Fraction(1, 2)
    """

    theta0: object
    b0: Fraction
    v0: Fraction

    def __init__(self, theta0: object, b0: object, v0: object):
        parse_theta(theta0, 20, "theta0")  # validate now; re-read at the working precision later
        object.__setattr__(self, "theta0", theta0)
        object.__setattr__(self, "b0", to_fraction(b0, "b0"))
        object.__setattr__(self, "v0", to_fraction(v0, "v0"))

    def describe(self) -> dict[str, str]:
        """The state as strings, for provenance blocks."""
        return {"theta0": str(self.theta0), "b0": str(self.b0), "v0": str(self.v0)}


@dataclass
class Table:
    """Values of one solution on a grid of tilts, each correct to ``dps`` significant digits.

    The lists hold the values at the working precision (``dps`` plus guard digits);
    :meth:`rows` rounds them once to ``dps`` digits.
    """

    disk: Disk
    solution: str | InitialState
    method: str
    dps: int
    theta: list[mpmath.mpf]
    b: list[mpmath.mpf]
    db_dtheta: list[mpmath.mpf]
    v0: list[mpmath.mpf]
    backends: dict[str, str] = field(default_factory=dict)

    def rows(self) -> list[tuple[str, str, str, str]]:
        """The table as strings rounded to ``dps`` significant digits."""
        n = self.dps
        return [
            (mpmath.nstr(t, n), mpmath.nstr(b, n), mpmath.nstr(d, n), mpmath.nstr(v, n))
            for t, b, d, v in zip(self.theta, self.b, self.db_dtheta, self.v0, strict=True)
        ]


def _mpf(q: Fraction) -> mpmath.mpf:
    return mpmath.mpf(q.numerator) / q.denominator


def _relation(disk: Disk) -> tuple[Callable, Callable]:
    from .equations import _numeric

    def v0_of(theta, b, db):
        a, bt, e = _mpf(disk.alpha), _mpf(disk.beta), _mpf(disk.e)
        return _numeric.v0_from_db_mp(theta, b, db, a, bt, e)

    def db_of(theta, b, v0):
        a, bt, e = _mpf(disk.alpha), _mpf(disk.beta), _mpf(disk.e)
        return _numeric.db_from_v0_mp(theta, b, v0, a, bt, e)

    return v0_of, db_of


def _basis_method(name: str) -> Callable:
    if name == "heun":
        from .frobenius import evaluate
    else:
        from .hypergeometric import evaluate
    return evaluate


def _evaluate(
    disk: Disk,
    thetas: Sequence[object],
    solution: str | InitialState,
    method: str,
    work: int,
) -> tuple[list, list]:
    """b and db/dθ at every tilt, correct to `work` digits (the methods certify them).

    The tilts go to the methods as given (strings stay strings), so that each reads them at its
    own working precision: π/2 rounded at our precision may exceed π/2 at theirs.
    """
    _, db_of = _relation(disk)
    if method == "ode":
        from . import integrate

        if isinstance(solution, InitialState):
            theta0 = parse_theta(solution.theta0, work, "theta0")
            b0, v00 = _mpf(solution.b0), _mpf(solution.v0)
        else:
            lowest = min(thetas, key=lambda t: parse_theta(t, 20))
            theta0, b0, v00 = integrate.seed(disk, solution, dps=work, down_to=lowest)
        return integrate.evaluate(disk, thetas, theta0, b0, v00, dps=work)

    evaluate = _basis_method(method)
    if isinstance(solution, InitialState):
        theta0 = parse_theta(solution.theta0, work, "theta0")
        b0, v00 = _mpf(solution.b0), _mpf(solution.v0)
        db0 = db_of(theta0, b0, v00)
        ((y1, dy1),) = evaluate(disk, [theta0], 1, 0, dps=work)
        ((y2, dy2),) = evaluate(disk, [theta0], 0, 1, dps=work)
        det = y1 * dy2 - y2 * dy1  # the Wronskian: never zero for an independent pair
        p = (b0 * dy2 - y2 * db0) / det
        q = (y1 * db0 - b0 * dy1) / det
    else:
        p, q = (1, 0) if solution == "regular" else (0, 1)
    values = evaluate(disk, thetas, p, q, dps=work)
    return [v[0] for v in values], [v[1] for v in values]


def solve(
    disk: Disk,
    thetas: Sequence[object],
    *,
    solution: str | InitialState = "regular",
    method: str = "heun",
    dps: int = 16,
) -> Table:
    """Evaluate a solution of Eq. (21) and its spin v0 on a grid of tilts.

    Parameters
    ----------
    disk : Disk
        The disk.
    thetas : sequence of str, number or mpmath.mpf
        Tilts in (0, π/2]; strings may use ``pi``.
    solution : {"regular", "log"} or InitialState
        b1, b2 (normalised as in :mod:`heundisk.frobenius`), or the particular solution through a
        physical state.
    method : {"heun", "hypergeometric", "ode"}
        How to compute it.
    dps : int
        Significant digits wanted in every value.

    Returns
    -------
    Table

    Raises
    ------
    ParameterError
        On an unknown method or solution, or a tilt outside (0, π/2].
    PrecisionLossError
        If a method cannot certify b, db/dθ even at raised working precision.

    Notes
    -----
    v0 = A(θ) b + B(θ) b' cancels near a zero of v0; the working precision is raised until it
    has every digit. Where it still cancels at 2·dps + 60 digits it vanishes to within
    10^-dps of the size of its terms |A b| + |B b'| and is reported as exactly 0 (this is the
    case of a state given with v0 = 0, at θ0).

    Examples
    --------
    >>> t = solve(Disk.euler_toy(), ["pi/4"], dps=20)
    >>> t.rows()[0][0]
    '0.78539816339744830962'
    """
    check_dps(dps)
    if method not in METHODS:
        raise ParameterError("method", repr(method), "one of " + ", ".join(METHODS))
    if not isinstance(solution, InitialState) and solution not in SOLUTIONS:
        raise ParameterError("solution", repr(solution), "'regular', 'log' or an InitialState")
    guard = GUARD_DIGITS
    cap = 2 * dps + 60  # beyond this a v0 that still cancels is a zero of v0, not noise
    attempt = 0
    while True:
        attempt += 1
        work = dps + guard
        grid = [parse_theta(t, work) for t in thetas]
        with mpmath.workdps(work):
            b, db = _evaluate(disk, list(thetas), solution, method, work)
            v0, lost = _spin(disk, grid, b, db)
        worst = max(lost, default=0.0)
        if worst <= guard - 3 or attempt == _MAX_RETRIES or guard >= cap:
            # v0 that lost more digits than we carry is zero to within 10^-(work-3) of the size
            # of its terms, hence to within 10^-dps of them: report it as exactly zero
            v0 = [mpmath.mpf(0) if li > guard - 3 else v for v, li in zip(v0, lost, strict=True)]
            # kept at the working precision: rows() rounds once for printing, and comparisons
            # between methods must not be spoilt by that rounding
            return Table(disk, solution, method, dps, grid, b, db, v0, backends=_backends(method))
        guard = min(cap, int(min(worst, cap)) + GUARD_DIGITS)


def _spin(disk: Disk, grid, b, db) -> tuple[list, list[float]]:
    """v0 at every point, and the digits lost to cancellation at each (inf at an exact zero)."""
    v0_of, _ = _relation(disk)
    v0, lost = [], []
    for theta, bi, dbi in zip(grid, b, db, strict=True):
        A = v0_of(theta, 1, 0)
        B = v0_of(theta, 0, 1)
        v = A * bi + B * dbi
        scale = abs(A * bi) + abs(B * dbi)
        if scale == 0:
            lost.append(0.0)  # b = b' = 0: the trivial solution, v0 = 0 exactly
        elif v == 0:
            lost.append(float("inf"))
        else:
            lost.append(float(mpmath.log10(scale / abs(v))))
        v0.append(v)
    return v0, lost


def _backends(method: str) -> dict[str, str]:
    import flint

    versions = {"mpmath": mpmath.__version__, "python-flint": flint.__version__}
    if method == "ode":
        versions["integrator"] = "heundisk.integrate (Taylor series of (17)-(18))"
    return versions
