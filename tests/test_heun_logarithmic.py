"""The second solution at 0 when γ is an integer (heundisk.heun.local): the logarithmic case.

References, independent of the code under test (which uses reduction of order: Hℓ times the
integral of the Wronskian over Hℓ², as power series in balls):

* **the Frobenius method with log terms**, written here from Heun's equation in polynomial
  form: with L[z^s] = A0(s) z^(s−1) + A1(s) z^s + A2(s) z^(s+1), L[z^s log z] = log z·L[z^s]
  + A0'(s) z^(s−1) + A1'(s) z^s + A2'(s) z^(s+1), the coefficients of
  y2 = κ Hℓ log z + Σ e_m z^(m−n) (e_0 = 1, e_n = 0; for n = 0 κ = 1, e_0 = 0) follow order by
  order; summed in mpmath at 3·dps digits inside the disc (a plain sum, no tail bound needed
  at |z| ≤ 0.26 min(1, |a|) with 180 terms: the terms fall below 10^(−90)).
* **a closed form**: αβ = q = 0, γ = 1, δ = 1/2, ε = 0 make the equation first order in w':
  w' = 1/(z √(1 − z)), y2 = Log(4 (1 − √(1 − z))/(1 + √(1 − z))) (the constant from y2 − Log z → 0).
* **the Wronskian in closed form**, W(Hℓ, y2) = λ z^(−γ) (1 − z)^(−δ) (1 − z/a)^(−ε) with
  λ = 1 − γ (λ = 1 for γ = 1), beyond the disc (after continuation).

Tolerances: each returned value has relative error ≤ 10^(1−dps) (proven digits, rounded once),
so a comparison of one value with a reference is allowed 10^(2−dps) (a margin of 10;
test_closed_form holds the proven bound 10^(1−dps) itself, with no margin). The
Wronskian y1 y2' − y1' y2 has relative error ≤ 2·10^(1−dps)·c, where
c = (|y1 y2'| + |y1' y2|)/|W| ≥ 1 measures the cancellation (up to 4 at the points below); it is
allowed 4 times that.
"""

from __future__ import annotations

import mpmath
import pytest

from heundisk.errors import ParameterError
from heundisk.heun import heung, local
from heundisk.heun.equation import exact_complex
from heundisk.heun.local import second_solution, second_solution_path

COMPLEX = ("1.5+1j", "0.3-0.2j", "1.2+0.5j", "-0.4+0.3j", None, "0.6-0.2j")
REAL = (2, "0.3", "0.5", "1.5", None, "0.7")


def _with_gamma(pars, gamma):
    p = list(pars)
    p[4] = gamma
    return tuple(p)


def _mp(x):
    return mpmath.mpmathify(exact_complex(x, "p").mp())


def _operator(pars):
    """(A, D, γ): L[z^s] = Σ_i A(s)[i] z^(s−1+i) and D = dA/ds (module docstring), in mpmath."""
    a, q, al, be, ga, de = (_mp(x) for x in pars)
    ep = al + be + 1 - ga - de
    s1 = ga * (1 + a) + de * a + ep
    s2 = ga + de + ep

    def A(s):
        return (
            a * s * (s - 1) + ga * a * s,
            -(1 + a) * s * (s - 1) - s1 * s - q,
            s * (s - 1) + s2 * s + al * be,
        )

    def D(s):
        return (a * (2 * s - 1) + ga * a, -(1 + a) * (2 * s - 1) - s1, (2 * s - 1) + s2)

    return A, D, ga


def _frobenius(pars, terms):
    """(κ, c, e, n): Hℓ's coefficients c_k, y2's e_m and κ (module docstring), in mpmath."""
    A, D, ga = _operator(pars)
    n = int(ga.real) - 1
    c = [mpmath.mpf(1)]
    for P in range(1, terms):
        rhs = A(P - 1)[1] * c[P - 1] + (A(P - 2)[2] * c[P - 2] if P >= 2 else 0)
        c.append(-rhs / A(P)[0])

    def cc(k):
        return c[k] if 0 <= k < len(c) else 0

    e = [mpmath.mpf(1) if n >= 1 else mpmath.mpf(0)]
    kappa = mpmath.mpf(1) if n == 0 else None
    for m in range(1, terms):
        P = m - n  # the equation of the power z^(P-1)
        rhs = A(P - 1)[1] * e[m - 1] + (A(P - 2)[2] * e[m - 2] if m >= 2 else 0)
        if P == 0:  # e_n is free (set 0); this order fixes kappa
            kappa = -rhs / D(0)[0]
            e.append(mpmath.mpf(0))
            continue
        if kappa is not None:
            rhs += kappa * (D(P)[0] * cc(P) + D(P - 1)[1] * cc(P - 1) + D(P - 2)[2] * cc(P - 2))
        e.append(-rhs / A(P)[0])
    return kappa, c, e, n


