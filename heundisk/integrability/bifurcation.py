r"""The energy–momentum picture: the steady motions on the level sets of the integrals (p, q).

On a level set of (p, q) the tilt obeys the one-degree-of-freedom system
:math:`E = \tfrac12 J\dot\theta^2 + U_{p,q}(\theta)` (:mod:`heundisk.motion.potential`); its
equilibria are the steady motions with those (p, q), and a steady motion with ω² > 0 is a strict
minimum of :math:`U_{p,q}`, hence Lyapunov stable (``docs/integrability.md``). This module
tabulates the steady motions of a disk as points (p, q, E) with their stability:

``circles``
    At each of a few tilts θ_k, the circular steady motions b > 0 (v0 from the steady condition,
    :func:`heundisk.steady.from_b`): one curve per tilt.
``straight``
    Straight rolling, b = 0 at the straight-rolling tilt tan θ = 2/e (upright for a planar
    disk), rolling rate v0 ≥ 0 (:func:`heundisk.steady.straight_rolling`; with b = 0 it is also
    the spin Ω3 about the axis); stable for v0 above the critical rolling rate ψ̇_c.
``spinning``
    The other family at the same tilt: a planar disk spinning about its vertical diameter
    (θ = π/2, v0 = 0, b > 0); for a thick disk, the circles b = −B v0/A that
    :func:`heundisk.steady.from_b` gives at the straight-rolling tilt (there C = 0, so
    v0 = −A b/B: contact circles of radius |A/B|).

The two families at the straight-rolling tilt meet at the rest state b = v0 = 0 (p = q = 0,
the centre of mass balanced over the contact); along ``straight`` the stability changes at the
critical rolling rate (marked in :attr:`BifurcationData.points`). The time reversal
(b, v0) → (−b, −v0) maps (p, q) → (−p, −q) at the same E; only one half is tabulated.

The stability flags are the proven signs of ω² of :mod:`heundisk.steady`; E, p, q are the
midpoints of the proven balls of :func:`heundisk.integrals`, printed to ``dps`` digits.

(p, q) come through :mod:`.integrals`, from the one Wronskian projection of :mod:`heundisk.state`.

Examples
--------
>>> from heundisk import Disk
>>> data = bifurcation(Disk.thin(), points=3, dps=10)
>>> sorted({r.family for r in data.rows})
['circles', 'spinning', 'straight']
>>> [(pt.name, pt.energy) for pt in data.points][:1]
[('rest at the straight-rolling tilt', '1.0')]
"""

from __future__ import annotations

from dataclasses import dataclass, field
from fractions import Fraction

import mpmath

from ..core.numbers import check_dps
from ..errors import HeundiskError, ParameterError
from ..parameters import Disk
from ..results import Rows, rows_text, units_description
from ..state import InitialState
from ..units import Units, check_units
from .integrals import integrals

__all__ = ["COLUMNS", "BifurcationData", "BifurcationPoint", "SteadyRow", "bifurcation"]

COLUMNS = ("family", "theta", "b", "v0", "p", "q", "energy", "omega2", "stable")
"""The columns of the bifurcation table (``heundisk steady DISK --bifurcation``)."""


# the kind (heundisk.units.KINDS) of every column; None: not a quantity
_KINDS = {
    "family": None,
    "theta": "angle",
    "b": "rate",
    "v0": "rate",
    "p": "rate",
    "q": "rate",
    "energy": "energy",
    "omega2": "angular_accel",
    "stable": None,
}


@dataclass(frozen=True)
class SteadyRow:
    """One steady motion: its family, state, integrals and stability (strings of ``dps`` digits)."""

    family: str
    theta: str
    b: str
    v0: str
    p: str
    q: str
    energy: str
    omega2: str
    stable: bool

    def cells(self) -> list[str]:
        """The row as strings, in the order of :data:`COLUMNS`."""
        vals = [getattr(self, c) for c in COLUMNS[:-1]]
        return [*vals, "true" if self.stable else "false"]


@dataclass(frozen=True)
class BifurcationPoint:
    """A marked point of the diagram: where families meet or a stability changes."""

    name: str
    theta: str
    b: str
    v0: str
    p: str
    q: str
    energy: str


