"""The hypergeometric method: Gauss 2F1 through the Riemann form (23), connected to b1, b2.

A thin adapter over :func:`heundisk.hypergeometric.evaluate`, which computes every value with
mpmath (``hyp2f1``; b1 in the band around π/6 by the Taylor series of the hypergeometric equation
from ``hyp2f1`` values at its centres; b2 and states by the closed forms of
:mod:`heundisk.hypergeometric.forms`) and again, independently, with python-flint's
``acb_hypgeom_2f1`` in balls,
and returns the mpmath value only where it lies within 10^−(dps+1) of every point of the flint
ball. Given flint, that is a rigorous bound of the error of the mpmath value as a value of the
*closed forms* of :mod:`heundisk.hypergeometric.forms` (both libraries evaluate the same forms).
That the closed forms are b1 and b2 rests on connection formulas derived by hand (A&S 15.3.12,
DLMF 15.10.21; see :mod:`heundisk.hypergeometric.connection`) and checked numerically against the
heun method by the tests, not proven by the code: the guarantee is ``"checked"``, not
``"proven"``.
"""

from __future__ import annotations

from collections.abc import Sequence

import mpmath

from ..errors import PrecisionLossError
from ..parameters import Disk
from .base import BasisValues, Method, ball_from_digits

__all__ = ["HypergeometricMethod"]

_ZERO_RETRIES = 4
_DEFAULT_GUARD = 15  # heundisk.hypergeometric._precision.GUARD (a test keeps them equal)


class HypergeometricMethod(Method):
    """b1, b2 from 2F1 and the connection formulas (:mod:`heundisk.hypergeometric`).

    Examples
    --------
    >>> from heundisk.solving.front import solve
    >>> solve(Disk.thin(), ["pi/4"], method="hypergeometric", dps=12).rows()[0][1]
    '1.29618448361'
    """

    name = "hypergeometric"
    guarantee = "checked"
    backend = "heundisk.hypergeometric (mpmath hyp2f1, checked by flint acb_hypgeom_2f1)"

    partial_basis = True

    def basis(
        self,
        disk: Disk,
        thetas: Sequence[mpmath.mpf],
        dps: int,
        need: tuple[bool, bool] = (True, True),
    ) -> list[BasisValues]:
        """Balls of b1, b1', b2, b2' from :func:`heundisk.hypergeometric.evaluate`."""
        from ..hypergeometric import evaluate

        points = list(thetas)
        values = _raw(evaluate, disk, points, dps, need, _DEFAULT_GUARD)
        # A value that cancels completely in the connection formulas (db1/dθ ~ θ of a planar
        # disk at tiny θ: its O(1) terms cancel to O(θ)) comes back as an exact 0 at both
        # precisions; more guard digits resolve it (about log10(1/θ) of them). The digits asked
        # for stay `dps`: the cancelling value has fewer digits than the working precision.
        guard = _DEFAULT_GUARD
        for _ in range(_ZERO_RETRIES):
            zeros = [i for i, v in enumerate(values) if any(x == 0 for x in v if x is not None)]
            if not zeros:
                break
            guard = 2 * guard + dps + 20
            again = _raw(evaluate, disk, [points[i] for i in zeros], dps, need, guard)
            for i, v in zip(zeros, again, strict=True):
                values[i] = v
        return [
            BasisValues(*(None if x is None else ball_from_digits(x, dps) for x in v))
            for v in values
        ]


def _raw(
    evaluate, disk: Disk, thetas: list, dps: int, need: tuple[bool, bool], guard: int
) -> list[tuple]:
    none = [(None, None)] * len(thetas)
    # the default guard is evaluate's own: passed only when raised (a stand-in for evaluate, as
    # the A/B benchmark's older revision, need not take it)
    kw = {"dps": dps} if guard == _DEFAULT_GUARD else {"dps": dps, "guard": guard}
    one = evaluate(disk, thetas, 1, 0, **kw) if need[0] else none
    two = evaluate(disk, thetas, 0, 1, **kw) if need[1] else none
    if len(one) != len(thetas) or len(two) != len(thetas):
        raise PrecisionLossError("the hypergeometric method returned the wrong number of values")
    return [(*u, *w) for u, w in zip(one, two, strict=True)]
