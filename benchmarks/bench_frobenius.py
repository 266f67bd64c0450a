"""Timings of the Frobenius engine against mpmath's hyp2f1, point by point (not a test).

Run:  make bench   (or: .venv/bin/python benchmarks/bench_frobenius.py [--quick])

Each method is a function ``(disk, thetas, p, q, dps) -> seconds``; add a row by adding a function
to METHODS. The 2F1 rows use b_hyp(θ) = Re[z^a1 (1−z)^b1 2F1(A, B; C; z)], z = (1 + i cot θ)/2
(timing only: 2 calls per basis function and point, value and derivative, so 4 for a particular
solution p b1 + q b2), sampled on 20 points and scaled to the table size.
"""

from __future__ import annotations

import argparse
import os
import time
from collections.abc import Callable

import mpmath
import numpy as np

from heundisk import Disk
from heundisk.frobenius import evaluate, evaluate_float64
from heundisk.frobenius.continuation import expansions

N_TABLE = 1000
N_FLOAT = 10**6
REPEAT = 3  # warm rows and float64: best of REPEAT (the machine is shared)


def hyp_sample(dps: int) -> int:
    """Points timed for hyp2f1 (it takes seconds per point at 1000 digits)."""
    return 20 if dps <= 100 else 4 if dps <= 300 else 2


def thetas_mp(n: int, dps: int) -> list[mpmath.mpf]:
    with mpmath.workdps(dps + 20):
        return [mpmath.pi / 2 * k / n for k in range(1, n + 1)]


def frobenius_cold(disk, thetas, p, q, dps):
    expansions.cache_clear()
    t = time.perf_counter()
    evaluate(disk, thetas, p, q, dps=dps)
    return time.perf_counter() - t


def frobenius_warm(disk, thetas, p, q, dps):
    evaluate(disk, thetas[:2], p, q, dps=dps)  # builds and caches the expansions
    best = float("inf")
    for _ in range(REPEAT):
        t = time.perf_counter()
        evaluate(disk, thetas, p, q, dps=dps)
        best = min(best, time.perf_counter() - t)
    return best


