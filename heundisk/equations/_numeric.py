"""Numeric right-hand sides of the Euler's disk -- GENERATED, do not edit.

Written by ``scripts/generate_numeric.py`` from the sympy derivation in
:mod:`heundisk.equations` (see :mod:`heundisk.equations.codegen`). Dimensionless units: lengths
in units of the rim radius r, time in units of sqrt(r/g), mass M = 1; alpha = I1/(M r^2),
beta = I3/(M r^2), e = thickness/r.

State in time: y = (theta, phi, psi, thetad, phid, psid, x1, x2), with the contact point's
velocity (x1d, x2d) appended for motion_rhs and contact_kinematics. In theta: b = dphi/dt,
v0 = dpsi/dt as functions of theta. The ``_np`` functions vectorize over numpy arrays; the
``_mp`` functions use mpmath functions at the precision of the caller's context; the ``_arb``
functions (the system in theta only) take python-flint ``arb`` balls or ``arb_series`` power
series at flint's current precision.

Examples
--------
v0_from_db inverts db_from_v0, at the caller's precision:

>>> import mpmath
>>> with mpmath.workdps(40):
...     a, b_, e = mpmath.mpf(7) / 27, mpmath.mpf(1) / 2, mpmath.mpf(1) / 3
...     db = db_from_v0_mp(mpmath.mpf("0.7"), mpmath.mpf(1), mpmath.mpf(3), a, b_, e)
...     v0 = v0_from_db_mp(mpmath.mpf("0.7"), mpmath.mpf(1), db, a, b_, e)
...     abs(v0 - 3) < mpmath.mpf(10) ** -38
True
"""

# ruff: noqa: E501

from fractions import Fraction

import flint
import mpmath
import numpy

__all__ = [
    "contact_acceleration_mp",
    "contact_acceleration_np",
    "contact_kinematics_mp",
    "contact_kinematics_np",
    "contact_velocity_residual_mp",
    "contact_velocity_residual_np",
    "db_from_v0_arb",
    "db_from_v0_mp",
    "db_from_v0_np",
    "energy_arb",
    "energy_mp",
    "energy_np",
    "motion_rhs_mp",
    "motion_rhs_np",
    "theta_coefficients_q",
    "theta_dot_sq_mp",
    "theta_dot_sq_np",
    "theta_rhs_arb",
    "theta_rhs_mp",
    "theta_rhs_np",
    "time_rhs_mp",
    "time_rhs_np",
    "v0_from_db_arb",
    "v0_from_db_mp",
    "v0_from_db_np",
]


def theta_rhs_np(theta, b, v0, alpha, beta, e):
    """(db/dtheta, dv0/dtheta): the explicit solution of (17)-(18)."""
    st = numpy.sin(theta)
    ct = numpy.cos(theta)
    _c0 = 2*v0
    _c1 = _c0*beta
    _c2 = 4*alpha
    _c3 = b*ct
    _c4 = 2*_c3
    _c5 = e*st
    _c6 = beta**2
    _c7 = _c2*beta
    _c8 = beta*e**2
    _c9 = 1/(st*(_c2 + _c7 + _c8))
    _c10 = 8*alpha*b
    _c11 = 4*b
    _c12 = _c11*beta
    _c13 = 4*ct*v0
    _c14 = _c11*_c6
    _c15 = _c8*b
    _c16 = st**2
    return (-2*_c9*(-_c0*_c6 - _c1 + _c2*_c3 + _c3*_c7 + _c3*_c8 - _c4*_c6 - _c4*beta + _c5*b*beta), _c9*(_c1*_c5 + _c10*beta + _c10 + _c12*_c16 + _c12*_c5*ct - _c12 - _c13*_c6 - _c13*beta + _c14*_c16 - _c14 - _c15*_c16 + 2*_c15 - _c16*_c7*b))


def theta_rhs_mp(theta, b, v0, alpha, beta, e):
    """(db/dtheta, dv0/dtheta): the explicit solution of (17)-(18)."""
    st = mpmath.sin(theta)
    ct = mpmath.cos(theta)
    _c0 = 2*v0
    _c1 = _c0*beta
    _c2 = 4*alpha
    _c3 = b*ct
    _c4 = 2*_c3
    _c5 = e*st
    _c6 = beta**2
    _c7 = _c2*beta
    _c8 = beta*e**2
    _c9 = 1/(st*(_c2 + _c7 + _c8))
    _c10 = 8*alpha*b
    _c11 = 4*b
    _c12 = _c11*beta
    _c13 = 4*ct*v0
    _c14 = _c11*_c6
    _c15 = _c8*b
    _c16 = st**2
    return (-2*_c9*(-_c0*_c6 - _c1 + _c2*_c3 + _c3*_c7 + _c3*_c8 - _c4*_c6 - _c4*beta + _c5*b*beta), _c9*(_c1*_c5 + _c10*beta + _c10 + _c12*_c16 + _c12*_c5*ct - _c12 - _c13*_c6 - _c13*beta + _c14*_c16 - _c14 - _c15*_c16 + 2*_c15 - _c16*_c7*b))


