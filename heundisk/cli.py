"""The ``heundisk`` command line.

Subcommands register themselves in :data:`COMMANDS`; each imports its heavy dependencies (sympy,
scipy, matplotlib) inside its handler, so that ``heundisk --help`` stays instant. Data go to stdout
or ``--output``; diagnostics to stderr; usage errors exit with status 2 and one line on stderr.
"""

from __future__ import annotations

import argparse
import sys
from collections.abc import Callable, Sequence

from . import __version__
from .errors import HeundiskError
from .output import FORMATS, render

__all__ = ["build_parser", "main"]


def _add_disks(sub: argparse._SubParsersAction) -> None:
    p = sub.add_parser("disks", help="list the preset disks with alpha, beta, e, gamma, delta")
    p.add_argument("--dps", type=int, default=16, help="digits of the rounded values (default 16)")
    p.add_argument("--format", choices=FORMATS, default="markdown", help="output format")
    p.add_argument("--e", default=None, help="thickness ratio of the 'cylinder' preset (3/10)")
    p.set_defaults(handler=_cmd_disks)


def _cmd_disks(args: argparse.Namespace) -> int:
    import mpmath

    from ._numbers import check_dps
    from .parameters import PRESETS, Disk

    dps = check_dps(args.dps, "--dps")
    columns = ["disk", "alpha", "beta", "e", "gamma", "delta", "gamma_exact", "delta_exact"]
    rows = []
    for name in PRESETS:
        disk = Disk.preset(name, e=args.e) if name == "cylinder" else Disk.preset(name)
        num = disk.numeric(dps)
        with mpmath.workdps(dps):
            cells = [
                mpmath.nstr(mpmath.mpf(q.numerator) / q.denominator, dps)
                for q in (disk.alpha, disk.beta, disk.e)
            ]
            cells += [mpmath.nstr(num.gamma, dps), mpmath.nstr(num.delta, dps)]
        rows.append([name, *cells, str(disk.gamma), str(disk.delta)])
    meta = {"version": __version__, "dps": dps}
    sys.stdout.write(render(columns, rows, args.format, meta))
    return 0


def _add_verify_paper(vsub: argparse._SubParsersAction) -> None:
    p = vsub.add_parser(
        "paper",
        help="check every numbered equation of the paper against the sympy derivation",
        description="Check the paper's printed equations (1)-(24) and its Frobenius coefficients "
        "against the derivation from the rigid body; print the verdicts.",
    )
    p.add_argument("--format", choices=("markdown", "json"), default="markdown")
    p.add_argument("--dps", type=int, default=50, help="digits of the numeric checks (default 50)")
    p.set_defaults(handler=_cmd_verify_paper)


def _cmd_verify_paper(args: argparse.Namespace) -> int:
    from ._numbers import check_dps

    dps = check_dps(args.dps, "--dps")
    from .equations.paper import STATUSES, check_paper, render_paper_report  # imports sympy

    entries = check_paper(dps)
    sys.stdout.write(render_paper_report(entries, args.format))
    return 0 if all(e.status in STATUSES for e in entries) else 1


# `heundisk verify WHAT`: each function adds one WHAT (a sub-subcommand) to this list
VERIFY_COMMANDS: list[Callable[[argparse._SubParsersAction], None]] = [_add_verify_paper]


def _add_verify(sub: argparse._SubParsersAction) -> None:
    p = sub.add_parser("verify", help="machine checks: `verify paper`")
    vsub = p.add_subparsers(dest="verify_what", metavar="WHAT")

    def usage(args: argparse.Namespace) -> int:
        p.print_help(sys.stderr)
        return 2

    p.set_defaults(handler=usage)
    for add in VERIFY_COMMANDS:
        add(vsub)


COMMANDS: list[Callable[[argparse._SubParsersAction], None]] = [_add_disks, _add_verify]


def build_parser() -> argparse.ArgumentParser:
    """The argument parser of ``heundisk`` (``prog="heundisk"``).

    Examples
    --------
    >>> build_parser().parse_args(["disks", "--dps", "30"]).dps
    30
    """
    parser = argparse.ArgumentParser(
        prog="heundisk",
        description="Special-function solutions of the Euler's disk equation (21) for b(theta).",
    )
    parser.add_argument("--version", action="version", version=f"heundisk {__version__}")
    sub = parser.add_subparsers(dest="command", metavar="COMMAND")
    for add in COMMANDS:
        add(sub)
    return parser


def main(argv: Sequence[str] | None = None) -> int:
    """Run the command line; return the exit status (0 ok, 1 failed check, 2 usage error).

    Examples
    --------
    >>> main(["disks", "--format", "csv", "--dps", "5"])  # doctest: +ELLIPSIS
    disk,alpha,beta,e,gamma,delta,gamma_exact,delta_exact
    thin,0.25,0.5,0.0,3.3333,0.0,10/3,0
    ...
    0
    """
    parser = build_parser()
    args = parser.parse_args(argv)
    if not hasattr(args, "handler"):
        parser.print_help(sys.stderr)
        return 2
    try:
        return int(args.handler(args))
    except HeundiskError as exc:
        print(f"heundisk: error: {exc}", file=sys.stderr)
        return 2
    except BrokenPipeError:  # `heundisk table ... | head` is normal use
        return 0
