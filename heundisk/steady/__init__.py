r"""Steady motions of the Euler's disk: θ̇ ≡ 0, with θ, b = φ̇ and v0 = ψ̇ constant.

Names: b = φ̇ is the precession rate; v0 = ψ̇ is the *rolling rate* (the contact point runs
along the rim, and over the plane, at the speed r|ψ̇|); the *spin* of the disk about its axis is
the body angular velocity's axial component Ω3 = ψ̇ + φ̇ cos θ (:attr:`SteadyMotion.spin`,
from :func:`heundisk.equations.kinematics.body_angular_velocity`), which can have the sign
opposite to ψ̇. The functions keep their names (``from_v0``, ``critical_spin``): a "spin" in a
function name is the rolling rate ψ̇.

The closed forms come from the sympy derivation in :mod:`heundisk.equations.steady` (steady
condition :math:`A b^2 + B b v_0 + C g/r = 0`, nutation ω², stability polynomial, critical
rolling rate), generated into :mod:`heundisk.steady._closed_forms`; nothing here imports sympy.

Units: every function takes ``units=`` (a :class:`heundisk.units.Units`), the units of its
inputs and of its results: dimensionless by default (lengths in the rim radius r, rates in
√(g/r), ω² in g/r); in SI (``Units.si(radius, g)``) rates in rad/s, ω² in 1/s², lengths (the
contact circle's radius, in and out) in m. The closed forms contain g only through g/r and are
homogeneous in the rates: with g/r in s⁻² they give rad/s directly; only lengths take a factor,
r, applied in the balls. (``g_over_r=G``, rates in the units in which g/r = G and lengths in r,
is deprecated: it is ``units=Units(radius=1, g=G)``.)

Every number is evaluated in python-flint ball arithmetic at a working precision raised until
the balls carry `dps` correct digits, so the printed digits of the closed forms are **proven**
(the closed forms themselves are checked against the equations of motion symbolically, against
an energy route, Kane's method and time integration: see ``tests/test_steady_*.py``). A sign that
the balls cannot decide (a motion exactly on the stability boundary, a double root) raises
:class:`~heundisk.errors.PrecisionLossError` instead of guessing. Whether a tilt is the
straight-rolling tilt tan θ = 2/e (where C = 0 exactly) is decided exactly for every tilt
a + b·π with rational a, b (by Lindemann–Weierstrass and Niven's theorem: only "pi/2" for e = 0
and "pi/4" for e = 2 are); any other expression is decided by balls that exclude 0, or refused
(see :func:`_is_straight_tilt`): a tilt is never taken for the straight one on rounding.

Geometry of a steady motion (derived from the centre-of-mass velocity in
:func:`heundisk.equations.steady.centre_of_mass_speed_squared`): the contact point moves with speed
r|v0| on a circle of radius :math:`r|v_0/b|`, the centre of mass on a concentric circle of radius
:math:`r|v_0/b + \cos\theta - \tfrac e2\sin\theta|`; one revolution takes 2π/|b|.

Examples
--------
The uniform thin disk rolling upright is stable above the critical rolling rate √(g/(3r)):

>>> from heundisk import Disk
>>> vc = critical_spin(Disk.thin(), dps=30)
>>> with mpmath.workdps(30):
...     abs(vc - 1 / mpmath.sqrt(3)) < mpmath.mpf(10) ** -29
True
>>> m = from_b(Disk.euler_toy(), "1.2", "0.8", dps=20)
>>> mpmath.nstr(m.v0, 20), m.stable
('-0.33472345177255044697', True)
"""

from __future__ import annotations

from collections.abc import Callable, Iterable, Iterator, Sequence
from dataclasses import dataclass, field
from fractions import Fraction
from typing import Any, overload

import flint
import mpmath

from ..core.balls import (
    arb_from_fraction,
    arb_to_mpf,
    certifies,
    flint_context,
    mpf_from_fraction,
)
from ..core.numbers import check_dps, to_fraction
from ..errors import (
    NoSteadyMotionError,
    ParameterError,
    PrecisionLossError,
    UndecidedSignError,
)
from ..parameters import Disk
from ..results import Record, Rows, rows_text, units_description
from ..tilt import exact_form, parse_theta, theta_ball
from ..units import Units, check_units
from . import _closed_forms as F

__all__ = [
    "NoSteadyMotionError",
    "SteadyMotion",
    "SteadyMotions",
    "centre_of_mass_at_rest",
    "critical_spin",
    "from_b",
    "from_circle",
    "from_v0",
    "read_tilt",
    "stability_boundary",
    "straight_rolling",
    "straight_rolling_tilt",
]


