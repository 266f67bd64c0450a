"""``heundisk plot KIND``: the figures (planar, table, motion, steady, bifurcation).

Each kind is one function in :data:`PLOT_KINDS` that registers it on the kinds action; its
handler checks ``--out`` (:func:`heundisk.plots.check_figure_path`) before the work and saves
with :func:`heundisk.plots.save_figure` (atomic, reproducible). matplotlib is imported by
:mod:`heundisk.plots`, inside the handlers.
"""

from __future__ import annotations

import argparse
import sys
from collections.abc import Callable

from ..core.numbers import check_dps
from ..errors import ParameterError
from ..grid import parse_grid
from ..plots import SCALES  # light: heundisk.plots imports matplotlib inside its functions
from .motion import motion_from_args, warn
from .options import (
    Parser,
    add_disk_options,
    add_solution_options,
    add_state_options,
    add_units_options,
    disk_from_args,
    solution_from_args,
    units_from_args,
)

__all__ = ["PLOT_GRID", "PLOT_KINDS", "add", "parse_size", "parse_ylim"]

# 5 degrees to 90 degrees in steps of 1 degree: away from theta = 0, where b2 ~ theta^-2
PLOT_GRID = "pi/36:pi/2:86"


def _wrote(path: str) -> int:
    print(f"heundisk: wrote {path}", file=sys.stderr)
    return 0


def _check_points(points: int, low: int, high: int) -> None:
    if not low <= points <= high:
        raise ParameterError("--points", points, f"an integer in [{low}, {high}]")


def _number(text: str, option: str, allowed: str, whole: str) -> float:
    """`text`, one part of the option's value `whole` (echoed whole in the error), as a float."""
    import math

    try:
        x = float(text)
    except ValueError:
        raise ParameterError(option, whole, allowed) from None
    if not math.isfinite(x):
        raise ParameterError(option, whole, allowed)
    return x


def parse_ylim(text: str) -> tuple[str | None, float, float]:
    """``[PANEL:]LOW,HIGH`` as (panel letter or None for every panel, low, high).

    Examples
    --------
    >>> parse_ylim("-5,5"), parse_ylim("b:0,1e3")
    ((None, -5.0, 5.0), ('b', 0.0, 1000.0))
    """
    allowed = "[PANEL:]LOW,HIGH with LOW < HIGH (PANEL a letter: a, b, ...)"
    panel, _, rest = text.rpartition(":")
    if panel and not (len(panel) == 1 and panel.isalpha()):
        raise ParameterError("--ylim", text, allowed)
    parts = rest.split(",")
    if len(parts) != 2:
        raise ParameterError("--ylim", text, allowed)
    low, high = (_number(x, "--ylim", allowed, text) for x in parts)
    if not low < high:
        raise ParameterError("--ylim", text, allowed)
    return (panel.lower() or None, low, high)


def parse_size(text: str) -> tuple[float, float]:
    """``WIDTH,HEIGHT`` in inches, each in [1, 50].

    Examples
    --------
    >>> parse_size("7,4.5")
    (7.0, 4.5)
    """
    allowed = "WIDTH,HEIGHT in inches, each in [1, 50]"
    parts = text.replace("x", ",").split(",")
    if len(parts) != 2:
        raise ParameterError("--size", text, allowed)
    w, h = (_number(x, "--size", allowed, text) for x in parts)
    if not (1 <= w <= 50 and 1 <= h <= 50):
        raise ParameterError("--size", text, allowed)
    return (w, h)


def _add_figure_options(q: argparse.ArgumentParser, default_size: str, panels: str) -> None:
    """``--ylim``, ``--dpi``, ``--size``: the options every plot kind takes."""
    q.add_argument(
        "--ylim",
        action="append",
        default=None,
        metavar="[PANEL:]LOW,HIGH",
        help=f"y range of every panel, or of one ({panels}); repeat for several panels",
    )
    q.add_argument("--dpi", type=int, default=200, help="resolution of a PNG, in [20, 2400] (200)")
    q.add_argument(
        "--size", default=None, metavar="W,H", help=f"figure size in inches ({default_size})"
    )


def _figure_args(
    args: argparse.Namespace, panels: str = "a"
) -> tuple[tuple[float, float] | None, list]:
    """(size, ylims) of `args`, checked before the work; `panels`: the figure's panel letters."""
    if not 20 <= args.dpi <= 2400:
        raise ParameterError("--dpi", args.dpi, "an integer in [20, 2400]")
    size = parse_size(args.size) if args.size is not None else None
    ylims = [parse_ylim(t) for t in args.ylim or ()]
    for text, (panel, _, _) in zip(args.ylim or (), ylims, strict=True):
        if panel is not None and panel not in panels:
            raise ParameterError("--ylim", text, f"a panel among {', '.join(panels)}")
    return size, ylims