@dataclass(frozen=True, repr=False)
class BifurcationData(Rows):
    """The steady motions of one disk as a table, and the marked points.

    A table of the result protocol of :mod:`heundisk.results`: one row per steady motion, the
    columns :data:`COLUMNS` (``len``, iteration, ``to_numpy`` without the text column
    ``family``, ``to_pandas`` with the provenance in ``DataFrame.attrs``). The values are the
    printed ``dps``-digit decimals of :attr:`rows`.

    Examples
    --------
    >>> from heundisk import Disk
    >>> d = bifurcation(Disk.thin(), points=2, tilts=("pi/4",), dps=8)
    >>> len(d), d.to_numpy().shape, list(d.to_pandas().columns[:3])
    (7, (7, 8), ['family', 'theta', 'b'])
    """

    disk: Disk
    rows: list[SteadyRow]
    points: list[BifurcationPoint]
    tilts: list[str]
    dps: int
    units: Units = field(default_factory=Units)
    """The units of every rate (b, v0, p, q), of ω² (their square) and of the energy."""

    text_columns = frozenset({"family"})

    @property
    def column_names(self) -> tuple[str, ...]:
        """:data:`COLUMNS`."""
        return COLUMNS

    def _column(self, name: str) -> list:
        return [getattr(r, name) for r in self.rows]

    def provenance(self) -> dict[str, object]:
        """Disk, dps, guarantee (proven), units, the tilts of the circles: ``DataFrame.attrs``."""
        return {
            "disk": self.disk.describe(),
            "dps": self.dps,
            "guarantee": "proven",
            "units": units_description(self.units),
            "tilts": list(self.tilts),
        }

    def _row_text(self, i: int) -> tuple[str, ...]:
        # the cells are already the printed decimals: shown as they are, not as str reprs
        return tuple(str(getattr(self.rows[i], c)) for c in COLUMNS)

    def _header(self) -> str:
        disk = repr(self.disk.name) if self.disk.name else repr(self.disk)
        return f"BifurcationData(disk={disk}, dps={self.dps}, {rows_text(len(self))})"

    def unit(self, column: str) -> str:
        """The unit of a column of :data:`COLUMNS` (and of the same field of the points).

        Examples
        --------
        >>> from heundisk import Disk
        >>> from heundisk.units import Units
        >>> d = bifurcation(Disk.thin(), points=2, tilts=("pi/4",), units=Units.si("0.05"), dps=8)
        >>> d.unit("p"), d.unit("omega2"), d.unit("energy"), d.unit("theta")
        ('rad/s', 'rad^2/s^2', 'J/kg', 'rad')
        """
        if column not in _KINDS:
            raise ParameterError("column", repr(column), "one of " + ", ".join(_KINDS))
        kind = _KINDS[column]
        if kind is None:
            return "1"
        unit = self.units.unit(self.units.resolve(kind))
        # ω² is a squared angular frequency, as in heundisk.steady.SteadyMotion.unit
        return "rad^2/s^2" if unit == "rad/s^2" else unit


def _s(x: object, n: int) -> str:
    return mpmath.nstr(x, n)


def _row(disk: Disk, family: str, m, theta: object, dps: int, units: Units) -> SteadyRow:
    I = integrals(disk, InitialState(theta, m.b, m.v0, theta_dot0=0), dps=dps, units=units)
    return SteadyRow(
        family,
        _s(m.theta, dps),
        _s(m.b, dps),
        _s(m.v0, dps),
        _s(I.p, dps),
        _s(I.q, dps),
        _s(I.energy, dps),
        _s(m.omega2, dps),
        m.stable,
    )


def _grid(top: Fraction, points: int) -> list[Fraction]:
    return [top * Fraction(j, points) for j in range(1, points + 1)]


