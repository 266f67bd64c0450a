r"""The tilt θ: reading it, its exact form, its domain, its value and ball at a precision, printing.

A *tilt* is the angle θ between the disk's axis and the vertical (π/2: the disk stands upright).
Every module that takes a tilt from a user or hands one to a method asks this one.

Notations (:func:`read`, and every reader built on it)
    a decimal or fraction (``"0.3"``, ``"7/5"``, ``"1e-3"``: read exactly, ``"0.3"`` is 3/10), an
    arithmetic expression of numbers and ``pi`` with ``+ - * /`` and parentheses (``"pi/6"``,
    ``"pi/2 - 1e-9"``, ``"1/pi"``, ``"pi/(2+pi)"``), optionally followed by a unit: ``deg`` or
    ``°`` for degrees, ``rad`` (the default) for radians (``"85deg"``, ``"85 deg"``, ``"85°"``).
    A number (int, Fraction, float, numpy float, Decimal, mpmath.mpf) is the exact number it
    holds: the float ``0.1`` is a binary number, not 1/10.

The exact form (:class:`Exact`)
    a tilt is P(π)/Q(π), P and Q polynomials in π with rational coefficients. π is
    transcendental, so two such tilts are equal exactly when P1·Q2 − P2·Q1 is the zero
    polynomial, and every other comparison (with 0, π/2, π, a method's floor) is decided by the
    sign of a nonzero polynomial at π, in balls of growing precision: at no precision the
    caller chose. The reflection π − θ (:func:`reflect`) is exact too. A grid point a + b·π is an
    :class:`ExactTilt`, a string that carries its form and is read in O(1).

The domain (:func:`read`, :class:`Domain`)
    (0, π/2] for a thick disk (e > 0: past π/2 the other rim touches down), (0, π) for a planar
    one (e = 0: Eq. (21) is regular at π/2 and symmetric under θ → π − θ); without the disk's
    kind, (0, π/2]. A binary number (float, mpf) above π/2 by at most one unit in its last place
    is π/2 rounded up, and is π/2 (the one place of that rule: :func:`read`). A method may have a
    floor (:class:`Domain`, from ``Method.domain()``): the ode method's is :data:`THETA_MIN_ODE`.

Values (:func:`parse_theta`, :func:`theta_ball`, :func:`tilt_at`)
    the tilt correctly rounded to a precision, a ball that holds it, and for the front end both
    together with the point a method evaluates at.

Printing (:func:`format_tilt`)
    rounded to nearest, except toward the interior where that would leave the domain.

Examples
--------
>>> read("85deg") == read("17*pi/36") == read("85°")
True
>>> str(reflect("129deg"))
'17/60*pi'
>>> mpmath.nstr(parse_theta("pi/(2+pi)", 20), 20)
'0.61101547035165728938'
>>> parse_theta("100deg", 15)
Traceback (most recent call last):
...
heundisk.errors.ParameterError: theta must satisfy 0 < theta <= 90deg, got 100deg
>>> mpmath.nstr(parse_theta("100deg", 15, planar=True), 10)
'1.745329252'
>>> with mpmath.workdps(40):
...     format_tilt(mpmath.pi / 2, 16)
'1.570796326794896'
"""

from __future__ import annotations

import ast
import functools
import math
import re
from collections.abc import Iterable, Sequence
from dataclasses import dataclass
from decimal import ROUND_DOWN, Decimal, localcontext
from fractions import Fraction
from numbers import Integral, Real
from typing import TYPE_CHECKING, Any

import mpmath
from mpmath.libmp import dps_to_prec, from_man_exp, mpf_pi, mpf_shift, round_floor

from .core.numbers import DPS_MAX, DPS_MIN, DPS_WORK_MAX, _check_size, decimal_string, to_fraction
from .errors import ParameterError

if TYPE_CHECKING:  # flint is loaded by the functions that make balls: `heundisk --help` stays light
    import flint

__all__ = [
    "HALF_PI",
    "PI",
    "THETA_MIN_ODE",
    "Domain",
    "Exact",
    "ExactTilt",
    "TiltAt",
    "as_tilts",
    "exact_form",
    "exact_tilt",
    "format_tilt",
    "half_angle_ball",
    "half_pi_down",
    "half_pi_radius",
    "parse_theta",
    "read",
    "reflect",
    "theta_ball",
    "tilt_at",
    "tilts_at",
]

THETA_MIN_ODE = "1e-20"
"""The smallest tilt (and θ0) the ode method takes: integrating towards θ = 0 costs about
4·log10(θ0/θ) more digits and a step per halving of θ; below, use heun or hypergeometric.
(The one definition: ``heundisk.integrate.THETA_MIN`` and ``OdeMethod.theta_min`` are this.)"""

# the allowed ranges, as ParameterError shows them: one message per limit
_THICK = "0 < theta <= pi/2"
_THICK_DEG = "0 < theta <= 90deg"
_FOR_THICK = " for a thick disk (e > 0)"
_PLANAR = "0 < theta < pi for a planar disk (e = 0)"
_PLANAR_DEG = "0 < theta < 180deg for a planar disk (e = 0)"
_MAX_DEGREE = 32  # of an expression, as a rational function of pi
_MAX_SIGN_DPS = 200_000

# ---------------------------------------------------------------------------------------------
# the exact form: P(pi)/Q(pi), polynomials with rational coefficients, lowest power first

_Poly = tuple[Fraction, ...]
_ONE: _Poly = (Fraction(1),)


def _trim(p: list[Fraction]) -> _Poly:
    while len(p) > 1 and p[-1] == 0:
        p.pop()
    return tuple(p)


def _padd(a: _Poly, b: _Poly, sign: int = 1) -> _Poly:
    n = max(len(a), len(b))
    zero = Fraction(0)
    return _trim(
        [(a[i] if i < len(a) else zero) + sign * (b[i] if i < len(b) else zero) for i in range(n)]
    )


def _pmul(a: _Poly, b: _Poly) -> _Poly:
    out = [Fraction(0)] * (len(a) + len(b) - 1)
    for i, x in enumerate(a):
        if x:
            for j, y in enumerate(b):
                out[i + j] += x * y
    return _trim(out)


def _is_zero(p: _Poly) -> bool:
    return not any(p)


