r"""The first integrals of a state: the energy E and the coefficients (p, q) of b = p b1 + q b2.

The rolling disk has three integrals besides the cyclic angles: the energy E and the two
Chaplygin–Appell–Korteweg integrals, which in the paper's reduction are the coefficients of the
particular solution b(θ) of the linear Eq. (21) through the state in the canonical basis
(b1, b2) (b1 → 1 as θ → 0, b2 ~ t⁻², t = tan(θ/2)):

.. math::

    b = p\,b_1 + q\,b_2, \qquad
    p = \frac{b_0\,b_2'(\theta_0) - b_2(\theta_0)\,b'(\theta_0)}{W(\theta_0)}, \quad
    q = \frac{b_1(\theta_0)\,b'(\theta_0) - b_0\,b_1'(\theta_0)}{W(\theta_0)},

with :math:`W = b_1 b_2' - b_2 b_1'` and b′(θ0) from the relation (17) between b, b′ and v0.
Since b(θ) and v0(θ) are functions of θ along every motion, p and q are constant in time; E is
the energy integral :math:`E = \tfrac12 J\dot\theta^2 + U(\theta, b, v_0)`.

Everything is a ball: the basis is the proven enclosure of the heun method
(:mod:`heundisk.frobenius`), the tilt a ball that holds the true tilt, the projection the one of
:mod:`heundisk.state` (:func:`~heundisk.state.state_coefficients`), the planar reflection the
front end's (:func:`heundisk.solving.enclosure.reflection`), the energy the generated ball form
of the derived energy (:func:`heundisk.equations._numeric.energy_arb`). The working precision
is raised until every ball carries `dps` correct digits, else
:class:`~heundisk.errors.PrecisionLossError`.

Units: those of ``units=`` (:class:`heundisk.units.Units`), dimensionless by default
(r = g = M = 1): E in M g r; b, v0, θ̇ and so p, q in √(g/r) (b1 and b2 are dimensionless
functions of θ). In SI p, q are in rad/s and E in J (J/kg without a mass). ``Integrals.units``
names them.

Examples
--------
>>> from heundisk import Disk, InitialState
>>> I = integrals(Disk.thin(), InitialState("pi/3", "1", "-2", theta_dot0=0), dps=20)
>>> mpmath.nstr(I.energy, 20), mpmath.nstr(I.p, 12), mpmath.nstr(I.q, 12)
('2.6472754037844386468', '1.09834170118', '0.714152835999')
"""

from __future__ import annotations

from dataclasses import dataclass
from fractions import Fraction
from typing import Any

import flint
import mpmath

from ..core.balls import arb_from_fraction, arb_to_mpf, digits_of, flint_context
from ..core.numbers import check_dps
from ..errors import ParameterError, PrecisionLossError
from ..parameters import Disk
from ..results import Record
from ..state import InitialState
from ..units import Units, check_units

__all__ = ["UNITS", "Integrals", "integrals", "integrals_balls"]

UNITS = {"energy": "M g r", "p": "sqrt(g/r)", "q": "sqrt(g/r)"}
"""The units of the integrals (b1, b2 are dimensionless, so p, q have the units of b = φ̇)."""

_ATTEMPTS = 4


