"""The options the commands share, and the one way each is read.

Every command module builds its parser from these groups and reads them back with the matching
reader, so that an option means the same thing on every command:

- the parser class :class:`Parser`: usage errors are one line, exit 2, and one rule for negative
  numbers (:data:`NEGATIVE_NUMBER`): an argument that starts with ``-`` and then a digit, ``.``
  and a digit, ``(`` or ``pi`` is a value, on every option of every command (``--v0 -pi``,
  ``--b -1/3``, ``--theta-dot0 -1e-3``), as ``--v0=-pi`` always was;
- the disk (:func:`add_disk_options`, :func:`disk_from_args`): a preset or alpha/beta/e;
- the solution of ``table`` and its kin (:func:`add_solution_options`,
  :func:`solution_from_args`): b1, b2 or an initial state θ0, b0, v0;
- the state of a motion (:func:`add_state_options`): θ0, θ̇0, b0, v0 and ``--g-over-r``
  (deprecated: ``--radius/--g``);
- the units (:func:`add_units_options`, :func:`units_from_args`, :func:`motion_units_from_args`,
  :func:`g_over_r_from_args`): ``--radius [--g] [--mass]``, on every command that computes
  physics; ``--radius`` alone means standard gravity;
- the output (:func:`add_output_options`, :func:`output_format`, :func:`write_output`):
  ``--format`` and ``--output``; the format of a file follows its extension unless ``--format``
  says otherwise, a conflict is a usage error (:func:`heundisk.output.format_for_output`), and a
  path that cannot be written is refused before any work (:func:`heundisk.output.check_writable`);
- the names in errors (:data:`OPTION_NAMES`, :func:`as_option`): a library error names a Python
  parameter (``theta_dot0``); the command line names the option (``--theta-dot0``).

Only light modules are imported here (no flint, sympy, scipy or matplotlib), so that building
the parser, ``heundisk --help``, stays fast.
"""

from __future__ import annotations

import argparse
import re
import sys
from fractions import Fraction
from typing import TYPE_CHECKING, Any

from ..core.numbers import to_fraction
from ..errors import InternalError, ParameterError
from ..output import FORMATS, check_writable, format_for_output, write_atomically
from ..parameters import Disk
from ..units import Units

if TYPE_CHECKING:
    from ..solving.front import InitialState

__all__ = [
    "DEFAULT_DISK",
    "NEGATIVE_NUMBER",
    "OPTION_NAMES",
    "Parser",
    "add_disk_options",
    "add_output_options",
    "add_solution_options",
    "add_state_options",
    "add_units_options",
    "as_option",
    "disk_from_args",
    "g_over_r_from_args",
    "motion_units_from_args",
    "output_format",
    "read_number",
    "solution_from_args",
    "units_from_args",
    "write_output",
]

# argparse's own test (-1, -1.5) misses ratios, exponents and expressions in pi; no option of
# heundisk starts with a dash and a digit, "(" or "pi", so such an argument is always a value
NEGATIVE_NUMBER = re.compile(r"^-(?:\d|\.\d|\(|pi\b)")


class Parser(argparse.ArgumentParser):
    """An argparse parser whose usage errors are one line on stderr, exit status 2.

    Every parser of the command line is one (``add_subparsers(parser_class=Parser)``), so the
    negative-number rule holds for every option of every command, also of those registered
    later.

    Examples
    --------
    >>> p = Parser(prog="x")
    >>> _ = p.add_argument("--v0")
    >>> p.parse_args(["--v0", "-pi/2"]).v0
    '-pi/2'
    """

    def __init__(self, *args: Any, **kwargs: Any) -> None:
        super().__init__(*args, **kwargs)
        self._negative_number_matcher = NEGATIVE_NUMBER

    def error(self, message: str):
        """Print the usage error as one line and exit with status 2."""
        self.exit(2, f"heundisk: error: {message}\n")


# The Python parameter named by a library error -> the option of the command line that gives it
OPTION_NAMES = {
    "alpha": "--alpha",
    "beta": "--beta",
    "e": "--e",
    "disk": "--disk",
    "theta0": "--theta0",
    "theta_dot0": "--theta-dot0",
    "b0": "--b0",
    "v0": "--v0",
    "theta": "--theta",
    "b": "--b",
    "contact_radius": "--circle-radius",
    "radius": "--radius",
    "g": "--g",
    "mass": "--mass",
    "g_over_r": "--g-over-r",
    "t": "--t",
    "dps": "--dps",
}