def _arb_poly(p: _Poly, pi: flint.arb) -> flint.arb:
    import flint

    acc = flint.arb(0)
    for c in reversed(p):
        acc = acc * pi + flint.arb(flint.fmpq(c.numerator, c.denominator))
    return acc


def _sign_at_pi(p: _Poly) -> int:
    """The sign of P(π), decided with balls of growing precision (0 only for P = 0)."""
    import flint

    from .core.balls import flint_context

    if _is_zero(p):
        return 0
    if len(p) == 1:
        return 1 if p[0] > 0 else -1
    dps = 20
    while dps <= _MAX_SIGN_DPS:
        with flint_context(dps):
            v = _arb_poly(p, flint.arb.pi())
            if not v.contains(0):
                return 1 if v > 0 else -1
        dps *= 4
    # a nonzero P(π) below 10^-200000: no tilt is that close to 0, π/2 or π in practice
    raise ParameterError(
        "theta", "an expression in pi", "a tilt farther than 10^-200000 from 0, pi/2 and pi"
    )


def _rounded(ball_at: Any, dps: int) -> mpmath.mpf:
    """The number whose ball `ball_at()` gives, rounded once to nearest at `dps` digits.

    The ball is formed with 70 guard bits, more while it cancels (a tilt just below π/2 written
    with many digits), until it holds 10 bits beyond the target.
    """
    from .core.balls import working_precision

    prec = dps_to_prec(dps)
    wp = prec + 70
    while True:
        with working_precision(wp):
            v = ball_at()
        if v.rel_accuracy_bits() >= prec + 10 or wp > 4 * dps_to_prec(DPS_WORK_MAX):
            break
        wp *= 2
    man, exp = v.mid().man_exp()
    return mpmath.mp.make_mpf(from_man_exp(int(man), int(exp), prec, "n"))


class Exact:
    r"""A tilt exactly: P(π)/Q(π) with P, Q polynomials in π with rational coefficients.

    Equality is exact (P1·Q2 = P2·Q1 as polynomials); so are ``+ - * /`` and :meth:`sign`.
    ``str`` writes it in the notation :func:`read` takes.

    Examples
    --------
    >>> x = read("pi/(2+pi)")
    >>> x == read("1/(2/pi + 1)"), x.affine(), (PI - x).sign()
    (True, None, 1)
    >>> read("90deg") == HALF_PI, read("0.25").as_fraction()
    (True, Fraction(1, 4))
    >>> import flint
    >>> from heundisk.core.balls import working_precision
    >>> with working_precision(100):
    ...     (HALF_PI.ball() * 2 - flint.arb.pi()).contains(0)
    True
    """

    __slots__ = ("den", "num")
    __hash__ = None  # type: ignore[assignment]  # equal forms need not look alike

    def __init__(self, num: _Poly, den: _Poly = _ONE):
        if len(num) > _MAX_DEGREE + 1 or len(den) > _MAX_DEGREE + 1:
            raise OverflowError("degree")
        self.num, self.den = _trim(list(num)), _trim(list(den))

    @classmethod
    def rational(cls, q: Fraction) -> Exact:
        """The rational number `q` as an exact tilt."""
        return cls((q,))

    def __add__(self, o: Exact) -> Exact:
        if self.den == o.den:
            return Exact(_padd(self.num, o.num), self.den)
        return Exact(_padd(_pmul(self.num, o.den), _pmul(o.num, self.den)), _pmul(self.den, o.den))

    def __sub__(self, o: Exact) -> Exact:
        return self + (-o)

    def __neg__(self) -> Exact:
        return Exact(tuple(-c for c in self.num), self.den)

    def __mul__(self, o: Exact) -> Exact:
        return Exact(_pmul(self.num, o.num), _pmul(self.den, o.den))

    def __truediv__(self, o: Exact) -> Exact:
        if _is_zero(o.num):
            raise ZeroDivisionError
        return Exact(_pmul(self.num, o.den), _pmul(self.den, o.num))

    def __eq__(self, o: object) -> bool:
        if not isinstance(o, Exact):
            return NotImplemented
        return _is_zero(_padd(_pmul(self.num, o.den), _pmul(o.num, self.den), -1))

    def sign(self) -> int:
        """The sign of the tilt (−1, 0, 1), decided exactly."""
        return _sign_at_pi(self.num) * _sign_at_pi(self.den)

    def affine(self) -> tuple[Fraction, Fraction] | None:
        """(a, b) with the tilt = a + b·π, or None if it is not of that form."""
        if len(self.den) != 1 or len(self.num) > 2:
            return None
        a = self.num[0] / self.den[0]
        b = self.num[1] / self.den[0] if len(self.num) > 1 else Fraction(0)
        return a, b

    def as_fraction(self) -> Fraction | None:
        """The tilt as a rational number, or None if it is not rational."""
        if len(self.den) != 1 or len(self.num) != 1:
            return None
        return self.num[0] / self.den[0]

    def ball(self) -> flint.arb:
        """A ball that holds the tilt, at the current flint precision."""
        import flint

        pi = flint.arb.pi()
        if len(self.den) == 1:
            return _arb_poly(self.num, pi) / flint.arb(
                flint.fmpq(self.den[0].numerator, self.den[0].denominator)
            )
        return _arb_poly(self.num, pi) / _arb_poly(self.den, pi)

    def value(self, dps: int) -> mpmath.mpf:
        """The tilt rounded once to nearest at `dps` digits."""
        q = self.as_fraction()
        if q is not None:  # mpmath's division rounds correctly, without balls
            with mpmath.workdps(dps):
                return mpmath.mpf(q.numerator) / q.denominator
        return _rounded(self.ball, dps)

    def __str__(self) -> str:
        def poly(p: _Poly) -> str:
            terms = [
                f"{c}" if k == 0 else f"{c}*pi" if k == 1 else f"{c}*pi**{k}"
                for k, c in enumerate(p)
                if c
            ]
            return "+".join(terms).replace("+-", "-") or "0"

        num, den = poly(self.num), poly(self.den)
        if den == "1":
            return num
        return f"({num})/({den})"

    def __repr__(self) -> str:
        return f"Exact({str(self)!r})"


