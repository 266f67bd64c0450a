r"""The energy integral of a state and its effective potential U(θ) along the invariant curve.

A state (θ0, θ̇0, b0 = φ̇0, v00 = ψ̇0) fixes the particular solution b(θ), v0(θ) of (17)–(18)
through (θ0, b0, v00) and the energy E (:mod:`heundisk.equations.energy`):

.. math::

    E = \tfrac12 J\dot\theta_0^2 + U(\theta_0), \qquad
    \dot\theta^2 = \frac{2\,(E - U(\theta))}{J}, \qquad J = \alpha + 1 + \tfrac{e^2}{4},

with :math:`U(\theta) = U(\theta, b(\theta), v_0(\theta))` (dimensionless: energies in M g r).
The slope :math:`U'(\theta) = -J\ddot\theta` comes from the tilt equation. Every evaluation at
many tilts is one batched call of :func:`heundisk.solve`.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass
from fractions import Fraction

import mpmath

from ..core.balls import mpf_from_fraction
from ..core.numbers import check_dps
from ..errors import ParameterError
from ..parameters import Disk
from ..solving.front import solve
from ..state import InitialState
from ..tilt import parse_theta
from ..units import Units, check_units

__all__ = ["EffectivePotential", "Samples", "check_motion_state", "read_theta0"]


def read_theta0(theta0: object, dps: int, disk: Disk | None = None) -> mpmath.mpf:
    """θ0 at `dps` digits, in the domain of the motion.

    (0, π/2] for a thick disk; for a planar disk (e = 0, or `disk` not yet known) (0, π), where
    :func:`heundisk.solve` follows b(θ) through the upright.

    Examples
    --------
    >>> mpmath.nstr(read_theta0("pi/3", 10), 10)
    '1.047197551'
    """
    try:
        return parse_theta(theta0, dps, "theta0", planar=None if disk is None else False)
    except ParameterError:
        if disk is not None and disk.e != 0:
            raise
    return parse_theta(theta0, dps, "theta0", planar=True)


@dataclass
class Samples:
    """b, v0, U and U' at tilts (mpf lists at the working precision ``dps``)."""

    theta: list[mpmath.mpf]
    b: list[mpmath.mpf]
    v0: list[mpmath.mpf]
    U: list[mpmath.mpf]
    dU: list[mpmath.mpf]
    dps: int


def table_tilts(thetas: Sequence[object], dps: int) -> list[mpmath.mpf]:
    """The tilts as mpf at `dps` digits (strings such as "pi/3" read as tilts)."""
    with mpmath.workdps(dps):
        return [
            t if isinstance(t, mpmath.mpf) else parse_theta(t, dps, "theta", planar=True)
            for t in thetas
        ]


def _mpf(q: Fraction) -> mpmath.mpf:
    return mpf_from_fraction(q)


def check_motion_state(state: object) -> Fraction:
    """θ̇0 of a state for a motion: an :class:`~heundisk.InitialState` with ``theta_dot0``.

    Raises
    ------
    ParameterError
        Naming ``state`` for another type, ``theta_dot0`` when it is None.

    Examples
    --------
    >>> check_motion_state(InitialState("1.0", 1, -2))
    Traceback (most recent call last):
    ...
    heundisk.errors.ParameterError: theta_dot0 must satisfy a tilt rate for a motion: ...
    """
    if not isinstance(state, InitialState):
        raise ParameterError(
            "state",
            repr(state),
            "a heundisk.InitialState(theta0, b0, v0, theta_dot0=...) (by keyword)",
        )
    if state.theta_dot0 is None:
        raise ParameterError(
            "theta_dot0", "None", "a tilt rate for a motion: InitialState(..., theta_dot0=...)"
        )
    return state.theta_dot0


