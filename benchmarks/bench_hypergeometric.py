"""Time a 1000-point θ table of b1 on (0, π/2] through the 2F1 closed form: mpmath vs flint.

Run: ``PYTHONPATH=. python benchmarks/bench_hypergeometric.py [--points 1000] [--sample 50]``.
Each method is a function returning seconds for the full table; slow cases are timed on an evenly
spread sample of the θ grid and scaled to the full count (printed as "scaled").
Meant to be merged into the Frobenius benchmark: import ``METHODS`` and call each entry.
"""

from __future__ import annotations

import argparse
import time

from heundisk import Disk
from heundisk.hypergeometric import evaluate
from heundisk.hypergeometric.flint_backend import solution_mpf

DISK = Disk.euler_toy()


def theta_grid(n: int) -> list[str]:
    """n tilts θ_k = (k/n)·π/2, k = 1..n, as exact strings."""
    return [f"pi/2*{k}/{n}" for k in range(1, n + 1)]


def _sample(thetas: list[str], sample: int | None) -> list[str]:
    if sample is None or sample >= len(thetas):
        return thetas
    step = len(thetas) / sample
    return [thetas[int(i * step)] for i in range(sample)]


def time_mpmath(dps: int, n: int = 1000, sample: int | None = None) -> float:
    """Seconds for b1 (and b1') at n θ with mpmath hyp2f1 (two working precisions checked)."""
    grid = _sample(theta_grid(n), sample)
    t0 = time.perf_counter()
    evaluate(DISK, grid, dps=dps)
    return (time.perf_counter() - t0) * n / len(grid)


def time_flint(dps: int, n: int = 1000, sample: int | None = None) -> float:
    """Seconds for b1 (and b1') at n θ with flint acb.hypgeom_2f1 balls (certified)."""
    grid = _sample(theta_grid(n), sample)
    t0 = time.perf_counter()
    for th in grid:
        solution_mpf(DISK, th, dps=dps, which="regular")
    return (time.perf_counter() - t0) * n / len(grid)


METHODS = {"hypergeometric-mpmath": time_mpmath, "hypergeometric-flint": time_flint}


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--points", type=int, default=1000)
    parser.add_argument("--sample", type=int, default=100, help="θ values actually timed (mpmath)")
    parser.add_argument("--dps", type=int, nargs="*", default=[15, 50, 100])
    args = parser.parse_args()
    print(f"disk: {DISK}  table: {args.points} points on (0, pi/2]")
    print(f"{'method':24s} {'dps':>5s} {'seconds':>10s}  note")
    for dps in args.dps:
        for name, fn in METHODS.items():
            sample = args.sample if name.endswith("mpmath") else None
            secs = fn(dps, args.points, sample)
            note = f"scaled from {sample}" if sample and sample < args.points else "full"
            print(f"{name:24s} {dps:5d} {secs:10.2f}  {note}")


if __name__ == "__main__":
    main()