PI = Exact((Fraction(0), Fraction(1)))
"""π, exactly."""
HALF_PI = Exact((Fraction(0), Fraction(1, 2)))
"""π/2, exactly: the upright disk."""
_DEG = Exact((Fraction(0), Fraction(1, 180)))


def _in_thick(x: Exact) -> tuple[bool, bool]:
    """(0 < x <= π/2, x == π/2), decided exactly."""
    if x.sign() <= 0:
        return False, False
    excess = (x - HALF_PI).sign()
    return excess <= 0, excess == 0


def _in_planar(x: Exact) -> bool:
    """0 < x < π, decided exactly."""
    return x.sign() > 0 and (PI - x).sign() > 0


# ---------------------------------------------------------------------------------------------
# reading: the one parser


def _expression(text: str) -> Exact:
    """An arithmetic expression of numbers and ``pi``, exactly (decimals are read as decimals)."""

    def ev(node: ast.AST) -> Exact:
        if isinstance(node, ast.Expression):
            return ev(node.body)
        if isinstance(node, ast.Constant) and isinstance(node.value, int | float):
            # re-read the literal from the source text so that "0.1" is the decimal 1/10
            literal = ast.get_source_segment(text, node) or repr(node.value)
            _check_size(literal, "theta")
            return Exact.rational(Fraction(literal))
        if isinstance(node, ast.Name) and node.id == "pi":
            return PI
        if isinstance(node, ast.UnaryOp) and isinstance(node.op, ast.UAdd | ast.USub):
            v = ev(node.operand)
            return v if isinstance(node.op, ast.UAdd) else -v
        if isinstance(node, ast.BinOp) and isinstance(
            node.op, ast.Add | ast.Sub | ast.Mult | ast.Div
        ):
            a, b = ev(node.left), ev(node.right)
            if isinstance(node.op, ast.Add):
                return a + b
            if isinstance(node.op, ast.Sub):
                return a - b
            if isinstance(node.op, ast.Mult):
                return a * b
            return a / b
        raise ValueError("unsupported expression")

    return ev(ast.parse(text, mode="eval"))


# unit suffixes of a tilt: none or "rad" for radians, "deg" or "°" for degrees
_UNIT = re.compile(r"(?P<body>.*?[\d).\s])\s*(?P<unit>[A-Za-z°]+)")
_UNITS = {"rad": False, "deg": True, "°": True}


@functools.lru_cache(maxsize=1 << 16)
def _read_text(text: str, name: str) -> tuple[Exact, bool, bool, bool]:
    """The exact tilt of a string; given in degrees; in (0, π/2]; equal to π/2.

    Cached: every solver reads the same tilts again at its own precision.
    """
    body, degrees = text, False
    m = _UNIT.fullmatch(text)
    if m and m["unit"] != "pi":
        if m["unit"] not in _UNITS:
            raise ParameterError(
                name, text, "a tilt in radians, or with a unit suffix deg (85deg) or rad"
            )
        body, degrees = m["body"].strip(), _UNITS[m["unit"]]
    try:
        value = _expression(body)
        if degrees:
            value = value * _DEG
        domain = _in_thick(value)
    except ParameterError as exc:
        raise ParameterError(name, exc.value, exc.allowed) from None
    except OverflowError:
        raise ParameterError(
            name, text, f"an expression of degree at most {_MAX_DEGREE} in pi"
        ) from None
    except (ValueError, SyntaxError, ZeroDivisionError, TypeError, RecursionError):
        raise ParameterError(name, text, "a number or an expression in pi") from None
    return (value, degrees, *domain)


def _rational_in_thick(q: Fraction) -> bool:
    """0 < q <= π/2 for a rational q (never π/2: π is irrational)."""
    if q <= 0:
        return False
    # |q - pi/2| far above the rounding of pi/2 at this precision: decided without balls
    bits = max(q.numerator.bit_length(), q.denominator.bit_length()) + 64
    with mpmath.workprec(bits):
        d = mpmath.mpf(q.numerator) / q.denominator - mpmath.pi / 2
        if abs(d) > mpmath.ldexp(1, 4 - bits):
            return bool(d < 0)
    return (Exact.rational(q) - HALF_PI).sign() < 0


def _rounds_to_half_pi(value: mpmath.mpf | float) -> bool:
    """True if the binary `value` is within one unit in its last place (>= 53 bits) of π/2."""
    x = mpmath.mpf(value)
    _, _, exp, bc = x._mpf_
    bits = max(int(bc), 53)
    with mpmath.workprec(bits + 20):
        ulp = mpmath.ldexp(1, int(exp) + int(bc) - bits)
        return bool(abs(x - mpmath.pi / 2) <= ulp)


def read(value: object, name: str = "theta", *, planar: bool | None = None) -> Exact:
    """The exact tilt `value` means, checked against the disk's domain.

    Parameters
    ----------
    value : str, int, Fraction, float, numpy float, Decimal, mpmath.mpf, Exact or ExactTilt
        In any notation of the module docstring.
    name : str
        The parameter's name in error messages.
    planar : bool, optional
        The disk's kind: the domain is (0, π) if true, (0, π/2] otherwise (the message names the
        kind when it is given).

    Returns
    -------
    Exact

    Raises
    ------
    ParameterError
        If `value` is not a tilt or lies outside the domain.

    Notes
    -----
    The π/2 rule: a float or mpf above π/2 by at most one unit in its last place (at >= 53
    bits) is π/2 rounded up, and is read as π/2 for a thick disk. Nowhere else is it decided.

    Examples
    --------
    >>> read("1/pi").as_fraction() is None, read(0.5).as_fraction()
    (True, Fraction(1, 2))
    >>> read(float(mpmath.pi / 2) + 2e-16) == HALF_PI  # the double above π/2
    True
    >>> read("2.0")
    Traceback (most recent call last):
    ...
    heundisk.errors.ParameterError: theta must satisfy 0 < theta <= pi/2, got 2.0
    >>> read("pi", planar=True)
    Traceback (most recent call last):
    ...
    heundisk.errors.ParameterError: theta must satisfy 0 < theta < pi for a planar disk ...
    """
    if type(value) is ExactTilt:
        return value.form  # made in (0, π/2]: inside every disk's domain
    degrees = False
    if isinstance(value, Exact):
        form = value
        ok, half = _in_thick(form) if not planar else (True, False)
    elif isinstance(value, str):
        form, degrees, ok, half = _read_text(value.strip(), name)
    else:
        if isinstance(value, mpmath.mpf) and not mpmath.isfinite(value):
            raise ParameterError(name, value, "a finite real number")
        q = to_fraction(value, name)
        form, half = Exact.rational(q), False
        ok = True if planar else _rational_in_thick(q)
        if not ok and q > 0 and isinstance(value, mpmath.mpf | float):
            ok = half = _rounds_to_half_pi(value)
    if planar:
        if not _in_planar(form):
            raise ParameterError(name, value, _PLANAR_DEG if degrees else _PLANAR)
        return form
    if not ok:
        allowed = _THICK_DEG if degrees else _THICK
        raise ParameterError(name, value, allowed if planar is None else allowed + _FOR_THICK)
    return HALF_PI if half else form


