"""``heundisk motion``: the motion of one state, by quadratures (a summary or a time series).

``plot motion`` (in :mod:`heundisk.cli.plot`) reads its state with :func:`motion_from_args` too.
The heavy imports (the motion package pulls in flint and numpy) happen inside the handlers.
"""

from __future__ import annotations

import argparse
import sys

from .. import __version__
from ..core.numbers import check_dps, to_fraction
from ..errors import ParameterError
from ..output import MOTION_SUMMARY_KEYS, json_cell, json_document, render, units_line
from ..tilt import format_tilt
from ..units import Units
from .options import (
    add_disk_options,
    add_output_options,
    add_state_options,
    add_units_options,
    as_option,
    disk_from_args,
    motion_units_from_args,
    output_format,
    units_from_args,
    write_output,
)

__all__ = ["SUMMARY_KEYS", "add", "motion_from_args", "parse_times", "summary_dict", "warn"]

SUMMARY_KEYS = MOTION_SUMMARY_KEYS  # the one list, in heundisk.output


def add(sub: argparse._SubParsersAction) -> None:
    """Register ``heundisk motion`` on the subcommands `sub`."""
    p = sub.add_parser(
        "motion",
        help="the motion of one state by quadratures: summary or time series",
        description="Energy, turning points, kind, nutation period, advances of the precession "
        "and of the rolling angle (dphi, dpsi), and the extremes of the contact force of one "
        "state (the summary); with --t, the motion at those times. Dimensionless (r = g = M = 1) "
        "unless SI with --radius [--g, default standard gravity] (rates in rad/s, times in s, "
        "lengths in m, energy in J and forces in N with --mass; without --mass energy in J/kg "
        "and forces in M g); "
        "--g-over-r (deprecated) gives rates in the units in which g/r is its value.",
    )
    add_disk_options(p)
    add_state_options(p, required=True)
    add_units_options(p)
    p.add_argument(
        "--dps",
        type=int,
        default=16,
        help="significant digits (default 16; 1 to 10000 are read, but the quadratures stop at "
        "4096 nodes, about 5 per digit on an ordinary nutation: up to about 800 digits, fewer "
        "near a separatrix or a singular point)",
    )
    p.add_argument(
        "--t",
        default=None,
        help="times: START:STOP:N or a comma-separated LIST (t >= 0); without it a summary. "
        "Columns t,theta,theta_dot,phi,psi,x1,x2,normal_force,phi_dot,psi_dot",
    )
    add_output_options(
        p,
        "summary: markdown (default); time series: csv (default); with --output, the format "
        "of its extension .csv/.json/.md",
    )
    p.set_defaults(handler=run)


def parse_times(text: str) -> list:
    """Times from ``START:STOP:N`` or a comma-separated list, as exact Fractions (t ≥ 0).

    Examples
    --------
    >>> [str(t) for t in parse_times("0:1:3")]
    ['0', '1/2', '1']
    >>> parse_times("1,-2")
    Traceback (most recent call last):
    ...
    heundisk.errors.ParameterError: --t must satisfy finite times t >= 0, got -2
    """

    def one(x: str):
        try:
            q = to_fraction(x.strip(), "--t")
        except ParameterError:
            raise ParameterError("--t", x.strip(), "finite times t >= 0") from None
        if q < 0:
            raise ParameterError("--t", x.strip(), "finite times t >= 0")
        return q

    if not isinstance(text, str) or not text.strip():
        raise ParameterError("--t", repr(text), "START:STOP:N or a list of times")
    parts = text.split(":")
    if len(parts) == 3 and "," not in text:
        a, b = one(parts[0]), one(parts[1])
        try:
            n = int(parts[2])
        except ValueError:
            raise ParameterError("--t", text, "START:STOP:N with N an integer >= 1") from None
        if not 1 <= n <= 1_000_000 or (n == 1 and a != b):
            raise ParameterError("--t", text, "START:STOP:N with 2 <= N <= 1000000")
        if n == 1:
            return [a]
        return [a + (b - a) * k / (n - 1) for k in range(n)]
    if len(parts) != 1:
        raise ParameterError("--t", text, "START:STOP:N or a comma-separated list of times")
    return [one(x) for x in text.split(",")]


