r"""One front end for every method: b(θ), db/dθ and v0(θ) of a chosen solution, in balls.

A *solution* is the regular Frobenius solution ``"regular"`` (b1), the logarithmic one ``"log"``
(b2), or the particular solution of a physical state, :class:`InitialState`. A *method* is one of
:data:`METHODS`, the names of :data:`heundisk.methods.REGISTRY`:

``"heun"``
    Frobenius series of the Heun form (24) with analytic continuation (:mod:`heundisk.frobenius`);
    guarantee ``proven``.
``"hypergeometric"``
    Gauss 2F1 through the Riemann form (23) (:mod:`heundisk.hypergeometric`); ``checked``.
``"ode"``
    Direct integration of the first-order system (17)–(18) in θ (:mod:`heundisk.integrate`);
    ``proven`` (a Cauchy-majorant bound of its truncation error).

With ``dps=None`` the heun method's series are evaluated in float64 by the registry's
``"float64"`` method (:mod:`heundisk.methods.float64`, ``estimated``): numpy arrays in a
:class:`~heundisk.solving.table.Float64Table`.

Everything that is not a method's own business is done here, once, the same way for all:

* every tilt is read once, at the working precision, to a ball that holds it and to an exact
  binary number θ̃ (what the table shows). A method that encloses tilts (``encloses_tilts``:
  heun, ode) evaluates over the ball; for the others the methods evaluate at θ̃, and the
  rounding is put back into the balls by a validated enclosure of the solution over the
  rounding interval (Picard: y(θ̃) + [−δ, δ]·A(Θ)Y ⊆ Y; :mod:`heundisk.solving.enclosure`);
* a particular solution is ``p b1 + q b2`` with (p, q) from the state through the Wronskian, in
  balls (:func:`heundisk.state.state_coefficients`; a state method integrates the state itself;
  a method with ``combination`` sums p b1 + q b2 as one series);
* v0 and db/dθ come from the linear relation (17) in balls, with its exact coefficients in
  α, β, e from the generated derivation (:func:`heundisk.state.relation`), so that a
  coefficient that vanishes (the b-coefficient of v0 for a planar disk) is an exact 0, not a
  rounding;
* a planar disk (e = 0) has the domain (0, π): its Eq. (21) is symmetric under θ → π − θ, and
  values beyond π/2 come from the basis at π − θ and at π/2 (for a state method, from the
  reflected state (b, −v0));
* the zero policy: a printed 0 is an exact 0 (the trivial solution, an exactly vanishing
  coefficient, or the user's own input). A value given exactly — b0 and v0 at θ0 — comes back
  exactly. Anything else is certified to ``dps`` digits, with the working precision raised
  where it cancels, or :class:`~heundisk.errors.PrecisionLossError` names the digits asked for.

One ``dps`` goes down to the method and comes back once; only a tilt whose ball is too wide is
evaluated again, with the missing digits added. The results are the types of
:mod:`heundisk.solving.table`.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import overload

import flint
import mpmath

from ..core.balls import (
    arb_from_mpf,
    arb_to_mpf,
    certifies,
    digits_of,
    flint_context,
)
from ..core.numbers import check_dps, documented_dps
from ..errors import ParameterError, PrecisionLossError
from ..methods import BALL_METHODS, REGISTRY, Method, MethodName, Start
from ..methods import get as get_method
from ..methods.base import UnresolvedValue
from ..parameters import Disk
from ..state import InitialState, relation, state_coefficients
from ..tilt import (
    TiltAt,
    as_tilts,
    half_pi_down,
    half_pi_radius,
    reflect,
    tilt_at,
    tilts_at,
)
from ..units import Units, check_units
from .enclosure import heun_matrix, reflection, shift, shift_matrix, state_matrix
from .table import Float64Table, Table, make_table

__all__ = [
    "GUARD_DIGITS",
    "METHODS",
    "SOLUTIONS",
    "Float64Table",
    "InitialState",
    "Table",
    "solve",
]

#: The methods that compute in balls, at any ``dps`` (the float64 method is ``dps=None``'s).
METHODS = BALL_METHODS
SOLUTIONS = ("regular", "log")
GUARD_DIGITS = 10
_ATTEMPTS = 5
_EXTRA_CAP = 400  # digits beyond 2·dps; what still cancels there is refused, not zeroed


# ---------------------------------------------------------------------------------------------
# the front end


@dataclass
class _Values:
    b: flint.arb
    db: flint.arb
    v0: flint.arb


def _evaluate(
    m: Method, disk: Disk, tilts: list[TiltAt], solution, state: TiltAt | None, work: int
) -> list[_Values]:
    """Balls of b, db/dθ, v0 at `tilts`, by method `m` at `work` digits."""
    rel = relation(disk)
    exact_at = []  # the user's own state at θ0: returned exactly
    if state is not None:
        b0, v00 = (arb_from_mpf(x) for x in (solution.b0, solution.v0))
        db0 = rel.db_from_v0(state, b0, v00)
        # the same exact tilt rounds to the same θ̃: compare the exact forms only then
        exact_at = [
            t.value == state.value and state.form is not None and t.form == state.form
            for t in tilts
        ]
    todo = [i for i in range(len(tilts)) if not (exact_at and exact_at[i])]
    out: list[_Values | None] = [None] * len(tilts)
    for i in range(len(tilts)):
        if exact_at and exact_at[i]:
            out[i] = _Values(b0, db0, v00)
    if state is not None and solution.b0 == 0 and solution.v0 == 0:
        zero = flint.arb(0)
        return [_Values(zero, zero, zero) for _ in tilts]  # the trivial solution, exactly
    if not todo:
        return out  # type: ignore[return-value]
    pts = [tilts[i] for i in todo]
    if m.integrates_state:
        values = _state_values(m, disk, pts, solution, state, work)
    else:
        values = _basis_values(m, disk, pts, solution, state, work)
    spins = None if m.integrates_state else rel.v0_all(pts, values)
    for j, (i, (b, v)) in enumerate(zip(todo, values, strict=True)):
        if spins is None:
            db, v0 = rel.db_from_v0(tilts[i], b, v), v
        else:
            db, v0 = v, spins[j]
        if b == 0 and db == 0:
            v0 = flint.arb(0)  # the trivial solution
        out[i] = _Values(b, db, v0)
    return out  # type: ignore[return-value]


def _projection(disk: Disk, solution: InitialState, state: TiltAt, phi: tuple) -> tuple:
    """(p, q) with b = p b1 + q b2 through the state, from the basis `phi` at θ0."""
    b0, v0 = arb_from_mpf(solution.b0), arb_from_mpf(solution.v0)
    return state_coefficients(disk, state, b0, v0, phi)


def _combined_values(m, disk, pts, solution, state, work) -> list[tuple] | None:
    """(b, b') at tilt balls by the method's own sum of p b1 + q b2, or None if it has none."""
    if state is None:
        p, q = (1, 0) if solution == "regular" else (0, 1)
    else:
        v = m.basis(disk, [state.point_ball()], work)[0]
        p, q = _projection(disk, solution, state, (v.b1, v.db1, v.b2, v.db2))
    return m.combination(disk, [t.point_ball() for t in pts], p, q, work)


def _basis_values(m, disk, pts, solution, state, work) -> list[tuple]:
    """(b, b') of the solution at each tilt, from the method's basis."""
    halfway = any(t.reflected for t in pts) or (state is not None and state.reflected)
    balls = m.encloses_tilts
    if balls and not halfway:
        # the method takes the tilts as balls and sums the solution itself: no Picard step,
        # one series per tilt
        combined = _combined_values(m, disk, pts, solution, state, work)
        if combined is not None:
            return combined
    need = [*pts, *([state] if state is not None else [])]
    points: list = [t.point_ball() if balls else t.point for t in need]
    if halfway:
        points.append(flint.arb.pi() / 2 if balls else half_pi_down(work))
    # b1 alone for the regular solution, b2 alone for the log one (a state or the reflection
    # through pi/2 needs both): b2 costs the hypergeometric method several times b1
    pairs = (True, True)
    if state is None and not halfway:
        pairs = (solution == "regular", solution != "regular")
    if m.partial_basis:
        basis = m.basis(disk, points, work, need=pairs)
    else:
        basis = m.basis(disk, points, work)
    matrix = heun_matrix(disk)
    zero = flint.arb(0)

    def at(k: int, tilt: TiltAt | None) -> tuple:
        v = basis[k]
        if balls:  # the method's balls hold the whole tilt ball already
            z = (zero, zero)
            one = (v.b1, v.db1) if pairs[0] else z
            two = (v.b2, v.db2) if pairs[1] else z
            return one[0], one[1], two[0], two[1]
        r = tilt.radius if tilt is not None else half_pi_radius(points[k], work)
        A = shift_matrix(matrix, points[k], r)  # one matrix for both basis functions
        # a pair not asked for stands as exact zeros: its coefficient (p or q) is exactly 0
        one = shift((v.b1, v.db1), A, r) if pairs[0] else (zero, zero)
        two = shift((v.b2, v.db2), A, r) if pairs[1] else (zero, zero)
        return one[0], one[1], two[0], two[1]

    if halfway:
        h = at(len(points) - 1, None)
        C = reflection(h)
    phi = []
    for k, t in enumerate(need):
        b1, db1, b2, db2 = at(k, t)
        if t.reflected:
            # b_j(θ) = Σ_i b_i(π − θ) C_ij, b_j'(θ) = −Σ_i b_i'(π − θ) C_ij
            b1, b2, db1, db2 = (
                b1 * C[0][0] + b2 * C[1][0],
                b1 * C[0][1] + b2 * C[1][1],
                -(db1 * C[0][0] + db2 * C[1][0]),
                -(db1 * C[0][1] + db2 * C[1][1]),
            )
        phi.append((b1, db1, b2, db2))
    if state is None:
        p, q = (1, 0) if solution == "regular" else (0, 1)
        return [(p * b1 + q * b2, p * db1 + q * db2) for b1, db1, b2, db2 in phi]
    p, q = _projection(disk, solution, state, phi[-1])
    return [(p * b1 + q * b2, p * db1 + q * db2) for b1, db1, b2, db2 in phi[:-1]]


def _state_values(m, disk, pts, solution, state, work) -> list[tuple]:
    """(b, v0) at each tilt by a state method, through π/2 by reflection for a planar disk."""
    crossing = any(t.reflected != (state is not None and state.reflected) for t in pts)
    if state is None:
        lowest = min(t.point for t in pts)
        start = m.start(disk, solution, work + 10 if crossing else work, lowest)
        start_reflected = False
    else:
        start_reflected = state.reflected
        # reflected: π − θ0 exactly (its rounding state.point would start the integration off
        # the state by up to 10^-work, outside every ball)
        theta0 = reflect(state.form, "theta0") if start_reflected else solution.theta0
        v = -solution.v0 if start_reflected else solution.v0
        start = Start(theta0, solution.b0, v)
    matrix = state_matrix(disk)
    same = [k for k, t in enumerate(pts) if t.reflected == start_reflected]
    other = [k for k, t in enumerate(pts) if t.reflected != start_reflected]
    half = half_pi_down(work + 10)  # where the legs meet, 10 digits finer than the rest
    out: list[tuple | None] = [None] * len(pts)

    balls = m.encloses_tilts

    def run(start: Start, ks: list[int], flip: bool, extra: list[mpmath.mpf]) -> list:
        points: list = (
            [pts[k].point_ball() for k in ks] + [flint.arb.pi() / 2 for _ in extra]
            if balls
            else [pts[k].point for k in ks] + extra
        )
        # the leg that ends at π/2 starts the other: it carries 10 more digits
        vals = m.integrate(disk, points, start, work + 10 if extra else work)
        res = []
        for j, v in enumerate(vals):
            if balls:  # the method's balls hold the whole tilt ball: no Picard step
                b, v0 = v.b, v.v0
            else:
                r = pts[ks[j]].radius if j < len(ks) else half_pi_radius(points[j], work + 10)
                b, v0 = shift((v.b, v.v0), shift_matrix(matrix, points[j], r), r)
            res.append((b, -v0 if flip else v0))
        return res

    first = run(start, same, start_reflected, [half] if other else [])
    for k, val in zip(same, first, strict=False):
        out[k] = val
    if other:
        bh, vh = first[-1]  # at π/2, in θ's own orientation
        # the other side sees the reflected state (b, −v0) at π/2
        vh_other = vh if start_reflected else -vh
        with mpmath.workdps(work + 20):
            bh0, vh0 = arb_to_mpf(bh), arb_to_mpf(vh_other)
        start2 = Start("pi/2", bh0, vh0, _digits_for(bh, vh))
        for k, val in zip(other, run(start2, other, not start_reflected, []), strict=True):
            out[k] = val
    return out  # type: ignore[return-value]


def _digits_for(*balls) -> int:
    digits = min(digits_of(z) for z in balls)
    if not digits > 3:
        raise UnresolvedValue("the state at pi/2 is not resolved")
    return int(min(digits, 10**6)) - 1


@overload
def solve(
    disk: Disk,
    thetas: object,
    *,
    solution: str | InitialState = ...,
    method: MethodName = ...,
    dps: int = ...,
    units: Units | None = ...,
) -> Table: ...


@overload
def solve(
    disk: Disk,
    thetas: object,
    *,
    solution: str | InitialState = ...,
    method: MethodName = ...,
    dps: None,
    units: Units | None = ...,
) -> Float64Table: ...


@overload
def solve(
    disk: Disk,
    thetas: object,
    *,
    solution: str | InitialState = ...,
    method: MethodName = ...,
    dps: int | None,
) -> Table | Float64Table: ...


@documented_dps
def solve(
    disk: Disk,
    thetas: object,
    *,
    solution: str | InitialState = "regular",
    method: MethodName = "heun",
    dps: int | None = 16,
    units: Units | None = None,
) -> Table | Float64Table:
    """Evaluate a solution of Eq. (21) and its rolling rate v0 on a grid of tilts.

    Parameters
    ----------
    disk : Disk
        The disk.
    thetas : tilt or iterable of tilts
        Tilts in (0, π/2] for a thick disk (e > 0), in (0, π) for a planar one (e = 0): a
        scalar or any iterable (list, generator, numpy 0-d or 1-d array) of str, int, Fraction,
        float, numpy float or mpmath.mpf; see :func:`heundisk.tilt.as_tilts`. Strings may
        use ``pi`` and a unit (``"30deg"``) and are exact decimals; a float is its exact binary
        value (``0.1`` is not 1/10).
    solution : {"regular", "log"} or InitialState
        b1, b2 (normalised as in :mod:`heundisk.frobenius`), or the particular solution through a
        physical state.
    method : {"heun", "hypergeometric", "ode", "float64"}
        One of :data:`METHODS` (with ``dps=None``, ``"heun"``, whose float64 method is
        ``"float64"``, or ``"float64"`` itself); typed as
        :data:`heundisk.methods.MethodName`, so a type checker refuses a misspelt name.
    dps : int or None
        Significant digits wanted in every value; None for the float64 path (numpy arrays,
        :mod:`heundisk.methods.float64`).
    units : Units, optional
        The units of the state's rates b0, v0 and of the values (default dimensionless). A
        particular solution's b, db/dθ and v0 are rates: in SI, rad/s in and out (the system in
        θ is linear, homogeneous and free of g, so no factor is applied). The basis solutions
        b1, b2 are dimensionless in every system. ``table.unit(column)`` names each unit.

    Returns
    -------
    Table or Float64Table
        With ``guarantee`` the method's and ``errors`` the radii of the balls; a
        :class:`~heundisk.solving.table.Float64Table` of numpy arrays when ``dps`` is None
        (the type hints say so: ``typing.overload`` on ``dps``). Both follow the result
        protocol of :mod:`heundisk.results` (``len``, named columns, ``to_numpy``,
        ``to_pandas``).

    Raises
    ------
    ParameterError
        On an unknown method or solution, or a tilt outside the domain.
    PrecisionLossError
        If a value cannot be certified to `dps` digits even at raised working precision. The
        table is refused as a whole, and the message names the tilts that failed, and only
        those (the others are computed first, to tell them apart).

    Examples
    --------
    >>> t = solve(Disk.euler_toy(), ["pi/4"], dps=20)
    >>> t.rows()[0][0]
    '0.78539816339744830962'

    A planar disk passes through the upright: b1 of the thin disk at θ = 2.5 by two methods.

    >>> a = solve(Disk.thin(), ["2.5"], dps=20).b[0]
    >>> b = solve(Disk.thin(), ["2.5"], method="hypergeometric", dps=20).b[0]
    >>> abs(a - b) < abs(a) * 1e-19
    True

    In SI a state's rates are in rad/s, and so are b and v0 (a basis table is dimensionless):

    >>> from heundisk.units import Units
    >>> state = InitialState("85deg", b0="-2.5", v0="30")  # rad/s
    >>> t = solve(Disk.euler_toy(), ["30deg"], solution=state, units=Units.si("0.0381"), dps=12)
    >>> t.rows()[0][1], t.unit("b")
    ('-227.217199683', 'rad/s')
    """
    units = check_units(units)
    if dps is None:  # the float64 path: numpy arrays (heundisk.methods.float64)
        return _solve_float64(disk, thetas, solution, method, units)
    thetas = as_tilts(thetas)
    check_dps(dps)
    m = get_method(method)
    if m.precision != "balls":
        raise ParameterError(
            "method", repr(method), "one of " + ", ".join(METHODS) + " with dps an integer"
        )
    if not isinstance(solution, InitialState) and solution not in SOLUTIONS:
        raise ParameterError("solution", repr(solution), "'regular', 'log' or an InitialState")
    thetas = list(thetas)
    planar = disk.e == 0
    _check_domain(m, disk, thetas, solution)
    need = dps + 2  # digits each ball must certify before its midpoint is rounded to dps
    cap = 2 * dps + _EXTRA_CAP
    guard = [GUARD_DIGITS] * len(thetas)
    done: list[tuple | None] = [None] * len(thetas)
    last: Exception | None = None
    refused: list[int] = []  # tilts at which the method itself gave up

    def attempt(todo: list[int], work: int) -> tuple[list[TiltAt], list[_Values]]:
        with mpmath.workdps(work), flint_context(work + 10):
            tilts = tilts_at([thetas[i] for i in todo], work, planar)
            state = (
                tilt_at(solution.theta0, work, planar, "theta0")
                if isinstance(solution, InitialState)
                else None
            )
            return tilts, _evaluate(m, disk, tilts, solution, state, work)

    for _attempt in range(_ATTEMPTS):
        todo = [i for i in range(len(thetas)) if done[i] is None and i not in refused]
        if not todo:
            break
        work = max(guard[i] for i in todo) + dps
        try:
            tilts, values = attempt(todo, work)
        except UnresolvedValue as exc:
            # a value the method could not resolve at this precision (an exact 0 returned,
            # a tilt's rounding not enclosed): more digits
            last = exc
            for i in todo:
                guard[i] = min(cap, 2 * guard[i] + need)
            continue
        except PrecisionLossError:
            # the method raised its own precision and gave up. A method evaluates a batch of
            # tilts at once: the tilts are taken one by one to find those it cannot certify,
            # and only those are refused (the others go on)
            if len(todo) == 1:
                refused.append(todo[0])
                continue
            tilts, values, kept = [], [], []
            for i in todo:
                try:
                    (t,), (v,) = attempt([i], work)
                except UnresolvedValue as exc:
                    last = exc
                    guard[i] = min(cap, 2 * guard[i] + need)
                    continue
                except PrecisionLossError:
                    refused.append(i)
                    continue
                tilts.append(t)
                values.append(v)
                kept.append(i)
            todo = kept
        for i, t, v in zip(todo, tilts, values, strict=True):
            balls = (v.b, v.db, v.v0)
            # the usual case first: every ball holds `need` digits (an exact ball, 0 included,
            # reports the largest accuracy; a ball that holds 0 a negative one)
            if certifies(v.b, need) and certifies(v.db, need) and certifies(v.v0, need):
                done[i] = (t.value, balls, work)
                continue
            digits = min(digits_of(z) for z in balls)
            if digits >= need:
                done[i] = (t.value, balls, work)
            elif guard[i] >= cap:
                last = None
                guard[i] = cap + 1
            else:
                missing = need - digits if digits > 0 else guard[i] + need
                guard[i] = min(cap, guard[i] + math.ceil(missing) + GUARD_DIGITS)
        if any(g > cap for g in guard):
            break
    if refused:
        raise PrecisionLossError(
            f"the {method} method could not certify {dps} digits at {_where(thetas, refused)}"
        )
    failed = [i for i in range(len(thetas)) if done[i] is None]
    if failed:
        reason = (
            "a value cancels beyond the working precision (is it 0 there?)"
            if last is None
            else "the method could not resolve it"
        )
        raise PrecisionLossError(
            f"could not certify {dps} digits of b, db/dtheta and v0 at {_where(thetas, failed)} "
            f"with the {method} method: {reason}"
        ) from None
    return make_table(disk, solution, m, dps, done, units)


def _where(thetas: list, failed: list[int]) -> str:
    """The failing tilts of a table, as the user gave them (the first three, and how many)."""
    failed = sorted(failed)
    shown = ", ".join(str(thetas[i]) for i in failed[:3])
    more = f" and {len(failed) - 3} more" if len(failed) > 3 else ""
    tilt = "theta" if len(failed) == 1 else f"{len(failed)} of {len(thetas)} tilts, theta"
    return f"{tilt} = {shown}{more}"


def _solve_float64(
    disk: Disk, thetas: object, solution, method: MethodName, units: Units
) -> Float64Table:
    """``solve(..., dps=None)``: the method's float64 evaluation (its ``float64_method``)."""
    m = get_method(method)
    if m.precision != "float64":
        if m.float64_method is None:
            names = [n for n, c in REGISTRY.items() if c.float64_method or c.precision == "float64"]
            allowed = " or ".join(repr(n) for n in names if n in METHODS)
            raise ParameterError("method", repr(method), f"{allowed} with dps=None (float64)")
        m = get_method(m.float64_method)
    th, b, db, v0 = m.float64(disk, thetas, solution)
    return Float64Table(
        disk, solution, th, b, db, v0, method=method, guarantee=m.guarantee, units=units
    )


def _check_domain(m: Method, disk: Disk, thetas: list, solution) -> None:
    """Refuse, before any work, a tilt outside the method's domain (``Method.domain()``)."""
    items = [(t, "theta") for t in thetas]
    if isinstance(solution, InitialState):
        items.append((solution.theta0, "theta0"))
    m.domain(disk).check(items, disk.e == 0, m.name)
