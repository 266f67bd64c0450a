"""``heundisk table``: b(θ), db/dθ and v0(θ) of one solution on a grid of tilts.

In SI (``--radius``) a state's rates are read in rad/s and the particular solution's b, db/dθ
and v0 come out in rad/s, from the same numbers (``solve(..., units=)``: the system in θ is
linear, homogeneous and free of g); a basis table (b1, b2) is dimensionless in every system.
``meta.units`` says so column by column.
"""

from __future__ import annotations

import argparse
import sys
from typing import TYPE_CHECKING, Any

from .. import __version__
from ..core.numbers import check_dps
from ..grid import parse_grid
from ..methods import BALL_METHODS
from ..output import render, units_line
from ..units import Units
from .options import (
    add_disk_options,
    add_output_options,
    add_solution_options,
    add_units_options,
    disk_from_args,
    output_format,
    solution_from_args,
    units_from_args,
    write_output,
)

if TYPE_CHECKING:
    from ..solving.front import Table

__all__ = ["DEFAULT_GRID", "add", "table_text"]

DEFAULT_GRID = "pi/36:pi/2:18"


def add(sub: argparse._SubParsersAction) -> None:
    """Register ``heundisk table`` on the subcommands `sub`."""
    p = sub.add_parser(
        "table",
        help="print a table of b(theta), db/dtheta and v0(theta)",
        description="Tables of the precession rate b(theta) of Eq. (21).",
    )
    add_disk_options(p)
    add_solution_options(p)
    p.add_argument(
        "--theta",
        default=DEFAULT_GRID,
        help=f"values and START:STOP:N ranges, comma-separated (default {DEFAULT_GRID})",
    )
    p.add_argument(
        "--method",
        choices=(*BALL_METHODS, "all"),
        default="heun",
        help="heun (default), hypergeometric, ode, or all of them with agreeing digits",
    )
    p.add_argument(
        "--dps",
        type=int,
        default=16,
        help="significant digits (16): proven for heun and ode, checked for hypergeometric",
    )
    add_output_options(
        p, "csv, json, markdown (default: from the --output extension .csv/.json/.md, else csv)"
    )
    p.add_argument(
        "--errors",
        action="store_true",
        help="add columns b_err,db_dtheta_err,v0_err: bounds of the absolute errors of the "
        "printed values (rigorous for a proven method; JSON meta error_bounds says which)",
    )
    add_units_options(p)
    p.set_defaults(handler=run)


def run(args: argparse.Namespace) -> int:
    """Print (or write) the table; exit 1 if ``--method all`` finds the methods disagree."""
    dps = check_dps(args.dps, "--dps")
    fmt = output_format(args, "csv")
    units = units_from_args(args)
    disk = disk_from_args(args)
    solution = solution_from_args(args)
    thetas = parse_grid(args.theta, dps + 10, planar=disk.e == 0)
    text, ok = table_text(disk, solution, thetas, args.method, dps, fmt, units, args.errors)
    write_output(args, text)
    if not ok:
        print("heundisk: methods disagree beyond --dps (see the digits column)", file=sys.stderr)
        return 1
    return 0


def _progress(total: int):
    from tqdm import tqdm

    return tqdm(
        total=total,
        file=sys.stderr,
        delay=1.0,
        leave=False,
        unit="pt",
        disable=not sys.stderr.isatty(),
    )


def table_text(
    disk, solution, thetas, method, dps, fmt, units=None, errors=False
) -> tuple[str, bool]:
    """The rendered table of `solution` by `method`, and whether the methods agree.

    ``method="all"``: every method, with a column of agreeing digits (ok: all reach `dps`).
    """
    from ..solving.front import METHODS, solve

    units = units or Units()

    methods = METHODS if method == "all" else (method,)
    tables: dict[str, Table] = {}
    with _progress(len(thetas) * len(methods)) as bar:
        for m in methods:
            # chunks feed the progress bar when one is shown; the ODE takes the grid whole, since
            # every chunk would integrate (and seed) again from theta0
            whole = m == "ode" or bar.disable
            chunk = max(1, len(thetas)) if whole else 64
            parts = []
            for i in range(0, len(thetas), chunk):
                parts.append(
                    solve(
                        disk,
                        thetas[i : i + chunk],
                        solution=solution,
                        method=m,
                        dps=dps,
                        units=units,
                    )
                )
                bar.update(len(thetas[i : i + chunk]))
            for part in parts[1:]:
                parts[0].extend(part)
            tables[m] = parts[0]
    first = tables[methods[0]]
    columns = ["theta", "b", "db_dtheta", "v0"]
    # Table.rows() rounds every tilt toward the interior at the domain's end (format_tilt):
    # every printed tilt reads back
    rows = [list(r) for r in first.rows()]
    ok = True
    if errors:
        columns += ["b_err", "db_dtheta_err", "v0_err"]
        for row, bounds in zip(rows, first.error_bounds(), strict=True):
            row.extend(bounds)
    if method == "all":
        from ..verify import agreement

        columns.append("digits")
        for row, digits in zip(rows, agreement(tables, dps), strict=True):
            row.append(str(digits))
            ok = ok and digits >= dps
    backends: dict[str, object] = dict(first.backends)
    if method == "all":
        # every method's backend, not only the first one's (whose values are printed)
        backends["methods"] = {m: tables[m].backends.get("method") for m in methods}
    meta = _meta(disk, solution, method, dps, backends)
    if errors:
        # the bounds are those of the first method's values, the ones printed
        meta["error_bounds"] = first.guarantee
    meta["units"] = {**units.describe(), "columns": _column_units(first)}
    if units.is_si and not isinstance(solution, str):
        meta["solution"] = {"initial_state": _state_in_units(solution, units)}
    text = render(columns, rows, fmt, meta)
    if fmt == "markdown":
        text += _markdown_units(first, columns, units)
    return text, ok


def _markdown_units(table: Table, columns: list[str], units: Units) -> str:
    """The units line under a Markdown table (:func:`heundisk.output.units_line`)."""
    # an error bound has the unit of its value; the digits of agreement are a count
    of = {c: table.unit(c.removesuffix("_err")) for c in columns if c != "digits"}
    if isinstance(table.solution, str):
        # b1, b2 are the same numbers in every system; say why, not "pure numbers"
        return (
            "\nUnits: theta in rad; b, db_dtheta, v0 of the basis solution dimensionless in "
            f"every unit system (a particular solution is p b1 + q b2, p and q in "
            f"{units.unit('rate')}).\n"
        )
    return units_line(of)


def _column_units(table: Table) -> dict[str, str]:
    """The unit of every column; b1, b2 (a basis table) are dimensionless in every system."""
    out = {c: table.unit(c) for c in ("theta", "b", "db_dtheta", "v0")}
    if isinstance(table.solution, str):
        out["note"] = (
            "b1, b2 are dimensionless solutions of the linear Eq. (21) in every unit system; "
            "a particular solution p b1 + q b2 has p, q in the units of the rates"
        )
    return out


def _state_in_units(solution, units: Units) -> dict[str, str]:
    out = solution.describe()
    for key in ("b0", "v0"):
        out[key] = f"{out[key]} {units.unit('rate')}"
    return out


def _meta(disk, solution, method, dps, backends) -> dict[str, Any]:
    sol = solution if isinstance(solution, str) else {"initial_state": solution.describe()}
    return {
        "version": __version__,
        "disk": disk.describe(),
        "solution": sol,
        "method": method,
        "dps": dps,
        "backends": backends,
    }
