r"""Code generation: numpy and mpmath right-hand sides from the one symbolic derivation.

:func:`generate_source` prints the expressions of :mod:`.motion`, :mod:`.reduction` and
:mod:`.lagrangian` (dimensionless: lengths in r, time in :math:`\sqrt{r/g}`, M = 1) as plain
Python functions, after common-subexpression elimination. ``scripts/generate_numeric.py`` writes
them to ``heundisk/equations/_numeric.py``, which imports only numpy, mpmath, flint and
fractions, and ends with the digest of the derivation's sources (:mod:`.stamp`): a fast test
checks the digest, a slow one regenerates the file and compares it byte for byte.

The mpmath functions call ``mpmath.sin`` etc., so they run at the precision of the caller's
context (``with mpmath.workdps(n): ...``); rational constants are built at call time.

Examples
--------
Generating takes about 20 s (the whole derivation), so the example reads the committed output:

>>> src = NUMERIC_PATH.read_text()
>>> "def theta_rhs_np(theta, b, v0, alpha, beta, e):" in src
True
>>> "import sympy" in src
False
"""

from __future__ import annotations

from functools import cache
from pathlib import Path
from typing import Protocol

import sympy as sp
from sympy.printing.numpy import NumPyPrinter
from sympy.printing.pycode import MpmathPrinter, PythonCodePrinter

from ..errors import HeundiskError
from . import kinematics as k
from . import reduction as R
from ._trig import from_sc, normal
from .lagrangian import centre_of_mass, constraint_velocities, contact_velocity, energy
from .motion import accelerations, contact_accelerations
from .stamp import digest_line

__all__ = [
    "NUMERIC_PATH",
    "TRIG_BASIS",
    "generate_source",
    "system_coefficients",
    "trig_coordinates",
    "write_numeric",
]

NUMERIC_PATH = Path(__file__).with_name("_numeric.py")

_HEADER = '''"""Numeric right-hand sides of the Euler's disk -- GENERATED, do not edit.

Written by ``scripts/generate_numeric.py`` from the sympy derivation in
:mod:`heundisk.equations` (see :mod:`heundisk.equations.codegen`). Dimensionless units: lengths
in units of the rim radius r, time in units of sqrt(r/g), mass M = 1; alpha = I1/(M r^2),
beta = I3/(M r^2), e = thickness/r.

State in time: y = (theta, phi, psi, thetad, phid, psid, x1, x2), with the contact point's
velocity (x1d, x2d) appended for motion_rhs and contact_kinematics. In theta: b = dphi/dt,
v0 = dpsi/dt as functions of theta. The ``_np`` functions vectorize over numpy arrays; the
``_mp`` functions use mpmath functions at the precision of the caller's context; the ``_arb``
functions (the system in theta only) take python-flint ``arb`` balls or ``arb_series`` power
series at flint's current precision.

Examples
--------
v0_from_db inverts db_from_v0, at the caller's precision:

>>> import mpmath
>>> with mpmath.workdps(40):
...     a, b_, e = mpmath.mpf(7) / 27, mpmath.mpf(1) / 2, mpmath.mpf(1) / 3
...     db = db_from_v0_mp(mpmath.mpf("0.7"), mpmath.mpf(1), mpmath.mpf(3), a, b_, e)
...     v0 = v0_from_db_mp(mpmath.mpf("0.7"), mpmath.mpf(1), db, a, b_, e)
...     abs(v0 - 3) < mpmath.mpf(10) ** -38
True
"""

# ruff: noqa: E501

from fractions import Fraction

import flint
import mpmath
import numpy

__all__ = [
{names}
]
'''


class _NP(NumPyPrinter):
    def _print_Rational(self, expr: sp.Rational) -> str:
        return f"({expr.p}/{expr.q})"


class _MP(MpmathPrinter):
    def _print_Rational(self, expr: sp.Rational) -> str:
        return f"(mpmath.mpf({expr.p})/{expr.q})"


class _ARB(MpmathPrinter):
    # exact rationals as balls; everything else is plain arithmetic, so the same code runs on
    # flint.arb numbers and on flint.arb_series power series (the Taylor integrator's input)
    def _print_Rational(self, expr: sp.Rational) -> str:
        return f"(flint.arb({expr.p})/{expr.q})"


