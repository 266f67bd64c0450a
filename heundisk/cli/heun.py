"""``heundisk heun``: the general Heun function Hℓ(a, q; α, β, γ, δ; z) on the command line.

The computation (heundisk.heun, which pulls in flint) is imported inside the handler.
"""

from __future__ import annotations

import argparse
from typing import Any

from ..errors import ParameterError
from ..output import json_cell, json_document, render
from .options import add_output_options, output_format, write_output

__all__ = ["add", "format_number", "run"]

_OPTIONS = {
    "a": "--a",
    "q": "--q",
    "alpha": "--alpha",
    "beta": "--beta",
    "gamma": "--gamma",
    "delta": "--delta",
    "dps": "--dps",
}


def add(sub: argparse._SubParsersAction) -> None:
    """Register ``heundisk heun`` on the subcommand action `sub`.

    Examples
    --------
    >>> from heundisk.cli import build_parser
    >>> build_parser().parse_args(["heun", "--a", "2", "--q", "-1/3", "--alpha", "1",
    ...     "--beta", "1", "--gamma", "1", "--delta", "1", "--z", "0.5,-3"]).q
    '-1/3'
    """
    p = sub.add_parser(
        "heun",
        help="the general Heun function Hl(a, q; alpha, beta, gamma, delta; z), proven digits",
        description="The local Heun function Hl(a, q; alpha, beta, gamma, delta; z) of DLMF "
        "31.3.1 (Hl(0) = 1), principal branch: continued along the segment [0, z], the plane "
        "cut along [1, inf) and a*[1, inf); the side of a cut is the side z lies on. One row "
        "per z: z,value (and derivative with --derivative). Complex numbers are written as "
        "Python writes them (0.96+0.028j); every digit is proven by ball arithmetic with "
        "rigorous tail bounds.",
    )
    for name in ("a", "q", "alpha", "beta", "gamma", "delta"):
        p.add_argument(
            f"--{name}", required=True, help=f"{name}: a real or complex number (0.3, 1/3, 1+2j)"
        )
    where = p.add_mutually_exclusive_group(required=True)
    where.add_argument("--z", help="comma-separated points, e.g. 0.5,1.5+1e-12j,-3")
    where.add_argument(
        "--path",
        help="comma-separated vertices of a polygon from 0 (e.g. 0.5,1+0.5j,1.5,1-0.5j,0.5): "
        "one row per vertex, the solution continued along the polygon up to it (any branch: "
        "the path may wind around 0, 1 and a)",
    )
    where.add_argument(
        "--connection",
        action="store_true",
        help="print the connection matrix C (y_j = C_1j u_1 + C_2j u_2) between the Frobenius "
        "bases y_1 = Hl, y_2 at 0 and u_1, u_2 at 1 (gamma, delta not integers)",
    )
    p.add_argument(
        "--solution",
        choices=("first", "second"),
        default="first",
        help="first: Hl (default); second: the second solution at 0, z^(1-gamma) Hl(...) or, "
        "for an integer gamma, the logarithmic one (docs/heun.md)",
    )
    p.add_argument("--derivative", action="store_true", help="add the column derivative d/dz")
    p.add_argument("--dps", type=int, default=16, help="significant digits, all proven (16)")
    add_output_options(p, "csv, json, markdown (default: from the --output extension, else csv)")
    p.set_defaults(handler=run)


def format_number(x, dps: int) -> str:
    """A real as a plain number, a complex as Python writes it (without parentheses).

    Both forms are read back by ``complex()`` and ``mpmath.mpmathify``.

    Examples
    --------
    >>> import mpmath
    >>> format_number(mpmath.mpc("0.96", "0.028"), 5), format_number(mpmath.mpf(-2), 5)
    ('0.96+0.028j', '-2.0')
    >>> format_number(mpmath.mpc("1e-30", "-2"), 3)
    '1.0e-30-2.0j'
    """
    import mpmath

    from ..core.numbers import decimal_string

    if isinstance(x, mpmath.mpc):
        re, im = decimal_string(x.real, dps), decimal_string(x.imag, dps)
        sign = "" if im.startswith("-") else "+"
        return f"{re}{sign}{im}j"
    return decimal_string(x, dps)  # not mpf(x): that would round to the current precision


def _renamed(exc: ParameterError) -> ParameterError:
    name = exc.name
    if name.startswith("z"):
        name = "--z" + name[1:]
    elif name.startswith("path"):
        name = "--path" + name[4:]
    return ParameterError(_OPTIONS.get(name, name), exc.value, exc.allowed)


