r"""The motion in time: θ(t), θ̇(t), φ(t), ψ(t), the contact point and N(t), from quadratures.

Within one nutation period t(u) is known in closed form (:mod:`heundisk.motion.quadrature`);
a time t is reduced to :math:`t = nT + \tau`, 0 ≤ τ < T, and u is found from t(u) = t(u0) + τ by
Newton's method safeguarded by bisection (t(u) increases with u). Then

.. math::

    \varphi(t) = n\,\Delta\varphi + \tilde\varphi(u) - \tilde\varphi(u_0), \qquad
    x(t) = D\,\frac{e^{in\Delta\varphi} - 1}{e^{i\Delta\varphi} - 1} + e^{in\Delta\varphi} x(u),

with D the contact displacement of one period (each period repeats the previous one turned by
Δφ). The cost does not depend on t. Up to 15 digits the interpolants are evaluated in float64,
up to 18 in numpy's long double where it has a 64-bit mantissa (x86), beyond in mpmath; the
series' own accuracy is the estimated error of the quadratures.
"""

from __future__ import annotations

from collections.abc import Iterable
from dataclasses import dataclass, field
from typing import Any

import mpmath
import numpy as np

from ..core.balls import mpf_from_fraction
from ..errors import MotionKindError, ParameterError, PrecisionLossError
from ..output import MOTION_SUMMARY_KEYS
from ..parameters import Disk
from ..results import Record, Rows, format_value, rows_text
from ..state import InitialState
from ..units import Units, check_units
from .potential import EffectivePotential, check_motion_state, read_theta0
from .quadrature import Nutation, _bounce, nutation, time_to_end
from .series import horner_np
from .turning_points import turning_points

__all__ = [
    "COLUMNS",
    "OUTPUT_KINDS",
    "RATES",
    "SUMMARY_COLUMNS",
    "Motion",
    "MotionSummary",
    "TimeSeries",
]

COLUMNS = ("t", "theta", "theta_dot", "phi", "psi", "x1", "x2", "normal_force")
RATES = ("phi_dot", "psi_dot")
"""Columns a :class:`TimeSeries` has besides :data:`COLUMNS`: φ̇ = b(θ(t)), ψ̇ = v0(θ(t))."""

SUMMARY_COLUMNS = MOTION_SUMMARY_KEYS
"""The columns of a :class:`MotionSummary`: :data:`heundisk.output.MOTION_SUMMARY_KEYS`."""

#: The kind (:data:`heundisk.units.KINDS`) of every output of :meth:`Motion.summary` and
#: :meth:`Motion.at` that is not an angle or a pure number.
OUTPUT_KINDS = {
    "energy": "energy",
    "period": "time",
    "time_to_theta_min": "time",
    "time_to_theta_max": "time",
    "time_to_end": "time",
    "time_to_flat": "time",
    "event_time": "time",
    "t": "time",
    "contact_displacement": "length",
    "rosette_centre": "length",
    "rosette_radius": "length",
    "drift_velocity": "velocity",
    "mean_precession": "rate",
    "x1": "length",
    "x2": "length",
    "normal_force": "force",
    "normal_force_min": "force",
    "theta_dot": "rate",
    "phi_dot": "rate",
    "psi_dot": "rate",
}


def _part(name: str, imag: bool) -> property:
    """The real (x1) or imaginary (x2) part of the complex field `name`, None if undefined."""

    def get(self: object) -> mpmath.mpf | None:
        z = getattr(self, name)
        return None if z is None else (z.imag if imag else z.real)

    return property(get, doc=f"The {'x2' if imag else 'x1'} component of ``{name}``.")