@dataclass(frozen=True, repr=False)
class SteadyMotion(Record):
    r"""One steady motion: tilt, rates, nutation ω² and the circles it traces.

    A one-row result of the protocol of :mod:`heundisk.results` (the columns :data:`COLUMNS`,
    ``stable`` as 1.0/0.0 in :meth:`to_numpy`); its repr shows every number at ``dps`` digits,
    the digits it carries.

    Attributes
    ----------
    theta, b, v0 : mpmath.mpf
        Tilt of the axis from the vertical, precession rate φ̇, rolling rate ψ̇ (the contact
        point's speed is r|ψ̇|).
    omega2 : mpmath.mpf
        ω² of the small nutation along the invariant curve (rates², same units as b²).
    contact_radius, cm_radius : mpmath.mpf
        Radii of the circles of the contact point and of the centre of mass (units of r);
        ``inf`` for straight rolling (b = 0).
    spin : mpmath.mpf
        The spin about the axis, Ω3 = ψ̇ + φ̇ cos θ (the third component of the body angular
        velocity; a rate, in the units of b), evaluated in the same balls as the other numbers:
        every digit proven; a spin that cancels to below 10^-(dps+10) times the larger of |b|,
        |v0| is given as 0 (a planar disk with its centre of mass at rest has Ω3 = 0). Its sign
        can be opposite to ψ̇'s: the Euler's Disk toy at θ = 1.2 with ψ̇ = −3 has, on its
        second circle (b = 15.21), Ω3 = +2.51.
    g_over_r : mpmath.mpf
        The gravity G = g/r the rates refer to (1 dimensionless, in s⁻² in SI).
    dps : int
        Correct significant digits of every number.
    units : Units
        The units of the numbers (:meth:`unit` names the unit of each).

    Examples
    --------
    >>> from heundisk import Disk
    >>> m = from_b(Disk.euler_toy(), "1.2", "0.8", dps=12)
    >>> m  # doctest: +NORMALIZE_WHITESPACE
    SteadyMotion(theta=1.2, b=0.8, v0=-0.334723451773, omega2=0.0021886608723,
                 contact_radius=0.418404314716, cm_radius=0.2113864079, spin=-0.0448372481912,
                 g_over_r=1.0, dps=12)
    >>> m.to_numpy().shape, bool(m.to_pandas()["stable"][0]), m.to_numpy()[0, 0]
    ((1, 8), True, np.float64(1.2))
    """

    theta: mpmath.mpf
    b: mpmath.mpf
    v0: mpmath.mpf
    omega2: mpmath.mpf
    contact_radius: mpmath.mpf
    cm_radius: mpmath.mpf
    spin: mpmath.mpf
    g_over_r: mpmath.mpf
    dps: int
    units: Units = field(default_factory=Units)

    def _repr_fields(self) -> dict[str, object]:
        # the units only when they are not the default (dimensionless)
        out = dict(super()._repr_fields())
        if not self.units.is_si:
            out.pop("units", None)
        return out

    def unit(self, name: str) -> str:
        """The unit of the attribute `name` in :attr:`units`.

        Examples
        --------
        >>> from heundisk import Disk
        >>> m = from_b(Disk.thin(), "pi/6", 4, units=Units.si("0.05"), dps=10)
        >>> m.unit("b"), m.unit("omega2"), m.unit("contact_radius"), m.unit("period")
        ('rad/s', 'rad^2/s^2', 'm', 's')
        """
        kinds = {
            "b": "rate",
            "v0": "rate",
            "spin": "rate",
            "omega": "rate",
            "omega2": "angular_accel",
            "contact_radius": "length",
            "cm_radius": "length",
            "period": "time",
            "g_over_r": "angular_accel",
        }
        if name == "theta":
            return "rad"
        if name not in kinds:
            raise ParameterError("name", repr(name), "one of theta, " + ", ".join(kinds))
        unit = self.units.unit(kinds[name])
        return "rad^2/s^2" if unit == "rad/s^2" else unit

    @property
    def stable(self) -> bool:
        """True when ω² > 0: the tilt oscillates about the steady value (linear stability)."""
        return bool(self.omega2 > 0)

    @property
    def omega(self) -> mpmath.mpf | None:
        """The nutation's angular frequency √ω² (None when unstable)."""
        with mpmath.workdps(self.dps):
            return mpmath.sqrt(self.omega2) if self.omega2 > 0 else None

    @property
    def period(self) -> mpmath.mpf:
        """Time of one revolution, 2π/|b| (``inf`` for straight rolling)."""
        with mpmath.workdps(self.dps):
            return mpmath.inf if self.b == 0 else 2 * mpmath.pi / abs(self.b)

    _decimal_floats = True  # stored rounded to dps in binary (heundisk.results)

    @property
    def column_names(self) -> tuple[str, ...]:
        """:data:`COLUMNS`."""
        return tuple(COLUMNS)

    def provenance(self) -> dict[str, object]:
        """dps, guarantee (proven) and units: ``DataFrame.attrs``."""
        units = units_description(getattr(self, "units", None), self.g_over_r)
        return {"dps": self.dps, "guarantee": "proven", "units": units}

    def cells(self) -> list[str]:
        """The CLI row ``theta,b,v0,omega2,stable,contact_radius,cm_radius,spin`` as strings."""
        n = self.dps
        nums = (self.theta, self.b, self.v0, self.omega2)
        out = [mpmath.nstr(x, n) for x in nums] + ["true" if self.stable else "false"]
        out += [_fmt(x, n) for x in (self.contact_radius, self.cm_radius)]
        out.append(mpmath.nstr(self.spin, n))
        return out


