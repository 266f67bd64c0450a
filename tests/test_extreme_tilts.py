"""Valid tilts that were refused (issue 20, §3): tiny tilts, tilts next to π, next to π/2.

References are independent of the value under test: another method (heun's proven Frobenius
balls against the hypergeometric method's 2F1, and the reverse), more digits, or the leading
terms of b2 = t⁻² − 2δ t⁻¹ + C b1 ln t + … (t = tan(θ/2)), which fix b2 to every printed digit
at θ = 1e-250 (the rest is 10^-250 of it).
"""

from __future__ import annotations

import flint
import mpmath
import pytest

from heundisk import Disk, PrecisionLossError
from heundisk.core.balls import digits_of, working_precision
from heundisk.hypergeometric import connection
from heundisk.hypergeometric.flint_backend import solution_ball
from heundisk.solving.front import solve
from heundisk.tilt import tilt_at


def _agree(got, ref, digits):
    """The worst relative difference of (b, db/dθ, v0) of two tables, and whether it is small."""
    worst = mpmath.mpf(0)
    with mpmath.workdps(digits + 20):
        for col in ("b", "db_dtheta", "v0"):
            for u, v in zip(getattr(got, col), getattr(ref, col), strict=True):
                worst = max(worst, abs(u - v) / abs(v))
    # each value is rounded once to `digits` digits: one unit of the last place apart at most,
    # with a margin of 4
    return worst, worst <= 4 * mpmath.mpf(10) ** (1 - digits)


def test_log_solution_at_1e_250_by_hypergeometric():
    # regression: exit 1 ("could not certify 30 digits at theta = 1e-250"); flint's ball of
    # zeta = 1 - x had lost x (radius 2^-prec, x = 2e-250)
    toy = Disk.euler_toy()
    thetas = ["1e-250", "1e-300", "0.5"]
    got = solve(toy, thetas, solution="log", method="hypergeometric", dps=30)
    ref = solve(toy, thetas, solution="log", method="heun", dps=40)
    worst, ok = _agree(got, ref, 30)
    assert ok, f"hypergeometric against heun: worst relative difference {mpmath.nstr(worst, 3)}"
    # the leading terms: b2 = t^-2 (1 + O(t)), db2/dθ = -t^-3 (1 + O(t)) at t = 5e-251
    with mpmath.workdps(60):
        t = mpmath.tan(mpmath.mpf("1e-250") / 2)
        for value, lead in ((got.b[0], t**-2), (got.db_dtheta[0], -(t**-3))):
            rel = abs(value - lead) / abs(lead)
            assert rel < mpmath.mpf(10) ** -29, f"against the leading term: {mpmath.nstr(rel, 3)}"


def test_flint_ball_of_b2_at_a_tiny_tilt_certifies():
    # the check itself: the rigorous ball of b2 at 1e-250 holds its digits at ~60 digits' bits
    ball, dball = solution_ball(Disk.euler_toy(), "1e-250", bits=200, which="log")
    with working_precision(200):
        digits = min(digits_of(ball.real), digits_of(dball.real))
    assert digits > 40, f"the flint ball of b2 at 1e-250 certifies {float(digits):.1f} digits"


@pytest.mark.parametrize("method", ["heun", "hypergeometric"])
def test_thin_disk_next_to_pi(method):
    # regression: exit 1 with heun; pi - theta was read with an absolute slack of 10^-45 around
    # 1e-50, so the tilt ball reached across 0
    thin = Disk.thin()
    other = "hypergeometric" if method == "heun" else "heun"
    got = solve(thin, ["pi-1e-50", "3"], method=method, dps=30)
    ref = solve(thin, ["pi-1e-50", "3"], method=other, dps=40)
    worst, ok = _agree(got, ref, 30)
    assert ok, f"{method} against {other} next to pi: worst relative difference {worst}"


def test_reflected_point_is_read_to_its_own_relative_precision():
    with mpmath.workdps(40), working_precision(200):
        t = tilt_at("pi-1e-50", 40, True)
        rel = t.radius / abs(flint.arb(t.point))
    # two units of the working precision (40 digits), relative to pi - theta = 1e-50; it was
    # 10^-45 absolute, 10^5 relative
    assert t.reflected and rel < flint.arb(10) ** -38, f"radius of pi - theta, relative: {rel}"


def test_sin_of_a_reflected_tilt_comes_from_pi_minus_theta():
    # the relation (17) needs sin θ; next to π the ball of θ itself holds it only to 10^-50
    with mpmath.workdps(40), working_precision(200):
        t = tilt_at("pi-1e-300", 40, True)
        s, c = t.sin_cos()
        rel = abs(s - flint.arb("1e-300")) / flint.arb("1e-300")
        assert rel < flint.arb(10) ** -35, f"sin(pi - 1e-300) relative error {rel}"
        assert (c + 1).contains(0) or abs(c + 1) < flint.arb(10) ** -35