@dataclass(repr=False)
class MotionSummary(Record):
    """What one state does (values at ``dps`` digits, in the caller's units; None if undefined).

    ``lifts_off`` is True when the normal force becomes negative somewhere: the rolling model does
    not hold there (the disk would leave the table). ``errors`` holds the estimated absolute
    errors of the quadratures.

    ``theta_min`` and ``theta_max`` are turning points the motion visits: for the kinds that
    end (``reaches_upright``, ``falls_flat``) the turning point behind θ0 is given only when the
    tilt first moves towards it (θ̇0 pointing away from the end, or θ̇0 = 0 there); a disk that
    goes straight to the end never visits it, and it is None (an empty cell). A turning point
    given has its time (``time_to_theta_min``/``time_to_theta_max``): 0 for a start there at
    rest (as for a nutation), else the time of the way there (None only on a way to θ -> π,
    whose time is not computed).

    For ``falls_flat`` towards θ = 0 (b ≡ 0) ``normal_force_min`` and ``friction_ratio_max``
    include the θ → 0 limit of the forces in closed form (:meth:`Motion._flat_limit`): the
    ratio grows towards the face, and its supremum is that limit (*checked*: the sampled path
    ends below it; not proven for every disk).

    A one-row result of the protocol of :mod:`heundisk.results`: the columns
    :data:`SUMMARY_COLUMNS` (a complex field as its two real components, e.g.
    ``contact_displacement_x1``, ``contact_displacement_x2``), ``len(s) == 1``,
    :meth:`to_numpy` (every column but ``kind``; ``lifts_off`` as 1.0/0.0, an undefined value
    nan) and :meth:`to_pandas` (one row; ``errors`` and the state in ``attrs``).

    Examples
    --------
    >>> from heundisk import Disk, InitialState
    >>> s = Motion(Disk.euler_toy(), InitialState("1.0", "1", "-2", theta_dot0=0), dps=8).summary()
    >>> len(s), s.to_numpy().shape, s.to_pandas()["kind"][0]
    (1, (1, 24), 'nutation')
    >>> s  # doctest: +ELLIPSIS
    MotionSummary(kind='nutation', energy=..., period=2.933892, ..., dps=8, errors={...})
    """

    text_columns = frozenset({"kind"})

    kind: str
    energy: mpmath.mpf
    theta_min: mpmath.mpf | None
    theta_max: mpmath.mpf | None
    period: mpmath.mpf | None
    delta_phi: mpmath.mpf | None
    delta_psi: mpmath.mpf | None
    contact_displacement: mpmath.mpc | None
    time_to_theta_min: mpmath.mpf | None
    time_to_theta_max: mpmath.mpf | None
    time_to_end: mpmath.mpf | None
    normal_force_min: mpmath.mpf | None
    friction_ratio_max: mpmath.mpf | None
    lifts_off: bool | None
    dps: int
    errors: dict[str, mpmath.mpf] = field(default_factory=dict)
    time_to_flat: mpmath.mpf | None = None
    """Kind ``falls_flat`` towards θ = 0 with b = p b1 (q = 0): the time until θ = 0 (finite:
    θ̇ stays finite there); tanh-sinh, two rules agree to dps + 2 digits (*estimated*)."""
    mean_precession: mpmath.mpf | None = None
    """Nutation: Δφ/T, the mean precession rate (*estimated*, as Δφ and T)."""
    rotation_number_phi: mpmath.mpf | None = None
    """Nutation: Δφ/2π, turns of the precession per nutation (*estimated*, as Δφ)."""
    rotation_number_psi: mpmath.mpf | None = None
    """Nutation: Δψ/2π, turns of the rolling angle ψ per nutation (*estimated*, as Δψ)."""
    resonant: bool | None = None
    """Nutation: Δφ ∈ 2πZ to dps digits (:mod:`heundisk.motion.rosette`): the rosette drifts."""
    rosette_centre: mpmath.mpc | None = None
    """Nutation off resonance: c = D/(1 − e^{iΔφ}), the point the contact path turns about
    (its distance from c is bounded for all time); *estimated*, to dps digits of |c| (the
    quadratures are redone at more digits near resonance). None at resonance."""
    rosette_radius: mpmath.mpf | None = None
    """Nutation off resonance: |c|, the radius of the circle through the contact points at
    t = kT (*estimated*, as c). None at resonance."""
    drift_velocity: mpmath.mpc | None = None
    """Nutation: the mean velocity lim x(t)/t of the contact point, exactly 0 off resonance
    (a consequence of the periodicity, not a computed number), D/T at resonance (*estimated*)."""
    meta: dict[str, object] = field(default_factory=dict, compare=False)
    """Provenance (disk, state, units), for ``DataFrame.attrs``."""

    @property
    def column_names(self) -> tuple[str, ...]:
        """:data:`SUMMARY_COLUMNS`."""
        return SUMMARY_COLUMNS

    # the complex fields as the two real columns of the summary (x1, x2: the table's axes)
    contact_displacement_x1 = _part("contact_displacement", False)
    contact_displacement_x2 = _part("contact_displacement", True)
    rosette_centre_x1 = _part("rosette_centre", False)
    rosette_centre_x2 = _part("rosette_centre", True)
    drift_velocity_x1 = _part("drift_velocity", False)
    drift_velocity_x2 = _part("drift_velocity", True)

    def provenance(self) -> dict[str, object]:
        """dps, guarantee, the estimated errors (3 digits) and :attr:`meta`."""
        errors = {k: format_value(v, 3) for k, v in self.errors.items()}
        out: dict[str, object] = {"dps": self.dps, "guarantee": "estimated", "errors": errors}
        return {**out, **self.meta}

    def _repr_fields(self) -> dict[str, object]:
        # the kind first; undefined values and meta left out (short)
        fields: dict[str, object] = {"kind": self.kind}
        for name, value in super()._repr_fields().items():
            if value is not None and name not in ("kind", "meta", "dps", "errors"):
                fields[name] = value
        return {**fields, "dps": self.dps, "errors": self.errors}  # the provenance last


@dataclass(repr=False)
class TimeSeries(Rows):
    """The motion at given times: a list of mpf per column of :data:`COLUMNS` and :data:`RATES`.

    A result of the protocol of :mod:`heundisk.results`: ``len(ts)`` rows (one per time kept),
    the named columns ``ts.t``, ``ts.theta``, ``ts.psi_dot``, ... (lists of mpf; also
    ``ts.columns[name]``), rows by iteration, :meth:`to_numpy` of shape ``(len(ts), 10)`` and
    :meth:`to_pandas`.

    Examples
    --------
    >>> from heundisk import Disk, InitialState
    >>> mo = Motion(Disk.euler_toy(), InitialState("1.0", "1", "-2", theta_dot0=0), dps=8)
    >>> ts = mo.at(["0", "1.5"])
    >>> len(ts), mpmath.nstr(ts.theta[0], 8), ts.to_numpy().shape
    (2, '1.0', (2, 10))
    >>> len(mo.at(1.5))  # a scalar time: one row
    1
    """

    columns: dict[str, list]
    dps: int
    event_time: mpmath.mpf | None = None
    """Where the series stops (kind ``reaches_upright``: the time θ reaches π/2; kind
    ``falls_flat`` with b ≡ 0: the time θ reaches 0), else None.

    Only the requested times t ≤ ``event_time`` have rows (in the order given)."""
    meta: dict[str, object] = field(default_factory=dict, compare=False)
    """Provenance (disk, state, units), for ``DataFrame.attrs``."""

    @property
    def column_names(self) -> tuple[str, ...]:
        """:data:`COLUMNS` then :data:`RATES`."""
        return tuple(self.columns)

    def _column(self, name: str) -> list:
        return self.columns[name]

    def __getattr__(self, name: str) -> Any:
        # the named columns ts.theta, ts.t, ...; only called when the usual lookup fails
        columns = self.__dict__.get("columns")
        if columns is not None and not name.startswith("_") and name in columns:
            return columns[name]
        return object.__getattribute__(self, name)  # the usual AttributeError

    def provenance(self) -> dict[str, object]:
        """dps, guarantee, ``event_time`` and :attr:`meta`."""
        out: dict[str, object] = {"dps": self.dps, "guarantee": "estimated"}
        out["event_time"] = (
            None if self.event_time is None else format_value(self.event_time, self.dps)
        )
        return {**out, **self.meta}

    def _header(self) -> str:
        event = (
            ""
            if self.event_time is None
            else f", event_time={format_value(self.event_time, self.dps)}"
        )
        return f"TimeSeries(dps={self.dps}, {rows_text(len(self))}{event})"

    def rows(self) -> list[tuple[str, ...]]:
        """The series as strings with ``dps`` significant digits."""
        n = self.dps
        cols = [self.columns[c] for c in COLUMNS]
        return [tuple(mpmath.nstr(v, n) for v in row) for row in zip(*cols, strict=True)]


