"""Tables out: CSV, JSON or Markdown text (to stdout or a file, written atomically), numpy, pandas.

Every file heundisk writes, a table or a figure (:func:`heundisk.plots.save_figure`), goes through
:func:`write_atomically`, after :func:`check_writable` has refused an impossible path before any
work; the format of a table follows one rule, :func:`format_for_output`.

High-precision numbers leave as the printed decimal strings (CSV, Markdown; in JSON the same
text as a bare number token, below) so that no digit is lost; to read a CSV back into pandas
without losing digits, convert the columns on reading::

    from decimal import Decimal
    import pandas as pd
    columns = ("theta", "b", "db_dtheta", "v0")
    df = pd.read_csv("b.csv", converters=dict.fromkeys(columns, Decimal))  # exact decimals

(or ``mpmath.mpf`` as the converter, called inside ``mpmath.workdps(N)``: mpf reads at the
current precision).

JSON, one schema for every command: an object with exactly two keys, ``meta`` (provenance:
version, disk, method or methods with their backends, dps, units, guarantee) and ONE payload key,
:data:`PAYLOAD_KEYS`:

========================================  ===============  ===================================
command                                   payload          holds
========================================  ===============  ===================================
``table``, ``disks``, ``heun``            ``rows``         a list of objects keyed by the CSV
                                                           columns
``motion --t``, ``verify methods``        ``rows``         (the same)
``steady --critical``, ``--bifurcation``  ``rows``         (the same)
``steady --b/--v0/--circle-radius``       ``motions``      one object per steady motion
``motion`` (no ``--t``)                   ``summary``      one object: the summary
``integrals``                             ``integrals``    one object: energy, p, q
``integrability``                         ``verdict``      one object: liouvillian, ...
``verify``                                ``checks``       one object per check
``verify paper``                          ``entries``      one object per item of the paper
========================================  ===============  ===================================

A number is a JSON number carrying every printed digit: the printed decimal string written as a
bare number token (:class:`JSONNumber`; valid JSON). ``json.load`` gives floats (and ints for
integers); ``json.load(f, parse_float=decimal.Decimal)`` every digit. Booleans are JSON booleans,
an undefined value is ``null``, an infinite value (the radii of straight rolling) is ``null``
(``meta.null`` says so where it can occur), and text (names, kinds, exact fractions such as
``gamma_exact``, exact expressions) stays a string. Into pandas::

    import json
    import pandas as pd
    with open("b.json") as f:
        doc = json.load(f)
    df = pd.json_normalize(doc["rows"])  # float64 columns; doc["meta"] the provenance

(``pd.json_normalize(doc["summary"])`` gives the one row of an object payload.)
"""

from __future__ import annotations

import csv
import io
import json
import math
import os
import re
import tempfile
from collections.abc import Callable, Collection, Mapping, Sequence
from pathlib import Path
from typing import BinaryIO

from .errors import ParameterError

__all__ = [
    "COLUMNS",
    "EXTENSIONS",
    "FORMATS",
    "MOTION_SUMMARY_KEYS",
    "PAYLOAD_KEYS",
    "JSONNumber",
    "check_writable",
    "format_for_output",
    "json_cell",
    "json_document",
    "json_dumps",
    "render",
    "table_to_numpy",
    "table_to_pandas",
    "units_line",
    "write_atomically",
]

FORMATS = ("csv", "json", "markdown")
EXTENSIONS = {".csv": "csv", ".json": "json", ".md": "markdown", ".markdown": "markdown"}
COLUMNS = ("theta", "b", "db_dtheta", "v0")

