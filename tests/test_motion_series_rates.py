"""The rates φ̇(t), ψ̇(t) in the time series of ``heundisk motion --t`` (new last columns).

Reference: along the motion φ̇ = b(θ(t)) and ψ̇ = v0(θ(t)) of the state's particular solution,
which :func:`heundisk.solve` computes from the state by another method (heun, proven digits) at
the tilts the series prints. The series is *estimated* to --dps digits; 4x margin.
"""

import csv
import io

import mpmath

from heundisk import Disk, InitialState, solve
from heundisk.cli import main

DPS = 12


def test_the_rates_are_those_of_the_particular_solution(capsys):
    argv = ["motion", "--disk", "euler-toy", "--theta0", "1.0", "--theta-dot0", "-0.3",
            "--b0", "-1/3", "--v0", "-2", "--t", "0,0.7,2.9", "--dps", str(DPS)]  # fmt: skip
    assert main(argv) == 0
    rows = list(csv.DictReader(io.StringIO(capsys.readouterr().out)))
    assert list(rows[0])[-2:] == ["phi_dot", "psi_dot"]  # after the older columns
    state = InitialState("1.0", "-1/3", "-2")
    thetas = [r["theta"] for r in rows]
    t = solve(Disk.euler_toy(), thetas, solution=state, dps=DPS + 5)
    tol = 4 * mpmath.mpf(10) ** (1 - DPS)
    for r, b, v0 in zip(rows, t.b, t.v0, strict=True):
        # θ is printed to DPS digits (δθ ≤ 10^(1-DPS) θ): b(θ) and v0(θ) move by their slopes
        # times δθ, a few units here (|db/dθ| is checked below): the "+ 10"
        for got, want in ((r["phi_dot"], b), (r["psi_dot"], v0)):
            err = abs(mpmath.mpf(got) - want)
            assert err <= tol * (abs(want) + 10), (r["t"], got, want, err)
    assert max(abs(x) for x in t.db_dtheta) < 10, t.db_dtheta
    assert (rows[0]["phi_dot"], rows[0]["psi_dot"]) == ("-0.333333333333", "-2.0")
