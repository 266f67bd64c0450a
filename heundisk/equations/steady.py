r"""Steady motions (θ̇ ≡ 0): the steady condition, the nutation ω² and the critical rolling rate.

Everything here is derived from the equations of motion of :mod:`.motion` (θ̈, φ̈, ψ̈ on the
rolling constraint) and the (b, v0) system of :mod:`.reduction`, in units M = r = 1 with the
gravity g/r kept as a symbol :data:`G` (so that a rate scales like √G).

**Steady condition.** On the constraint, θ̈ does not depend on θ̇ at all (checked), and at
θ̇ = 0 also φ̈ = ψ̈ = 0 (checked): every state with θ̇ = 0 and θ̈ = 0 is a steady motion, with
θ, b = φ̇ and v0 = ψ̇ constant. θ̈ = F/(4α + e² + 4) with

.. math::

    F = A(\theta)\, b^2 + B(\theta)\, b v_0 + C(\theta)\, G, \qquad
    A = (4\alpha - 4\beta + e^2 - 4)\sin\theta\cos\theta + 2e(1 - 2\cos^2\theta),

    B = -2\,(2(\beta+1)\sin\theta + e\cos\theta), \qquad C = 2(e\sin\theta - 2\cos\theta).

There is no v0² term, so b ≠ 0 fixes v0 uniquely (B < 0 on (0, π/2]); v0 fixes zero, one or
two b (a quadratic). b = 0 is steady only where C = 0, i.e. :math:`\tan\theta = 2/e` (θ = π/2
for e = 0): the tilt at which the centre of mass stands vertically above the contact point
(its height :math:`\sin\theta + \tfrac e2\cos\theta` is largest there). Issue 12's
"tan θ = 2/e" is right in this package's convention (θ the tilt of the axis from the vertical,
e = thickness / r, the centre of mass at r e/2 from the contact face).

**Nutation.** Off the steady motion, b and v0 follow θ along the invariant curve of the linear
system (17)–(18) through the steady state, and θ̈ = Φ(θ, b(θ), v0(θ)) is a one-degree-of-freedom
motion; linearised about the steady tilt,

.. math::

    \omega^2 = -\frac{d\Phi}{d\theta}
    = -\Bigl(\partial_\theta\Phi + \partial_b\Phi\, b' + \partial_{v_0}\Phi\, v_0'\Bigr),

with b', v0' from :func:`.reduction.first_order_system`. ω² > 0: the tilt oscillates with
angular frequency ω; ω² < 0: it departs exponentially. :func:`nutation_omega2_from_energy` gets
the same ω² from the energy integral instead (an independent route), and the tests compare both
with the eigenvalues of the full linearisation in time.

Examples
--------
>>> A, B, C = steady_coefficients()
>>> sp.factor(C)
2*(e*sin(theta) - 2*cos(theta))
"""

from __future__ import annotations

from functools import cache
from pathlib import Path

import sympy as sp

from ..errors import DerivationError
from . import kinematics as k
from . import reduction as R
from ._trig import canonical
from .lagrangian import centre_of_mass, constraint_velocities
from .motion import accelerations
from .stamp import digest_line

__all__ = [
    "CLOSED_FORMS_PATH",
    "G",
    "centre_of_mass_rest_b_squared",
    "centre_of_mass_rest_v0",
    "centre_of_mass_speed_squared",
    "critical_spin_squared",
    "critical_spin_squared_at_tilt",
    "generate_source",
    "nutation_omega2",
    "nutation_omega2_from_energy",
    "omega2_on_steady",
    "stability_polynomial",
    "steady_coefficients",
    "steady_v0",
    "straight_tilt_A",
    "tilt_acceleration",
    "write_closed_forms",
]

G = sp.Symbol("G", positive=True)
"""g/r, the gravity in units of the rim radius (1 in the dimensionless units)."""

b, v0, db, dv0, E = R.b_symbols()
th = k.theta
alpha, beta, e = k.alpha, k.beta, k.e

_UNITS = {k.M: 1, k.r: 1, k.I1: alpha, k.I3: beta, k.g: G}
_RATES = {k.phid: b, k.psid: v0}


def _n(expr: sp.Expr) -> sp.Expr:
    return sp.factor(_plain(expr))