def exact_form(value: object) -> Exact | None:
    """The exact form of a tilt `value` (no domain check), or None if it does not read.

    Examples
    --------
    >>> exact_form("85deg") == exact_form("17*pi/36"), exact_form("pi/") is None
    (True, True)
    """
    if isinstance(value, Exact):
        return value
    if type(value) is ExactTilt:
        return value.form
    try:
        if isinstance(value, str):
            return _read_text(value.strip(), "theta")[0]
        return Exact.rational(to_fraction(value, "theta"))
    except ParameterError:
        return None


def reflect(value: object, name: str = "theta") -> Exact:
    """π − θ exactly, for a tilt θ in any notation (the mirror image of a planar disk's tilt).

    Examples
    --------
    >>> reflect("129deg") == read("51deg"), reflect(Fraction(3, 1)) == PI - Exact.rational(3)
    (True, True)
    """
    form = exact_form(value)
    if form is None:
        read(value, name, planar=True)  # the message of the one reader
        raise ParameterError(name, value, "a tilt")  # pragma: no cover - read() raised
    return PI - form


def parse_theta(
    value: object, dps: int, name: str = "theta", *, planar: bool | None = None
) -> mpmath.mpf:
    """Read a tilt θ at `dps` digits and check that it lies in (0, π/2] (in (0, π) if planar).

    Parameters
    ----------
    value : str, int, Fraction, float, numpy float, mpmath.mpf, Exact or ExactTilt
        Strings may use ``pi`` and ``+ - * /``: ``"pi/6"``, ``"pi/2 - 1e-9"``, ``"0.3"``, and
        end in a unit, ``"30deg"``, ``"85 deg"``, ``"30°"`` or ``"0.5rad"`` (radians are the
        default). Decimal literals are read exactly, then rounded once to `dps` digits. A float
        (numpy's too) is the exact binary number it holds.
    dps : int
        Working precision of the returned number (callers add their guard digits).
    name : str
        The parameter's name in error messages.
    planar : bool, optional
        The disk's kind, if known: a planar disk (e = 0) has the domain (0, π) (its Eq. (21) is
        regular at π/2), a thick one (0, π/2]; the error message names the kind. Without it the
        domain is (0, π/2].

    Returns
    -------
    mpmath.mpf
        The exact tilt (:func:`read`) rounded once to nearest at `dps` digits.

    Raises
    ------
    ParameterError
        If `value` is not a number or lies outside the domain.

    Notes
    -----
    Whether a tilt lies in (0, π/2] is decided exactly, whatever `dps`: a string is a rational
    function of π, equal to π/2 only when it is so identically (``"24*pi/48"``, ``"90deg"``),
    and otherwise compared with π/2 in ball arithmetic at growing precision
    (``"pi/2 + 1e-400"`` is refused at every `dps`). An mpf or float above π/2 by at most one
    unit in its last place (at >= 53 bits) is π/2 rounded up, and is read as π/2.

    Examples
    --------
    >>> mpmath.nstr(parse_theta("pi/6", 30), 30)
    '0.523598775598298873077107230547'
    >>> parse_theta("30deg", 30) == parse_theta("pi/6", 30)
    True

    A number just above π/2 by less than its own rounding unit is π/2 (π/2 rounded up):

    >>> with mpmath.workdps(40):
    ...     below = +mpmath.pi / 2  # π/2 rounded down at 40 digits
    ...     up = below + mpmath.ldexp(1, below.exp)  # one unit more: above π/2
    >>> up > mpmath.pi / 2, parse_theta(up, 60) == parse_theta("pi/2", 60)
    (True, True)
    >>> parse_theta("24*pi/48", 30) == parse_theta("pi/2", 30)
    True
    >>> parse_theta("2.0", 15)
    Traceback (most recent call last):
    ...
    heundisk.errors.ParameterError: theta must satisfy 0 < theta <= pi/2, got 2.0
    >>> mpmath.nstr(parse_theta("2.0", 15, planar=True), 5)
    '2.0'
    >>> parse_theta("pi", 15, planar=True)
    Traceback (most recent call last):
    ...
    heundisk.errors.ParameterError: theta must satisfy 0 < theta < pi for a planar disk ...
    >>> parse_theta("pi/2 + 1e-400", 15)
    Traceback (most recent call last):
    ...
    heundisk.errors.ParameterError: theta must satisfy 0 < theta <= pi/2, got pi/2 + 1e-400
    """
    if isinstance(dps, bool) or not isinstance(dps, Integral) or not DPS_MIN <= dps <= DPS_WORK_MAX:
        raise ParameterError("dps", dps, f"an integer in [{DPS_MIN}, {DPS_MAX}]")
    dps = int(dps)
    if type(value) is ExactTilt:  # a grid point: in (0, π/2], read in O(1)
        return value.mpf_at(dps)
    if type(value) is mpmath.mpf and _mpf_below_half_pi(value):
        with mpmath.workdps(dps):
            return +value  # the common case, decided without a Fraction
    return read(value, name, planar=planar).value(dps)


def _mpf_below_half_pi(x: mpmath.mpf) -> bool:
    """True if 0 < x < π/2 by more than the rounding of π/2 (False: undecided or outside)."""
    sign, man, _, bc = x._mpf_
    if sign or not man:
        return False
    bits = max(int(bc), 53) + 64
    with mpmath.workprec(bits):
        return bool(mpmath.pi / 2 - x > mpmath.ldexp(1, 4 - bits))


