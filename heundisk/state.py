r"""The state of the disk, and the linear relations (17)–(18) between b, b' and v0: one home.

* :class:`InitialState` — the one public state: tilt θ0, precession rate b0 = φ̇, rolling rate
  v0 = ψ̇ and, for a motion in time, the tilt rate θ̇0 (keyword-only, optional: :func:`heundisk.solve`
  ignores it, :class:`heundisk.motion.Motion` requires it).
* :func:`relation` — the exact coefficients of the system in θ, (17)–(18) solved for
  (b', v0') and for v0, and of Eq. (21), read from the generated derivation
  (:func:`heundisk.equations._numeric.theta_coefficients_q`, written by
  :mod:`heundisk.equations.codegen` from the sympy derivation; no hand copy). Each coefficient is
  a combination of the functions (1/sin θ, 1, cot θ, cos θ, sin θ) of θ with exact rational
  weights in α, β, e, so a weight that vanishes (the b-coefficient of v0 for a planar disk) is an
  exact 0, never a rounding.
* :func:`wronskian_projection` — the coefficients (p, q) of b = p y1 + q y2 from (b, b') and a
  basis pair at one tilt, by the Wronskian; for balls, mpf or any field.
* :func:`state_coefficients` — (p, q) of a state on the basis (b1, b2), in balls.

Examples
--------
>>> from heundisk import Disk
>>> rel = relation(Disk.thin())
>>> rel.terms("v0_b"), rel.terms("v0_db")  # the thin disk: v0 = sin θ · b' / 2
((), ((4, Fraction(1, 2)),))
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass
from fractions import Fraction
from functools import lru_cache
from typing import Any

import flint
import mpmath

from .core.balls import arb_from_fraction, mpf_from_fraction
from .core.numbers import to_fraction
from .parameters import Disk
from .tilt import parse_theta

__all__ = [
    "TRIG_BASIS",
    "InitialState",
    "Relation",
    "combine",
    "needs_csc",
    "relation",
    "state_coefficients",
    "trig_functions",
    "wronskian_projection",
]

#: The functions of θ every coefficient of the system in θ combines, in the order of the tuples
#: of :attr:`Relation.exact` (the same as :data:`heundisk.equations.codegen.TRIG_BASIS`).
TRIG_BASIS = ("csc", "one", "cot", "cos", "sin")
_CSC, _ONE, _COT, _COS, _SIN = range(5)


@dataclass(frozen=True, init=False)
class InitialState:
    """A disk's state at one instant: tilt θ0, precession rate b0 = φ̇, rolling rate v0 = ψ̇.

    Rates are in units of sqrt(g/r) (the equation for b(θ) is homogeneous, so any unit works
    for b0 and v0 alike). Values are kept exactly; strings such as ``"pi/3"`` are allowed for θ0,
    which lies in (0, π/2] for a thick disk and in (0, π) for a planar one (checked by
    :func:`heundisk.solve`, which knows the disk). ``theta_dot0``, the tilt rate θ̇0, is
    keyword-only and optional: :func:`heundisk.solve` does not use it (b(θ) and v0(θ) do not
    depend on it), a motion in time needs it.

    Examples
    --------
    >>> InitialState("pi/4", "0.5", "-1.2").b0
    Fraction(1, 2)
    >>> InitialState(theta0="1.2", b0="0.8", v0=-2, theta_dot0="-0.3").theta_dot0
    Fraction(-3, 10)
    """

    theta0: object
    b0: Fraction
    v0: Fraction
    theta_dot0: Fraction | None

    def __init__(self, theta0: object, b0: object, v0: object, *, theta_dot0: object | None = None):
        parse_theta(theta0, 20, "theta0", planar=True)  # the widest domain; the disk's in solve
        object.__setattr__(self, "theta0", theta0)
        object.__setattr__(self, "b0", to_fraction(b0, "b0"))
        object.__setattr__(self, "v0", to_fraction(v0, "v0"))
        rate = None if theta_dot0 is None else to_fraction(theta_dot0, "theta_dot0")
        object.__setattr__(self, "theta_dot0", rate)

    def describe(self) -> dict[str, str]:
        """The state as strings, for provenance blocks (``theta_dot0`` only when given)."""
        out = {"theta0": str(self.theta0)}
        if self.theta_dot0 is not None:
            out["theta_dot0"] = str(self.theta_dot0)
        out.update(b0=str(self.b0), v0=str(self.v0))
        return out


# ---------------------------------------------------------------------------------------------
# the relations (17)–(18) and (21), exact coefficients from the generated derivation


class Relation:
    r"""The exact coefficients of the system in θ of one disk, and its evaluation.

    ``exact[key]`` is a 5-tuple of Fractions, the weights of :data:`TRIG_BASIS`; the keys are
    ``db_b``, ``db_v0`` (:math:`b' = A_{11} b + A_{12} v_0`, (17)–(18) solved), ``dv0_b``,
    ``dv0_v0`` (:math:`v_0' = A_{21} b + A_{22} v_0`), ``v0_b``, ``v0_db`` (the same relation
    solved for v0: :math:`v_0 = K_b b + K_{b'} b'`) and ``ddb_b``, ``ddb_db`` (Eq. (21):
    :math:`b'' = (\gamma + \delta\cot\theta) b - 3\cot\theta\, b'`).

    The evaluations take flint balls at flint's current precision (the coefficient balls are
    formed once per precision), or mpmath numbers at mpmath's (``*_mp``).
    """

    def __init__(self, alpha: Fraction, beta: Fraction, e: Fraction):
        from .equations._numeric import theta_coefficients_q

        raw = theta_coefficients_q(Fraction(alpha), Fraction(beta), Fraction(e))
        self.exact: dict[str, tuple[Fraction, ...]] = {
            key: tuple(Fraction(x) for x in row) for key, row in raw.items()
        }
        self._balls: dict[int, dict[str, tuple]] = {}

    def terms(self, key: str) -> tuple[tuple[int, Fraction], ...]:
        """The nonzero weights of `key` as (index in :data:`TRIG_BASIS`, weight)."""
        return tuple((i, c) for i, c in enumerate(self.exact[key]) if c)

    def balls(self) -> dict[str, tuple]:
        """The nonzero weights as balls at flint's current precision (formed once per precision)."""
        prec = flint.ctx.prec
        got = self._balls.get(prec)
        if got is None:
            got = {
                key: tuple((i, arb_from_fraction(c, prec)) for i, c in self.terms(key))
                for key in self.exact
            }
            self._balls[prec] = got
        return got

    # -- balls

    def v0_all(self, thetas: Sequence[Any], values: Sequence[tuple]) -> list:
        """v0 of (17) at every tilt ball from (b, db/dθ) there."""
        c = self.balls()
        kb, kd = c["v0_b"], c["v0_db"]
        csc = needs_csc(kb, kd)
        out = []
        for th, (b, db) in zip(thetas, values, strict=True):
            f = trig_functions(th, csc)
            out.append(combine(kb, f) * b + combine(kd, f) * db)
        return out

    def db_from_v0(self, th: Any, b: Any, v0: Any) -> Any:
        """db/dθ of (17)–(18) at a tilt ball from (b, v0) there."""
        c = self.balls()
        f = trig_functions(th, True)
        return combine(c["db_b"], f) * b + combine(c["db_v0"], f) * v0

    # -- mpmath numbers, at the caller's precision

    def db_from_v0_mp(self, th: mpmath.mpf, b: mpmath.mpf, v0: mpmath.mpf) -> mpmath.mpf:
        """db/dθ of (17)–(18) from (θ, b, v0) in mpmath numbers, at the current precision."""
        s, co = mpmath.sin(th), mpmath.cos(th)
        f = (1 / s, 1, co / s, co, s)

        def form(key: str) -> mpmath.mpf:
            terms = self.terms(key)
            return mpmath.fsum(mpf_from_fraction(c) * f[i] for i, c in terms)

        return form("db_b") * b + form("db_v0") * v0