# spin (Ω3) was added last: the columns before it and their order are the contract
COLUMNS = ["theta", "b", "v0", "omega2", "stable", "contact_radius", "cm_radius", "spin"]
"""The columns of :meth:`SteadyMotion.cells` (a contract of ``heundisk steady``)."""


def _fmt(x: mpmath.mpf, n: int) -> str:
    return "inf" if mpmath.isinf(x) else mpmath.nstr(x, n)


_INF = "inf"


def _exact(x: object, name: str) -> Fraction:
    return to_fraction(x, name)


def _radius(units: Units) -> Fraction:
    """The length unit in r: the rim radius in m for SI, 1 dimensionless."""
    return units.radius if units.is_si and units.radius is not None else Fraction(1)


class _Context:
    """The disk, gravity, length unit and tilt as balls at one working precision."""

    def __init__(self, disk: Disk, units: Units, theta: object, work: int):
        self.disk, self.work = disk, work
        self.a, self.bt, self.e = (arb_from_fraction(q) for q in (disk.alpha, disk.beta, disk.e))
        self.G = arb_from_fraction(units.g_over_r)
        self.L = arb_from_fraction(_radius(units))  # lengths out: r in the units' length
        if theta is _STRAIGHT:
            self.theta = _straight_tilt_ball(disk)
        else:
            self.theta = theta_ball(theta, planar=disk.e == 0)
        self.A, self.B, self.C = F.steady_coefficients_arb(self.theta, self.a, self.bt, self.e)

    def motion(
        self, b: flint.arb, v0: flint.arb, centre_at_rest: bool = False
    ) -> dict[str, flint.arb | str]:
        """The steady motion's quantities as balls; `centre_at_rest`: rm = 0, known exactly."""
        w2 = F.omega2_arb(self.theta, b, v0, self.G, self.a, self.bt, self.e)
        if w2.contains(0):
            raise UndecidedSignError("omega2 vanishes: the motion lies on the stability boundary")
        if b.is_zero():
            rc: flint.arb | str = _INF
            rm: flint.arb | str = _INF
        elif centre_at_rest:
            # a zero that no ball certifies relatively; the caller knows it exactly
            rc, rm = abs(v0 / b) * self.L, flint.arb(0)
        else:
            rc = abs(v0 / b) * self.L
            speed2 = F.centre_of_mass_speed_squared_arb(self.theta, b, v0, self.a, self.bt, self.e)
            rm = _sqrt_nonneg(speed2) / abs(b) * self.L
        # the body angular velocity's axial component (equations.kinematics): Ω3 = ψ̇ + φ̇ cos θ
        spin = v0 + b * self.theta.cos()
        if spin.contains(0) and spin.rad() <= _ten(5 - self.work) * max(abs(b), abs(v0)).upper():
            # an Ω3 that cancels (a planar disk with its centre of mass at rest, the upright
            # with v0 = 0) never certifies relatively: shown as 0, |Ω3| <= 10^-(dps+10)·rates
            spin = flint.arb(0)
        out = {"theta": self.theta, "b": b, "v0": v0, "omega2": w2, "rc": rc, "rm": rm}
        return {**out, "spin": spin}


_STRAIGHT = object()


def _ten(k: int) -> flint.arb:
    return flint.arb(10) ** k


def _sqrt_nonneg(x: flint.arb) -> flint.arb:
    # a square that may straddle 0 by rounding (a centre of mass at rest): clip at 0
    if x.contains(0):
        return flint.arb(0, x.upper().sqrt().upper()) if x.upper() > 0 else flint.arb(0)
    return x.sqrt()


def _straight_tilt_ball(disk: Disk) -> flint.arb:
    if disk.e == 0:
        return flint.arb.pi() / 2
    return (2 / arb_from_fraction(disk.e)).atan()


def read_tilt(disk: Disk, theta: object, dps: int = 20, name: str = "theta") -> mpmath.mpf:
    r"""The tilt of a steady motion at `dps` digits, with its domain checked.

    The domain is (0, π/2] for a thick disk (e > 0: past π/2 the second rim touches down) and
    (0, π) for a planar disk (e = 0). For a planar disk the upper half is physically the mirror
    image of the lower one: the half-turn about a diameter is a symmetry of the body and maps
    the axis e₃ to −e₃, so a steady motion (θ, b, v0) is seen as (π − θ, b, −v0). The steady
    condition has that symmetry (A, C odd and B even under θ → π − θ when e = 0, checked in
    ``tests/test_steady_planar_domain.py``); the closed forms are evaluated at θ itself.

    Raises
    ------
    ParameterError
        Outside that domain (naming `name`).

    Examples
    --------
    >>> from heundisk import Disk
    >>> mpmath.nstr(read_tilt(Disk.thin(), "120deg"), 10)
    '2.094395102'
    >>> read_tilt(Disk.euler_toy(), "2.0")
    Traceback (most recent call last):
    ...
    heundisk.errors.ParameterError: theta must satisfy 0 < theta <= pi/2 for a thick disk ...2.0
    """
    return parse_theta(theta, dps, name, planar=disk.e == 0)


