"""The map of (24) to the standard general Heun equation, checked on a numeric solution."""

import mpmath
import sympy as sp

from heundisk.equations import kinematics as k
from heundisk.equations import transforms


def _b1_coefficients(g, d, n_terms):
    # the recurrence of Eq. (24) for b1 = sum c_n t^n, c_0 = 1 (from the project brief)
    c = [mpmath.mpf(1)]
    for n in range(1, n_terms):

        def cc(j):
            return c[j] if j >= 0 else 0

        rhs = 2 * d * cc(n - 1) + (4 * g - 2 * (n - 2) ** 2) * cc(n - 2) - 2 * d * cc(n - 3)
        rhs -= (n - 4) * (n - 6) * cc(n - 4)
        c.append(rhs / (n * (n + 2)))
    return c


def test_b1_through_the_map_solves_the_general_heun_equation():
    H = transforms.general_heun_parameters()
    g1, g2 = sp.symbols("sigma1 sigma2")
    with mpmath.workdps(40):
        G, D = mpmath.mpf(94) / 29, mpmath.mpf(6) / 29  # the Euler toy
        vals = {k.gamma: G, k.delta: D}
        exact = {k.gamma: sp.Rational(94, 29), k.delta: sp.Rational(6, 29)}
        s1 = mpmath.mpc(complex(sp.N(H.sigma1.subs(exact), 45)))
        s2 = mpmath.mpc(complex(sp.N(H.sigma2.subs(exact), 45)))
        # polish the exponents at full precision on their indicial equations
        s1 = mpmath.findroot(lambda x: x**2 - 3 * x + G - 1j * D, s1)
        s2 = mpmath.findroot(lambda x: x**2 - 3 * x + G + 1j * D, s2)
        c = _b1_coefficients(G, D, 400)

        def w(s):
            t = 1j * s
            return mpmath.polyval(c[::-1], t) / ((1 - s) ** s1 * (1 + s) ** s2)

        sub = {g1: s1, g2: s2}
        num = {}
        for name in ("q", "alpha", "beta", "gamma", "delta", "epsilon", "a"):
            e = getattr(H, name)
            f = sp.lambdify([g1, g2, k.gamma, k.delta], e, "mpmath")
            num[name] = f(sub[g1], sub[g2], vals[k.gamma], vals[k.delta])
        s = mpmath.mpc("0.3", "0.1")
        w0, w1, w2 = mpmath.diffs(w, s, 2)
        a_ = num["a"]
        res = w2 + (num["gamma"] / s + num["delta"] / (s - 1) + num["epsilon"] / (s - a_)) * w1
        res += (num["alpha"] * num["beta"] * s - num["q"]) / (s * (s - 1) * (s - a_)) * w0
        assert abs(res) < mpmath.mpf(10) ** -30 * abs(w2)
        # and a wrong accessory parameter is detected
        res_bad = res + mpmath.mpf("0.01") / (s * (s - 1) * (s - a_)) * w0
        assert abs(res_bad) > mpmath.mpf(10) ** -6