def _to_mpf(a: np.ndarray, dtype) -> list:
    """The values of a float64 or long double array as mpf, exactly.

    A long double's significand (64 bits for x87's 80-bit format, 113 for IEEE binary128 as on
    aarch64) is scaled to an integer by its own width, read from ``np.finfo``.
    """
    if dtype == np.float64:
        return [mpmath.mpf(x) for x in a.tolist()]
    bits = np.finfo(dtype).nmant + 1
    m, ex = np.frexp(np.asarray(a, dtype=dtype))
    ints = np.ldexp(m, bits)  # |m| in [1/2, 1): an integer of at most `bits` bits, exactly
    return [mpmath.mpf((int(x), int(y) - bits)) for x, y in zip(ints, ex, strict=True)]


# long doubles taken for 16-18 digits: x87's 80-bit format (63 stored fraction bits, 19 digits)
# and IEEE binary128 (112, 34 digits); not a double-double or a long double that is a double
_LONG_DOUBLE_NMANT = (63, 112)


def _fast_dtype(dps: int):
    if dps <= 15:
        return np.float64
    if dps <= 18 and np.finfo(np.longdouble).nmant in _LONG_DOUBLE_NMANT:
        return np.longdouble
    return None


class Motion:
    r"""The motion of the rolling disk from one state, by quadratures.

    Parameters
    ----------
    disk : Disk
    state : InitialState
        θ0, b0 = φ̇0, v0 = ψ̇0 and the tilt rate ``theta_dot0`` = θ̇0 (required here; rates in
        the units of `units`).
    units : Units, optional
        The units of the inputs (the state's rates, the times of :meth:`at`) and of every
        output (default dimensionless, r = g = M = 1). In SI (:meth:`Units.si
        <heundisk.units.Units.si>`): rates in rad/s, times in s, lengths (the contact point)
        in m; with a mass the energy in J and forces in N, without one the energy in J/kg and
        forces in units of M g (:meth:`Units.resolve <heundisk.units.Units.resolve>`). Angles
        and the friction ratio are the same in every system. :meth:`unit` names each.
    dps : int
        Significant digits of every result.
    g_over_r : str or number, optional
        Deprecated (DeprecationWarning): g/r in the units of the rates, lengths in r, forces
        in M g; the same as ``units=Units(radius=1, g=g_over_r)``.

    Examples
    --------
    >>> from heundisk import InitialState
    >>> state = InitialState("1.0", "1", "-2", theta_dot0=0)
    >>> mo = Motion(Disk.euler_toy(), state, dps=20)
    >>> s = mo.summary()
    >>> s.kind, mpmath.nstr(s.period, 20)
    ('nutation', '2.9338919819961029896')

    The same state in SI, for a rim radius of 5 cm: the period in seconds is the dimensionless
    one times √(r/g).

    >>> from heundisk.units import Units
    >>> si = Units.si(radius="0.05", g="9.80665")
    >>> with mpmath.workdps(40):
    ...     k = si.factor("rate", 40)  # √(g/r) in rad/s
    ...     b0, v0, ref = mpmath.nstr(k, 40), mpmath.nstr(-2 * k, 40), s.period / k
    >>> t = Motion(Disk.euler_toy(), InitialState("1.0", b0, v0, theta_dot0=0), units=si, dps=20)
    >>> mpmath.nstr(t.summary().period, 20), mpmath.nstr(ref, 20)
    ('0.20949264719104416487', '0.20949264719104416487')
    """

    def __init__(
        self,
        disk: Disk,
        state: InitialState,
        *,
        units: Units | None = None,
        dps: int = 16,
        g_over_r: object = None,
    ) -> None:
        from ..core.numbers import check_dps

        check_motion_state(state)
        self.units = check_units(units, g_over_r)
        self.disk = disk
        self.state = state
        self.dps = check_dps(dps)
        self.pot = EffectivePotential(disk, state, units=self.units)
        self._nut: Nutation | None = None
        self._summary: MotionSummary | None = None

    @property
    def _work(self) -> int:
        return self.dps + 5

    def unit(self, name: str) -> str:
        """The unit of the output `name` (a field of the summary or a column of the series).

        Examples
        --------
        >>> from heundisk import InitialState
        >>> from heundisk.units import Units
        >>> mo = Motion(Disk.thin(), InitialState(1, 1, -2, theta_dot0=0), units=Units.si("0.05"))
        >>> mo.unit("period"), mo.unit("energy"), mo.unit("normal_force"), mo.unit("theta")
        ('s', 'J/kg', 'M g', 'rad')
        >>> mo.unit("contact_displacement_x1"), mo.unit("drift_velocity_x2")
        ('m', 'm/s')
        """
        kind = OUTPUT_KINDS.get(name)
        if kind is None and name.endswith(("_x1", "_x2")):
            # the parts of a complex field (the contact plane's x1 + i x2) have its unit
            kind = OUTPUT_KINDS.get(name[:-3])
        if kind is None:
            pure = ("friction_ratio_max", "lifts_off", "kind", "resonant")
            return "1" if name in pure or name.startswith("rotation_number") else "rad"
        return self.units.unit(self.units.resolve(kind))

    def _scale(self, kind: str, work: int) -> mpmath.mpf:
        """SI / dimensionless of a length, energy or force (rates and times come through g/r).

        Energies: the summary has E·(g/r) in the units of the rates (E in M g r), so an energy
        needs r² more (J/kg) and M (J); forces are computed in M g; lengths in r.
        """
        u = self.units
        if not u.is_si or u.radius is None or u.g is None:
            return mpmath.mpf(1)
        with mpmath.workdps(work):
            r, g = mpf_from_fraction(u.radius), mpf_from_fraction(u.g)
            m = None if u.mass is None else mpf_from_fraction(u.mass)
            if kind == "length":
                return r
            if kind == "energy":
                return r * r * (1 if m is None else m)
            if kind == "force":
                return mpmath.mpf(1) if m is None else m * g
        raise ParameterError("kind", repr(kind), "length, energy or force")

    def _turning(self):
        # roots to about twice the digits of the results (quadrature error ~ √(root error))
        if not hasattr(self, "_tp"):
            self._tp = turning_points(self.pot, digits=2 * self.dps + 20)
        return self._tp

    def nutation(self) -> Nutation | None:
        """The quadratures (dimensionless), for a nutation; None otherwise."""
        tp = self._turning()
        if tp.kind != "nutation":
            return None
        if self._nut is None:
            self._nut = nutation(self.pot, tp, self.dps, guard=2)
        return self._nut

    def summary(self) -> MotionSummary:
        """Energy, turning points, kind, quadratures and the extremes of the forces.

        The forces are reported for every kind, along the part of the motion computed: the
        period (nutation), the state (steady), the way to θ = π/2 (reaches_upright) or to
        within 10^-8 of the end and, towards θ = 0, the limit there (falls_flat). N < 0
        anywhere there sets ``lifts_off``.
        """
        from .forces import floor, floor_ratio, path_size
        from .quadrature import path_to_end

        if self._summary is not None:
            return self._summary
        tp = self._turning()
        dps = self.dps
        with mpmath.workdps(dps + 10):
            s = self.pot.rate_scale(dps + 10)
            G = s * s
            out = dict.fromkeys(
                (
                    "theta_min",
                    "theta_max",
                    "period",
                    "delta_phi",
                    "delta_psi",
                    "contact_displacement",
                    "time_to_theta_min",
                    "time_to_theta_max",
                    "time_to_end",
                    "normal_force_min",
                    "friction_ratio_max",
                    "lifts_off",
                    "time_to_flat",
                    "mean_precession",
                    "rotation_number_phi",
                    "rotation_number_psi",
                    "resonant",
                    "rosette_centre",
                    "rosette_radius",
                    "drift_velocity",
                )
            )
            out["theta_min"], out["theta_max"] = tp.theta_min, tp.theta_max
            if tp.theta_end is not None and _bounce(self.pot, tp) is None:
                # the turning point behind θ0 (away from the end) is one of the orbit, not of
                # the motion: the disk goes straight to the end and never visits it
                out["theta_min" if tp.upward else "theta_max"] = None
            errors = {}
            nut = self.nutation()
            if nut is not None:
                out.update(
                    period=nut.period / s,
                    delta_phi=nut.delta_phi,
                    delta_psi=nut.delta_psi,
                    contact_displacement=nut.displacement,
                    time_to_theta_min=nut.time_to_min / s,
                    time_to_theta_max=nut.time_to_max / s,
                    normal_force_min=nut.normal_force_min,
                    friction_ratio_max=nut.friction_ratio_max,
                    lifts_off=bool(nut.normal_force_min < 0),
                )
                errors = dict(nut.error)
                out.update(self._rotation(nut, nut.period / s, errors))
            elif tp.kind == "steady":
                N, ratio = self._steady_forces()
                ratio = floor_ratio(ratio, dps)
                out.update(normal_force_min=N, friction_ratio_max=ratio, lifts_off=bool(N < 0))
                out.update(self._steady_rosette())
            elif tp.kind == "reaches_upright":
                parts: list = []
                t_end, states = time_to_end(self.pot, tp, dps, guard=2, parts=parts)
                out["time_to_end"] = t_end / s
                out.update(self._time_to_turn(tp, parts, s))
                # the forces on the way, sampled at the quadrature's nodes (estimated)
                N, ratio = self._forces_along(states)
                N = floor(N, path_size(self.pot, states, self._work), dps)
                ratio = floor_ratio(ratio, dps)
                out.update(normal_force_min=N, friction_ratio_max=ratio, lifts_off=bool(N < 0))
            elif tp.kind == "falls_flat":
                # no time to the end (θ -> 0 is not integrated), but the forces on the way are
                # known: sampled from θ0 (through the turning point, if any) to within 10^-8 of
                # the end, refined by golden-section search (estimated)
                states = path_to_end(self.pot, tp, dps + 2)
                parts = []
                if tp.theta_end == 0:
                    t_flat = time_to_end(self.pot, tp, dps, guard=2, parts=parts)[0]
                    out["time_to_flat"] = t_flat / s
                out.update(self._time_to_turn(tp, parts, s))
                N, ratio = self._forces_along(states)
                if tp.theta_end == 0:
                    # the path stops 10^-8 short of θ = 0, where the extremes lie: the θ -> 0
                    # limit in closed form joins them (the supremum, not a sampled maximum)
                    N0, r0 = self._flat_limit(tp)
                    N = min(N, N0)
                    ratio = None if N <= 0 else max(r0, ratio if ratio is not None else r0)
                N = floor(N, path_size(self.pot, states, self._work), dps)
                ratio = floor_ratio(ratio, dps)
                out.update(normal_force_min=N, friction_ratio_max=ratio, lifts_off=bool(N < 0))
                mirror = self._mirror()
                if mirror is not None:
                    # the fall onto the other face is the fall to θ = 0 seen with e3 reversed:
                    # its time to the end and its forces (with the θ -> 0 limit) are the mirror's
                    m = mirror.summary()
                    out.update(
                        time_to_flat=m.time_to_flat,
                        normal_force_min=m.normal_force_min,
                        friction_ratio_max=m.friction_ratio_max,
                        lifts_off=m.lifts_off,
                    )
            # lengths, energies and forces in the caller's units (rates and times are so by g/r)
            L, F = self._scale("length", dps + 10), self._scale("force", dps + 10)
            for key in ("contact_displacement", "rosette_centre", "rosette_radius"):
                if out[key] is not None:
                    out[key] *= L
            if out["drift_velocity"] is not None:  # a length per time already in those units
                out["drift_velocity"] *= L
            if out["normal_force_min"] is not None:
                out["normal_force_min"] *= F
            errors = {
                k: v
                * (
                    L
                    if k in ("displacement", "rosette_centre")
                    else F
                    if k == "normal_force_min"
                    else 1
                )
                / (s if k == "period" else 1)
                for k, v in errors.items()
            }
            summary = MotionSummary(
                kind=tp.kind,
                energy=tp.energy * G * self._scale("energy", dps + 10),
                dps=dps,
                errors=errors,
                meta=self._meta(),
                **out,
            )
        self._summary = summary
        return summary

    def _time_to_turn(self, tp, parts: list, s) -> dict:
        """The time to the turning point on the way to the end, where that point is printed.

        0 for a start at rest there (as a nutation's time to θ_max from rest), else the first
        piece of :func:`~heundisk.motion.quadrature.time_to_end` (``parts``; none for a way to
        θ -> π, whose time is not computed).
        """
        from .quadrature import _bounce

        if _bounce(self.pot, tp) is None:
            return {}
        name = "time_to_theta_min" if tp.upward else "time_to_theta_max"
        if self.pot.theta_dot0 == 0:
            return {name: mpmath.mpf(0)}
        return {name: parts[0] / s} if parts else {}

    def notes(self) -> list[str]:
        """Remarks on the validity of the result (empty for most motions), one sentence each.

        A thick disk (e > 0) at θ = π/2 touches the table with both rims. A nutation whose
        θ_max is exactly π/2 (a start there at rest with θ̈ < 0), or a steady motion at π/2,
        grazes that contact: the one-rim model is followed as if the second rim were not there
        (numerically right for the model, but a real disk may bounce on its other rim).

        Examples
        --------
        >>> from heundisk import InitialState
        >>> Motion(Disk.euler_toy(), InitialState("1.0", "1", "-2", theta_dot0=0)).notes()
        []
        """
        tp = self._turning()
        if self.disk.e == 0 or tp.kind not in ("nutation", "steady") or tp.theta_max is None:
            return []
        with mpmath.workdps(tp.digits):
            if tp.theta_max != mpmath.pi / 2:
                return []
        return [
            "theta_max = pi/2: both rims of the thick disk touch the table there (a grazing "
            "contact); the motion is that of the one-rim rolling model"
        ]

    def _rotation(self, nut: Nutation, period, errors: dict) -> dict:
        """The rotation numbers and the rosette of a nutation (``period`` in the caller's units).

        The centre c = D/(1 − e^{iΔφ}) loses the digits of |Δφ|/|1 − e^{iΔφ}| near resonance:
        when its estimated error exceeds 10^-(dps+1)|c| the quadratures are redone with that
        many more digits (once; still short: PrecisionLossError).
        """
        from .rosette import rosette

        dps = self.dps
        two_pi = 2 * mpmath.pi
        out = {
            "mean_precession": nut.delta_phi / period,
            "rotation_number_phi": nut.delta_phi / two_pi,
            "rotation_number_psi": nut.delta_psi / two_pi,
        }
        src, T = nut, period
        for attempt in range(2):
            r = rosette(
                src.displacement,
                src.delta_phi,
                T,
                dps,
                error_displacement=src.error.get("displacement", 0),
                error_delta_phi=src.error.get("delta_phi", 0),
            )
            wanted = mpmath.mpf(10) ** -(dps + 1) * (r.radius or 0)
            if r.resonant or r.radius == 0 or r.error <= wanted:
                break
            if attempt == 1:
                raise PrecisionLossError(
                    f"the centre of the rosette is not known to {dps} digits (Delta phi is "
                    "too close to a multiple of 2 pi)"
                )
            extra = int(mpmath.ceil(mpmath.log10(r.error / wanted))) + 2
            finer = Motion(self.disk, self.state, units=self.units, dps=dps + extra)
            refined = finer.nutation()
            if refined is None:
                raise PrecisionLossError("the refined quadratures are not a nutation")
            src, T = refined, refined.period / finer.pot.rate_scale(dps + extra + 10)
        out.update(
            resonant=r.resonant,
            rosette_centre=r.centre,
            rosette_radius=r.radius,
            drift_velocity=r.drift_velocity,
        )
        errors["rosette_centre"] = r.error
        return out

    def _steady_rosette(self) -> dict:
        """The mean precession, rosette and drift of a steady motion: exact, from the state.

        ẋ = −v0 e^{iφ} with φ = b t: for b ≠ 0 the contact point runs round the circle of
        centre c = −i v0/b through the origin (the rosette is that circle: |c| = contact_radius),
        with no drift; for b = 0 (straight rolling) it drifts with −v0 along x1. Lengths in r
        here (the caller scales them).
        """
        with mpmath.workdps(self.dps + 10):
            b, v = (mpf_from_fraction(q) for q in (self.state.b0, self.state.v0))
            if b == 0:
                return {"mean_precession": mpmath.mpf(0), "drift_velocity": mpmath.mpc(-v)}
            c = mpmath.mpc(0, -v / b)
            return {
                "mean_precession": b,
                "rosette_centre": c,
                "rosette_radius": abs(c),
                "drift_velocity": mpmath.mpc(0),
            }

    def _forces_along(self, pieces):
        from .forces import contact_forces, extremum_along

        work = self._work
        with mpmath.workdps(work):
            E, J = self.pot.energy(work), self.pot.constants(work)[3]

            def state(theta, sign):
                s = self.pot.sample([theta], work)
                rate = sign * mpmath.sqrt(max(2 * (E - s.U[0]) / J, 0))
                return theta, rate, s.b[0], s.v0[0]

            def normal(st):
                th, td, b, v = st
                return contact_forces(self.pot, th, td, b, v, work)[0]

            def ratio(st):
                th, td, b, v = st
                N, fu, fn = contact_forces(self.pot, th, td, b, v, work)
                return mpmath.sqrt(fu**2 + fn**2) / N

            low = min(extremum_along(normal, pieces, state, self.dps, -1))
            if low <= 0:
                return low, None
            return low, max(extremum_along(ratio, pieces, state, self.dps, 1))

    def _flat_limit(self, tp):
        r"""(N, |F_h|/N) as θ -> 0 of a disk that falls flat (b ≡ 0: b0 = v00 = 0, q = 0).

        With φ̇ = ψ̇ = 0 the forces of :mod:`heundisk.equations.forces` at θ = 0 are, in closed
        form (derived with sympy; tests/test_motion_edges.py re-derives them),

        .. math::

            N_0 = \frac{4\alpha + e^2}{4J} - \frac{e\,w}{2}, \qquad F_u = 0, \qquad
            F_{n,0} = w - \frac{e}{2J}, \qquad w = \dot\theta^2(0) = \frac{2(E - U(0))}{J},

        with U(0) = e/2 (the centre's height on the face). The ratio is None where N0 ≤ 0.
        """
        if self.state.b0 != 0 or self.state.v0 != 0:
            # q = 0 is decided exactly only for b ≡ 0 (EffectivePotential.barrier)
            raise PrecisionLossError("the limit theta -> 0 of the forces needs b0 = v0 = 0")
        with mpmath.workdps(self._work):
            a, _, e, J = self.pot.constants(self._work)
            w = 2 * (self.pot.energy(self._work) - e / 2) / J
            N0 = (4 * a + e * e) / (4 * J) - e * w / 2
            F0 = w - e / (2 * J)
            return N0, (abs(F0) / N0 if N0 > 0 else None)

    def _steady_forces(self):
        from .forces import contact_forces

        with mpmath.workdps(self._work):
            tp = self._turning()
            s = self.pot.rate_scale(self._work)
            b, v = (mpf_from_fraction(q) / s for q in (self.state.b0, self.state.v0))
            N, fu, fn = contact_forces(self.pot, tp.theta0, 0, b, v, self._work)
            return N, (mpmath.sqrt(fu**2 + fn**2) / N if N > 0 else None)

    def _meta(self) -> dict[str, object]:
        from ..results import units_description

        return {
            "disk": self.disk.describe(),
            "state": self.state.describe(),
            "units": units_description(
                getattr(self, "units", None), getattr(self.pot, "g_over_r", 1)
            ),
        }

    def at(self, times: object) -> TimeSeries:
        """The motion at the given times (in the caller's units; φ = ψ = 0, x = 0 at t = 0).

        Parameters
        ----------
        times : str, number, or sequence (or 1-d array) of them
            Non-negative finite times; a scalar gives one row.

        Returns
        -------
        TimeSeries
            For a thick disk that reaches θ = π/2 (kind ``reaches_upright``) only the times
            t ≤ ``event_time`` have rows: the model ends there (the second rim touches down),
            and ``event_time`` says where. Likewise for a disk with b0 = v0 = 0 that falls flat
            (kind ``falls_flat``): rows up to θ = 0 at ``event_time`` = ``time_to_flat`` (for a
            planar disk falling onto its other face, up to θ = π: the mirror image's rows).

        Raises
        ------
        ParameterError
            For a negative or non-finite time.
        MotionKindError
            For a motion of kind ``falls_flat`` with b0 or v0 ≠ 0 (its time series is not
            computed).
        """
        from ..core.numbers import to_fraction

        if isinstance(times, str) or not isinstance(times, Iterable):
            times = [times]  # a scalar time: one row
        elif getattr(times, "ndim", 1) == 0:
            times = [times[()]]  # type: ignore[index]  # a numpy 0-d array
        tp = self._turning()
        dps = self.dps
        work = self._work + 10
        event_time = None
        with mpmath.workdps(work):
            ts = []
            for t in times:
                if isinstance(t, str):
                    try:
                        x = mpmath.mpf(t.strip())
                    except ValueError:
                        raise ParameterError("t", t, "t >= 0 (finite)") from None
                else:
                    q = to_fraction(t, "t")
                    x = mpf_from_fraction(q)
                if not mpmath.isfinite(x) or x < 0:
                    raise ParameterError("t", t, "t >= 0 (finite)")
                ts.append(x)
            s = self.pot.rate_scale(work)
            tau = [t * s for t in ts]  # dimensionless
            if tp.kind == "steady":
                cols = self._steady_series(tau)
            elif tp.kind == "nutation":
                nut = self.nutation()
                # at the precision of the quadratures, so that u0 (and t = 0) is exact
                with mpmath.workdps(max(work, nut.work if nut is not None else 0)):
                    cols = self._nutation_series(tau)
            elif tp.kind == "reaches_upright" or self._flat_time() is not None:
                cols, kept, event = self._event_series(tau)
                ts = [ts[i] for i in kept]
                event_time = event / s
            elif (mirror := self._mirror()) is not None and mirror._flat_time() is not None:
                image = mirror.at(list(times))
                cols = dict(image.columns)
                with mpmath.workdps(work):
                    for key in ("theta_dot", "psi", "psi_dot"):
                        cols[key] = [-x for x in cols[key]]
                    cols["theta"] = [mpmath.pi - x for x in cols["theta"]]
                return TimeSeries(cols, dps, image.event_time, meta=self._meta())
            else:
                # a valid request this code cannot answer: a result it cannot give (exit 1 on
                # the command line), not bad input
                why = (
                    "only a disk with b0 = v0 = 0 is followed to the end (theta = 0, or theta = "
                    "pi for a planar disk)"
                )
                raise MotionKindError(
                    f"no time series for a motion of kind {tp.kind}: {why}; the summary gives "
                    "its energy, turning points and forces"
                )
            cols["t"] = ts
            for key in ("theta_dot", "phi_dot", "psi_dot"):
                cols[key] = [x * s for x in cols[key]]
            for key, kind in (("x1", "length"), ("x2", "length"), ("normal_force", "force")):
                f = self._scale(kind, work)
                if f != 1:
                    cols[key] = [x * f for x in cols[key]]
        return TimeSeries(
            {c: cols[c] for c in (*COLUMNS, *RATES)}, dps, event_time, meta=self._meta()
        )

    def _mirror(self) -> Motion | None:
        """The mirror image of a planar disk falling towards θ = π, else None.

        The half-turn about a diameter is a symmetry of a planar disk that reverses its axis e3:
        the motion (θ, θ̇, b, v0) is the motion (π − θ, −θ̇, b, −v0) seen from the other face
        (``tests/test_steady_planar_domain.py`` checks the symmetry of the equations). The
        image falls towards θ = 0, which this module integrates; φ, the contact point and the
        forces are the same, ψ changes sign.
        """
        tp = self._turning()
        if self.disk.e != 0 or tp.kind != "falls_flat" or not tp.upward:
            return None
        if getattr(self, "_mirrored", None) is None:
            from ..tilt import exact_form

            form = exact_form(self.state.theta0)
            affine = None if form is None else form.affine()
            if affine is None:  # θ0 not of the form a + k π: no exact image
                return None
            a, k = affine
            td = self.state.theta_dot0
            image = InitialState(
                f"({1 - k})*pi-({a})",
                self.state.b0,
                -self.state.v0,
                theta_dot0=None if td is None else -td,
            )
            self._mirrored = Motion(self.disk, image, units=self.units, dps=self.dps)
        return self._mirrored

    def _flat_time(self):
        """``time_to_flat`` of a disk that falls flat to θ = 0 with b ≡ 0, else None."""
        tp = self._turning()
        if tp.kind != "falls_flat" or tp.theta_end != 0:
            return None
        if self.state.b0 != 0 or self.state.v0 != 0:
            return None
        return self.summary().time_to_flat

    def _event_time(self):
        """The time of the event that ends the model (the upright, or θ = 0), caller's units."""
        s = self.summary()
        return s.time_to_end if s.kind == "reaches_upright" else s.time_to_flat

    def event_path(self):
        """The Chebyshev series of the way to the end of the model, else None.

        The end is θ = π/2 (kind ``reaches_upright``) or θ = 0 (kind ``falls_flat`` with
        b0 = v0 = 0, where φ, ψ and the contact point stay 0). Its duration is *checked*: it
        must agree with the tanh-sinh time of :meth:`summary` to ``dps`` digits, else
        :class:`~heundisk.errors.PrecisionLossError`.
        """
        tp = self._turning()
        if tp.kind != "reaches_upright" and self._flat_time() is None:
            return None
        if getattr(self, "_path", None) is None:
            from .event import event_path

            path = event_path(self.pot, tp, self.dps + 2)
            with mpmath.workdps(path.work):
                ref = self._event_time() * self.pot.rate_scale(self.dps + 10)
                if abs(path.duration - ref) > mpmath.mpf(10) ** -self.dps * abs(ref):
                    where = "the upright" if tp.kind == "reaches_upright" else "theta = 0"
                    raise PrecisionLossError(
                        f"the time to {where} disagrees between two rules: "
                        f"{mpmath.nstr(path.duration, self.dps + 2)} (Chebyshev) and "
                        f"{mpmath.nstr(ref, self.dps + 2)} (tanh-sinh)"
                    )
            self._path = path
        return self._path

    def _event_series(self, tau):
        """Rows for the times up to the event; (columns, indices kept, event time)."""
        from .event import contact

        cols: dict[str, list] = {c: [] for c in (*COLUMNS, *RATES)}
        kept = []
        if self._event_time() == 0:
            # the start is the event (θ0 = π/2, the tilt moving up or θ̈ > 0): one row, t = 0
            return self._start_row(tau, cols), [i for i, t in enumerate(tau) if t == 0], 0
        path = self.event_path()
        with mpmath.workdps(path.work):
            S = path.series
            P0, Q0 = S["phi"](path.sigma0), S["psi"](path.sigma0)
            # the event time itself (as the summary gives it, to dps digits) has its row
            slack = path.duration * mpmath.mpf(10) ** -self.dps
            todo = []
            for i, t in enumerate(tau):
                if t <= path.duration + slack:
                    kept.append(i)
                    todo.append(min(t, path.duration))
            dtype = _fast_dtype(self.dps)
            if dtype is not None:
                v = path.fast(todo, dtype)
                names = {"N": "normal_force", "b": "phi_dot", "v0": "psi_dot"}
                for key, arr in v.items():
                    if key != "sigma":
                        cols[names.get(key, key)] = _to_mpf(arr, dtype)
                return cols, kept, path.duration
            for t in todo:
                sg = path.sigma0 if t == 0 else path.invert(t)
                cols["theta"].append(path.theta(sg))
                cols["theta_dot"].append(path.theta_dot(sg))
                cols["phi"].append(S["phi"](sg) - P0)
                cols["psi"].append(S["psi"](sg) - Q0)
                z = contact(path, sg)
                cols["x1"].append(z.real)
                cols["x2"].append(z.imag)
                cols["normal_force"].append(S["N"](sg))
                cols["phi_dot"].append(S["b"](sg))
                cols["psi_dot"].append(S["v0"](sg))
        return cols, kept, path.duration

    def _start_row(self, tau, cols):
        """The columns at t = 0 only, from the state itself (for each requested t = 0)."""
        from .forces import contact_forces

        work = mpmath.mp.dps
        td, b, v = self.pot.state_rates(work)
        theta = read_theta0(self.state.theta0, work, self.disk)
        N = contact_forces(self.pot, theta, td, b, v, work)[0]
        zero = mpmath.mpf(0)
        for t in tau:
            if t != 0:
                continue
            row = {"theta": theta, "theta_dot": td, "phi": zero, "psi": zero, "x1": zero}
            row.update(x2=zero, normal_force=N, phi_dot=b, psi_dot=v)
            for key, value in row.items():
                cols[key].append(value)
        return cols

    def _steady_series(self, tau):
        tp = self._turning()
        s = self.pot.rate_scale(mpmath.mp.dps)
        b, v = (mpf_from_fraction(q) / s for q in (self.state.b0, self.state.v0))
        N, _ = self._steady_forces()
        cols: dict[str, list] = {c: [] for c in (*COLUMNS, *RATES)}
        for t in tau:
            cols["phi_dot"].append(b)
            cols["psi_dot"].append(v)
            cols["theta"].append(tp.theta0)
            cols["theta_dot"].append(mpmath.mpf(0))
            cols["phi"].append(b * t)
            cols["psi"].append(v * t)
            z = -v * t if b == 0 else -v * (mpmath.expj(b * t) - 1) / (1j * b)
            cols["x1"].append(z.real)
            cols["x2"].append(z.imag)
            cols["normal_force"].append(N)
        return cols

    def _nutation_series(self, tau):
        nut = self.nutation()
        if nut is None:
            raise PrecisionLossError("no nutation")
        T, dphi, dpsi = nut.period, nut.delta_phi, nut.delta_psi
        ns, taus = [], []
        for t in tau:
            n = int(mpmath.floor(t / T))
            r = t - n * T
            if r < 0:  # rounding at a period boundary
                n, r = n - 1, r + T
            ns.append(n)
            taus.append(r)
        sg, sgb, sgv, sN = (nut.series[k] for k in ("g", "gb", "gv", "N"))
        dtype = _fast_dtype(self.dps)
        if dtype is None:
            us = [self._invert_mp(nut, r) for r in taus]
            theta = [nut.tilt(u) for u in us]
            thd = [nut.tilt_rate(u) / sg.value(u).real for u in us]
            ph0 = nut.phase(nut.u0)
            ps0 = sgv.mean.real * nut.u0 + sgv.periodic_integral(nut.u0).real
            ph = [nut.phase(u) - ph0 for u in us]
            ps = [sgv.mean.real * u + sgv.periodic_integral(u).real - ps0 for u in us]
            zs = [nut.contact(u) for u in us]
            Nn = [sN.value(u).real for u in us]
            gs = [sg.value(u).real for u in us]
            bd = [sgb.value(u).real / g for u, g in zip(us, gs, strict=True)]
            vd = [sgv.value(u).real / g for u, g in zip(us, gs, strict=True)]
        else:
            theta, thd, ph, ps, zs, Nn, bd, vd = self._fast(nut, taus, dtype)
        # θ̇ = h cos u / g(u) is known to dps digits of its largest value, not of itself: next to
        # a turning point (cos u -> 0, e.g. t = 0 when θ̇0 = 0) the rest is rounding, and 0
        peak = max(
            abs(nut.h * nut.dtheta_dx(k * mpmath.pi / 8) / sg.value(k * mpmath.pi / 8).real)
            for k in range(16)
        )
        floor = peak * mpmath.mpf(10) ** -self.dps
        thd = [mpmath.mpf(0) if abs(x) < floor else x for x in thd]
        rot = mpmath.expj(dphi)
        D = nut.displacement
        cols: dict[str, list] = {c: [] for c in (*COLUMNS, *RATES)}
        cols["phi_dot"], cols["psi_dot"] = bd, vd
        shifts: dict[int, tuple] = {}
        for n, th, td, p, q, z, N in zip(ns, theta, thd, ph, ps, zs, Nn, strict=True):
            if n not in shifts:
                turn = mpmath.expj(n * dphi)
                base = D * (turn - 1) / (rot - 1) if abs(rot - 1) > 0 else D * n
                shifts[n] = (turn, base)
            turn, base = shifts[n]
            x = base + turn * z
            cols["theta"].append(th)
            cols["theta_dot"].append(td)
            cols["phi"].append(n * dphi + p)
            cols["psi"].append(n * dpsi + q)
            cols["x1"].append(x.real)
            cols["x2"].append(x.imag)
            cols["normal_force"].append(N)
        return cols

    @staticmethod
    def _invert_mp(nut: Nutation, r):
        sg = nut.series["g"]
        c0 = sg.mean.real
        P0 = sg.periodic_integral(nut.u0).real
        lo, hi = nut.u0, nut.u0 + 2 * mpmath.pi
        u = nut.u0 + r / c0
        tol = mpmath.mpf(10) ** (-mpmath.mp.dps + 8)
        for _ in range(100):
            f = c0 * (u - nut.u0) + sg.periodic_integral(u).real - P0 - r
            if f > 0:
                hi = u
            else:
                lo = u
            new = u - f / sg.value(u).real
            if abs(new - u) < tol:
                return new
            if not lo <= new <= hi:
                new = (lo + hi) / 2
            u = new
        raise PrecisionLossError("the inversion of t(u) did not converge")

    @staticmethod
    def _fast(nut: Nutation, taus, dtype):
        """Vectorised inversion and evaluation in a numpy floating type."""
        from .series import _to_np

        sg, sgb, sgv, sw, sN = (nut.series[k] for k in ("g", "gb", "gv", "w", "N"))
        K = sg.K
        kappa = sgb.mean.real
        cg = sg.coefficients_np(dtype, "value")
        Pg = sg.coefficients_np(dtype, "periodic_integral")
        Pb = sgb.coefficients_np(dtype, "periodic_integral")
        Pv = sgv.coefficients_np(dtype, "periodic_integral")
        cN = sN.coefficients_np(dtype, "value")
        Sw = sw.coefficients_np(dtype, "shifted_integral", kappa)
        c0, k_b, k_v = (_to_np(x, dtype) for x in (sg.mean.real, kappa, sgv.mean.real))
        m, h, u0 = (_to_np(x, dtype) for x in (nut.m, nut.h, nut.u0))
        r = np.array([_to_np(x, dtype) for x in taus], dtype=dtype)
        P0 = horner_np(Pg, np.array([u0], dtype=dtype), K).real[0]
        two_pi = 2 * np.pi if dtype == np.float64 else dtype(_to_np(2 * mpmath.pi, dtype))
        lo = np.full_like(r, u0)
        hi = lo + two_pi
        u = u0 + r / c0
        for _ in range(100):
            f = c0 * (u - u0) + horner_np(Pg, u, K).real - P0 - r
            hi = np.where(f > 0, u, hi)
            lo = np.where(f > 0, lo, u)
            new = u - f / horner_np(cg, u, K).real
            # the residual's rounding, divided by a small g, can keep the step above a few eps
            done = np.abs(new - u) <= 1024 * np.finfo(dtype).eps * (1 + np.abs(u))
            bad = ~((lo <= new) & (new <= hi)) & ~done
            u = np.where(bad, (lo + hi) / 2, new)
            if done.all():
                break
        else:
            raise PrecisionLossError("the inversion of t(u) did not converge")
        theta = m + h * np.sin(u)
        gu = horner_np(cg, u, K).real
        thd = h * np.cos(u) / gu
        if nut.log:  # θ = exp(m + h sin u)
            theta = np.exp(theta)
            thd = thd * theta
        elif nut.saddle is not None:  # θ = θs + δ sinh(m + h sin u), near a separatrix
            ts, dl = (_to_np(x, dtype) for x in nut.saddle)
            thd = thd * dl * np.cosh(theta)
            theta = ts + dl * np.sinh(theta)
        bd = horner_np(sgb.coefficients_np(dtype, "value"), u, K).real / gu
        vd = horner_np(sgv.coefficients_np(dtype, "value"), u, K).real / gu
        U0 = np.array([u0], dtype=dtype)
        # differences of one formula, so that φ = ψ = 0 exactly at t = 0
        ph = k_b * (u - u0) + (horner_np(Pb, u, K).real - horner_np(Pb, U0, K).real[0])
        ps = k_v * (u - u0) + (horner_np(Pv, u, K).real - horner_np(Pv, U0, K).real[0])
        S = horner_np(Sw, u, K, kappa_np := _to_np(kappa, dtype))
        S0 = horner_np(Sw, U0, K, kappa_np)[0]
        # a term with k + κ = 0 (κ an integer, e.g. Δφ = 0) integrates to c u, not a wave
        res = mpmath.mpc(sw.resonant(kappa))
        if res != 0:
            c_res = _to_np(res.real, dtype) + 1j * _to_np(res.imag, dtype)
            S = S + c_res * u
            S0 = S0 + c_res * U0[0]
        ph0 = _to_np(nut.phase(nut.u0), dtype)
        z = -np.exp(-1j * ph0) * (S - S0)
        Nn = horner_np(cN, u, K).real

        def mp(a):
            return _to_mpf(a, dtype)

        zs = [mpmath.mpc(a, b) for a, b in zip(mp(z.real), mp(z.imag), strict=True)]
        return mp(theta), mp(thd), mp(ph), mp(ps), zs, mp(Nn), mp(bd), mp(vd)