def theta_ball(
    value: object, name: str = "theta", *, planar: bool | None = None, checked: bool = False
) -> flint.arb:
    r"""A ball that contains the tilt `value`, at the current flint precision.

    The tilt is read by :func:`read` (same rules and messages); the ball holds the exact tilt
    it denotes (``"pi/6"`` is π/6, never the rounded decimal taken as exact; an expression
    equal to π/2 is π/2; a binary number is exact, π/2 rounded up is π/2). An arb is taken as
    the enclosure it is. ``checked=True``: the caller has read the same value already (a short
    path for grid points and binary numbers inside the domain).

    Examples
    --------
    >>> import flint
    >>> from heundisk.core.balls import working_precision
    >>> with working_precision(200):
    ...     th = theta_ball("pi/6")
    ...     (6 * th - flint.arb.pi()).contains(0), th.rad() < 1e-58
    (True, True)
    >>> with working_precision(200):
    ...     theta_ball("(0.1)+3*((pi/2)-(0.1))/14").contains(flint.fmpq(1, 10))
    False
    """
    import flint

    from .core.balls import arb_from_mpf

    if isinstance(value, flint.arb):
        return value
    if type(value) is ExactTilt and checked:
        return value.ball()
    if isinstance(value, mpmath.mpf) and checked and 0.0 < float(value) < 1.5707963:
        return arb_from_mpf(value)
    return read(value, name, planar=planar).ball()


def half_angle_ball(th: mpmath.mpf | flint.arb) -> flint.arb:
    """θ/2 as a ball (the half angle of t = tan(θ/2)): an mpf is exact, an arb an enclosure.

    Examples
    --------
    >>> import flint
    >>> half_angle_ball(mpmath.mpf(3)) == flint.arb(1.5)
    True
    """
    import flint

    from .core.balls import arb_from_mpf

    if isinstance(th, flint.arb):
        return th / 2
    sign, man, e, _bc = th._mpf_
    if not man:
        return arb_from_mpf(th) / 2  # 0 (refused before) or a special value
    p = _POW2.get(e)
    if p is None:
        p = _POW2[e] = flint.arb(2) ** (int(e) - 1)  # exact
    return flint.arb(-int(man) if sign else int(man)) * p


#: Exact powers of two 2^(e-1) by mpf exponent e (a table's tilts share a few exponents).
_POW2: dict[int, flint.arb] = {}


# ---------------------------------------------------------------------------------------------
# grid points a + b·π: read once, every solver at its precision in O(1)


class ExactTilt(str):
    r"""A tilt θ = a + b·π with rational a and b, known exactly, read at any precision in O(1).

    It *is* its expression (a :class:`str` such as ``"pi/2"`` or ``"(0.1)+3*((pi/2)-(0.1))/14"``),
    so code that only knows strings reads it as before, and it carries its exact form
    (:attr:`form`): the readers round a + b·π once to the precision asked for, without parsing.
    π/2 is π/2 at every precision, and the domain 0 < θ <= π/2 was decided exactly when the
    tilt was made.

    Make one with :func:`exact_tilt` (from an expression) or :meth:`between` (a point of a range):
    both decide the domain exactly, and the readers trust it afterwards (a tilt made by calling
    the constructor directly with a, b outside (0, π/2] is not checked again).

    Examples
    --------
    >>> t = exact_tilt("pi/2")
    >>> t, t.rational, t.pi_coefficient, t.form == HALF_PI
    ('pi/2', Fraction(0, 1), Fraction(1, 2), True)
    >>> parse_theta(t, 30) == parse_theta("pi/2", 30)
    True
    >>> mid = ExactTilt.between(exact_tilt("0.1"), exact_tilt("pi/2"), 1, 2)
    >>> mid.rational, mid.pi_coefficient
    (Fraction(1, 20), Fraction(1, 4))
    """

    # (numerator, denominator) pairs, not Fractions: a range makes 10^6 of these, and neither
    # reading nor comparing needs them in lowest terms
    _a: tuple[int, int]
    _b: tuple[int, int]

    def __new__(cls, text: str, a: tuple[int, int], b: tuple[int, int]) -> ExactTilt:
        """A tilt a + b·π given by its text and the exact (numerator, denominator) pairs."""
        self = super().__new__(cls, text)
        self._a, self._b = a, b
        return self

    @property
    def rational(self) -> Fraction:
        """The rational part a."""
        return Fraction(*self._a)

    @property
    def pi_coefficient(self) -> Fraction:
        """The coefficient b of π."""
        return Fraction(*self._b)

    @property
    def form(self) -> Exact:
        """The tilt as an :class:`Exact`."""
        return Exact((self.rational, self.pi_coefficient))

    @classmethod
    def between(cls, start: ExactTilt, stop: ExactTilt, k: int, n: int) -> ExactTilt:
        """The point start + k·(stop − start)/n, exact.

        Its text is the one :func:`~heundisk.grid.parse_grid` has always written.
        """
        (an, ad), (bn, bd) = start._a, start._b
        (cn, cd), (dn, dd) = stop._a, stop._b
        # a + k (c - a)/n over n·ad·cd, left unreduced
        ra = (an * cd * n + k * (cn * ad - an * cd), ad * cd * n)
        rb = (bn * dd * n + k * (dn * bd - bn * dd), bd * dd * n)
        return cls(f"({start})+{k}*(({stop})-({start}))/{n}", ra, rb)

    def ball(self) -> flint.arb:
        """The exact tilt as a flint ball at the current flint precision (it contains a + b·π)."""
        import flint

        v = flint.arb(flint.fmpq(*self._a))
        if self._b[0]:
            v += flint.arb(flint.fmpq(*self._b)) * flint.arb.pi()
        return v

    def mpf_at(self, dps: int) -> mpmath.mpf:
        """a + b·π rounded once to nearest at `dps` digits."""
        return _rounded(self.ball, dps)


