r"""Equations of motion by the Lagrange–d'Alembert principle (paper, (1)–(12)).

With :math:`E_q = \frac{d}{dt}\frac{\partial L}{\partial \dot q} - \frac{\partial L}{\partial q}`
and the rolling constraint :math:`\dot x - \dot\psi\, r\, u = 0` (derived in
:mod:`.lagrangian`), the equations with multipliers :math:`\lambda = (\lambda_1, \lambda_2)` are

.. math::

    E_\theta = 0,\quad E_\varphi = 0,\quad E_\psi = -\lambda\cdot r u,\quad E_{x_i} = \lambda_i,

so :math:`\lambda = E_x` (the horizontal contact force) and the multiplier-free equations are
:math:`E_\theta = 0`, :math:`E_\varphi = 0`, :math:`E_\psi + r\,u\cdot E_x = 0` — the paper's
horizontal (4), (3) and vertical (1) equations. On the constraint (:math:`\dot x = \dot\psi r u`,
:math:`\ddot x = \frac{d}{dt}(\dot\psi r u)`) they are linear in :math:`\ddot\theta, \ddot\varphi,
\ddot\psi` and are solved explicitly.

Examples
--------
The upright thin disk (θ = π/2) rolling straight: θ̈ is -g/r times ... at rest it falls:

>>> acc = accelerations(dimensionless=True)
>>> acc[k.thetadd].subs({k.theta: sp.pi / 2, k.thetad: 0, k.phid: 0, k.psid: 0, k.e: 0})
0
"""

from __future__ import annotations

from functools import cache, partial

import sympy as sp

from ..errors import DerivationError
from . import kinematics as k
from ._trig import canonical
from .lagrangian import constraint_velocities, lagrangian

__all__ = [
    "accelerations",
    "constrained_equations",
    "contact_accelerations",
    "contact_force",
    "euler_lagrange",
]


_n = partial(canonical, angles=k.ANGLES)


@cache
def euler_lagrange() -> dict[sp.Symbol, sp.Expr]:
    r"""The Lagrange expressions :math:`E_q = \frac{d}{dt}L_{\dot q} - L_q` for q = θ, φ, ψ, x1, x2.

    Unconstrained: :math:`\dot x, \ddot x` are free symbols.

    Examples
    --------
    >>> sp.expand(euler_lagrange()[k.x1] - k.M * k.x1dd).has(k.x1dd)
    False
    """
    L = lagrangian()
    out = {}
    for q, qd in zip(k.COORDS, k.SPEEDS, strict=True):
        p = k.to_functions(sp.diff(L, qd))
        expr = k.to_symbols(p.diff(k.t)) - sp.diff(L, q)
        out[q] = _n(sp.expand(expr))
    return out


def _constraint_substitution() -> dict[sp.Symbol, sp.Expr]:
    cv = constraint_velocities()
    rep = dict(cv)
    for xd, xdd in ((k.x1d, k.x1dd), (k.x2d, k.x2dd)):
        rep[xdd] = _n(k.to_symbols(k.to_functions(cv[xd]).diff(k.t)))
    return rep


@cache
def multiplier_free_equations() -> dict[str, sp.Expr]:
    r"""The three equations without multipliers, velocities of x still free.

    Keys ``"theta"`` (:math:`E_\theta`), ``"phi"`` (:math:`E_\varphi`) and ``"psi"``
    (:math:`E_\psi + r\,u\cdot E_x`, the paper's vertical equation (1)).
    """
    E = euler_lagrange()
    u = k.u_vector()
    return {
        "theta": E[k.theta],
        "phi": E[k.phi],
        "psi": _n(E[k.psi] + k.r * (u[0] * E[k.x1] + u[1] * E[k.x2])),
    }


@cache
def constrained_equations() -> dict[str, sp.Expr]:
    """:func:`multiplier_free_equations` on the rolling constraint (no x velocities left).

    These are the paper's (16) (``"theta"``), (15) (``"phi"``) and (14) (``"psi"``), up to sign.
    """
    rep = _constraint_substitution()
    return {key: _n(sp.expand(v.subs(rep))) for key, v in multiplier_free_equations().items()}


@cache
def _accelerations_dimensional() -> dict[sp.Symbol, sp.Expr]:
    eqs = constrained_equations()
    unknowns = [k.thetadd, k.phidd, k.psidd]
    rows = [eqs["theta"], eqs["phi"], eqs["psi"]]
    Mm = sp.Matrix([[sp.diff(r_, a) for a in unknowns] for r_ in rows])
    rhs = sp.Matrix([-r_.subs(dict.fromkeys(unknowns, 0)) for r_ in rows])
    # the θ equation decouples (no φ̈, ψ̈); the (φ, ψ) block is 2x2
    if any(sp.expand(Mm[0, j]) != 0 or sp.expand(Mm[j, 0]) != 0 for j in (1, 2)):
        raise DerivationError("unexpected coupling of the tilt to precession and rolling")
    sol = {k.thetadd: _n(rhs[0] / Mm[0, 0])}
    B = Mm[1:, 1:]
    det = _n(B.det())
    adj = B.adjugate()
    for i, a in enumerate(unknowns[1:]):
        num = adj[i, 0] * rhs[1] + adj[i, 1] * rhs[2]
        sol[a] = _n(num / det)
    return sol


def accelerations(dimensionless: bool = False) -> dict[sp.Symbol, sp.Expr]:
    r"""Explicit :math:`\ddot\theta, \ddot\varphi, \ddot\psi` on the rolling constraint.

    Parameters
    ----------
    dimensionless : bool
        Set M = r = g = 1, I1 = alpha, I3 = beta (time in units of :math:`\sqrt{r/g}`).

    Returns
    -------
    dict
        ``{thetadd: ..., phidd: ..., psidd: ...}`` in the symbols of :mod:`.kinematics`.

    Examples
    --------
    Steady upright rolling of a thin disk is an equilibrium of the tilt:

    >>> acc = accelerations(dimensionless=True)
    >>> acc[k.phidd].subs({k.thetad: 0})
    0
    """
    sol = _accelerations_dimensional()
    if dimensionless:
        return {a: _n(v.subs(k.DIMENSIONLESS)) for a, v in sol.items()}
    return dict(sol)


def contact_accelerations(dimensionless: bool = False) -> dict[sp.Symbol, sp.Expr]:
    r""":math:`\ddot x_1, \ddot x_2` (the paper's :math:`\dot v_{11}, \dot v_{12}`, Eqs. (11)–(12)).

    The time derivative of the rolling constraint with ψ̈ from :func:`accelerations`.

    Examples
    --------
    With no tilt rate the rolling rate is steady, and the contact point turns with the precession:

    >>> acc = contact_accelerations(dimensionless=True)
    >>> sp.cancel(acc[k.x1dd].subs(k.thetad, 0))
    phid*psid*sin(phi)
    """
    rep = _constraint_substitution()
    acc = accelerations(dimensionless)
    out = {}
    for xdd in (k.x1dd, k.x2dd):
        v = rep[xdd].subs(acc)
        if dimensionless:
            v = v.subs(k.DIMENSIONLESS)
        out[xdd] = _n(v)
    return out


def contact_force(dimensionless: bool = False) -> sp.Matrix:
    r"""The multipliers :math:`\lambda_i = E_{x_i}` on the motion: the horizontal contact force."""
    E = euler_lagrange()
    rep = _constraint_substitution()
    acc = accelerations()
    lam = sp.Matrix([E[k.x1], E[k.x2]]).subs(rep).subs(acc)
    if dimensionless:
        lam = lam.subs(k.DIMENSIONLESS)
    return lam.applyfunc(_n)
