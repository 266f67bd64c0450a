r"""The energy integral along the invariant curve: the tilt inertia J and the potential U(θ).

On the rolling constraint the energy is a quadratic form in the rates with no cross term between
θ̇ and (φ̇, ψ̇) (checked in :func:`heundisk.equations.reduction.theta_dot_squared`):

.. math::

    E = \tfrac12 J \dot\theta^2 + U(\theta, \dot\varphi, \dot\psi), \qquad
    J = \frac{\partial^2 E}{\partial\dot\theta^2} = \alpha + 1 + \tfrac{e^2}{4}

(dimensionless, M = r = g = 1; derived here from the kinetic energy of :mod:`.lagrangian`, not
assumed). Along a motion the rates are the particular solution b(θ), v0(θ) of the state, so U
becomes a function of θ alone, the *effective potential*, and
:math:`\dot\theta^2 = 2(E - U(\theta))/J`. Its slope along the invariant curve,

.. math::

    \frac{dU}{d\theta} = U_\theta + U_b\, b'(\theta) + U_{v_0}\, v_0'(\theta),

with b′, v0′ from the first-order system (17)–(18), equals :math:`-J\ddot\theta` from the
Lagrange–d'Alembert equations (:func:`tilt_equation_residual` is that identity, exactly).

Examples
--------
>>> tilt_inertia()
alpha + e**2/4 + 1
>>> tilt_equation_residual()
0
"""

from __future__ import annotations

from functools import cache, partial

import sympy as sp

from ..errors import DerivationError
from . import kinematics as k
from . import reduction as R
from ._trig import canonical
from .lagrangian import energy
from .motion import accelerations

__all__ = [
    "effective_potential",
    "energy_integral_residual",
    "potential_slope",
    "tilt_equation_residual",
    "tilt_inertia",
]


_n = partial(canonical, angles=[k.theta], eliminate="C")


def _energy() -> sp.Expr:
    b, v0, *_ = R.b_symbols()
    return sp.expand(energy().subs(k.DIMENSIONLESS).subs({k.phid: b, k.psid: v0}))


@cache
def tilt_inertia() -> sp.Expr:
    r"""J = ∂²E/∂θ̇² of the constrained energy (dimensionless, units of M r²).

    Raises
    ------
    DerivationError
        If the derivative depends on the state (it does not: J is a constant of the disk).

    Examples
    --------
    For the thin disk (α = 1/4, e = 0) J = 5/4, the moment about a diameter plus M r²:

    >>> tilt_inertia().subs({k.alpha: sp.Rational(1, 4), k.e: 0})
    5/4
    """
    J = sp.expand(sp.diff(_energy(), k.thetad, 2))
    if J.free_symbols - {k.alpha, k.e}:
        raise DerivationError("the tilt inertia depends on the state")
    return J


@cache
def effective_potential() -> sp.Expr:
    r"""U(θ, b, v0) = E at θ̇ = 0: gravity plus the kinetic energy of precession and rolling.

    Examples
    --------
    At rest it is the height of the centre of mass, :math:`\sin\theta + \tfrac e2\cos\theta`:

    >>> b, v0, *_ = R.b_symbols()
    >>> effective_potential().subs({b: 0, v0: 0})
    e*cos(theta)/2 + sin(theta)
    """
    return _n(_energy().subs(k.thetad, 0))


@cache
def potential_slope() -> sp.Expr:
    r"""dU/dθ along the invariant curve, as a function of (θ, b, v0).

    Examples
    --------
    >>> b, v0, *_ = R.b_symbols()
    >>> potential_slope().subs({b: 0, v0: 0})
    -e*sin(theta)/2 + cos(theta)
    """
    b, v0, *_ = R.b_symbols()
    U = effective_potential()
    db_, dv0_ = R.first_order_system()
    slope = sp.diff(U, k.theta) + sp.diff(U, b) * db_ + sp.diff(U, v0) * dv0_
    return _n(slope)


def tilt_equation_residual() -> sp.Expr:
    r""":math:`J\ddot\theta + dU/d\theta` with θ̈ of the Lagrange–d'Alembert equations: zero.

    The reduced equation :math:`J\ddot\theta = -U'(\theta)` of the quadratures is therefore the
    tilt equation of :mod:`.motion` itself, not a separate model.
    """
    b, v0, *_ = R.b_symbols()
    acc = accelerations(dimensionless=True)[k.thetadd].subs({k.phid: b, k.psid: v0})
    if acc.has(k.thetad):
        raise DerivationError("the tilt acceleration depends on the tilt rate")
    return sp.simplify(_n(tilt_inertia() * acc + potential_slope()))


def energy_integral_residual() -> sp.Expr:
    r""":math:`2(E - U)/J` minus :func:`~heundisk.equations.reduction.theta_dot_squared`: zero.

    Examples
    --------
    >>> energy_integral_residual()
    0
    """
    E = R.b_symbols()[4]
    return sp.simplify(_n(2 * (E - effective_potential()) / tilt_inertia() - R.theta_dot_squared()))
