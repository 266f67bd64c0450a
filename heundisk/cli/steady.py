"""``heundisk steady``: the steady motions (circles, straight rolling) on the command line.

The heavy imports (the steady package pulls in flint) happen inside the handler.
"""

from __future__ import annotations

import argparse
import sys
from collections.abc import Sequence

from .. import __version__
from ..core.numbers import check_dps, to_fraction
from ..errors import ParameterError
from ..output import FORMATS, json_cell, render, units_line
from ..tilt import HALF_PI, format_tilt, read
from .options import (
    add_disk_options,
    add_units_options,
    disk_from_args,
    motion_units_from_args,
    units_from_args,
)

__all__ = ["add"]


def add(sub: argparse._SubParsersAction) -> None:
    """Register ``heundisk steady`` on the subcommand action `sub`.

    Examples
    --------
    >>> from heundisk.cli import build_parser
    >>> build_parser().parse_args(["steady", "--theta", "1.2", "--b", "-1/3"]).b
    '-1/3'
    """
    p = sub.add_parser(
        "steady",
        help="steady motions (circles, straight rolling): rates, stability, nutation, radii",
        description="Steady motions (constant tilt) of the disk at tilt --theta, given the "
        "precession rate --b, the rolling rate --v0 = dpsi/dt (the contact point moves at "
        "r|dpsi/dt|) or the contact-circle radius --circle-radius; or the critical rolling rate "
        "of straight rolling (--critical). One row per steady motion: "
        "theta,b,v0,omega2,stable,contact_radius,cm_radius,spin (rates in sqrt(g/r), lengths "
        "in r; omega2 > 0 is a stable nutation of angular frequency sqrt(omega2); spin is the "
        "spin about the axis Omega3 = dpsi/dt + dphi/dt cos(theta), whose sign can differ from "
        "v0's). The units are in the JSON meta and under the Markdown table. Every digit is "
        "proven by ball arithmetic on the derived closed forms. With --bifurcation instead: the "
        "energy-momentum table, the steady motions of the disk as points (p, q, E) of the first "
        "integrals (b = p b1 + q b2, E the energy), one row per motion: "
        "family,theta,b,v0,p,q,energy,omega2,stable (families: circles at five tilts, straight "
        "rolling, and spinning at the straight-rolling tilt; the half b > 0, the time reversal "
        "maps (p, q) to (-p, -q)); `heundisk plot bifurcation` draws it.",
    )
    add_disk_options(p)
    p.add_argument(
        "--theta",
        default=None,
        help="tilt of the axis from the vertical, (0, pi/2]; (0, pi) for e = 0",
    )
    what = p.add_mutually_exclusive_group(required=True)
    what.add_argument("--b", default=None, help="precession rate dphi/dt (v0 follows, unique)")
    what.add_argument("--v0", default=None, help="rolling rate dpsi/dt (every b: zero, one or two)")
    what.add_argument(
        "--circle-radius",
        dest="circle_radius",
        default=None,
        help="radius of the circle traced by the contact point, in r (in m with --radius)",
    )
    what.add_argument(
        "--critical",
        action="store_true",
        help="the rolling rate dpsi/dt above which straight rolling is stable (--theta not needed)",
    )
    what.add_argument(
        "--bifurcation",
        action="store_true",
        help="the energy-momentum table: every family of steady motions with its integrals "
        "p, q, E and stability (--theta not needed; see --points)",
    )
    p.add_argument(
        "--points",
        type=int,
        default=None,
        help="with --bifurcation: steady motions per curve, in [2, 10000] (24)",
    )
    p.add_argument(
        "--g-over-r",
        dest="g_over_r",
        default="1",
        help="g/r (default 1); deprecated, give --radius (and --g) for SI",
    )
    add_units_options(p)  # --radius [--g]: rates in rad/s, omega2 in 1/s^2, radii in m
    p.add_argument("--dps", type=int, default=16, help="significant digits, all correct (16)")
    p.add_argument("--format", choices=FORMATS, default="csv", help="csv (default), json, markdown")
    p.set_defaults(handler=run)


def _si_units_meta(units) -> dict[str, object]:
    d = units.describe()
    d.update({"b": "rad/s", "v0": "rad/s", "v0_critical": "rad/s", "omega2": "1/s^2"})
    d["spin"] = "rad/s"
    d.update({"contact_radius": "m", "cm_radius": "m", "circle_radius": "m"})
    return d


