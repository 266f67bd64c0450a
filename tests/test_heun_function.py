"""Hℓ (heundisk.heun.heung) against references that do not share its code.

* DLMF 31.7.1: Hℓ(2, αβ; α, β, γ, α+β−2γ+1; z) = 2F1(α/2, β/2; γ; z(2 − z)) where the image
  path of the segment [0, z] does not cross 2F1's cut (Re z < 1), evaluated by mpmath.hyp2f1
  and by flint's acb.hypgeom_2f1; beyond (Re z > 1, the cut edges), the same identity through
  the connection formula of 2F1 at 1 (DLMF 15.8.4), written here and itself checked against the
  direct form where both hold;
* the Maclaurin series (DLMF 31.3.3) summed in mpmath at three times the precision inside the
  disc (no ball, no tail bound: enough terms that the next hundred are negligible);
* the ODE residual at 50 digits (a sanity check, not independent of the definition).

The proven claim is tested on the balls themselves (the reference must lie in them), and each
tail bound is broken once to show that these tests then fail.

Tolerances: a returned value is the midpoint of a ball of relative radius ≤ 2^-(dps·log2 10 + 1)
(≤ 0.5·10^-dps of max(|Re|, |Im|)), rounded once per part to dps digits (≤ 0.5·10^(1-dps)),
so |value − ref| ≤ 0.8·10^(1-dps)·|ref|; the tests allow 4·10^(1-dps)·|ref| (a 5× margin).
"""

from __future__ import annotations

import mpmath
import numpy as np
import pytest
from flint import acb

from heundisk.core.balls import bits_for, working_precision
from heundisk.errors import HeundiskError, ParameterError, PrecisionLossError
from heundisk.heun import continuation, heung, heung_path, series
from heundisk.heun.continuation import Continuation
from heundisk.heun.equation import HeunEquation, exact_complex

# DLMF 31.7.1 with alpha = 1/2, beta = 3/2, gamma = 1/3: q = alpha beta, delta = 7/3
REAL = {"a": 2, "q": "3/4", "alpha": "1/2", "beta": "3/2", "gamma": "1/3", "delta": "7/3"}
# complex parameters: alpha = 0.5+0.3j, beta = 1.2-0.1j, gamma = 0.7+0.2j
AL, BE, GA = "0.5+0.3j", "1.2-0.1j", "0.7+0.2j"


def _complex_set() -> dict[str, object]:
    al, be, ga = (exact_complex(x, "p") for x in (AL, BE, GA))
    one = exact_complex(1, "p")
    q = al * be
    delta = al + be - ga.scale(2) + one
    return {"a": 2, "q": str(q), "alpha": AL, "beta": BE, "gamma": GA, "delta": str(delta)}


COMPLEX = _complex_set()


def _pars(p: dict[str, object]) -> tuple[object, ...]:
    return tuple(p[k] for k in ("a", "q", "alpha", "beta", "gamma", "delta"))


def _tol(dps: int) -> mpmath.mpf:
    return 4 * mpmath.mpf(10) ** (1 - dps)


def ref_2f1(p: dict[str, object], z: object, dps: int, derivative: int = 0) -> mpmath.mpc:
    """Hℓ by DLMF 31.7.1 at dps + 20 digits: the direct form for Re z < 1, else 15.8.4."""
    with mpmath.workdps(dps + 20):
        al, be, ga = (
            mpmath.mpmathify(exact_complex(p[k], k).mp()) for k in ("alpha", "beta", "gamma")
        )
        z = mpmath.mpmathify(exact_complex(z, "z").mp())
        a, b, c = al / 2, be / 2, ga
        if mpmath.re(z) < 1:
            w = z * (2 - z)
            if derivative:
                return a * b / c * mpmath.hyp2f1(a + 1, b + 1, c + 1, w) * (2 - 2 * z)
            return mpmath.hyp2f1(a, b, c, w)
        return connection_form(a, b, c, z, derivative)


