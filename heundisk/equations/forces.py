r"""The contact force that keeps the disk rolling: normal force N and horizontal friction F_h.

The plane pushes on the rim at the contact point x with a force :math:`F = F_h + N\mathbf e_3`.
Newton's law for the centre of mass :math:`\tilde w` (:mod:`.lagrangian`) gives both parts:

* the vertical one, :math:`N = M g + M\,\ddot{\tilde w}_3`, with
  :math:`\tilde w_3 = r(\sin\theta + \tfrac e2\cos\theta)` differentiated twice in time and θ̈
  from the Lagrange–d'Alembert equations (:func:`heundisk.equations.motion.accelerations`);
* the horizontal one is the multiplier of the rolling constraint,
  :math:`F_h = \lambda = E_x` (:func:`heundisk.equations.motion.contact_force`).

The horizontal part is written in the frame that turns with the disk: along the rolling
direction :math:`u = (-\cos\varphi, -\sin\varphi, 0)` and along the horizontal projection of
the axis, :math:`n = \mathbf e_3\times u = (\sin\varphi, -\cos\varphi, 0)`; in that frame it does
not depend on φ (checked). The rolling model holds while N ≥ 0 and the friction coefficient of
the table is at least :math:`|F_h|/N`.

:func:`torque_residual` is the independent check: Euler's law for the angular momentum about
the centre of mass, :math:`\dot L = (x - \tilde w)\times F`, holds with these N and F_h on every
state (it fails for a wrong sign or a missing term in either).

Examples
--------
At rest (all rates zero) the table carries the weight and no friction is needed:

>>> N = normal_force()
>>> N.subs({k.thetad: 0, k.phid: 0, k.psid: 0}).subs(k.e, 0).subs(k.theta, sp.pi / 2)
1
"""

from __future__ import annotations

from functools import cache, partial
from pathlib import Path

import sympy as sp

from ..errors import DerivationError
from . import kinematics as k
from ._trig import canonical
from .lagrangian import centre_of_mass
from .motion import accelerations, contact_force
from .stamp import digest_line

__all__ = [
    "NUMERIC_PATH",
    "friction_force",
    "generate_source",
    "normal_force",
    "torque_residual",
    "write_numeric",
]

NUMERIC_PATH = Path(__file__).with_name("_numeric_forces.py")


_n = partial(canonical, angles=k.ANGLES)


@cache
def normal_force() -> sp.Expr:
    r"""N(θ, θ̇, φ̇, ψ̇) in units of M g (dimensionless).

    Examples
    --------
    A disk rocking about its rim with no precession or rolling (θ̇ ≠ 0, e = 0) at θ = π/2:
    the centripetal acceleration of the centre of mass unloads the table by θ̇²:

    >>> N = normal_force().subs({k.phid: 0, k.psid: 0, k.e: 0, k.theta: sp.pi / 2})
    >>> sp.cancel(N)
    1 - thetad**2
    """
    h = centre_of_mass()[2].subs(k.DIMENSIONLESS)
    th = k.TF[0]
    hdd = k.to_symbols(sp.diff(h.subs(k.theta, th), k.t, 2))
    acc = accelerations(dimensionless=True)
    return _n(sp.expand(1 + hdd.subs(acc)))


@cache
def friction_force() -> tuple[sp.Expr, sp.Expr]:
    r"""(F_u, F_n): the horizontal contact force along u and along n, in units of M g.

    Raises
    ------
    DerivationError
        If a component depends on φ (it does not: the motion is invariant under rotations).

    Examples
    --------
    Steady upright rolling of a thin disk needs no friction (shown with the generated numpy
    form of these expressions, :mod:`heundisk.equations._numeric_forces`; deriving them takes
    seconds):

    >>> from heundisk.equations._numeric_forces import friction_force_np
    >>> upright = (1.5707963267948966, 0, 0, 2, 0.25, 0.5, 0)  # theta, rates, alpha, beta, e
    >>> [float(abs(f)) < 1e-15 for f in friction_force_np(*upright)]
    [True, True]
    """
    lam = contact_force(dimensionless=True)
    u = k.u_vector()
    nvec = sp.Matrix([sp.sin(k.phi), -sp.cos(k.phi), 0])
    out = []
    for d in (u, nvec):
        c = _n(sp.expand(lam[0] * d[0] + lam[1] * d[1]))
        if c.has(k.phi):
            raise DerivationError("the friction force depends on the azimuth")
        out.append(c)
    return out[0], out[1]