def _is_straight_tilt(disk: Disk, theta: object, work: int) -> bool:
    """Whether θ is the straight-rolling tilt tan θ = 2/e (θ = π/2 for e = 0): decided exactly.

    For a tilt a + b·π with rational a, b (every decimal, fraction, degree value and multiple of
    π) the question is settled by number theory, at no precision: for a ≠ 0, tan(a + bπ) is
    transcendental (Lindemann–Weierstrass: tan a is, and tan bπ is algebraic), so it is not the
    rational 2/e; for a = 0, tan bπ is rational only if it is 0 or ±1, or infinite (Niven's
    theorem). So the straight tilt is exact only for e = 0 at θ = π/2 and for e = 2 at θ = π/4.
    Any other tilt expression ("1/pi") is decided by balls of 2 cos θ − e sin θ at rising
    precision, which either exclude 0 (not straight) or raise: a tilt within 10^-work of the
    straight one is never taken for it.
    """
    form = exact_form(theta)
    exact = None if form is None else form.affine()
    if exact is not None:
        a, b = exact
        if a != 0:
            return False
        if disk.e == 0:
            return (b - Fraction(1, 2)) % 1 == 0
        if disk.e == 2:
            return (b - Fraction(1, 4)) % 1 == 0
        return False
    for digits in (work, 2 * work + 20, 4 * work + 60):
        with flint_context(digits):
            x = theta_ball(theta, planar=disk.e == 0)
            q = 2 * x.cos() - arb_from_fraction(disk.e) * x.sin()
            if not q.contains(0):
                return False
    raise PrecisionLossError(
        f"could not decide whether theta = {_theta_text(theta)} is the straight-rolling tilt "
        f"(tan theta = 2/e) at {4 * work + 60} digits"
    )


def _certify(
    compute: Callable[[int], list[dict[str, flint.arb | str]]], dps: int
) -> list[dict[str, mpmath.mpf]]:
    """Run `compute` at rising working precision until every ball has `dps` correct digits."""
    check_dps(dps)
    extra = 15
    reason = "the balls stayed too wide"
    for _ in range(6):
        work = dps + extra
        with flint_context(work):
            try:
                rows = compute(work)
            except UndecidedSignError as exc:
                reason = str(exc)
                extra = 2 * extra + 20
                continue
            if all(_good(v, dps) for row in rows for v in row.values()):
                with mpmath.workdps(dps):
                    return [
                        {
                            k: (mpmath.inf if isinstance(v, str) else arb_to_mpf(v))
                            for k, v in row.items()
                        }
                        for row in rows
                    ]
            wide = [k for row in rows for k, v in row.items() if not _good(v, dps)]
            reason = f"the balls of {', '.join(sorted(set(wide)))} stayed too wide"
        extra = 2 * extra + 20
    raise PrecisionLossError(f"{reason} (tried {work} working digits for {dps} digits)")


def _good(z: flint.arb | str, dps: int) -> bool:
    # a digit beyond dps: the midpoint is rounded to dps digits after
    return isinstance(z, str) or certifies(z, dps + 1)