@dataclass(frozen=True, repr=False)
class Integrals(Record):
    """E, p, q of one state, each correct to ``dps`` significant digits (from proven balls).

    A one-row result of the protocol of :mod:`heundisk.results` (columns ``energy, p, q``:
    ``len``, ``to_numpy``, ``to_pandas`` with the provenance in ``DataFrame.attrs``); its repr
    shows each number at ``dps`` digits.

    Attributes
    ----------
    energy, p, q : mpmath.mpf
        The midpoints, rounded to ``dps`` digits.
    balls : tuple of flint.arb
        The balls (E, p, q) that hold the exact values, radius below 10^-dps relative.
    dps : int
    units : dict
        ``{"energy": "M g r", "p": "sqrt(g/r)", "q": "sqrt(g/r)"}``.
    """

    energy: mpmath.mpf
    p: mpmath.mpf
    q: mpmath.mpf
    balls: tuple[Any, Any, Any]
    dps: int
    units: dict[str, str]

    _decimal_floats = True  # stored rounded to dps in binary (heundisk.results)

    @property
    def column_names(self) -> tuple[str, ...]:
        """``("energy", "p", "q")``."""
        return ("energy", "p", "q")

    def unit(self, column: str) -> str:
        """The unit of ``energy``, ``p`` or ``q`` (those of ``units=``)."""
        if column not in self.units:
            raise ParameterError("column", repr(column), "one of " + ", ".join(self.units))
        return self.units[column]

    def provenance(self) -> dict[str, object]:
        """dps, guarantee (proven) and the units of each column: ``DataFrame.attrs``."""
        return {"dps": self.dps, "guarantee": "proven", "units": dict(self.units)}

    def _repr_fields(self) -> dict[str, object]:
        return {"energy": self.energy, "p": self.p, "q": self.q, "dps": self.dps}

    def to_dict(self) -> dict[str, Any]:
        """The JSON contract: ``energy``, ``p``, ``q`` (strings of ``dps`` digits), and more.

        Also ``units``, ``dps`` and ``guarantee`` (``"proven"``).
        """
        n = self.dps
        return {
            "energy": mpmath.nstr(self.energy, n),
            "p": mpmath.nstr(self.p, n),
            "q": mpmath.nstr(self.q, n),
            "units": dict(self.units),
            "dps": n,
            "guarantee": "proven",
        }


def _state(state: object) -> tuple[object, Fraction, Fraction, Fraction]:
    """(θ0, θ̇0, b0, v0) of an InitialState with ``theta_dot0``; rates read exactly.

    A 4-sequence (θ0, θ̇0, b0, v0), the order of the former ``MotionState``, is still read
    for a transition, with a DeprecationWarning.
    """
    if isinstance(state, (tuple, list)) and len(state) == 4:
        import warnings

        warnings.warn(
            "a (theta0, theta_dot0, b0, v0) tuple as the state of integrals() is deprecated: "
            "give heundisk.InitialState(theta0, b0, v0, theta_dot0=...)",
            DeprecationWarning,
            stacklevel=3,
        )
        th0, td0, b0, v0 = state
        state = InitialState(th0, b0, v0, theta_dot0=td0)
    if not isinstance(state, InitialState):
        raise ParameterError(
            "state", repr(state), "a heundisk.InitialState(theta0, b0, v0, theta_dot0=...)"
        )
    if state.theta_dot0 is None:
        raise ParameterError(
            "theta_dot0", "None", "a tilt rate for the energy: InitialState(..., theta_dot0=...)"
        )
    return state.theta0, state.theta_dot0, state.b0, state.v0


def _basis_at(disk: Disk, tilt: Any, work: int) -> tuple:
    """(b1, b1', b2, b2') at the tilt (through π/2 by reflection for a planar disk past it)."""
    from ..methods import get as get_method
    from ..solving.enclosure import reflection

    heun = get_method("heun")
    points = [tilt.point_ball()]
    if tilt.reflected:
        points.append(flint.arb.pi() / 2)
    vals = heun.basis(disk, points, work)
    v = vals[0]
    b1, db1, b2, db2 = v.b1, v.db1, v.b2, v.db2
    if tilt.reflected:
        h = vals[1]
        C = reflection((h.b1, h.db1, h.b2, h.db2))
        # b_j(θ) = Σ_i b_i(π − θ) C_ij, b_j'(θ) = −Σ_i b_i'(π − θ) C_ij (as in the front end)
        b1, b2, db1, db2 = (
            b1 * C[0][0] + b2 * C[1][0],
            b1 * C[0][1] + b2 * C[1][1],
            -(db1 * C[0][0] + db2 * C[1][0]),
            -(db1 * C[0][1] + db2 * C[1][1]),
        )
    return b1, db1, b2, db2