def _plain(expr: sp.Expr) -> sp.Expr:
    # the canonical form without factoring (cheaper, for the large intermediate expressions)
    return canonical(expr, [th])


@cache
def _accelerations() -> dict[sp.Symbol, sp.Expr]:
    acc = accelerations(dimensionless=False)
    return {a: v.subs(_UNITS).subs(_RATES) for a, v in acc.items()}


@cache
def tilt_acceleration() -> sp.Expr:
    r"""Φ(θ, b, v0; G) = θ̈ on the rolling constraint, with M = r = 1 and g = G.

    Raises
    ------
    DerivationError
        If θ̈ depended on θ̇, or φ̈, ψ̈ did not vanish at θ̇ = 0 (then a state with θ̇ = θ̈ = 0
        would not be a steady motion).

    Examples
    --------
    The upright thin disk rolling straight is an equilibrium of the tilt:

    >>> tilt_acceleration().subs({e: 0, th: sp.pi / 2, b: 0})
    0
    """
    acc = _accelerations()
    phi = acc[k.thetadd]
    if _n(sp.diff(phi, k.thetad)) != 0:
        raise DerivationError("the tilt acceleration depends on the tilt rate")
    for a in (k.phidd, k.psidd):
        if _n(acc[a].subs(k.thetad, 0)) != 0:
            raise DerivationError(f"{a} does not vanish at zero tilt rate")
    return _n(phi.subs(k.thetad, 0))


@cache
def steady_coefficients() -> tuple[sp.Expr, sp.Expr, sp.Expr]:
    r"""A, B, C of the steady condition :math:`A b^2 + B b v_0 + C G = 0` (θ̈ times 4α+e²+4).

    Examples
    --------
    >>> A, B, C = steady_coefficients()
    >>> sp.factor(B)
    -2*(2*beta*sin(theta) + e*cos(theta) + 2*sin(theta))
    """
    num, den = sp.fraction(tilt_acceleration())
    if sp.expand(den - (4 * alpha + e**2 + 4)) != 0:
        raise DerivationError(f"unexpected denominator of the tilt acceleration: {den}")
    num = sp.expand(num)
    if num.coeff(v0, 2) != 0:
        raise DerivationError("the steady condition has a v0**2 term")
    A = _n(num.coeff(b, 2))
    B = _n(num.coeff(b, 1).coeff(v0, 1))
    C = _n(num.subs({b: 0}) / G)
    rest = sp.expand(num - (A * b**2 + B * b * v0 + C * G))
    if _n(rest) != 0:
        raise DerivationError("the steady condition is not of the form A b^2 + B b v0 + C G")
    return A, B, C


def steady_v0() -> sp.Expr:
    r"""v0(θ, b; G) of the steady motion, :math:`v_0 = -(A b^2 + C G)/(B b)` (b ≠ 0).

    Examples
    --------
    Thin disk, large circle: b v0 → -(2/3) G cot θ as b → 0.

    >>> thin = {alpha: sp.Rational(1, 4), beta: sp.Rational(1, 2), e: 0}
    >>> sp.limit((b * steady_v0()).subs(thin), b, 0)
    -2*G*cos(theta)/(3*sin(theta))
    """
    A, B, C = steady_coefficients()
    return -(A * b**2 + C * G) / (B * b)


@cache
def nutation_omega2() -> sp.Expr:
    r"""ω²(θ, b, v0; G) of the small nutation about a steady motion, along the invariant curve.

    :math:`\omega^2 = -(\partial_\theta\Phi + \partial_b\Phi\, b' + \partial_{v_0}\Phi\, v_0')`
    with (b', v0') from the linear system (17)–(18). Meaningful on the steady manifold
    (:func:`steady_coefficients` = 0); written there in (θ, b) only by :func:`omega2_on_steady`.

    Examples
    --------
    At b = 0 it is linear in v0² (the straight rolling):

    >>> sp.degree(sp.numer(sp.together(nutation_omega2().subs(b, 0))), v0)
    2
    """
    phi = tilt_acceleration()
    dbdt, dv0dt = R.first_order_system()
    w2 = -(sp.diff(phi, th) + sp.diff(phi, b) * dbdt + sp.diff(phi, v0) * dv0dt)
    return _n(w2)


