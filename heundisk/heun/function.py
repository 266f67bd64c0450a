r"""The general (local) Heun function Hℓ(a, q; α, β, γ, δ; z), certified, at any precision.

The public entry point :func:`heung`. Hℓ is the solution of Heun's equation (DLMF 31.2.1)
analytic at z = 0 with Hℓ(0) = 1 (DLMF 31.3.1), γ ∉ {0, −1, −2, …}. Its Maclaurin series
converges in |z| < min(1, |a|); beyond, it is continued along the segment [0, z]: the
*principal branch*, analytic in the plane cut along the rays from 1 and from a away from 0,
:math:`\{t : t \ge 1\}` and :math:`\{t a : t \ge 1\}` (the convention of Mathematica's and
Maple's HeunG). On a cut the value is refused; just off it, the side is the side of z
(``1.5 + 1e-12j`` is the upper edge of the cut from 1).

**Guarantee.** Every number is computed in ball arithmetic (python-flint ``acb``): the
Maclaurin series with the proven tail of :mod:`heundisk.heun.series`, every continuation step
with the proven tail of :mod:`heundisk.heun.continuation`, the rounding accounted by the balls.
A value is returned only when its ball determines it to the requested ``dps`` significant
digits — relative to the largest of its real and imaginary parts, as flint's
``rel_accuracy_bits`` measures it — and it is the ball's midpoint rounded once to ``dps``
digits; otherwise the precision is raised (up to about 8 times) and
:class:`~heundisk.errors.PrecisionLossError` is raised if it still cannot be certified (a value
at a zero of Hℓ, for instance, has no relative digits).
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from fractions import Fraction
from typing import Any

import mpmath
from flint import acb

from ..core.balls import bits_for, working_precision
from ..core.numbers import check_dps
from ..errors import ParameterError, PrecisionLossError
from .continuation import Continuation, meets_cut, on_segment, plan_leg
from .equation import Exact, HeunEquation, exact_complex, shown

__all__ = ["heung", "heung_path"]

_GUARD = 24
_RETRIES = 5


def _certified(v: acb, dps: int, real: bool) -> bool:
    need = math.ceil(dps * math.log2(10)) + 1
    if not v.is_finite():
        return False
    if real:
        x = v.real
        return x.rad() == 0 or (not x.contains(0) and x.rel_accuracy_bits() >= need)
    if v.real.rad() == 0 and v.imag.rad() == 0:
        return True
    if v.real.contains(0) and v.imag.contains(0):
        return False
    return v.rel_accuracy_bits() >= need


def _to_mp(v: acb, dps: int, real: bool) -> mpmath.mpf | mpmath.mpc:
    from ..core.balls import mpf_from_arb

    re = mpf_from_arb(v.real, dps)
    if real:
        return re
    return mpmath.mpc(re, mpf_from_arb(v.imag, dps))


def _targets(z: Any) -> tuple[list[object], str]:
    """The z values and the shape to return ('scalar', 'list' or 'array')."""
    if getattr(z, "ndim", None) is not None and not isinstance(z, mpmath.mpf | mpmath.mpc):
        if z.ndim == 0:
            return [z[()]], "scalar"
        if z.ndim != 1:
            raise ParameterError("z", f"an array of shape {z.shape}", "a number or a 1-d array")
        return list(z), "array"
    if isinstance(z, str | int | float | complex | Fraction | mpmath.mpf | mpmath.mpc):
        return [z], "scalar"
    if isinstance(z, Sequence):
        return list(z), "list"
    return [z], "scalar"


def _evaluate(
    eq: HeunEquation,
    zs: list[Exact],
    derivative: int,
    dps: int,
    path: list[Exact] | None = None,
) -> list[mpmath.mpf | mpmath.mpc]:
    bits = bits_for(dps) + _GUARD
    # a real function at a real point (on the real segment, away from the cuts) is real; so
    # is its continuation along a path of real points (legs on the real axis, none through
    # 1 or a: plan_leg refuses those, and detours only around points off the leg's line)
    on_axis = path is None or all(p.is_real for p in path)
    real = [eq.is_real and on_axis and z.is_real for z in zs]
    out: list[Any] = [None] * len(zs)
    todo = list(range(len(zs)))
    need = math.ceil(dps * math.log2(10)) + 1
    for _attempt in range(_RETRIES):
        short = 0  # the largest shortfall of accurate bits among the uncertified values
        with working_precision(bits + 16):
            cont = Continuation(eq, bits)
            for i in list(todo):
                if path is not None:
                    y = cont.from_origin(path, principal=False)
                else:
                    y = cont.principal(zs[i])
                v = y[derivative]
                if real[i] and not v.imag.contains(0):  # cannot happen; never drop a part
                    raise PrecisionLossError(f"Hl at z = {zs[i]} is not real as expected")
                if _certified(v, dps, real[i]):
                    with mpmath.workdps(dps):
                        out[i] = _to_mp(v, dps, real[i])
                    todo.remove(i)
                else:
                    got = (v.real if real[i] else v).rel_accuracy_bits()
                    short = max(short, need - got if v.is_finite() and got > -bits else 0)
        if not todo:
            return out
        # the loss grows with the precision: raise it in proportion; far out (|z| = 1e60) the
        # loss is a fixed number of bits, about log2|z|: add the measured shortfall too
        bits = max(int(bits * 1.6) + 64, bits + int(1.25 * short) + 32)
    z = zs[todo[0]]
    raise PrecisionLossError(
        f"Hl{'`' if derivative else ''} at z = {z} could not be certified to {dps} digits "
        f"(working precision up to {bits} bits)"
    )


def heung(
    a: object,
    q: object,
    alpha: object,
    beta: object,
    gamma: object,
    delta: object,
    z: object,
    derivative: int = 0,
    *,
    dps: int = 15,
) -> Any:
    r"""The general Heun function Hℓ(a, q; α, β, γ, δ; z) (DLMF 31.3.1), principal branch.

    Parameters
    ----------
    a, q, alpha, beta, gamma, delta : number or str
        Heun's parameters (DLMF 31.2.1; ε = α + β + 1 − γ − δ), real or complex: int,
        Fraction, float, complex, mpmath number, numpy number, or an exact string (``"0.3"``,
        ``"1/3"``, ``"0.5+0.2j"``). a ∉ {0, 1}; γ ∉ {0, −1, −2, …}.
    z : number, str, sequence or numpy array
        Where to evaluate; not on a cut :math:`\{t, t a : t \ge 1\}`. A sequence gives a
        list, a 1-d array an object array, sharing the continuation between the points.
    derivative : {0, 1}
        0 for Hℓ, 1 for dHℓ/dz.
    dps : int
        Significant decimal digits, all proven (module docstring of
        :mod:`heundisk.heun.function`).

    Returns
    -------
    mpmath.mpf or mpmath.mpc (or a list / array of them)
        A real mpf when every parameter and z are real (then Hℓ is real), else an mpc.

    Raises
    ------
    ParameterError
        Bad input, one line naming the parameter and the allowed range.
    PrecisionLossError
        If the requested digits cannot be certified.

    Examples
    --------
    DLMF 31.7.1's reduction to 2F1 (a = 2, q = αβ, δ = α + β − 2γ + 1) at z = 1/2:

    >>> v = heung(2, "3/4", "1/2", "3/2", "1/3", "7/3", "0.5", dps=30)
    >>> with mpmath.workdps(40):
    ...     ref = mpmath.hyp2f1("1/4", "3/4", mpmath.mpf(1) / 3, mpmath.mpf(3) / 4)
    ...     abs(v - ref) < 1e-29 * abs(ref)
    True
    >>> heung(2, 1, 1, 1, 1, 1, "1.5")
    Traceback (most recent call last):
    ...
    heundisk.errors.ParameterError: z must satisfy a point off the cuts [1,inf), a*[1,inf), got 1.5
    >>> heung(2, 1, 1, 1, 1, 1, "1.5+1e-12j") != heung(2, 1, 1, 1, 1, 1, "1.5-1e-12j")
    True
    """
    dps = check_dps(dps)
    if isinstance(derivative, bool) or derivative not in (0, 1):
        raise ParameterError("derivative", repr(derivative), "0 or 1")
    eq = HeunEquation.read(a, q, alpha, beta, gamma, delta)
    items, shape = _targets(z)
    zs = []
    for i, v in enumerate(items):
        name = "z" if shape == "scalar" else f"z[{i}]"
        x = exact_complex(v, name)
        if eq.on_cut(x):
            raise ParameterError(name, shown(v, x), "a point off the cuts [1,inf), a*[1,inf)")
        zs.append(x)
    out = _evaluate(eq, zs, derivative, dps)
    if shape == "scalar":
        return out[0]
    if shape == "array":
        import numpy as np

        arr = np.empty(len(out), dtype=object)
        arr[:] = out
        return arr
    return out


def heung_path(
    a: object,
    q: object,
    alpha: object,
    beta: object,
    gamma: object,
    delta: object,
    path: Sequence[object],
    derivative: int = 0,
    *,
    dps: int = 15,
) -> Any:
    r"""Hℓ continued from 0 along the polygon 0 → path[0] → … → path[-1] (any branch).

    The multivalued Heun function (Motygin's ``HeunLmv``): the value at ``path[-1]`` of the
    continuation of Hℓ along straight legs through the given points, which may cross the cuts
    and wind around 1 and a; a leading 0 in `path` is ignored. No leg may pass through 1 or a.
    For a path homotopic to the segment [0, z] this is :func:`heung`. The value is a real mpf
    when every parameter and every point of the path are real (as in :func:`heung`), else
    an mpc.

    The path may pass through 0 (a leg across it, or a point 0) while the continued solution
    is still the principal Hℓ, analytic there: when the polygon since the start (or since the
    last passage through 0) has not met a cut, [1, ∞) or a·[1, ∞) (the plane off the cuts is
    star-shaped about 0). The continuation then starts again from 0. After a cut was met the
    solution is in general a combination with the second solution, singular at 0: a leg
    through 0 is refused there (go around 0 instead).

    Examples
    --------
    Once around z = 1 and back: the value changes (monodromy), and a path that does not wind
    gives the principal value:

    >>> pars = (2, "0.3", "0.5", "1.5", "1.2", "0.7")
    >>> loop = ["0.5", "1+0.5j", "1.5", "1-0.5j", "0.5"]
    >>> abs(heung_path(*pars, loop) - heung(*pars, "0.5")) > 0.01
    True
    >>> abs(heung_path(*pars, ["0.3+0.3j", "0.5"]) - heung(*pars, "0.5")) < 1e-15
    True

    Through 0 and out the other side, still on the principal branch:

    >>> abs(heung_path(*pars, ["0.5", "-3"]) - heung(*pars, "-3")) < 1e-14
    True
    """
    dps = check_dps(dps)
    if isinstance(derivative, bool) or derivative not in (0, 1):
        raise ParameterError("derivative", repr(derivative), "0 or 1")
    eq = HeunEquation.read(a, q, alpha, beta, gamma, delta)
    if isinstance(path, str) or not isinstance(path, Sequence) or len(path) == 0:
        raise ParameterError("path", repr(path), "a non-empty sequence of points")
    pts = [exact_complex(v, f"path[{i}]") for i, v in enumerate(path)]
    if pts and pts[0].abs2() == 0:
        pts = pts[1:]
    if not pts:
        return _evaluate(eq, [Exact(Fraction(0))], derivative, dps)[0]
    zero = Exact(Fraction(0))
    legs: list[Exact] = []
    prev = zero
    for i, p in enumerate(pts):
        for s in eq.singular_points[1:]:
            if p == s:
                raise ParameterError(f"path[{i}]", str(p), "a point other than 1 and a")
        legs += plan_leg(eq, prev, p)
        prev = p
    legs = _restart_at_zero(eq, legs)
    if not legs:  # the path ends at 0
        return _evaluate(eq, [zero], derivative, dps)[0]
    return _evaluate(eq, [legs[-1]], derivative, dps, path=legs)[0]


def _restart_at_zero(eq: HeunEquation, legs: list[Exact]) -> list[Exact]:
    """The waypoints after the last passage through 0, where Hℓ is principal (else refused)."""
    zero = Exact(Fraction(0))
    out: list[Exact] = []
    prev, clean = zero, True  # clean: no cut met since 0
    for w in legs:
        if prev != zero and on_segment(zero, prev, w):
            if not clean or meets_cut(eq, prev, zero):
                raise ParameterError(
                    "path",
                    f"a leg from {prev} to {w} through 0",
                    "legs through 0 only while the path has met no cut of Hl since 0 "
                    "(after a cut the solution may be singular at 0: go around 0)",
                )
            out, prev, clean = [], zero, True  # Hl is principal at 0: start again from there
            if w == zero:
                continue
        clean = clean and not meets_cut(eq, prev, w)
        out.append(w)
        prev = w
    return out