class _Q(PythonCodePrinter):
    # exact: called with Fractions (or ints), every operation stays in the rationals
    def _print_Rational(self, expr: sp.Rational) -> str:
        return f"Fraction({expr.p}, {expr.q})"


class _Printer(Protocol):
    def doprint(self, expr: sp.Expr) -> str: ...


_PRINTERS: dict[str, _Printer] = {
    "np": _NP({"fully_qualified_modules": True}),
    "mp": _MP(),
    "arb": _ARB(),
}
_KINDS = ("np", "mp", "arb")

_TRIG = {
    sp.sin(k.theta): sp.Symbol("st"),
    sp.cos(k.theta): sp.Symbol("ct"),
    sp.sin(k.phi): sp.Symbol("sf"),
    sp.cos(k.phi): sp.Symbol("cf"),
}


def _nice(expr: sp.Expr) -> sp.Expr:
    # even powers of cos(theta) traded for sin(theta), so that the sin(theta)**2 of the
    # determinant is a visible factor (no cancellation in cos(theta)**2 - 1 near theta = 0)
    n, d = sp.fraction(normal(expr, k.ANGLES, eliminate="C"))
    return from_sc(sp.factor(n) / sp.factor(d), k.ANGLES)


def _function(
    name: str, args: str, unpack: list[str], outputs: list[sp.Expr], doc: str, kind: str
) -> str:
    printer = _PRINTERS[kind]
    mod = {"np": "numpy", "mp": "mpmath", "arb": None}[kind]
    outs = [_nice(sp.sympify(o).subs(k.DIMENSIONLESS)).xreplace(_TRIG) for o in outputs]
    used = set().union(*(o.free_symbols for o in outs))
    repl, reduced = sp.cse(outs, symbols=sp.numbered_symbols("_c"), optimizations="basic")
    lines = [f"def {name}_{kind}({args}):", f'    """{doc}"""']
    lines += [f"    {u}" for u in unpack]
    for sym, (q, fn) in {
        "st": ("theta", "sin"),
        "ct": ("theta", "cos"),
        "sf": ("phi", "sin"),
        "cf": ("phi", "cos"),
    }.items():
        if sp.Symbol(sym) in used:
            call = f"{q}.{fn}()" if mod is None else f"{mod}.{fn}({q})"
            lines.append(f"    {sym} = {call}")
    for sym, ex in repl:
        lines.append(f"    {sym} = {printer.doprint(ex)}")

    def show(r_: sp.Expr) -> str:
        if r_.is_number:  # keep the shape of array inputs
            zero = {
                "np": "numpy.zeros(numpy.shape(theta))",
                "mp": "mpmath.mpf(0)",
                "arb": "0 * theta",
            }[kind]
            return zero if r_ == 0 else f"{zero} + {printer.doprint(r_)}"
        return printer.doprint(r_)

    res = ", ".join(show(r_) for r_ in reduced)
    if len(reduced) == 1:
        lines.append(f"    return {res}")
    else:
        lines.append(f"    return ({res})")
    return "\n".join(lines) + "\n"