def theta_rhs_arb(theta, b, v0, alpha, beta, e):
    """(db/dtheta, dv0/dtheta): the explicit solution of (17)-(18)."""
    st = theta.sin()
    ct = theta.cos()
    _c0 = 2*v0
    _c1 = _c0*beta
    _c2 = 4*alpha
    _c3 = b*ct
    _c4 = 2*_c3
    _c5 = e*st
    _c6 = beta**2
    _c7 = _c2*beta
    _c8 = beta*e**2
    _c9 = 1/(st*(_c2 + _c7 + _c8))
    _c10 = 8*alpha*b
    _c11 = 4*b
    _c12 = _c11*beta
    _c13 = 4*ct*v0
    _c14 = _c11*_c6
    _c15 = _c8*b
    _c16 = st**2
    return (-2*_c9*(-_c0*_c6 - _c1 + _c2*_c3 + _c3*_c7 + _c3*_c8 - _c4*_c6 - _c4*beta + _c5*b*beta), _c9*(_c1*_c5 + _c10*beta + _c10 + _c12*_c16 + _c12*_c5*ct - _c12 - _c13*_c6 - _c13*beta + _c14*_c16 - _c14 - _c15*_c16 + 2*_c15 - _c16*_c7*b))


def v0_from_db_np(theta, b, db, alpha, beta, e):
    """v0 = dpsi/dt from (theta, b, db/dtheta), the first row of the (b, v0) system."""
    st = numpy.sin(theta)
    ct = numpy.cos(theta)
    _c0 = b*ct
    _c1 = 8*_c0*alpha
    _c2 = db*st
    _c3 = _c2*alpha
    _c4 = 4*beta
    _c5 = beta*e**2
    return ((1/4))*(-_c0*_c4 + 2*_c0*_c5 - 4*_c0*beta**2 + _c1*beta + _c1 + _c2*_c5 + _c3*_c4 + 4*_c3 + 2*b*beta*e*st)/(beta*(beta + 1))


def v0_from_db_mp(theta, b, db, alpha, beta, e):
    """v0 = dpsi/dt from (theta, b, db/dtheta), the first row of the (b, v0) system."""
    st = mpmath.sin(theta)
    ct = mpmath.cos(theta)
    _c0 = b*ct
    _c1 = 8*_c0*alpha
    _c2 = db*st
    _c3 = _c2*alpha
    _c4 = 4*beta
    _c5 = beta*e**2
    return ((mpmath.mpf(1)/4))*(-_c0*_c4 + 2*_c0*_c5 - 4*_c0*beta**2 + _c1*beta + _c1 + _c2*_c5 + _c3*_c4 + 4*_c3 + 2*b*beta*e*st)/(beta*(beta + 1))


def v0_from_db_arb(theta, b, db, alpha, beta, e):
    """v0 = dpsi/dt from (theta, b, db/dtheta), the first row of the (b, v0) system."""
    st = theta.sin()
    ct = theta.cos()
    _c0 = b*ct
    _c1 = 8*_c0*alpha
    _c2 = db*st
    _c3 = _c2*alpha
    _c4 = 4*beta
    _c5 = beta*e**2
    return ((flint.arb(1)/4))*(-_c0*_c4 + 2*_c0*_c5 - 4*_c0*beta**2 + _c1*beta + _c1 + _c2*_c5 + _c3*_c4 + 4*_c3 + 2*b*beta*e*st)/(beta*(beta + 1))


def db_from_v0_np(theta, b, v0, alpha, beta, e):
    """db/dtheta from (theta, b, v0); the inverse of v0_from_db."""
    st = numpy.sin(theta)
    ct = numpy.cos(theta)
    _c0 = 4*alpha
    _c1 = _c0*beta
    _c2 = beta*e**2
    _c3 = 2*v0
    _c4 = b*ct
    _c5 = 2*_c4
    _c6 = beta**2
    return -2*(_c0*_c4 + _c1*_c4 + _c2*_c4 - _c3*_c6 - _c3*beta - _c5*_c6 - _c5*beta + b*beta*e*st)/(st*(_c0 + _c1 + _c2))


