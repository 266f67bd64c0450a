r"""The contract every method of solving Eq. (21) fulfils (in the style of scipy's ``_ivp``).

A method is a class with

* :attr:`Method.name` — its registry name (``"heun"``);
* :attr:`Method.guarantee` — one of :data:`GUARANTEES`: ``"proven"`` (its enclosures are
  rigorous), ``"checked"`` (two independent evaluations agreed) or ``"estimated"``;
* :meth:`Method.domain` — the tilts it evaluates for a disk, a :class:`Domain`;
* :attr:`Method.precision` — ``"balls"`` (enclosures at any ``dps``) or ``"float64"`` (numpy
  arrays, ``solve(..., dps=None)``, through :meth:`Method.float64`);
* either :meth:`Method.basis` (a *basis method*: enclosures of b1, b1', b2, b2' at tilts, the
  canonical basis of :mod:`heundisk.frobenius`) or, with :attr:`Method.integrates_state` true,
  :meth:`Method.integrate` and :meth:`Method.start` (a *state method*: enclosures of the
  particular solution b, v0 through a state; b' follows from (17)).

The methods see only exact binary tilts in (0, π/2] at one working precision (or, for a method
that sets :attr:`Method.encloses_tilts`, balls that contain the true tilts); everything else
— reading the user's tilts, their rounding error, particular solutions, v0 and db/dθ, the
planar reflection to (π/2, π), cancellation and the zero policy — is done once for all methods
in :mod:`heundisk.solving.front`. A new method is one new module and one line in
:data:`heundisk.methods.REGISTRY` (see ``docs/developing.md``).
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass
from typing import TYPE_CHECKING, ClassVar

import mpmath

from ..errors import MethodContractError, MethodKindError, PrecisionLossError, UnresolvedValue
from ..tilt import Domain  # the contract's domain type; tilts and their domains live in tilt.py

if TYPE_CHECKING:
    import flint
    import numpy as np

    from ..parameters import Disk

__all__ = [
    "GUARANTEES",
    "BasisValues",
    "Domain",
    "Method",
    "Start",
    "StateValues",
    "UnresolvedValue",
    "ball_from_digits",
]

GUARANTEES = ("proven", "checked", "estimated")
"""The guarantees a method can declare, strongest first."""


@dataclass(frozen=True)
class BasisValues:
    """Ball enclosures (python-flint ``arb``) of b1, b1', b2, b2' at one tilt (' = d/dθ)."""

    # None for a pair the caller did not ask for (``need`` of :meth:`Method.basis`)
    b1: flint.arb | None
    db1: flint.arb | None
    b2: flint.arb | None
    db2: flint.arb | None


@dataclass(frozen=True)
class StateValues:
    """Ball enclosures of a particular solution b and its rolling rate v0 at one tilt.

    db/dθ is not part of the contract: the front end takes it from (17) in balls, the same way
    for every method.
    """

    b: flint.arb
    v0: flint.arb


@dataclass(frozen=True)
class Start:
    """Where a state method starts: b(θ0) = b0, v0(θ0) = v00 at an exact tilt θ0.

    ``theta0`` is an exact tilt in (0, π/2]: a string, an exact binary mpf or a
    :class:`heundisk.tilt.Exact` (the reflection π − θ0 of a planar state); ``b0``,
    ``v00`` are exact. If ``digits`` is given, b0 and v00 are themselves computed values with
    that many correct significant digits (e.g. a seed of b1), and the method carries the error.
    """

    theta0: object
    b0: object
    v00: object
    digits: int | None = None


class Method:
    """Base class of the methods; subclasses set the class attributes and one evaluation call.

    Attributes
    ----------
    name : str
        Registry name.
    guarantee : {"proven", "checked", "estimated"}
        What the enclosures are worth.
    integrates_state : bool
        False for a basis method (:meth:`basis`), True for a state method (:meth:`integrate`).
    partial_basis : bool
        True if :meth:`basis` takes ``need`` and computes only the pairs asked for (b1 alone for
        the regular solution: for the hypergeometric method b2 costs several times b1).
    encloses_tilts : bool
        True if :meth:`basis` (and :meth:`combination`) take ``flint.arb`` balls that contain
        the true tilts and return enclosures valid over each whole ball. The front end then
        hands over the tilts as balls, and does not enclose their rounding itself (the Picard
        step of :mod:`heundisk.solving.enclosure`); such a method's balls need not certify
        ``dps`` digits, since the front end checks every value and asks again with more digits.
    theta_min : str
        Smallest tilt evaluated, an exact expression; ``"0"`` means any θ > 0.
    precision : {"balls", "float64"}
        ``"balls"``: the method returns enclosures at the working precision (``dps`` digits);
        ``"float64"``: it returns numpy arrays from :meth:`float64` (``dps=None``).
    float64_method : str or None
        The registered name of the ``"float64"`` method that evaluates this method's solutions
        in float64 (``solve(..., method=name, dps=None)`` goes there), or None.
    backend : str
        One line naming the code that does the work, for provenance blocks.
    """

    name: ClassVar[str] = ""
    guarantee: ClassVar[str] = "estimated"
    integrates_state: ClassVar[bool] = False
    partial_basis: ClassVar[bool] = False
    encloses_tilts: ClassVar[bool] = False
    theta_min: ClassVar[str] = "0"
    precision: ClassVar[str] = "balls"
    float64_method: ClassVar[str | None] = None
    backend: ClassVar[str] = ""

    def domain(self, disk: Disk) -> Domain:
        """The tilts this method evaluates for `disk` (the front end adds the reflection).

        :func:`heundisk.solve` asks it before any work (:meth:`Domain.check`).

        Examples
        --------
        >>> from heundisk.methods import get
        >>> from heundisk.parameters import Disk
        >>> get("ode").domain(Disk.thin()), get("heun").domain(Disk.thin())
        (Domain(lower='1e-20', lower_inclusive=True), Domain(lower='0', lower_inclusive=False))
        """
        if self.theta_min == "0":
            return Domain()
        return Domain(self.theta_min, True)

    def basis(self, disk: Disk, thetas: Sequence[mpmath.mpf], dps: int) -> list[BasisValues]:
        """Enclosures of b1, b1', b2, b2' at exact tilts in the domain, at `dps` working digits.

        Raises
        ------
        PrecisionLossError
            If the method cannot enclose a value to about `dps` digits at this precision.
        """
        raise MethodKindError(f"{self.name} is a state method: use integrate()")

    def combination(
        self, disk: Disk, thetas: Sequence[flint.arb], p: flint.arb, q: flint.arb, dps: int
    ) -> list[tuple[flint.arb, flint.arb]] | None:
        """Enclosures of (b, b') of b = p·b1 + q·b2 at tilt balls, or None if not offered.

        A basis method may sum the combination directly (one series instead of two, for the
        particular solution of a state); the default returns None and the front end combines
        the values of :meth:`basis`. Only called when :attr:`encloses_tilts` is true.
        """
        return None

    def start(self, disk: Disk, solution: str, dps: int, lowest: mpmath.mpf) -> Start:
        """A state of b1 (``"regular"``) or b2 (``"log"``) to start :meth:`integrate` from."""
        raise MethodKindError(f"{self.name} is a basis method: use basis()")

    def integrate(
        self, disk: Disk, thetas: Sequence[mpmath.mpf], start: Start, dps: int
    ) -> list[StateValues]:
        """Enclosures of b and v0 of the solution through `start` at exact tilts."""
        raise MethodKindError(f"{self.name} is a basis method: use basis()")

    def float64(
        self, disk: Disk, thetas: object, solution: object
    ) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
        """(θ, b, db/dθ, v0) of a solution as float64 arrays (a ``"float64"`` method only)."""
        raise MethodKindError(f"{self.name} computes in balls: use basis(), integrate()")

    def __init_subclass__(cls, **kwargs: object) -> None:
        super().__init_subclass__(**kwargs)
        if cls.guarantee not in GUARANTEES:
            raise MethodContractError(f"{cls.__name__}.guarantee must be one of {GUARANTEES}")
        if cls.precision not in ("balls", "float64"):
            raise MethodContractError(f"{cls.__name__}.precision must be 'balls' or 'float64'")


def ball_from_digits(value: mpmath.mpf, digits: int) -> flint.arb:
    """The ball ``value ± 2·|value|·10^-digits`` of a value correct to `digits` significant digits.

    The factor 2 covers the rounding to `digits` digits (at most one unit in the last place
    relative to the true value, of which |value| is within a factor 1 + 10^-digits). An exact
    zero from a method that certifies relative digits means it could not resolve the value:
    that is a failure at this precision, not a zero.

    Examples
    --------
    >>> ball_from_digits(mpmath.mpf(3), 10).rad() > 0
    True
    """
    import flint

    from ..core.balls import arb_from_mpf

    if not mpmath.isfinite(value):
        raise PrecisionLossError("a method returned a non-finite value")
    if value == 0:
        raise UnresolvedValue("a method returned 0 for a value it should resolve")
    mid = arb_from_mpf(value)
    rad = abs(mid) * 2 * flint.arb(10) ** (-digits)
    return mid + flint.arb(0, rad.upper())