class SteadyMotions(Rows, Sequence[SteadyMotion]):
    """The steady motions of one question (:func:`from_v0`, :func:`from_circle`, ...), by b.

    A sequence of :class:`SteadyMotion` (``ms[0]``, ``len(ms)``, iteration, slices; equal to a
    list or tuple of the same motions) and a result of the protocol of :mod:`heundisk.results`:
    the named columns ``ms.theta``, ``ms.b``, ``ms.v0``, ... (lists), :meth:`to_numpy` of shape
    ``(len(ms), 7)`` and :meth:`to_pandas` (one row per motion; the disk in ``attrs``).

    Examples
    --------
    >>> from heundisk import Disk
    >>> ms = from_v0(Disk.euler_toy(), "1.2", -3, dps=8)
    >>> len(ms), [mpmath.nstr(b, 8) for b in ms.b], ms[0].stable
    (2, ['0.047462179', '15.210597'], True)
    >>> ms  # doctest: +NORMALIZE_WHITESPACE
    SteadyMotions(disk='euler-toy', dps=8, 2 rows)
      theta  b            v0    omega2     stable  contact_radius  cm_radius     spin
      1.2    0.047462179  -3.0  19.562128  True    63.208223       63.001205     -2.9828017
      1.2    15.210597    -3.0  223.35666  True    0.19723091      0.0097869954  2.5116779
    >>> ms.to_numpy().shape, list(ms.to_pandas()["stable"])
    ((2, 8), [True, True])
    """

    _decimal_floats = True  # as SteadyMotion

    def __init__(self, motions: Iterable[SteadyMotion], disk: Disk | None = None) -> None:
        self._motions = tuple(motions)
        self.disk = disk

    @property
    def column_names(self) -> tuple[str, ...]:
        """:data:`COLUMNS`."""
        return tuple(COLUMNS)

    @property
    def dps(self) -> int | None:
        """The digits of the motions (None for none)."""
        return self._motions[0].dps if self._motions else None

    def _column(self, name: str) -> list:
        return [getattr(m, name) for m in self._motions]

    def __getattr__(self, name: str) -> Any:
        # the named columns ms.theta, ms.b, ...; only called when the usual lookup fails
        if not name.startswith("_") and name in COLUMNS:
            return self._column(name)
        return object.__getattribute__(self, name)  # the usual AttributeError

    def __len__(self) -> int:
        return len(self._motions)

    def __iter__(self) -> Iterator[SteadyMotion]:
        return iter(self._motions)

    @overload
    def __getitem__(self, i: int) -> SteadyMotion: ...

    @overload
    def __getitem__(self, i: slice) -> SteadyMotions: ...

    def __getitem__(self, i: int | slice) -> SteadyMotion | SteadyMotions:
        if isinstance(i, slice):
            return SteadyMotions(self._motions[i], self.disk)
        return self._motions[i]

    def __eq__(self, other: object) -> bool:
        if isinstance(other, SteadyMotions | list | tuple):
            return list(self._motions) == list(other)
        return NotImplemented

    def __hash__(self) -> int:
        return hash(self._motions)

    def provenance(self) -> dict[str, object]:
        """Disk, dps, guarantee (proven) and units: ``DataFrame.attrs``."""
        out: dict[str, object] = {} if self.disk is None else {"disk": self.disk.describe()}
        if self._motions:
            out.update(self._motions[0].provenance())
        return out

    def _header(self) -> str:
        disk = "" if self.disk is None else f"disk={self.disk.name or self.disk!r}, "
        return f"SteadyMotions({disk}dps={self.dps}, {rows_text(len(self))})"


def _motions(rows: list[dict[str, mpmath.mpf]], units: Units, dps: int) -> list[SteadyMotion]:
    with mpmath.workdps(dps):
        g = mpf_from_fraction(units.g_over_r)
    out = [
        SteadyMotion(
            r["theta"], r["b"], r["v0"], r["omega2"], r["rc"], r["rm"], r["spin"], g, dps, units
        )
        for r in rows
    ]
    return sorted(out, key=lambda m: (m.b, m.v0))


def _theta_text(theta: object) -> str:
    return theta if isinstance(theta, str) else str(theta)


def _tilt_name(disk: Disk) -> str:
    if disk.e == 0:
        return "pi/2"
    return f"atan(2/e) = {mpmath.nstr(straight_rolling_tilt(disk, dps=16), 16)}"


def from_b(
    disk: Disk,
    theta: object,
    b: object,
    *,
    units: Units | None = None,
    dps: int = 30,
    g_over_r: object = None,
) -> SteadyMotion:
    r"""The steady motion at tilt θ with precession rate b: v0 = -(A b² + C G)/(B b), unique.

    Parameters
    ----------
    disk : Disk
    theta : str, number or mpf
        Tilt in (0, π/2] (strings may use ``pi``).
    b : number or str
        Precession rate φ̇ (in the rate unit of `units`), read exactly. b = 0 (straight
        rolling) only at tan θ = 2/e.
    units : Units, optional
        Units of the inputs and of the results (default dimensionless); see the module.
    dps : int
        Correct significant digits of every returned number.
    g_over_r : number or str, optional
        Deprecated: G = g/r, rates in the units in which g/r = G (``Units(radius=1, g=G)``).

    Raises
    ------
    NoSteadyMotionError
        For b = 0 at a tilt where straight rolling is impossible (the message names the tilt it
        requires), or at the straight-rolling tilt, where every v0 is steady (use
        :func:`straight_rolling`).

    Examples
    --------
    Thin disk at 30°, precessing at b = 4 (faster than the b² = 8 of the centre of mass at
    rest):

    >>> from heundisk import Disk
    >>> m = from_b(Disk.thin(), "pi/6", 4, dps=15)
    >>> mpmath.nstr(m.v0, 15), m.stable
    ('-3.17542648054294', True)

    The same motion in SI, for a rim radius of 5 cm under standard gravity: b and v0 in rad/s
    (b = 4 √(g/r)), the contact circle in m.

    >>> from heundisk.units import Units
    >>> si = Units.si(radius="0.05")
    >>> k = si.factor("rate", 40)
    >>> s = from_b(Disk.thin(), "pi/6", mpmath.nstr(4 * k, 40), units=si, dps=15)
    >>> mpmath.nstr(s.v0, 15), mpmath.nstr(m.v0 * k, 15), s.unit("v0")
    ('-44.4710514454815', '-44.4710514454815', 'rad/s')
    """
    units = check_units(units, g_over_r)
    bq = _exact(b, "b")
    if bq == 0:
        if _is_straight_tilt(disk, theta, dps + 15):
            raise NoSteadyMotionError(
                "b = 0 at the straight-rolling tilt is steady for every v0: give v0 instead"
            )
        raise NoSteadyMotionError(
            f"b = 0 (straight rolling) is steady only at theta = {_tilt_name(disk)} "
            f"(tan theta = 2/e), got theta = {_theta_text(theta)}"
        )

    # A = C = 0 exactly at θ = π/2 of a planar disk (equations.steady.steady_coefficients): for
    # every b, v0 = 0 exactly, a spin about the vertical diameter with the centre of mass at rest
    # (in balls those zeros never certify)
    upright = disk.e == 0 and _is_straight_tilt(disk, theta, dps + 15)

    def compute(work: int):
        c = _Context(disk, units, theta, work)
        bb = arb_from_fraction(bq)
        if upright:
            return [c.motion(bb, flint.arb(0), centre_at_rest=True)]
        v0 = -(c.A * bb**2 + c.C * c.G) / (c.B * bb)
        return [c.motion(bb, v0)]

    return _motions(_certify(compute, dps), units, dps)[0]


