r"""The result protocol: every result of heundisk is a table of named columns.

The results are :class:`~heundisk.Table` and :class:`~heundisk.solving.table.Float64Table`
(:func:`heundisk.solve`), :class:`~heundisk.motion.TimeSeries` and
:class:`~heundisk.motion.MotionSummary` (:class:`heundisk.motion.Motion`),
:class:`~heundisk.steady.SteadyMotions` and :class:`~heundisk.steady.SteadyMotion`
(:mod:`heundisk.steady`), :class:`~heundisk.integrability.Integrals`
(:func:`heundisk.integrals`) and
:class:`~heundisk.integrability.bifurcation.BifurcationData` (its text cells read as numbers).
Each one has

``len(r)``
    The number of rows. A *record* (one steady motion, a motion's summary, the integrals of a
    state) is one row.
``r.column_names``
    The names of its columns, in order (the CSV columns of the command that prints it).
``r.theta``, ``r.b``, ...
    Named columns: a list (numpy array for the float64 table) per column of a table; a record's
    attributes are its values.
``iter(r)``
    A table's rows, each a named tuple of the values of one row (a :class:`SteadyMotion` for the
    steady motions); a record is not iterable.
``r.to_numpy(dtype=float)``
    The numeric columns (all but text, such as a summary's ``kind``) as an array of shape
    ``(len(r), k)``: float64, each value rounded once to the nearest double (a boolean is 1.0 or
    0.0, an undefined value ``nan``, an infinite radius ``inf``); with ``dtype=object``,
    mpmath.mpf values rounded to the result's ``dps`` digits (booleans and None kept).
``r.to_pandas(exact=False)``
    A pandas DataFrame of every column (float64 numbers, booleans, text; with ``exact=True`` the
    numbers as mpmath.mpf at ``dps`` digits), its provenance (disk, method, dps, guarantee,
    units, ...) in ``DataFrame.attrs``. pandas is an optional extra: without it, an ImportError
    that names ``pip install 'heundisk[pandas]'``.
``np.asarray(r)``
    The same as ``r.to_numpy()`` (float64; ``__array__``), never a 0-d object array.
``repr(r)``
    Short, with every number at the digits it carries (``dps``): the input 1.2 shows as 1.2.

Examples
--------
>>> import numpy as np
>>> from heundisk import Disk, solve
>>> t = solve(Disk.thin(), ["pi/6", "pi/2"], dps=20)
>>> len(t), t.column_names
(2, ('theta', 'b', 'db_dtheta', 'v0'))
>>> np.asarray(t).shape, mpmath.nstr(t.to_numpy(dtype=object)[1, 1], 20)
((2, 4), '2.9381291929079847105')
>>> [round(float(row.b), 6) for row in t]
[1.121519, 2.938129]
"""

from __future__ import annotations

import math
from collections import namedtuple
from collections.abc import Iterator, Mapping, Sequence
from typing import Any, ClassVar

import mpmath

from .errors import InternalError, ParameterError

__all__ = ["Record", "Result", "Rows", "format_value", "rows_text", "units_description"]

_DIMENSIONLESS = "dimensionless (r = g = M = 1)"


def format_value(x: object, dps: int | None) -> str:
    """A value as text at the digits it carries: `dps` significant digits for an mpf.

    An mpf of a result is rounded to ``dps`` digits in binary; printed with ``repr`` it shows
    17 or more digits of that binary rounding (``mpf('1.2000000000000455')`` for the input 1.2
    at 12 digits). Here it shows ``dps`` digits, which are the digits it carries.

    Examples
    --------
    >>> with mpmath.workdps(12):
    ...     x = mpmath.mpf("1.2")
    >>> repr(x), format_value(x, 12)
    ("mpf('1.2000000000000455')", '1.2')
    >>> format_value(None, 5), format_value(True, 5), format_value(0.1, None)
    ('None', 'True', '0.1')
    """
    if isinstance(x, mpmath.mpf | mpmath.mpc):
        if isinstance(x, mpmath.mpf) and mpmath.isinf(x):
            return "inf" if x > 0 else "-inf"
        return mpmath.nstr(x, dps) if dps is not None else mpmath.nstr(x, 17)
    if isinstance(x, float):
        return repr(x) if dps is None else mpmath.nstr(mpmath.mpf(x), dps)
    if hasattr(x, "dtype") and hasattr(x, "item"):  # a numpy scalar
        return format_value(x.item(), dps)
    return repr(x) if isinstance(x, str) else str(x)


def rows_text(n: int) -> str:
    """``"1 row"``, ``"2 rows"``: the size in a repr's header."""
    return "1 row" if n == 1 else f"{n} rows"