MOTION_SUMMARY_KEYS = (
    "energy",
    "theta_min",
    "theta_max",
    "period",
    "delta_phi",
    "delta_psi",
    "normal_force_min",
    "friction_ratio_max",
    "kind",
    "lifts_off",
    "time_to_theta_min",
    "time_to_theta_max",
    "time_to_end",
    "contact_displacement_x1",
    "contact_displacement_x2",
    "time_to_flat",
    "mean_precession",
    "rotation_number_phi",
    "rotation_number_psi",
    "resonant",
    "rosette_centre_x1",
    "rosette_centre_x2",
    "rosette_radius",
    "drift_velocity_x1",
    "drift_velocity_x2",
)
"""The keys of ``heundisk motion``'s summary, in order, and the columns of
:class:`heundisk.motion.MotionSummary` (``SUMMARY_COLUMNS``). A contract: users script against
them, so new keys come only at the end. Here, in the light output layer, so that the command line
names them without importing the motion package (flint, numpy)."""

PAYLOAD_KEYS = {
    "table": "rows",
    "disks": "rows",
    "heun": "rows",
    "motion --t": "rows",
    "verify methods": "rows",
    "steady --critical": "rows",
    "steady --bifurcation": "rows",
    "steady": "motions",
    "motion": "summary",
    "integrals": "integrals",
    "integrability": "verdict",
    "verify": "checks",
    "verify paper": "entries",
}
"""The payload key of each command's JSON (the other key is ``meta``); see the module docstring."""

# RFC 8259's number grammar: what may be written as a bare token
_JSON_NUMBER = re.compile(r"-?(?:0|[1-9][0-9]*)(?:\.[0-9]+)?(?:[eE][+-]?[0-9]+)?\Z")
_INFINITE = {"inf", "+inf", "-inf", "infinity", "+infinity", "-infinity"}


class JSONNumber(str):
    """A printed decimal, written by :func:`json_dumps` as a bare JSON number token.

    The text is kept as printed, so every digit reaches the reader (``parse_float=Decimal``).

    Raises
    ------
    ParameterError
        If the text is not a JSON number (``"inf"``, ``"1/3"``, ``".5"``).

    Examples
    --------
    >>> from decimal import Decimal
    >>> text = json_dumps({"b": JSONNumber("2.9381291929079847104747554446")})
    >>> json.loads(text, parse_float=Decimal)["b"]
    Decimal('2.9381291929079847104747554446')
    >>> JSONNumber("1/3")
    Traceback (most recent call last):
    ...
    heundisk.errors.ParameterError: number must satisfy a JSON number ..., got '1/3'
    """

    def __new__(cls, text: str) -> JSONNumber:
        """The number `text`, checked against the JSON grammar."""
        if not isinstance(text, str) or not _JSON_NUMBER.match(text):
            raise ParameterError("number", repr(text), "a JSON number (-1.5, 2.0e-30, 7)")
        return super().__new__(cls, text)


def json_cell(cell: object, text: bool = False) -> object:
    """The JSON value of a printed cell: a number, a boolean, null or text.

    Parameters
    ----------
    cell : str, bool, int, None or other
        A cell as printed in the CSV (a decimal string, ``"true"``/``"false"``, ``""``), or a
        value that is already a bool, int or None.
    text : bool
        Keep the cell as text whatever it looks like (names, exact fractions, kinds).

    Examples
    --------
    >>> [json_cell(c) for c in ("-0.25", "1.0e-30", "true", "", "inf", "nutation")]
    ['-0.25', '1.0e-30', True, None, None, 'nutation']
    >>> type(json_cell("-0.25")).__name__, json_cell("3", text=True)
    ('JSONNumber', '3')
    """
    if cell is None or isinstance(cell, bool):
        return cell
    if isinstance(cell, int):
        return JSONNumber(str(cell))
    if isinstance(cell, float):
        return JSONNumber(repr(cell)) if math.isfinite(cell) else None
    if not isinstance(cell, str) or text:
        return cell
    if _JSON_NUMBER.match(cell):
        return JSONNumber(cell)
    if cell in ("true", "false"):
        return cell == "true"
    if cell == "" or cell.lower() in _INFINITE:
        return None
    return cell


