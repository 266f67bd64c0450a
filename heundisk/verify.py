"""Cross-validation of the three methods, and the numbers of digits in which values agree."""

from __future__ import annotations

from collections.abc import Sequence

import mpmath

__all__ = ["agreeing_digits"]


def agreeing_digits(values: Sequence[mpmath.mpf], cap: int) -> int:
    """Number of significant digits in which all `values` agree, at most `cap`.

    The spread ``max|v_i - v_j|`` is measured relative to ``max|v_i|``; equal values (zeros
    included) agree in `cap` digits.

    Parameters
    ----------
    values : sequence of mpmath.mpf
        The same quantity from different methods.
    cap : int
        The largest count reported (the requested precision).

    Returns
    -------
    int

    Examples
    --------
    >>> agreeing_digits([mpmath.mpf("1.2345"), mpmath.mpf("1.2346")], 10)
    4
    >>> agreeing_digits([mpmath.mpf(2), mpmath.mpf(2)], 10)
    10
    """
    with mpmath.workdps(cap + 20):
        scale = max(abs(v) for v in values)
        spread = max(values) - min(values)
        if spread == 0:
            return cap
        if scale == 0:
            return 0
        digits = int(mpmath.floor(-mpmath.log10(spread / scale)))
    return max(0, min(cap, digits))
