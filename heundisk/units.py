r"""Units: the dimensionless convention of heundisk, and SI (metres, seconds, kilograms, newtons).

heundisk computes in the units of the disk, r = g = M = 1 (rim radius, gravity, mass): times in
:math:`\sqrt{r/g}`, rates in :math:`\sqrt{g/r}`, lengths in r, forces in Mg. A :class:`Units`
object converts a quantity of a given *kind* between that convention and SI, given the rim radius
r in metres and g in m/s² (and the mass M in kg for forces and energies):

====================  =======  ==================  ====================================
kind                  SI unit  dimensionless unit  factor (SI = factor · dimensionless)
====================  =======  ==================  ====================================
``rate``              rad/s    sqrt(g/r)           :math:`\sqrt{g/r}`
``angular_accel``     rad/s^2  g/r                 :math:`g/r`
``time``              s        sqrt(r/g)           :math:`\sqrt{r/g}`
``length``            m        r                   :math:`r`
``velocity``          m/s      sqrt(g r)           :math:`\sqrt{g r}`
``acceleration``      m/s^2    g                   :math:`g`
``mass``              kg       M                   :math:`M`
``force``             N        M g                 :math:`M g`
``energy``            J        M g r               :math:`M g r`
``angle``             rad      rad                 1
``specific_energy``   J/kg     g r                 :math:`g r`
``force_per_weight``  M g      M g                 1
====================  =======  ==================  ====================================

A derivative with respect to the tilt (db/dθ, per radian) has the kind of its numerator. Tilts are
angles, in radians; in input they may carry a unit, ``"85deg"`` (see
:func:`heundisk.tilt.parse_theta`), in either convention.

Two kinds exist for SI without a mass: ``specific_energy`` (J/kg, an energy per unit mass) and
``force_per_weight`` (a force in units of M g, the same number in both systems);
:meth:`Units.resolve` picks them for ``energy`` and ``force`` when no mass is given.

**What SI means for a table of b(θ).** The system (17)–(18) in θ is linear and homogeneous and
does not contain g: a state (θ0, b0, v0) given in rad/s has its particular solution b(θ),
db/dθ and v0(θ) in rad/s, computed from the same numbers; no factor is applied, none is needed.
The basis solutions b1 (b1 → 1 as θ → 0) and b2 (b2 ~ t⁻²) are **dimensionless**: solutions of
a linear equation, fixed up to a constant factor by their normalisation, not rates. A basis
table is the same in every system (its ``units`` say ``1``); a particular solution is
``p b1 + q b2`` with p, q in the units of the rates (:func:`heundisk.integrals`).

Every public function that computes physics takes ``units=`` (:func:`heundisk.solve`,
:class:`heundisk.motion.Motion`, the functions of :mod:`heundisk.steady`,
:func:`heundisk.integrals`): its inputs are read and its outputs given in those units.

The command line builds a :class:`Units` from ``--radius METRES [--g M_PER_S2] [--mass KG]``
(:func:`heundisk.cli.options.add_units_options`, :func:`heundisk.cli.options.units_from_args`),
for every subcommand that computes physics. ``--radius`` alone means standard gravity,
g = 9.80665 m/s² (:data:`STANDARD_GRAVITY`), here as in :meth:`Units.si`.

Examples
--------
A 3.81 cm rim radius (the Euler's Disk toy) under g = 9.81 m/s²:

>>> u = Units.si(radius="0.0381", g="9.81")
>>> u.unit("rate"), u.unit("time")
('rad/s', 's')
>>> mpmath.nstr(u.from_dimensionless(1, "rate", dps=10), 10)  # sqrt(g/r) in rad/s
'16.04619316'
>>> mpmath.nstr(u.to_dimensionless("16.0461931610158", "rate", dps=10), 10)
'1.0'
>>> mpmath.nstr(u.from_dimensionless(2, "time", dps=10), 10)  # 2 sqrt(r/g) in s
'0.1246401548'
>>> Units().unit("rate")
'sqrt(g/r)'
"""

from __future__ import annotations

from fractions import Fraction

import mpmath

from .core.numbers import check_dps, to_fraction
from .errors import ParameterError

__all__ = ["KINDS", "STANDARD_GRAVITY", "Units", "check_units"]

STANDARD_GRAVITY = "9.80665"
"""Standard gravity g in m/s² (exact, by definition: CGPM 1901), the default g of SI units."""

