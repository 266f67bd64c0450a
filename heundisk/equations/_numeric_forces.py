"""Contact forces of the rolling disk -- GENERATED, do not edit.

Written by ``scripts/generate_numeric_forces.py`` from :mod:`heundisk.equations.forces`.
Dimensionless: forces in units of M g, rates in sqrt(g/r). Arguments: tilt theta, tilt rate
thetad, precession rate phid = b, rolling rate psid = v0, and the disk's alpha, beta, e.
"""

# ruff: noqa: E501

import mpmath
import numpy

__all__ = [
    "friction_force_mp",
    "friction_force_np",
    "normal_force_mp",
    "normal_force_np",
]


def normal_force_np(theta, thetad, phid, psid, alpha, beta, e):
    """Normal force N in units of M g."""
    st = numpy.sin(theta)
    ct = numpy.cos(theta)
    _c0 = 4*alpha
    _c1 = e**2
    _c2 = 8*alpha
    _c3 = 2*_c1
    _c4 = st**2
    _c5 = 8*_c4
    _c6 = 8*st
    _c7 = ct*e
    _c8 = 4*e
    _c9 = phid*psid
    _c10 = _c8*_c9
    _c11 = phid**2
    _c12 = 8*_c11
    _c13 = _c12*st
    _c14 = thetad**2
    _c15 = _c9*ct
    _c16 = _c15*_c6
    _c17 = _c11*st
    _c18 = _c14*st
    _c19 = _c11*_c7
    _c20 = 4*_c19
    _c21 = _c14*ct
    _c22 = st**3
    _c23 = _c12*_c22
    _c24 = e**3
    _c25 = _c11*_c22
    _c26 = _c4*beta
    _c27 = _c19*_c4
    return -(1/2)*(_c0*_c21*e + _c0*_c27 - 4*_c1*_c17 + 6*_c1*_c25 - _c10*_c26 + _c10 + _c11*_c24*_c4*ct + _c13*beta + _c13 + _c14*_c6 - _c15*_c3*st + _c16*beta + _c16 - _c17*_c2 + _c18*_c2 + _c18*_c3 + _c2*_c25 - _c2 - _c20*_c26 + _c20 + _c21*_c24 + _c21*_c8 - _c23*beta - _c23 - 12*_c27 + _c3*_c4 - _c3 - _c5*_c9*e - _c5 - _c6*_c7)/(_c0 + _c1 + 4)


def normal_force_mp(theta, thetad, phid, psid, alpha, beta, e):
    """Normal force N in units of M g."""
    st = mpmath.sin(theta)
    ct = mpmath.cos(theta)
    _c0 = 4*alpha
    _c1 = e**2
    _c2 = 8*alpha
    _c3 = 2*_c1
    _c4 = st**2
    _c5 = 8*_c4
    _c6 = 8*st
    _c7 = ct*e
    _c8 = 4*e
    _c9 = phid*psid
    _c10 = _c8*_c9
    _c11 = phid**2
    _c12 = 8*_c11
    _c13 = _c12*st
    _c14 = thetad**2
    _c15 = _c9*ct
    _c16 = _c15*_c6
    _c17 = _c11*st
    _c18 = _c14*st
    _c19 = _c11*_c7
    _c20 = 4*_c19
    _c21 = _c14*ct
    _c22 = st**3
    _c23 = _c12*_c22
    _c24 = e**3
    _c25 = _c11*_c22
    _c26 = _c4*beta
    _c27 = _c19*_c4
    return -(mpmath.mpf(1)/2)*(_c0*_c21*e + _c0*_c27 - 4*_c1*_c17 + 6*_c1*_c25 - _c10*_c26 + _c10 + _c11*_c24*_c4*ct + _c13*beta + _c13 + _c14*_c6 - _c15*_c3*st + _c16*beta + _c16 - _c17*_c2 + _c18*_c2 + _c18*_c3 + _c2*_c25 - _c2 - _c20*_c26 + _c20 + _c21*_c24 + _c21*_c8 - _c23*beta - _c23 - 12*_c27 + _c3*_c4 - _c3 - _c5*_c9*e - _c5 - _c6*_c7)/(_c0 + _c1 + 4)