def db_from_v0_mp(theta, b, v0, alpha, beta, e):
    """db/dtheta from (theta, b, v0); the inverse of v0_from_db."""
    st = mpmath.sin(theta)
    ct = mpmath.cos(theta)
    _c0 = 4*alpha
    _c1 = _c0*beta
    _c2 = beta*e**2
    _c3 = 2*v0
    _c4 = b*ct
    _c5 = 2*_c4
    _c6 = beta**2
    return -2*(_c0*_c4 + _c1*_c4 + _c2*_c4 - _c3*_c6 - _c3*beta - _c5*_c6 - _c5*beta + b*beta*e*st)/(st*(_c0 + _c1 + _c2))


def db_from_v0_arb(theta, b, v0, alpha, beta, e):
    """db/dtheta from (theta, b, v0); the inverse of v0_from_db."""
    st = theta.sin()
    ct = theta.cos()
    _c0 = 4*alpha
    _c1 = _c0*beta
    _c2 = beta*e**2
    _c3 = 2*v0
    _c4 = b*ct
    _c5 = 2*_c4
    _c6 = beta**2
    return -2*(_c0*_c4 + _c1*_c4 + _c2*_c4 - _c3*_c6 - _c3*beta - _c5*_c6 - _c5*beta + b*beta*e*st)/(st*(_c0 + _c1 + _c2))


def time_rhs_np(t, y, alpha, beta, e):
    """dy/dt for y = (theta, phi, psi, thetad, phid, psid, x1, x2): Eqs. (5)-(10) and the rolling constraint (2)."""
    theta, phi, psi, thetad, phid, psid, x1, x2 = (y[i] for i in range(8))
    st = numpy.sin(theta)
    ct = numpy.cos(theta)
    sf = numpy.sin(phi)
    cf = numpy.cos(phi)
    _c0 = 4*alpha
    _c1 = e**2
    _c2 = 4*ct
    _c3 = 2*e
    _c4 = _c3*st
    _c5 = 4*phid
    _c6 = psid*st
    _c7 = phid**2
    _c8 = _c5*beta
    _c9 = ct*phid
    _c10 = _c7*st
    _c11 = _c10*_c2
    _c12 = _c10*ct
    _c13 = st**2
    _c14 = 2*psid
    _c15 = 2*_c9
    _c16 = beta*e*phid*st
    _c17 = beta**2
    _c18 = _c0*beta
    _c19 = _c1*beta
    _c20 = thetad/(st*(_c0 + _c18 + _c19))
    _c21 = 8*alpha*phid
    _c22 = _c2*psid
    _c23 = _c17*_c5
    _c24 = _c19*phid
    return (thetad, phid, psid, -(-_c0*_c12 - _c1*_c12 + _c11*beta + _c11 - 4*_c13*_c7*e + _c2 + _c3*_c7 + _c3*_c9*psid - _c4 + _c5*_c6 + _c6*_c8)/(_c0 + _c1 + 4), -2*_c20*(_c0*_c9 - _c14*_c17 - _c14*beta - _c15*_c17 - _c15*beta + _c16 + _c18*_c9 + _c19*_c9), _c20*(-_c13*_c18*phid + _c13*_c23 - _c13*_c24 + _c13*_c8 + _c16*_c2 - _c17*_c22 + _c21*beta + _c21 - _c22*beta - _c23 + 2*_c24 + _c4*beta*psid - _c8), -cf*psid, -psid*sf)


def time_rhs_mp(t, y, alpha, beta, e):
    """dy/dt for y = (theta, phi, psi, thetad, phid, psid, x1, x2): Eqs. (5)-(10) and the rolling constraint (2)."""
    theta, phi, psi, thetad, phid, psid, x1, x2 = (y[i] for i in range(8))
    st = mpmath.sin(theta)
    ct = mpmath.cos(theta)
    sf = mpmath.sin(phi)
    cf = mpmath.cos(phi)
    _c0 = 4*alpha
    _c1 = e**2
    _c2 = 4*ct
    _c3 = 2*e
    _c4 = _c3*st
    _c5 = 4*phid
    _c6 = psid*st
    _c7 = phid**2
    _c8 = _c5*beta
    _c9 = ct*phid
    _c10 = _c7*st
    _c11 = _c10*_c2
    _c12 = _c10*ct
    _c13 = st**2
    _c14 = 2*psid
    _c15 = 2*_c9
    _c16 = beta*e*phid*st
    _c17 = beta**2
    _c18 = _c0*beta
    _c19 = _c1*beta
    _c20 = thetad/(st*(_c0 + _c18 + _c19))
    _c21 = 8*alpha*phid
    _c22 = _c2*psid
    _c23 = _c17*_c5
    _c24 = _c19*phid
    return (thetad, phid, psid, -(-_c0*_c12 - _c1*_c12 + _c11*beta + _c11 - 4*_c13*_c7*e + _c2 + _c3*_c7 + _c3*_c9*psid - _c4 + _c5*_c6 + _c6*_c8)/(_c0 + _c1 + 4), -2*_c20*(_c0*_c9 - _c14*_c17 - _c14*beta - _c15*_c17 - _c15*beta + _c16 + _c18*_c9 + _c19*_c9), _c20*(-_c13*_c18*phid + _c13*_c23 - _c13*_c24 + _c13*_c8 + _c16*_c2 - _c17*_c22 + _c21*beta + _c21 - _c22*beta - _c23 + 2*_c24 + _c4*beta*psid - _c8), -cf*psid, -psid*sf)


