"""The rows of issue 13's speed table, measured in one run, with their in-run ratios (not a test).

Run: ``make bench`` (all rows), or ``.venv/bin/python benchmarks/bench_issue13.py [--quick]``
(``--quick`` skips the single points at 3000 and 10 000 digits, which take minutes).

Every row is timed in this process, so that its ratio to the reference beside it (mpmath's
``hyp2f1`` per point, scipy's DOP853) is a ratio of two timings on the same loaded machine; the
absolute figures move with the load of the (shared) machine, the ratios much less. Cold rows
clear the caches of expansions first; the best of REPEAT runs is kept.
"""

from __future__ import annotations

import argparse
import cProfile
import math
import os
import platform
import pstats
import shutil
import subprocess
import sys
import time

import mpmath
import numpy as np

from heundisk import Disk
from heundisk.frobenius import evaluate
from heundisk.frobenius import fast as fast64
from heundisk.frobenius.continuation import expansions
from heundisk.solving.front import InitialState, solve

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from _timing import best  # the scripts beside this one
from bench_frobenius import hyp2f1_pointwise

DISK = Disk.euler_toy()
STATE_ARGS = ("pi/4", "1", "0.5")
STATE = InitialState(*STATE_ARGS)
GRID = "pi/2000:pi/2:1000"
REPEAT = 3
HERE = os.path.dirname(os.path.abspath(__file__))


def _best(fn, repeat: int = REPEAT) -> float:
    return best(fn, repeat)


def _cold(fn):
    def run():
        expansions.cache_clear()
        fn()

    return run


def _cli(*args: str) -> None:
    from heundisk.cli import main

    if main(["table", *args, "--output", os.devnull]) != 0:
        raise RuntimeError(f"heundisk table {' '.join(args)} failed")


def hyp2f1_per_point(dps: int) -> float:
    """Seconds per point of b1 and b1' by plain mpmath hyp2f1 (bench_frobenius's row, sampled)."""
    thetas = _thetas_mp(1000, dps)
    return hyp2f1_pointwise(DISK, thetas, 1, 0, dps) / len(thetas)


def profile_line() -> str:
    """How often the expression parser runs for a 1000-point table (the per-point parse is gone)."""
    from heundisk.cli import main

    prof = cProfile.Profile()
    prof.enable()
    main(["table", "--theta", GRID, "--dps", "50", "--output", os.devnull])
    prof.disable()
    st = pstats.Stats(prof).stats  # type: ignore[attr-defined]
    calls = {"_expression": 0, "parse": 0, "parse_theta": 0}
    for (path, _line, name), (_cc, nc, *_rest) in st.items():
        if name == "_expression" and path.endswith("tilt.py"):
            calls["_expression"] += nc
        elif name == "parse" and path.endswith("ast.py"):
            calls["parse"] += nc
        elif name == "parse_theta" and path.endswith("tilt.py"):
            calls["parse_theta"] += nc
    return (
        f"cProfile of `heundisk table --theta {GRID} --dps 50`: ast.parse called "
        f"{calls['parse']} times, the expression evaluator {calls['_expression']} times, "
        f"parse_theta {calls['parse_theta']} times (exact tilts: O(1), no ast) for 1000 points"
    )


def _thetas_mp(n: int, dps: int) -> list:
    with mpmath.workdps(dps + 20):
        return [mpmath.pi / 2 * k / n for k in range(1, n + 1)]


def core_cold(dps: int) -> float:
    ths = _thetas_mp(1000, dps)
    return _best(_cold(lambda: evaluate(DISK, ths, "0.7", "-0.3", dps=dps)))


def solve_cold(dps: int) -> float:
    ths = _thetas_mp(1000, dps)
    return _best(_cold(lambda: solve(DISK, ths, solution=STATE, dps=dps)))


