r"""Kinematics of the Euler's disk (paper, §2.2).

The configuration is :math:`q = (\theta, \varphi, \psi, x)`: tilt θ of the axis
:math:`z = A\mathbf e_3` from the vertical, azimuth φ of the horizontal tangent
:math:`u = (-\cos\varphi, -\sin\varphi, 0)`, rolling angle ψ (Euler's spin angle), and the
contact point
:math:`x = (x_1, x_2, 0)`. The attitude is the paper's rotation :math:`A(\theta, \varphi, \psi)`;
the spatial and body angular velocities are *computed* here from
:math:`\hat\omega = \dot A A^{-1}` and :math:`\hat\Omega = A^{-1}\dot A`, not copied.

Two representations are used: functions of the time symbol :data:`t` (for differentiation), and
plain symbols (``theta, thetad, thetadd, ...``) for algebra; :func:`to_symbols` maps the first to
the second.

Examples
--------
The body angular velocity has third component :math:`\dot\varphi\cos\theta + \dot\psi`:

>>> Om = body_angular_velocity()
>>> sp.expand(Om[2] - (phid * sp.cos(theta) + psid))
0
"""

from __future__ import annotations

from functools import cache

import sympy as sp

from ._trig import normal

__all__ = [
    "ANGLES",
    "A_matrix",
    "body_angular_velocity",
    "contact_point",
    "g",
    "hat",
    "spatial_angular_velocity",
    "t",
    "to_symbols",
    "u_vector",
    "unhat",
    "y_vector",
    "z_vector",
]

t = sp.Symbol("t", real=True)

# physical constants (the dimensionless derivation sets M = r = g = 1, I1 = alpha, I3 = beta)
M, r, g, I1, I3, e = sp.symbols("M r g I1 I3 e", positive=True)
alpha, beta = sp.symbols("alpha beta", positive=True)
gamma, delta = sp.symbols("gamma delta")
DIMENSIONLESS = {M: 1, r: 1, g: 1, I1: alpha, I3: beta}

theta, phi, psi, x1, x2 = sp.symbols("theta phi psi x1 x2", real=True)
thetad, phid, psid, x1d, x2d = sp.symbols("thetad phid psid x1d x2d", real=True)
thetadd, phidd, psidd, x1dd, x2dd = sp.symbols("thetadd phidd psidd x1dd x2dd", real=True)
ANGLES = (theta, phi, psi)
COORDS = (theta, phi, psi, x1, x2)
SPEEDS = (thetad, phid, psid, x1d, x2d)
ACCELS = (thetadd, phidd, psidd, x1dd, x2dd)

# the same coordinates as functions of time
TF = tuple(sp.Function(q.name, real=True)(t) for q in COORDS)


def to_symbols(expr: sp.Expr) -> sp.Expr:
    """Replace ``q(t), q'(t), q''(t)`` by the plain symbols ``q, qd, qdd``.

    Examples
    --------
    >>> th = TF[0]
    >>> to_symbols(sp.diff(sp.sin(th), t, 2))
    -thetad**2*sin(theta) + thetadd*cos(theta)
    """
    rep = {}
    for f, qd, qdd in zip(TF, SPEEDS, ACCELS, strict=True):
        rep[f.diff(t, 2)] = qdd
        rep[f.diff(t)] = qd
    expr = sp.sympify(expr).subs(rep)
    return expr.subs(dict(zip(TF, COORDS, strict=True)))


def to_functions(expr: sp.Expr) -> sp.Expr:
    """Inverse of :func:`to_symbols` for coordinates and speeds (for differentiation in t).

    Examples
    --------
    >>> sp.diff(to_functions(thetad * sp.sin(theta)), t) == to_functions(
    ...     sp.Symbol("x")).diff(t) + sp.diff(TF[0].diff(t) * sp.sin(TF[0]), t)
    True
    """
    rep = {}
    for f, q, qd in zip(TF, COORDS, SPEEDS, strict=True):
        rep[qd] = f.diff(t)
        rep[q] = f
    return sp.sympify(expr).xreplace(rep)