@cache
def nutation_omega2_from_energy() -> sp.Expr:
    r"""ω² from the energy integral, :math:`-\tfrac12 (\dot\theta^2)''` along the curve.

    Along the invariant curve :math:`\dot\theta^2 = H(\theta) =`
    :func:`.reduction.theta_dot_squared`
    at (b(θ), v0(θ)); then θ̈ = H'/2 and ω² = -H''/2 at the steady tilt. b'' and v0'' come from
    differentiating the linear system once more. An independent route to :func:`nutation_omega2`
    (the energy, not the θ equation of motion). The energy integral is written for g = 1; g = G
    is restored by the scaling of time (rates scale like √G), and E drops out through H = 0 at
    the steady state.
    """
    dbdt, dv0dt = R.first_order_system()
    # theta_dot_squared is dimensionless (g = 1); with g = G the potential and E scale by G
    Gs = sp.Symbol("Gs", positive=True)
    H = R.theta_dot_squared().subs({b: b / Gs, v0: v0 / Gs, E: E}) * Gs**2
    H = H.subs(Gs, sp.sqrt(G))

    def d_dtheta(f: sp.Expr) -> sp.Expr:
        return sp.diff(f, th) + sp.diff(f, b) * dbdt + sp.diff(f, v0) * dv0dt

    second = d_dtheta(d_dtheta(H))
    # E at the steady state: the value that makes H vanish there (theta_dot = 0)
    E_steady = sp.solve(H, E)[0]
    return _n(-second.subs(E, E_steady) / 2)


@cache
def omega2_on_steady() -> sp.Expr:
    r"""ω²(θ, b; G) on the steady manifold (v0 eliminated by :func:`steady_v0`).

    Examples
    --------
    Thin disk with its centre of mass at rest: see :func:`centre_of_mass_rest_b_squared`.

    >>> w2 = omega2_on_steady().subs({alpha: sp.Rational(1, 4), beta: sp.Rational(1, 2), e: 0})
    >>> sp.factor(w2.subs(G, 0) / b**2)  # G = 0: no gravity, nutation at (ω/b)² from inertia
    -(2*cos(theta)**2 - 3)/3
    """
    return _plain(nutation_omega2().subs(v0, steady_v0()))


@cache
def stability_polynomial() -> tuple[sp.Expr, sp.Expr, sp.Expr]:
    r"""(p2, p1, p0): when steady, ω² has the sign of :math:`p_2 b^4 + p_1 G b^2 + p_0 G^2`.

    :func:`omega2_on_steady` = (p2 b⁴ + p1 G b² + p0 G²) / (b² w(θ)) with
    :math:`w = (4\alpha + e^2 + 4)\, D \sin\theta\, (2(\beta+1)\sin\theta + e\cos\theta)^2 > 0`
    on (0, π/2] (checked: the denominator is exactly this), so the stability boundary of circular
    rolling in the (θ, b) plane is where this quadratic in b² vanishes.

    Examples
    --------
    >>> p2, p1, p0 = stability_polynomial()
    >>> sp.factor(p0.subs(e, 0))
    64*beta*(beta + 1)**2*sin(theta)*cos(theta)**2
    """
    w2 = omega2_on_steady()
    num, den = sp.fraction(sp.together(w2))
    num = sp.expand(num)
    X = sp.Symbol("X", positive=True)
    poly = sp.Poly(sp.expand(num.subs(b**2, X)).subs(G, 1), X)
    if poly.degree() != 2 or sp.expand(num.subs(b**2, X)).has(b):
        raise DerivationError("ω² on the steady manifold is not a quadratic in b**2")
    p2, p1, p0 = (_plain(c) for c in poly.all_coeffs())
    # the denominator is b**2 times a product of factors positive on (0, pi/2]
    positive = (
        (4 * alpha + e**2 + 4)
        * R.D_expr
        * sp.sin(th)
        * (2 * (beta + 1) * sp.sin(th) + e * sp.cos(th)) ** 2
    )
    ratio = _n(den / (b**2 * positive))
    if ratio.has(b) or ratio.has(G) or not ratio.is_number:
        raise DerivationError(f"unexpected denominator of ω² on the steady manifold: {den}")
    return tuple(_plain(p / ratio) for p in (p2, p1, p0))


