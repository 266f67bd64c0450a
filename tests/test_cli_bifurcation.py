"""`heundisk steady --bifurcation` (the energy–momentum table) and `heundisk plot bifurcation`.

The table is checked against the Python API row by row, and each row's energy against the energy
of its state (θ, θ̇ = 0, b, v0) written out by hand (tests/test_cli_integrals.py, mpmath): a row
whose E is not the energy of its own steady motion is caught, whatever the library computed.
"""

from __future__ import annotations

import json
import subprocess
import sys
from fractions import Fraction

import mpmath
import pytest
from _cli import in_a_process, run_cli

from heundisk import Disk
from heundisk.cli import main
from heundisk.integrability.bifurcation import COLUMNS, bifurcation

DPS = 12


def energy_of(disk: Disk, theta: str, b: str, v0: str) -> mpmath.mpf:
    """E of the steady state (θ, 0, b, v0), by hand (M = r = g = 1; see test_cli_integrals)."""
    with mpmath.workdps(40):
        a, bt, e = (
            mpmath.mpf(Fraction(x).numerator) / Fraction(x).denominator
            for x in (disk.alpha, disk.beta, disk.e)
        )
        t, b_, v = mpmath.mpf(theta), mpmath.mpf(b), mpmath.mpf(v0)
        wz, wy = b_ * mpmath.cos(t) + v, b_ * mpmath.sin(t)
        kinetic = ((wz - e * wy / 2) ** 2 + a * wy**2 + bt * wz**2) / 2
        return kinetic + mpmath.sin(t) + e * mpmath.cos(t) / 2


@pytest.mark.parametrize("preset", ["thin", "euler-toy"])
def test_the_table_is_the_python_api_and_each_energy_that_of_its_state(preset, capsys):
    argv = ["steady", "--disk", preset, "--bifurcation", "--points", "3", "--dps", str(DPS)]
    assert main(argv) == 0
    lines = capsys.readouterr().out.splitlines()
    assert lines[0] == ",".join(COLUMNS)
    rows = [line.split(",") for line in lines[1:]]
    disk = Disk.preset(preset)
    ref = bifurcation(disk, points=3, dps=DPS)
    assert rows == [r.cells() for r in ref.rows]
    assert {r[0] for r in rows} == {"circles", "straight", "spinning"}
    for r in rows:
        cell = dict(zip(COLUMNS, r, strict=True))
        # theta, b, v0 printed to 12 digits: E to about 10^-11 of its size (10x margin)
        E = energy_of(disk, cell["theta"], cell["b"], cell["v0"])
        assert abs(mpmath.mpf(cell["energy"]) - E) <= mpmath.mpf(10) ** -(DPS - 2) * (1 + abs(E)), (
            r,
            mpmath.nstr(E, 15),
        )
        assert cell["stable"] == ("true" if mpmath.mpf(cell["omega2"]) > 0 else "false"), r


def test_an_energy_check_can_fail():
    # the energy of a circle's row is not that of the same b with the spin of another row
    disk = Disk.thin()
    rows = [r for r in bifurcation(disk, points=2, dps=DPS).rows if r.family == "circles"]
    a, b = rows[0], rows[-1]
    E = energy_of(disk, a.theta, a.b, b.v0)
    assert abs(mpmath.mpf(a.energy) - E) > mpmath.mpf(10) ** -3


def test_json_has_booleans_and_the_marked_points(capsys):
    argv = ["steady", "--disk", "thin", "--bifurcation", "--points", "2", "--dps", "10"]
    assert main([*argv, "--format", "json"]) == 0
    doc = json.loads(capsys.readouterr().out)
    assert all(isinstance(r["stable"], bool) for r in doc["rows"])
    assert set(doc["rows"][0]) == set(COLUMNS)
    rest, crit = doc["meta"]["points"]
    assert rest["name"].startswith("rest") and crit["name"].startswith("critical rolling rate")
    # the thin disk at rest upright: E = 1 (the centre at height r); the critical rolling rate of
    # straight rolling of the uniform thin disk is sqrt(g/(3 r)) (the classical upright-rolling
    # condition omega^2 > g/(3r), E. J. Routh, Advanced Rigid Dynamics)
    assert mpmath.mpf(rest["energy"]) == 1
    assert abs(mpmath.mpf(crit["v0"]) - 1 / mpmath.sqrt(3)) < 1e-9


def test_plot_bifurcation_writes_the_figure(tmp_path, capsys):
    out = tmp_path / "bif.png"
    assert (
        main(["plot", "bifurcation", "--disk", "euler-toy", "--points", "3", "--out", str(out)])
        == 0
    )
    assert out.read_bytes().startswith(b"\x89PNG\r\n\x1a\n")
    assert f"wrote {out}" in capsys.readouterr().err


def run(*args, cwd=None):
    return subprocess.run(
        [sys.executable, "-m", "heundisk", *args], capture_output=True, text=True, cwd=cwd
    )


BAD_INPUT = [
    (["steady", "--bifurcation", "--points", "1"], "--points must satisfy an integer in [2,"),
    (
        ["steady", "--theta", "1", "--b", "1", "--points", "3"],
        "--points must satisfy given only",
    ),
    (["steady", "--bifurcation", "--theta", "1"], "--theta must satisfy not given with --bif"),
    (["steady", "--bifurcation", "--critical"], "not allowed with argument"),
    (["steady", "--bifurcation", "--g-over-r", "2"], "--g-over-r must satisfy not given"),
    (["steady", "--bifurcation", "--radius", "-0.04"], "--radius must satisfy"),
    (["plot", "bifurcation", "--mass", "1"], "--radius must satisfy given with --mass"),
    (["plot", "bifurcation", "--points", "1"], "--points must satisfy an integer in [2,"),
    (["plot", "bifurcation", "--out", "b.gif"], "--out must satisfy a file name ending in"),
    (["plot", "bifurcation", "--disk", "penny"], "disk must satisfy one of"),
]


def _refused(proc, fragment, tmp_path):
    assert proc.returncode == 2, proc.stderr
    lines = proc.stderr.strip().splitlines()
    assert len(lines) == 1 and fragment in lines[0], proc.stderr
    assert proc.stdout == "" and list(tmp_path.iterdir()) == []


@pytest.mark.parametrize(
    ("args", "fragment"), BAD_INPUT, ids=lambda a: " ".join(a) if isinstance(a, list) else ""
)
def test_bad_input_one_line_exit_2(args, fragment, tmp_path):
    _refused(run_cli(*args, cwd=tmp_path), fragment, tmp_path)


# the same through `python -m heundisk`: the first case by default, every case in the slow suite
@pytest.mark.parametrize(
    ("args", "fragment"),
    in_a_process(BAD_INPUT),
    ids=lambda a: " ".join(a) if isinstance(a, list) else "",
)
def test_bad_input_one_line_exit_2_in_a_process(args, fragment, tmp_path):
    _refused(run(*args, cwd=tmp_path), fragment, tmp_path)