class EffectivePotential:
    r"""U(θ) of one state, its energy E and its tilt inertia J, at any precision.

    Parameters
    ----------
    disk : Disk
    state : InitialState
        With its tilt rate ``theta_dot0`` (required here); rates in the units of `units`.
    units : Units, optional
        The units of the state's rates (default dimensionless, √(g/r)); only g/r matters here.
        Everything computed here is in the dimensionless units (rates divided by √(g/r)).

    Examples
    --------
    At θ̇0 = 0 the energy is U(θ0), so E - U vanishes at θ0 (to the working precision):

    >>> from heundisk import InitialState
    >>> pot = EffectivePotential(Disk.euler_toy(), InitialState("1.0", "1", "-2", theta_dot0=0))
    >>> s = pot.sample(["1.0"], dps=30)
    >>> abs(pot.energy(30) - s.U[0]) < mpmath.mpf(10) ** -28
    True
    """

    def __init__(self, disk: Disk, state: InitialState, *, units: Units | None = None):
        self.theta_dot0: Fraction = check_motion_state(state)  # as given (units of the rates)
        self.disk = disk
        self.state = state
        self.units = check_units(units)
        read_theta0(state.theta0, 20, disk)  # past π/2 only for a planar disk
        self.g_over_r = self.units.g_over_r  # g/r in the units of the rates (s^-2 in SI)

    def constants(self, dps: int) -> tuple[mpmath.mpf, mpmath.mpf, mpmath.mpf, mpmath.mpf]:
        """(α, β, e, J) as mpf at `dps` digits."""
        with mpmath.workdps(dps):
            a, b, e = (_mpf(q) for q in (self.disk.alpha, self.disk.beta, self.disk.e))
            return a, b, e, a + 1 + e**2 / 4

    def rate_scale(self, dps: int) -> mpmath.mpf:
        """√(g/r) in the units of the given rates: rates are divided by it, times multiplied."""
        with mpmath.workdps(dps):
            return mpmath.sqrt(_mpf(self.g_over_r))

    def state_rates(self, dps: int) -> tuple[mpmath.mpf, mpmath.mpf, mpmath.mpf]:
        """(θ̇0, b0, v00) of the state in the dimensionless units (divided by √G), at `dps`."""
        return self._rates0(dps)

    def _rates0(self, dps: int) -> tuple[mpmath.mpf, mpmath.mpf, mpmath.mpf]:
        with mpmath.workdps(dps):
            s = self.rate_scale(dps + 5)
            return tuple(_mpf(q) / s for q in (self.theta_dot0, self.state.b0, self.state.v0))

    def energy(self, dps: int) -> mpmath.mpf:
        """E in units of M g r, at `dps` digits (from the state, no solve call)."""
        from ..equations._numeric import energy_mp

        check_dps(dps)
        with mpmath.workdps(dps + 5):
            th = read_theta0(self.state.theta0, dps + 5, self.disk)
            td, b, v = self._rates0(dps + 5)
            a, bt, e, _ = self.constants(dps + 5)
            z = mpmath.mpf(0)
            E = energy_mp((th, z, z, td, b, v, z, z), a, bt, e)
        with mpmath.workdps(dps):
            return +E

    def sample(self, thetas: Sequence[object], dps: int) -> Samples:
        """b, v0, U, U' at every tilt, in ONE call of :func:`heundisk.solve` at `dps`.

        Parameters
        ----------
        thetas : sequence of str or mpf
            Tilts in the domain of :func:`heundisk.solve`.
        dps : int
            Digits of b and v0 (certified by :func:`~heundisk.solve`); U and U' are
            computed from them at that precision.

        Returns
        -------
        Samples
        """
        from ..equations._numeric import energy_mp, time_rhs_mp

        # (17)-(18) are linear and homogeneous: the rates in √(g/r) are those of the given
        # state divided by √G, so the state goes to solve exactly as given
        thetas = list(thetas)
        with mpmath.workdps(dps):
            # θ0 itself goes to solve as the state gives it (exactly): there b and v0 are b0
            # and v00, known without cancellation even where b0 = 0 (a rounded θ0 next to a
            # zero of b would make solve refuse: "a value cancels")
            th0 = read_theta0(self.state.theta0, dps, self.disk)
            near = abs(th0) * mpmath.mpf(2) ** (8 - mpmath.mp.prec)
            for i, th in enumerate(thetas):
                if isinstance(th, mpmath.mpf) and abs(th - th0) <= near:
                    thetas[i] = self.state.theta0
        # next to θ = 0 the b2 ~ 4/θ² part of b makes the terms of U of size b² while U is of
        # size b² θ² (the centrifugal barrier): 2 log10(1/θ) digits cancel, so solve gives them
        small = min((abs(mpmath.mpf(t)) for t in table_tilts(thetas, dps)), default=1)
        extra = max(0, math.ceil(-2 * float(mpmath.log10(small)))) if 0 < small < 1 else 0
        table = solve(self.disk, thetas, solution=self.state, dps=dps + extra)
        with mpmath.workdps(dps + extra):
            a, bt, e, J = self.constants(dps)
            s = self.rate_scale(dps + 5)
            bs = [x / s for x in table.b]
            vs = [x / s for x in table.v0]
            z = mpmath.mpf(0)
            U, dU = [], []
            for th, b, v in zip(table.theta, bs, vs, strict=True):
                y = (th, z, z, z, b, v, z, z)
                U.append(energy_mp(y, a, bt, e))
                # J θ̈ = -U'(θ) along the invariant curve (heundisk.equations.energy)
                dU.append(-J * time_rhs_mp(z, y, a, bt, e)[3])
        return Samples(list(table.theta), bs, vs, U, dU, dps)

    def barrier(self, dps: int) -> mpmath.mpf:
        r"""q, the coefficient of b2 in b = p b1 + q b2 (b1 → 1, b2 ~ θ⁻² as θ → 0).

        q ≠ 0 is a centrifugal barrier: U → +∞ as θ → 0, the tilt turns before the disk lies
        flat; only q = 0 falls flat. Exactly 0 for b0 = v00 = 0 (then b ≡ 0); otherwise from the
        Wronskians at θ0, :math:`q = W(b_1, b)/W(b_1, b_2)`, of values certified by
        :func:`heundisk.solve` to `dps` digits, raising the precision until |q| exceeds the
        rounding of its cancellation (PrecisionLossError past 8·dps digits).
        """
        from ..errors import PrecisionLossError

        if self.state.b0 == 0 and self.state.v0 == 0:
            return mpmath.mpf(0)
        th0, init = self.state.theta0, self.state
        work = dps
        while work <= 8 * dps:
            r, lg, pt = (
                solve(self.disk, [th0], solution=x, dps=work) for x in ("regular", "log", init)
            )
            with mpmath.workdps(work):
                terms = (r.b[0] * pt.db_dtheta[0], r.db_dtheta[0] * pt.b[0])
                W = r.b[0] * lg.db_dtheta[0] - r.db_dtheta[0] * lg.b[0]
                num = terms[0] - terms[1]
                if abs(num) > mpmath.mpf(10) ** (4 - work) * max(abs(x) for x in terms):
                    return num / W
            work *= 2
        raise PrecisionLossError("could not decide whether b has a part in b2 (q = 0?)")