def from_v0(
    disk: Disk,
    theta: object,
    v0: object,
    *,
    units: Units | None = None,
    dps: int = 30,
    g_over_r: object = None,
) -> SteadyMotions:
    r"""Every steady motion at tilt θ with rolling rate v0 = ψ̇: the roots b of A b² + B v0 b + C G.

    Zero, one or two circles; at the straight-rolling tilt (C = 0) one root is b = 0.

    ``units`` (the units of the inputs and results, dimensionless by default), ``dps`` and the
    deprecated ``g_over_r`` are as in :func:`from_b`.

    Raises
    ------
    NoSteadyMotionError
        When no b solves the steady condition (the message gives the smallest |v0| that has a
        circle at this tilt), or when every b does (the upright planar disk, v0 = 0).

    Examples
    --------
    >>> from heundisk import Disk
    >>> [mpmath.nstr(m.b, 8) for m in from_v0(Disk.euler_toy(), "1.2", -3, dps=8)]
    ['0.047462179', '15.210597']
    >>> from_v0(Disk.euler_toy(), "1.2", "0.1", dps=8)
    Traceback (most recent call last):
    ...
    heundisk.errors.NoSteadyMotionError: no steady motion at theta = 1.2 with v0 = 1/10: ...
    """
    units = check_units(units, g_over_r)
    vq = _exact(v0, "v0")
    straight = _is_straight_tilt(disk, theta, dps + 15)
    if straight and (disk.e == 0 or disk.alpha == disk.beta) and vq == 0:
        raise NoSteadyMotionError(
            "every b is steady at this tilt with v0 = 0 (the disk spins about its vertical "
            "diameter): give b instead"
        )

    def compute(work: int):
        c = _Context(disk, units, _STRAIGHT if straight else theta, work)
        V = arb_from_fraction(vq)
        if straight:
            # C = 0: b = 0, and b = -B v0 / A unless A = 8e(alpha - beta)/(4 + e^2) = 0
            rows = [c.motion(flint.arb(0), V)]
            if disk.e != 0 and disk.alpha != disk.beta and vq != 0:
                rows.append(c.motion(-c.B * V / c.A, V))
            return rows
        if c.A.contains(0):
            raise UndecidedSignError("the b**2 coefficient of the steady condition vanishes")
        disc = (c.B * V) ** 2 - 4 * c.A * c.C * c.G
        if disc.contains(0):
            raise UndecidedSignError("the two circles coincide (a double root)")
        if disc < 0:
            least = (4 * c.A * c.C * c.G).sqrt() / abs(c.B)
            raise NoSteadyMotionError(
                f"no steady motion at theta = {_theta_text(theta)} with v0 = {vq}: "
                f"|v0| must be at least {least.str(10, radius=False)} for a circle at this tilt"
            )
        root = disc.sqrt()
        q = -(c.B * V + (root if not (c.B * V < 0) else -root)) / 2
        return [c.motion(q / c.A, V), c.motion(c.C * c.G / q, V)]

    return SteadyMotions(_motions(_certify(compute, dps), units, dps), disk)