def needs_csc(*forms: tuple) -> bool:
    """True if a form of :meth:`Relation.balls` has a 1/sin θ or cot θ term."""
    return any(i in (_CSC, _COT) for form in forms for i, _ in form)


def trig_functions(th: Any, csc: bool) -> tuple:
    """(1/sin θ, 1, cot θ, cos θ, sin θ) of a ball (the first and third only if `csc`).

    `th` is an arb ball or anything with ``sin_cos()`` (:class:`heundisk.tilt.TiltAt`, which
    takes them from π − θ next to π).
    """
    s, co = th.sin_cos()
    if not csc:
        return (None, 1, None, co, s)
    inv = 1 / s
    return (inv, 1, co * inv, co, s)


def combine(terms: tuple, f: tuple) -> Any:
    """Σ weight·f[index] over the nonzero weights (an exact 0 if there are none)."""
    out = None
    for i, c in terms:
        t = c if i == _ONE else c * f[i]
        out = t if out is None else out + t
    return flint.arb(0) if out is None else out


@lru_cache(maxsize=64)
def _relation(alpha: Fraction, beta: Fraction, e: Fraction) -> Relation:
    return Relation(alpha, beta, e)


def relation(disk: Disk) -> Relation:
    """The exact coefficients of (17)–(18) and (21) of `disk` (formed once per disk).

    Examples
    --------
    >>> from heundisk import Disk
    >>> toy = Disk.euler_toy()
    >>> relation(toy).exact["ddb_b"][1] == toy.gamma  # (21): b'' = (γ + δ cot θ) b - 3 cot θ b'
    True
    """
    return _relation(Fraction(disk.alpha), Fraction(disk.beta), Fraction(disk.e))