def integrals_balls(
    disk: Disk, state: object, work: int, units: Units | None = None
) -> tuple[Any, Any, Any]:
    """The balls (E, p, q) of a state at `work` digits of working precision (no digit target).

    For callers that need the balls themselves (the bifurcation data); :func:`integrals` raises
    the precision until they carry the digits asked for. Rates and results in `units`.
    """
    from ..equations._numeric import energy_arb
    from ..state import state_coefficients
    from ..tilt import tilt_at

    th0, td, b0, v0 = _state(state)
    units = check_units(units)
    planar = disk.e == 0
    with mpmath.workdps(work), flint_context(work + 10):
        tilt = tilt_at(th0, work, planar, "theta0")
        phi = _basis_at(disk, tilt, work)
        p, q = state_coefficients(
            disk, tilt.theta, arb_from_fraction(b0), arb_from_fraction(v0), phi
        )
        a, bt, e = (arb_from_fraction(Fraction(x)) for x in (disk.alpha, disk.beta, disk.e))
        z = flint.arb(0)
        # p, q have the units of the rates (b1, b2 are dimensionless: no factor); E is
        # computed from the dimensionless rates (divided by √(g/r)), then given in `units`
        k = arb_from_fraction(units.g_over_r).sqrt()
        E = energy_arb(
            (
                tilt.theta,
                z,
                z,
                arb_from_fraction(td) / k,
                arb_from_fraction(b0) / k,
                arb_from_fraction(v0) / k,
                z,
                z,
            ),
            a,
            bt,
            e,
        )
        if units.is_si and units.radius is not None and units.g is not None:
            E *= arb_from_fraction(units.g * units.radius * (units.mass or 1))
    return E, p, q


def integrals(disk: Disk, state: object, dps: int = 30, *, units: Units | None = None) -> Integrals:
    """E and (p, q) of a state (θ0, θ̇0, b0, v0), proven to `dps` digits.

    Parameters
    ----------
    disk : Disk
    state : InitialState
        With its tilt rate ``theta_dot0`` (required). θ0 in (0, π/2] (planar disks: (0, π)),
        strings such as ``"pi/3"`` allowed; rates in the units of `units`, read exactly (a float
        is its exact binary value). (A tuple (θ0, θ̇0, b0, v0) is deprecated.)
    dps : int
        Correct significant digits of E, p and q.
    units : Units, optional
        Units of the rates and of the results (default dimensionless): in SI, p and q in rad/s,
        E in J with a mass, in J/kg without one.

    Returns
    -------
    Integrals

    Raises
    ------
    ParameterError
        For a tilt outside the disk's domain or a rate that is not a number.
    PrecisionLossError
        When an integral is 0 or cancels beyond the digits reachable (then it is not printed as
        a number it is not known to be), e.g. q of a state with b = p b1 exactly.

    Examples
    --------
    >>> from heundisk import Disk
    >>> from heundisk import InitialState
    >>> I = integrals(Disk.euler_toy(), InitialState("1.0", "1", "-2", theta_dot0="0.5"), dps=15)
    >>> I.units["energy"], mpmath.nstr(I.energy, 15)
    ('M g r', '2.99677620813274')
    """
    check_dps(dps)
    units = check_units(units)
    th0, td0, b0, v0 = _state(state)  # a deprecated tuple warns once, here
    state = InitialState(th0, b0, v0, theta_dot0=td0)
    names = {
        "energy": units.unit(units.resolve("energy")),
        "p": units.unit("rate"),
        "q": units.unit("rate"),
    }
    need = dps + 2
    work = dps + 15
    for _ in range(_ATTEMPTS):
        balls = integrals_balls(disk, state, work, units)
        short = [need - digits_of(z) for z in balls]
        if max(short) <= 0:
            with mpmath.workdps(dps):
                mids = [+arb_to_mpf(z) for z in balls]
            return Integrals(mids[0], mids[1], mids[2], balls, dps, names)
        work += int(min(max(short), 2 * work)) + 10
    short_of = [n for n, z in zip(("energy", "p", "q"), balls, strict=True) if digits_of(z) < need]
    raise PrecisionLossError(
        f"{', '.join(short_of)} of this state not resolved to {dps} digits (the integral is 0 or "
        f"cancels to below 10^-{dps} of its terms)"
    )