def connection_form(a, b, c, z, derivative=0):
    """2F1(a, b; c; 1 - u), u = (1 - z)^2, by the connection formula at 1 (DLMF 15.8.4).

    ((1 - z)^2)^(c-a-b) is (1 - z)^(2(c-a-b)) with the principal power: continuous along the
    segment [0, z] for z off [1, inf), as the principal branch of Hℓ is.
    """
    s = c - a - b
    A = mpmath.gamma(c) * mpmath.gamma(s) / (mpmath.gamma(c - a) * mpmath.gamma(c - b))
    B = mpmath.gamma(c) * mpmath.gamma(-s) / (mpmath.gamma(a) * mpmath.gamma(b))
    u = (1 - z) ** 2
    if derivative:
        f = lambda x: connection_form(a, b, c, x)  # noqa: E731
        return mpmath.diff(f, z)
    power = mpmath.exp(2 * s * mpmath.log(1 - z))
    return A * mpmath.hyp2f1(a, b, a + b - c + 1, u) + B * power * mpmath.hyp2f1(
        c - a, c - b, s + 1, u
    )


def test_connection_form_agrees_with_direct_form():
    """The reference for Re z > 1 is itself checked where both forms hold (Re z < 1)."""
    with mpmath.workdps(40):
        a, b, c = mpmath.mpf(1) / 4, mpmath.mpf(3) / 4, mpmath.mpf(1) / 3
        for z in (mpmath.mpc("0.5", "0.3"), mpmath.mpc("-0.5", "2"), mpmath.mpc("0.9", "-0.1")):
            d = mpmath.hyp2f1(a, b, c, z * (2 - z)) - connection_form(a, b, c, z)
            assert abs(d) < mpmath.mpf(10) ** -35, f"difference {d}"


INSIDE = ["0.5", "-0.3", "0.2+0.3j"]
NEAR_ONE = ["0.999999", "0.9999999-0.5j"]
FAR = ["-3", "0.5+2j", "-50j", "-30+40j"]
BEYOND = ["1.5+1e-12j", "1.5-1e-12j", "1.5+0.3j", "3+0.5j", "30+40j", "1.999+1e-9j"]


@pytest.mark.parametrize("dps", [16, 30, 100])
@pytest.mark.parametrize("z", INSIDE + NEAR_ONE + FAR + BEYOND)
def test_real_parameters_against_2f1(z, dps):
    v = heung(*_pars(REAL), z, dps=dps)
    ref = ref_2f1(REAL, z, dps)
    err = abs(v - ref) / abs(ref)
    assert err < _tol(dps), f"relative error {mpmath.nstr(err, 3)} at z = {z}, dps = {dps}"


@pytest.mark.parametrize(
    "z", ["0.5", "0.999999", "-3", "0.5+2j", "1.5+1e-12j", "1.5-1e-12j", "-50j"]
)
def test_complex_parameters_against_2f1(z):
    dps = 30
    v = heung(*_pars(COMPLEX), z, dps=dps)
    ref = ref_2f1(COMPLEX, z, dps)
    err = abs(v - ref) / abs(ref)
    assert err < _tol(dps), f"relative error {mpmath.nstr(err, 3)} at z = {z}"


@pytest.mark.parametrize("z", ["0.5", "-3", "0.5+2j", "0.9+0.3j"])
def test_against_flint_2f1(z):
    """flint's hypgeom_2f1 (another implementation, with its own error bounds) as reference."""
    dps = 50
    v = heung(*_pars(COMPLEX), z, dps=dps)
    with working_precision(bits_for(dps + 20)):
        al, be, ga = (exact_complex(x, "p").ball() for x in (AL, BE, GA))
        zb = exact_complex(z, "z").ball()
        ref = (zb * (2 - zb)).hypgeom_2f1(al / 2, be / 2, ga)  # the argument is self
        with mpmath.workdps(dps + 20):
            refm = mpmath.mpc(
                ref.real.mid().str(dps + 15, radius=False),
                ref.imag.mid().str(dps + 15, radius=False),
            )
    err = abs(v - refm) / abs(refm)
    assert err < _tol(dps), f"relative error {mpmath.nstr(err, 3)} at z = {z}"


@pytest.mark.parametrize("z", ["0.5", "-3", "0.5+2j", "1.5+1e-12j", "0.999999"])
def test_derivative_against_2f1(z):
    dps = 30
    v = heung(*_pars(REAL), z, 1, dps=dps)
    ref = ref_2f1(REAL, z, dps, derivative=1)
    err = abs(v - ref) / abs(ref)
    assert err < _tol(dps), f"relative error {mpmath.nstr(err, 3)} at z = {z}"


