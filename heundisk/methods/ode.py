"""The ODE method: Taylor integration of the first-order system (17)–(18) in θ, in balls.

A thin adapter over :func:`heundisk.integrate.enclose`. b1 and b2 start at
:func:`heundisk.integrate.seed_point`, θ = 2 atan(1/8), from the heun method's own Frobenius
series (:func:`heundisk.frobenius.series.frobenius_centre`): for b1 and b2 this method is
independent of heun only beyond that seed. A state is integrated from the state itself. The balls
of b and v0 are handed to the front end as they are (enclosures at one working precision over
the whole tilt ball; the front end checks their digits and asks again with more). The balls hold the
rounding errors and a proven majorant bound of the Taylor truncation error (from the partial
fractions of the system's coefficients), so the guarantee is ``"proven"``
(:data:`ODE_GUARANTEE`, which a test keeps equal to :data:`heundisk.integrate.GUARANTEE`).
"""

from __future__ import annotations

from collections.abc import Sequence

import mpmath

from ..parameters import Disk
from ..tilt import THETA_MIN_ODE
from .base import Method, Start, StateValues, UnresolvedValue

__all__ = ["ODE_GUARANTEE", "OdeMethod"]

ODE_GUARANTEE = "proven"
"""The ODE method's guarantee: "proven" since :mod:`heundisk.taylor` bounds the truncation error
rigorously (set it here, nowhere else; not imported from :mod:`heundisk.integrate`, which would
load numpy and scipy with the registry)."""


class OdeMethod(Method):
    """b and v0 of a state by direct integration (:mod:`heundisk.integrate`).

    Examples
    --------
    >>> from heundisk.solving.front import solve
    >>> solve(Disk.thin(), ["pi/4"], method="ode", dps=12).rows()[0][1]
    '1.29618448361'
    """

    name = "ode"
    guarantee = ODE_GUARANTEE
    integrates_state = True
    encloses_tilts = True
    theta_min = THETA_MIN_ODE
    backend = "heundisk.integrate (Taylor series of (17)-(18))"

    def start(self, disk: Disk, solution: str, dps: int, lowest: mpmath.mpf) -> Start:
        """b1 or b2 from θs = 2 atan(1/8) (:func:`heundisk.integrate.seed_point`).

        The state there is not computed here: :func:`heundisk.integrate.enclose` computes it from
        the Frobenius series at each working precision it tries (``b0``, ``v00`` are None).
        """
        from ..integrate import seed_point

        # no down_to: the front end has checked the exact tilts against domain() already, and
        # `lowest`, a rounding of one, may lie an ulp below the floor it equals
        return Start(seed_point(solution, dps=dps), None, None, dps - 3)

    def integrate(
        self, disk: Disk, thetas: Sequence[mpmath.mpf], start: Start, dps: int
    ) -> list[StateValues]:
        """Balls of b and v0 by :func:`heundisk.integrate.enclose` from `start`.

        Tilts given as balls (the front end's, ``encloses_tilts``) are enclosed whole, and the
        balls of one working precision are returned uncertified: the front end checks every
        value and asks again with more digits.
        """
        from flint import arb

        from ..integrate import enclose

        points = list(thetas)
        b, v0 = enclose(
            disk,
            points,
            start.theta0,
            start.b0,
            start.v00,
            dps=dps,
            initial_digits=start.digits,
            certify=not any(isinstance(t, arb) for t in points),
        )
        out = []
        for x, y in zip(b, v0, strict=True):
            if x == 0 or y == 0:
                # a value that vanished to all digits: a relative method cannot vouch for an
                # exact 0 there (the front end decides with more digits)
                raise UnresolvedValue("a method returned 0 for a value it should resolve")
            out.append(StateValues(x, y))
        return out
