"""The sympy derivation reproduces the paper's reduced equations exactly, for general α, β, e."""

import sympy as sp

from heundisk.equations import kinematics as k
from heundisk.equations import lagrangian, motion, reduction, transforms
from heundisk.equations._trig import is_zero
from heundisk.parameters import Disk

th = k.theta


def test_rolling_constraint_derived_from_contact_point_is_papers_eq_2():
    # the material rim point at the contact has zero velocity  <=>  xdot = psidot r u
    assert lagrangian.contact_velocity()[2] == 0
    assert list(lagrangian.rolling_residual()) == [0, 0, 0]


def test_determinant_of_17_18_is_sin2_D_over_4():
    Mx, _ = reduction.linear_system()
    assert is_zero(Mx.det() - sp.sin(th) ** 2 * reduction.D_expr / 4, [th])


def test_derivation_reproduces_eq_21_exactly():
    P, Q = reduction.second_order_coefficients()
    assert is_zero(P - 3 * sp.cot(th), [th])
    gamma = (2 * (2 + k.e**2) * k.beta + 8 * k.alpha * (k.beta + 1)) / (
        k.beta * k.e**2 + 4 * k.alpha * (k.beta + 1)
    )
    delta = 2 * k.beta * k.e / (k.beta * k.e**2 + 4 * k.alpha * (k.beta + 1))
    assert is_zero(Q + gamma + delta * sp.cot(th), [th])
    # and these are the constants of heundisk.parameters.Disk
    toy = Disk.euler_toy()
    vals = {k.alpha: sp.Rational(7, 27), k.beta: sp.Rational(1, 2), k.e: sp.Rational(1, 3)}
    assert gamma.subs(vals) == sp.Rational(toy.gamma.numerator, toy.gamma.denominator)
    assert delta.subs(vals) == sp.Rational(toy.delta.numerator, toy.delta.denominator)


def test_derivation_reproduces_heun_form_24_exactly():
    t, g, d = transforms.t, k.gamma, k.delta
    A2, A1, A0 = transforms.heun_polynomial_form()
    assert sp.expand(A2 - t * (1 + t**2) ** 2) == 0
    assert sp.expand(A1 - (3 - t**2) * (1 + t**2)) == 0
    assert sp.expand(A0 + (4 * g * t - 2 * d * t**2 + 2 * d)) == 0


def test_heun_exponents_and_fuchs_relation():
    ex = transforms.heun_singular_points()
    assert ex[0] == (-2, 0)
    assert ex[sp.oo] == (-2, 0)
    # Fuchs: the exponents of an equation with 4 regular singular points sum to 2
    assert sp.expand(sum(sum(v) for v in ex.values())) == 2
    H = transforms.general_heun_parameters()
    assert sp.expand(H.gamma + H.delta + H.epsilon - H.alpha - H.beta - 1) == 0


def test_riemann_exponents_of_22():
    ex = transforms.riemann_exponents()
    g, d = k.gamma, k.delta
    assert sp.expand(ex["0"][0] * ex["0"][1] - (g + sp.I * d) / 4) == 0
    assert sp.expand(ex["1"][0] * ex["1"][1] - (g - sp.I * d) / 4) == 0
    assert sp.expand(sum(ex["0"]) - sp.Rational(3, 2)) == 0


def test_tilt_does_not_couple_to_spin_in_energy_and_theta_dot_from_energy():
    E = lagrangian.energy()
    assert sp.expand(sp.diff(E, k.thetad, k.phid)) == 0
    assert sp.expand(sp.diff(E, k.thetad, k.psid)) == 0


def test_upright_thin_disk_critical_spin_is_one_over_sqrt3():
    # Physical benchmark (e.g. sympy.physics.mechanics rolling-disc example; Bloch,
    # Nonholonomic Mechanics, §1.13): an upright uniform thin disk rolling straight is stable
    # iff its spin exceeds sqrt(g/(3r)), i.e. 1/sqrt(3) at r = g = 1.
    acc = motion.accelerations(dimensionless=True)
    thin = {k.alpha: sp.Rational(1, 4), k.beta: sp.Rational(1, 2), k.e: 0}
    w = sp.Symbol("omega", positive=True)
    X = [th, k.thetad, k.phid, k.psid]
    F = [k.thetad, acc[k.thetadd], acc[k.phidd], acc[k.psidd]]
    J = sp.Matrix([[sp.diff(f, x) for x in X] for f in F]).subs(thin)
    J = J.subs({th: sp.pi / 2, k.thetad: 0, k.phid: 0, k.psid: w})
    lam = sp.Symbol("lam")
    cp = sp.factor(J.charpoly(lam).as_expr())
    # lam**2 (lam**2 + c(omega)): neutral stability iff c > 0
    c = sp.cancel(sp.expand(cp / lam**2).subs(lam, 0))
    assert sp.solve(sp.Eq(c, 0), w) == [1 / sp.sqrt(3)]