def from_circle(
    disk: Disk,
    theta: object,
    contact_radius: object,
    *,
    units: Units | None = None,
    dps: int = 30,
    g_over_r: object = None,
) -> SteadyMotions:
    r"""The steady motions at tilt θ whose contact point runs on a circle of the given radius.

    With v0 = σ R b (σ = ±1: the circle's centre on either side of the contact point), the
    steady condition gives :math:`b^2 = -C G/(A + σ B R)`; each admissible σ gives two motions,
    b and -b (the same motion run backwards).

    ``units`` (the units of the inputs and results, dimensionless by default), ``dps`` and the
    deprecated ``g_over_r`` are as in :func:`from_b`.

    Parameters
    ----------
    contact_radius : number or str
        R ≥ 0, in the length unit of `units` (r by default, m in SI).

    Examples
    --------
    A quarter rolling on a circle of 20 radii at 80° from the horizontal:

    >>> from heundisk import Disk
    >>> ms = from_circle(Disk.quarter(), "80*pi/180", 20, dps=10)
    >>> [(mpmath.nstr(m.b, 6), mpmath.nstr(m.v0, 6), m.stable) for m in ms]
    [('-0.0588275', '1.17655', True), ('0.0588275', '-1.17655', True)]
    """
    units = check_units(units, g_over_r)
    R_given = _exact(contact_radius, "contact_radius")
    if R_given < 0:
        raise ParameterError(
            "contact_radius", str(R_given), f"a radius >= 0 (in {units.unit('length')})"
        )
    R = R_given / _radius(units)  # in r, exactly
    if _is_straight_tilt(disk, theta, dps + 15):
        # C = 0: b^2 (A + sigma B R) = 0, so every circle there has the radius |A/B|, and any b
        with flint_context(dps + 15):
            c = _Context(disk, units, _STRAIGHT, dps + 15)
            only = (abs(c.A / c.B) * c.L).str(10, radius=False)
        raise NoSteadyMotionError(
            f"at theta = {_theta_text(theta)}, the straight-rolling tilt, every circular steady "
            f"motion has the contact radius |A/B| = {only} (and any b): give v0 instead"
        )

    def compute(work: int):
        c = _Context(disk, units, theta, work)
        Rb = arb_from_fraction(R)
        rows = []
        for sigma in (1, -1) if R != 0 else (1,):
            den = c.A + sigma * c.B * Rb
            if den.contains(0):
                raise UndecidedSignError("the circle is at the boundary of existence")
            b2 = -c.C * c.G / den
            if b2 > 0:
                for sb in (1, -1):
                    bb = sb * b2.sqrt()
                    rows.append(c.motion(bb, sigma * Rb * bb))
        if not rows:
            raise NoSteadyMotionError(
                f"no steady motion at theta = {_theta_text(theta)} on a contact circle of "
                f"radius {R_given}"
            )
        return rows

    return SteadyMotions(_motions(_certify(compute, dps), units, dps), disk)


def straight_rolling_tilt(disk: Disk, *, dps: int = 30) -> mpmath.mpf:
    r"""The tilt of straight rolling, tan θ = 2/e (π/2 for e = 0): centre of mass over the contact.

    Examples
    --------
    >>> from heundisk import Disk
    >>> mpmath.nstr(straight_rolling_tilt(Disk.cylinder(2), dps=15), 15)  # e = 2: pi/4
    '0.785398163397448'
    """
    check_dps(dps)
    with flint_context(dps + 10):
        t = _straight_tilt_ball(disk)
        with mpmath.workdps(dps):
            return arb_to_mpf(t)


def straight_rolling(
    disk: Disk, v0: object, *, units: Units | None = None, dps: int = 30, g_over_r: object = None
) -> SteadyMotion:
    """Straight rolling (b = 0) at rolling rate v0, at the tilt of :func:`straight_rolling_tilt`.

    ``units`` (the units of the inputs and results, dimensionless by default), ``dps`` and the
    deprecated ``g_over_r`` are as in :func:`from_b`.

    Examples
    --------
    >>> from heundisk import Disk
    >>> m = straight_rolling(Disk.thin(), "0.5", dps=12)
    >>> mpmath.nstr(m.omega2, 12), m.stable, m.contact_radius
    ('-0.2', False, mpf('+inf'))
    """
    units = check_units(units, g_over_r)
    vq = _exact(v0, "v0")

    def compute(work: int):
        c = _Context(disk, units, _STRAIGHT, work)
        return [c.motion(flint.arb(0), arb_from_fraction(vq))]

    return _motions(_certify(compute, dps), units, dps)[0]