def exact_tilt(text: str) -> ExactTilt | None:
    """The tilt written `text` as an :class:`ExactTilt`, or None if it is not a + b·π in (0, π/2].

    Read once by :func:`read`; None for text that is not affine in π (``"pi*pi/8"``,
    ``"1/pi"``), lies outside the domain or does not parse: the caller then reports or keeps it
    through :func:`parse_theta`.

    Examples
    --------
    >>> exact_tilt("24*pi/48").pi_coefficient
    Fraction(1, 2)
    >>> exact_tilt("30deg").pi_coefficient
    Fraction(1, 6)
    >>> exact_tilt("pi*pi/8") is None, exact_tilt("pi/2 + 1e-400") is None
    (True, True)
    """
    text = text.strip()
    try:
        value, _degrees, ok, _half = _read_text(text, "theta")
    except ParameterError:
        return None
    ab = value.affine()
    if not ok or ab is None:
        return None
    a, b = ab
    return ExactTilt(text, (a.numerator, a.denominator), (b.numerator, b.denominator))


# ---------------------------------------------------------------------------------------------
# a method's domain: the disk's, with the method's floor


def _describe_value(value: object, digits: int) -> str:
    return mpmath.nstr(parse_theta(value, 30, planar=True), digits)


@dataclass(frozen=True)
class Domain:
    """The tilts a method evaluates: ``lower <(=) theta <= pi/2`` (exact expressions).

    The front end extends a planar disk's domain to (0, π) by reflection, whatever the method,
    so that a floor ``lower`` is also a ceiling π − ``lower`` there.
    """

    lower: str = "0"
    lower_inclusive: bool = False

    def describe(self, name: str, planar: bool, method: str) -> str:
        """The allowed range in words.

        Examples
        --------
        >>> Domain().describe("theta", True, "heun")
        '0 < theta < pi for a planar disk (e = 0)'
        >>> Domain("1e-20", True).describe("theta", False, "ode")
        '1e-20 <= theta <= pi/2 for a thick disk (e > 0) with the ode method'
        """
        op = "<=" if self.lower_inclusive else "<"
        if planar:
            upper = f"{name} {op} pi - {self.lower}" if self.lower != "0" else f"{name} < pi"
            text = f"{self.lower} {op} {upper} for a planar disk (e = 0)"
        else:
            text = f"{self.lower} {op} {name} <= pi/2 for a thick disk (e > 0)"
        return text if self.lower == "0" else text + f" with the {method} method"

    def check(self, items: Iterable[tuple[object, str]], planar: bool, method: str) -> None:
        """Refuse, before any work, a tilt (value, name) below the floor (or above π − floor).

        The disk's own domain is checked as the tilts are read (:func:`read`); a method without
        a floor checks nothing here. The comparison is exact.

        Examples
        --------
        >>> Domain(THETA_MIN_ODE, True).check([("1e-20", "theta")], False, "ode")
        >>> Domain(THETA_MIN_ODE, True).check([("1e-21", "theta0")], False, "ode")
        Traceback (most recent call last):
        ...
        heundisk.errors.ParameterError: theta0 must satisfy theta0 >= 1e-20 with the ode method ...
        """
        if self.lower == "0":
            return
        low = read(self.lower, "lower", planar=True)
        op = ">=" if self.lower_inclusive else ">"
        floor = float(self.lower) * 2 + 1e-12  # far enough above the bound for a float estimate
        for value, name in items:
            if type(value) is ExactTilt:
                # a grid point lies in (0, π/2]: only the lower bound is in question, and a
                # float estimate of a + b·π decides it unless a and b·π nearly cancel
                (an, ad), (bn, bd) = value._a, value._b
                # |a|, |b| < 8 tested in integers first: a huge a or b would overflow float()
                if (
                    abs(an) < 8 * abs(ad)
                    and abs(bn) < 8 * abs(bd)
                    and (an / ad + bn / bd * math.pi > floor)
                ):
                    continue
            form = read(value, name, planar=planar)
            if isinstance(value, mpmath.mpf) and floor < float(value) < 3.1415926 - floor:
                continue  # a binary number far inside
            below = (form - low).sign()
            if below < 0 or (below == 0 and not self.lower_inclusive):
                raise ParameterError(
                    name,
                    _describe_value(form, 5),
                    f"{name} {op} {self.lower} with the {method} method (closer to 0 use heun "
                    "or hypergeometric)",
                )
            above = (PI - form - low).sign()
            if planar and (above < 0 or (above == 0 and not self.lower_inclusive)):
                raise ParameterError(
                    name,
                    _describe_value(form, 20),
                    f"{name} {'<=' if self.lower_inclusive else '<'} pi - {self.lower} with the "
                    f"{method} method (closer to pi use heun or hypergeometric)",
                )


# ---------------------------------------------------------------------------------------------
# the front end's reading: the value, the ball and the point a method evaluates at, at once


@functools.lru_cache(maxsize=64)
def half_pi_down(work: int) -> mpmath.mpf:
    """π/2 rounded down at `work` digits: the binary point below the upright (cached).

    Examples
    --------
    >>> with mpmath.workdps(60):
    ...     half_pi_down(30) < mpmath.pi / 2 < half_pi_down(30) + mpmath.mpf(10) ** -29
    True
    """
    with mpmath.workdps(work):
        return mpmath.mpf(mpf_shift(mpf_pi(mpmath.mp.prec, round_floor), -1))


@functools.lru_cache(maxsize=64)
def _constants(work: int) -> tuple:
    """2 ulp (relative) at `work` digits as an exact ball, and π/2 rounded down: shared by tilts."""
    from .core.balls import arb_from_mpf

    with mpmath.workdps(work):
        unit = mpmath.ldexp(1, 2 - mpmath.mp.prec)
    return arb_from_mpf(unit), half_pi_down(work)


def half_pi_radius(point: mpmath.mpf, work: int) -> flint.arb:
    """A bound of |π/2 − point| for the point π/2 rounded down at `work` digits.

    Examples
    --------
    >>> half_pi_radius(half_pi_down(30), 30) < 1e-29
    True
    """
    import flint

    from .core.balls import arb_from_mpf

    with mpmath.workdps(work):
        ulp = arb_from_mpf(mpmath.ldexp(1, 1 - mpmath.mp.prec))
        return flint.arb((abs(arb_from_mpf(point)) * ulp).upper())


_UNSET = object()


