"""The rolling constraint from rigid-body kinematics, on the quadrature motion.

The material point of the rim at the contact at time t is followed as a point of the body,
P(t') = w(t') + A(t') A(t)^T (x(t) - w(t)), with w = x + r y + (r e/2) z the centre of mass and
A the attitude, all from theta(t'), phi(t'), psi(t'), x(t') of the quadratures; its velocity
dP/dt' at t' = t (central differences at 30 digits) must vanish. Nothing here uses the
constraint x' = psi' r u that produced the contact path.
"""

import mpmath
import pytest

from heundisk import Disk, InitialState
from heundisk.motion import Motion


def _attitude(th, ph, ps):
    st, ct, sf, cf, ss, cs = (
        mpmath.sin(th),
        mpmath.cos(th),
        mpmath.sin(ph),
        mpmath.cos(ph),
        mpmath.sin(ps),
        mpmath.cos(ps),
    )
    return mpmath.matrix(
        [
            [-ct * cs * sf - cf * ss, ct * ss * sf - cf * cs, st * sf],
            [ct * cs * cf - sf * ss, -ct * ss * cf - cs * sf, -st * cf],
            [st * cs, -st * ss, ct],
        ]
    )


def _pose(mo, t, flip=False):
    c = mo.at([t]).columns
    th, ph, ps = c["theta"][0], c["phi"][0], c["psi"][0]
    x = mpmath.matrix([c["x1"][0], -c["x2"][0] if flip else c["x2"][0], 0])
    A = _attitude(th, ph, ps)
    z = A[:, 2]
    u = mpmath.matrix([-mpmath.cos(ph), -mpmath.sin(ph), 0])
    y = mpmath.matrix(
        [u[1] * z[2] - u[2] * z[1], u[2] * z[0] - u[0] * z[2], u[0] * z[1] - u[1] * z[0]]
    )
    e = mpmath.mpf(mo.disk.e.numerator) / mo.disk.e.denominator
    return A, x, x + y + e / 2 * z


def _contact_point_speed(mo, t, flip=False):
    with mpmath.workdps(30):
        t = mpmath.mpf(t)
        h = mpmath.mpf("1e-7")
        A, x, w = _pose(mo, t, flip)
        body = A.T * (x - w)  # the contact material point in body coordinates

        def P(s):
            As, _, ws = _pose(mo, s, flip)
            return ws + As * body

        v = (P(t + h) - P(t - h)) / (2 * h)
        return max(abs(c) for c in v)


@pytest.fixture(scope="module")
def toy():
    return Motion(Disk.euler_toy(), InitialState("1.0", "-1/3", "-2", theta_dot0="-0.3"), dps=30)


@pytest.mark.parametrize("t", ["0.7", "5.3", "1000000.1"])
def test_material_contact_point_is_at_rest(toy, t):
    assert _contact_point_speed(toy, t) < 1e-12


def test_a_wrong_contact_path_is_seen_to_slip(toy):
    # the check can fail: mirror the contact path and the material point slides
    assert _contact_point_speed(toy, "5.3", flip=True) > 1e-3