def _reference(pars, z, dps):
    with mpmath.workdps(3 * dps):
        kappa, c, e, n = _frobenius(pars, 180)
        x = _mp(z)
        H = mpmath.fsum(ck * x**k for k, ck in enumerate(c))
        dH = mpmath.fsum(k * ck * x ** (k - 1) for k, ck in enumerate(c) if k)
        P = mpmath.fsum(em * x ** (m - n) for m, em in enumerate(e))
        dP = mpmath.fsum((m - n) * em * x ** (m - n - 1) for m, em in enumerate(e) if m != n)
        L = mpmath.log(x)
        return kappa * H * L + P, kappa * (dH * L + H / x) + dP, kappa


def _rel(got, ref):
    return abs(got - ref) / abs(ref)


@pytest.mark.parametrize("gamma", [1, 2, 3])
@pytest.mark.parametrize("base", [COMPLEX, REAL], ids=["complex", "real"])
@pytest.mark.parametrize("z", ["0.15+0.2j", "-0.25+0.05j"])
def test_agrees_with_the_frobenius_log_series(gamma, base, z):
    pars, dps = _with_gamma(base, gamma), 30
    ref, dref, _kappa = _reference(pars, z, dps)
    got = second_solution(*pars, z, dps=dps)
    dgot = second_solution(*pars, z, 1, dps=dps)
    tol = mpmath.mpf(10) ** (2 - dps)
    assert _rel(got, ref) < tol, f"y2 relative error {mpmath.nstr(_rel(got, ref), 3)}"
    assert _rel(dgot, dref) < tol, f"y2' relative error {mpmath.nstr(_rel(dgot, dref), 3)}"


def test_the_log_coefficient_is_not_trivial():
    """κ ≠ 0 for these parameters, so the comparisons above see the logarithm."""
    for gamma in (2, 3):
        kappa = _reference(_with_gamma(COMPLEX, gamma), "0.2", 15)[2]
        assert abs(kappa) > 1e-3, kappa


@pytest.mark.parametrize("z", ["0.75", "-2+1j", "3+0.001j", "3-0.001j", "0.5+2j"])
@pytest.mark.parametrize("dps", [20, 50])
def test_closed_form(z, dps):
    got = second_solution(2, 0, 0, "1/2", 1, "1/2", z, dps=dps)
    with mpmath.workdps(2 * dps):
        s = mpmath.sqrt(1 - _mp(z))
        ref = mpmath.log(4 * (1 - s) / (1 + s))
    assert _rel(got, ref) < mpmath.mpf(10) ** (1 - dps), mpmath.nstr(_rel(got, ref), 3)


def _wronskian_error(pars, z, dps):
    y1, y1p = heung(*pars, z, dps=dps), heung(*pars, z, 1, dps=dps)
    y2, y2p = second_solution(*pars, z, dps=dps), second_solution(*pars, z, 1, dps=dps)
    with mpmath.workdps(dps + 20):
        a, _q, al, be, ga, de = (_mp(x) for x in pars)
        ep = al + be + 1 - ga - de
        x = _mp(z)
        lam = 1 - ga if ga != 1 else 1
        ref = lam * x ** (-ga) * (1 - x) ** (-de) * (1 - x / a) ** (-ep)
        w = y1 * y2p - y1p * y2
        cancel = (abs(y1 * y2p) + abs(y1p * y2)) / abs(w)
        # the error model of the module docstring, with a margin of 4
        tol = 4 * 2 * mpmath.mpf(10) ** (1 - dps) * cancel
        return abs(w / ref - 1), tol


@pytest.mark.parametrize("gamma", [1, 2, 4])
@pytest.mark.parametrize(
    "z", [pytest.param("2.5-1.5j", marks=pytest.mark.slow), "-0.5+0.1j", "0.9+0.2j"]
)
def test_wronskian_beyond_the_disc(gamma, z):
    dps = 25
    err, tol = _wronskian_error(_with_gamma(COMPLEX, gamma), z, dps)
    assert err <= tol, f"relative Wronskian error {mpmath.nstr(err, 3)} > {mpmath.nstr(tol, 3)}"