def critical_spin(
    disk: Disk, *, units: Units | None = None, dps: int = 30, g_over_r: object = None
) -> mpmath.mpf:
    r"""The rolling rate above which straight rolling is stable, :math:`\dot\psi_c > 0`.

    The name keeps the historical "spin": the quantity is the rolling rate ψ̇ = v0 (the contact
    point's speed is r ψ̇_c); on straight rolling (b = 0) it equals the spin about the axis,
    Ω3 = ψ̇ + φ̇ cos θ.

    The closed form (:func:`heundisk.equations.steady.critical_spin_squared`):

    .. math::

        \dot\psi_c^2 = \frac{g}{r}\,
        \frac{(4\alpha(\beta+1) + \beta e^2)\sqrt{4 + e^2}}{2\beta(\beta+1)(4(\beta+1) + e^2)},

    :math:`\alpha g/(\beta(\beta+1) r)` for the planar disk. Evaluated here from the generated
    form at the tilt tan θ = 2/e, in balls.

    ``units`` (the units of the inputs and results, dimensionless by default), ``dps`` and the
    deprecated ``g_over_r`` are as in :func:`from_b`.

    Examples
    --------
    >>> from heundisk import Disk
    >>> mpmath.nstr(critical_spin(Disk.euler_toy(), dps=20), 20)
    '0.59696219764019467639'
    """
    units = check_units(units, g_over_r)

    def compute(work: int):
        c = _Context(disk, units, _STRAIGHT, work)
        v2 = F.critical_spin_squared_at_tilt_arb(c.theta, c.G, c.a, c.bt, c.e)
        return [{"v": v2.sqrt()}]

    return _certify(compute, dps)[0]["v"]


def centre_of_mass_at_rest(
    disk: Disk, theta: object, *, units: Units | None = None, dps: int = 30, g_over_r: object = None
) -> SteadyMotions:
    r"""The steady motions at tilt θ whose centre of mass does not move (b and -b).

    For e = 0 this is :math:`b^2 = g/(\alpha r\sin\theta)`, v0 = -b cos θ (Moffatt's law for the
    thin disk, α = 1/4).

    ``units`` (the units of the inputs and results, dimensionless by default), ``dps`` and the
    deprecated ``g_over_r`` are as in :func:`from_b`.

    Examples
    --------
    >>> from heundisk import Disk
    >>> [mpmath.nstr(m.b**2, 15) for m in centre_of_mass_at_rest(Disk.thin(), "pi/6", dps=15)]
    ['8.0', '8.0']
    """
    units = check_units(units, g_over_r)

    def compute(work: int):
        c = _Context(disk, units, theta, work)
        b2, ratio = F.centre_of_mass_rest_arb(c.theta, c.G, c.a, c.bt, c.e)
        if b2.contains(0) or not b2 > 0:
            raise NoSteadyMotionError(
                f"no steady motion with the centre of mass at rest at theta = {_theta_text(theta)}"
            )
        rows = []
        for sb in (1, -1):
            bb = sb * b2.sqrt()
            row = c.motion(bb, ratio * bb)
            row["rm"] = flint.arb(0)  # the centre of mass is at rest by construction
            rows.append(row)
        return rows

    return SteadyMotions(_motions(_certify(compute, dps), units, dps), disk)


def stability_boundary(
    disk: Disk, theta: object, *, units: Units | None = None, dps: int = 30, g_over_r: object = None
) -> list[mpmath.mpf]:
    r"""The b > 0 at which circular rolling at tilt θ changes stability (ω² = 0).

    ω² on the steady manifold has the sign of :math:`p_2 b^4 + p_1 G b^2 + p_0 G^2`
    (:func:`heundisk.equations.steady.stability_polynomial`); its positive roots in b² give the
    boundary. ω² is even in b, so -b is on the boundary too. At the straight-rolling tilt the
    list starts with b = 0: the boundary meets the θ axis there (the critical rolling rate).

    ``units`` (the units of the inputs and results, dimensionless by default), ``dps`` and the
    deprecated ``g_over_r`` are as in :func:`from_b`.

    Examples
    --------
    >>> from heundisk import Disk
    >>> [mpmath.nstr(x, 10) for x in stability_boundary(Disk.euler_toy(), "1.2", dps=10)]
    ['0.2718342933', '0.7984014308']
    """
    units = check_units(units, g_over_r)
    straight = _is_straight_tilt(disk, theta, dps + 15)

    def compute(work: int):
        c = _Context(disk, units, _STRAIGHT if straight else theta, work)
        p2, p1, p0 = F.stability_polynomial_arb(c.theta, c.a, c.bt, c.e)
        p1, p0 = p1 * c.G, p0 * c.G**2
        if straight:
            # p0 is C(theta) times a polynomial (checked): b = 0 is on the boundary there
            x = -p1 / p2
            return [{"b": flint.arb(0)}] + ([{"b": x.sqrt()}] if x > 0 else [])
        if p2.contains(0):
            raise UndecidedSignError("the b**4 coefficient of the stability polynomial vanishes")
        disc = p1**2 - 4 * p2 * p0
        if disc.contains(0):
            raise UndecidedSignError("the stability polynomial has a double root")
        if disc < 0:
            return []
        root = disc.sqrt()
        xs = [(-p1 + root) / (2 * p2), (-p1 - root) / (2 * p2)]
        out = []
        for x in xs:
            if x.contains(0):
                raise UndecidedSignError("a root of the stability polynomial vanishes")
            if x > 0:
                out.append({"b": x.sqrt()})
        return out

    return sorted(r["b"] for r in _certify(compute, dps))
