"""Exact reading of numeric input, and the precision argument ``dps``.

Numbers are read exactly: ``"0.3"`` is 3/10, not the double nearest to it. A float is accepted and
kept *exactly* as the binary number it is (so ``0.3`` is 5404319552844595/18014398509481984);
pass a string to mean a decimal.
"""

from __future__ import annotations

import math
from decimal import Decimal
from fractions import Fraction
from numbers import Rational

import mpmath

from .errors import ParameterError

__all__ = ["DPS_MAX", "DPS_MIN", "check_dps", "to_fraction"]

DPS_MIN = 1
DPS_MAX = 10000

Number = int | Fraction | float | str | Decimal | mpmath.mpf


def to_fraction(value: object, name: str) -> Fraction:
    """Convert `value` exactly to a :class:`~fractions.Fraction`.

    Parameters
    ----------
    value : int, Fraction, float, str, Decimal or mpmath.mpf
        Strings may be integers, decimals, scientific notation or ratios: ``"7/27"``, ``"0.3"``,
        ``"1e-3"``. A float or an mpf is taken as the exact binary number it holds.
    name : str
        The parameter's name, used in the error message.

    Returns
    -------
    Fraction
        The exact value.

    Raises
    ------
    ParameterError
        If `value` is not a finite real number.

    Examples
    --------
    >>> to_fraction("7/27", "alpha")
    Fraction(7, 27)
    >>> to_fraction("1e-3", "e")
    Fraction(1, 1000)
    >>> to_fraction(0.5, "beta")
    Fraction(1, 2)
    >>> to_fraction("nan", "e")
    Traceback (most recent call last):
    ...
    heundisk.errors.ParameterError: e must satisfy a finite real number, got 'nan'
    """
    if isinstance(value, bool):
        raise ParameterError(name, repr(value), "a finite real number")
    if isinstance(value, Rational):
        return Fraction(int(value.numerator), int(value.denominator))
    if isinstance(value, float | Decimal):
        if not math.isfinite(value):
            raise ParameterError(name, repr(value), "a finite real number")
        return Fraction(value)
    if isinstance(value, mpmath.mpf):
        if not mpmath.isfinite(value):
            raise ParameterError(name, repr(value), "a finite real number")
        man, exp = value.man_exp
        return Fraction(int(man)) * Fraction(2) ** int(exp)
    if isinstance(value, str):
        text = value.strip().replace(" ", "")
        try:
            result = Fraction(text)
        except (ValueError, ZeroDivisionError):
            raise ParameterError(name, repr(value), "a finite real number") from None
        return result
    raise ParameterError(name, repr(value), "a finite real number")


def check_dps(dps: object, name: str = "dps") -> int:
    """Validate a number of decimal digits.

    Parameters
    ----------
    dps : int
        Decimal digits wanted, ``DPS_MIN <= dps <= DPS_MAX``.
    name : str
        The parameter's name, used in the error message.

    Returns
    -------
    int
        `dps`, unchanged.

    Raises
    ------
    ParameterError
        If `dps` is not an integer in the allowed range.

    Examples
    --------
    >>> check_dps(50)
    50
    >>> check_dps(0)
    Traceback (most recent call last):
    ...
    heundisk.errors.ParameterError: dps must satisfy an integer in [1, 10000], got 0
    """
    if isinstance(dps, bool) or not isinstance(dps, int) or not DPS_MIN <= dps <= DPS_MAX:
        raise ParameterError(name, dps, f"an integer in [{DPS_MIN}, {DPS_MAX}]")
    return dps
