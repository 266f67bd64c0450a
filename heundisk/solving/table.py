r"""The results of :func:`heundisk.solve`: :class:`Table` and :class:`Float64Table`.

A :class:`Table` holds the midpoints of the balls at the working precision and, formed from the
balls on first access, bounds of their errors (:class:`_ErrorBounds`); a :class:`Float64Table`
holds the numpy arrays of the float64 path.
"""

from __future__ import annotations

import math
from collections.abc import MutableMapping
from dataclasses import dataclass, field
from typing import TYPE_CHECKING, Any

import flint
import mpmath
from mpmath.libmp import dps_to_prec, from_man_exp

from ..core.balls import mid_and_error
from ..core.numbers import decimal_string
from ..errors import ParameterError
from ..parameters import Disk
from ..results import Rows, rows_text, units_description
from ..state import InitialState
from ..tilt import format_tilt
from ..units import Units

if TYPE_CHECKING:  # numpy only for annotations: the ball path never imports it
    import numpy as np

    from ..methods import Method

__all__ = ["COLUMNS", "Float64Table", "Table", "column_unit"]

COLUMNS = ("b", "db_dtheta", "v0")


def _solution_text(solution: object) -> object:
    if isinstance(solution, InitialState):
        return solution.describe()
    return solution


class _SolveResult(Rows):
    """What :class:`Table` and :class:`Float64Table` share: the columns and provenance."""

    column_names = ("theta", *COLUMNS)

    def provenance(self) -> dict[str, object]:
        """Disk, solution, method, dps, guarantee and units: ``DataFrame.attrs``."""
        t: Any = self
        return {
            "disk": t.disk.describe(),
            "solution": _solution_text(t.solution),
            "method": t.method,
            "dps": t.dps,
            "guarantee": t.guarantee,
            "units": units_description(getattr(t, "units", None)),
        }

    def _header(self) -> str:
        t: Any = self
        sol = _solution_text(t.solution)
        disk = t.disk.name or t.disk
        return (
            f"{type(self).__name__}(disk={disk!r}, solution={sol!r}, method={t.method!r}, "
            f"dps={t.dps}, guarantee={t.guarantee!r}, {rows_text(len(self))})"
        )