def as_option(exc: ParameterError) -> ParameterError:
    """The same error, naming the command-line option instead of the Python parameter.

    Examples
    --------
    >>> print(as_option(ParameterError("theta_dot0", "x", "a finite real number")))
    --theta-dot0 must satisfy a finite real number, got x
    """
    return ParameterError(OPTION_NAMES.get(exc.name, exc.name), exc.value, exc.allowed)


def read_number(text: str, option: str) -> Fraction:
    """An option's number, read exactly; errors name `option`.

    Examples
    --------
    >>> read_number("-1/3", "--b0")
    Fraction(-1, 3)
    """
    return to_fraction(text, option)


DEFAULT_DISK = "euler-toy"


def add_disk_options(p: argparse.ArgumentParser) -> None:
    """Add ``--disk`` or ``--alpha --beta [--e]``; read them with :func:`disk_from_args`.

    Examples
    --------
    >>> p = Parser(prog="x")
    >>> add_disk_options(p)
    >>> disk_from_args(p.parse_args(["--disk", "thin"])).name
    'thin'
    """
    g = p.add_argument_group("disk (a preset, or alpha/beta/e; default euler-toy)")
    g.add_argument("--disk", default=None, help="preset: thin, hoop, cylinder, euler-toy, quarter")
    g.add_argument("--alpha", default=None, help="I1/(M r^2), read exactly (7/27, 0.3, 1e-3)")
    g.add_argument("--beta", default=None, help="I3/(M r^2), 0 < beta <= 2 alpha")
    g.add_argument("--e", default=None, help="thickness / rim radius, e >= 0")


def disk_from_args(args: argparse.Namespace) -> Disk:
    """The disk of ``--disk`` or ``--alpha/--beta/--e`` (euler-toy when none is given).

    Examples
    --------
    >>> disk_from_args(argparse.Namespace(disk=None, alpha="1/4", beta="1/2", e=None)).gamma
    Fraction(10, 3)
    """
    try:
        if args.disk is not None:
            if args.alpha is not None or args.beta is not None:
                raise ParameterError("--disk", args.disk, "not given together with --alpha/--beta")
            if args.disk != "cylinder" and args.e is not None:
                raise ParameterError(
                    "--e",
                    args.e,
                    f"only with --disk cylinder or --alpha/--beta (the preset {args.disk!r} "
                    "fixes e)",
                )
            return Disk.preset(args.disk, e=args.e)
        if args.alpha is None and args.beta is None:
            if args.e is not None:
                raise ParameterError(
                    "--e", args.e, "given with --alpha and --beta, or --disk cylinder"
                )
            return Disk.preset(DEFAULT_DISK)
        if args.alpha is None or args.beta is None:
            missing = "--alpha" if args.alpha is None else "--beta"
            raise ParameterError(missing, "nothing", "given whenever --alpha or --beta is")
        return Disk(
            read_number(args.alpha, "--alpha"),
            read_number(args.beta, "--beta"),
            read_number(args.e if args.e is not None else "0", "--e"),
        )
    except ParameterError as exc:
        raise as_option(exc) from None


def add_solution_options(p: argparse.ArgumentParser) -> None:
    """Add ``--solution regular|log`` or a state ``--theta0 --b0 --v0``.

    Read them with :func:`solution_from_args`.

    Examples
    --------
    >>> p = Parser(prog="x")
    >>> add_solution_options(p)
    >>> solution_from_args(p.parse_args(["--solution", "log"]))
    'log'
    >>> solution_from_args(p.parse_args(["--theta0", "1.2", "--b0", "-1/3", "--v0", "-2"])).b0
    Fraction(-1, 3)
    """
    g = p.add_argument_group("solution (b1 by default, b2, or a physical initial state)")
    g.add_argument(
        "--solution",
        choices=("regular", "log"),
        default=None,
        help="regular: b1 (b1 -> 1 as theta -> 0); log: b2 (the logarithmic one)",
    )
    g.add_argument("--theta0", default=None, help="tilt of the initial state (pi/3, 1.2)")
    g.add_argument("--b0", default=None, help="precession rate dphi/dt at theta0")
    g.add_argument("--v0", default=None, help="rolling rate dpsi/dt at theta0")


