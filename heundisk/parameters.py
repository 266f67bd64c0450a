r"""The disk: inertia ratios, thickness ratio and the constants of Eqs. (21)–(24).

A disk of mass M, rim radius r and thickness h = r e, with central principal moments
I1 = I2 (about diameters) and I3 (about the symmetry axis), enters the reduced equations only
through

.. math::

    \alpha = \frac{I_1}{M r^2}, \qquad \beta = \frac{I_3}{M r^2}, \qquad e = \frac{h}{r},

and Eq. (21) only through (paper, below Eq. 22)

.. math::

    D = \beta e^2 + 4\alpha(\beta+1), \qquad
    \gamma = \frac{2(2+e^2)\beta + 8\alpha(\beta+1)}{D}, \qquad
    \delta = \frac{2\beta e}{D},

so that (21) reads :math:`b'' + 3\cot\theta\, b' - (\gamma + \delta\cot\theta)\, b = 0`.

Everything here is exact: the three inputs are stored as :class:`~fractions.Fraction`, and the
derived constants are exact rationals; :meth:`Disk.numeric` rounds them once, at the requested
precision.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from fractions import Fraction
from typing import Any, NamedTuple

import mpmath

from .core.numbers import check_dps, to_fraction
from .errors import ParameterError

__all__ = ["PRESETS", "Disk", "DiskConstants", "log_coefficient_of"]


def log_coefficient_of(gamma: Any, delta: Any) -> Any:
    r"""C = 2(γ − 2 − δ²), the coefficient of b1·ln t in b2, for γ, δ of any number type.

    Forced by the recurrence of b2's coefficients at n = 2 (:mod:`heundisk.frobenius.recurrence`).
    With :math:`D = \beta e^2 + 4\alpha(\beta+1)`, :math:`\gamma - 2 = 4\beta/D` and
    :math:`\delta^2 = 4\beta^2 e^2/D^2`, so :math:`C = 32\alpha\beta(\beta+1)/D^2 > 0`.
    The one formula: :attr:`Disk.log_coefficient` is it at the disk's exact γ, δ; the
    recurrences call it with Fractions, balls or sympy symbols.

    Examples
    --------
    >>> log_coefficient_of(Fraction(3), Fraction(0))
    Fraction(2, 1)
    """
    return 2 * (gamma - 2 - delta * delta)


class DiskConstants(NamedTuple):
    """The constants of Eq. (21): ``D``, ``gamma``, ``delta`` (exact or at a precision)."""

    D: Fraction | mpmath.mpf
    gamma: Fraction | mpmath.mpf
    delta: Fraction | mpmath.mpf


def _fmt(q: Fraction) -> str:
    return str(q)


@dataclass(frozen=True)
class Disk:
    r"""An Euler's disk, reduced to the three numbers that its motion depends on.

    Parameters
    ----------
    alpha : int, Fraction, str or float
        :math:`I_1/(M r^2)`, the moment about a diameter through the centre of mass. ``alpha > 0``.
    beta : int, Fraction, str or float
        :math:`I_3/(M r^2)`, the moment about the symmetry axis. ``0 < beta <= 2*alpha``: the
        triangle inequality of principal moments, :math:`I_3 \le I_1 + I_2`, which every rigid
        body satisfies.
    e : int, Fraction, str or float
        Thickness over rim radius, ``e >= 0``; ``e = 0`` is the planar disk (``delta = 0``).
    name : str, optional
        A label (the preset's name), not used in any computation.

    Notes
    -----
    Strings are read exactly (``"0.3"`` is 3/10). A float is kept as the exact binary number it
    holds, so ``Disk(0.3, ...)`` is not ``Disk("0.3", ...)`` beyond the 17th digit.

    Examples
    --------
    The commercial toy (steel, 3 in diameter, 1/2 in thick):

    >>> toy = Disk.euler_toy()
    >>> toy.alpha, toy.beta, toy.e
    (Fraction(7, 27), Fraction(1, 2), Fraction(1, 3))
    >>> toy.gamma, toy.delta
    (Fraction(94, 29), Fraction(6, 29))
    >>> mpmath.nstr(toy.numeric(20).gamma, 20)
    '3.2413793103448275862'
    >>> Disk("1/4", "3/4", 0)
    Traceback (most recent call last):
    ...
    heundisk.errors.ParameterError: beta must satisfy 0 < beta <= 2*alpha = 1/2 ... got 3/4
    """

    alpha: Fraction
    beta: Fraction
    e: Fraction
    name: str | None = field(default=None, compare=False)

    def __init__(self, alpha: object, beta: object, e: object = 0, name: str | None = None):
        a = to_fraction(alpha, "alpha")
        b = to_fraction(beta, "beta")
        t = to_fraction(e, "e")
        if a <= 0:
            raise ParameterError("alpha", _fmt(a), "alpha > 0")
        if b <= 0:
            raise ParameterError("beta", _fmt(b), "beta > 0")
        if b > 2 * a:
            raise ParameterError(
                "beta", _fmt(b), f"0 < beta <= 2*alpha = {_fmt(2 * a)} (I3 <= I1 + I2)"
            )
        if t < 0:
            raise ParameterError("e", _fmt(t), "e >= 0")
        object.__setattr__(self, "alpha", a)
        object.__setattr__(self, "beta", b)
        object.__setattr__(self, "e", t)
        object.__setattr__(self, "name", name)

    def __repr__(self) -> str:
        label = f", name={self.name!r}" if self.name else ""
        return f"Disk(alpha={self.alpha}, beta={self.beta}, e={self.e}{label})"

    def describe(self) -> dict[str, str | None]:
        """The disk and its constants as exact strings, for provenance blocks.

        Examples
        --------
        >>> Disk.euler_toy().describe()["gamma"]
        '94/29'
        """
        return {
            "name": self.name,
            "alpha": str(self.alpha),
            "beta": str(self.beta),
            "e": str(self.e),
            "gamma": str(self.gamma),
            "delta": str(self.delta),
        }

    # -- derived constants (exact) -------------------------------------------------------------

    @property
    def D(self) -> Fraction:
        r""":math:`D = \beta e^2 + 4\alpha(\beta+1)`, the common denominator of γ and δ."""
        return self.beta * self.e**2 + 4 * self.alpha * (self.beta + 1)

    @property
    def gamma(self) -> Fraction:
        r""":math:`\gamma = (2(2+e^2)\beta + 8\alpha(\beta+1))/D`."""
        return (2 * (2 + self.e**2) * self.beta + 8 * self.alpha * (self.beta + 1)) / self.D

    @property
    def delta(self) -> Fraction:
        r""":math:`\delta = 2\beta e/D`; zero exactly for the planar disk."""
        return 2 * self.beta * self.e / self.D

    @property
    def log_coefficient(self) -> Fraction:
        r"""C = 2(γ − 2 − δ²) = 32αβ(β+1)/D², the coefficient of b1·ln t in b2 (exact).

        See :func:`log_coefficient_of`; C > 0 for every disk, so b2 always has the logarithm.

        Examples
        --------
        >>> Disk.thin().log_coefficient
        Fraction(8, 3)
        """
        return log_coefficient_of(self.gamma, self.delta)

    @property
    def is_planar(self) -> bool:
        """True for the planar disk ``e = 0`` (then ``delta = 0``)."""
        return self.e == 0

    def constants(self, dps: int | None = None) -> DiskConstants:
        """The constants D, γ, δ: exact when `dps` is None, else mpf at `dps` digits.

        Parameters
        ----------
        dps : int, optional
            Decimal digits of the rounded values.

        Returns
        -------
        DiskConstants

        Examples
        --------
        >>> Disk.thin().constants()
        DiskConstants(D=Fraction(3, 2), gamma=Fraction(10, 3), delta=Fraction(0, 1))
        """
        if dps is None:
            return DiskConstants(self.D, self.gamma, self.delta)
        return self.numeric(dps)

    def numeric(self, dps: int) -> DiskConstants:
        """The constants D, γ, δ rounded once to `dps` decimal digits (mpmath ``mpf``).

        Parameters
        ----------
        dps : int
            Decimal digits, 1 to 10000.

        Returns
        -------
        DiskConstants
            Each field an :class:`mpmath.mpf` carrying `dps` digits.

        Examples
        --------
        >>> print(Disk.hoop().numeric(10).gamma)
        3.0
        """
        check_dps(dps)
        with mpmath.workdps(dps):
            return DiskConstants(
                *(mpmath.mpf(q.numerator) / q.denominator for q in (self.D, self.gamma, self.delta))
            )

    # -- constructors --------------------------------------------------------------------------

    @classmethod
    def from_physical(
        cls, M: object, r: object, h: object, I1: object, I3: object, name: str | None = None
    ) -> Disk:
        r"""A disk from its mass, rim radius, thickness and central principal moments.

        Parameters
        ----------
        M, r, h : number or str
            Mass (> 0), rim radius (> 0) and thickness (>= 0), in any consistent units.
        I1, I3 : number or str
            Central principal moments about a diameter and about the axis (> 0).
        name : str, optional
            A label.

        Returns
        -------
        Disk
            With ``alpha = I1/(M r^2)``, ``beta = I3/(M r^2)``, ``e = h/r``.

        Examples
        --------
        A uniform cylinder, ``I1 = M(3r^2 + h^2)/12``, ``I3 = M r^2/2``:

        >>> Disk.from_physical(M=2, r=3, h=1, I1=Fraction(2 * 28, 12), I3=9)
        Disk(alpha=7/27, beta=1/2, e=1/3)
        """
        Mq, rq, hq = to_fraction(M, "M"), to_fraction(r, "r"), to_fraction(h, "h")
        I1q, I3q = to_fraction(I1, "I1"), to_fraction(I3, "I3")
        if Mq <= 0:
            raise ParameterError("M", _fmt(Mq), "M > 0")
        if rq <= 0:
            raise ParameterError("r", _fmt(rq), "r > 0")
        if hq < 0:
            raise ParameterError("h", _fmt(hq), "h >= 0")
        if I1q <= 0:
            raise ParameterError("I1", _fmt(I1q), "I1 > 0")
        if I3q <= 0:
            raise ParameterError("I3", _fmt(I3q), "I3 > 0")
        return cls(I1q / (Mq * rq**2), I3q / (Mq * rq**2), hq / rq, name=name)

    @classmethod
    def uniform_cylinder(cls, M: object, r: object, h: object, name: str | None = None) -> Disk:
        r"""A homogeneous solid cylinder of mass M, radius r, height h.

        Its central moments are :math:`I_1 = M(3r^2 + h^2)/12` and :math:`I_3 = M r^2/2`
        (any table of moments of inertia, e.g. Goldstein, *Classical Mechanics*, ch. 5).

        Examples
        --------
        >>> Disk.uniform_cylinder(1, 2, 1)
        Disk(alpha=13/48, beta=1/2, e=1/2)
        """
        Mq, rq, hq = to_fraction(M, "M"), to_fraction(r, "r"), to_fraction(h, "h")
        return cls.from_physical(Mq, rq, hq, Mq * (3 * rq**2 + hq**2) / 12, Mq * rq**2 / 2, name)

    @classmethod
    def thin(cls) -> Disk:
        """The uniform planar disk: α = 1/4, β = 1/2, e = 0.

        A homogeneous lamina has I3 = M r²/2 and, by the perpendicular-axis theorem,
        I1 = I3/2 = M r²/4. Its γ = 10/3, δ = 0.

        Examples
        --------
        >>> Disk.thin().gamma
        Fraction(10, 3)
        """
        return cls(Fraction(1, 4), Fraction(1, 2), 0, name="thin")

    @classmethod
    def hoop(cls) -> Disk:
        """A thin ring (hoop) of zero thickness: α = 1/2, β = 1, e = 0.

        All mass at distance r from the axis: I3 = M r², and I1 = I3/2 by the perpendicular-axis
        theorem. The largest β a body rolling on a rim of radius r can have. γ = 3, δ = 0.

        Examples
        --------
        >>> Disk.hoop().gamma
        Fraction(3, 1)
        """
        return cls(Fraction(1, 2), 1, 0, name="hoop")

    @classmethod
    def cylinder(cls, e: object = Fraction(3, 10)) -> Disk:
        """The homogeneous solid cylinder of thickness ratio e: α = 1/4 + e²/12, β = 1/2.

        From :meth:`uniform_cylinder` with h = e r; the mass and the radius drop out.

        Examples
        --------
        >>> Disk.cylinder("1/3")
        Disk(alpha=7/27, beta=1/2, e=1/3, name='cylinder')
        """
        eq = to_fraction(e, "e")
        if eq < 0:
            raise ParameterError("e", _fmt(eq), "e >= 0")
        return cls(Fraction(1, 4) + eq**2 / 12, Fraction(1, 2), eq, name="cylinder")

    @classmethod
    def euler_toy(cls) -> Disk:
        """The commercial Euler's Disk toy: a steel cylinder 3 in across and 1/2 in thick.

        The toy (J. Bendik's "Euler's Disk", the one in H. K. Moffatt, "Euler's disk and its
        finite-time singularity", Nature 404 (2000) 833–834) is a homogeneous steel disk, 75 mm
        (3 in) in diameter and about 13 mm (1/2 in) thick, rolling on its bevelled rim; modelled
        here as a uniform solid cylinder of r = 3/2 in, h = 1/2 in,
        so e = 1/3, α = 1/4 + 1/108 = 7/27, β = 1/2 (steel's density drops out).
        Its γ = 94/29, δ = 6/29.

        Examples
        --------
        >>> Disk.euler_toy().delta
        Fraction(6, 29)
        """
        d = cls.uniform_cylinder(M=1, r=Fraction(3, 2), h=Fraction(1, 2))
        return cls(d.alpha, d.beta, d.e, name="euler-toy")

    @classmethod
    def quarter(cls) -> Disk:
        """The US quarter dollar as a uniform cylinder: 24.26 mm across, 1.75 mm thick, 5.670 g.

        Specifications of the United States Mint for the clad quarter (diameter 0.955 in =
        24.26 mm, thickness 1.75 mm, mass 5.670 g). Treated as homogeneous (the reeded edge and the
        relief are ignored): r = 12.13 mm, e = 1.75/12.13 = 175/1213.

        Examples
        --------
        >>> Disk.quarter().e
        Fraction(175, 1213)
        """
        d = cls.uniform_cylinder(M="5.670", r="12.13", h="1.75")
        return cls(d.alpha, d.beta, d.e, name="quarter")

    @classmethod
    def preset(cls, name: str, e: object | None = None) -> Disk:
        """A preset disk by name: one of ``PRESETS``; ``cylinder`` takes `e`.

        Examples
        --------
        >>> Disk.preset("cylinder", e="0.3")
        Disk(alpha=103/400, beta=1/2, e=3/10, name='cylinder')
        >>> Disk.preset("penny")
        Traceback (most recent call last):
        ...
        heundisk.errors.ParameterError: disk must satisfy one of cylinder, ... got 'penny'
        """
        if name not in PRESETS:
            raise ParameterError("disk", repr(name), "one of " + ", ".join(sorted(PRESETS)))
        if name == "cylinder":
            return cls.cylinder() if e is None else cls.cylinder(e)
        if e is not None:
            raise ParameterError("e", e, f"not given for the preset {name!r} (only 'cylinder')")
        return PRESETS[name]()


PRESETS = {
    "thin": Disk.thin,
    "hoop": Disk.hoop,
    "cylinder": Disk.cylinder,
    "euler-toy": Disk.euler_toy,
    "quarter": Disk.quarter,
}
"""Preset disks by name; each value is a constructor (``cylinder`` takes ``e``)."""