# ---------------------------------------------------------------------------------------------
# the Wronskian projection


def wronskian_projection(b: Any, db: Any, y1: Any, dy1: Any, y2: Any, dy2: Any) -> tuple[Any, Any]:
    r"""(p, q) with b = p y1 + q y2, from (b, b') and the pair (y1, y1'), (y2, y2') at one tilt.

    By Cramer's rule on :math:`p y_1 + q y_2 = b`, :math:`p y_1' + q y_2' = b'`, with the
    Wronskian :math:`W = y_1 y_2' - y_2 y_1'` (never 0 for an independent pair of solutions
    of (21)). Works on flint balls, mpmath numbers, Fractions alike.

    Examples
    --------
    >>> wronskian_projection(Fraction(5), Fraction(7), 1, 0, 1, 1)  # 5 = p + q, 7 = q
    (Fraction(-2, 1), Fraction(7, 1))
    """
    det = y1 * dy2 - y2 * dy1
    return (b * dy2 - y2 * db) / det, (y1 * db - b * dy1) / det


def state_coefficients(
    disk: Disk, theta: Any, b0: flint.arb, v0: flint.arb, basis: tuple
) -> tuple[flint.arb, flint.arb]:
    """(p, q) in balls with b = p b1 + q b2 through the state (θ0, b0, v0).

    ``basis`` is (b1, b1', b2, b2') at the tilt `theta` of θ0 (an arb ball, or anything with
    ``sin_cos()``, such as a :class:`heundisk.tilt.TiltAt`); db/dθ at θ0 comes from
    (17)–(18), then :func:`wronskian_projection`.

    Examples
    --------
    >>> from heundisk import Disk
    >>> th = flint.arb(1)
    >>> p, q = state_coefficients(Disk.thin(), th, flint.arb(2), flint.arb(0), (1, 0, 0, 1))
    >>> p.contains(2), q.contains(0)
    (True, True)
    """
    db0 = relation(disk).db_from_v0(theta, b0, v0)
    y1, dy1, y2, dy2 = basis
    return wronskian_projection(b0, db0, y1, dy1, y2, dy2)