def bifurcation(
    disk: Disk,
    *,
    points: int = 24,
    tilts: tuple[str, ...] | None = None,
    b_max: object = None,
    v0_max: object = None,
    units: Units | None = None,
    dps: int = 15,
) -> BifurcationData:
    r"""The steady motions of `disk` with their integrals (p, q, E) and their stability.

    Parameters
    ----------
    disk : Disk
    points : int
        Steady motions per curve (each tilt of ``circles``, and ``straight``, ``spinning``).
    tilts : tuple of str, optional
        The tilts of the ``circles`` curves (default: 15°, 30°, 45°, 60°, 75°, below π/2).
    b_max, v0_max : number or str, optional
        The circles and ``spinning`` run over b ∈ (0, b_max] (circles kept while
        |v0| ≤ v0_max); straight rolling over v0 ∈ [0, v0_max], in the rate unit of `units`.
        Default: 4 √(g/r) each (in SI, 4 √(g/r) in rad/s rounded to 12 digits).
    units : heundisk.units.Units, optional
        The units of the rates b, v0, p, q, of ω² (their square) and of E (J, or J/kg without
        a mass); dimensionless by default. The motions are the same set in any units.
    dps : int
        Digits of every printed number.

    Returns
    -------
    BifurcationData

    Raises
    ------
    ParameterError
        For ``points`` < 2 or a non-positive range.

    Examples
    --------
    >>> from heundisk import Disk
    >>> d = bifurcation(Disk.euler_toy(), points=2, tilts=("pi/4",), dps=8)
    >>> [(r.family, r.stable) for r in d.rows if r.family == "straight"]
    [('straight', False), ('straight', True), ('straight', True)]
    """
    from ..core.numbers import to_fraction
    from ..steady import (
        critical_spin,
        from_b,
        straight_rolling,
        straight_rolling_tilt,
    )

    check_dps(dps)
    units = check_units(units)
    if b_max is None or v0_max is None:
        # 4 sqrt(g/r) in the rate unit of `units` (the unit's factor, rounded to 12 digits)
        with mpmath.workdps(20):
            top = mpmath.nstr(4 * units.factor("rate", dps=20), 12)
        b_max = top if b_max is None else b_max
        v0_max = top if v0_max is None else v0_max
    if not isinstance(points, int) or points < 2 or points > 10_000:
        raise ParameterError("points", points, "an integer in [2, 10000]")
    bm, vm = to_fraction(b_max, "b_max"), to_fraction(v0_max, "v0_max")
    for name, val in (("b_max", bm), ("v0_max", vm)):
        if val <= 0:
            raise ParameterError(name, str(val), f"{name} > 0")
    tilts = ("pi/12", "pi/6", "pi/4", "pi/3", "5*pi/12") if tilts is None else tuple(tilts)
    rows: list[SteadyRow] = []
    planar = disk.e == 0
    # the straight-rolling tilt: exactly pi/2 when planar, else a ball-certified mpf
    t_star: object = "pi/2" if planar else straight_rolling_tilt(disk, dps=dps + 30)
    for th in tilts:
        for b in _grid(bm, points):
            try:
                m = from_b(disk, th, b, units=units, dps=dps)
            except HeundiskError:
                continue  # on the stability boundary or straight rolling: not a circle here
            if abs(m.v0) <= vm.numerator / mpmath.mpf(vm.denominator):
                rows.append(_row(disk, "circles", m, th, dps, units))
    for v in [Fraction(0), *_grid(vm, points)]:
        try:
            m = straight_rolling(disk, v, units=units, dps=dps)
        except HeundiskError:
            continue  # the critical rolling rate itself (ω² = 0)
        rows.append(_row(disk, "straight", m, t_star, dps, units))
    for b in _grid(bm, points):
        # at the straight-rolling tilt C = 0, so v0 = -A b/B: spinning about the vertical
        # diameter (v0 = 0) for a planar disk, circles of radius |A/B| for a thick one
        try:
            # from_b knows the planar upright's exact zeros (v0, the centre of mass at rest)
            spin = from_b(disk, t_star, b, units=units, dps=dps)
        except HeundiskError:
            continue  # on the stability boundary (omega2 = 0)
        rows.append(_row(disk, "spinning", spin, t_star, dps, units))
    marks: list[BifurcationPoint] = []
    rest = integrals(disk, InitialState(t_star, 0, 0, theta_dot0=0), dps=dps, units=units)
    marks.append(
        BifurcationPoint(
            "rest at the straight-rolling tilt",
            _s(mpmath.mpf(mpmath.pi / 2) if planar else t_star, dps),
            "0",
            "0",
            "0",
            "0",
            _s(rest.energy, dps),
        )
    )
    vc = critical_spin(disk, units=units, dps=dps + 10)
    crit = integrals(disk, InitialState(t_star, 0, vc, theta_dot0=0), dps=dps, units=units)
    marks.append(
        BifurcationPoint(
            "critical rolling rate of straight rolling",
            _s(mpmath.pi / 2 if planar else t_star, dps),
            "0",
            _s(vc, dps),
            _s(crit.p, dps),
            _s(crit.q, dps),
            _s(crit.energy, dps),
        )
    )
    return BifurcationData(disk, rows, marks, list(tilts), dps, units)