def _save(fig, args: argparse.Namespace, ylims: list) -> int:
    from ..plots import apply_ylim, save_figure

    apply_ylim(fig, ylims)
    save_figure(fig, args.out, dpi=args.dpi)  # in the house style: TrueType fonts in PDF
    return _wrote(args.out)


def _add_planar(kinds: argparse._SubParsersAction) -> None:
    q = kinds.add_parser(
        "planar", help="b1, b2 of planar bodies, planar vs thick, method agreement"
    )
    q.add_argument("--out", default="planar.png", help="file: .png, .pdf or .svg (planar.png)")
    q.add_argument("--points", type=int, default=400, help="points per curve (400)")
    q.add_argument("--dps", type=int, default=30, help="precision of the agreement panel (30)")
    _add_figure_options(q, "7.2,5.6", "a, b, c, d")
    q.set_defaults(handler=_run_planar)


def _run_planar(args: argparse.Namespace) -> int:
    from ..plots import check_figure_path, planar_figure

    dps = check_dps(args.dps, "--dps")
    _check_points(args.points, 2, 100_000)
    size, ylims = _figure_args(args, "abcd")
    check_figure_path(args.out)  # before the work, not after it
    return _save(planar_figure(points=args.points, digits_dps=dps, size=size), args, ylims)


def _add_table(kinds: argparse._SubParsersAction) -> None:
    q = kinds.add_parser(
        "table",
        help="b, db/dtheta or v0 of several disks or solutions on one axis",
        description="Draw one column of `heundisk table` for several disks (--disk thin,hoop) "
        "or solutions (--solution regular,log), or for a state; the options are those of "
        "`table`.",
    )
    add_disk_options(q)
    add_solution_options(q)
    q.add_argument("--theta", default=PLOT_GRID, help=f"grid (default {PLOT_GRID})")
    q.add_argument(
        "--method", choices=("heun", "hypergeometric", "ode"), default="heun", help="method"
    )
    q.add_argument("--dps", type=int, default=16, help="digits of the computed values (16)")
    q.add_argument("--y", choices=("b", "db_dtheta", "v0"), default="b", help="column (b)")
    q.add_argument(
        "--scale",
        choices=SCALES,
        default="auto",
        help="auto (default): b1 as it is, b2 and states times sin^2(theta) (db/dtheta: "
        "sin^3) on their own panel, finite at theta = 0; sin2: every curve so; symlog: a "
        "symmetric-log axis; none: linear, as computed",
    )
    q.add_argument("--out", default="table.png", help="file: .png, .pdf or .svg (table.png)")
    _add_figure_options(q, "5,3.6; 8.4,3.6 with two panels", "a, b with two panels")
    add_units_options(q)
    # several disks or solutions: comma-separated lists (the readers of `table` take one)
    for action in q._actions:
        if action.dest == "disk":
            action.help = "presets, comma-separated: thin,hoop,euler-toy"
        if action.dest == "solution":
            action.choices = None
            action.help = "regular, log or both: regular,log"
    q.set_defaults(handler=_run_table)


def _run_table(args: argparse.Namespace) -> int:
    from ..plots import check_figure_path, table_figure
    from ..solving.front import solve

    dps = check_dps(args.dps, "--dps")
    units = units_from_args(args)
    size, ylims = _figure_args(args, "ab")
    check_figure_path(args.out)
    presets = [d.strip() for d in args.disk.split(",")] if args.disk else [None]
    names = [s.strip() for s in args.solution.split(",")] if args.solution else [None]
    for name in names:
        if name not in (None, "regular", "log"):
            raise ParameterError("--solution", args.solution, "regular, log or regular,log")
    thetas = parse_grid(args.theta, dps + 10)
    curves = []
    for preset in presets:
        for name in names:
            one = argparse.Namespace(**{**vars(args), "disk": preset, "solution": name})
            disk = disk_from_args(one)
            solution = solution_from_args(one)
            table = solve(disk, thetas, solution=solution, method=args.method, dps=dps, units=units)
            label = disk.name or repr(disk)
            if isinstance(solution, str):
                label += ", b₁" if solution == "regular" else ", b₂"
            curves.append((label, table))
    fig = table_figure(curves, y=args.y, scale=args.scale, units=units, size=size)
    return _save(fig, args, ylims)


def _add_motion(kinds: argparse._SubParsersAction) -> None:
    q = kinds.add_parser(
        "motion",
        help="theta(t), dphi/dt, dpsi/dt, the contact path and N(t) of one state",
        description="The motion of one state: (a) the tilt theta(t) with its turning points, "
        "(b) the precession rate dphi/dt, (c) the rolling rate dpsi/dt, (d) the path of the "
        "contact point, (e) the normal force N(t); the nutation period and the range of theta "
        "under the title. Dimensionless (r = g = M = 1) unless --g-over-r is given, or SI with "
        "--radius and --g (times in s, rates in rad/s, lengths in m; N in newtons with --mass, "
        "else in M g).",
    )
    add_disk_options(q)
    add_state_options(q, required=False)
    add_units_options(q)
    q.add_argument("--out", default="motion.png", help="file: .png, .pdf or .svg (motion.png)")
    q.add_argument("--periods", type=int, default=3, help="nutation periods shown (3)")
    q.add_argument("--points", type=int, default=600, help="points per curve (600)")
    _add_figure_options(q, "8.4,7.2", "a: theta, b: dphi/dt, c: dpsi/dt, d: x2, e: N")
    q.set_defaults(handler=_run_motion)