def friction_force_np(theta, thetad, phid, psid, alpha, beta, e):
    """(F_u, F_n): horizontal contact force along u and along n = e3 x u, units of M g."""
    st = numpy.sin(theta)
    ct = numpy.cos(theta)
    _c0 = 4*alpha
    _c1 = e**2
    _c2 = beta*e
    _c3 = 2*st
    _c4 = 4*e
    _c5 = 8*ct
    _c6 = _c5*st
    _c7 = phid*psid
    _c8 = 8*_c7
    _c9 = phid**2
    _c10 = _c5*_c9
    _c11 = thetad**2
    _c12 = _c11*_c5
    _c13 = st**2
    _c14 = _c10*alpha
    _c15 = _c1*ct
    _c16 = 12*e
    _c17 = _c9*st
    _c18 = _c11*st
    _c19 = _c13*_c8
    _c20 = e**3
    _c21 = _c0*e
    _c22 = _c4*beta
    _c23 = _c10*_c13
    _c24 = _c9*st**3
    return (-2*beta*thetad*(_c2*ct*phid + _c2*psid + _c3*alpha*phid)/(_c0*beta + _c0 + _c1*beta), -(1/2)*(-2*_c1*_c13*_c7 - _c10 - 2*_c11*_c15 - _c12*alpha - _c12 - _c13*_c14 - 6*_c13*_c15*_c9 - 8*_c13*e - _c14 - _c15*_c3 + _c16*_c17 - _c16*_c24 + _c17*_c22 + _c18*_c20 + _c18*_c21 + _c18*_c4 + _c19*beta + _c19 + _c20*_c24 + _c21*_c24 - _c22*_c24 + _c22*_c7*ct*st + _c23*beta + _c23 + _c4 + _c6*_c7*e + _c6 - _c8*alpha - _c8)/(_c0 + _c1 + 4))


def friction_force_mp(theta, thetad, phid, psid, alpha, beta, e):
    """(F_u, F_n): horizontal contact force along u and along n = e3 x u, units of M g."""
    st = mpmath.sin(theta)
    ct = mpmath.cos(theta)
    _c0 = 4*alpha
    _c1 = e**2
    _c2 = beta*e
    _c3 = 2*st
    _c4 = 4*e
    _c5 = 8*ct
    _c6 = _c5*st
    _c7 = phid*psid
    _c8 = 8*_c7
    _c9 = phid**2
    _c10 = _c5*_c9
    _c11 = thetad**2
    _c12 = _c11*_c5
    _c13 = st**2
    _c14 = _c10*alpha
    _c15 = _c1*ct
    _c16 = 12*e
    _c17 = _c9*st
    _c18 = _c11*st
    _c19 = _c13*_c8
    _c20 = e**3
    _c21 = _c0*e
    _c22 = _c4*beta
    _c23 = _c10*_c13
    _c24 = _c9*st**3
    return (-2*beta*thetad*(_c2*ct*phid + _c2*psid + _c3*alpha*phid)/(_c0*beta + _c0 + _c1*beta), -(mpmath.mpf(1)/2)*(-2*_c1*_c13*_c7 - _c10 - 2*_c11*_c15 - _c12*alpha - _c12 - _c13*_c14 - 6*_c13*_c15*_c9 - 8*_c13*e - _c14 - _c15*_c3 + _c16*_c17 - _c16*_c24 + _c17*_c22 + _c18*_c20 + _c18*_c21 + _c18*_c4 + _c19*beta + _c19 + _c20*_c24 + _c21*_c24 - _c22*_c24 + _c22*_c7*ct*st + _c23*beta + _c23 + _c4 + _c6*_c7*e + _c6 - _c8*alpha - _c8)/(_c0 + _c1 + 4))


# derivation sources sha256: c11096a6691f34bd9e7500c648a0d6c9f15c17bdfc0c02d226093a4b67d66d72