def json_dumps(doc: object, indent: int = 2) -> str:
    """`doc` as JSON text, :class:`JSONNumber` values as bare number tokens (else as json.dumps).

    Examples
    --------
    >>> print(json_dumps({"rows": [{"x": JSONNumber("0.10"), "ok": True}]}))
    {
      "rows": [
        {
          "x": 0.10,
          "ok": true
        }
      ]
    }
    """

    def dump(x: object, level: int) -> str:
        pad, inner = " " * (indent * level), " " * (indent * (level + 1))
        if isinstance(x, JSONNumber):
            return str.__str__(x)
        if isinstance(x, Mapping):
            if not x:
                return "{}"
            items = [f"{inner}{json.dumps(str(k))}: {dump(v, level + 1)}" for k, v in x.items()]
            return "{\n" + ",\n".join(items) + "\n" + pad + "}"
        if isinstance(x, list | tuple):
            if not x:
                return "[]"
            items = [inner + dump(v, level + 1) for v in x]
            return "[\n" + ",\n".join(items) + "\n" + pad + "]"
        return json.dumps(x)

    return dump(doc, 0)


def json_document(meta: Mapping[str, object], key: str, payload: object) -> str:
    """The JSON text of one command: ``{"meta": meta, key: payload}`` and a final newline.

    Examples
    --------
    >>> print(json_document({"dps": 3}, "rows", [{"b": JSONNumber("1.25")}]), end="")
    {
      "meta": {
        "dps": 3
      },
      "rows": [
        {
          "b": 1.25
        }
      ]
    }
    """
    if key == "meta":
        raise ParameterError("key", repr(key), "a payload key other than 'meta'")
    return json_dumps({"meta": dict(meta), key: payload}) + "\n"


def units_line(units_of: Mapping[str, str], skip: Collection[str] = ()) -> str:
    """The line under a Markdown table that names the unit of every column.

    CSV keeps its header alone (scripts read it) and JSON says the units in ``meta.units``; a
    reader of the Markdown gets them here. Columns of one unit are named together, in the order
    given; a unit ``"1"`` is a pure number.

    Parameters
    ----------
    units_of : mapping of str to str
        Column (or quantity) name to its unit, e.g. :meth:`heundisk.Table.unit` of each column.
    skip : collection of str
        Names that are not numbers (a kind, a flag): left out.

    Examples
    --------
    >>> print(units_line({"theta": "rad", "b": "rad/s", "v0": "rad/s", "ratio": "1"}), end="")
    <BLANKLINE>
    Units: theta in rad; b, v0 in rad/s; ratio a pure number.
    """
    groups: dict[str, list[str]] = {}
    for name, unit in units_of.items():
        if name not in skip:
            groups.setdefault(unit, []).append(name)
    if not groups:
        return ""
    parts = []
    for unit, names in groups.items():
        many = len(names) > 1
        what = ("pure numbers" if many else "a pure number") if unit == "1" else f"in {unit}"
        parts.append(f"{', '.join(names)} {what}")
    return "\nUnits: " + "; ".join(parts) + ".\n"


def format_for_output(fmt: str | None, path: str | None, default: str = "csv") -> str:
    """The format of a table: ``--format`` if given, else the extension of ``--output``.

    Parameters
    ----------
    fmt : str or None
        The ``--format`` option (None when not given).
    path : str or None
        The ``--output`` file (None for stdout).
    default : str
        The format when neither says.

    Raises
    ------
    ParameterError
        If both are given and disagree (``--format csv --output b.json``).

    Examples
    --------
    >>> format_for_output(None, "b.json"), format_for_output("csv", "b.txt")
    ('json', 'csv')
    >>> format_for_output("csv", "b.md")
    Traceback (most recent call last):
    ...
    heundisk.errors.ParameterError: --format must satisfy ... the extension of --output ...
    """
    ext = os.path.splitext(path)[1].lower() if path else ""
    implied = EXTENSIONS.get(ext)
    if fmt is None:
        return implied or default
    if implied is not None and implied != fmt:
        raise ParameterError(
            "--format",
            fmt,
            f"the format the extension of --output {path} implies ({implied}), or another "
            "extension",
        )
    return fmt