def motion_rhs_np(t, y, alpha, beta, e):
    """dy/dt for y = (theta, phi, psi, thetad, phid, psid, x1, x2, x1d, x2d): Eqs. (5)-(12); the contact point's velocity is a state, integrated from (11)-(12) (the rolling constraint (2) only gives its initial value)."""
    theta, phi, psi, thetad, phid, psid, x1, x2, x1d, x2d = (y[i] for i in range(10))
    st = numpy.sin(theta)
    ct = numpy.cos(theta)
    sf = numpy.sin(phi)
    cf = numpy.cos(phi)
    _c0 = 4*alpha
    _c1 = e**2
    _c2 = 4*ct
    _c3 = 2*e
    _c4 = _c3*st
    _c5 = 4*phid
    _c6 = psid*st
    _c7 = phid**2
    _c8 = _c5*beta
    _c9 = ct*phid
    _c10 = _c7*st
    _c11 = _c10*_c2
    _c12 = _c10*ct
    _c13 = st**2
    _c14 = 2*psid
    _c15 = 2*_c9
    _c16 = beta*e*phid*st
    _c17 = beta**2
    _c18 = _c0*beta
    _c19 = _c1*beta
    _c20 = 1/(st*(_c0 + _c18 + _c19))
    _c21 = _c20*thetad
    _c22 = 8*alpha*phid
    _c23 = _c22*beta
    _c24 = _c2*psid
    _c25 = _c24*beta
    _c26 = _c17*_c5
    _c27 = _c4*beta*psid
    _c28 = _c19*phid
    _c29 = 2*_c28
    _c30 = _c13*_c8
    _c31 = _c17*_c24
    _c32 = _c16*_c2
    _c33 = _c18*phid
    _c34 = _c13*_c33
    _c35 = _c13*_c26
    _c36 = _c13*_c28
    _c37 = cf*thetad
    _c38 = _c6*sf
    _c39 = _c0*phid
    _c40 = sf*thetad
    _c41 = _c6*cf
    return (thetad, phid, psid, -(-_c0*_c12 - _c1*_c12 + _c11*beta + _c11 - 4*_c13*_c7*e + _c2 + _c3*_c7 + _c3*_c9*psid - _c4 + _c5*_c6 + _c6*_c8)/(_c0 + _c1 + 4), -2*_c21*(_c0*_c9 - _c14*_c17 - _c14*beta - _c15*_c17 - _c15*beta + _c16 + _c18*_c9 + _c19*_c9), _c21*(_c22 + _c23 - _c25 - _c26 + _c27 + _c29 + _c30 - _c31 + _c32 - _c34 + _c35 - _c36 - _c8), x1d, x2d, _c20*(-_c22*_c37 - _c23*_c37 + _c25*_c37 + _c26*_c37 - _c27*_c37 + _c28*_c38 - _c29*_c37 - _c30*_c37 + _c31*_c37 - _c32*_c37 + _c33*_c38 + _c34*_c37 - _c35*_c37 + _c36*_c37 + _c37*_c8 + _c38*_c39), -_c20*(_c22*_c40 + _c23*_c40 - _c25*_c40 - _c26*_c40 + _c27*_c40 + _c28*_c41 + _c29*_c40 + _c30*_c40 - _c31*_c40 + _c32*_c40 + _c33*_c41 - _c34*_c40 + _c35*_c40 - _c36*_c40 + _c39*_c41 - _c40*_c8))