def _direct_sum(p, z, dps):
    """The Maclaurin series by DLMF 31.3.3 in mpmath at 3 dps, summed until 100 terms are tiny."""
    with mpmath.workdps(3 * dps):
        a, q, al, be, ga, de = (
            mpmath.mpmathify(exact_complex(p[k], k).mp())
            for k in ("a", "q", "alpha", "beta", "gamma", "delta")
        )
        ep = al + be + 1 - ga - de
        z = mpmath.mpmathify(exact_complex(z, "z").mp())
        c = [mpmath.mpf(1), q / (a * ga)]
        total, zk = c[0] + c[1] * z, z
        small = 0
        j = 1
        while small < 100:
            P = (j - 1 + al) * (j - 1 + be)
            Q = j * ((j - 1 + ga) * (1 + a) + a * de + ep)
            R = (j + 1) * (j + ga)
            c.append(((Q + q) * c[j] - P * c[j - 1]) / (a * R))
            zk *= z
            term = c[-1] * zk
            total += term
            small = small + 1 if abs(term) < mpmath.mpf(10) ** (-2 * dps) * abs(total) else 0
            j += 1
        return total


GENERIC = {
    "a": "0.3+1.1j",
    "q": "-0.7+0.2j",
    "alpha": "2.5",
    "beta": "-1.3+0.4j",
    "gamma": "1.7",
    "delta": "0.6-0.3j",
}


@pytest.mark.parametrize("dps", [16, 100])
@pytest.mark.parametrize("z", ["0.4", "0.3-0.45j", "-0.55+0.2j"])
def test_generic_parameters_against_direct_sum(z, dps):
    """Inside the disc |z| < min(1, |a|) = 1.14..., on parameters with no closed form."""
    v = heung(*_pars(GENERIC), z, dps=dps)
    ref = _direct_sum(GENERIC, z, dps)
    err = abs(v - ref) / abs(ref)
    assert err < _tol(dps), f"relative error {mpmath.nstr(err, 3)} at z = {z}"


def test_ode_residual_at_50_digits():
    """Sanity check (not independent): Hℓ solves DLMF 31.2.1 far from 0, past both cuts' ends.

    Central differences with h = 1e-20 on values proven to 100 digits: the truncation error
    of the second difference is O(h^2 f^(4)) ~ 1e-40, its rounding 1e-100/h^2 = 1e-60.
    """
    pars = _pars(GENERIC)
    with mpmath.workdps(100):
        a, q, al, be, ga, de = (mpmath.mpmathify(exact_complex(x, "p").mp()) for x in pars)
        ep = al + be + 1 - ga - de
        z = mpmath.mpc("2.5", "-1.5")
        h = mpmath.mpf(10) ** -20
        f = lambda x: heung(*pars, x, dps=100)  # noqa: E731
        w, wp, wm = f(z), f(z + h), f(z - h)
        w1 = (wp - wm) / (2 * h)
        w2 = (wp - 2 * w + wm) / h**2
        r = w2 + (ga / z + de / (z - 1) + ep / (z - a)) * w1
        r += (al * be * z - q) / (z * (z - 1) * (z - a)) * w
        d1 = heung(*pars, z, 1, dps=100) - w1
    assert abs(r) < mpmath.mpf(10) ** -30 * abs(w), f"residual {mpmath.nstr(r, 3)}"
    assert abs(d1) < mpmath.mpf(10) ** -30 * abs(w1), f"derivative {mpmath.nstr(d1, 3)}"


def test_balls_contain_the_reference():
    """The proven claim itself: the ball of Hℓ at 60 digits contains the 2F1 reference."""
    eq = HeunEquation.read(*_pars(REAL))
    bits = bits_for(60)
    for z in ["0.5", "0.999999", "-3", "1.5+1e-12j", "30+40j"]:
        with working_precision(bits + 16):
            w, _ = Continuation(eq, bits).principal(exact_complex(z, "z"))
        ref = ref_2f1(REAL, z, 80)
        with working_precision(bits_for(90)):
            refb = acb(mpmath.nstr(ref.real, 85), mpmath.nstr(mpmath.im(ref), 85))
            assert (w - refb).contains(0), f"reference outside the ball at z = {z}: {w} vs {refb}"
            assert w.rel_accuracy_bits() > 150, f"ball too wide at z = {z}: {w}"