@cache
def centre_of_mass_speed_squared() -> sp.Expr:
    r"""|velocity of the centre of mass|² in a steady motion (θ̇ = 0), from :mod:`.lagrangian`.

    It is :math:`(v_0 + b(\cos\theta - \tfrac e2\sin\theta))^2`, so the centre of mass moves on
    a circle of radius :math:`|v_0/b + \cos\theta - \tfrac e2 \sin\theta|` (units of r), and the
    contact point (speed :math:`|v_0|`) on one of radius :math:`|v_0/b|`.

    Examples
    --------
    >>> from ._trig import is_zero
    >>> w2 = (v0 + b * (sp.cos(th) - e / 2 * sp.sin(th))) ** 2
    >>> is_zero(centre_of_mass_speed_squared() - w2, [th])
    True
    """
    w = centre_of_mass()
    wd = k.to_symbols(k.to_functions(w).diff(k.t)).subs(constraint_velocities())
    wd = wd.subs(_UNITS).subs({k.thetad: 0}).subs(_RATES)
    return sp.factor(canonical(wd.dot(wd), k.ANGLES))


@cache
def straight_tilt_A() -> sp.Expr:
    r"""A of :func:`steady_coefficients` at the straight-rolling tilt tan θ = 2/e.

    It decides how many circles a rolling rate v0 has there (besides b = 0): one if A ≠ 0, none if
    A = 0, which happens exactly for e = 0 or α = β.

    Examples
    --------
    >>> straight_tilt_A()
    8*e*(alpha - beta)/(e**2 + 4)
    """
    q = sp.sqrt(4 + e**2)
    A = steady_coefficients()[0].subs({sp.sin(th): 2 / q, sp.cos(th): e / q})
    return sp.factor(sp.radsimp(sp.cancel(A)))


def centre_of_mass_rest_v0() -> sp.Expr:
    r"""v0 = -b(cos θ - (e/2) sin θ): the steady motions whose centre of mass does not move.

    Examples
    --------
    >>> centre_of_mass_rest_v0()
    b*(e*sin(theta) - 2*cos(theta))/2
    """
    sols = sp.solve(sp.sqrt(centre_of_mass_speed_squared()), v0)
    if len(sols) != 1:
        raise DerivationError("the centre of mass at rest does not fix v0")
    return sp.factor_terms(sols[0])


@cache
def centre_of_mass_rest_b_squared() -> sp.Expr:
    r"""b² of the steady motions with the centre of mass at rest.

    Examples
    --------
    For e = 0 it is Moffatt's law :math:`b^2 = g/(\alpha r \sin\theta)`:

    >>> sp.factor(centre_of_mass_rest_b_squared().subs(e, 0))
    G/(alpha*sin(theta))
    """
    A, B, C = steady_coefficients()
    cond = A * b**2 + B * b * centre_of_mass_rest_v0() + C * G
    X = sp.Symbol("X")
    sol = sp.solve(sp.expand(cond).subs(b**2, X), X)
    if len(sol) != 1:
        raise DerivationError("the centre of mass at rest does not fix b**2")
    return _n(sol[0])


@cache
def critical_spin_squared_at_tilt() -> sp.Expr:
    r"""v0² at which ω² of the rolling with b = 0 vanishes, as a function of θ (used at θ*).

    Examples
    --------
    >>> sp.factor(critical_spin_squared_at_tilt().subs({e: 0, th: sp.pi / 2}))
    G*alpha/(beta*(beta + 1))
    """
    w2 = nutation_omega2().subs(b, 0)
    V = sp.Symbol("V", positive=True)
    sol = sp.solve(sp.together(w2).subs(v0, sp.sqrt(V)), V)
    if len(sol) != 1:
        raise DerivationError("ω² of straight rolling is not linear in v0**2")
    return _n(sol[0])


@cache
def critical_spin_squared() -> sp.Expr:
    r"""The critical rolling rate² ψ̇_c² of straight rolling, a closed form in α, β, e (and G = g/r).

    (With b = 0 the spin about the axis Ω3 = ψ̇ + φ̇ cos θ is ψ̇: hence the historical name.)

    At the straight-rolling tilt (sin θ = 2/√(4+e²), cos θ = e/√(4+e²)):

    .. math::

        \dot\psi_c^2 = \frac{g}{r}\,
        \frac{(4\alpha(\beta+1) + \beta e^2)\sqrt{4 + e^2}}{2\beta(\beta+1)(4(\beta+1) + e^2)},

    which is :math:`\alpha g/(\beta(\beta+1) r)` for e = 0 (1/3 for the uniform thin disk).

    Examples
    --------
    >>> sp.factor(critical_spin_squared().subs(e, 0))
    G*alpha/(beta*(beta + 1))
    """
    q = sp.sqrt(4 + e**2)
    expr = critical_spin_squared_at_tilt()
    expr = expr.subs({sp.sin(th): 2 / q, sp.cos(th): e / q})
    return sp.factor(sp.radsimp(sp.cancel(expr)))


