r"""The motion of the rolling disk, solved by quadratures (the integrability of the paper).

b(θ) and v0(θ) are first integrals; with the energy integral the tilt obeys
:math:`\dot\theta^2 = 2(E - U(\theta))/J` and everything else follows by quadratures.

Modules (each named after its concept):

``potential``
    The energy E of a state (an :class:`heundisk.InitialState` with ``theta_dot0``) and the
    effective potential U(θ) along the invariant curve.
``turning_points``
    Roots of E − U bracketing θ0, their isolation and refinement, and the kind of motion.
``series``
    Trigonometric interpolation at any precision (the engine of the quadratures).
``quadrature``
    Period, advances of the precession Δφ and of the rolling angle Δψ, contact displacement,
    times to the turning points.
``trajectory``
    The motion at given times, and the summary of a state.
``forces``
    The normal force and the friction the rolling needs, along the motion.
``rosette``
    The contact path over many periods: its centre, radius and mean velocity (drift).

Examples
--------
>>> from heundisk import Disk, InitialState
>>> mo = Motion(Disk.euler_toy(), InitialState("1.0", "1", "-2", theta_dot0=0), dps=20)
>>> mo.summary().kind
'nutation'
"""

from typing import Any

from .potential import EffectivePotential
from .trajectory import COLUMNS, Motion, MotionSummary, TimeSeries
from .turning_points import KINDS

__all__ = [
    "COLUMNS",
    "KINDS",
    "EffectivePotential",
    "Motion",
    "MotionSummary",
    "TimeSeries",
]


def __getattr__(name: str) -> Any:
    # MotionState(θ0, θ̇0, b0, v0), the former second state type (θ̇0 second): kept for a
    # transition only, it warns and builds the one state, InitialState(θ0, b0, v0, theta_dot0=θ̇0)
    if name == "MotionState":
        import warnings

        warnings.warn(
            "heundisk.motion.MotionState is deprecated: use "
            "heundisk.InitialState(theta0, b0, v0, theta_dot0=...)",
            DeprecationWarning,
            stacklevel=2,
        )
        from ..state import InitialState

        def MotionState(theta0: object, theta_dot0: object, b0: object, v0: object):
            return InitialState(theta0, b0, v0, theta_dot0=theta_dot0)

        return MotionState
    raise AttributeError(f"module {__name__!r} has no attribute {name!r}")