# --- a broken bound is caught -----------------------------------------------------------------


def _few_terms(bits, eta, s):
    return 3  # the planner's guess is made useless: only the proven bound can raise the order


def test_broken_maclaurin_tail_is_caught(monkeypatch):
    """Inside the disc: with the order left to the proof, a too-small tail gives wrong digits."""
    z, dps = "0.45", 30
    ref = ref_2f1(REAL, z, dps)
    monkeypatch.setattr(series, "terms_for", _few_terms)
    good = heung(*_pars(REAL), z, dps=dps)  # the true bound raises the order: still right
    assert abs(good - ref) < _tol(dps) * abs(ref), f"error {abs(good - ref)}"
    real_bounds = series.tail_bounds
    monkeypatch.setattr(
        series, "tail_bounds", lambda *a: tuple(t * 2.0**-300 for t in real_bounds(*a))
    )
    bad = heung(*_pars(REAL), z, dps=dps)
    assert abs(bad - ref) > 1e6 * _tol(dps) * abs(ref), f"the broken bound went unnoticed: {bad}"


def test_broken_continuation_tail_is_caught(monkeypatch):
    """Beyond the disc: the same for the tail of the continuation steps."""
    z, dps = "0.5+2j", 30
    ref = ref_2f1(REAL, z, dps)
    monkeypatch.setattr(continuation, "terms_for", _few_terms)
    good = heung(*_pars(REAL), z, dps=dps)
    assert abs(good - ref) < _tol(dps) * abs(ref), f"error {abs(good - ref)}"
    real_bounds = continuation.tail_bounds
    monkeypatch.setattr(
        continuation, "tail_bounds", lambda *a: tuple(t * 2.0**-300 for t in real_bounds(*a))
    )
    bad = heung(*_pars(REAL), z, dps=dps)
    assert abs(bad - ref) > 1e6 * _tol(dps) * abs(ref), f"the broken bound went unnoticed: {bad}"


def test_residues_of_the_majorant():
    """The partial fractions behind M_A, M_B (continuation's docstring), by sympy."""
    import sympy as sp

    z, a, q, al, be = sp.symbols("z a q alpha beta")
    B = -(al * be * z - q) / (z * (z - 1) * (z - a))
    expected = {0: q / a, 1: (q - al * be) / (1 - a), a: (q - al * be * a) / (a * (a - 1))}
    for p, r in expected.items():
        assert sp.simplify(sp.residue(B, z, p) - r) == 0, f"residue at {p}"
    assert sp.simplify(sp.limit(z * B, z, sp.oo)) == 0  # no polynomial part


# --- paths and branches --------------------------------------------------------------------------


def test_path_around_one_gives_the_monodromy():
    """Clockwise once around z = 1: the term (1 − z)^(2σ) of the reference gains exp(−4πiσ)."""
    dps = 30
    loop = ["0.5", "1+0.5j", "1.5", "1-0.5j", "0.5"]
    v = heung_path(*_pars(REAL), loop, dps=dps)
    with mpmath.workdps(dps + 20):
        a, b, c = mpmath.mpf(1) / 4, mpmath.mpf(3) / 4, mpmath.mpf(1) / 3
        s = c - a - b
        z = mpmath.mpf("0.5")
        A = mpmath.gamma(c) * mpmath.gamma(s) / (mpmath.gamma(c - a) * mpmath.gamma(c - b))
        B = mpmath.gamma(c) * mpmath.gamma(-s) / (mpmath.gamma(a) * mpmath.gamma(b))
        u = (1 - z) ** 2
        ref = A * mpmath.hyp2f1(a, b, a + b - c + 1, u) + B * mpmath.exp(-4j * mpmath.pi * s) * (
            1 - z
        ) ** (2 * s) * mpmath.hyp2f1(c - a, c - b, s + 1, u)
    assert abs(v - ref) < _tol(dps) * abs(ref), f"{v} vs {ref}"
    principal = heung_path(*_pars(REAL), ["0.3+0.3j", "0.5"], dps=dps)
    assert abs(principal - ref_2f1(REAL, "0.5", dps)) < _tol(dps), f"{principal}"


