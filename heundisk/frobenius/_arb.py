"""Ball-arithmetic helpers: a scoped flint precision and exact conversions to and from mpmath."""

from __future__ import annotations

from collections.abc import Iterator
from contextlib import contextmanager
from fractions import Fraction

import flint
import mpmath
from flint import arb, fmpq
from mpmath.libmp import dps_to_prec, from_man_exp, round_nearest

__all__ = ["arb_from_fraction", "arb_from_mpf", "mpf_from_arb", "working_precision"]


@contextmanager
def working_precision(bits: int) -> Iterator[None]:
    """Set ``flint.ctx.prec`` to `bits` inside the block, restoring it afterwards."""
    old = flint.ctx.prec
    flint.ctx.prec = bits
    try:
        yield
    finally:
        flint.ctx.prec = old


def arb_from_fraction(q: Fraction) -> arb:
    """The ball of the rational `q` at the current precision (exact if dyadic and short)."""
    return arb(fmpq(q.numerator, q.denominator))


def arb_from_mpf(x: mpmath.mpf) -> arb:
    """The exact ball (radius 0) of the binary number `x`."""
    # mpf.man_exp drops the sign; the raw tuple keeps it
    sign, man, exp, _bc = x._mpf_
    if not man and exp:
        raise ValueError("not a finite number")
    return arb((-int(man) if sign else int(man), int(exp)))


def mpf_from_arb(a: arb, dps: int) -> mpmath.mpf:
    """The midpoint of `a` rounded once (to nearest) to `dps` digits.

    Examples
    --------
    >>> mpf_from_arb(arb(1) / 4, 10)
    mpf('0.25')
    """
    man, exp = a.mid().man_exp()
    raw = from_man_exp(int(man), int(exp), dps_to_prec(dps), round_nearest)
    return mpmath.mp.make_mpf(raw)
