r"""The connection formulas of b1 and b2 through Gauss 2F1, written once, as data.

Each solution is a list of :class:`Term` in the manner of mpmath's ``hypercomb``: a constant (a
scale times gamma factors in the numerator and the denominator), a phase :math:`e^{ik\theta}`,
and :math:`{}_2F_1(a, b; c; z)` with :math:`z = x = 1 - e^{2i\theta}` or
:math:`z = \zeta = e^{2i\theta}`. Every parameter is a function of the exponents
(α = a1 + b1, β = a2 + b1, b1; :class:`Exponents`), written with plain arithmetic, so that the
same description is evaluated by both backends: mpmath (:func:`evaluate_mpmath`, through
``mpmath.hypercomb``) and python-flint balls (:func:`evaluate_flint`, through
``acb.hypgeom_2f1``). The θ-derivative of each term follows from the description by one rule
(:math:`d/d\theta` of the phase, and :math:`d/dz\,{}_2F_1 = (ab/c)\,{}_2F_1(a+1, b+1; c+1)`
with :math:`dx/d\theta = -2i\zeta`, :math:`d\zeta/d\theta = 2i\zeta`), never typed per solution.

The formulas (derivations in :mod:`.connection`):

* b1, θ < 1: :math:`e^{2ib_1\theta}\,{}_2F_1(\alpha, \beta; 3; x)`;
* b1, θ ≥ 1 (the ball of x would touch the cut [1, ∞) at x = 2): DLMF 15.10.21 to ζ = 1 − x,
  :math:`\Gamma(3)\Gamma(e)/(\Gamma(3-\alpha)\Gamma(3-\beta))\,{}_2F_1(\alpha,\beta;\alpha+\beta-2;
  \zeta) + \Gamma(3)\Gamma(-e)/(\Gamma(\alpha)\Gamma(\beta))\,\zeta^{e}\,{}_2F_1(3-\alpha,3-\beta;
  1+e;\zeta)`, e = 3 − α − β, times the same phase;
* b2 = (Y − μ b1)/λ with :math:`Y = e^{2ib_1\theta}{}_2F_1(\alpha,\beta;\alpha+\beta-2;\zeta)`,
  :math:`1/\lambda = -16\,\Gamma(\alpha)\Gamma(\beta)/\Gamma(\alpha+\beta-2)` and
  :math:`\mu/\lambda = 8k - 8kp - 2p^2 + 8p - 6 + C\,\Psi`,
  :math:`C = -G_2/(2\lambda) = 8\Gamma(\alpha)\Gamma(\beta)/(\Gamma(\alpha-2)\Gamma(\beta-2))`,
  :math:`\Psi = \ln 4 - i\pi/2 + \psi(\alpha) + \psi(\beta) - \psi(1) - \psi(3)`, p = 2 b1,
  k = (α−2)(β−2).

The degenerate (logarithmic) limits are inside the 2F1 calls: c − a − b = −2 for
2F1(α, β; α+β−2; ζ), handled by mpmath's ``hyp2f1`` by its own perturbation (``hypercomb``
perturbs the parameters of a degenerate combination and takes the limit at raised precision)
and by flint's ``abc=True`` flag (exact integer difference for inexact balls).
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass, field
from typing import Any

__all__ = [
    "REGULAR_FAR",
    "REGULAR_NEAR",
    "Y_OVER_LAMBDA",
    "Exponents",
    "Term",
    "evaluate_flint",
    "evaluate_mpmath",
    "log_constants",
    "log_terms",
    "mu_over_lambda",
    "regular_terms",
]

Num = Any  # mpmath mpc or flint acb


@dataclass(frozen=True)
class Exponents:
    """The parameters of the formulas: α = a1 + b1, β = a2 + b1, and the exponent b1."""

    al: Num
    be: Num
    b1: Num


@dataclass(frozen=True)
class Term:
    """scale · ΠΓ(gammas) / ΠΓ(rgammas) · e^{i phase θ} · 2F1(a, b; c; z)."""

    scale: Callable[[Exponents, Any], Num]
    gammas: Callable[[Exponents], list]
    rgammas: Callable[[Exponents], list]
    phase: Callable[[Exponents], Num]
    params: Callable[[Exponents], tuple]
    z: str  # "x" = 1 - e^{2iθ} or "zeta" = e^{2iθ}
    flags: dict = field(default_factory=dict)  # flint's integer-difference flags


def _one(P: Exponents, B: Any) -> Num:
    return 1


def _none(P: Exponents) -> list:
    return []


def _e(P: Exponents) -> Num:
    return 3 - P.al - P.be


REGULAR_NEAR = (Term(_one, _none, _none, lambda P: 2 * P.b1, lambda P: (P.al, P.be, 3), "x"),)
"""b1 for θ < 1."""

REGULAR_FAR = (
    Term(
        lambda P, B: 2,
        lambda P: [_e(P)],
        lambda P: [3 - P.al, 3 - P.be],
        lambda P: 2 * P.b1,
        lambda P: (P.al, P.be, P.al + P.be - 2),
        "zeta",
        {"abc": True},
    ),
    Term(
        lambda P, B: 2,
        lambda P: [-_e(P)],
        lambda P: [P.al, P.be],
        lambda P: 2 * P.b1 + 2 * _e(P),
        lambda P: (3 - P.al, 3 - P.be, 1 + _e(P)),
        "zeta",
        {"abc": True},
    ),
)
"""b1 for θ ≥ 1 (DLMF 15.10.21 from x to ζ = 1 − x)."""


Y_OVER_LAMBDA = (
    Term(
        lambda P, B: -16,
        lambda P: [P.al, P.be],
        lambda P: [P.al + P.be - 2],
        lambda P: 2 * P.b1,
        lambda P: (P.al, P.be, P.al + P.be - 2),
        "zeta",
        {"abc": True},
    ),
)
"""Y/λ, the part of b2 that is not a multiple of b1."""


def log_constants(P: Exponents, B: Any) -> tuple[Num, Num]:
    """(λ, μ) of Y = λ b2 + μ b1, from the same factors as :func:`log_terms`."""
    lam = -B.gamma(P.al + P.be - 2) * B.rgamma(P.al) * B.rgamma(P.be) / 16
    return lam, lam * mu_over_lambda(P, B)


def mu_over_lambda(P: Exponents, B: Any) -> Num:
    """μ/λ = 8k − 8kp − 2p² + 8p − 6 + C Ψ (see the module docstring)."""
    p, k = 2 * P.b1, (P.al - 2) * (P.be - 2)
    C = 8 * B.gamma(P.al) * B.gamma(P.be) * B.rgamma(P.al - 2) * B.rgamma(P.be - 2)
    psi = (
        B.log(4) - B.I * B.pi / 2 + B.digamma(P.al) + B.digamma(P.be) - B.digamma(1) - B.digamma(3)
    )
    return 8 * k - 8 * k * p - 2 * p**2 + 8 * p - 6 + C * psi


def regular_terms(theta_upper: float) -> tuple[Term, ...]:
    """The form of b1 used at a tilt whose upper bound is `theta_upper`."""
    return REGULAR_NEAR if theta_upper < 1 else REGULAR_FAR


def _scaled(terms: tuple[Term, ...], factor: Callable[[Exponents, Any], Num]) -> tuple[Term, ...]:
    def times(t: Term) -> Callable[[Exponents, Any], Num]:
        return lambda P, B: factor(P, B) * t.scale(P, B)

    return tuple(
        Term(
            times(t),
            t.gammas,
            t.rgammas,
            t.phase,
            t.params,
            t.z,
            t.flags,
        )
        for t in terms
    )


def log_terms(theta_upper: float) -> tuple[Term, ...]:
    """b2 = Y/λ − (μ/λ) b1 as terms (b1 in the form of :func:`regular_terms`)."""
    minus_mol = lambda P, B: -mu_over_lambda(P, B)  # noqa: E731
    return (*Y_OVER_LAMBDA, *_scaled(regular_terms(theta_upper), minus_mol))


def _evaluate(terms, P: Exponents, B: Any, theta: Num, x: Num, zeta: Num) -> tuple[Num, Num]:
    """Σ terms and its θ-derivative with the backend B (one rule for every term)."""
    val = der = 0
    for t in terms:
        a, b, c = t.params(P)
        z, dz = (x, -2 * B.I * zeta) if t.z == "x" else (zeta, 2 * B.I * zeta)
        k = t.phase(P)
        ph = B.exp(B.I * k * theta)
        const = t.scale(P, B) * ph
        F = B.comb(t.gammas(P), t.rgammas(P), a, b, c, z, t.flags)
        dF = B.comb(t.gammas(P), t.rgammas(P), a + 1, b + 1, c + 1, z, t.flags) * (a * b / c)
        val = val + const * F
        der = der + const * (B.I * k * F + dF * dz)
    return val, der


class _Mpmath:
    """The mpmath backend: one hypercomb per term (gamma factors and 2F1 together)."""

    def __init__(self) -> None:
        import mpmath

        self.m = mpmath
        self.I = mpmath.mpc(0, 1)
        self.gamma, self.rgamma, self.exp = mpmath.gamma, mpmath.rgamma, mpmath.exp
        self.log = mpmath.log
        self.digamma = lambda z: mpmath.psi(0, z)

    @property
    def pi(self) -> Num:
        return +self.m.pi  # at the caller's precision, not the import's

    def comb(self, gammas, rgammas, a, b, c, z, flags) -> Num:
        return self.m.hypercomb(lambda: [([], [], gammas, rgammas, [a, b], [c], z)], [])


class _Flint:
    """The python-flint backend: acb balls, integer-difference flags for inexact parameters."""

    def __init__(self) -> None:
        import flint

        self.f = flint
        self.I = flint.acb(0, 1)

    @property
    def pi(self) -> Num:
        return self.f.arb.pi()

    def gamma(self, z: Num) -> Num:
        return self.f.acb(z).gamma()

    def rgamma(self, z: Num) -> Num:
        return self.f.acb(z).rgamma()

    def digamma(self, z: Num) -> Num:
        return self.f.acb(z).digamma()

    def exp(self, z: Num) -> Num:
        return self.f.acb(z).exp()

    def log(self, z: Num) -> Num:
        return self.f.acb(z).log()

    def comb(self, gammas, rgammas, a, b, c, z, flags) -> Num:
        out = self.f.acb(z).hypgeom_2f1(a, b, c, **flags)
        for g in gammas:
            out *= self.gamma(g)
        for r in rgammas:
            out *= self.rgamma(r)
        return out


MPMATH = _Mpmath()
FLINT = _Flint()


def evaluate_mpmath(terms, P: Exponents, theta: Num) -> tuple[Num, Num]:
    """The terms and their θ-derivative in mpmath, in the caller's working precision."""
    import mpmath

    s, c = mpmath.sin(theta), mpmath.cos(theta)
    # x = 1 - e^{2iθ} formed as 2 sin²θ - 2i sinθ |cosθ|: never on the wrong side of its cut
    x = mpmath.mpc(2 * s**2, -2 * s * abs(c))
    return _evaluate(terms, P, MPMATH, theta, x, 1 - x)


def evaluate_flint(terms, P: Exponents, theta: Num) -> tuple[Num, Num]:
    """The terms and their θ-derivative in flint balls, at the current flint precision."""
    import flint

    sn, cs = theta.sin(), theta.cos()
    x = flint.acb(2 * sn**2, -2 * sn * abs(cs))
    # ζ = 1 − x with x kept to the working precision relative to |x|: acb_hypgeom_2f1 forms
    # 1 − ζ exactly from a ball with a small radius, but a ball of ζ rounded to the working
    # precision holds 1 − ζ only to 2^-prec absolute, wider than x itself at a tilt below
    # about 2^-prec (b2 ~ x^-2 at θ = 1e-250 was a ball around 0)
    from ..core.balls import working_precision

    ax = abs(x).upper()
    extra = 0
    if 0 < ax < 1:
        man, exp = ax.mid().man_exp()  # |x| < 2^(exp + bit length)
        extra = max(0, -int(exp) - int(man).bit_length()) + 10
    with working_precision(flint.ctx.prec + extra):
        zeta = 1 - x
    return _evaluate(terms, P, FLINT, theta, x, zeta)