@pytest.mark.slow
def test_thin_disk_at_pi_minus_1e_300():
    thin = Disk.thin()
    got = solve(thin, ["pi-1e-300", "1e-300"], method="hypergeometric", dps=30)
    ref = solve(thin, ["pi-1e-300", "1e-300"], method="heun", dps=40)
    worst, ok = _agree(got, ref, 30)
    assert ok, f"hypergeometric against heun at pi - 1e-300: worst relative difference {worst}"


def test_ode_just_past_half_pi_at_450_digits():
    # regression: exit 1 ("is it 0 there?"): the Taylor step of length 1e-400 from pi/2 had
    # a float eta of 0 and gave up (a NaN-wide ball); b2 ~ -5.49 there
    thin = Disk.thin()
    got = solve(thin, ["pi/2+1e-400"], solution="log", method="ode", dps=450)
    ref = solve(thin, ["pi/2+1e-400"], solution="log", method="heun", dps=460)
    worst, ok = _agree(got, ref, 450)
    assert ok, f"ode against heun at pi/2 + 1e-400: worst relative difference {worst}"
    assert abs(got.b[0] + mpmath.mpf("5.49023765369944")) < 1e-13


def test_a_refusal_names_only_the_failing_tilt(monkeypatch):
    # regression: one failing tilt refused "at theta = 1e-10, 0.5, 1e-300" (every tilt). A
    # method that cannot certify 0.5 (injected) is refused there, and there alone
    original = connection.evaluate

    def failing(disk, thetas, *args, **kwargs):
        thetas = list(thetas)
        if any(abs(float(t) - 0.5) < 1e-9 for t in thetas):
            raise PrecisionLossError("injected: no digits at 0.5")
        return original(disk, thetas, *args, **kwargs)

    import heundisk.hypergeometric as hyp

    monkeypatch.setattr(hyp, "evaluate", failing)
    with pytest.raises(PrecisionLossError) as err:
        solve(Disk.euler_toy(), ["1e-10", "0.5", "1e-300"], method="hypergeometric", dps=20)
    message = str(err.value)
    assert "theta = 0.5" in message and "1e-10" not in message and "1e-300" not in message, message
    # the other tilts alone are certified: the refusal is the failing tilt's, not the batch's
    assert len(solve(Disk.euler_toy(), ["1e-10", "1e-300"], method="hypergeometric", dps=20).b) == 2


def test_a_refusal_counts_the_failing_tilts(monkeypatch):
    original = connection.evaluate
    bad = {0.5, 0.6, 0.7, 0.8}

    def failing(disk, thetas, *args, **kwargs):
        thetas = list(thetas)
        if any(round(float(t), 9) in bad for t in thetas):
            raise PrecisionLossError("injected")
        return original(disk, thetas, *args, **kwargs)

    import heundisk.hypergeometric as hyp

    monkeypatch.setattr(hyp, "evaluate", failing)
    with pytest.raises(PrecisionLossError, match=r"4 of 5 tilts, theta = 0\.5, 0\.6, 0\.7 and 1"):
        solve(Disk.euler_toy(), ["0.5", "0.6", "0.7", "0.8", "0.2"], method="hypergeometric")


def test_taylor_step_below_float_range():
    # the engine alone: the system (17)-(18) of the thin disk in t = tan(θ/2), one step of
    # length 1e-400 from t = 1 (θ = π/2). The float η = reach/ρ of the step was 0.0, taken
    # for "no bound": two terms, an infinite tail, a NaN-wide ball. Reference: y moves by
    # O(1e-400) over the step
    from flint import arb

    from heundisk.integrate import rational_system
    from heundisk.taylor import taylor_solve

    thin = Disk.thin()
    system = rational_system(thin.alpha, thin.beta, thin.e)
    with working_precision(1600):
        y0 = [arb("-5.49"), arb("5.36")]
        (y,) = taylor_solve(system, arb(1), y0, [1 - arb("1e-400")], bits=1500)
        for got, start in zip(y, y0, strict=True):
            assert got.is_finite() and got.rad() < arb(10) ** -440, got.rad()
            assert abs(got - start) < arb(10) ** -390, got - start


def test_cli_table_at_1e_250_exits_0(capsys):
    # the command of the issue, which exited 1
    from heundisk.cli import main

    argv = ["table", "--disk", "euler-toy", "--solution", "log", "--theta", "1e-250"]
    assert main([*argv, "--method", "hypergeometric", "--dps", "30"]) == 0
    row = capsys.readouterr().out.strip().splitlines()[-1].split(",")
    with mpmath.workdps(40):
        t = mpmath.tan(mpmath.mpf("1e-250") / 2)
        assert abs(mpmath.mpf(row[1]) * t**2 - 1) < mpmath.mpf(10) ** -29, row


def test_the_method_default_guard_is_evaluate_s():
    from heundisk.hypergeometric._precision import GUARD
    from heundisk.methods import hypergeometric as method

    assert method._DEFAULT_GUARD == GUARD