def solution_from_args(args: argparse.Namespace) -> str | InitialState:
    """``"regular"``, ``"log"`` or the :class:`~heundisk.InitialState` of θ0, b0, v0.

    A state needs all three of ``--theta0 --b0 --v0`` and no ``--solution``.
    """
    state = {"--theta0": args.theta0, "--b0": args.b0, "--v0": args.v0}
    given = [k for k, v in state.items() if v is not None]
    if not given:
        return str(args.solution or "regular")
    if args.solution is not None:
        raise ParameterError("--solution", args.solution, "not given with --theta0/--b0/--v0")
    if len(given) != 3:
        missing = [k for k in state if k not in given]
        raise ParameterError(
            missing[0], "nothing", "given with " + ", ".join(given) + " (a state needs all three)"
        )
    # the front end pulls in flint: imported when a state is read, not when --help is printed
    from ..solving.front import InitialState

    try:
        return InitialState(args.theta0, read_number(args.b0, "--b0"), read_number(args.v0, "--v0"))
    except ParameterError as exc:
        raise as_option(exc) from None


MOTION_STATE_DEFAULTS = {"--theta0": "1.0", "--theta-dot0": "0", "--b0": "1", "--v0": "-2"}


def add_state_options(p: argparse.ArgumentParser, required: bool) -> None:
    """Add the state of a motion ``--theta0 --theta-dot0 --b0 --v0`` and ``--g-over-r``.

    `required`: each must be given (``motion``); else each has a default (``plot motion``).

    Examples
    --------
    >>> p = Parser(prog="x")
    >>> add_state_options(p, required=False)
    >>> p.parse_args(["--theta-dot0", "-1e-3"]).theta_dot0
    '-1e-3'
    """
    g = p.add_argument_group("state (rates in sqrt(g/r), or in rad/s with --radius)")
    helps = {
        "--theta0": "tilt of the axis from the vertical (pi/2 upright)",
        "--theta-dot0": "tilt rate dtheta/dt",
        "--b0": "precession rate dphi/dt",
        "--v0": "rolling rate dpsi/dt (contact speed r|dpsi/dt|)",
    }
    for opt, text in helps.items():
        if required:
            g.add_argument(opt, required=True, help=text)
        else:
            default = MOTION_STATE_DEFAULTS[opt]
            g.add_argument(opt, default=default, help=f"{text} (default {default})")
    g.add_argument(
        "--g-over-r",
        default="1",
        help="g/r in the units of the rates (default 1: dimensionless); deprecated, "
        "give --radius (and --g) for SI",
    )


def add_units_options(p: argparse.ArgumentParser) -> None:
    """Add ``--radius METRES [--g M_PER_S2] [--mass KG]``: SI inputs and outputs when given.

    Every subcommand that computes physics calls this, reads the result with
    :func:`units_from_args` and passes it as ``units=`` to the library, which reads the inputs
    and gives the outputs in those units. ``--radius`` alone means g = 9.80665 m/s²
    (standard gravity); ``--g`` or ``--mass`` without ``--radius`` is a usage error.

    Examples
    --------
    >>> p = Parser(prog="x")
    >>> add_units_options(p)
    >>> units_from_args(p.parse_args(["--radius", "0.05", "--g", "9.8"])).radius
    Fraction(1, 20)
    """
    g = p.add_argument_group(
        "units (dimensionless, r = g = M = 1, unless --radius is given: then SI, "
        "rates in rad/s, times in s, lengths in m, energies in J and forces in N with --mass; "
        "tilts in rad or 85deg)"
    )
    g.add_argument("--radius", default=None, metavar="METRES", help="rim radius r in m: SI units")
    g.add_argument(
        "--g",
        default=None,
        metavar="M_PER_S2",
        help="gravity in m/s^2, with --radius (without it: standard gravity, 9.80665)",
    )
    g.add_argument(
        "--mass",
        default=None,
        metavar="KG",
        help="mass in kg, with --radius (energies in J, forces in N; without it J/kg and M g)",
    )