def units_description(units: object = None, g_over_r: object = 1) -> str:
    """The units of a result, for ``DataFrame.attrs``: a :class:`~heundisk.units.Units` or g/r.

    Examples
    --------
    >>> units_description(), units_description(g_over_r=9)
    ('dimensionless (r = g = M = 1)', 'rates in the units in which g/r = 9, lengths in r')
    >>> from heundisk import Units
    >>> units_description(Units.si(radius="0.0381", g="9.81"))
    'SI: r = 0.0381 m, g = 9.81 m/s^2'
    >>> units_description(Units())
    'dimensionless (r = g = M = 1)'
    """
    if units is not None and hasattr(units, "describe"):
        d = units.describe()
        if "radius_m" not in d:
            return str(d.get("system", _DIMENSIONLESS))
        text = f"SI: r = {d['radius_m']} m, g = {d['g_m_per_s2']} m/s^2"
        return text + (f", M = {d['mass_kg']} kg" if "mass_kg" in d else "")
    if units is not None:
        return str(units)
    if g_over_r is None or g_over_r == 1:
        return _DIMENSIONLESS
    return f"rates in the units in which g/r = {format_value(g_over_r, 16)}, lengths in r"


def _check_dtype(dtype: object) -> bool:
    """True for float64, False for object; anything else is refused."""
    if dtype is float or dtype is None:
        return True
    if dtype is object:
        return False
    try:
        import numpy as np

        if np.dtype(dtype) == np.float64:  # type: ignore[call-overload]
            return True
        if np.dtype(dtype) == np.dtype(object):  # type: ignore[call-overload]
            return False
    except TypeError:
        pass
    raise ParameterError("dtype", repr(dtype), "float or object")


def _as_float(x: object, dps: int | None = None) -> float:
    """x as a double; through its `dps`-digit decimal if `dps` is given (``_decimal_floats``)."""
    if x is None:
        return math.nan
    if isinstance(x, mpmath.mpc):
        raise ParameterError("value", repr(x), "a real number (complex values have two columns)")
    if dps is not None and isinstance(x, mpmath.mpf) and mpmath.isfinite(x):
        return float(mpmath.nstr(x, dps, strip_zeros=False))
    return float(x)  # type: ignore[arg-type]


def _as_mpf(x: object, dps: int | None) -> object:
    if x is None or isinstance(x, bool):
        return x
    if dps is None:  # a float64 value: exactly its binary value
        with mpmath.workprec(max(53, mpmath.mp.prec)):
            return +mpmath.mpf(float(x))  # type: ignore[arg-type]
    with mpmath.workdps(dps):
        return +mpmath.mpf(x)