def float64_rows() -> tuple[float, float, float, float, float]:
    """(seconds, error, setup seconds, DOP853 seconds, DOP853 error) for 10^6 points of a state."""
    from heundisk.integrate import evaluate_float64 as dop853

    th = np.linspace(0.0, np.pi / 2, 10**6 + 1)[1:]
    fast64._tables.cache_clear()
    fast64._basis_tables.cache_clear()
    t = time.perf_counter()
    solve(DISK, th[:4], solution=STATE, dps=None)
    setup = time.perf_counter() - t
    sec = _best(lambda: solve(DISK, th, solution=STATE, dps=None), 5)
    got = solve(DISK, th, solution=STATE, dps=None)
    # DOP853 warm: scipy imported and one call made first, then the best of 3 (as for our path)
    dop853(DISK, th[:10], float(mpmath.pi / 4), 1.0, 0.5)
    sec_d = _best(lambda: dop853(DISK, th, float(mpmath.pi / 4), 1.0, 0.5))
    b_d, db_d, v_d = dop853(DISK, th, float(mpmath.pi / 4), 1.0, 0.5)
    idx = np.linspace(0, th.size - 1, 200).astype(int)
    mths = [mpmath.mpf(float(x)) for x in th[idx]]
    ref = solve(DISK, mths, solution=STATE, dps=50)
    r1 = solve(DISK, mths, solution="regular", dps=30)
    r2 = solve(DISK, mths, solution="log", dps=30)
    from heundisk.methods.float64 import state_coefficients

    p, q = (abs(float(x)) for x in state_coefficients(DISK, *vars_of(STATE)))
    f = lambda col: np.array([float(x) for x in col])  # noqa: E731
    sb = p * np.abs(f(r1.b)) + q * np.abs(f(r2.b))
    sd = p * np.abs(f(r1.db_dtheta)) + q * np.abs(f(r2.db_dtheta))
    A, B, C = (abs(float(x.mid())) for x in fast64.spin_coefficients(DISK.alpha, DISK.beta, DISK.e))
    tt = th[idx]
    sv = (A * np.abs(np.cos(tt)) + B * np.sin(tt)) * sb + C * np.sin(tt) * sd

    def err(b, db, v):
        cols = ((b[idx], ref.b, sb), (db[idx], ref.db_dtheta, sd), (v[idx], ref.v0, sv))
        return max(float(np.max(np.abs(g - f(r)) / s)) for g, r, s in cols)

    return sec, err(got.b, got.db_dtheta, got.v0), setup, sec_d, err(b_d, db_d, v_d)


def vars_of(state: InitialState) -> tuple:
    return state.theta0, state.b0, state.v0


def one_point(dps: int, method: str, timeout: float, state: bool = False) -> str:
    """CPU seconds for b, db/dθ and v0 at θ = 1.2 through solve() in a fresh process (cold).

    The regular solution b1 by default; with `state`, the particular solution of :data:`STATE`
    (b1 and b2 at θ and at θ0: several times the work of b1 alone). CPU time of the process,
    not wall time, so that a busy machine does not inflate it (much).
    """
    solution = f"InitialState(*{STATE_ARGS!r})" if state else "'regular'"
    code = (
        "import time; from heundisk import Disk; "
        "from heundisk.solving.front import InitialState, solve; "
        f"t = time.process_time(); solve(Disk.euler_toy(), ['1.2'], solution={solution}, "
        f"method={method!r}, dps={dps}); print(time.process_time() - t)"
    )
    try:
        out = subprocess.run(
            [sys.executable, "-c", code], capture_output=True, text=True, timeout=timeout
        )
    except subprocess.TimeoutExpired:
        return f"> {timeout:.0f} s (stopped)"
    if out.returncode != 0:
        return "failed: " + out.stderr.strip().splitlines()[-1]
    return f"{float(out.stdout):.1f} s"


def help_seconds(*args: str) -> float:
    exe = shutil.which("heundisk", path=os.path.dirname(sys.executable)) or "heundisk"
    best = float("inf")
    for _ in range(5):
        t = time.perf_counter()
        subprocess.run([exe, *args, "--help"], capture_output=True, check=True)
        best = min(best, time.perf_counter() - t)
    return best


def _ms(x: float) -> str:
    return f"{x * 1e3:.1f} ms" if x < 1 else f"{x:.2f} s"


def _met(ok: bool) -> str:
    return "yes" if ok else "**no**"


def _seconds(text: str) -> float:
    """The seconds of a one_point() cell, inf if it failed or was stopped."""
    return float(text[:-2]) if text.endswith(" s") and text[0].isdigit() else math.inf