def units_from_args(args: argparse.Namespace) -> Units:
    """The :class:`~heundisk.units.Units` of ``--radius/--g/--mass`` (errors name the option).

    Dimensionless when none is given, also for a command without these options.

    Examples
    --------
    >>> units_from_args(argparse.Namespace(radius="0.05", g="9.8", mass=None)).is_si
    True
    >>> units_from_args(argparse.Namespace(radius="0.05", g=None, mass=None)).g  # standard
    Fraction(196133, 20000)
    >>> units_from_args(argparse.Namespace()).is_si
    False
    """
    radius, g, mass = (getattr(args, k, None) for k in ("radius", "g", "mass"))
    for opt, value in (("--g", g), ("--mass", mass)):
        if value is not None and radius is None:
            raise ParameterError(
                "--radius", "nothing", f"given with {opt} (SI units: --radius [--g] [--mass])"
            )
    try:
        return Units(radius=radius, g=g, mass=mass)
    except ParameterError as exc:
        raise as_option(exc) from None


def g_over_r_from_args(args: argparse.Namespace, units: Units) -> Fraction:
    """g/r, exactly: from ``--radius/--g`` in SI (in s^-2), else ``--g-over-r``.

    In SI the equations' homogeneity does the rest: with g/r in s^-2 the rates come out in rad/s
    and the times in s; lengths, energies and forces need their own factors.

    Examples
    --------
    >>> g_over_r_from_args(argparse.Namespace(g_over_r="1"), Units(radius="0.05", g="9.8"))
    Fraction(196, 1)
    """
    if units.is_si:
        if args.g_over_r != "1":
            raise ParameterError(
                "--g-over-r",
                args.g_over_r,
                "not given with --radius and --g (g/r follows from them)",
            )
        if units.g is None or units.radius is None:  # is_si promises both
            raise InternalError("SI units without g or radius")
        return units.g / units.radius
    G = read_number(args.g_over_r, "--g-over-r")
    if G <= 0:
        raise ParameterError("--g-over-r", args.g_over_r, "g/r > 0")
    return G


def motion_units_from_args(args: argparse.Namespace) -> Units:
    """The units of ``--radius/--g/--mass``, or of the deprecated ``--g-over-r``.

    ``--g-over-r G`` (rates in the units in which g/r = G, lengths in r, forces in M g) is the
    computation of ``Units(radius=1, g=G)``; it is refused together with ``--radius``.

    Examples
    --------
    >>> motion_units_from_args(argparse.Namespace(g_over_r="4")).g_over_r
    Fraction(4, 1)
    """
    units = units_from_args(args)
    G = g_over_r_from_args(args, units)
    if units.is_si or G == 1:
        return units
    return Units(radius=1, g=G)


def add_output_options(p: argparse.ArgumentParser, format_help: str) -> None:
    """Add ``--format csv|json|markdown`` and ``--output FILE``.

    Read them with :func:`output_format`; write with :func:`write_output`.

    Examples
    --------
    >>> p = Parser(prog="x")
    >>> add_output_options(p, "csv (default), json, markdown")
    >>> output_format(p.parse_args(["--output", "b.md"]), "csv")
    'markdown'
    """
    p.add_argument("--format", choices=FORMATS, default=None, help=format_help)
    p.add_argument("--output", default=None, help="write to FILE (atomically) instead of stdout")


def output_format(args: argparse.Namespace, default: str) -> str:
    """The format of the output: ``--format``, else the ``--output`` extension, else `default`.

    Also refuses, before any work, a conflict of the two (``--format csv --output b.md``) and an
    ``--output`` path that cannot be written; both are usage errors.

    Examples
    --------
    >>> output_format(argparse.Namespace(format=None, output="b.json"), "csv")
    'json'
    >>> output_format(argparse.Namespace(format="csv", output="b.md"), "csv")
    Traceback (most recent call last):
    ...
    heundisk.errors.ParameterError: --format must satisfy the format the extension ...
    """
    fmt = format_for_output(args.format, args.output, default)
    if args.output is not None:
        check_writable(args.output, "--output")
    return fmt


def write_output(args: argparse.Namespace, text: str) -> None:
    r"""`text` to stdout, or to the ``--output`` file atomically.

    Examples
    --------
    >>> write_output(argparse.Namespace(output=None), "theta,b\n")
    theta,b
    """
    if args.output is None:
        sys.stdout.write(text)
    else:
        write_atomically(args.output, text, "--output")
