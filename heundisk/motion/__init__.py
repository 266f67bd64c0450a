r"""The motion of the rolling disk, solved by quadratures (the integrability of the paper).

b(θ) and v0(θ) are first integrals; with the energy integral the tilt obeys
:math:`\dot\theta^2 = 2(E - U(\theta))/J` and everything else follows by quadratures.

Modules (each named after its concept):

``potential``
    The state, its energy E and the effective potential U(θ) along the invariant curve.
``turning_points``
    Roots of E − U bracketing θ0, their isolation and refinement, and the kind of motion.
``series``
    Trigonometric interpolation at any precision (the engine of the quadratures).
``quadrature``
    Period, precession and spin advance, contact displacement, times to the turning points.
``trajectory``
    The motion at given times, and the summary of a state.
``forces``
    The normal force and the friction the rolling needs, along the motion.
``rosette``
    The contact path over many periods: its centre, radius and mean velocity (drift).

Examples
--------
>>> from heundisk import Disk
>>> mo = Motion(Disk.euler_toy(), MotionState("1.0", 0, "1", "-2"), dps=20)
>>> mo.summary().kind
'nutation'
"""

from .potential import EffectivePotential, MotionState
from .trajectory import COLUMNS, Motion, MotionSummary, TimeSeries
from .turning_points import KINDS

__all__ = [
    "COLUMNS",
    "KINDS",
    "EffectivePotential",
    "Motion",
    "MotionState",
    "MotionSummary",
    "TimeSeries",
]