def motion_rhs_mp(t, y, alpha, beta, e):
    """dy/dt for y = (theta, phi, psi, thetad, phid, psid, x1, x2, x1d, x2d): Eqs. (5)-(12); the contact point's velocity is a state, integrated from (11)-(12) (the rolling constraint (2) only gives its initial value)."""
    theta, phi, psi, thetad, phid, psid, x1, x2, x1d, x2d = (y[i] for i in range(10))
    st = mpmath.sin(theta)
    ct = mpmath.cos(theta)
    sf = mpmath.sin(phi)
    cf = mpmath.cos(phi)
    _c0 = 4*alpha
    _c1 = e**2
    _c2 = 4*ct
    _c3 = 2*e
    _c4 = _c3*st
    _c5 = 4*phid
    _c6 = psid*st
    _c7 = phid**2
    _c8 = _c5*beta
    _c9 = ct*phid
    _c10 = _c7*st
    _c11 = _c10*_c2
    _c12 = _c10*ct
    _c13 = st**2
    _c14 = 2*psid
    _c15 = 2*_c9
    _c16 = beta*e*phid*st
    _c17 = beta**2
    _c18 = _c0*beta
    _c19 = _c1*beta
    _c20 = 1/(st*(_c0 + _c18 + _c19))
    _c21 = _c20*thetad
    _c22 = 8*alpha*phid
    _c23 = _c22*beta
    _c24 = _c2*psid
    _c25 = _c24*beta
    _c26 = _c17*_c5
    _c27 = _c4*beta*psid
    _c28 = _c19*phid
    _c29 = 2*_c28
    _c30 = _c13*_c8
    _c31 = _c17*_c24
    _c32 = _c16*_c2
    _c33 = _c18*phid
    _c34 = _c13*_c33
    _c35 = _c13*_c26
    _c36 = _c13*_c28
    _c37 = cf*thetad
    _c38 = _c6*sf
    _c39 = _c0*phid
    _c40 = sf*thetad
    _c41 = _c6*cf
    return (thetad, phid, psid, -(-_c0*_c12 - _c1*_c12 + _c11*beta + _c11 - 4*_c13*_c7*e + _c2 + _c3*_c7 + _c3*_c9*psid - _c4 + _c5*_c6 + _c6*_c8)/(_c0 + _c1 + 4), -2*_c21*(_c0*_c9 - _c14*_c17 - _c14*beta - _c15*_c17 - _c15*beta + _c16 + _c18*_c9 + _c19*_c9), _c21*(_c22 + _c23 - _c25 - _c26 + _c27 + _c29 + _c30 - _c31 + _c32 - _c34 + _c35 - _c36 - _c8), x1d, x2d, _c20*(-_c22*_c37 - _c23*_c37 + _c25*_c37 + _c26*_c37 - _c27*_c37 + _c28*_c38 - _c29*_c37 - _c30*_c37 + _c31*_c37 - _c32*_c37 + _c33*_c38 + _c34*_c37 - _c35*_c37 + _c36*_c37 + _c37*_c8 + _c38*_c39), -_c20*(_c22*_c40 + _c23*_c40 - _c25*_c40 - _c26*_c40 + _c27*_c40 + _c28*_c41 + _c29*_c40 + _c30*_c40 - _c31*_c40 + _c32*_c40 + _c33*_c41 - _c34*_c40 + _c35*_c40 - _c36*_c40 + _c39*_c41 - _c40*_c8))


def contact_kinematics_np(y, alpha, beta, e):
    """(v_cm, omega, x - w): velocity of the centre of mass, spatial angular velocity and the contact point relative to the centre of mass (3 components each), for y = (theta, phi, psi, thetad, phid, psid, x1, x2, x1d, x2d)."""
    theta, phi, psi, thetad, phid, psid, x1, x2, x1d, x2d = (y[i] for i in range(10))
    st = numpy.sin(theta)
    ct = numpy.cos(theta)
    sf = numpy.sin(phi)
    cf = numpy.cos(phi)
    _c0 = sf*thetad
    _c1 = ct*phid
    _c2 = e*st
    _c3 = ((1/2))*ct*e
    _c4 = cf*thetad
    _c5 = -(1/2)*_c2 + ct
    _c6 = psid*st
    return (_c0*_c3 + _c0*st - _c1*cf + ((1/2))*_c2*cf*phid + x1d, -_c1*sf - _c3*_c4 - _c4*st + ((1/2))*e*phid*sf*st + x2d, _c5*thetad, _c4 + _c6*sf, -_c6*cf + sf*thetad, ct*psid + phid, _c5*sf, -_c5*cf, -_c3 - st)