def test_sequences_and_arrays():
    zs = ["0.5", "-3", "0.5+2j"]
    lst = heung(*_pars(REAL), zs, dps=20)
    arr = heung(*_pars(REAL), np.array([0.5, -3.0]), dps=20)
    assert isinstance(lst, list) and len(lst) == 3
    assert isinstance(arr, np.ndarray) and arr.dtype == object and arr.shape == (2,)
    for z, v in zip(zs, lst, strict=True):
        ref = ref_2f1(REAL, z, 20)
        assert abs(v - ref) < _tol(20) * abs(ref), f"z = {z}: {v}"
    assert abs(arr[1] - lst[1]) < _tol(20) * abs(lst[1])


def test_real_in_real_out_and_precision_is_restored():
    import flint

    before, dps_before = flint.ctx.prec, mpmath.mp.dps
    v = heung(*_pars(REAL), "-3", dps=40)
    assert isinstance(v, mpmath.mpf)
    assert isinstance(heung(*_pars(REAL), "-3+0.1j"), mpmath.mpc)
    assert flint.ctx.prec == before and mpmath.mp.dps == dps_before


@pytest.mark.parametrize(
    "kwargs, name",
    [
        ({"a": 0}, "a"),
        ({"a": "1"}, "a"),
        ({"gamma": 0}, "gamma"),
        ({"gamma": "-2"}, "gamma"),
        ({"q": "x"}, "q"),
        ({"z": "1.5"}, "z"),
        ({"z": "1"}, "z"),
        ({"z": 2}, "z"),
        ({"z": "1e400"}, "z"),  # on the cut beyond the float range (was an OverflowError)
        ({"a": "1+1j", "z": "2+2j"}, "z"),
        ({"dps": 0}, "dps"),
        ({"dps": 10001}, "dps"),
        ({"derivative": 2}, "derivative"),
    ],
)
def test_bad_input_names_the_parameter(kwargs, name):
    args = dict(REAL, z="0.5", derivative=0, dps=15)
    args.update(kwargs)
    with pytest.raises(ParameterError) as info:
        heung(**args)
    assert info.value.name == name
    assert "\n" not in str(info.value)


def test_uncertifiable_value_raises():
    """q = αβ = 0 with α = 0: Hℓ ≡ 1, fine; but Hℓ' ≡ 0 has no relative digits."""
    with pytest.raises(PrecisionLossError):
        heung(2, 0, 0, 1, 1, 1, "0.5", 1)
    assert issubclass(PrecisionLossError, HeundiskError)


def test_large_parameters():
    """α = 20, β = 25 (q = 500): a growing, oscillating function; 2F1 reference."""
    p = {
        "a": 2,
        "q": 500,
        "alpha": 20,
        "beta": 25,
        "gamma": "3.3",
        "delta": "39.4",
    }  # 20 + 25 - 6.6 + 1
    for z in ["0.5", "-2+1j", "1.5+0.5j"]:
        v = heung(*_pars(p), z, dps=30)
        ref = ref_2f1(p, z, 30)
        err = abs(v - ref) / abs(ref)
        assert err < _tol(30), f"relative error {mpmath.nstr(err, 3)} at z = {z}"


@pytest.mark.slow
@pytest.mark.parametrize("z", ["0.5", "0.999999", "-3", "0.5+2j", "1.5+1e-12j", "-50j"])
def test_thousand_digits(z):
    dps = 1000
    v = heung(*_pars(REAL), z, dps=dps)
    ref = ref_2f1(REAL, z, dps)
    err = abs(v - ref) / abs(ref)
    assert err < _tol(dps), f"relative error {mpmath.nstr(err, 3)} at z = {z}"