@dataclass(repr=False)
class Table(_SolveResult):
    """Values of one solution on a grid of tilts, each correct to ``dps`` significant digits.

    The lists hold the midpoints of the balls at the working precision (``dps`` plus guard
    digits); :meth:`rows` rounds them once to ``dps`` digits. ``errors`` holds, per column, an
    upper bound of the absolute error of each midpoint, worth what ``guarantee`` says; a table made
    by :func:`solve` forms it from its balls on first access (a mapping like a dict).

    A result of the protocol of :mod:`heundisk.results`: ``len(t)`` rows, the named columns
    ``t.theta``, ``t.b``, ``t.db_dtheta``, ``t.v0`` (lists of mpf), rows by iteration,
    :meth:`to_numpy`, :meth:`to_pandas`, and ``np.asarray(t)`` the float64 array.

    Examples
    --------
    >>> from heundisk import Disk, solve
    >>> t = solve(Disk.euler_toy(), ["1.2", "pi/2"], dps=12)
    >>> len(t), t.to_numpy().shape
    (2, (2, 4))
    >>> t  # doctest: +NORMALIZE_WHITESPACE
    Table(disk='euler-toy', solution='regular', method='heun', dps=12, guarantee='proven', 2 rows)
      theta          b              db_dtheta      v0
      1.2            1.95276231124  2.0867751133   1.29915596611
      1.57079632679  3.10661940066  4.49988207467  2.7617832698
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
    guarantee: str = "estimated"
    errors: MutableMapping[str, list[mpmath.mpf]] = field(default_factory=dict)
    units: Units = field(default_factory=Units)
    """The units of the state and of the values (:func:`column_unit` names each column's)."""

    def unit(self, column: str) -> str:
        """The unit of `column`: see :func:`column_unit`."""
        return column_unit(self.solution, self.units, column)

    def _row_text(self, i: int) -> tuple[str, ...]:
        n, planar = self.dps, self.disk.e == 0
        s = decimal_string
        return (
            format_tilt(self.theta[i], n, planar),
            s(self.b[i], n),
            s(self.db_dtheta[i], n),
            s(self.v0[i], n),
        )

    def rows(self) -> list[tuple[str, str, str, str]]:
        """The table as strings rounded to ``dps`` significant digits."""
        s = decimal_string  # = mpmath.nstr

        n, planar = self.dps, self.disk.e == 0
        return [
            (format_tilt(t, n, planar), s(b, n), s(d, n), s(v, n))
            for t, b, d, v in zip(self.theta, self.b, self.db_dtheta, self.v0, strict=True)
        ]

    def error_bounds(self) -> list[tuple[str, str, str]]:
        """Upper bounds of the absolute errors of the printed b, db/dθ, v0 (of :meth:`rows`).

        Each is the ball's radius plus the final rounding to ``dps`` digits, rounded up to three
        digits; ``"0.0"`` for a value that is exact. Rigorous when ``guarantee`` is
        ``"proven"``, otherwise of the kind it names.
        """
        out = []
        for i in range(len(self.theta)):
            cells = []
            for col in COLUMNS:
                mid, rad = getattr(self, col)[i], self.errors[col][i]
                cells.append(_printed_error(mid, rad, self.dps))
            out.append((cells[0], cells[1], cells[2]))
        return out

    def extend(self, other: Table) -> None:
        """Append the rows of `other` (same disk, solution, method and dps)."""
        for col in ("theta", *COLUMNS):
            getattr(self, col).extend(getattr(other, col))
        for col in COLUMNS:
            self.errors[col].extend(other.errors[col])


def _printed_error(mid: mpmath.mpf, rad: mpmath.mpf, dps: int) -> str:
    printed = mpmath.nstr(mid, dps)
    bits = max(int(mid._mpf_[3]), int(rad._mpf_[3]), math.ceil(dps * math.log2(10)))
    with mpmath.workprec(bits + 64):  # every bit of the midpoint and of the printed value
        total = rad + abs(mpmath.mpf(printed) - mid)
        if total == 0:
            return "0.0"
        # three digits, rounded up (nstr rounds to nearest)
        return mpmath.nstr(total * (1 + mpmath.mpf(10) ** -2), 3)


@dataclass(frozen=True, eq=False, repr=False)
class Float64Table(_SolveResult):
    """b, db/dθ and v0 of one solution in float64, as numpy arrays of the shape of ``theta``.

    What :func:`heundisk.solve` returns with ``dps=None`` (the ``float64`` method of
    :data:`heundisk.methods.REGISTRY`, which evaluates the heun method's series in float64);
    ``guarantee`` is that method's, ``"estimated"``.

    Examples
    --------
    >>> import numpy as np
    >>> from heundisk import solve
    >>> t = solve(Disk.euler_toy(), np.linspace(0.1, np.pi / 2, 5), dps=None)
    >>> t.b.dtype, t.b.shape, len(t), t.guarantee
    (dtype('float64'), (5,), 5, 'estimated')

    The result protocol of :mod:`heundisk.results`: rows by iteration (ravelled),
    ``to_numpy()`` of shape ``(len(t), 4)``, ``to_numpy(dtype=object)`` the exact binary values
    as mpf, :meth:`to_pandas`.

    >>> t.to_numpy().shape, t.to_pandas().attrs["method"]
    ((5, 4), 'heun')
    """

    disk: Disk
    solution: object
    theta: np.ndarray
    b: np.ndarray
    db_dtheta: np.ndarray
    v0: np.ndarray
    method: str = "heun"
    dps: None = None
    guarantee: str = "estimated"
    units: Units = field(default_factory=Units)

    def unit(self, column: str) -> str:
        """The unit of `column`: see :func:`column_unit`."""
        return column_unit(self.solution, self.units, column)

    def __len__(self) -> int:
        return int(self.theta.size)

    def _column(self, name: str) -> list:
        return getattr(self, name).ravel().tolist()

    def _row_text(self, i: int) -> tuple[str, ...]:
        return tuple(repr(float(self._column(c)[i])) for c in self.column_names)

    def rows(self) -> list[tuple[str, str, str, str]]:
        """The table as strings, each float with 17 significant digits (it reads back exactly)."""
        cols = (self.theta, self.b, self.db_dtheta, self.v0)
        return [
            tuple(format(float(x), ".17g") for x in r)  # type: ignore[misc]
            for r in zip(*(c.ravel() for c in cols), strict=True)
        ]


class _ErrorBounds(MutableMapping):
    """:attr:`Table.errors`, formed from the balls on first access.

    A table that is only printed (the command line without ``--errors``) never pays for its
    error bounds; one that is asked gets the same numbers as if they had been formed at once.
    """

    def __init__(self, balls: list, precs: list[int]):
        self._pending: tuple | None = (balls, precs)
        self._data: dict[str, list] = {}

    def _formed(self) -> dict[str, list]:
        if self._pending is not None:
            balls, precs = self._pending
            self._pending = None
            rows = [
                [mid_and_error(z, p)[1] for z in row] for row, p in zip(balls, precs, strict=True)
            ]
            self._data = {col: [r[j] for r in rows] for j, col in enumerate(COLUMNS)}
        return self._data

    def __getitem__(self, key: str) -> list:
        return self._formed()[key]

    def __setitem__(self, key: str, value: list) -> None:
        self._formed()[key] = value

    def __delitem__(self, key: str) -> None:
        del self._formed()[key]

    def __iter__(self):
        return iter(self._formed())

    def __len__(self) -> int:
        return len(self._formed())

    def __repr__(self) -> str:
        return repr(self._formed())

    def __reduce__(self):
        # the pending flint balls cannot be pickled or deep-copied: a copy is the plain dict
        # (pickle, copy.deepcopy and dataclasses.asdict of a Table work as with a dict)
        return (dict, (dict(self._formed()),))


def column_unit(solution: object, units: Units, column: str) -> str:
    """The unit of a column of a table of `solution` in `units`.

    ``theta`` is in rad. The basis solutions b1, b2 (``"regular"``, ``"log"``) are
    dimensionless, in every system: their b, db/dθ and v0 columns have the unit ``"1"``. A
    particular solution's b, db/dθ (per radian) and v0 are rates, in the rate unit of `units`
    (rad/s in SI; :mod:`heundisk.units` says why no factor is applied).

    Examples
    --------
    >>> from heundisk import InitialState
    >>> si = Units.si(radius="0.0381")
    >>> column_unit("regular", si, "b"), column_unit(InitialState(1, 1, 1), si, "v0")
    ('1', 'rad/s')
    """
    if column == "theta":
        return "rad"
    if column not in COLUMNS:
        raise ParameterError("column", repr(column), "one of theta, " + ", ".join(COLUMNS))
    return "1" if isinstance(solution, str) else units.unit("rate")


def make_table(
    disk: Disk, solution, m: Method, dps: int, done: list, units: Units | None = None
) -> Table:
    make = mpmath.mp.make_mpf
    cols: dict[str, list] = {c: [] for c in ("theta", *COLUMNS)}
    b, db, v0 = cols["b"], cols["db_dtheta"], cols["v0"]
    precs = []
    for theta, balls, work in done:
        # kept at the working precision: rows() rounds once for printing, and comparisons
        # between methods must not be spoilt by that rounding
        prec = dps_to_prec(work)
        precs.append(prec)
        cols["theta"].append(theta)
        for col, z in zip((b, db, v0), balls, strict=True):
            man, exp = z.mid().man_exp()
            col.append(make(from_man_exp(int(man), int(exp), prec, "n")))
    versions = {"mpmath": mpmath.__version__, "python-flint": flint.__version__}
    versions["method"] = m.backend
    if m.integrates_state:
        versions["integrator"] = m.backend  # the key of round one, kept for scripts
    return Table(
        disk,
        solution,
        m.name,
        dps,
        cols["theta"],
        b,
        db,
        v0,
        backends=versions,
        guarantee=m.guarantee,
        errors=_ErrorBounds([balls for _t, balls, _w in done], precs),
        units=units or Units(),
    )