def _specs() -> list[tuple[str, str, list[str], list[sp.Expr], str]]:
    b, v0, *_ = R.b_symbols()
    y8 = "theta, phi, psi, thetad, phid, psid, x1, x2 = (y[i] for i in range(8))"
    speeds = {k.phid: b, k.psid: v0}
    dbdt, dv0dt = R.first_order_system()
    acc = accelerations(dimensionless=True)
    cv = constraint_velocities()
    xacc = contact_accelerations(dimensionless=True)
    # d/dt of (theta, phi, psi, thetad, phid, psid): Eqs. (5)-(10)
    angles = [k.thetad, k.phid, k.psid, acc[k.thetadd], acc[k.phidd], acc[k.psidd]]
    vres = contact_velocity()
    y10 = "theta, phi, psi, thetad, phid, psid, x1, x2, x1d, x2d = (y[i] for i in range(10))"
    # the rigid-body pieces of the velocity of the material contact point, kept apart so that
    # Motion.constraint_residual combines them numerically: v_cm + omega x (contact - cm)
    w = centre_of_mass()
    w_dot = k.to_symbols(k.to_functions(w).diff(k.t))
    omega = k.spatial_angular_velocity()
    offset = k.contact_point() - w
    return [
        (
            "theta_rhs",
            "theta, b, v0, alpha, beta, e",
            [],
            [dbdt, dv0dt],
            "(db/dtheta, dv0/dtheta): the explicit solution of (17)-(18).",
        ),
        (
            "v0_from_db",
            "theta, b, db, alpha, beta, e",
            [],
            [R.v0_from_db()],
            "v0 = dpsi/dt from (theta, b, db/dtheta), the first row of the (b, v0) system.",
        ),
        (
            "db_from_v0",
            "theta, b, v0, alpha, beta, e",
            [],
            [R.db_from_v0()],
            "db/dtheta from (theta, b, v0); the inverse of v0_from_db.",
        ),
        (
            "time_rhs",
            "t, y, alpha, beta, e",
            [y8],
            [*angles, cv[k.x1d], cv[k.x2d]],
            "dy/dt for y = (theta, phi, psi, thetad, phid, psid, x1, x2): Eqs. (5)-(10) and the "
            "rolling constraint (2).",
        ),
        (
            "motion_rhs",
            "t, y, alpha, beta, e",
            [y10],
            [*angles, k.x1d, k.x2d, xacc[k.x1dd], xacc[k.x2dd]],
            "dy/dt for y = (theta, phi, psi, thetad, phid, psid, x1, x2, x1d, x2d): Eqs. (5)-(12); "
            "the contact point's velocity is a state, integrated from (11)-(12) (the rolling "
            "constraint (2) only gives its initial value).",
        ),
        (
            "contact_kinematics",
            "y, alpha, beta, e",
            [y10],
            [*w_dot, *omega, *offset],
            "(v_cm, omega, x - w): velocity of the centre of mass, spatial angular velocity and "
            "the contact point relative to the centre of mass (3 components each), for "
            "y = (theta, phi, psi, thetad, phid, psid, x1, x2, x1d, x2d).",
        ),
        (
            "contact_acceleration",
            "y, alpha, beta, e",
            [y8],
            [xacc[k.x1dd], xacc[k.x2dd]],
            "(d2x1/dt2, d2x2/dt2): the paper's (11)-(12), from the state y.",
        ),
        (
            "energy",
            "y, alpha, beta, e",
            [y8],
            [energy().subs(k.DIMENSIONLESS)],
            "Total energy T + V in units of M g r (= M r^2 (g/r)), on the rolling constraint.",
        ),
        (
            "theta_dot_sq",
            "theta, b, v0, E, alpha, beta, e",
            [],
            [R.theta_dot_squared().subs(speeds)],
            "dtheta/dt squared from the energy integral at energy E (units of M g r).",
        ),
        (
            "contact_velocity_residual",
            "y, alpha, beta, e",
            [y8, "x1d, x2d = y[8], y[9]"],
            list(vres),
            "Velocity (3 components) of the material point of the rim at the contact, for "
            "y = (theta, phi, psi, thetad, phid, psid, x1, x2, x1d, x2d); zero when rolling.",
        ),
    ]


#: The functions of θ the coefficients of the system in θ are combinations of (the order of the
#: tuples of ``theta_coefficients_q``).
TRIG_BASIS = ("csc", "one", "cot", "cos", "sin")
_MONOMIALS = {(0, 0): 0, (1, 0): 1, (0, 1): 2, (1, 1): 3, (2, 0): 4}  # (S, C) of sin θ · term


def trig_coordinates(expr: sp.Expr) -> tuple[sp.Expr, ...]:
    r"""`expr` (a function of θ) as a combination of :data:`TRIG_BASIS`, coefficients free of θ.

    :math:`\sin\theta\cdot` `expr` is reduced (even powers of cos θ traded for sin θ) to a
    polynomial in sin θ, cos θ; its monomials 1, S, C, SC, S² are the basis functions times
    sin θ. Any other monomial means the system changed its form: raised, never misread.

    Examples
    --------
    >>> trig_coordinates(3 * sp.cot(k.theta) + sp.sin(k.theta) / 2)
    (0, 0, 3, 0, 1/2)
    """
    S, C = sp.Symbol("S_theta", real=True), sp.Symbol("C_theta", real=True)
    n, d = sp.fraction(sp.cancel(normal(sp.sympify(expr) * sp.sin(k.theta), [k.theta], "C")))
    if d.has(S) or d.has(C):
        raise HeundiskError(f"not a combination of {TRIG_BASIS}: {expr}")
    out = [sp.S.Zero] * len(TRIG_BASIS)
    poly = sp.Poly(sp.expand(n), S, C)
    for monom, c in zip(poly.monoms(), poly.coeffs(), strict=True):
        if monom not in _MONOMIALS:
            raise HeundiskError(f"not a combination of {TRIG_BASIS}: {expr}")
        out[_MONOMIALS[monom]] = sp.factor(c / d)
    return tuple(out)


