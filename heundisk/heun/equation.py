r"""Heun's equation (DLMF 31.2.1) with exact parameters, and its numbers as balls.

.. math::

    w'' + \Big(\frac{\gamma}{z} + \frac{\delta}{z-1} + \frac{\epsilon}{z-a}\Big) w'
        + \frac{\alpha\beta z - q}{z(z-1)(z-a)}\, w = 0, \qquad
    \epsilon = \alpha + \beta + 1 - \gamma - \delta,

written here with polynomial coefficients :math:`p_2 w'' + p_1 w' + p_0 w = 0`,

.. math::

    p_2 = z(z-1)(z-a), \quad
    p_1 = \gamma (z-1)(z-a) + \delta z (z-a) + \epsilon z (z-1), \quad
    p_0 = \alpha\beta z - q.

Every parameter is kept *exactly* (a complex rational, :class:`Exact`): the geometry (is z on a
cut, is a singular point inside a triangle) is decided exactly, and the balls are formed at
whatever precision a computation asks for.
"""

from __future__ import annotations

import re
from dataclasses import dataclass
from fractions import Fraction
from numbers import Complex

import mpmath
from flint import acb, arb, fmpq

from ..core.numbers import to_fraction
from ..errors import ParameterError

__all__ = ["MAX_ABS", "Exact", "HeunEquation", "exact_complex", "shown"]


@dataclass(frozen=True)
class Exact:
    """A complex rational re + i im (both :class:`~fractions.Fraction`)."""

    re: Fraction
    im: Fraction = Fraction(0)

    def __add__(self, o: Exact) -> Exact:
        return Exact(self.re + o.re, self.im + o.im)

    def __sub__(self, o: Exact) -> Exact:
        return Exact(self.re - o.re, self.im - o.im)

    def __mul__(self, o: Exact) -> Exact:
        return Exact(self.re * o.re - self.im * o.im, self.re * o.im + self.im * o.re)

    def scale(self, t: Fraction) -> Exact:
        """t times self (t rational)."""
        return Exact(self.re * t, self.im * t)

    def conj(self) -> Exact:
        """The complex conjugate."""
        return Exact(self.re, -self.im)

    def abs2(self) -> Fraction:
        """|self|^2, exactly."""
        return self.re * self.re + self.im * self.im

    @property
    def is_real(self) -> bool:
        """Whether the imaginary part is 0."""
        return self.im == 0

    def ball(self) -> acb:
        """The ball of this number at the current flint precision (exact if dyadic and short)."""
        re = arb(fmpq(self.re.numerator, self.re.denominator))
        if self.im == 0:
            return acb(re)
        return acb(re, arb(fmpq(self.im.numerator, self.im.denominator)))

    def __complex__(self) -> complex:
        # cached: the path planner asks for the float of the same point many times
        c = self.__dict__.get("_complex")
        if c is None:
            c = complex(float(self.re), float(self.im))
            object.__setattr__(self, "_complex", c)
        return c

    def mp(self) -> mpmath.mpf | mpmath.mpc:
        """The number at the current mpmath precision (rounded once per part)."""
        re = mpmath.mpf(self.re.numerator) / self.re.denominator
        if self.im == 0:
            return re
        return mpmath.mpc(re, mpmath.mpf(self.im.numerator) / self.im.denominator)

    def __str__(self) -> str:
        # for messages: a long exact part (1e400 is a 401-digit integer) in a short form
        if self.im == 0:
            return _short(self.re)
        sign = "+" if self.im >= 0 else "-"
        return f"{_short(self.re)}{sign}{_short(abs(self.im))}j"


def _short(x: Fraction) -> str:
    """x exactly when that is short, else to 15 significant digits (``1.0e+400``)."""
    text = str(x)
    if len(text) <= 40:
        return text
    with mpmath.workdps(20):
        return mpmath.nstr(mpmath.mpf(x.numerator) / x.denominator, 15)


MAX_ABS = 10**100
"""The largest |z| and |parameter| accepted: the continuation plans its steps in floats, whose
products of three such numbers (p_2 at a centre) stay far inside the float range."""


def shown(value: object, x: Exact) -> str:
    """How to echo an input in a message: the user's text, else the number in short form."""
    if isinstance(value, str):
        return value.strip()
    return str(x)


_REAL = r"(?:\d+(?:\.\d*)?|\.\d+)(?:[eE][+-]?\d+)?(?:/\d+)?"
_IMAG = re.compile(rf"^(?P<im>[+-]?(?:{_REAL})?)[jJ]$")
_COMPLEX = re.compile(rf"^(?P<re>[+-]?{_REAL})(?:(?P<im>[+-](?:{_REAL})?)[jJ])?$")


def exact_complex(value: object, name: str) -> Exact:
    """Read a parameter exactly: int, Fraction, float, complex, str, mpmath.mpf/mpc, numpy number.

    Strings may be real (``"0.3"``, ``"1/3"``, ``"1e-3"``) or complex in Python's notation
    (``"0.5+0.2j"``, ``"-2j"``, ``"(1-1/3j)"`` means 1 − (1/3)i); they are read exactly. A
    float or complex is the exact binary number it holds.

    Examples
    --------
    >>> exact_complex("0.5+0.2j", "z")
    Exact(re=Fraction(1, 2), im=Fraction(1, 5))
    >>> exact_complex("1/3", "a").re
    Fraction(1, 3)
    >>> exact_complex("x", "q")
    Traceback (most recent call last):
    ...
    heundisk.errors.ParameterError: q must satisfy a finite complex number, got 'x'
    >>> exact_complex("-1e300", "z")
    Traceback (most recent call last):
    ...
    heundisk.errors.ParameterError: z must satisfy |z| <= 1e100, got -1e300
    """
    x = _read_complex(value, name)
    if x.abs2() > MAX_ABS * MAX_ABS:
        raise ParameterError(name, shown(value, x), f"|{name.split('[')[0]}| <= 1e100")
    return x


