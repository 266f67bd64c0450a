"""Independent references for the 2F1 tests: Frobenius series of the Heun form (24) + odefun.

Nothing here uses 2F1. b1 = Σ c_n tⁿ (c0 = 1) from the recurrence of BRIEF.md; b2 = C b1 ln t +
t⁻² Σ d_n tⁿ (d0 = 1, d2 = 0) from its inhomogeneous recurrence, derived from
L[f ln t] = ln t·L[f] + Σ c_n t^{n-1} ((2n+2) + 4n t² + (2n−2) t⁴) for the operator
L = t(1+t²)² ∂² + (3−t²)(1+t²) ∂ − (4γt − 2δt² + 2δ):

    ν(ν+2) d_{ν+2} = 2δ d_{ν+1} + (4γ − 2(ν−2)²) d_ν − 2δ d_{ν−1} − (ν−4)(ν−6) d_{ν−2} − C r_ν,
    r_ν = (2ν+2) c_ν + 4(ν−2) c_{ν−2} + (2ν−10) c_{ν−4},   C = 2(γ − 2 − δ²).

For θ > SERIES_MAX the series is continued with mpmath.odefun from θ = SERIES_MAX.
"""

from __future__ import annotations

import mpmath

SERIES_MAX = mpmath.mpf("1.0")


def _coefficients(g, d, n_terms):
    c = [mpmath.mpf(1)]
    for n in range(1, n_terms):

        def cc(k):
            return c[k] if k >= 0 else 0

        rhs = (
            2 * d * cc(n - 1)
            + (4 * g - 2 * (n - 2) ** 2) * cc(n - 2)
            - 2 * d * cc(n - 3)
            - (n - 4) * (n - 6) * cc(n - 4)
        )
        c.append(rhs / (n * (n + 2)))
    C = 2 * (g - 2 - d**2)
    dd = [mpmath.mpf(1)]
    residual_nu0 = None
    for n in range(1, n_terms):
        nu = n - 2

        def dk(k):
            return dd[k] if k >= 0 else 0

        def ck(k):
            return c[k] if k >= 0 else 0

        r = (2 * nu + 2) * ck(nu) + 4 * (nu - 2) * ck(nu - 2) + (2 * nu - 10) * ck(nu - 4)
        rhs = (
            2 * d * dk(n - 1)
            + (4 * g - 2 * (nu - 2) ** 2) * dk(n - 2)
            - 2 * d * dk(n - 3)
            - (nu - 4) * (nu - 6) * dk(n - 4)
            - C * r
        )
        if nu == 0:
            residual_nu0 = rhs  # must vanish: that is what fixes C
            dd.append(mpmath.mpf(0))
        else:
            dd.append(rhs / (nu * (nu + 2)))
    return c, dd, C, residual_nu0


def series_pair(g, d, theta, dps):
    """((b1, b1'), (b2, b2')) at θ from the t-series, working at `dps` digits."""
    with mpmath.workdps(dps):
        theta = mpmath.mpf(theta)
        t = mpmath.tan(theta / 2)
        # terms until t^n < 10^-(dps+5) (coefficients grow at most polynomially for t < 1)
        n_terms = int((dps + 10) / -float(mpmath.log10(t))) + 40
        c, dd, C, _ = _coefficients(g, d, n_terms)
        b1 = mpmath.polyval(c[::-1], t)
        db1 = mpmath.polyval([k * c[k] for k in range(len(c) - 1, 0, -1)], t)
        D = mpmath.polyval(dd[::-1], t)
        dD = mpmath.polyval([k * dd[k] for k in range(len(dd) - 1, 0, -1)], t)
        lt = mpmath.log(t)
        b2 = C * b1 * lt + D / t**2
        db2 = C * (db1 * lt + b1 / t) + dD / t**2 - 2 * D / t**3
        jac = (1 + t**2) / 2
        return (b1, db1 * jac), (b2, db2 * jac)


def frobenius_reference(g, d, thetas, dps):
    """{θ: ((b1, b1'), (b2, b2'))} for increasing θ values (series, then odefun)."""
    out = {}
    thetas = sorted(thetas)
    small = [th for th in thetas if th <= SERIES_MAX]
    for th in small:
        out[th] = series_pair(g, d, th, dps)
    large = [th for th in thetas if th > SERIES_MAX]
    if large:
        with mpmath.workdps(dps):
            (u, du), (v, dv) = series_pair(g, d, SERIES_MAX, dps + 10)

            def rhs(x, y):
                ct = mpmath.cot(x)
                return [y[1], -3 * ct * y[1] + (g + d * ct) * y[0], y[3],
                        -3 * ct * y[3] + (g + d * ct) * y[2]]  # fmt: skip

            sol = mpmath.odefun(rhs, SERIES_MAX, [u, du, v, dv])
            for th in large:
                y = sol(th)
                out[th] = ((y[0], y[1]), (y[2], y[3]))
    return out