def contact_kinematics_mp(y, alpha, beta, e):
    """(v_cm, omega, x - w): velocity of the centre of mass, spatial angular velocity and the contact point relative to the centre of mass (3 components each), for y = (theta, phi, psi, thetad, phid, psid, x1, x2, x1d, x2d)."""
    theta, phi, psi, thetad, phid, psid, x1, x2, x1d, x2d = (y[i] for i in range(10))
    st = mpmath.sin(theta)
    ct = mpmath.cos(theta)
    sf = mpmath.sin(phi)
    cf = mpmath.cos(phi)
    _c0 = sf*thetad
    _c1 = ct*phid
    _c2 = e*st
    _c3 = ((mpmath.mpf(1)/2))*ct*e
    _c4 = cf*thetad
    _c5 = -(mpmath.mpf(1)/2)*_c2 + ct
    _c6 = psid*st
    return (_c0*_c3 + _c0*st - _c1*cf + ((mpmath.mpf(1)/2))*_c2*cf*phid + x1d, -_c1*sf - _c3*_c4 - _c4*st + ((mpmath.mpf(1)/2))*e*phid*sf*st + x2d, _c5*thetad, _c4 + _c6*sf, -_c6*cf + sf*thetad, ct*psid + phid, _c5*sf, -_c5*cf, -_c3 - st)


def contact_acceleration_np(y, alpha, beta, e):
    """(d2x1/dt2, d2x2/dt2): the paper's (11)-(12), from the state y."""
    theta, phi, psi, thetad, phid, psid, x1, x2 = (y[i] for i in range(8))
    st = numpy.sin(theta)
    ct = numpy.cos(theta)
    sf = numpy.sin(phi)
    cf = numpy.cos(phi)
    _c0 = phid*thetad
    _c1 = _c0*cf
    _c2 = 8*alpha
    _c3 = _c1*_c2
    _c4 = 4*_c1
    _c5 = _c4*beta
    _c6 = psid*sf
    _c7 = 4*alpha
    _c8 = phid*st
    _c9 = _c7*_c8
    _c10 = 4*beta
    _c11 = cf*psid
    _c12 = ct*thetad
    _c13 = _c11*_c12
    _c14 = beta**2
    _c15 = _c14*_c4
    _c16 = _c7*beta
    _c17 = _c16*_c8
    _c18 = e*st
    _c19 = 2*_c18*beta*thetad
    _c20 = beta*e**2
    _c21 = _c1*_c20
    _c22 = st**2
    _c23 = 4*_c14
    _c24 = _c20*_c8
    _c25 = _c18*ct
    _c26 = _c16*_c22
    _c27 = 1/(st*(_c16 + _c20 + _c7))
    _c28 = _c0*sf
    _c29 = _c2*_c28
    _c30 = _c10*_c28
    _c31 = _c12*_c6
    _c32 = _c23*_c28
    _c33 = _c20*_c28
    return (_c27*(_c1*_c26 + _c10*_c13 - _c11*_c19 + _c13*_c23 - _c15*_c22 + _c15 + _c17*_c6 + _c21*_c22 - 2*_c21 - _c22*_c5 + _c24*_c6 - _c25*_c5 - _c3*beta - _c3 + _c5 + _c6*_c9), -_c27*(-_c10*_c31 + _c11*_c17 + _c11*_c24 + _c11*_c9 + _c19*_c6 + _c22*_c30 + _c22*_c32 - _c22*_c33 - _c23*_c31 + _c25*_c30 - _c26*_c28 + _c29*beta + _c29 - _c30 - _c32 + 2*_c33))


def contact_acceleration_mp(y, alpha, beta, e):
    """(d2x1/dt2, d2x2/dt2): the paper's (11)-(12), from the state y."""
    theta, phi, psi, thetad, phid, psid, x1, x2 = (y[i] for i in range(8))
    st = mpmath.sin(theta)
    ct = mpmath.cos(theta)
    sf = mpmath.sin(phi)
    cf = mpmath.cos(phi)
    _c0 = phid*thetad
    _c1 = _c0*cf
    _c2 = 8*alpha
    _c3 = _c1*_c2
    _c4 = 4*_c1
    _c5 = _c4*beta
    _c6 = psid*sf
    _c7 = 4*alpha
    _c8 = phid*st
    _c9 = _c7*_c8
    _c10 = 4*beta
    _c11 = cf*psid
    _c12 = ct*thetad
    _c13 = _c11*_c12
    _c14 = beta**2
    _c15 = _c14*_c4
    _c16 = _c7*beta
    _c17 = _c16*_c8
    _c18 = e*st
    _c19 = 2*_c18*beta*thetad
    _c20 = beta*e**2
    _c21 = _c1*_c20
    _c22 = st**2
    _c23 = 4*_c14
    _c24 = _c20*_c8
    _c25 = _c18*ct
    _c26 = _c16*_c22
    _c27 = 1/(st*(_c16 + _c20 + _c7))
    _c28 = _c0*sf
    _c29 = _c2*_c28
    _c30 = _c10*_c28
    _c31 = _c12*_c6
    _c32 = _c23*_c28
    _c33 = _c20*_c28
    return (_c27*(_c1*_c26 + _c10*_c13 - _c11*_c19 + _c13*_c23 - _c15*_c22 + _c15 + _c17*_c6 + _c21*_c22 - 2*_c21 - _c22*_c5 + _c24*_c6 - _c25*_c5 - _c3*beta - _c3 + _c5 + _c6*_c9), -_c27*(-_c10*_c31 + _c11*_c17 + _c11*_c24 + _c11*_c9 + _c19*_c6 + _c22*_c30 + _c22*_c32 - _c22*_c33 - _c23*_c31 + _c25*_c30 - _c26*_c28 + _c29*beta + _c29 - _c30 - _c32 + 2*_c33))


