"""heundisk's Hℓ against the peer code, Motygin's Octave ``HeunL``, in the same run (not a test).

Run:  HEUN_PEER_DIR=DIR .venv/bin/python benchmarks/bench_heun_peer.py [--quick] [--optional]

The peer is O. V. Motygin's MATLAB/Octave code (arXiv 1506.03848,
github.com/motygin/Heun_functions, GPL v3). It is *run* here, in a separate Octave process;
it is never imported into heundisk, never copied into this repository. DIR is a checkout of it
(the directory holding HeunL.m) or a bare git clone of it (then its HEAD is exported to a
temporary directory for this run). ``benchmarks/install_peer.sh`` installs Octave.

The rows (issue 21):

* **speed**: N = 1000 points on the segment −3 + 0.5j → 3 + 0.5j (beyond |z| = 1: the
  continuation passes above z = 1 and z = a = 2) for Hℓ(2, 3/4; 1/2, 3/2, 1/3, 7/3; z) (DLMF
  31.7.1's instance of the tests). The peer calls ``HeunL`` once per point in one Octave
  session (its matching data are kept between calls, as it intends); heundisk evaluates the
  same float64 points in one ``heung`` call at 16 digits (every digit proven) and at 50 digits,
  and with ``heung_float64`` (float64 values, each with a proven error bound).
  Times are CPU seconds of the process (``cputime`` in Octave, ``time.process_time`` here): the
  machine is shared, and wall times (also printed) depend on the other jobs.
* **agreement**: at every point, |HeunL − Hℓ| against the peer's own error estimate (its
  ``err``, an absolute error: HeunL00.m sums |val − val2| and eps·numb·|val|); the peer's
  digits are judged against heundisk's proven 16 digits.
* **next to z = 1**: a few points where the peer's estimate is large, against Hℓ proven to 16
  digits.
"""

from __future__ import annotations

import argparse
import math
import os
import shutil
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import mpmath

from heundisk.heun import heung
from heundisk.heun.fast import heung_float64

# the same float64 numbers on both sides: heung reads a float as the exact binary number it
# holds, Octave rounds 1/3 and 7/3 to the same doubles as Python
PARS = (2, 0.75, 0.5, 1.5, 1 / 3, 7 / 3)
PEER_PARS = "2, 0.75, 0.5, 1.5, 1/3, 7/3"
NEAR_ONE = ["0.999", "0.999999", "0.99+0.01j", "1.001+0.001j", "1+0.000001j", "1.5+1e-12j"]

HOW_TO_GET = (
    "peer not available: set HEUN_PEER_DIR (or --peer-dir) to a checkout of Motygin's "
    "Heun_functions (GPL v3; not shipped with heundisk), e.g.\n"
    "    git clone https://github.com/motygin/Heun_functions /opt/Heun_functions\n"
    "    HEUN_PEER_DIR=/opt/Heun_functions make bench-peer\n"
    "and install Octave (Debian: benchmarks/install_peer.sh, i.e. apt-get install -y octave)."
)

DRIVER = r"""
addpath('{peer}');
pts = load('{pts}');
zs = pts(:, 1) + 1i * pts(:, 2);
n = numel(zs);
HeunL({pars}, 0.1);  % warm-up: Octave parses the peer's files on the first call
v = zeros(n, 1); e = zeros(n, 1); bad = zeros(n, 1);
t0 = cputime; tic;
for k = 1:n
  [v(k), dv, e(k), numb, w] = HeunL({pars}, zs(k));
  bad(k) = ~isempty(w);
end
wall = toc; cpu = cputime - t0;
f = fopen('{out}', 'w');
fprintf(f, '%.17g %.17g\n', cpu, wall);
for k = 1:n
  fprintf(f, '%.17g %.17g %.17g %d\n', real(v(k)), imag(v(k)), e(k), bad(k));
end
fclose(f);
"""


def peer_dir(given: str | None, tmp: Path) -> Path | None:
    """The directory holding HeunL.m (a bare git clone is exported into `tmp`), or None."""
    if not given:
        return None
    p = Path(given)
    if (p / "HeunL.m").is_file():
        return p
    if (p / "HEAD").is_file() and (p / "objects").is_dir():  # a bare clone / mirror
        out = tmp / "peer"
        out.mkdir()
        archive = subprocess.run(
            ["git", f"--git-dir={p}", "archive", "HEAD"], check=True, capture_output=True
        ).stdout
        subprocess.run(["tar", "-x", "-C", str(out)], input=archive, check=True)
        if (out / "HeunL.m").is_file():
            return out
    return None


def segment(n: int) -> list[complex]:
    """The float64 points Octave's linspace(-3, 3, n) + 0.5i gives (up to its last ulp)."""
    return [complex(-3 + 6 * k / (n - 1), 0.5) for k in range(n)]


def run_peer(octave: str, peer: Path, zs: list[complex], tmp: Path):
    """(cpu s, wall s, [(value, err, warned)]) of HeunL at every z, one Octave session."""
    pts, out, script = tmp / "pts.txt", tmp / "out.txt", tmp / "driver.m"
    pts.write_text("".join(f"{z.real!r} {z.imag!r}\n" for z in zs))
    script.write_text(DRIVER.format(peer=peer, pts=pts, out=out, pars=PEER_PARS))
    subprocess.run(
        [octave, "--quiet", "--no-window-system", str(script)],
        check=False,
        capture_output=True,
        text=True,
        timeout=3600,
    )
    lines = out.read_text().split("\n")
    cpu, wall = (float(x) for x in lines[0].split())
    vals = []
    for line in lines[1 : len(zs) + 1]:
        re, im, err, bad = line.split()
        vals.append((complex(float(re), float(im)), float(err), bad != "0"))
    return cpu, wall, vals