def test_real_parameters_real_value():
    assert isinstance(second_solution(*_with_gamma(REAL, 2), "0.5", dps=20), mpmath.mpf)


def test_monodromy_around_zero():
    """Once around 0 counter-clockwise: y2 gains 2πi κ Hℓ (κ from the Frobenius reference)."""
    pars, dps = _with_gamma(COMPLEX, 2), 25
    loop = ["0.2", "0.2j", "-0.2", "-0.2j", "0.2"]
    around = second_solution_path(*pars, loop, dps=dps)
    principal = second_solution(*pars, "0.2", dps=dps)
    h = heung(*pars, "0.2", dps=dps)
    with mpmath.workdps(3 * dps):
        d = around - principal
        ref = 2j * mpmath.pi * _reference(pars, "0.2", dps)[2] * h
    assert _rel(d, ref) < mpmath.mpf(10) ** (3 - dps), mpmath.nstr(_rel(d, ref), 3)


def test_path_homotopic_to_the_segment_is_the_principal_value():
    pars = _with_gamma(REAL, 3)
    v = second_solution_path(*pars, ["0.3+0.3j", "1.5+0.5j", "2.5+0.1j"], dps=20)
    ref = second_solution(*pars, "2.5+0.1j", dps=20)
    assert _rel(v, ref) < mpmath.mpf(10) ** -18


def test_non_positive_integer_gamma_is_the_power_solution():
    """γ = 0, −1: y2 = z^(1−γ) Hℓ(…) is analytic at 0 (the Frobenius series at ρ = 1 − γ)."""
    for gamma in (0, -1):
        pars = _with_gamma(COMPLEX, gamma)
        with mpmath.workdps(60):
            A, _D, ga = _operator(pars)
            rho = 1 - ga
            e = [mpmath.mpf(1)]
            for k in range(1, 300):
                s = rho + k
                r = A(s - 1)[1] * e[k - 1] + (A(s - 2)[2] * e[k - 2] if k >= 2 else 0)
                e.append(-r / A(s)[0])
            x = _mp("-0.3+0.1j")
            ref = mpmath.fsum(ek * x ** (rho + k) for k, ek in enumerate(e))
        got = second_solution(*pars, "-0.3+0.1j", dps=30)
        assert _rel(got, ref) < mpmath.mpf(10) ** -28, mpmath.nstr(_rel(got, ref), 3)


def test_a_wrong_phi_is_caught(monkeypatch):
    """φ built with +δ instead of −δ: no solution any more, the Wronskian check fails."""
    good = local._phi

    def broken(eq, p, N):
        from heundisk.heun.equation import HeunEquation

        flipped = HeunEquation(eq.a, eq.q, eq.alpha, eq.beta, eq.gamma, eq.delta)
        p = dict(p)
        p["delta"] = -p["delta"]
        return good(flipped, p, N)

    monkeypatch.setattr(local, "_phi", broken)
    err, tol = _wronskian_error(_with_gamma(COMPLEX, 2), "0.9+0.2j", 20)
    assert err > 1e-6 > tol, f"the broken phi went unnoticed: {err} (allowed {tol})"


def test_a_broken_tail_bound_is_caught(monkeypatch):
    """M too small by 10^40 and a useless order guess: narrow balls, wrong digits, caught."""
    good = local.log_series_bounds
    monkeypatch.setattr(local, "log_series_bounds", lambda eq: (good(eq)[0], good(eq)[1] * 1e-40))
    monkeypatch.setattr(local, "terms_for", lambda bits, eta, s: 1)
    pars, z, dps = _with_gamma(COMPLEX, 2), "0.1+0.05j", 30
    ref = _reference(pars, z, dps)[0]
    got = second_solution(*pars, z, dps=dps)
    assert _rel(got, ref) > mpmath.mpf(10) ** (2 - dps), "a broken tail bound went unnoticed"


@pytest.mark.parametrize(
    "pars, z, name",
    [
        (_with_gamma(REAL, 2), "-0.5", "z"),
        (_with_gamma(REAL, 1), "0", "z"),
        (_with_gamma(REAL, 2), "1.5", "z"),
        (_with_gamma(REAL, -1), "1.5", "z"),
    ],
)
def test_bad_input(pars, z, name):
    with pytest.raises(ParameterError) as info:
        second_solution(*pars, z)
    assert info.value.name == name


def test_a_path_through_zero_is_refused():
    with pytest.raises(ParameterError) as info:
        second_solution_path(*_with_gamma(REAL, 2), ["0.5", "-0.5"])
    assert info.value.name == "path"
