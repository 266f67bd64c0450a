"""Cross-validation of the three methods, and the numbers of digits in which values agree."""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from dataclasses import dataclass, field

import mpmath

from .errors import DisagreementError, ParameterError
from .methods import MethodName
from .output import render
from .parameters import Disk
from .solving.front import METHODS, solve
from .solving.table import Table
from .state import InitialState
from .tilt import format_tilt

__all__ = ["MethodsReport", "agreeing_digits", "agreement", "check_methods", "compare_methods"]


def agreeing_digits(values: Sequence[mpmath.mpf], cap: int) -> int:
    """Number of significant digits in which all `values` agree, at most `cap`.

    The spread ``max|v_i - v_j|`` is measured relative to ``max|v_i|``; equal values (zeros
    included) agree in `cap` digits.

    Parameters
    ----------
    values : sequence of mpmath.mpf
        The same quantity from different methods.
    cap : int
        The largest count reported (the requested precision).

    Returns
    -------
    int

    Examples
    --------
    >>> agreeing_digits([mpmath.mpf("1.2345"), mpmath.mpf("1.2346")], 10)
    4
    >>> agreeing_digits([mpmath.mpf(2), mpmath.mpf(2)], 10)
    10
    """
    with mpmath.workdps(cap + 20):
        scale = max(abs(v) for v in values)
        spread = max(values) - min(values)
        if spread == 0:
            return cap
        if scale == 0:
            return 0
        digits = int(mpmath.floor(-mpmath.log10(spread / scale)))
    return max(0, min(cap, digits))


def agreement(
    tables: Mapping[str, Table] | Sequence[Table],
    cap: int,
    columns: Sequence[str] = ("b", "db_dtheta", "v0"),
) -> list[int]:
    """Per tilt, the digits in which every table agrees, least over `columns`, at most `cap`.

    The one comparison of methods in digits: the command line (``table --method all``,
    ``verify methods``) and :func:`compare_methods` use it. The planar figure of
    :mod:`heundisk.plots` (its panel (d)) does not: it plots the relative difference
    |b − b_heun|/|b_heun| of each method itself, a continuous measure rather than digits.

    Parameters
    ----------
    tables : mapping or sequence of Table
        Tables of one solution on one grid, by different methods.
    cap : int
        The largest count reported (the requested digits; more to see guard digits agree).
    columns : sequence of str
        Which values to compare.

    Returns
    -------
    list of int

    Examples
    --------
    >>> a = solve(Disk.thin(), ["pi/6"], method="heun", dps=20)
    >>> b = solve(Disk.thin(), ["pi/6"], method="hypergeometric", dps=20)
    >>> agreement({"heun": a, "hypergeometric": b}, 20)
    [20]
    """
    group = list(tables.values()) if isinstance(tables, Mapping) else list(tables)
    if len(group) < 2:
        raise ParameterError("tables", f"{len(group)} table(s)", "at least two tables")
    n = len(group[0].theta)
    if any(len(t.theta) != n for t in group):
        sizes = sorted({len(t.theta) for t in group})
        raise ParameterError("tables", f"grids of {sizes} points", "tables on one grid")
    return [
        min(agreeing_digits([getattr(t, col)[i] for t in group], cap) for col in columns)
        for i in range(n)
    ]


@dataclass
class MethodsReport:
    """Agreement of the methods on a grid: per point and overall digits for b, db/dθ and v0."""

    disk: Disk
    solution: str | InitialState
    dps: int
    methods: tuple[str, ...]
    theta: list[mpmath.mpf]
    digits: list[int]  # per point: the least agreement over b, db/dθ, v0
    tables: dict[str, Table] = field(repr=False)

    @property
    def min_digits(self) -> int:
        """The worst agreement over the grid."""
        return min(self.digits)

    @property
    def ok(self) -> bool:
        """True when every point agrees to the requested digits."""
        return self.min_digits >= self.dps

    def render(self, fmt: str = "markdown") -> str:
        """The per-point table (theta, b of each method, digits) as csv, json or markdown."""
        n = self.dps
        columns = ["theta", *(f"b_{m}" for m in self.methods), "digits"]
        rows = [
            [
                format_tilt(t, n, self.disk.e == 0),
                *(mpmath.nstr(self.tables[m].b[i], n) for m in self.methods),
                str(self.digits[i]),
            ]
            for i, t in enumerate(self.theta)
        ]
        from . import __version__

        sol = self.solution
        meta = {
            "version": __version__,
            "disk": self.disk.describe(),
            "solution": sol if isinstance(sol, str) else {"initial_state": sol.describe()},
            "methods": list(self.methods),
            "dps": n,
            "backends": {
                **self.tables[self.methods[0]].backends,
                "methods": {m: self.tables[m].backends.get("method") for m in self.methods},
            },
            "min_digits": self.min_digits,
            "ok": self.ok,
        }
        return render(columns, rows, fmt, meta)


def compare_methods(
    disk: Disk,
    thetas: Sequence[object],
    *,
    solution: str | InitialState = "regular",
    dps: int = 16,
    methods: Sequence[MethodName] = METHODS,
) -> MethodsReport:
    """Evaluate a solution by every method and count the digits in which they agree.

    Parameters
    ----------
    disk : Disk
    thetas : sequence
        Tilts in the disk's domain: (0, π/2], or (0, π) for a planar disk.
    solution : {"regular", "log"} or InitialState
    dps : int
        Requested digits; agreement is capped there.
    methods : sequence of str
        At least two of :data:`heundisk.solving.front.METHODS`.

    Returns
    -------
    MethodsReport

    Examples
    --------
    >>> r = compare_methods(Disk.thin(), ["pi/6", "pi/2"], dps=20,
    ...                     methods=("heun", "hypergeometric"))
    >>> r.ok, r.min_digits
    (True, 20)
    """
    tables: dict[str, Table] = {
        m: solve(disk, thetas, solution=solution, method=m, dps=dps) for m in methods
    }
    first = tables[methods[0]]
    digits = agreement(tables, dps)
    return MethodsReport(disk, solution, dps, tuple(methods), first.theta, digits, tables)


def check_methods(disk: Disk, thetas: Sequence[object], **kwargs) -> MethodsReport:
    """Like :func:`compare_methods`, but raise :class:`DisagreementError` when they disagree."""
    report = compare_methods(disk, thetas, **kwargs)
    if not report.ok:
        worst = report.digits.index(report.min_digits)
        raise DisagreementError(
            f"methods {', '.join(report.methods)} agree to only {report.min_digits} digits at "
            f"theta = {mpmath.nstr(report.theta[worst], 15)} (requested {report.dps})"
        )
    return report