def hyp2f1_pointwise(disk, thetas, p, q, dps):
    with mpmath.workdps(dps + 10):
        g = mpmath.mpf(disk.gamma.numerator) / disk.gamma.denominator
        d = mpmath.mpf(disk.delta.numerator) / disk.delta.denominator
        a1 = mpmath.mpf(3) / 4 + mpmath.sqrt(mpmath.mpf(9) / 16 - (g + 1j * d) / 4)
        b1 = mpmath.mpf(3) / 4 + mpmath.sqrt(mpmath.mpf(9) / 16 - (g - 1j * d) / 4)
        a2 = mpmath.mpf(3) / 2 - a1
        A, B, C = a1 + b1, a1 + b1 - 2, 1 + a1 - a2
        m = hyp_sample(dps)
        step = max(1, len(thetas) // m)
        sample = thetas[::step][:m]
        calls = 4 if q else 2
        t = time.perf_counter()
        for th in sample:
            z = (1 + 1j * mpmath.cot(th)) / 2
            f = z**a1 * (1 - z) ** b1
            for _ in range(calls // 2):
                mpmath.re(f * mpmath.hyp2f1(A, B, C, z))
                mpmath.hyp2f1(A + 1, B + 1, C + 1, z)
        return (time.perf_counter() - t) * len(thetas) / len(sample)


def _sampled(thetas, dps):
    m = hyp_sample(dps)
    step = max(1, len(thetas) // m)
    return thetas[::step][:m]


def hypergeometric_mpmath(disk, thetas, p, q, dps):
    """heundisk.hypergeometric: the certified 2F1 method (two working precisions compared)."""
    from heundisk.hypergeometric import evaluate as hyp_evaluate

    sample = _sampled(thetas, dps)
    t = time.perf_counter()
    hyp_evaluate(disk, sample, p, q, dps=dps)
    return (time.perf_counter() - t) * len(thetas) / len(sample)


def hypergeometric_flint(disk, thetas, p, q, dps):
    """heundisk.hypergeometric's flint backend: acb.hypgeom_2f1 balls, per basis function."""
    from heundisk.hypergeometric.flint_backend import solution_mpf

    sample = _sampled(thetas, dps)
    which = ["regular"] if not q else ["regular", "log"]
    t = time.perf_counter()
    for th in sample:
        for w in which:
            solution_mpf(disk, th, dps=dps, which=w)
    return (time.perf_counter() - t) * len(thetas) / len(sample)


def ode_taylor(disk, thetas, p, q, dps):
    """heundisk.integrate: ball Taylor integration of (17)-(18) over the whole table at once."""
    from heundisk.integrate import evaluate as ode_evaluate

    t = time.perf_counter()
    ode_evaluate(disk, thetas, "pi/4", 1, "0.5", dps=dps)
    return time.perf_counter() - t


METHODS: dict[str, Callable] = {
    "frobenius (cold: incl. expansions)": frobenius_cold,
    "frobenius (warm: cached expansions)": frobenius_warm,
    "mpmath hyp2f1 pointwise (scaled)": hyp2f1_pointwise,
    "hypergeometric module, mpmath (scaled)": hypergeometric_mpmath,
    "hypergeometric module, flint balls (scaled)": hypergeometric_flint,
    "ode: ball Taylor integrator": ode_taylor,
}
# rows too slow to time at high precision on this machine (minutes per table)
MAX_DPS = {"hypergeometric module": 100, "ode": 100}


def float64_row(disk, p, q):
    th = np.linspace(0.0, np.pi / 2, N_FLOAT + 1)[1:]
    evaluate_float64(disk, th[:10], p, q)
    el = float("inf")
    for _ in range(REPEAT):
        t = time.perf_counter()
        b, db = evaluate_float64(disk, th, p, q)
        el = min(el, time.perf_counter() - t)
    idx = np.linspace(0, N_FLOAT - 1, 300).astype(int)
    mths = [mpmath.mpf(float(x)) for x in th[idx]]
    ref = evaluate(disk, mths, mpmath.mpf(p), mpmath.mpf(q), dps=20)
    rb = np.array([float(r[0]) for r in ref])
    rd = np.array([float(r[1]) for r in ref])
    r1 = evaluate(disk, mths, 1, 0, dps=20)
    r2 = evaluate(disk, mths, 0, 1, dps=20)
    pairs = list(zip(r1, r2, strict=True))
    sb = np.array([abs(p * float(a[0])) + abs(q * float(c[0])) for a, c in pairs])
    sd = np.array([abs(p * float(a[1])) + abs(q * float(c[1])) for a, c in pairs])
    rel = max(np.max(np.abs(b[idx] - rb) / sb), np.max(np.abs(db[idx] - rd) / sd))
    pointwise = np.max(np.abs(b[idx] - rb) / np.abs(rb))
    return el, rel, pointwise


def print_table(rows: list[tuple[str, ...]], header: tuple[str, ...]) -> None:
    widths = [max(len(str(r[i])) for r in [header, *rows]) for i in range(len(header))]
    line = " | ".join(h.ljust(w) for h, w in zip(header, widths, strict=True))
    print(line)
    print("-|-".join("-" * w for w in widths))
    for r in rows:
        print(" | ".join(str(c).ljust(w) for c, w in zip(r, widths, strict=True)))


def main() -> None:
    ap = argparse.ArgumentParser()
    ap.add_argument("--quick", action="store_true", help="skip dps 300 and 1000")
    args = ap.parse_args()
    disk = Disk.euler_toy()
    dpss = [15, 50, 100] if args.quick else [15, 50, 100, 300, 1000]
    print(f"disk {disk}, {N_TABLE}-point θ table on (0, π/2]; cpus: {os.cpu_count()} (shared)")
    rows = []
    for label, (p, q) in (("regular b1", (1, 0)), ("particular 0.7 b1 - 0.3 b2", ("0.7", "-0.3"))):
        for dps in dpss:
            ths = thetas_mp(N_TABLE, dps)
            for name, fn in METHODS.items():
                cap = next((v for k, v in MAX_DPS.items() if name.startswith(k)), None)
                if cap is not None and dps > cap:
                    continue
                sec = fn(disk, ths, p, q, dps)
                note = f" (sampled {hyp_sample(dps)} pts)" if "scaled" in name else ""
                rows.append((label, str(dps), name + note, f"{sec * 1e3:.1f} ms"))
    print_table(rows, ("solution", "dps", "method", f"time ({N_TABLE} pts)"))
    print()
    frows = []
    for label, (p, q) in (("regular b1", (1.0, 0.0)), ("particular", (0.7, -0.3))):
        el, rel, pw = float64_row(disk, p, q)
        frows.append((label, f"{el * 1e3:.1f} ms", f"{rel:.2e}", f"{pw:.2e}"))
    print_table(
        frows,
        ("float64 10^6 pts", "time", "max err / (|p b1|+|q b2|)", "max pointwise rel err of b"),
    )


if __name__ == "__main__":
    main()