# kind: (SI unit, dimensionless unit, exponents of (r, g, M) in the factor)
KINDS: dict[str, tuple[str, str, tuple[Fraction, Fraction, int]]] = {
    "rate": ("rad/s", "sqrt(g/r)", (Fraction(-1, 2), Fraction(1, 2), 0)),
    "angular_accel": ("rad/s^2", "g/r", (Fraction(-1), Fraction(1), 0)),
    "time": ("s", "sqrt(r/g)", (Fraction(1, 2), Fraction(-1, 2), 0)),
    "length": ("m", "r", (Fraction(1), Fraction(0), 0)),
    "velocity": ("m/s", "sqrt(g r)", (Fraction(1, 2), Fraction(1, 2), 0)),
    "acceleration": ("m/s^2", "g", (Fraction(0), Fraction(1), 0)),
    "mass": ("kg", "M", (Fraction(0), Fraction(0), 1)),
    "force": ("N", "M g", (Fraction(0), Fraction(1), 1)),
    "energy": ("J", "M g r", (Fraction(1), Fraction(1), 1)),
    "angle": ("rad", "rad", (Fraction(0), Fraction(0), 0)),
    "specific_energy": ("J/kg", "g r", (Fraction(1), Fraction(1), 0)),
    "force_per_weight": ("M g", "M g", (Fraction(0), Fraction(0), 0)),
}


def _mp(q: Fraction) -> mpmath.mpf:
    return mpmath.mpf(q.numerator) / q.denominator


def _positive(value: object, name: str) -> Fraction:
    q = to_fraction(value, name)
    if q <= 0:
        raise ParameterError(name, value, f"{name} > 0")
    return q


class Units:
    """The unit system of inputs and outputs: dimensionless (the default) or SI.

    Parameters
    ----------
    radius : number or str, optional
        Rim radius r in metres (> 0); given, the units are SI.
    g : number or str, optional
        Gravitational acceleration in m/s² (> 0), only with `radius`; standard gravity
        (:data:`STANDARD_GRAVITY`, 9.80665) when `radius` comes alone.
    mass : number or str, optional
        Mass M in kg (> 0), needed for forces and energies in SI; only with `radius`.

    Raises
    ------
    ParameterError
        If `g` or `mass` is given without `radius`, or a value is not positive. The
        parameter named is the one at fault.

    Examples
    --------
    >>> Units(radius="0.05").g  # standard gravity
    Fraction(196133, 20000)
    >>> Units(g="9.81")
    Traceback (most recent call last):
    ...
    heundisk.errors.ParameterError: radius must satisfy given with g (SI units need a radius), ...
    >>> Units.si(radius="0.0381", g="9.81").describe()["rate"]
    'rad/s'
    """

    def __init__(self, radius: object = None, g: object = None, mass: object = None):
        if radius is None and g is not None:
            raise ParameterError("radius", "nothing", "given with g (SI units need a radius)")
        if radius is not None and g is None:
            g = STANDARD_GRAVITY
        if mass is not None and radius is None:
            raise ParameterError("radius", "nothing", "given with mass (and g) for SI units")
        self.radius = None if radius is None else _positive(radius, "radius")
        self.g = None if g is None else _positive(g, "g")
        self.mass = None if mass is None else _positive(mass, "mass")
        # as given, for provenance ("0.0381", not 381/10000)
        self._given = {
            k: v if isinstance(v, str) else str(to_fraction(v, k))
            for k, v in (("radius", radius), ("g", g), ("mass", mass))
            if v is not None
        }

    @classmethod
    def si(cls, radius: object, g: object = STANDARD_GRAVITY, mass: object = None) -> Units:
        """SI units for a disk of rim radius `radius` (m) under `g` (m/s², standard gravity)."""
        return cls(radius=radius, g=g, mass=mass)

    @property
    def is_si(self) -> bool:
        """True for SI, False for the dimensionless convention."""
        return self.radius is not None

    @property
    def g_over_r(self) -> Fraction:
        """g/r exactly: in s⁻² for SI, 1 in the dimensionless convention.

        The equations of motion contain g only through g/r; with it in s⁻² and rates in rad/s
        they give rates in rad/s and times in s without any factor (they are homogeneous).
        """
        if self.radius is None or self.g is None:
            return Fraction(1)
        return self.g / self.radius

    def resolve(self, kind: str) -> str:
        """The kind a quantity of `kind` is given as: ``energy`` and ``force`` without a mass.

        In SI without a mass an energy is given per unit mass (``specific_energy``, J/kg) and
        a force in units of the weight M g (``force_per_weight``); otherwise `kind` itself.

        Examples
        --------
        >>> Units.si("0.05").resolve("energy"), Units.si("0.05", mass=1).resolve("energy")
        ('specific_energy', 'energy')
        """
        self._kind(kind)
        if self.is_si and self.mass is None:
            return {"energy": "specific_energy", "force": "force_per_weight"}.get(kind, kind)
        return kind

    def __eq__(self, other: object) -> bool:
        # the same system: equal results compare equal (pickled copies included)
        if not isinstance(other, Units):
            return NotImplemented
        return (self.radius, self.g, self.mass) == (other.radius, other.g, other.mass)

    def __hash__(self) -> int:
        return hash((self.radius, self.g, self.mass))

    def __repr__(self) -> str:
        if not self.is_si:
            return "Units()"
        mass = "" if self.mass is None else f", mass={self.mass}"
        return f"Units(radius={self.radius}, g={self.g}{mass})"

    def unit(self, kind: str) -> str:
        """The unit of a quantity of `kind` in this system (``"rad/s"``, ``"sqrt(g/r)"``)."""
        si, dimensionless, _ = self._kind(kind)
        return si if self.is_si else dimensionless

    def _kind(self, kind: str) -> tuple[str, str, tuple[Fraction, Fraction, int]]:
        if kind not in KINDS:
            raise ParameterError("kind", repr(kind), "one of " + ", ".join(KINDS))
        return KINDS[kind]

    def factor(self, kind: str, dps: int = 30) -> mpmath.mpf:
        """SI value / dimensionless value for `kind`, at `dps` digits (1 when dimensionless).

        Raises
        ------
        ParameterError
            For a force or an energy in SI without a mass.
        """
        check_dps(dps)
        _, _, (er, eg, em) = self._kind(kind)
        with mpmath.workdps(dps):
            radius, g, mass = self.radius, self.g, self.mass
            if radius is None or g is None:
                return mpmath.mpf(1)
            if em and mass is None:
                raise ParameterError("mass", "nothing", f"given (in kg) for a {kind} in SI units")
            with mpmath.workdps(dps + 10):
                f = _mp(radius) ** _mp(er) * _mp(g) ** _mp(eg)
                if em and mass is not None:
                    f *= _mp(mass)
            return +f

    def to_dimensionless(self, value: object, kind: str, dps: int = 30):
        """A quantity of `kind` given in this system, in the dimensionless convention.

        `value` may be a number or a string (read exactly), or a numpy array (converted in
        float64). Returns an mpf at `dps` digits (or a float64 array).
        """
        return self._convert(value, kind, dps, inverse=True)

    def from_dimensionless(self, value: object, kind: str, dps: int = 30):
        """A dimensionless quantity of `kind`, in this system (mpf at `dps`, or float64 array)."""
        return self._convert(value, kind, dps, inverse=False)

    def _convert(self, value: object, kind: str, dps: int, inverse: bool):
        f = self.factor(kind, dps + 10)
        if hasattr(value, "ndim") and getattr(value, "ndim", 0) > 0:
            import numpy as np

            arr = np.asarray(value, dtype=np.float64)
            return arr / float(f) if inverse else arr * float(f)
        with mpmath.workdps(dps + 10):
            if isinstance(value, mpmath.mpf):
                x = value
            else:
                q = to_fraction(value, kind)
                x = mpmath.mpf(q.numerator) / q.denominator
            y = x / f if inverse else x * f
        with mpmath.workdps(dps):
            return +y

    def describe(self) -> dict[str, object]:
        """The system and the unit of every kind, for JSON provenance blocks."""
        out: dict[str, object] = {"system": "SI" if self.is_si else "dimensionless (r = g = M = 1)"}
        if self.is_si:
            out["radius_m"] = self._given["radius"]
            out["g_m_per_s2"] = self._given["g"]
            if self.mass is not None:
                out["mass_kg"] = self._given["mass"]
        for kind in KINDS:
            si, dimensionless, (_, _, em) = KINDS[kind]
            if self.is_si and em and self.mass is None:
                continue  # no mass: no forces or energies in SI
            out[kind] = si if self.is_si else dimensionless
        out["theta"] = "rad (input may say deg: 85deg)"
        return out


