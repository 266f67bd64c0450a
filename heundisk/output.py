"""Rendering of tables as CSV, JSON or Markdown (data to stdout or a file, written atomically)."""

from __future__ import annotations

import csv
import io
import json
import os
import tempfile
from collections.abc import Mapping, Sequence
from pathlib import Path

from .errors import ParameterError

__all__ = ["FORMATS", "render", "write_atomically"]

FORMATS = ("csv", "json", "markdown")


def render(
    columns: Sequence[str],
    rows: Sequence[Sequence[str]],
    fmt: str,
    meta: Mapping[str, object] | None = None,
) -> str:
    """Render a table whose cells are already strings.

    Parameters
    ----------
    columns : sequence of str
        Column names (the CSV header, the JSON keys).
    rows : sequence of sequences of str
        The cells; numbers are given as strings so that no digit is lost.
    fmt : {"csv", "json", "markdown"}
        Output format. JSON is ``{"meta": ..., "rows": [{column: cell}, ...]}``.
    meta : mapping, optional
        Provenance (version, method, dps, ...) for the JSON ``meta`` block.

    Returns
    -------
    str

    Examples
    --------
    >>> print(render(["x", "y"], [["1", "2.5"]], "csv"), end="")
    x,y
    1,2.5
    >>> print(render(["x", "y"], [["1", "2.5"]], "markdown"), end="")
    | x | y |
    |---|---|
    | 1 | 2.5 |
    """
    if fmt == "csv":
        buf = io.StringIO()
        writer = csv.writer(buf, lineterminator="\n")
        writer.writerow(columns)
        writer.writerows(rows)
        return buf.getvalue()
    if fmt == "json":
        doc = {"meta": dict(meta or {}), "rows": [dict(zip(columns, r, strict=True)) for r in rows]}
        return json.dumps(doc, indent=2) + "\n"
    if fmt == "markdown":
        lines = ["| " + " | ".join(columns) + " |", "|" + "---|" * len(columns)]
        lines += ["| " + " | ".join(r) + " |" for r in rows]
        return "\n".join(lines) + "\n"
    raise ParameterError("format", repr(fmt), "one of " + ", ".join(FORMATS))


def write_atomically(path: str | os.PathLike[str], text: str) -> None:
    """Write `text` to `path` through a temporary file in the same folder, then rename.

    A reader never sees a partial file, and an error leaves any earlier file untouched.

    Raises
    ------
    ParameterError
        If the folder does not exist or cannot be written.
    """
    target = Path(path)
    folder = target.parent if str(target.parent) else Path(".")
    try:
        fd, tmp = tempfile.mkstemp(prefix=f".{target.name}.", suffix=".tmp", dir=folder)
    except OSError as exc:
        raise ParameterError(
            "--output", str(path), f"a writable file path ({exc.strerror})"
        ) from None
    try:
        with os.fdopen(fd, "w", encoding="utf-8", newline="") as fh:
            fh.write(text)
        mask = os.umask(0)
        os.umask(mask)
        os.chmod(tmp, 0o666 & ~mask)  # mkstemp's 0600 is for secrets, not for tables
        os.replace(tmp, target)
    except OSError as exc:
        Path(tmp).unlink(missing_ok=True)
        raise ParameterError(
            "--output", str(path), f"a writable file path ({exc.strerror})"
        ) from None
    except BaseException:
        Path(tmp).unlink(missing_ok=True)
        raise