def timed(fn):
    c, w = time.process_time(), time.perf_counter()
    out = fn()
    return out, time.process_time() - c, time.perf_counter() - w


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--peer-dir", default=os.environ.get("HEUN_PEER_DIR"))
    ap.add_argument("--octave", default=os.environ.get("OCTAVE", "octave-cli"))
    ap.add_argument("--quick", action="store_true", help="100 points instead of 1000")
    ap.add_argument("--optional", action="store_true", help="exit 0 if the peer is missing")
    args = ap.parse_args()
    with tempfile.TemporaryDirectory(prefix="heun-peer-") as t:
        tmp = Path(t)
        peer = peer_dir(args.peer_dir, tmp)
        octave = shutil.which(args.octave)
        if peer is None or octave is None:
            missing = "Octave" if peer is not None else "the peer's code"
            print(f"{HOW_TO_GET}\n(missing: {missing})", file=sys.stderr)
            return 0 if args.optional else 1
        version = subprocess.run([octave, "--version"], capture_output=True, text=True)
        n = 100 if args.quick else 1000
        zs = segment(n)
        print(f"# Hl(2, 3/4; 1/2, 3/2, 1/3, 7/3; z), {n} points on [-3+0.5j, 3+0.5j]")
        print(
            f"# {time.strftime('%Y-%m-%d %H:%M UTC', time.gmtime())}, {os.uname().machine}, "
            f"{os.cpu_count()} cores, {version.stdout.splitlines()[0]}"
        )
        p_cpu, p_wall, peer_vals = run_peer(octave, peer, zs, tmp)
        heung(*PARS, [0.1 + 0.1j], dps=16)  # warm-up: the lazy imports (numpy, flint)
        ours = {}
        rows = [("Motygin HeunL (Octave, float64, estimated)", p_cpu, p_wall)]
        for dps in (16, 50):
            vals, cpu, wall = timed(lambda d=dps: heung(*PARS, zs, dps=d))
            ours[dps] = vals
            rows.append((f"heundisk heung, {dps} digits proven", cpu, wall))
        (fv, fb), cpu, wall = timed(lambda: heung_float64(*PARS, zs))
        rows.append(("heundisk heung_float64 (error bound proven)", cpu, wall))
        print("\n| code | CPU ms/point | wall ms/point | peer CPU / this CPU |")
        print("|---|---|---|---|")
        for name, cpu, wall in rows:
            print(f"| {name} | {1e3 * cpu / n:.2f} | {1e3 * wall / n:.2f} | {p_cpu / cpu:.1f} |")
        worst_bound = max(b / abs(v) for v, b in zip(fv, fb, strict=True))
        worst_f = max(
            abs(v - complex(h)) / abs(complex(h)) for v, h in zip(fv, ours[16], strict=True)
        )
        print(
            f"\nheung_float64: proven relative bound <= {worst_bound:.1e} at every point; "
            f"actual error <= {worst_f:.1e} (against heung's 16 digits)"
        )
        # agreement with the peer, judged by heundisk's proven 16 digits
        small = within = 0
        worst_ratio = 0.0
        worst_err = 0.0
        warned = 0
        for (v, err, bad), h in zip(peer_vals, ours[16], strict=True):
            hc = complex(h)
            diff = abs(v - hc)
            warned += bad
            worst_err = max(worst_err, diff / abs(hc))
            if err < 1e-12 * abs(hc) and not bad:
                small += 1
                # the proven value carries 16 digits: its own error is below 1e-15 |Hl|
                allowed = err + 1e-15 * abs(hc)
                within += diff <= allowed
                worst_ratio = max(worst_ratio, diff / allowed)
        print(
            f"\nagreement on the segment: max |HeunL - Hl|/|Hl| = {worst_err:.1e}; "
            f"{small} of {n} points have a peer estimate below 1e-12 |Hl|; at {within} of "
            f"them |HeunL - Hl| <= err + 1e-15 |Hl| (worst ratio {worst_ratio:.2f}); "
            f"{warned} peer warnings"
        )
        # next to z = 1
        near = [complex(z) for z in NEAR_ONE]
        _c, _w, pv = run_peer(octave, peer, near, tmp)
        print("\n| z | Hl, 16 digits proven | HeunL | peer's err | |HeunL - Hl| | digits right |")
        print("|---|---|---|---|---|")
        for z, (v, err, _bad) in zip(NEAR_ONE, pv, strict=True):
            h = heung(*PARS, complex(z), dps=16)  # the float64 point the peer was given
            diff = abs(v - complex(h))
            digits = -math.log10(diff / abs(complex(h))) if diff > 0 else 16
            print(
                f"| {z} | {mpmath.nstr(h, 16)} | {v:.16g} | {err:.1e} | {diff:.1e} | {digits:.1f} |"
            )
    return 0


if __name__ == "__main__":
    sys.exit(main())