def check_units(units: object, g_over_r: object = None) -> Units:
    """`units` checked (None is the dimensionless convention); the deprecated `g_over_r` mapped.

    ``g_over_r=G`` (the older keyword of :class:`heundisk.motion.Motion` and
    :mod:`heundisk.steady`: rates in the units in which g/r = G, lengths in r, forces in M g)
    is the same computation as ``Units(radius=1, g=G)``; it warns (DeprecationWarning) and is
    refused together with `units`.

    Raises
    ------
    ParameterError
        If `units` is not a :class:`Units` (naming ``units``), or both are given.

    Examples
    --------
    >>> check_units(None).is_si
    False
    >>> check_units("SI")
    Traceback (most recent call last):
    ...
    heundisk.errors.ParameterError: units must satisfy a heundisk.units.Units ..., got 'SI'
    """
    if units is None:
        units = Units()
    if not isinstance(units, Units):
        raise ParameterError(
            "units", repr(units), "a heundisk.units.Units (Units() or Units.si(radius, g))"
        )
    if g_over_r is None:
        return units
    import warnings

    warnings.warn(
        "g_over_r= is deprecated: give units=heundisk.units.Units.si(radius, g) (SI) instead",
        DeprecationWarning,
        stacklevel=3,
    )
    if units.is_si:
        raise ParameterError("g_over_r", str(g_over_r), "not given with SI units (g/r follows)")
    G = to_fraction(g_over_r, "g_over_r")
    if G <= 0:
        raise ParameterError("g_over_r", str(g_over_r), "g/r > 0")
    return Units(radius=1, g=G)