def run(args: argparse.Namespace) -> int:
    """Print the steady motions of `args` (or the critical rolling rate of straight rolling)."""
    import flint
    import mpmath

    from .. import steady

    dps = check_dps(args.dps, "--dps")
    units = units_from_args(args)
    disk = disk_from_args(args)
    # the units of the library calls: SI, or (deprecated) --g-over-r as Units(radius=1, g=G)
    calc = motion_units_from_args(args)
    G = calc.g_over_r
    meta = {
        "version": __version__,
        "disk": disk.describe(),
        "g_over_r": str(G),
        "units": _si_units_meta(units)
        if units.is_si
        else "lengths in r, rates in sqrt(g/r) with g/r = g_over_r",
        "method": "closed forms of heundisk.equations.steady, evaluated in ball arithmetic",
        "dps": dps,
        "backends": {"mpmath": mpmath.__version__, "python-flint": flint.__version__},
    }
    if args.bifurcation:
        return _bifurcation(args, disk, units, G, meta)
    if args.points is not None:
        raise ParameterError("--points", args.points, "given only with --bifurcation")
    if args.critical:
        if args.theta is not None:
            raise ParameterError(
                "--theta", args.theta, "not given with --critical (the tilt is tan theta = 2/e)"
            )
        theta = steady.straight_rolling_tilt(disk, dps=dps)
        vc = steady.critical_spin(disk, units=calc, dps=dps)
        cells = [format_tilt(theta, dps, disk.e == 0), mpmath.nstr(vc, dps)]
        text = render(["theta", "v0_critical"], [cells], args.format, meta)
        sys.stdout.write(text + _units_line(args.format, units, G, critical=True))
        return 0
    if args.theta is None:
        raise ParameterError("--theta", "nothing", "given (a tilt in (0, pi/2]) unless --critical")
    steady.read_tilt(disk, args.theta, 20, "--theta")  # the one-line range error first
    circle = args.circle_radius
    if circle is not None:
        circle = to_fraction(circle, "--circle-radius")  # in m with --radius

    motions: Sequence[steady.SteadyMotion]
    if args.b is not None:
        motions = [steady.from_b(disk, args.theta, args.b, units=calc, dps=dps)]
    elif args.v0 is not None:
        motions = steady.from_v0(disk, args.theta, args.v0, units=calc, dps=dps)
    else:
        motions = steady.from_circle(disk, args.theta, circle, units=calc, dps=dps)
    rows = [m.cells() for m in motions]
    for m, row in zip(motions, rows, strict=True):
        row[0] = format_tilt(m.theta, dps, disk.e == 0)  # reads back as a valid tilt
    meta["null"] = "contact_radius, cm_radius: infinite (straight rolling, b = 0)"
    if disk.e != 0 and read(args.theta, "--theta", planar=False) == HALF_PI:
        # a thick disk upright stands on both rims: the closed forms are the one-rim model's
        note = (
            "theta = pi/2: both rims of the thick disk touch the table; omega2 and stable are "
            "those of the one-rim rolling model, whose nutation about pi/2 would go past pi/2 "
            "(into the table)"
        )
        meta["notes"] = [note]
        print(f"heundisk: note: {note}", file=sys.stderr)
    text = render(steady.COLUMNS, rows, args.format, meta, payload_key="motions")
    sys.stdout.write(text + _units_line(args.format, units, G))
    return 0


def _units_line(fmt: str, units, G, critical: bool = False) -> str:
    """The units under a Markdown table (CSV keeps its header alone; JSON has ``meta.units``)."""
    if fmt != "markdown":
        return ""
    rate = "rad/s" if units.is_si else "sqrt(g/r)" if G == 1 else f"sqrt(g/r) with g/r = {G}"
    if critical:
        return units_line({"theta": "rad", "v0_critical": rate})
    square = "1/s^2" if units.is_si else "g/r" if G == 1 else "that unit squared"
    length = "m" if units.is_si else "r"
    of = {"theta": "rad", "b": rate, "v0": rate, "omega2": square}
    of |= {"contact_radius": length, "cm_radius": length, "spin": rate}
    return units_line(of)


def _bifurcation(args: argparse.Namespace, disk, units, G, meta: dict) -> int:
    """``steady --bifurcation``: the table of :func:`heundisk.integrability.bifurcation`."""
    from ..integrability.bifurcation import COLUMNS, bifurcation

    if args.theta is not None:
        raise ParameterError(
            "--theta", args.theta, "not given with --bifurcation (the tilts are the table's)"
        )
    if G != 1 and not units.is_si:
        raise ParameterError(
            "--g-over-r",
            args.g_over_r,
            "not given with --bifurcation (give --radius [--g] for SI)",
        )
    points = 24 if args.points is None else args.points
    if not 2 <= points <= 10_000:
        raise ParameterError("--points", points, "an integer in [2, 10000]")
    data = bifurcation(disk, points=points, units=units, dps=args.dps)
    # omega2 as in the rest of `steady` (1/s^2 in SI; rad^2/s^2 is the same unit)
    of = {c: "1/s^2" if c == "omega2" and units.is_si else data.unit(c) for c in COLUMNS}
    if units.is_si:
        described: object = {
            **units.describe(),
            **{c: of[c] for c in ("b", "v0", "p", "q", "energy", "omega2")},
        }
    else:
        described = "dimensionless: rates, p and q in sqrt(g/r), energy in M g r"
    meta = {
        **meta,
        "units": described,
        "method": "steady motions from the closed forms of heundisk.equations.steady (proven "
        "stability); p, q, E from heundisk.integrals (proven balls)",
        "tilts": data.tilts,
        "points": [
            {k: json_cell(v, text=k == "name") for k, v in vars(pt).items()} for pt in data.points
        ],
    }
    rows = [r.cells() for r in data.rows]
    text = render(COLUMNS, rows, args.format, meta, text_columns=("family",))
    if args.format == "markdown":
        text += units_line(of, skip=("family", "stable"))
    sys.stdout.write(text)
    return 0