def _read_complex(value: object, name: str) -> Exact:
    if getattr(value, "ndim", None) == 0 and hasattr(value, "item"):
        value = value[()]  # type: ignore[index]
    allowed = "a finite complex number"
    if isinstance(value, Exact):
        return value
    if isinstance(value, mpmath.mpc):
        return Exact(to_fraction(value.real, name), to_fraction(value.imag, name))
    if isinstance(value, str):
        text = value.strip().replace(" ", "")
        if text.startswith("(") and text.endswith(")"):
            text = text[1:-1]
        m = _IMAG.match(text) or _COMPLEX.match(text)
        if m is None:
            raise ParameterError(name, repr(value), allowed)
        re_text = m.groupdict().get("re")
        re_part = to_fraction(re_text, name) if re_text else Fraction(0)
        im_text = m.group("im")
        if im_text is None:
            im_part = Fraction(0)
        elif im_text in ("", "+", "-"):
            im_part = Fraction(-1 if im_text == "-" else 1)
        else:
            im_part = to_fraction(im_text, name)
        return Exact(re_part, im_part)
    if isinstance(value, bool):
        raise ParameterError(name, repr(value), allowed)
    if isinstance(value, complex) or (
        isinstance(value, Complex)
        and not isinstance(value, int | Fraction | float)
        and hasattr(value, "imag")
        and not hasattr(value, "as_integer_ratio")
    ):
        try:
            c = complex(value)
        except (TypeError, ValueError, OverflowError):
            raise ParameterError(name, repr(value), allowed) from None
        return Exact(to_fraction(c.real, name), to_fraction(c.imag, name))
    try:
        return Exact(to_fraction(value, name))
    except ParameterError:
        raise ParameterError(name, repr(value), allowed) from None


@dataclass(frozen=True)
class HeunEquation:
    """Heun's equation (DLMF 31.2.1) with exact parameters a, q, α, β, γ, δ (ε by 31.2.2).

    Examples
    --------
    >>> eq = HeunEquation.read(2, "1/2", 1, 1, 1, 1)
    >>> eq.epsilon
    Exact(re=Fraction(1, 1), im=Fraction(0, 1))
    """

    a: Exact
    q: Exact
    alpha: Exact
    beta: Exact
    gamma: Exact
    delta: Exact

    @classmethod
    def read(
        cls, a: object, q: object, alpha: object, beta: object, gamma: object, delta: object
    ) -> HeunEquation:
        """Read and validate the parameters (one :class:`ParameterError` line on bad input)."""
        vals = {
            n: exact_complex(v, n)
            for n, v in (
                ("a", a),
                ("q", q),
                ("alpha", alpha),
                ("beta", beta),
                ("gamma", gamma),
                ("delta", delta),
            )
        }
        A = vals["a"]
        if Exact(Fraction(0)) == A or Exact(Fraction(1)) == A:
            raise ParameterError("a", shown(a, A), "a complex number other than 0 and 1")
        g = vals["gamma"]
        if g.im == 0 and g.re.denominator == 1 and g.re <= 0:
            raise ParameterError(
                "gamma", shown(gamma, g), "a complex number other than 0, -1, -2, ... (DLMF 31.3.1)"
            )
        return cls(**vals)

    @property
    def epsilon(self) -> Exact:
        """ε = α + β + 1 − γ − δ (DLMF 31.2.2)."""
        one = Exact(Fraction(1))
        return self.alpha + self.beta + one - self.gamma - self.delta

    @property
    def is_real(self) -> bool:
        """Whether every parameter is real."""
        return all(
            p.is_real for p in (self.a, self.q, self.alpha, self.beta, self.gamma, self.delta)
        )

    @property
    def singular_points(self) -> tuple[Exact, Exact, Exact]:
        """0, 1 and a (the finite singular points)."""
        return Exact(Fraction(0)), Exact(Fraction(1)), self.a

    def balls(self) -> dict[str, acb]:
        """The parameters (and ε, αβ) as balls at the current flint precision."""
        out = {n: getattr(self, n).ball() for n in ("a", "q", "alpha", "beta", "gamma", "delta")}
        out["epsilon"] = self.epsilon.ball()
        out["ab"] = (self.alpha * self.beta).ball()
        return out

    def on_cut(self, z: Exact) -> bool:
        """Whether z lies on a cut: z = t·1 or z = t·a with real t >= 1 (decided exactly)."""
        for p in (Exact(Fraction(1)), self.a):
            # floats decide when z is clearly off the line through p (relative error ~1e-16);
            # beyond the float range (|z| > 1.8e308) the exact test alone decides
            try:
                zf, pf = complex(z), complex(p)
                clearly_off = abs((zf * pf.conjugate()).imag) > 1e-9 * abs(zf) * abs(pf)
            except OverflowError:
                clearly_off = False
            if clearly_off:
                continue
            w = z * p.conj()  # z / p times |p|^2
            if w.im == 0 and w.re >= p.abs2():
                return True
        return False