def energy_np(y, alpha, beta, e):
    """Total energy T + V in units of M g r (= M r^2 (g/r)), on the rolling constraint."""
    theta, phi, psi, thetad, phid, psid, x1, x2 = (y[i] for i in range(8))
    st = numpy.sin(theta)
    ct = numpy.cos(theta)
    _c0 = ct*e
    _c1 = phid*psid
    _c2 = _c1*ct
    _c3 = phid**2
    _c4 = ((1/2))*_c3
    _c5 = ((1/2))*psid**2
    _c6 = thetad**2
    _c7 = ((1/2))*_c6
    _c8 = _c4*beta
    _c9 = ((1/8))*e**2
    _c10 = st**2
    _c11 = _c10*_c4
    return -_c0*_c4*st + ((1/2))*_c0 - (1/2)*_c1*e*st + _c10*_c3*_c9 - _c10*_c8 + _c11*alpha - _c11 + _c2*beta + _c2 + _c4 + _c5*beta + _c5 + _c6*_c9 + _c7*alpha + _c7 + _c8 + st


def energy_mp(y, alpha, beta, e):
    """Total energy T + V in units of M g r (= M r^2 (g/r)), on the rolling constraint."""
    theta, phi, psi, thetad, phid, psid, x1, x2 = (y[i] for i in range(8))
    st = mpmath.sin(theta)
    ct = mpmath.cos(theta)
    _c0 = ct*e
    _c1 = phid*psid
    _c2 = _c1*ct
    _c3 = phid**2
    _c4 = ((mpmath.mpf(1)/2))*_c3
    _c5 = ((mpmath.mpf(1)/2))*psid**2
    _c6 = thetad**2
    _c7 = ((mpmath.mpf(1)/2))*_c6
    _c8 = _c4*beta
    _c9 = ((mpmath.mpf(1)/8))*e**2
    _c10 = st**2
    _c11 = _c10*_c4
    return -_c0*_c4*st + ((mpmath.mpf(1)/2))*_c0 - (mpmath.mpf(1)/2)*_c1*e*st + _c10*_c3*_c9 - _c10*_c8 + _c11*alpha - _c11 + _c2*beta + _c2 + _c4 + _c5*beta + _c5 + _c6*_c9 + _c7*alpha + _c7 + _c8 + st


def energy_arb(y, alpha, beta, e):
    """Total energy T + V in units of M g r (= M r^2 (g/r)), on the rolling constraint."""
    theta, phi, psi, thetad, phid, psid, x1, x2 = (y[i] for i in range(8))
    st = theta.sin()
    ct = theta.cos()
    _c0 = ct*e
    _c1 = phid*psid
    _c2 = _c1*ct
    _c3 = phid**2
    _c4 = ((flint.arb(1)/2))*_c3
    _c5 = ((flint.arb(1)/2))*psid**2
    _c6 = thetad**2
    _c7 = ((flint.arb(1)/2))*_c6
    _c8 = _c4*beta
    _c9 = ((flint.arb(1)/8))*e**2
    _c10 = st**2
    _c11 = _c10*_c4
    return -_c0*_c4*st + ((flint.arb(1)/2))*_c0 - (flint.arb(1)/2)*_c1*e*st + _c10*_c3*_c9 - _c10*_c8 + _c11*alpha - _c11 + _c2*beta + _c2 + _c4 + _c5*beta + _c5 + _c6*_c9 + _c7*alpha + _c7 + _c8 + st