def torque_residual(
    normal: sp.Expr | None = None, friction: tuple[sp.Expr, sp.Expr] | None = None
) -> sp.Matrix:
    r""":math:`\dot L - (x - \tilde w)\times F` on the motion, as a function of the state.

    L is the angular momentum about the centre of mass, :math:`I_1\omega + (I_3 - I_1)
    (\omega\cdot z) z`, differentiated in time with the accelerations of
    :func:`~heundisk.equations.motion.accelerations`; F is :func:`friction_force` plus
    :func:`normal_force`. The residual is identically zero; it is returned unsimplified (a
    test evaluates it at random states, which is fast and just as discriminating).

    Parameters
    ----------
    normal, friction : sympy expressions, optional
        Replace N or (F_u, F_n) (a test puts in a wrong one to see the check fail).
    """
    sub = k.DIMENSIONLESS
    w = k.spatial_angular_velocity().subs(sub)
    z = k.z_vector()
    L = sp.Matrix(k.alpha * w + (k.beta - k.alpha) * (w.dot(z)) * z)
    Lf = k.to_functions(L)
    Ld = k.to_symbols(Lf.diff(k.t))
    acc = accelerations(dimensionless=True)
    Ld = Ld.subs(acc)
    Fu, Fn = friction_force() if friction is None else friction
    N = normal_force() if normal is None else normal
    u = k.u_vector()
    nvec = sp.Matrix([sp.sin(k.phi), -sp.cos(k.phi), 0])
    F = Fu * u + Fn * nvec + sp.Matrix([0, 0, N])
    arm = (k.contact_point() - centre_of_mass()).subs(sub)
    return Ld - arm.cross(F)


def generate_source() -> str:
    """The text of ``_numeric_forces.py``: N, F_u, F_n as numpy and mpmath functions.

    Returns
    -------
    str
        Python source importing only numpy and mpmath.
    """
    from .codegen import _function

    Fu, Fn = friction_force()
    args = "theta, thetad, phid, psid, alpha, beta, e"
    specs = [
        ("normal_force", [normal_force()], "Normal force N in units of M g."),
        (
            "friction_force",
            [Fu, Fn],
            "(F_u, F_n): horizontal contact force along u and along n = e3 x u, units of M g.",
        ),
    ]
    names = [f'    "{n}_{kind}",' for n, *_ in specs for kind in ("np", "mp")]
    parts = [_HEADER.format(names="\n".join(sorted(names)))]
    for name, outs, doc in specs:
        for kind in ("np", "mp"):
            parts.append("\n\n" + _function(name, args, [], outs, doc, kind))
    parts.append("\n\n" + digest_line())
    return "".join(parts)


def write_numeric(path: Path | None = None) -> Path:
    """Write :func:`generate_source` to `path` (default: the package's ``_numeric_forces.py``)."""
    path = NUMERIC_PATH if path is None else Path(path)
    path.write_text(generate_source())
    return path


_HEADER = '''"""Contact forces of the rolling disk -- GENERATED, do not edit.

Written by ``scripts/generate_numeric_forces.py`` from :mod:`heundisk.equations.forces`.
Dimensionless: forces in units of M g, rates in sqrt(g/r). Arguments: tilt theta, tilt rate
thetad, precession rate phid = b, rolling rate psid = v0, and the disk's alpha, beta, e.
"""

# ruff: noqa: E501

import mpmath
import numpy

__all__ = [
{names}
]
'''