# -- generated numerics ------------------------------------------------------------------------

CLOSED_FORMS_PATH = Path(__file__).resolve().parent.parent / "steady" / "_closed_forms.py"

_HEADER = '''"""Closed forms of the steady motions -- GENERATED, do not edit.

Written by :func:`heundisk.equations.steady.write_closed_forms` from the sympy derivation in
:mod:`heundisk.equations.steady` (tests/test_steady_derivation.py checks it is current). Units
M = r = 1, gravity G = g/r; b = dphi/dt, v0 = dpsi/dt. ``_np`` functions take numpy arrays,
``_mp`` ones run at the caller's mpmath precision, ``_arb`` ones on python-flint balls.
"""

# ruff: noqa
# fmt: off

import flint
import mpmath
import numpy

__all__ = [
{names}
]
'''


def _specs() -> list[tuple[str, str, list[sp.Expr], str]]:
    A, B, C = steady_coefficients()
    p2, p1, p0 = stability_polynomial()
    return [
        (
            "steady_coefficients",
            "theta, alpha, beta, e",
            [A, B, C],
            "(A, B, C) of the steady condition A b^2 + B b v0 + C G = 0.",
        ),
        (
            "omega2",
            "theta, b, v0, G, alpha, beta, e",
            [nutation_omega2()],
            "omega^2 of the small nutation about the steady motion (theta, b, v0).",
        ),
        (
            "stability_polynomial",
            "theta, alpha, beta, e",
            [p2, p1, p0],
            "(p2, p1, p0): omega^2 has the sign of p2 b^4 + p1 G b^2 + p0 G^2 when steady.",
        ),
        (
            "centre_of_mass_speed_squared",
            "theta, b, v0, alpha, beta, e",
            [centre_of_mass_speed_squared()],
            "|velocity of the centre of mass|^2 in the steady motion (theta, b, v0).",
        ),
        (
            "centre_of_mass_rest",
            "theta, G, alpha, beta, e",
            [centre_of_mass_rest_b_squared(), centre_of_mass_rest_v0() / b],
            "(b^2, v0/b) of the steady motions whose centre of mass is at rest.",
        ),
        (
            "critical_spin_squared_at_tilt",
            "theta, G, alpha, beta, e",
            [critical_spin_squared_at_tilt()],
            "v0^2 at which straight rolling (b = 0) at tilt theta has omega^2 = 0.",
        ),
    ]


@cache
def generate_source() -> str:
    """The text of ``heundisk/steady/_closed_forms.py`` (numpy, mpmath and arb flavours).

    Generating it takes about 10 s (every closed form is derived and printed three times), so
    the example reads the committed output; the slow test
    ``test_generated_closed_forms_are_current`` compares the two.

    Examples
    --------
    >>> text = CLOSED_FORMS_PATH.read_text()
    >>> "Closed forms of the steady motions -- GENERATED" in text.splitlines()[0]
    True
    >>> "def omega2_mp(theta, b, v0, G, alpha, beta, e):" in text
    True
    """
    from .codegen import _function

    specs = _specs()
    kinds = ("np", "mp", "arb")
    names = sorted(f'    "{n}_{kind}",' for n, *_ in specs for kind in kinds)
    parts = [_HEADER.format(names="\n".join(names))]
    for name, args, outs, doc in specs:
        for kind in kinds:
            parts.append("\n\n" + _function(name, args, [], outs, doc, kind))
    parts.append("\n\n" + digest_line())
    return "".join(parts)


def write_closed_forms(path: Path | None = None) -> Path:
    """Write :func:`generate_source` to `path` (default :data:`CLOSED_FORMS_PATH`)."""
    path = CLOSED_FORMS_PATH if path is None else Path(path)
    path.write_text(generate_source())
    return path
