"""Guard digits and the two-precision check shared by the 2F1 evaluations."""

from __future__ import annotations

from collections.abc import Callable, Sequence

import mpmath

from ..errors import PrecisionLossError

__all__ = ["GUARD", "agree", "stable"]

GUARD = 15
"""Default guard digits: covers the cancellation inside mpmath's degenerate 2F1 transformations
(A − B = 2 at z = ∞, c − a − b = −2 at ζ = 1), which hyp2f1 handles by its own perturbation."""

_RETRIES = 4


def agree(first: Sequence, second: Sequence, dps: int) -> bool:
    """True if every component of `first` matches `second` to ``dps + 1`` significant digits."""
    with mpmath.workdps(dps + 10):
        tol = mpmath.mpf(10) ** (-dps - 1)
        for u, v in zip(first, second, strict=True):
            if not (mpmath.isfinite(u) and mpmath.isfinite(v)):
                return False
            if abs(u - v) > tol * abs(v):
                return False
    return True


def stable(
    compute: Callable[[int], Sequence], dps: int, guard: int = GUARD, what: str = "value"
) -> list:
    """Run ``compute(wp)`` at two working precisions until they agree; round once to `dps`.

    Parameters
    ----------
    compute : callable
        ``compute(wp)`` returns a sequence of mpf/mpc computed with ``wp`` decimal digits.
    dps : int
        Digits wanted.
    guard : int
        First guard digits; doubled (up to four times) while the two runs disagree.
    what : str
        Name of the quantity, for the error message.

    Returns
    -------
    list
        The more precise run, rounded to `dps` digits.

    Raises
    ------
    PrecisionLossError
        If the runs never agree to ``dps + 1`` digits.

    Examples
    --------
    >>> def compute(wp):
    ...     with mpmath.workdps(wp):
    ...         return [mpmath.exp(1)]
    >>> [mpmath.nstr(v, 20) for v in stable(compute, 20)]
    ['2.7182818284590452354']
    """
    g = guard
    for _ in range(_RETRIES):
        low = compute(dps + g)
        high = compute(dps + 2 * g)
        if agree(low, high, dps):
            with mpmath.workdps(dps):
                return [+v for v in high]
        g *= 2
    raise PrecisionLossError(
        f"{what}: two working precisions (up to {dps + g} digits) disagree beyond {dps} digits"
    )