def motion_from_args(args: argparse.Namespace, units: Units | None = None):
    """The :class:`~heundisk.motion.Motion` of the disk, the state and the units of `args`.

    `units` is ignored (the units are those of `args`: :func:`motion_units_from_args`); the
    parameter is kept for callers.
    """
    from ..motion import Motion
    from ..state import InitialState

    dps = check_dps(args.dps, "--dps")
    units = motion_units_from_args(args)
    disk = disk_from_args(args)
    try:
        state = InitialState(args.theta0, args.b0, args.v0, theta_dot0=args.theta_dot0)
    except ParameterError as exc:
        raise as_option(exc) from None
    return Motion(disk, state, units=units, dps=dps)


def _units_meta(units) -> object:
    if not units.is_si:
        return None
    d = units.describe()
    d.update(
        {
            "theta": "rad",
            "theta_dot": "rad/s",
            "rates": "rad/s",
            "t": "s",
            "period": "s",
            "lengths": "m",
            "drift_velocity": "m/s",
            "energy": "J" if units.mass is not None else "J/kg (no --mass)",
            "forces": "N" if units.mass is not None else "M g (no --mass)",
            "friction_ratio_max": "1",
        }
    )
    return d


def _meta(mo, units=None) -> dict:
    import flint
    import mpmath

    return {
        "version": __version__,
        "disk": mo.disk.describe(),
        "state": mo.state.describe(),
        "g_over_r": str(mo.pot.g_over_r),
        "units": "dimensionless (r = g = M = 1): time in sqrt(r/g), rates in sqrt(g/r), "
        "energy in M g r, forces in M g, lengths in r"
        if mo.pot.g_over_r == 1
        else "rates and times in the units of --g-over-r; energy in M r^2 (those units)^-2, "
        "forces in M g, lengths in r",
        "method": "quadratures on the particular solution b(theta), v0(theta) (solve, heun)",
        "dps": mo.dps,
        "guarantee": "estimated: two nested trapezoidal rules agree to dps digits; turning "
        "points to 2 dps + 20 digits (checked by the last Newton step)",
        "backends": {"mpmath": mpmath.__version__, "python-flint": flint.__version__},
    } | ({} if units is None or not units.is_si else {"units": _units_meta(units)})


def _fmt(x, dps: int):
    import mpmath

    if x is None:
        return None
    if isinstance(x, bool | str):
        return x
    return mpmath.nstr(x, dps)


def summary_dict(mo, units=None) -> dict:
    """The summary of a Motion as strings (``SUMMARY_KEYS``; None where undefined).

    In the units of the Motion (``Motion(..., units=)``); `units` is not used (kept for
    callers).
    """
    s = mo.summary()
    d = s.dps
    D = s.contact_displacement
    vals = {
        "energy": s.energy,
        "theta_min": s.theta_min,
        "theta_max": s.theta_max,
        "period": s.period,
        "delta_phi": s.delta_phi,
        "delta_psi": s.delta_psi,
        "normal_force_min": s.normal_force_min,
        "friction_ratio_max": s.friction_ratio_max,
        "kind": s.kind,
        "lifts_off": s.lifts_off,
        "time_to_theta_min": s.time_to_theta_min,
        "time_to_theta_max": s.time_to_theta_max,
        "time_to_end": s.time_to_end,
        "contact_displacement_x1": None if D is None else D.real,
        "contact_displacement_x2": None if D is None else D.imag,
        "time_to_flat": s.time_to_flat,
        "mean_precession": s.mean_precession,
        "rotation_number_phi": s.rotation_number_phi,
        "rotation_number_psi": s.rotation_number_psi,
        "resonant": s.resonant,
        "rosette_centre_x1": None if s.rosette_centre is None else s.rosette_centre.real,
        "rosette_centre_x2": None if s.rosette_centre is None else s.rosette_centre.imag,
        "rosette_radius": s.rosette_radius,
        "drift_velocity_x1": None if s.drift_velocity is None else s.drift_velocity.real,
        "drift_velocity_x2": None if s.drift_velocity is None else s.drift_velocity.imag,
    }
    out = {k: _fmt(vals[k], d) for k in SUMMARY_KEYS}
    # tilts read back as valid tilts (rounded toward the interior)
    planar = mo.disk.e == 0
    for k in ("theta_min", "theta_max"):
        if vals[k] is not None:
            out[k] = format_tilt(vals[k], d, planar)
    return out