def table_to_numpy(table, dtype: object = float):
    """The columns theta, b, db_dtheta, v0 of a :class:`~heundisk.Table`, shape (n, 4).

    The same as ``table.to_numpy(dtype)`` (the result protocol, :mod:`heundisk.results`).

    Parameters
    ----------
    table : Table
        The table.
    dtype : float or object
        ``float`` (float64): each value rounded once, from the working precision, to the
        nearest double (so a double has all its digits correct when ``dps >= 17``; with a
        smaller ``dps`` only ``dps`` of them are certified). ``object``: mpmath.mpf values
        rounded to ``table.dps`` digits.

    Examples
    --------
    >>> from heundisk import Disk, solve
    >>> a = solve(Disk.thin(), ["pi/6", "pi/2"], dps=20).to_numpy()
    >>> a.shape, a.dtype
    ((2, 4), dtype('float64'))
    >>> m = solve(Disk.thin(), "pi/2", dps=30).to_numpy(dtype=object)
    >>> import mpmath
    >>> mpmath.nstr(m[0, 1], 30)  # b1(π/2) of the thin disk, 30 digits
    '2.93812919290798471047475544462'
    """
    return table.to_numpy(dtype)


def table_to_pandas(table, exact: bool = False):
    """A :class:`~heundisk.Table` as a pandas DataFrame, columns theta, b, db_dtheta, v0.

    The same as ``table.to_pandas(exact)`` (the result protocol, :mod:`heundisk.results`).
    Needs the optional extra: ``pip install 'heundisk[pandas]'``. ``exact=False`` gives float64
    columns; ``exact=True`` object columns of mpmath.mpf rounded to ``table.dps`` digits. The
    provenance (disk, solution, method, dps, guarantee, units) is in ``DataFrame.attrs``.

    Raises
    ------
    ImportError
        If pandas is not installed; the message names the extra.

    Examples
    --------
    >>> from heundisk import Disk, solve
    >>> df = solve(Disk.thin(), ["pi/6", "pi/2"], dps=20).to_pandas()  # doctest: +SKIP
    >>> list(df.columns)  # doctest: +SKIP
    ['theta', 'b', 'db_dtheta', 'v0']
    """
    return table.to_pandas(exact)


def render(
    columns: Sequence[str],
    rows: Sequence[Sequence[str]],
    fmt: str,
    meta: Mapping[str, object] | None = None,
    text_columns: Collection[str] = (),
    payload_key: str = "rows",
) -> str:
    """Render a table whose cells are already strings.

    Parameters
    ----------
    columns : sequence of str
        Column names (the CSV header, the JSON keys).
    rows : sequence of sequences of str
        The cells; numbers are given as strings so that no digit is lost.
    fmt : {"csv", "json", "markdown"}
        Output format. JSON is ``{"meta": ..., "rows": [{column: value}, ...]}``, each value
        :func:`json_cell` of its cell: the printed digits as a JSON number.
    meta : mapping, optional
        Provenance (version, method, dps, ...) for the JSON ``meta`` block.
    text_columns : collection of str
        Columns whose cells stay JSON strings whatever they look like (exact fractions).
    payload_key : str
        The JSON key of the rows (:data:`PAYLOAD_KEYS`).

    Returns
    -------
    str

    Examples
    --------
    >>> print(render(["x", "y"], [["1", "2.5"]], "csv"), end="")
    x,y
    1,2.5
    >>> import json
    >>> json.loads(render(["x", "y"], [["1", "2.5"]], "json"))["rows"]
    [{'x': 1, 'y': 2.5}]
    >>> print(render(["x", "y"], [["1", "2.5"]], "markdown"), end="")
    | x | y |
    |---|---|
    | 1 | 2.5 |
    """
    if fmt == "csv":
        # numbers need no quoting: join them, and keep csv's own quoting for any other cell
        # (the counts below see a comma, quote or line break inside a cell)
        lines = [",".join(columns), *(",".join(r) for r in rows)]
        text = "\n".join(lines) + "\n"
        width = len(columns)
        if (
            all(len(r) == width for r in rows)
            and text.count(",") == (width - 1) * len(lines)
            and text.count("\n") == len(lines)
            and '"' not in text
            and "\r" not in text
        ):
            return text
        buf = io.StringIO()
        writer = csv.writer(buf, lineterminator="\n")
        writer.writerow(columns)
        writer.writerows(rows)
        return buf.getvalue()
    if fmt == "json":
        objs = [
            {c: json_cell(v, c in text_columns) for c, v in zip(columns, r, strict=True)}
            for r in rows
        ]
        return json_document(meta or {}, payload_key, objs)
    if fmt == "markdown":
        lines = ["| " + " | ".join(columns) + " |", "|" + "---|" * len(columns)]
        lines += ["| " + " | ".join(r) + " |" for r in rows]
        return "\n".join(lines) + "\n"
    raise ParameterError("format", repr(fmt), "one of " + ", ".join(FORMATS))


