"""heundisk: special functions and integrability of the Euler's disk.

A thick disk rolling without slipping on its rim (Cendra & Díaz, Regul. Chaotic Dyn. 12 (2007)
55–67). The precession rate b = dφ/dt as a function of the tilt θ obeys the linear ODE (21),
solved here through Gauss's 2F1 (Eq. 23), through Frobenius series of its Heun form (Eq. 24) and by
direct integration, at any precision.

Examples
--------
>>> import heundisk
>>> heundisk.Disk.euler_toy().gamma
Fraction(94, 29)
"""

from .errors import DisagreementError, HeundiskError, ParameterError, PrecisionLossError
from .parameters import PRESETS, Disk

__version__ = "0.1.0"

__all__ = [
    "PRESETS",
    "DisagreementError",
    "Disk",
    "HeundiskError",
    "ParameterError",
    "PrecisionLossError",
    "__version__",
]