class TiltAt:
    """A tilt read at the working precision, and where the methods evaluate for it.

    ``value`` is θ̃, the tilt as the table shows it; ``theta`` an arb ball that holds the true
    tilt; ``point`` the exact binary point the methods see (θ̃ or π − θ̃, in (0, π/2]);
    ``radius`` an arb upper bound of |true point − point| (0: exact), formed from ``ball`` on
    first use when not given; ``reflected`` is true for a planar disk at θ > π/2 (the values come
    from the basis at π − θ); ``source`` is the tilt as given, with its exact form ``form`` (to
    recognise θ0 itself); ``ball`` holds the true point, for the methods that enclose tilts.
    """

    __slots__ = ("_form", "_radius", "ball", "point", "reflected", "source", "theta", "value")

    def __init__(self, value, theta, point, radius, reflected, source, ball=None, form=_UNSET):
        self.value, self.theta, self.point = value, theta, point
        self._radius, self.reflected, self.source, self.ball = radius, reflected, source, ball
        self._form: object = form

    @property
    def radius(self) -> flint.arb:
        """A bound of |true point − point|."""
        import flint

        from .core.balls import arb_from_mpf

        if self._radius is None:  # a short path kept the ball only: the bound from it
            self._radius = flint.arb(abs(self.ball - arb_from_mpf(self.point)).upper())
        return self._radius

    @property
    def form(self) -> Exact | None:
        """The exact tilt (:func:`exact_form` of the source), formed only when asked for."""
        if self._form is _UNSET:
            self._form = exact_form(self.source)
        return self._form  # type: ignore[return-value]

    def sin_cos(self) -> tuple[flint.arb, flint.arb]:
        """Balls of sin θ and cos θ of the true tilt (what the relation (17) takes).

        For a reflected tilt they come from the point π − θ (sin θ = sin(π − θ),
        cos θ = −cos(π − θ)): next to π, the ball of θ itself holds sin θ only to its absolute
        radius, wider than sin θ at θ = π − 1e-300.
        """
        if not self.reflected:
            return self.theta.sin_cos()
        s, c = self.point_ball().sin_cos()
        return s, -c

    def point_ball(self) -> flint.arb:
        """An arb ball that contains the true point (π − θ for a reflected tilt)."""
        import flint

        from .core.balls import arb_from_mpf

        if self.ball is None:
            pt = arb_from_mpf(self.point)
            self.ball = pt if self.radius == 0 else pt + flint.arb(0, self.radius)
        return self.ball


def _is(form: Exact | None, x: mpmath.mpf) -> bool:
    """True if the exact tilt `form` is the binary number x itself."""
    q = None if form is None else form.as_fraction()
    return q is not None and q == to_fraction(x, "theta")


def _grid_points(values: Sequence[object], work: int) -> list[TiltAt | None]:
    """The short path of :func:`tilt_at` for grid points a + b·π below π/2 (None: not one).

    θ̃ is a + b·π rounded to nearest at `work` digits from the same ball as
    :meth:`ExactTilt.mpf_at` (so the same binary number); that ball, which holds the true tilt,
    is kept for the methods that evaluate over balls. One precision context for the whole list.
    """
    from .core.balls import working_precision

    prec = dps_to_prec(work)
    make = mpmath.mp.make_mpf
    out: list[TiltAt | None] = []
    with working_precision(prec + 70):
        for value in values:
            if type(value) is not ExactTilt:
                out.append(None)
                continue
            ball = value.ball()
            if ball.rel_accuracy_bits() < prec + 10:
                out.append(None)  # a and b·π cancel: the general path reads it
                continue
            man, exp = ball.mid().man_exp()
            theta = make(from_man_exp(int(man), int(exp), prec, "n"))
            # comfortably below π/2 (the general path clamps a rounding above it) and above 0
            if 0.0 < float(theta) < 1.5707963267:
                out.append(TiltAt(theta, ball, theta, None, False, value, ball))
            else:
                out.append(None)
    return out


def _binary_point(value: mpmath.mpf, work: int) -> TiltAt | None:
    """The short path of :func:`tilt_at` for an mpf below π/2: the tilt is that binary number."""
    from .core.balls import arb_from_mpf

    sign, man, exp, _bc = value._mpf_
    # a tiny or huge mpf, or one next to π/2, takes the general path (float() would not tell)
    if sign or not man or not 1e-300 < float(value) < 1.5707963267:
        return None
    theta = mpmath.mp.make_mpf(from_man_exp(man, exp, dps_to_prec(work), "n"))
    ball = arb_from_mpf(value)
    # the radius |value − θ̃| is formed from the ball if a method asks for it (0 when equal)
    return TiltAt(theta, ball, theta, None, False, value, ball)


def tilts_at(values: Sequence[object], work: int, planar: bool) -> list[TiltAt]:
    """:func:`tilt_at` of every value, grid points through their short path together."""
    fast = _grid_points(values, work) if any(type(v) is ExactTilt for v in values) else None
    return [
        t if fast is not None and (t := fast[i]) is not None else tilt_at(v, work, planar)
        for i, v in enumerate(values)
    ]


