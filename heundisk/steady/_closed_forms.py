"""Closed forms of the steady motions -- GENERATED, do not edit.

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
    "centre_of_mass_rest_arb",
    "centre_of_mass_rest_mp",
    "centre_of_mass_rest_np",
    "centre_of_mass_speed_squared_arb",
    "centre_of_mass_speed_squared_mp",
    "centre_of_mass_speed_squared_np",
    "critical_spin_squared_at_tilt_arb",
    "critical_spin_squared_at_tilt_mp",
    "critical_spin_squared_at_tilt_np",
    "omega2_arb",
    "omega2_mp",
    "omega2_np",
    "stability_polynomial_arb",
    "stability_polynomial_mp",
    "stability_polynomial_np",
    "steady_coefficients_arb",
    "steady_coefficients_mp",
    "steady_coefficients_np",
]


def steady_coefficients_np(theta, alpha, beta, e):
    """(A, B, C) of the steady condition A b^2 + B b v0 + C G = 0."""
    st = numpy.sin(theta)
    ct = numpy.cos(theta)
    _c0 = ct*st
    _c1 = 4*_c0
    _c2 = 2*st
    return (_c0*e**2 + _c1*alpha - _c1*beta - _c1 + 4*e*st**2 - 2*e, -2*_c2*beta - 2*_c2 - 2*ct*e, 2*(-2*ct + e*st))


def steady_coefficients_mp(theta, alpha, beta, e):
    """(A, B, C) of the steady condition A b^2 + B b v0 + C G = 0."""
    st = mpmath.sin(theta)
    ct = mpmath.cos(theta)
    _c0 = ct*st
    _c1 = 4*_c0
    _c2 = 2*st
    return (_c0*e**2 + _c1*alpha - _c1*beta - _c1 + 4*e*st**2 - 2*e, -2*_c2*beta - 2*_c2 - 2*ct*e, 2*(-2*ct + e*st))


def steady_coefficients_arb(theta, alpha, beta, e):
    """(A, B, C) of the steady condition A b^2 + B b v0 + C G = 0."""
    st = theta.sin()
    ct = theta.cos()
    _c0 = ct*st
    _c1 = 4*_c0
    _c2 = 2*st
    return (_c0*e**2 + _c1*alpha - _c1*beta - _c1 + 4*e*st**2 - 2*e, -2*_c2*beta - 2*_c2 - 2*ct*e, 2*(-2*ct + e*st))


def omega2_np(theta, b, v0, G, alpha, beta, e):
    """omega^2 of the small nutation about the steady motion (theta, b, v0)."""
    st = numpy.sin(theta)
    ct = numpy.cos(theta)
    _c0 = 4*alpha
    _c1 = e**2
    _c2 = _c1*beta
    _c3 = b*v0
    _c4 = 16*alpha
    _c5 = _c4*e
    _c6 = 16*beta
    _c7 = _c6*e
    _c8 = _c3*_c7
    _c9 = st**2
    _c10 = G*_c9
    _c11 = b**2
    _c12 = _c11*st
    _c13 = v0**2
    _c14 = _c13*st
    _c15 = alpha*e
    _c16 = 8*ct
    _c17 = G*_c16*st
    _c18 = ct*st
    _c19 = _c18*_c3
    _c20 = 32*_c19
    _c21 = _c12*alpha
    _c22 = 64*beta
    _c23 = _c11*ct
    _c24 = beta*e**3
    _c25 = 4*_c24
    _c26 = beta**2
    _c27 = _c26*e
    _c28 = beta*e
    _c29 = _c11*_c16
    _c30 = _c13*_c16
    _c31 = _c28*alpha
    _c32 = _c19*alpha
    _c33 = _c11*st**3
    _c34 = 32*_c33
    _c35 = alpha**2
    _c36 = 48*_c12
    _c37 = _c35*_c36
    _c38 = 32*_c26
    _c39 = beta**3
    _c40 = 16*_c39
    _c41 = 2*_c24
    _c42 = _c3*_c9
    _c43 = 8*_c42
    _c44 = _c33*alpha
    _c45 = 12*_c1
    _c46 = 12*_c2
    _c47 = beta*e**4
    _c48 = 48*_c26
    _c49 = _c34*_c35
    _c50 = _c23*_c9
    _c51 = 24*_c50
    _c52 = _c2*_c33
    _c53 = _c26*_c45
    return -(G*_c18*_c41 + 8*_c1*_c44 + 4*_c10*_c2 + _c10*_c4 + _c10*_c6*alpha - _c12*_c38 + _c12*_c4 - _c12*_c40 + _c12*_c46 - 3*_c12*_c47 + _c12*_c53 - _c12*_c6 - _c14*_c38 - _c14*_c40 - _c14*_c6 + _c15*_c17 - _c15*_c43 - 32*_c15*_c50 + _c17*_c31 - 64*_c19*_c26 + _c19*_c4 + _c19*_c46 + _c19*_c53 - 24*_c2*_c21 - _c20*_c39 - _c20*beta + _c21*_c22 - _c21*_c45 + _c22*_c32 + _c23*_c25 + _c23*_c5 + _c23*_c7*alpha - 10*_c24*_c50 + _c25*_c3 + _c26*_c36*alpha - _c27*_c29 - 16*_c27*_c3 - _c27*_c30 + _c27*_c51 - _c28*_c29 - _c28*_c30 + 32*_c28*_c42 + _c28*_c51 + _c3*_c5 - _c31*_c43 - 40*_c31*_c50 + _c32*_c48 + _c33*_c38 + _c33*_c40 + 2*_c33*_c47 - _c33*_c53 + _c33*_c6 - _c34*alpha - _c37*beta - _c37 + _c38*_c42*e + _c4*_c52 - _c41*_c42 - _c44*_c48 - 80*_c44*beta + _c49*beta + _c49 - 20*_c52 + _c8*alpha - _c8)/(st*(_c0 + _c1 + 4)*(_c0*beta + _c0 + _c2))


def omega2_mp(theta, b, v0, G, alpha, beta, e):
    """omega^2 of the small nutation about the steady motion (theta, b, v0)."""
    st = mpmath.sin(theta)
    ct = mpmath.cos(theta)
    _c0 = 4*alpha
    _c1 = e**2
    _c2 = _c1*beta
    _c3 = b*v0
    _c4 = 16*alpha
    _c5 = _c4*e
    _c6 = 16*beta
    _c7 = _c6*e
    _c8 = _c3*_c7
    _c9 = st**2
    _c10 = G*_c9
    _c11 = b**2
    _c12 = _c11*st
    _c13 = v0**2
    _c14 = _c13*st
    _c15 = alpha*e
    _c16 = 8*ct
    _c17 = G*_c16*st
    _c18 = ct*st
    _c19 = _c18*_c3
    _c20 = 32*_c19
    _c21 = _c12*alpha
    _c22 = 64*beta
    _c23 = _c11*ct
    _c24 = beta*e**3
    _c25 = 4*_c24
    _c26 = beta**2
    _c27 = _c26*e
    _c28 = beta*e
    _c29 = _c11*_c16
    _c30 = _c13*_c16
    _c31 = _c28*alpha
    _c32 = _c19*alpha
    _c33 = _c11*st**3
    _c34 = 32*_c33
    _c35 = alpha**2
    _c36 = 48*_c12
    _c37 = _c35*_c36
    _c38 = 32*_c26
    _c39 = beta**3
    _c40 = 16*_c39
    _c41 = 2*_c24
    _c42 = _c3*_c9
    _c43 = 8*_c42
    _c44 = _c33*alpha
    _c45 = 12*_c1
    _c46 = 12*_c2
    _c47 = beta*e**4
    _c48 = 48*_c26
    _c49 = _c34*_c35
    _c50 = _c23*_c9
    _c51 = 24*_c50
    _c52 = _c2*_c33
    _c53 = _c26*_c45
    return -(G*_c18*_c41 + 8*_c1*_c44 + 4*_c10*_c2 + _c10*_c4 + _c10*_c6*alpha - _c12*_c38 + _c12*_c4 - _c12*_c40 + _c12*_c46 - 3*_c12*_c47 + _c12*_c53 - _c12*_c6 - _c14*_c38 - _c14*_c40 - _c14*_c6 + _c15*_c17 - _c15*_c43 - 32*_c15*_c50 + _c17*_c31 - 64*_c19*_c26 + _c19*_c4 + _c19*_c46 + _c19*_c53 - 24*_c2*_c21 - _c20*_c39 - _c20*beta + _c21*_c22 - _c21*_c45 + _c22*_c32 + _c23*_c25 + _c23*_c5 + _c23*_c7*alpha - 10*_c24*_c50 + _c25*_c3 + _c26*_c36*alpha - _c27*_c29 - 16*_c27*_c3 - _c27*_c30 + _c27*_c51 - _c28*_c29 - _c28*_c30 + 32*_c28*_c42 + _c28*_c51 + _c3*_c5 - _c31*_c43 - 40*_c31*_c50 + _c32*_c48 + _c33*_c38 + _c33*_c40 + 2*_c33*_c47 - _c33*_c53 + _c33*_c6 - _c34*alpha - _c37*beta - _c37 + _c38*_c42*e + _c4*_c52 - _c41*_c42 - _c44*_c48 - 80*_c44*beta + _c49*beta + _c49 - 20*_c52 + _c8*alpha - _c8)/(st*(_c0 + _c1 + 4)*(_c0*beta + _c0 + _c2))


def omega2_arb(theta, b, v0, G, alpha, beta, e):
    """omega^2 of the small nutation about the steady motion (theta, b, v0)."""
    st = theta.sin()
    ct = theta.cos()
    _c0 = 4*alpha
    _c1 = e**2
    _c2 = _c1*beta
    _c3 = b*v0
    _c4 = 16*alpha
    _c5 = _c4*e
    _c6 = 16*beta
    _c7 = _c6*e
    _c8 = _c3*_c7
    _c9 = st**2
    _c10 = G*_c9
    _c11 = b**2
    _c12 = _c11*st
    _c13 = v0**2
    _c14 = _c13*st
    _c15 = alpha*e
    _c16 = 8*ct
    _c17 = G*_c16*st
    _c18 = ct*st
    _c19 = _c18*_c3
    _c20 = 32*_c19
    _c21 = _c12*alpha
    _c22 = 64*beta
    _c23 = _c11*ct
    _c24 = beta*e**3
    _c25 = 4*_c24
    _c26 = beta**2
    _c27 = _c26*e
    _c28 = beta*e
    _c29 = _c11*_c16
    _c30 = _c13*_c16
    _c31 = _c28*alpha
    _c32 = _c19*alpha
    _c33 = _c11*st**3
    _c34 = 32*_c33
    _c35 = alpha**2
    _c36 = 48*_c12
    _c37 = _c35*_c36
    _c38 = 32*_c26
    _c39 = beta**3
    _c40 = 16*_c39
    _c41 = 2*_c24
    _c42 = _c3*_c9
    _c43 = 8*_c42
    _c44 = _c33*alpha
    _c45 = 12*_c1
    _c46 = 12*_c2
    _c47 = beta*e**4
    _c48 = 48*_c26
    _c49 = _c34*_c35
    _c50 = _c23*_c9
    _c51 = 24*_c50
    _c52 = _c2*_c33
    _c53 = _c26*_c45
    return -(G*_c18*_c41 + 8*_c1*_c44 + 4*_c10*_c2 + _c10*_c4 + _c10*_c6*alpha - _c12*_c38 + _c12*_c4 - _c12*_c40 + _c12*_c46 - 3*_c12*_c47 + _c12*_c53 - _c12*_c6 - _c14*_c38 - _c14*_c40 - _c14*_c6 + _c15*_c17 - _c15*_c43 - 32*_c15*_c50 + _c17*_c31 - 64*_c19*_c26 + _c19*_c4 + _c19*_c46 + _c19*_c53 - 24*_c2*_c21 - _c20*_c39 - _c20*beta + _c21*_c22 - _c21*_c45 + _c22*_c32 + _c23*_c25 + _c23*_c5 + _c23*_c7*alpha - 10*_c24*_c50 + _c25*_c3 + _c26*_c36*alpha - _c27*_c29 - 16*_c27*_c3 - _c27*_c30 + _c27*_c51 - _c28*_c29 - _c28*_c30 + 32*_c28*_c42 + _c28*_c51 + _c3*_c5 - _c31*_c43 - 40*_c31*_c50 + _c32*_c48 + _c33*_c38 + _c33*_c40 + 2*_c33*_c47 - _c33*_c53 + _c33*_c6 - _c34*alpha - _c37*beta - _c37 + _c38*_c42*e + _c4*_c52 - _c41*_c42 - _c44*_c48 - 80*_c44*beta + _c49*beta + _c49 - 20*_c52 + _c8*alpha - _c8)/(st*(_c0 + _c1 + 4)*(_c0*beta + _c0 + _c2))


def stability_polynomial_np(theta, alpha, beta, e):
    """(p2, p1, p0): omega^2 has the sign of p2 b^4 + p1 G b^2 + p0 G^2 when steady."""
    st = numpy.sin(theta)
    ct = numpy.cos(theta)
    _c0 = 4*alpha
    _c1 = e**2
    _c2 = _c1*beta
    _c3 = _c0*beta + _c0 + _c2
    _c4 = e**4
    _c5 = st**4
    _c6 = 24*_c1
    _c7 = 16*_c5
    _c8 = _c7*alpha
    _c9 = st**2
    _c10 = _c0*_c1
    _c11 = _c9*alpha
    _c12 = st**3
    _c13 = 8*_c12
    _c14 = ct*e**3
    _c15 = 8*_c9
    _c16 = beta**2
    _c17 = 4*_c1
    _c18 = 8*st
    _c19 = _c2*_c9
    _c20 = ct*e
    _c21 = _c12*_c20
    _c22 = 2*_c12
    _c23 = _c14*_c22
    _c24 = _c14*st
    _c25 = _c20*alpha
    _c26 = _c25*st
    _c27 = _c13*beta
    _c28 = 16*beta
    _c29 = 32*beta
    _c30 = _c13*_c16*_c20 + _c16*_c7 + _c29*_c5 + _c7
    _c31 = 12*_c20
    _c32 = _c31*st
    return (_c3*st*(-_c1*_c15*alpha + _c10*_c5 + _c10 + 16*_c11*_c16 + 48*_c11*beta + 32*_c11 - _c13*_c14 + _c14*_c18 + _c16*_c17*_c9 + 20*_c19 - _c2*_c7 - 16*_c21*alpha + 40*_c21*beta + 32*_c21 - _c23*beta + 4*_c24*beta - _c25*_c27 + _c26*_c28 + 24*_c26 + _c30 + _c4*_c5 - 2*_c4*_c9 + _c4 - _c5*_c6 + _c6*_c9 - _c8*beta - _c8), -2*_c3*(-12*_c1*_c5 + 18*_c1*_c9 - _c15*_c16 - _c15 - _c17 + 10*_c19 - 8*_c2*_c5 + _c21*_c29 + 24*_c21 - _c23 + 3*_c24 - _c28*_c9 + _c30 - _c32*beta - _c32), 8*beta*(beta + 1)*(6*_c1*_c12 - _c13 + _c14*_c9 - _c15*_c20*beta - _c17*st + _c18*beta + _c18 + _c2*_c22 + 4*_c20 - _c27 - _c31*_c9))


def stability_polynomial_mp(theta, alpha, beta, e):
    """(p2, p1, p0): omega^2 has the sign of p2 b^4 + p1 G b^2 + p0 G^2 when steady."""
    st = mpmath.sin(theta)
    ct = mpmath.cos(theta)
    _c0 = 4*alpha
    _c1 = e**2
    _c2 = _c1*beta
    _c3 = _c0*beta + _c0 + _c2
    _c4 = e**4
    _c5 = st**4
    _c6 = 24*_c1
    _c7 = 16*_c5
    _c8 = _c7*alpha
    _c9 = st**2
    _c10 = _c0*_c1
    _c11 = _c9*alpha
    _c12 = st**3
    _c13 = 8*_c12
    _c14 = ct*e**3
    _c15 = 8*_c9
    _c16 = beta**2
    _c17 = 4*_c1
    _c18 = 8*st
    _c19 = _c2*_c9
    _c20 = ct*e
    _c21 = _c12*_c20
    _c22 = 2*_c12
    _c23 = _c14*_c22
    _c24 = _c14*st
    _c25 = _c20*alpha
    _c26 = _c25*st
    _c27 = _c13*beta
    _c28 = 16*beta
    _c29 = 32*beta
    _c30 = _c13*_c16*_c20 + _c16*_c7 + _c29*_c5 + _c7
    _c31 = 12*_c20
    _c32 = _c31*st
    return (_c3*st*(-_c1*_c15*alpha + _c10*_c5 + _c10 + 16*_c11*_c16 + 48*_c11*beta + 32*_c11 - _c13*_c14 + _c14*_c18 + _c16*_c17*_c9 + 20*_c19 - _c2*_c7 - 16*_c21*alpha + 40*_c21*beta + 32*_c21 - _c23*beta + 4*_c24*beta - _c25*_c27 + _c26*_c28 + 24*_c26 + _c30 + _c4*_c5 - 2*_c4*_c9 + _c4 - _c5*_c6 + _c6*_c9 - _c8*beta - _c8), -2*_c3*(-12*_c1*_c5 + 18*_c1*_c9 - _c15*_c16 - _c15 - _c17 + 10*_c19 - 8*_c2*_c5 + _c21*_c29 + 24*_c21 - _c23 + 3*_c24 - _c28*_c9 + _c30 - _c32*beta - _c32), 8*beta*(beta + 1)*(6*_c1*_c12 - _c13 + _c14*_c9 - _c15*_c20*beta - _c17*st + _c18*beta + _c18 + _c2*_c22 + 4*_c20 - _c27 - _c31*_c9))


def stability_polynomial_arb(theta, alpha, beta, e):
    """(p2, p1, p0): omega^2 has the sign of p2 b^4 + p1 G b^2 + p0 G^2 when steady."""
    st = theta.sin()
    ct = theta.cos()
    _c0 = 4*alpha
    _c1 = e**2
    _c2 = _c1*beta
    _c3 = _c0*beta + _c0 + _c2
    _c4 = e**4
    _c5 = st**4
    _c6 = 24*_c1
    _c7 = 16*_c5
    _c8 = _c7*alpha
    _c9 = st**2
    _c10 = _c0*_c1
    _c11 = _c9*alpha
    _c12 = st**3
    _c13 = 8*_c12
    _c14 = ct*e**3
    _c15 = 8*_c9
    _c16 = beta**2
    _c17 = 4*_c1
    _c18 = 8*st
    _c19 = _c2*_c9
    _c20 = ct*e
    _c21 = _c12*_c20
    _c22 = 2*_c12
    _c23 = _c14*_c22
    _c24 = _c14*st
    _c25 = _c20*alpha
    _c26 = _c25*st
    _c27 = _c13*beta
    _c28 = 16*beta
    _c29 = 32*beta
    _c30 = _c13*_c16*_c20 + _c16*_c7 + _c29*_c5 + _c7
    _c31 = 12*_c20
    _c32 = _c31*st
    return (_c3*st*(-_c1*_c15*alpha + _c10*_c5 + _c10 + 16*_c11*_c16 + 48*_c11*beta + 32*_c11 - _c13*_c14 + _c14*_c18 + _c16*_c17*_c9 + 20*_c19 - _c2*_c7 - 16*_c21*alpha + 40*_c21*beta + 32*_c21 - _c23*beta + 4*_c24*beta - _c25*_c27 + _c26*_c28 + 24*_c26 + _c30 + _c4*_c5 - 2*_c4*_c9 + _c4 - _c5*_c6 + _c6*_c9 - _c8*beta - _c8), -2*_c3*(-12*_c1*_c5 + 18*_c1*_c9 - _c15*_c16 - _c15 - _c17 + 10*_c19 - 8*_c2*_c5 + _c21*_c29 + 24*_c21 - _c23 + 3*_c24 - _c28*_c9 + _c30 - _c32*beta - _c32), 8*beta*(beta + 1)*(6*_c1*_c12 - _c13 + _c14*_c9 - _c15*_c20*beta - _c17*st + _c18*beta + _c18 + _c2*_c22 + 4*_c20 - _c27 - _c31*_c9))


def centre_of_mass_speed_squared_np(theta, b, v0, alpha, beta, e):
    """|velocity of the centre of mass|^2 in the steady motion (theta, b, v0)."""
    st = numpy.sin(theta)
    ct = numpy.cos(theta)
    _c0 = b**2
    _c1 = b*v0
    _c2 = e*st
    _c3 = _c0*st**2
    return -_c0*_c2*ct + _c0 - _c1*_c2 + 2*_c1*ct + ((1/4))*_c3*e**2 - _c3 + v0**2


def centre_of_mass_speed_squared_mp(theta, b, v0, alpha, beta, e):
    """|velocity of the centre of mass|^2 in the steady motion (theta, b, v0)."""
    st = mpmath.sin(theta)
    ct = mpmath.cos(theta)
    _c0 = b**2
    _c1 = b*v0
    _c2 = e*st
    _c3 = _c0*st**2
    return -_c0*_c2*ct + _c0 - _c1*_c2 + 2*_c1*ct + ((mpmath.mpf(1)/4))*_c3*e**2 - _c3 + v0**2


def centre_of_mass_speed_squared_arb(theta, b, v0, alpha, beta, e):
    """|velocity of the centre of mass|^2 in the steady motion (theta, b, v0)."""
    st = theta.sin()
    ct = theta.cos()
    _c0 = b**2
    _c1 = b*v0
    _c2 = e*st
    _c3 = _c0*st**2
    return -_c0*_c2*ct + _c0 - _c1*_c2 + 2*_c1*ct + ((flint.arb(1)/4))*_c3*e**2 - _c3 + v0**2


def centre_of_mass_rest_np(theta, G, alpha, beta, e):
    """(b^2, v0/b) of the steady motions whose centre of mass is at rest."""
    st = numpy.sin(theta)
    ct = numpy.cos(theta)
    _c0 = 2*ct
    _c1 = e*st
    return (G*(_c0 - _c1)/(st*(_c0*alpha - _c1*beta)), -ct + ((1/2))*e*st)


def centre_of_mass_rest_mp(theta, G, alpha, beta, e):
    """(b^2, v0/b) of the steady motions whose centre of mass is at rest."""
    st = mpmath.sin(theta)
    ct = mpmath.cos(theta)
    _c0 = 2*ct
    _c1 = e*st
    return (G*(_c0 - _c1)/(st*(_c0*alpha - _c1*beta)), -ct + ((mpmath.mpf(1)/2))*e*st)


def centre_of_mass_rest_arb(theta, G, alpha, beta, e):
    """(b^2, v0/b) of the steady motions whose centre of mass is at rest."""
    st = theta.sin()
    ct = theta.cos()
    _c0 = 2*ct
    _c1 = e*st
    return (G*(_c0 - _c1)/(st*(_c0*alpha - _c1*beta)), -ct + ((flint.arb(1)/2))*e*st)


def critical_spin_squared_at_tilt_np(theta, G, alpha, beta, e):
    """v0^2 at which straight rolling (b = 0) at tilt theta has omega^2 = 0."""
    st = numpy.sin(theta)
    ct = numpy.cos(theta)
    _c0 = 2*st
    _c1 = _c0 + ct*e
    _c2 = 4*alpha
    return ((1/4))*G*_c1*st*(_c2*beta + _c2 + beta*e**2)/(beta*(beta + 1)*(_c0*beta + _c1))


def critical_spin_squared_at_tilt_mp(theta, G, alpha, beta, e):
    """v0^2 at which straight rolling (b = 0) at tilt theta has omega^2 = 0."""
    st = mpmath.sin(theta)
    ct = mpmath.cos(theta)
    _c0 = 2*st
    _c1 = _c0 + ct*e
    _c2 = 4*alpha
    return ((mpmath.mpf(1)/4))*G*_c1*st*(_c2*beta + _c2 + beta*e**2)/(beta*(beta + 1)*(_c0*beta + _c1))


def critical_spin_squared_at_tilt_arb(theta, G, alpha, beta, e):
    """v0^2 at which straight rolling (b = 0) at tilt theta has omega^2 = 0."""
    st = theta.sin()
    ct = theta.cos()
    _c0 = 2*st
    _c1 = _c0 + ct*e
    _c2 = 4*alpha
    return ((flint.arb(1)/4))*G*_c1*st*(_c2*beta + _c2 + beta*e**2)/(beta*(beta + 1)*(_c0*beta + _c1))


# derivation sources sha256: c11096a6691f34bd9e7500c648a0d6c9f15c17bdfc0c02d226093a4b67d66d72
