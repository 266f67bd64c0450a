"""Micro-benchmark of the Frobenius core: a cold 1000-point table of a particular solution.

``python benchmarks/bench_core.py [--tree PATH] [--reps N] [DPS ...]`` prints, per precision,
the best of N cold runs (expansions cache cleared) split into the build of the expansions and
the evaluation of the 1000 points (Disk.euler_toy(), tilts k·π/2000, p = 0.7, q = -0.3), and
the warm evaluation (cached expansions). ``--tree`` imports heundisk from another checkout, so
that two trees can be timed alternately (A/B) by a driver; see ``--ab``.
"""

from __future__ import annotations

import argparse
import os
import subprocess
import sys
import time


def _measure(dps_list: list[int], reps: int) -> None:
    import mpmath

    import heundisk.frobenius as F
    from heundisk import Disk
    from heundisk.frobenius import continuation as C
    from heundisk.frobenius.solutions import _certified

    disk = Disk.euler_toy()
    for dps in dps_list:
        with mpmath.workdps(dps + 30):
            ths = [k * mpmath.pi / 2000 for k in range(1, 1001)]
        best = [float("inf")] * 3
        for _ in range(reps):
            C.expansions.cache_clear()
            t0 = time.perf_counter()
            F.evaluate(disk, ths[:1], "0.7", "-0.3", dps=dps)
            t1 = time.perf_counter()
            F.evaluate(disk, ths, "0.7", "-0.3", dps=dps)
            t2 = time.perf_counter()
            _certified(disk, ths, "0.7", "-0.3", dps)
            t3 = time.perf_counter()
            for i, x in enumerate((t1 - t0, t2 - t1, t3 - t2)):
                best[i] = min(best[i], x)
        print(
            f"dps {dps:5d}: build+1pt {best[0] * 1e3:8.1f} ms  table {best[1] * 1e3:8.1f} ms  "
            f"cold {1e3 * (best[0] + best[1]):8.1f} ms  (balls only, warm {best[2] * 1e3:7.1f} ms)",
            flush=True,
        )


def main() -> None:
    ap = argparse.ArgumentParser()
    ap.add_argument("dps", nargs="*", type=int, default=[15, 50, 1000])
    ap.add_argument("--tree", help="checkout to import heundisk from")
    ap.add_argument("--reps", type=int, default=5)
    ap.add_argument("--ab", nargs=2, metavar=("OLD", "NEW"), help="alternate two checkouts")
    ap.add_argument("--rounds", type=int, default=3)
    a = ap.parse_args()
    if a.ab:
        print("load average", os.getloadavg())
        for r in range(a.rounds):
            for tree in a.ab:
                print(f"round {r} {tree}", flush=True)
                cmd = [sys.executable, __file__, "--tree", tree, "--reps", str(a.reps)]
                subprocess.run([*cmd, *map(str, a.dps)], check=True)
        print("load average", os.getloadavg())
        return
    if a.tree:
        sys.path.insert(0, a.tree)
    _measure(a.dps, a.reps)


if __name__ == "__main__":
    main()
