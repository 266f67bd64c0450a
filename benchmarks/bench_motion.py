"""Work-precision study of scipy's integrators on the rolling disk, and timings of the
quadrature motion (not a test).

Run:  make bench   (or: .venv/bin/python benchmarks/bench_motion.py [--quick])

Reference: heundisk.motion (quadratures on the particular solution b(θ), v0(θ)) at 30 digits.
Each scipy method (RK45, DOP853, Radau, LSODA) integrates (5)-(12) (the generated right-hand
side) from the same state to t = 100 nutation periods at a range of tolerances (rtol, atol =
rtol * 1e-3); the error is max(|Δθ|, |Δφ|, |Δx|) at the final time (x the contact point), the
cost its wall time and its number of right-hand-side evaluations. Writes
benchmarks/bench_motion_results.txt and docs/bench_motion.png.
"""

from __future__ import annotations

import argparse
import os
import time

import mpmath
import numpy as np
from scipy.integrate import solve_ivp

from heundisk import Disk, InitialState
from heundisk.equations._numeric import time_rhs_np
from heundisk.motion import Motion

HERE = os.path.dirname(os.path.abspath(__file__))
STATE = ("1.0", "-0.3", "-1/3", "-2")  # the Euler's Disk toy, a generic nutation
THETA0, THETA_DOT0, B0, V0 = STATE  # (the order of the time integration)
TOY_STATE = InitialState(theta0=THETA0, b0=B0, v0=V0, theta_dot0=THETA_DOT0)
Y0 = [1.0, 0.0, 0.0, -0.3, -1 / 3, -2.0, 0.0, 0.0]
PERIODS = 100
METHODS = {
    "RK45": [1e-4, 1e-6, 1e-8, 1e-10, 1e-12],
    "DOP853": [1e-4, 1e-6, 1e-8, 1e-10, 1e-12, 1e-13],
    "Radau": [1e-4, 1e-6, 1e-8, 1e-10],
    "LSODA": [1e-4, 1e-6, 1e-8, 1e-10, 1e-12],
}


def reference(t_end: str):
    mo = Motion(Disk.euler_toy(), TOY_STATE, dps=30)
    c = mo.at([t_end]).columns
    return [float(c[k][0]) for k in ("theta", "phi", "x1", "x2")]


def run(method: str, rtol: float, t_end: float, ref):
    p = (7 / 27, 0.5, 1 / 3)
    t0 = time.perf_counter()
    sol = solve_ivp(
        time_rhs_np,
        (0.0, t_end),
        Y0,
        method=method,
        args=p,
        rtol=rtol,
        atol=rtol * 1e-3,
        t_eval=[t_end],
    )
    dt = time.perf_counter() - t0
    th, ph, x1, x2 = sol.y[0, -1], sol.y[1, -1], sol.y[6, -1], sol.y[7, -1]
    err = max(abs(th - ref[0]), abs(ph - ref[1]), np.hypot(x1 - ref[2], x2 - ref[3]))
    return err, dt, sol.nfev


def timings(repeat: int) -> list[str]:
    lines = []
    best = min(
        _time(
            lambda: Motion(
                Disk.euler_toy(),
                TOY_STATE,
                dps=30,
            ).summary()
        )
        for _ in range(repeat)
    )
    lines.append(
        f"summary of a state at 30 digits (cold: turning points, quadratures, forces): "
        f"{best:.2f} s (target <= 1 s)"
    )
    mo = Motion(Disk.euler_toy(), TOY_STATE, dps=16)
    mo.summary()
    times = [repr(float(t)) for t in np.linspace(0, 1000, 10_000)]
    best = min(_time(lambda: mo.at(times)) for _ in range(repeat))
    lines.append(
        f"10^4 times of a time series at 16 digits (summary done): {best:.2f} s (target <= 2 s)"
    )
    far = min(_time(lambda: mo.at(["1e6"])) for _ in range(repeat))
    near = min(_time(lambda: mo.at(["1"])) for _ in range(repeat))
    lines.append(f"one time at t = 1: {near * 1e3:.1f} ms, at t = 1e6: {far * 1e3:.1f} ms")
    return lines


def _time(f) -> float:
    t0 = time.perf_counter()
    f()
    return time.perf_counter() - t0


def main() -> None:
    ap = argparse.ArgumentParser()
    ap.add_argument("--quick", action="store_true", help="fewer tolerances, 10 periods")
    args = ap.parse_args()
    periods = 10 if args.quick else PERIODS
    mo = Motion(Disk.euler_toy(), TOY_STATE, dps=30)
    with mpmath.workdps(40):
        t_end = mo.summary().period * periods
    ref = reference(mpmath.nstr(t_end, 35))
    rows = []
    for method, tols in METHODS.items():
        for rtol in tols[:2] if args.quick else tols:
            err, dt, nfev = run(method, rtol, float(t_end), ref)
            rows.append((method, rtol, err, dt, nfev))
            print(
                f"{method:7s} rtol {rtol:7.0e}  error {err:9.2e}  {dt:7.2f} s  {nfev:8d} evals",
                flush=True,
            )
    lines = [
        f"# work-precision at t = {periods} nutation periods ({float(t_end):.3f}), Euler's Disk "
        f"toy, state theta0, theta_dot0, b0, v0 = {', '.join(STATE)}",
        "# error = max(|dtheta|, |dphi|, |dx|) against the quadrature motion at 30 digits",
        "",
        "| method | rtol | error | time [s] | rhs evaluations |",
        "|---|---|---|---|---|",
    ]
    lines += [f"| {m} | {r:.0e} | {e:.2e} | {t:.2f} | {n} |" for m, r, e, t, n in rows]
    lines += ["", *timings(1 if args.quick else 3)]
    text = "\n".join(lines) + "\n"
    print(text)
    if not args.quick:
        with open(os.path.join(HERE, "bench_motion_results.txt"), "w") as fh:
            fh.write(text)
        figure(rows, periods).savefig(
            os.path.join(HERE, "..", "docs", "bench_motion.png"), metadata={"Software": None}
        )


def figure(rows, periods):
    from matplotlib.figure import Figure

    from heundisk.plots import PALETTE

    fig = Figure(figsize=(7.5, 3.4), dpi=150, layout="constrained")
    a, b = fig.subplots(1, 2)
    for color, method in zip(PALETTE, METHODS, strict=False):
        sel = [r for r in rows if r[0] == method]
        err = [max(r[2], 1e-17) for r in sel]
        a.loglog([r[3] for r in sel], err, "o-", color=color, label=method)
        b.loglog([r[1] for r in sel], err, "o-", color=color, label=method)
    a.set(xlabel="wall time [s]", ylabel=f"error at t = {periods} T")
    b.set(xlabel="rtol", ylabel=f"error at t = {periods} T")
    for ax, letter in zip((a, b), "ab", strict=True):
        ax.grid(alpha=0.3, which="both")
        ax.text(0.02, 0.97, f"({letter})", transform=ax.transAxes, fontweight="bold", va="top")
    a.legend(fontsize=8)
    return fig


if __name__ == "__main__":
    main()