def tilt_at(value: object, work: int, planar: bool, name: str = "theta") -> TiltAt:
    """The tilt `value` read at `work` digits for the front end (see :class:`TiltAt`).

    For a planar disk at θ > π/2 the point is π − θ, from the exact form (:func:`reflect`),
    rounded far beyond `work`.

    Examples
    --------
    >>> with mpmath.workdps(30):
    ...     t = tilt_at("129deg", 30, planar=True)
    ...     t.reflected, abs(t.point - parse_theta("51deg", 30)) < 1e-29
    (True, True)
    """
    import flint

    from .core.balls import arb_from_mpf, flint_context

    kind = type(value)
    if kind is mpmath.mpf or kind is ExactTilt:
        fast = _binary_point(value, work) if kind is mpmath.mpf else _grid_points([value], work)[0]
        if fast is not None:
            return fast
    form = read(value, name, planar=planar)  # π/2 rounded up is π/2 here
    theta = form.value(work)
    source = value
    unit_ball, half = _constants(work)
    if theta <= half:
        # the common case: the point is θ̃ itself, one rounding (none if θ̃ is exact)
        with flint_context(work + 10):
            th = arb_from_mpf(theta)
            if _is(form, theta):
                return TiltAt(theta, th, theta, flint.arb(0), False, source, form=form)
            radius = flint.arb((abs(th) * unit_ball).upper())
            return TiltAt(theta, th + flint.arb(0, radius), theta, radius, False, source, form=form)
    with mpmath.workdps(work):
        unit = mpmath.ldexp(1, 2 - mpmath.mp.prec)  # two units in the last place, relative
        reflected = planar and theta > half
        if reflected:
            # π − θ from the exact form, read far beyond `work` (θ may be close to π)
            read_at = work + 30
            point_form = PI - form
            point = point_form.value(read_at)
            # the reading of π − θ, relative to π − θ itself (which may be tiny: θ next to π)
            slack = abs(point) * mpmath.mpf(10) ** (1 - read_at)
        else:
            point = min(theta, half)
            point_form = form
            slack = theta - point  # the clamp of π/2 rounded up to π/2 rounded down
    with flint_context(work + 10):
        th = arb_from_mpf(theta)
        th_rad = 0 if _is(form, theta) else (abs(th) * arb_from_mpf(unit)).upper()
        if _is(point_form, point):
            radius = flint.arb(0)
        else:
            pt = arb_from_mpf(point)
            radius = flint.arb((abs(pt) * arb_from_mpf(unit) + arb_from_mpf(slack)).upper())
        ball = th + flint.arb(0, th_rad)
    return TiltAt(theta, ball, point, radius, reflected, source, form=form)


# ---------------------------------------------------------------------------------------------
# lists of tilts, and printing


def as_tilts(thetas: object, name: str = "thetas") -> list[object]:
    """The tilts of `thetas` as a list: a scalar is one tilt, an iterable gives its items.

    Parameters
    ----------
    thetas : tilt or iterable of tilts
        A tilt is a str (``"pi/6"``, ``"30deg"``; a bare string is *one* tilt, not its
        characters), an int, a Fraction, a float or numpy float (float32, float64, longdouble:
        each is its exact binary value), a Decimal or an mpmath.mpf. Iterables may be lists,
        tuples, generators, numpy 0-d or 1-d arrays.
    name : str
        The parameter's name in error messages.

    Returns
    -------
    list
        Strings and mpf values unchanged (each solver reads them at its own precision);
        numbers as exact Fractions, so that no solver sees a binary rounding twice.

    Raises
    ------
    ParameterError
        If an item is not a real number or a string, or an array is not 0-d or 1-d.

    Examples
    --------
    >>> import numpy as np
    >>> as_tilts("0.3")
    ['0.3']
    >>> as_tilts(np.array([0.5, 0.25], dtype=np.float32))
    [Fraction(1, 2), Fraction(1, 4)]
    >>> as_tilts(t for t in ("pi/6", 1))
    ['pi/6', Fraction(1, 1)]
    >>> as_tilts([[0.1]])
    Traceback (most recent call last):
    ...
    heundisk.errors.ParameterError: thetas[0] must satisfy a tilt: a str, an int, ...
    """
    ndim = getattr(thetas, "ndim", None)
    if ndim is not None and hasattr(thetas, "ravel"):
        array: Any = thetas  # a numpy array (numpy is not imported here)
        if ndim > 1:
            raise ParameterError(name, f"an array of shape {array.shape}", "a 0-d or 1-d array")
        items = [array[()]] if ndim == 0 else list(array)
    elif isinstance(thetas, str | Real | Decimal | mpmath.mpf) and not isinstance(thetas, bool):
        items = [thetas]
    elif isinstance(thetas, Iterable) and not isinstance(thetas, bytes):
        items = list(thetas)
    else:
        raise ParameterError(name, repr(thetas), "a tilt or an iterable of tilts")
    out: list[object] = []
    for i, t in enumerate(items):
        if getattr(t, "ndim", None) == 0 and hasattr(t, "item"):
            t = t[()]  # a numpy 0-d array is its scalar
        if isinstance(t, str | mpmath.mpf):
            out.append(t)
        elif isinstance(t, Real | Decimal) and not isinstance(t, bool):
            out.append(to_fraction(t, f"{name}[{i}]"))
        else:
            raise ParameterError(
                f"{name}[{i}]",
                repr(t),
                "a tilt: a str, an int, a Fraction, a float, a numpy number or an mpmath.mpf",
            )
    return out


def format_tilt(theta: mpmath.mpf, dps: int, planar: bool = False) -> str:
    """θ rounded to `dps` significant digits, toward the interior where it would leave the domain.

    The domain is (0, π/2] for a thick disk and (0, π) for a planar one (``planar=True``).
    Rounded to nearest, π/2 prints as 1.570796326794897 (16 digits), which lies above π/2 and
    would be refused as input for a thick disk; such a tilt is rounded down at its last digit
    instead (1.570796326794896), so that every printed tilt reads back as a valid tilt. The error
    is then below one unit in the last digit (rather than half a unit). Every other tilt is
    rounded to nearest.

    Examples
    --------
    >>> with mpmath.workdps(30):
    ...     format_tilt(mpmath.pi / 2, 16), format_tilt(mpmath.mpf("0.25"), 16)
    ('1.570796326794896', '0.25')
    >>> with mpmath.workdps(30):
    ...     format_tilt(mpmath.mpf("1.6"), 16, planar=True), format_tilt(mpmath.pi, 16, planar=True)
    ('1.6', '3.141592653589793')
    """
    text = decimal_string(theta, dps)  # = mpmath.nstr(theta, dps)
    if "e" in text or "E" in text:
        return text  # tiny: far from the upper end
    if float(text) < (3.1415926 if planar else 1.5707963):
        return text  # inside by far more than the rounding of float(): no exact test needed
    excess = (Exact.rational(Fraction(text)) - (PI if planar else HALF_PI)).sign()
    if excess < 0 or (excess == 0 and not planar):
        return text
    exact = to_fraction(theta, "theta")
    with localcontext() as ctx:
        ctx.prec, ctx.rounding = dps, ROUND_DOWN
        down = Decimal(exact.numerator) / Decimal(exact.denominator)
    digits = str(down)
    if "." in digits:
        digits = digits.rstrip("0")
        digits = digits + "0" if digits.endswith(".") else digits
    else:
        digits += ".0"
    return digits