def system_coefficients() -> dict[str, tuple[sp.Expr, ...]]:
    r"""The coefficients of the system in θ (17)–(18) and of (21), each in :data:`TRIG_BASIS`.

    Keys: ``db_b``, ``db_v0`` (:math:`b' = A_{11} b + A_{12} v_0`), ``dv0_b``, ``dv0_v0``
    (:math:`v_0' = A_{21} b + A_{22} v_0`), ``v0_b``, ``v0_db`` (the relation (17) solved for
    v0: :math:`v_0 = K_b b + K_{b'} b'`) and ``ddb_b``, ``ddb_db`` (Eq. (21) as
    :math:`b'' = -Q b - P b'`).
    """
    b, v0, db, *_ = R.b_symbols()
    dbdt, dv0dt = R.first_order_system()
    P, Q = R.second_order_coefficients()
    v0_of = R.v0_from_db()

    def part(expr: sp.Expr, x: sp.Symbol) -> sp.Expr:
        return sp.expand(expr).coeff(x)

    forms = {
        "db_b": part(dbdt, b),
        "db_v0": part(dbdt, v0),
        "dv0_b": part(dv0dt, b),
        "dv0_v0": part(dv0dt, v0),
        "v0_b": part(v0_of, b),
        "v0_db": part(v0_of, db),
        "ddb_b": -Q,
        "ddb_db": -P,
    }
    return {key: trig_coordinates(f.subs(k.DIMENSIONLESS)) for key, f in forms.items()}


def _coefficient_function() -> str:
    coef = system_coefficients()
    keys = list(coef)
    flat = [c for key in keys for c in coef[key]]
    repl, reduced = sp.cse(flat, symbols=sp.numbered_symbols("_c"), optimizations="basic")
    printer = _Q()
    doc = (
        "Exact coefficients of the system in theta (17)-(18) and of (21), in the basis "
        "(1/sin, 1, cot, cos, sin) of theta: a dict of 5-tuples (see "
        "heundisk.equations.codegen.system_coefficients). Fractions in, Fractions out."
    )
    lines = ["def theta_coefficients_q(alpha, beta, e):", f'    """{doc}"""']
    lines += [f"    {sym} = {printer.doprint(ex)}" for sym, ex in repl]
    lines.append("    return {")
    n = len(TRIG_BASIS)
    for i, key in enumerate(keys):
        items = ", ".join(printer.doprint(x) for x in reduced[i * n : (i + 1) * n])
        lines.append(f'        "{key}": ({items}),')
    lines.append("    }")
    return "\n".join(lines) + "\n"


def _wanted(name: str, kind: str) -> bool:
    # the ball/series flavour only where balls need it: the system in theta, and the energy
    # (the proven first integrals of heundisk.integrals)
    return kind != "arb" or name in ("theta_rhs", "v0_from_db", "db_from_v0", "energy")


@cache
def generate_source() -> str:
    """The text of ``_numeric.py`` (numpy and mpmath versions of every function).

    Returns
    -------
    str
        Python source importing only numpy, mpmath, flint and fractions.
    """
    specs = _specs()
    names = [f'    "{n}_{kind}",' for n, *_ in specs for kind in _KINDS if _wanted(n, kind)]
    names.append('    "theta_coefficients_q",')
    parts = [_HEADER.format(names="\n".join(sorted(names)))]
    for name, args, unpack, outs, doc in specs:
        for kind in _KINDS:
            if _wanted(name, kind):
                parts.append("\n\n" + _function(name, args, unpack, outs, doc, kind))
    parts.append("\n\n" + _coefficient_function())
    parts.append("\n\n" + digest_line())
    return "".join(parts)


def write_numeric(path: Path | None = None) -> Path:
    """Write :func:`generate_source` to `path` (default: the package's ``_numeric.py``)."""
    path = NUMERIC_PATH if path is None else Path(path)
    path.write_text(generate_source())
    return path
