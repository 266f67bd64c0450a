"""``heundisk integrals``: the first integrals E, p, q of one state, proven to ``--dps`` digits.

The values are :func:`heundisk.integrals` (balls: the heun basis, the front end's Wronskian
projection, the generated energy); flint and mpmath are imported inside the handler.
"""

from __future__ import annotations

import argparse

from .. import __version__
from ..core.numbers import check_dps
from ..errors import ParameterError
from ..output import json_cell, json_document, render, units_line
from .options import (
    add_disk_options,
    add_output_options,
    add_state_options,
    add_units_options,
    as_option,
    disk_from_args,
    output_format,
    units_from_args,
    write_output,
)

__all__ = ["COLUMNS", "add", "run"]

COLUMNS = ("energy", "p", "q")
"""The columns of ``heundisk integrals`` (CSV, Markdown) and the JSON keys of the values."""


def add(sub: argparse._SubParsersAction) -> None:
    """Register ``heundisk integrals`` on the subcommands `sub`.

    Examples
    --------
    >>> from heundisk.cli import build_parser
    >>> args = ["integrals", "--theta0", "1", "--theta-dot0", "0", "--b0", "1", "--v0", "-2"]
    >>> build_parser().parse_args(args).v0
    '-2'
    """
    p = sub.add_parser(
        "integrals",
        help="the first integrals of a state: the energy E and (p, q) of b = p b1 + q b2",
        description="The three first integrals of one state (theta0, theta-dot0, b0, v0): the "
        "energy E (in M g r) and the coefficients p, q (in sqrt(g/r)) of the particular "
        "solution b = p b1 + q b2 through the state in the canonical basis (b1 -> 1 as "
        "theta -> 0, b2 ~ tan(theta/2)^-2). They are constant along the motion. Every digit "
        "printed is proven (ball arithmetic); an integral that is 0 or cancels below "
        "10^-dps of its terms is an error, not a number. Dimensionless (r = g = M = 1) unless "
        "--radius is given: then the rates in rad/s, p and q in rad/s, E in J with --mass "
        "(J/kg without).",
    )
    add_disk_options(p)
    add_state_options(p, required=True)
    for action in p._actions:
        if action.dest == "g_over_r":
            # the deprecated partial unit system is not offered here: --radius/--g are
            action.help = "g/r: only 1 (dimensionless); give --radius (and --g) for SI"
    add_units_options(p)
    p.add_argument("--dps", type=int, default=16, help="significant digits, all proven (16)")
    add_output_options(p, "csv (default), json, markdown; with --output, its extension")
    p.set_defaults(handler=run)


def run(args: argparse.Namespace) -> int:
    """Print (or write) E, p, q of the state of `args`."""
    fmt = output_format(args, "csv")
    dps = check_dps(args.dps, "--dps")
    if args.g_over_r.strip() != "1":
        raise ParameterError("--g-over-r", args.g_over_r, "1 (give --radius and --g for SI units)")
    units = units_from_args(args)
    disk = disk_from_args(args)

    import flint
    import mpmath

    from ..integrability.integrals import integrals
    from ..state import InitialState

    given = (args.theta0, args.theta_dot0, args.b0, args.v0)
    try:
        state = InitialState(args.theta0, args.b0, args.v0, theta_dot0=args.theta_dot0)
    except ParameterError as exc:
        raise as_option(exc) from None
    result = integrals(disk, state, dps=dps, units=units)
    doc = result.to_dict()
    meta = {
        "version": __version__,
        "disk": disk.describe(),
        "state": dict(zip(("theta0", "theta_dot0", "b0", "v0"), given, strict=True)),
        "units": doc["units"] if not units.is_si else {**units.describe(), **doc["units"]},
        "method": "heun basis (b1, b2) and the Wronskian projection of the state, energy from "
        "the derived Lagrangian; ball arithmetic (heundisk.integrals)",
        "dps": dps,
        "guarantee": doc["guarantee"],
        "backends": {"mpmath": mpmath.__version__, "python-flint": flint.__version__},
    }
    if fmt == "json":
        text = json_document(meta, "integrals", {c: json_cell(doc[c]) for c in COLUMNS})
    else:
        text = render(list(COLUMNS), [[doc[c] for c in COLUMNS]], fmt)
        if fmt == "markdown":  # as table, steady and motion: the units under the table
            text += units_line({c: result.unit(c) for c in COLUMNS})
    write_output(args, text)
    return 0