def run(args: argparse.Namespace) -> int:
    """Print Hℓ (and Hℓ') at every point of ``--z``; the options named in errors."""
    try:
        return _heun(args)
    except ParameterError as exc:
        raise _renamed(exc) from None


_FUNCTIONS = {
    "first": "Hl(a, q; alpha, beta, gamma, delta; z), DLMF 31.3.1",
    "second": "the second solution at 0: z^(1-gamma) Hl(a, (a delta + epsilon)(1 - gamma) + q; "
    "alpha + 1 - gamma, beta + 1 - gamma, 2 - gamma, delta; z), DLMF 31.3.2; for gamma = 1, "
    "2, ... kappa Hl log z + z^(1-gamma) (1 + ...) (docs/heun.md)",
}
_BRANCHES = {
    "first": "principal: continuation along [0, z]; cuts [1, inf) and a*[1, inf)",
    "second": "principal: Log z and continuation along [0, z]; cuts (-inf, 0] (none for gamma "
    "= 0, -1, ...), [1, inf) and a*[1, inf)",
}


def _points(text: str, option: str) -> list[str]:
    pts = [z.strip() for z in text.split(",")]
    if not pts or any(not z for z in pts):
        raise ParameterError(option, repr(text), "a comma-separated list of numbers")
    return pts


def _heun(args: argparse.Namespace) -> int:
    from .. import __version__
    from ..core.numbers import check_dps

    dps = check_dps(args.dps, "--dps")
    fmt = output_format(args, "csv")
    pars: Pars = (args.a, args.q, args.alpha, args.beta, args.gamma, args.delta)
    meta: dict[str, object] = {
        "version": __version__,
        "function": _FUNCTIONS[args.solution],
        "parameters": dict(zip(("a", "q", "alpha", "beta", "gamma", "delta"), pars, strict=True)),
        "branch": _BRANCHES[args.solution],
        "dps": dps,
        "guarantee": "proven",
    }
    if args.connection:
        return _connection(args, pars, dps, fmt, meta)
    if args.path is not None:
        zs = _points(args.path, "--path")
        meta["branch"] = "continued from 0 along the polygon 0, " + ", ".join(zs)
        values, derivs = _along_path(args, pars, zs, dps)
    else:
        zs = _points(args.z, "--z")
        values, derivs = _at_points(args, pars, zs, dps)
    rows = []
    for i, z in enumerate(zs):
        row = [z, format_number(values[i], dps)]
        if derivs is not None:
            row.append(format_number(derivs[i], dps))
        rows.append(row)
    columns = ["z", "value"] + (["derivative"] if args.derivative else [])
    if fmt == "json":
        meta["complex"] = 'a column with a complex value holds {"re": x, "im": y} in every row'
        series = {"value": values} | ({"derivative": derivs} if derivs is not None else {})
        cols = {name: _json_column(xs, dps) for name, xs in series.items()}
        zcol = _json_points(zs)
        payload = [
            {"z": zcol[i], **{name: col[i] for name, col in cols.items()}} for i in range(len(zs))
        ]
        write_output(args, json_document(meta, "rows", payload))
        return 0
    write_output(args, render(columns, rows, fmt, meta))
    return 0


Pars = tuple[str, str, str, str, str, str]
Values = tuple[list[Any], list[Any] | None]


def _at_points(args: argparse.Namespace, pars: Pars, zs: list[str], dps: int) -> Values:
    """Values (and derivatives) at every z, on the principal branch."""
    from ..heun import heung, second_solution

    if args.solution == "first":
        return heung(*pars, zs, dps=dps), heung(*pars, zs, 1, dps=dps) if args.derivative else None
    values: list[Any] = []
    derivs: list[Any] | None = [] if args.derivative else None
    for i, z in enumerate(zs):
        try:
            values.append(second_solution(*pars, z, dps=dps))
            if derivs is not None:
                derivs.append(second_solution(*pars, z, 1, dps=dps))
        except ParameterError as exc:
            if exc.name == "z":  # name the point as heung does: --z[i]
                raise ParameterError(f"z[{i}]", exc.value, exc.allowed) from None
            raise
    return values, derivs


def _along_path(args: argparse.Namespace, pars: Pars, zs: list[str], dps: int) -> Values:
    """At each vertex, the solution continued along the polygon 0, zs[0], ..., up to it."""
    from ..heun import heung_path, second_solution_path

    fn = heung_path if args.solution == "first" else second_solution_path
    values = [fn(*pars, zs[: i + 1], dps=dps) for i in range(len(zs))]
    derivs = None
    if args.derivative:
        derivs = [fn(*pars, zs[: i + 1], 1, dps=dps) for i in range(len(zs))]
    return values, derivs


