r"""The Lagrangian of the Euler's disk from the rigid body, and the rolling constraint (§2.3).

Kinetic energy of a body with :math:`I_1 = I_2` about its centre of mass :math:`\tilde w`:

.. math::

    T = \tfrac12 I_1 |\dot z|^2 + \tfrac12 I_3 (\Omega^3)^2 + \tfrac12 M |\dot{\tilde w}|^2,
    \qquad \tilde w = x + r y + \tfrac{r e}{2} z, \qquad V = M g \tilde w_3,

(:math:`|\dot z|^2 = (\Omega^1)^2 + (\Omega^2)^2` since :math:`\dot z = \omega\times z`).

The rolling constraint is *derived*: the material point of the rim that touches the plane has
velocity :math:`\dot{\tilde w} + \omega \times (x - \tilde w)`; setting it to zero gives two
horizontal conditions (the vertical component vanishes identically), which are then compared
with the paper's :math:`\dot x = \dot\psi\, r\, u`.

Examples
--------
>>> res = contact_velocity()
>>> [sp.simplify(c) for c in rolling_residual()]
[0, 0, 0]
"""

from __future__ import annotations

from functools import cache, partial

import sympy as sp

from ..errors import DerivationError
from . import kinematics as k
from ._trig import canonical

__all__ = [
    "centre_of_mass",
    "constraint_velocities",
    "contact_velocity",
    "energy",
    "kinetic_energy",
    "lagrangian",
    "potential_energy",
    "rolling_residual",
]


_n = partial(canonical, angles=k.ANGLES)


def centre_of_mass() -> sp.Matrix:
    r""":math:`\tilde w = x + r y + (r e/2) z`.

    Examples
    --------
    >>> centre_of_mass()[2]
    e*r*cos(theta)/2 + r*sin(theta)
    """
    return k.contact_point() + k.r * k.y_vector() + k.r * k.e / 2 * k.z_vector()


def _velocity(v: sp.Matrix) -> sp.Matrix:
    return k.to_symbols(k.to_functions(v).diff(k.t))


@cache
def kinetic_energy() -> sp.Expr:
    r"""T of the free rigid body in the coordinates (θ, φ, ψ, x) (no constraint used).

    Examples
    --------
    At rest but spinning about the axis, T is ½ I3 ψ̇² plus the centre-of-mass motion:

    >>> T = kinetic_energy().subs({k.thetad: 0, k.phid: 0, k.x1d: 0, k.x2d: 0})
    >>> T
    I3*psid**2/2
    """
    zd = _velocity(k.z_vector())
    Om3 = k.body_angular_velocity()[2]
    wd = _velocity(centre_of_mass())
    T = k.I1 / 2 * zd.dot(zd) + k.I3 / 2 * Om3**2 + k.M / 2 * wd.dot(wd)
    return _n(sp.expand(T))


def potential_energy() -> sp.Expr:
    r""":math:`V = M g \tilde w_3 = M g r (\sin\theta + \tfrac e2 \cos\theta)`.

    Examples
    --------
    >>> potential_energy()
    M*e*g*r*cos(theta)/2 + M*g*r*sin(theta)
    """
    return sp.expand(k.M * k.g * centre_of_mass()[2])


def lagrangian() -> sp.Expr:
    """L = T - V (unconstrained, in the symbols of :mod:`.kinematics`)."""
    return kinetic_energy() - potential_energy()


@cache
def contact_velocity(raw: bool = False) -> sp.Matrix:
    r"""Velocity of the contact material point, :math:`\dot{\tilde w} + \omega\times(x-\tilde w)`.

    Examples
    --------
    The vertical component vanishes identically: the contact point stays on the plane.

    >>> contact_velocity()[2]
    0
    """
    w = centre_of_mass()
    if raw:  # ω straight from A'A^T, nothing simplified (for numeric checks)
        A = k.A_matrix(*k.TF[:3])
        om = k.unhat(k.to_symbols(A.diff(k.t) * A.T))
        return _velocity(w) + om.cross(k.contact_point() - w)
    v = _velocity(w) + k.spatial_angular_velocity().cross(k.contact_point() - w)
    return v.applyfunc(_n)


@cache
def constraint_velocities() -> dict[sp.Symbol, sp.Expr]:
    r"""Solve :func:`contact_velocity` = 0 for :math:`\dot x_1, \dot x_2`.

    Examples
    --------
    >>> constraint_velocities()
    {x1d: -psid*r*cos(phi), x2d: -psid*r*sin(phi)}
    """
    v = contact_velocity()
    sol = sp.solve([v[0], v[1]], [k.x1d, k.x2d], dict=True)
    if len(sol) != 1:
        raise DerivationError("the rolling constraint does not fix the contact velocity")
    return {q: _n(sol[0][q]) for q in (k.x1d, k.x2d)}


def rolling_residual() -> sp.Matrix:
    r"""The derived contact velocity minus the paper's :math:`\dot x = \dot\psi r u` (Eq. 2).

    Zero means the paper's constraint (2) is exactly the no-slip condition.
    """
    cv = constraint_velocities()
    paper = k.psid * k.r * k.u_vector()
    return sp.Matrix([cv[k.x1d] - paper[0], cv[k.x2d] - paper[1], 0])


def energy(constrained: bool = True) -> sp.Expr:
    r"""Total energy T + V; with `constrained`, :math:`\dot x` eliminated by the rolling constraint.

    Examples
    --------
    The tilt rate does not couple to the precession and rolling rates:

    >>> E = energy()
    >>> sp.expand(sp.diff(E, k.thetad, k.phid)), sp.expand(sp.diff(E, k.thetad, k.psid))
    (0, 0)
    """
    E = kinetic_energy() + potential_energy()
    if constrained:
        E = E.subs(constraint_velocities())
    return _n(sp.expand(E))