def hat(x: sp.Matrix) -> sp.Matrix:
    r"""The map :math:`\hat{}: \mathbb R^3 \to \mathfrak{so}(3)`, :math:`\hat x y = x \times y`.

    Examples
    --------
    >>> a, b = sp.Matrix([1, 2, 3]), sp.Matrix([4, 5, 6])
    >>> hat(a) * b == a.cross(b)
    True
    """
    return sp.Matrix([[0, -x[2], x[1]], [x[2], 0, -x[0]], [-x[1], x[0], 0]])


def unhat(m: sp.Matrix) -> sp.Matrix:
    """The vector of an antisymmetric 3x3 matrix (inverse of :func:`hat`).

    Examples
    --------
    >>> unhat(hat(sp.Matrix([1, 2, 3]))).T
    Matrix([[1, 2, 3]])
    """
    return sp.Matrix([m[2, 1], m[0, 2], m[1, 0]])


def A_matrix(th: sp.Expr = theta, ph: sp.Expr = phi, ps: sp.Expr = psi) -> sp.Matrix:
    r"""The paper's rotation :math:`A(\theta, \varphi, \psi)` (§2.2).

    Examples
    --------
    It is a rotation, and it is the identity at the initial position θ = 0, φ = π/2, ψ = π:

    >>> A = A_matrix()
    >>> sp.simplify(A.T * A) == sp.eye(3)
    True
    >>> A_matrix(0, sp.pi / 2, sp.pi) == sp.eye(3)
    True
    """
    st, ct = sp.sin(th), sp.cos(th)
    sf, cf = sp.sin(ph), sp.cos(ph)
    ss, cs = sp.sin(ps), sp.cos(ps)
    return sp.Matrix(
        [
            [-ct * cs * sf - cf * ss, ct * ss * sf - cf * cs, st * sf],
            [ct * cs * cf - sf * ss, -ct * ss * cf - cs * sf, -st * cf],
            [st * cs, -st * ss, ct],
        ]
    )


def _reduced(v: sp.Matrix) -> sp.Matrix:
    return v.applyfunc(lambda c: sp.factor_terms(_from_normal(normal(c, ANGLES))))


def _from_normal(expr: sp.Expr) -> sp.Expr:
    from ._trig import from_sc

    return from_sc(expr, ANGLES)


@cache
def spatial_angular_velocity() -> sp.Matrix:
    r"""ω from :math:`\hat\omega = \dot A A^{-1}` (in symbols ``theta, thetad, ...``).

    Examples
    --------
    >>> w = spatial_angular_velocity()
    >>> sp.expand(w[2] - (phid + psid * sp.cos(theta)))
    0
    """
    A = A_matrix(*TF[:3])
    W = to_symbols(A.diff(t) * A.T)
    return _reduced(unhat(W))


@cache
def body_angular_velocity() -> sp.Matrix:
    r"""Ω from :math:`\hat\Omega = A^{-1}\dot A` (in symbols).

    Examples
    --------
    >>> Om = body_angular_velocity()
    >>> sp.expand(Om[0] - (-thetad * sp.sin(psi) + phid * sp.cos(psi) * sp.sin(theta)))
    0
    """
    A = A_matrix(*TF[:3])
    W = to_symbols(A.T * A.diff(t))
    return _reduced(unhat(W))


def z_vector() -> sp.Matrix:
    r"""The symmetry axis :math:`z = A\mathbf e_3`.

    Examples
    --------
    >>> z_vector().T
    Matrix([[sin(phi)*sin(theta), -sin(theta)*cos(phi), cos(theta)]])
    """
    return A_matrix()[:, 2]


def u_vector() -> sp.Matrix:
    r"""The horizontal unit tangent at the contact, :math:`u = (-\cos\varphi, -\sin\varphi, 0)`."""
    return sp.Matrix([-sp.cos(phi), -sp.sin(phi), 0])


def y_vector() -> sp.Matrix:
    r"""The unit vector from the contact to the centre of the contact face, :math:`y = u\times z`.

    Examples
    --------
    It points upwards (:math:`y_3 = \sin\theta > 0`) and completes :math:`u = z \times y`:

    >>> y = y_vector()
    >>> y[2]
    sin(theta)
    >>> sp.simplify(z_vector().cross(y) - u_vector())
    Matrix([
    [0],
    [0],
    [0]])
    """
    return _reduced(u_vector().cross(z_vector()))


def contact_point() -> sp.Matrix:
    """The contact point :math:`x = (x_1, x_2, 0)` on the plane."""
    return sp.Matrix([x1, x2, 0])