def _connection(
    args: argparse.Namespace, pars: Pars, dps: int, fmt: str, meta: dict[str, object]
) -> int:
    """The 2 x 2 connection matrix: rows u1, u2 (the basis at 1), columns y1, y2 (at 0)."""
    from ..heun import connection_matrix

    if args.derivative or args.solution != "first":
        given = "--derivative" if args.derivative else f"--solution {args.solution}"
        raise ParameterError("--connection", f"with {given}", "neither --derivative nor --solution")
    C = connection_matrix(*pars, dps=dps)
    meta["function"] = (
        "connection matrix C: y_j = C_1j u_1 + C_2j u_2 on (0, 1); y_1 = Hl, "
        "y_2 = z^(1-gamma) Hl(...) at 0 (the logarithmic solution for gamma = 1, 2, ...); "
        "u_1 = Hl(1-a, alpha beta - q; alpha, beta, delta, gamma; 1-z), "
        "u_2 = (1-z)^(1-delta) Hl(...; 1-z) at 1 (logarithmic for delta = 1, 2, ...) "
        "(heundisk.heun.connection)"
    )
    meta["branch"] = "principal powers on (0, 1)"
    names = ("u1", "u2")
    if fmt == "json":
        cols = [_json_column([C[0][j], C[1][j]], dps) for j in range(2)]
        payload = [{"row": names[i], "y1": cols[0][i], "y2": cols[1][i]} for i in range(2)]
        write_output(args, json_document(meta, "rows", payload))
        return 0
    rows = [[names[i], format_number(C[i][0], dps), format_number(C[i][1], dps)] for i in range(2)]
    write_output(args, render(["row", "y1", "y2"], rows, fmt, meta))
    return 0


def _json_points(zs: list[str]) -> list[object]:
    """The z column for JSON, as the value columns: {"re", "im"} in every row if one z is complex.

    The parts are the exact inputs: a JSON number when its decimal expansion ends (0.2,
    0.0009765625), else the exact fraction as a string ("1/3").

    Examples
    --------
    >>> import json
    >>> from heundisk.output import json_dumps
    >>> json.loads(json_dumps(_json_points(["0.5", "0.2+1/3j"])))
    [{'re': 0.5, 'im': 0}, {'re': 0.2, 'im': '1/3'}]
    >>> json.loads(json_dumps(_json_points(["0.5", "1/4"])))
    [0.5, '1/4']
    """
    from ..heun.equation import exact_complex

    exact = [exact_complex(z, "z") for z in zs]
    if not any(x.im != 0 for x in exact):
        return [json_cell(z) for z in zs]  # as typed: real inputs stay as they were given
    return [{"re": _exact_part(x.re), "im": _exact_part(x.im)} for x in exact]


def _exact_part(q) -> object:
    """A Fraction as a JSON number if its decimal expansion terminates, else "p/q" (exactly)."""
    d, twos, fives = q.denominator, 0, 0
    while d % 2 == 0:
        d, twos = d // 2, twos + 1
    while d % 5 == 0:
        d, fives = d // 5, fives + 1
    if d != 1:
        return str(q)
    k = max(twos, fives)  # q = n / 10^k exactly
    n = abs(q.numerator) * 10**k // q.denominator
    body = str(n).rjust(k + 1, "0")
    text = body if k == 0 else f"{body[:-k]}.{body[-k:]}"
    return json_cell(("-" if q < 0 else "") + text)


def _json_column(xs, dps: int) -> list[object]:
    """A column of values for JSON: numbers, or {"re", "im"} in every row if one is complex.

    One shape per column, so that ``pd.json_normalize`` gives float columns (``value.re``,
    ``value.im``) and not a mix of numbers and objects.
    """
    import mpmath

    from ..core.numbers import decimal_string

    if not any(isinstance(x, mpmath.mpc) for x in xs):
        return [json_cell(decimal_string(x, dps)) for x in xs]
    out: list[object] = []
    for x in xs:
        # not mpc(x): that would round a real to the current precision
        re, im = (x.real, x.imag) if isinstance(x, mpmath.mpc) else (x, None)
        out.append(
            {
                "re": json_cell(decimal_string(re, dps)),
                "im": json_cell("0" if im is None else decimal_string(im, dps)),
            }
        )
    return out