def check_writable(path: str | os.PathLike[str], option: str = "--output") -> None:
    """Refuse, before any work, a `path` that cannot be written: an error naming `option`.

    The path must name a file (not a folder) in an existing folder this process may write to.

    Examples
    --------
    >>> check_writable("b.csv")
    >>> check_writable("/nonexistent/b.csv")
    Traceback (most recent call last):
    ...
    heundisk.errors.ParameterError: --output must satisfy a file in an existing, writable ...
    """
    folder = os.path.dirname(os.path.abspath(path))
    if not os.path.isdir(folder) or not os.access(folder, os.W_OK) or os.path.isdir(path):
        raise ParameterError(option, os.fspath(path), "a file in an existing, writable folder")


def write_atomically(
    path: str | os.PathLike[str],
    content: str | bytes | Callable[[BinaryIO], object],
    option: str = "--output",
) -> None:
    """Write `content` to `path` through a temporary file in the same folder, then rename.

    A reader never sees a partial file, and an error leaves any earlier file untouched. The file
    gets the permissions of a new file (0666 less the umask), not those of a temporary one.

    Parameters
    ----------
    path : str or path-like
        The file.
    content : str, bytes or callable
        Text (written as UTF-8, newlines untranslated), bytes, or a function that writes the
        content to the binary file object it is given (``lambda fh: fig.savefig(fh, ...)``).
    option : str
        The option named in the error (``--output``; ``--out`` for figures).

    Raises
    ------
    ParameterError
        If the folder does not exist or cannot be written.

    Examples
    --------
    >>> import tempfile
    >>> path = Path(tempfile.mkdtemp()) / "b.csv"
    >>> write_atomically(path, "theta,b")
    >>> path.read_text()
    'theta,b'
    >>> write_atomically(path, lambda fh: fh.write(b"theta,v0"))
    >>> path.read_text()
    'theta,v0'
    """
    target = Path(path)
    folder = target.parent if str(target.parent) else Path(".")
    try:
        fd, tmp = tempfile.mkstemp(prefix=f".{target.name}.", suffix=".tmp", dir=folder)
    except OSError as exc:
        raise ParameterError(option, str(path), f"a writable file path ({exc.strerror})") from None
    try:
        with os.fdopen(fd, "wb") as fh:
            if isinstance(content, str):
                fh.write(content.encode("utf-8"))
            elif isinstance(content, bytes):
                fh.write(content)
            else:
                content(fh)
        mask = os.umask(0)
        os.umask(mask)
        os.chmod(tmp, 0o666 & ~mask)  # mkstemp's 0600 is for secrets, not for tables or figures
        os.replace(tmp, target)
    except OSError as exc:
        Path(tmp).unlink(missing_ok=True)
        raise ParameterError(option, str(path), f"a writable file path ({exc.strerror})") from None
    except BaseException:
        Path(tmp).unlink(missing_ok=True)
        raise