def rows(quick: bool) -> list[tuple[str, str, str, str, str]]:
    out = []
    _cli("--theta", "0.1", "--dps", "50")  # imports and first-call costs, outside the timings
    # the difference of two short timings: the best of more runs than elsewhere
    one = _best(_cold(lambda: _cli("--theta", "0.1", "--dps", "50")), 7)
    full = _best(_cold(lambda: _cli("--theta", GRID, "--dps", "50")), 7)
    hyp = hyp2f1_per_point(50)
    marginal = full - one
    out.append(
        (
            "`heundisk table` 1000 θ, 50 digits, marginal cost over a 1-point table",
            f"{_ms(marginal)} ({_ms(one)} → {_ms(full)})",
            "≤ 30 ms, ≥ 300× hyp2f1",
            f"{hyp / (marginal / 1000):.0f}× faster per point than mpmath hyp2f1 "
            f"({_ms(hyp)} per point)",
            _met(marginal <= 0.030 and hyp / (marginal / 1000) >= 300),
        )
    )
    for dps, target, limit in ((50, "≤ 12 ms", 0.012), (15, "≤ 6 ms", 0.006), (1000, "≤ 1 s", 1.0)):
        c = core_cold(dps)
        s = solve_cold(dps)
        out.append(
            (
                f"core, 1000-point particular solution, {dps} digits, cold",
                f"b, db/dθ: {_ms(c)}; with v0 via solve(): {_ms(s)}",
                target,
                f"{hyp2f1_per_point(dps) * 1000 / c:.0f}× faster than hyp2f1 (b, db/dθ)"
                if dps <= 100
                else "",
                _met(s <= limit),  # the target is for b, db/dθ and v0
            )
        )
    sec, err, setup, sec_d, err_d = float64_rows()
    out.append(
        (
            "float64, 10⁶ points of a particular solution (a state) with db/dθ and v0",
            f"{_ms(sec)} (setup {_ms(setup)}), error {err:.1e} of the terms",
            "≤ 25 ms, ≤ 1e-15, ≥ 100× DOP853",
            f"{sec_d / sec:.0f}× faster than scipy DOP853, warm ({_ms(sec_d)} at rtol 3e-14, "
            f"its best; error {err_d:.1e})",
            _met(sec <= 0.025 and err <= 1e-15 and sec_d / sec >= 100),
        )
    )
    t_all = _best(lambda: _cli("--theta", GRID, "--dps", "50", "--method", "all"), 1)
    out.append(("`--method all`, 1000 θ, 50 digits", _ms(t_all), "≤ 3 s", "", _met(t_all <= 3)))
    t_ode = _best(lambda: _cli("--theta", GRID, "--dps", "50", "--method", "ode"), 1)
    out.append(("ODE method, 1000 θ, 50 digits", _ms(t_ode), "≤ 0.25 s", "", _met(t_ode <= 0.25)))
    if not quick:
        for m in ("heun", "hypergeometric", "ode"):
            cell = one_point(3000, m, 150)
            out.append(
                (
                    f"one point (θ = 1.2) of b1 at 3000 digits, {m} (CPU)",
                    cell,
                    "≤ 30 s",
                    "",
                    _met(_seconds(cell) <= 30),
                )
            )
        for m in ("heun", "hypergeometric", "ode"):
            # the state needs b1 and b2 at θ and θ0; no target of its own
            cell = one_point(3000, m, 600, state=True)
            label = f"one point (θ = 1.2) of the state at 3000 digits, {m} (CPU)"
            out.append((label, cell, "", "", ""))
        cell = one_point(10000, "heun", 240)
        out.append(
            (
                "one point (θ = 1.2) at 10 000 digits, heun",
                cell,
                "≤ 60 s",
                "",
                _met(_seconds(cell) <= 60),
            )
        )
    for args, name in (((), "`heundisk --help`"), (("table",), "`heundisk table --help`")):
        sec = help_seconds(*args)
        out.append((name, _ms(sec), "≤ 0.2 s", "", _met(sec <= 0.2)))
    return out


# the Speed page (it was the README's Speed section; the flag keeps its name for `make bench`)
README = os.path.join(HERE, os.pardir, "docs", "speed.md")
START, END = "<!-- bench_issue13: start -->", "<!-- bench_issue13: end -->"


def write_readme(header: str, table: list[str]) -> None:
    """Put this run's table between the markers of docs/speed.md."""
    with open(README, encoding="utf-8") as f:
        text = f.read()
    i, j = text.index(START), text.index(END)
    block = "\n".join([START, header, "", *table, END])
    with open(README, "w", encoding="utf-8") as f:
        f.write(text[:i] + block + text[j + len(END) :])


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--quick", action="store_true", help="skip the 3000 and 10000 digit points")
    ap.add_argument(
        "--readme", action="store_true", help="write the table into docs/speed.md (the Speed page)"
    )
    args = ap.parse_args()
    import flint

    header = (
        f"The run of {time.strftime('%Y-%m-%d %H:%M %Z')}: {platform.machine()}, "
        f"{os.cpu_count()} cores (shared; load average {os.getloadavg()[0]:.1f} at the start), "
        f"CPython {platform.python_version()}, python-flint {flint.__version__}, "
        f"mpmath {mpmath.__version__}; disk {DISK.describe()['name']}, state {STATE.describe()}."
    )
    print("# issue 13 speed table. " + header)
    table = rows(args.quick)
    lines = ["| job | measured | target | ratio in this run | met |", "|---|---|---|---|---|"]
    lines += ["| " + " | ".join(r) + " |" for r in table]
    lines += ["", profile_line() + "."]
    print("\n".join(lines))
    if args.readme:
        write_readme(header, lines)


if __name__ == "__main__":
    main()