# DLMF 31.3's symmetry a -> 1/a: Hl(a, q; α, β, γ, δ; z) = Hl(1/a, q/a; α, β, γ, ε; z/a), so the
# instance REAL at z is the instance HALF at w = z/2, whose a = 1/2: next to z = a
HALF = {"a": "1/2", "q": "3/8", "alpha": "1/2", "beta": "3/2", "gamma": "1/3", "delta": "1/3"}


def test_symmetry_a_to_one_over_a_by_direct_sums():
    """The reference for next-to-a is itself checked where both series converge."""
    for w, z in (("0.2", "0.4"), ("0.1+0.2j", "0.2+0.4j")):
        d = _direct_sum(HALF, w, 40) - _direct_sum(REAL, z, 40)
        assert abs(d) < mpmath.mpf(10) ** -38, f"difference {d}"


@pytest.mark.parametrize("dps", [16, 50])
@pytest.mark.parametrize(
    "w, z",
    [("0.4999999", "0.9999998"), ("0.5+1e-9j", "1+2e-9j"), ("0.5-1e-9j", "1-2e-9j"),
     ("0.7+0.01j", "1.4+0.02j")],
)  # fmt: skip
def test_next_to_a(w, z, dps):
    v = heung(*_pars(HALF), w, dps=dps)
    ref = ref_2f1(REAL, z, dps)
    err = abs(v - ref) / abs(ref)
    assert err < _tol(dps), f"relative error {mpmath.nstr(err, 3)} at w = {w}"


def _linear_heun_polynomial(a, gamma, delta, q):
    """β making Hℓ a polynomial of degree 1 for α = −1 (DLMF 31.5): c_2 = 0 in 31.3.3.

    With α = −1, a R_1 c_2 = (Q_1 + q) c_1 − P_1 c_0 = (Q_1 + q) q/(aγ) + β, and
    Q_1 = γ(1 + a) + aδ + ε = aγ + aδ − δ + β; c_2 = 0 then gives β exactly (sympy), and every
    later coefficient vanishes (P_2 = (1 + α)(1 + β) = 0). Hℓ = 1 + q z/(aγ) on the whole plane.
    """
    import sympy as sp

    a, gamma, delta, q = (sp.nsimplify(x) for x in (a, gamma, delta, q))
    beta = -q * (a * gamma + a * delta - delta + q) / (q + a * gamma)
    beta = sp.nsimplify(sp.simplify(beta))
    re, im = sp.re(beta), sp.im(beta)
    text = f"{re}+{im}j" if im >= 0 else f"{re}{im}j"
    return text.replace(" ", ""), complex(q / (a * gamma))


@pytest.mark.parametrize("a", ["2", "1+1j"])
@pytest.mark.parametrize("z", ["-3", "0.999999", "1.5+1e-12j", "1.5-1e-12j", "50j", "30-40j"])
def test_heun_polynomial_everywhere(a, z):
    """An exact reference far out and across the cuts: the polynomial has no branch."""
    beta, slope = _linear_heun_polynomial(a.replace("j", "*I"), "1/3", "1/2", 1)
    v = heung(a, 1, -1, beta, "1/3", "1/2", z, dps=30)
    with mpmath.workdps(50):
        # the slope q/(aγ) exactly, from the strings
        ax = mpmath.mpmathify(exact_complex(a, "a").mp())
        ref = 1 + mpmath.mpmathify(exact_complex(z, "z").mp()) * 3 / ax
    err = abs(v - ref) / abs(ref)
    assert err < _tol(30), f"relative error {mpmath.nstr(err, 3)} at z = {z}, a = {a}"
    assert abs(complex(3 / complex(exact_complex(a, "a"))) - slope) < 1e-12


def test_thirty_digits_from_z_equal_one():
    """z = 1 − 10^-30: steps of 10^-31 (they once stalled in floats); Hℓ ≈ 10^40 here."""
    z = "0." + "9" * 30
    v = heung(*_pars(REAL), z, dps=30)
    with mpmath.workdps(80):
        a, b, c = mpmath.mpf(1) / 4, mpmath.mpf(3) / 4, mpmath.mpf(1) / 3
        ref = connection_form(a, b, c, mpmath.mpmathify(exact_complex(z, "z").mp()))
    err = abs(v - ref) / abs(ref)
    assert err < _tol(30), f"relative error {mpmath.nstr(err, 3)}"