def theta_dot_sq_np(theta, b, v0, E, alpha, beta, e):
    """dtheta/dt squared from the energy integral at energy E (units of M g r)."""
    st = numpy.sin(theta)
    ct = numpy.cos(theta)
    _c0 = 4*alpha
    _c1 = e**2
    _c2 = ct*e
    _c3 = b**2
    _c4 = 4*_c3
    _c5 = 4*v0**2
    _c6 = b*v0
    _c7 = 8*_c6*ct
    _c8 = st**2
    _c9 = _c4*_c8
    _c10 = _c3*_c8
    return -(-8*E + _c0*_c10 + _c1*_c10 - _c2*_c4*st + 4*_c2 + _c4*beta + _c4 + _c5*beta + _c5 - 4*_c6*e*st + _c7*beta + _c7 - _c9*beta - _c9 + 8*st)/(_c0 + _c1 + 4)


def theta_dot_sq_mp(theta, b, v0, E, alpha, beta, e):
    """dtheta/dt squared from the energy integral at energy E (units of M g r)."""
    st = mpmath.sin(theta)
    ct = mpmath.cos(theta)
    _c0 = 4*alpha
    _c1 = e**2
    _c2 = ct*e
    _c3 = b**2
    _c4 = 4*_c3
    _c5 = 4*v0**2
    _c6 = b*v0
    _c7 = 8*_c6*ct
    _c8 = st**2
    _c9 = _c4*_c8
    _c10 = _c3*_c8
    return -(-8*E + _c0*_c10 + _c1*_c10 - _c2*_c4*st + 4*_c2 + _c4*beta + _c4 + _c5*beta + _c5 - 4*_c6*e*st + _c7*beta + _c7 - _c9*beta - _c9 + 8*st)/(_c0 + _c1 + 4)


def contact_velocity_residual_np(y, alpha, beta, e):
    """Velocity (3 components) of the material point of the rim at the contact, for y = (theta, phi, psi, thetad, phid, psid, x1, x2, x1d, x2d); zero when rolling."""
    theta, phi, psi, thetad, phid, psid, x1, x2 = (y[i] for i in range(8))
    x1d, x2d = y[8], y[9]
    sf = numpy.sin(phi)
    cf = numpy.cos(phi)
    return (cf*psid + x1d, psid*sf + x2d, numpy.zeros(numpy.shape(theta)))


def contact_velocity_residual_mp(y, alpha, beta, e):
    """Velocity (3 components) of the material point of the rim at the contact, for y = (theta, phi, psi, thetad, phid, psid, x1, x2, x1d, x2d); zero when rolling."""
    theta, phi, psi, thetad, phid, psid, x1, x2 = (y[i] for i in range(8))
    x1d, x2d = y[8], y[9]
    sf = mpmath.sin(phi)
    cf = mpmath.cos(phi)
    return (cf*psid + x1d, psid*sf + x2d, mpmath.mpf(0))


def theta_coefficients_q(alpha, beta, e):
    """Exact coefficients of the system in theta (17)-(18) and of (21), in the basis (1/sin, 1, cot, cos, sin) of theta: a dict of 5-tuples (see heundisk.equations.codegen.system_coefficients). Fractions in, Fractions out."""
    _c0 = 2*beta
    _c1 = 4*alpha
    _c2 = e**2
    _c3 = _c1*beta + _c1 + _c2*beta
    _c4 = 1/_c3
    _c5 = _c4*e
    _c6 = _c0*_c5
    _c7 = -_c0 + _c3 - 2*beta**2
    _c8 = 2*_c4
    _c9 = _c7*_c8
    _c10 = beta + 1
    _c11 = 4*beta
    _c12 = _c10*_c11*_c4
    _c13 = 1/beta
    _c14 = 1/_c10
    _c15 = (Fraction(1, 2))*_c14
    return {
        "db_b": (0, -_c6, -_c9, 0, 0),
        "db_v0": (_c12, 0, 0, 0, 0),
        "dv0_b": (_c9, 0, 0, _c11*_c5, -_c4*beta*(_c1 - _c11 + _c2 - 4)),
        "dv0_v0": (0, _c6, -_c12, 0, 0),
        "v0_b": (0, 0, 0, _c13*_c15*_c7, _c15*e),
        "v0_db": (0, 0, 0, 0, (Fraction(1, 4))*_c13*_c14*_c3),
        "ddb_b": (0, _c8*(_c0 + _c3), _c6, 0, 0),
        "ddb_db": (0, 0, -3, 0, 0),
    }


# derivation sources sha256: c11096a6691f34bd9e7500c648a0d6c9f15c17bdfc0c02d226093a4b67d66d72