class Result:
    """The protocol every result follows (a mixin; see the module docstring).

    A subclass names its columns (:attr:`column_names`) and gives the values of one
    (:meth:`column`) and its provenance (:meth:`provenance`); :attr:`text_columns` are left out
    of :meth:`to_numpy`. Everything else is here, once.
    """

    text_columns: ClassVar[frozenset[str]] = frozenset()
    #: True for a result whose values are stored rounded to ``dps`` digits in binary (a steady
    #: motion): its doubles are those of the printed ``dps``-digit decimals, so that the input 1.2
    #: gives the double 1.2, not the double of its ``dps``-digit binary rounding
    #: (1.2000000000000455 at 12 digits). A result kept at the working precision (a table, a
    #: motion) rounds each value once, from that precision, to the nearest double.
    _decimal_floats: ClassVar[bool] = False

    @property
    def column_names(self) -> tuple[str, ...]:
        """The names of the columns, in order."""
        raise InternalError(f"{type(self).__name__} does not name its columns")

    def column(self, name: str) -> Sequence[Any]:
        """The values of column `name`, one per row."""
        if name not in self.column_names:
            raise ParameterError("column", repr(name), "one of " + ", ".join(self.column_names))
        return self._column(name)

    def _column(self, name: str) -> Sequence[Any]:
        return list(getattr(self, name))

    def _result_dps(self) -> int | None:
        return getattr(self, "dps", None)

    def provenance(self) -> dict[str, object]:
        """Where the numbers come from: what :meth:`to_pandas` puts in ``DataFrame.attrs``."""
        return {"dps": self._result_dps()}

    def __len__(self) -> int:
        return len(self._column(self.column_names[0]))

    @property
    def numeric_columns(self) -> tuple[str, ...]:
        """The columns of :meth:`to_numpy`: all but :attr:`text_columns`."""
        return tuple(c for c in self.column_names if c not in self.text_columns)

    def to_numpy(self, dtype: object = float) -> Any:
        """The numeric columns as a numpy array of shape ``(len(self), k)``.

        Parameters
        ----------
        dtype : float or object
            ``float`` (float64): each value rounded once to the nearest double (a boolean 1.0 or
            0.0, an undefined value nan; a steady motion's values through their printed
            ``dps``-digit decimals); ``object``: mpmath.mpf values rounded to the result's
            ``dps`` digits, every digit correct (booleans and None kept as they are).

        Raises
        ------
        ParameterError
            For any other dtype.

        Examples
        --------
        >>> from heundisk import Disk, solve
        >>> a = solve(Disk.thin(), ["pi/6", "pi/2"], dps=20).to_numpy()
        >>> a.shape, a.dtype
        ((2, 4), dtype('float64'))
        """
        import numpy as np

        as_float = _check_dtype(dtype)
        names = self.numeric_columns
        n = len(self)
        if as_float:
            via = self._result_dps() if self._decimal_floats else None
            out = np.empty((n, len(names)), dtype=np.float64)
            for j, name in enumerate(names):
                out[:, j] = [_as_float(x, via) for x in self._column(name)]
            return out
        dps = self._result_dps()
        cells = np.empty((n, len(names)), dtype=object)
        for j, name in enumerate(names):
            cells[:, j] = [_as_mpf(x, dps) for x in self._column(name)]
        return cells

    def __array__(self, dtype: object = None, copy: object = None) -> Any:
        # np.asarray(result) is to_numpy(): float64, or cast to the dtype numpy asks for
        a = self.to_numpy()
        return a if dtype is None else a.astype(dtype)

    def to_pandas(self, exact: bool = False) -> Any:
        """A pandas DataFrame of every column, the provenance in ``DataFrame.attrs``.

        Needs the optional extra: ``pip install 'heundisk[pandas]'``.

        Parameters
        ----------
        exact : bool
            False: float64 number columns; True: object columns of mpmath.mpf at ``dps``
            digits. Booleans stay booleans, text stays text.

        Raises
        ------
        ImportError
            If pandas is not installed; the message names the extra.

        Examples
        --------
        >>> from heundisk import Disk, solve
        >>> df = solve(Disk.thin(), ["pi/6", "pi/2"], dps=20).to_pandas()
        >>> list(df.columns), df.attrs["method"], df.attrs["dps"]
        (['theta', 'b', 'db_dtheta', 'v0'], 'heun', 20)
        """
        try:
            import pandas as pd
        except ImportError:
            raise ImportError(
                f"{type(self).__name__}.to_pandas needs pandas, an optional extra: "
                "pip install 'heundisk[pandas]'"
            ) from None
        import numpy as np

        dps = self._result_dps()
        via = dps if self._decimal_floats else None
        data: dict[str, object] = {}
        for name in self.column_names:
            values = list(self._column(name))
            if name in self.text_columns or (
                any(isinstance(v, bool) for v in values)
                and all(isinstance(v, bool) or v is None for v in values)
            ):
                data[name] = values
            elif exact:
                data[name] = [_as_mpf(v, dps) for v in values]
            else:
                data[name] = np.array([_as_float(v, via) for v in values], dtype=np.float64)
        df = pd.DataFrame(data, columns=list(self.column_names))
        df.attrs.update(self.provenance())
        return df

    # the text of reprs

    def _row_text(self, i: int) -> tuple[str, ...]:
        dps = self._result_dps()
        return tuple(format_value(self._column(c)[i], dps) for c in self.column_names)

    def _table_text(self, limit: int = 6) -> str:
        """The rows as aligned text: all of them up to `limit`, else the first and last ones."""
        n = len(self)
        shown: list[int | None]
        shown = list(range(n)) if n <= limit else [0, 1, 2, None, n - 2, n - 1]
        cells = [list(self.column_names)]
        for i in shown:
            cells.append(["..."] * len(self.column_names) if i is None else list(self._row_text(i)))
        widths = [max(len(r[j]) for r in cells) for j in range(len(cells[0]))]
        lines = [
            "  " + "  ".join(c.ljust(w) for c, w in zip(r, widths, strict=True)) for r in cells
        ]
        return "\n".join(line.rstrip() for line in lines)


class Rows(Result):
    """A result of many rows: iteration gives each row as a named tuple of its values."""

    def _row_type(self) -> type:
        key = (type(self).__name__, self.column_names)
        row = _ROW_TYPES.get(key)
        if row is None:
            row = _ROW_TYPES[key] = namedtuple(f"{type(self).__name__}Row", self.column_names)
        return row

    def __iter__(self) -> Iterator[Any]:
        row = self._row_type()
        columns = [self._column(c) for c in self.column_names]
        return (row(*values) for values in zip(*columns, strict=True))

    def _header(self) -> str:
        return f"{type(self).__name__}({rows_text(len(self))})"

    def __repr__(self) -> str:
        return self._header() + ("\n" + self._table_text() if len(self) else "")


_ROW_TYPES: dict[tuple[str, tuple[str, ...]], type] = {}


class Record(Result):
    """A result of one row (a steady motion, a motion's summary): its attributes are its values.

    ``len()`` is 1; :meth:`to_numpy` has one row and :meth:`to_pandas` one row, so that records
    stack (``pandas.concat``); ``repr`` shows every field at ``dps`` digits.
    """

    def _column(self, name: str) -> Sequence[Any]:
        return [getattr(self, name)]

    def __len__(self) -> int:
        return 1

    def _repr_fields(self) -> Mapping[str, object]:
        import dataclasses

        return {f.name: getattr(self, f.name) for f in dataclasses.fields(self)}  # type: ignore[arg-type]

    def __repr__(self) -> str:
        dps = self._result_dps()
        parts = []
        for name, value in self._repr_fields().items():
            if isinstance(value, Mapping):
                inner = ", ".join(f"{k!r}: {format_value(v, 3)}" for k, v in value.items())
                parts.append(f"{name}={{{inner}}}")
            else:
                parts.append(f"{name}={format_value(value, dps)}")
        return f"{type(self).__name__}({', '.join(parts)})"