def _run_motion(args: argparse.Namespace) -> int:
    from ..plots import check_figure_path, motion_figure

    _check_points(args.points, 2, 100_000)
    if not 1 <= args.periods <= 1000:
        raise ParameterError("--periods", args.periods, "an integer in [1, 1000]")
    size, ylims = _figure_args(args, "abcde")
    args.dps = 16
    units = units_from_args(args)
    mo = motion_from_args(args, units)  # in SI: g/r in s^-2, so times in s and rates in rad/s

    check_figure_path(args.out)
    fig = motion_figure(mo, periods=args.periods, points=args.points, units=units, size=size)
    code = _save(fig, args, ylims)
    warn(mo, units)
    return code


def _add_steady(kinds: argparse._SubParsersAction) -> None:
    q = kinds.add_parser(
        "steady",
        help="stability diagram of circular rolling: b against theta, stable/unstable regions",
    )
    add_disk_options(q)
    q.add_argument("--out", default="steady.png", help="file: .png, .pdf or .svg (steady.png)")
    q.add_argument("--points", type=int, default=400, help="grid points per axis (400)")
    _add_figure_options(q, "6.4,4.6", "a; the default b range is -3,3 in sqrt(g/r)")
    add_units_options(q)  # the b axis and the critical rolling rate in rad/s
    q.set_defaults(handler=_run_steady)


def _run_steady(args: argparse.Namespace) -> int:
    from ..plots import check_figure_path, steady_figure

    _check_points(args.points, 20, 4000)
    disk = disk_from_args(args)
    units = units_from_args(args)
    size, ylims = _figure_args(args, "a")
    check_figure_path(args.out)
    # the stability regions are sampled over the b range shown: --ylim sets it (in the axis's
    # unit); the default is 3 sqrt(g/r) in any units
    default = 3.0 * float(units.factor("rate", dps=17))
    b_max = max((max(abs(lo), abs(hi)) for _, lo, hi in ylims), default=default)
    fig = steady_figure(disk, points=args.points, b_max=b_max, units=units, size=size)
    return _save(fig, args, ylims)


def _add_bifurcation(kinds: argparse._SubParsersAction) -> None:
    q = kinds.add_parser(
        "bifurcation",
        help="energy-momentum diagram: the steady motions in the (p, q) and (p, E) planes",
        description="The steady motions of the disk as curves in the planes of the first "
        "integrals (p, q) and (p, E) (b = p b1 + q b2, E the energy): circles at five tilts, "
        "straight rolling and the spinning family at the straight-rolling tilt; solid where "
        "stable (omega2 > 0: Lyapunov stable), dashed/dotted where not; the rest state and the "
        "critical rolling rate marked. The data: `heundisk steady --bifurcation`.",
    )
    add_disk_options(q)
    q.add_argument(
        "--out", default="bifurcation.png", help="file: .png, .pdf or .svg (bifurcation.png)"
    )
    q.add_argument("--points", type=int, default=40, help="steady motions per curve (40)")
    _add_figure_options(q, "7.6,3.9", "a: q, b: E")
    add_units_options(q)  # p, q in rad/s, E in J (J/kg without --mass)
    q.set_defaults(handler=_run_bifurcation)


def _run_bifurcation(args: argparse.Namespace) -> int:
    from ..plots import bifurcation_figure, check_figure_path

    _check_points(args.points, 2, 10_000)
    disk = disk_from_args(args)
    units = units_from_args(args)
    size, ylims = _figure_args(args, "ab")
    check_figure_path(args.out)
    fig = bifurcation_figure(disk, points=args.points, units=units, size=size)
    return _save(fig, args, ylims)


# `heundisk plot KIND`: each function adds one KIND to this list
PLOT_KINDS: list[Callable[[argparse._SubParsersAction], None]] = [
    _add_planar,
    _add_table,
    _add_motion,
    _add_steady,
    _add_bifurcation,
]


def add(sub: argparse._SubParsersAction) -> None:
    """Register ``heundisk plot`` and its kinds on the subcommands `sub`."""
    p = sub.add_parser(
        "plot", help="figures: planar limit, table columns, motion, steady rolling, bifurcation"
    )
    kinds = p.add_subparsers(dest="kind", metavar="KIND", parser_class=Parser, required=True)
    for add_kind in PLOT_KINDS:
        add_kind(kinds)