def warn(mo, units=None, series=None) -> None:
    """The warnings and notes of a motion on stderr: its notes, lift-off, the upright reached."""
    import mpmath

    s = mo.summary()
    for text in mo.notes():
        print(f"heundisk: note: {text}", file=sys.stderr)
    if s.lifts_off:
        nmin, unit = s.normal_force_min, mo.unit("normal_force")
        print(
            "heundisk: warning: the normal force becomes negative (min N = "
            f"{mpmath.nstr(nmin, 6)} {unit}): the disk would leave the table, "
            "the rolling model does not hold there",
            file=sys.stderr,
        )
    if series is not None and series.event_time is not None:
        # a time series of a thick disk that reaches the upright, or of a disk that falls
        # flat, stops at the event
        if s.kind == "reaches_upright":
            where = "reaches theta = pi/2"
        elif s.theta_max is None:  # the end is the upper side: a planar disk onto its other face
            where = "lies flat on its other face (theta = pi)"
        else:
            where = "lies flat (theta = 0)"
        print(
            f"heundisk: note: the disk {where} at t = "
            f"{mpmath.nstr(series.event_time, s.dps)}; the series stops there",
            file=sys.stderr,
        )
    elif s.kind == "reaches_upright" and s.time_to_end is not None:
        what = (
            "the second rim touches the table there and the model ends"
            if mo.disk.e != 0
            else "a planar disk goes on through the upright, which is not followed here yet"
        )
        print(
            "heundisk: note: the tilt reaches pi/2 at t = "
            f"{mpmath.nstr(s.time_to_end, s.dps)}; {what}",
            file=sys.stderr,
        )


# summary quantities that are words or flags, not numbers: no unit in the Markdown
_NOT_NUMBERS = ("kind", "lifts_off", "resonant")


def run(args: argparse.Namespace) -> int:
    """Print (or write) the summary, or with ``--t`` the time series, of one state."""
    fmt = output_format(args, "markdown" if args.t is None else "csv")
    units = units_from_args(args)
    mo = motion_from_args(args, units)
    times = parse_times(args.t) if args.t is not None else None
    meta = _meta(mo, units)
    if mo.notes():
        meta["notes"] = mo.notes()  # as on stderr (a key of meta only where there is a note)
    series = None
    if times is None:
        summary = summary_dict(mo, units)
        if fmt == "json":
            payload = {k: json_cell(v, text=k == "kind") for k, v in summary.items()}
            text = json_document(meta, "summary", payload)
        else:
            rows = [
                [k, "" if v is None else str(v).lower() if isinstance(v, bool) else v]
                for k, v in summary.items()
            ]
            columns = ["quantity", "value"]
            if fmt == "markdown":
                # a reader of the Markdown gets each quantity's unit beside it; the CSV keeps
                # its two columns (scripts read them) and the JSON has meta.units
                columns.append("unit")
                for row in rows:
                    row.append("" if row[0] in _NOT_NUMBERS else mo.unit(row[0]))
            text = render(columns, rows, fmt, meta)
    else:
        import mpmath

        from ..motion.trajectory import COLUMNS, RATES

        series = mo.at(times)
        if series.event_time is not None:
            # the JSON says where the rows stop (the time theta reaches pi/2, or 0, in the units
            # of t; the event is named by the kind)
            meta = {
                **meta,
                "event": mo.summary().kind,
                "event_time": json_cell(_fmt(series.event_time, mo.dps)),
            }
        # the rates dphi/dt = b(theta(t)) and dpsi/dt = v0(theta(t)) after the older columns
        names = [*COLUMNS, *RATES]
        cols = [series.columns[c] for c in names]
        rows = [[mpmath.nstr(v, mo.dps) for v in row] for row in zip(*cols, strict=True)]
        text = render(names, rows, fmt, meta)
        if fmt == "markdown":
            text += units_line({k: mo.unit(k) for k in names})
    warn(mo, units, series)
    write_output(args, text)
    return 0
