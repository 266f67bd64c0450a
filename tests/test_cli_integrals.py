"""`heundisk integrals`: E, p, q of a state on the command line, against independent references.

References:

- the Python API (:func:`heundisk.integrals`) at the same digits: the command prints what the
  library proves, nothing else;
- the energy written out by hand here and evaluated with mpmath at 50 digits (not the generated
  energy of heundisk.equations): rolling without slipping, the centre of mass at r y + (e r/2) z
  from the contact point (y in the disk plane, up; z the axis), so with ω_z = φ̇ cos θ + ψ̇ and
  ω_y = φ̇ sin θ its velocity squared is (ω_z − e ω_y/2)² + θ̇²(1 + e²/4), and

      E = ½(ω_z − ½ e φ̇ sin θ)² + ½(1 + e²/4) θ̇² + ½ α (θ̇² + φ̇² sin² θ) + ½ β ω_z²
          + sin θ + ½ e cos θ                                   (M = r = g = 1);

- p, q against the hypergeometric method: the particular solution through the state,
  evaluated at another tilt by ``solve(..., method="hypergeometric")``, equals p b1 + q b2 there
  with b1, b2 from the same method (the integrals use the heun basis).
"""

from __future__ import annotations

import json
import subprocess
import sys
from decimal import Decimal
from fractions import Fraction

import mpmath
import pytest
from _cli import in_a_process, run_cli

from heundisk import Disk, InitialState, integrals, solve
from heundisk.cli import main

DPS = 30

# (preset, (theta0, theta_dot0, b0, v0), another tilt for the p, q check)
STATES = [
    ("euler-toy", ("1.0", "0.5", "1", "-2"), "1.3"),  # thick
    ("thin", ("pi/3", "-0.3", "-1/3", "2"), "0.7"),  # planar
    ("thin", ("2.5", "0.25", "1", "-2"), "1.1"),  # planar, past the upright (reflected)
]
IDS = [f"{d}-{s[0]}" for d, s, _ in STATES]


def cli_json(tmp_path, preset, state, dps=DPS) -> dict:
    th, td, b, v = state
    out = tmp_path / "i.json"
    argv = ["integrals", "--disk", preset, "--theta0", th, "--theta-dot0", td, "--b0", b]
    argv += ["--v0", v, "--dps", str(dps), "--output", str(out)]
    assert main(argv) == 0
    with out.open() as f:
        doc = json.load(f, parse_float=Decimal)  # every printed digit
    assert set(doc) == {"meta", "integrals"}
    # the values as printed (the strings of the Python API's to_dict), and the provenance
    return {k: str(v) for k, v in doc["integrals"].items()} | {
        "units": doc["meta"]["units"],
        "dps": doc["meta"]["dps"],
        "meta": doc["meta"],
    }


def energy_by_hand(disk: Disk, state, e_sign=1, spin_sign=1) -> mpmath.mpf:
    """E of the module docstring at 50 digits (`e_sign`, `spin_sign`: deliberate mistakes)."""
    th, td, b, v = state
    with mpmath.workdps(50):
        q = lambda x: mpmath.mpf(x.numerator) / x.denominator  # noqa: E731
        a, bt, e = q(disk.alpha), q(disk.beta), e_sign * q(disk.e)
        t = mpmath.pi / 3 if th == "pi/3" else mpmath.mpf(th)  # the tilts of STATES
        td, b, v = (q(Fraction(x)) for x in (td, b, v))
        wz = b * mpmath.cos(t) + spin_sign * v
        wy = b * mpmath.sin(t)
        kinetic = (
            (wz - e * wy / 2) ** 2 + (1 + e**2 / 4) * td**2 + a * (td**2 + wy**2) + bt * wz**2
        ) / 2
        return kinetic + mpmath.sin(t) + e * mpmath.cos(t) / 2


def close(x, ref, digits: int) -> bool:
    return abs(mpmath.mpf(x) - ref) <= mpmath.mpf(10) ** (-digits) * abs(ref)


@pytest.mark.parametrize(("preset", "state", "other"), STATES, ids=IDS)
def test_integrals_are_those_of_the_python_api(preset, state, other, tmp_path):
    doc = cli_json(tmp_path, preset, state)
    th0, td0, b0, v0 = state
    one = InitialState(th0, b0, v0, theta_dot0=td0)
    ref = integrals(Disk.preset(preset), one, dps=DPS).to_dict()
    assert {k: doc[k] for k in ("energy", "p", "q", "units", "dps")} == {
        k: ref[k] for k in ("energy", "p", "q", "units", "dps")
    }
    assert doc["units"] == {"energy": "M g r", "p": "sqrt(g/r)", "q": "sqrt(g/r)"}
    assert doc["meta"]["disk"]["name"] == preset


@pytest.mark.parametrize(("preset", "state", "other"), STATES, ids=IDS)
def test_energy_is_the_energy_written_out_by_hand(preset, state, other, tmp_path):
    doc = cli_json(tmp_path, preset, state)
    with mpmath.workdps(50):
        ref = energy_by_hand(Disk.preset(preset), state)
        # 30 digits printed, rounded: relative error below 10^-29 (a 10x margin over rounding)
        assert close(doc["energy"], ref, DPS - 1), f"E = {doc['energy']}, by hand {ref}"


@pytest.mark.parametrize(("preset", "state", "other"), STATES, ids=IDS)
def test_p_q_rebuild_b_from_the_hypergeometric_method(preset, state, other, tmp_path):
    doc = cli_json(tmp_path, preset, state)
    disk = Disk.preset(preset)
    init = InitialState(state[0], state[2], state[3])
    b = solve(disk, [other], solution=init, method="hypergeometric", dps=DPS + 5).b[0]
    b1 = solve(disk, [other], solution="regular", method="hypergeometric", dps=DPS + 5).b[0]
    b2 = solve(disk, [other], solution="log", method="hypergeometric", dps=DPS + 5).b[0]
    with mpmath.workdps(DPS + 10):
        rebuilt = mpmath.mpf(doc["p"]) * b1 + mpmath.mpf(doc["q"]) * b2
        # p, q each carry 30 digits: the sum to 10^-28 of the size of its terms
        scale = abs(mpmath.mpf(doc["p"]) * b1) + abs(mpmath.mpf(doc["q"]) * b2)
        err = abs(rebuilt - b)
        assert err <= mpmath.mpf(10) ** -(DPS - 2) * scale, f"|p b1 + q b2 - b| = {err}"


def test_the_references_can_fail(tmp_path):
    # the e term's sign flipped, and the spin's, are each seen on the thick state; p and q
    # swapped do not rebuild b
    preset, state, other = STATES[0]
    disk = Disk.preset(preset)
    doc = cli_json(tmp_path, preset, state, dps=20)
    with mpmath.workdps(50):
        assert close(doc["energy"], energy_by_hand(disk, state), 19)
        assert not close(doc["energy"], energy_by_hand(disk, state, e_sign=-1), 5)
        assert not close(doc["energy"], energy_by_hand(disk, state, spin_sign=-1), 5)
    b1 = solve(disk, [other], solution="regular", method="hypergeometric", dps=25).b[0]
    b2 = solve(disk, [other], solution="log", method="hypergeometric", dps=25).b[0]
    b = solve(
        disk,
        [other],
        solution=InitialState(state[0], state[2], state[3]),
        method="hypergeometric",
        dps=25,
    ).b[0]
    with mpmath.workdps(30):
        swapped = mpmath.mpf(doc["q"]) * b1 + mpmath.mpf(doc["p"]) * b2
        assert abs(swapped - b) > mpmath.mpf(10) ** -3 * abs(b)


def test_csv_and_markdown_are_one_row(capsys):
    base = ["integrals", "--disk", "thin", "--theta0", "pi/3", "--theta-dot0", "0", "--b0", "1"]
    assert main([*base, "--v0", "-2", "--dps", "20"]) == 0
    lines = capsys.readouterr().out.splitlines()
    # E by hand: 9/8 + 3/32 + 9/16 + sqrt(3)/2 = 2.6472754037844386467637...
    assert lines == ["energy,p,q", lines[1]] and lines[1].startswith("2.6472754037844386468,")
    assert main([*base, "--v0", "-2", "--dps", "8", "--format", "markdown"]) == 0
    assert capsys.readouterr().out.splitlines()[0] == "| energy | p | q |"


def run(*args):
    return subprocess.run(
        [sys.executable, "-m", "heundisk", *args], capture_output=True, text=True, check=False
    )


GOOD = ["--theta0", "1", "--theta-dot0", "0", "--b0", "1", "--v0", "-2"]


BAD_INPUT = [
    (["--theta0", "2", *GOOD[2:]], "--theta0 must satisfy 0 < theta <= pi/2"),
    ([*GOOD[:2], "--theta-dot0", "x", *GOOD[4:]], "--theta-dot0 must satisfy a finite real"),
    ([*GOOD[:4], "--b0", "nan", *GOOD[6:]], "--b0 must satisfy a finite real"),
    (GOOD[:6], "the following arguments are required: --v0"),
    ([*GOOD, "--g-over-r", "2"], "--g-over-r must satisfy 1"),
    ([*GOOD, "--dps", "0"], "--dps must satisfy an integer in [1, 10000], got 0"),
    ([*GOOD, "--disk", "penny"], "disk must satisfy one of"),
    ([*GOOD, "--format", "xml"], "argument --format: invalid choice: 'xml'"),
    ([*GOOD, "--format", "csv", "--output", "i.json"], "--format must satisfy the format"),
]


def _refused(proc, message):
    assert proc.returncode == 2, proc.stderr
    lines = proc.stderr.strip().splitlines()
    assert len(lines) == 1, proc.stderr
    assert lines[0].startswith("heundisk: error: ") and message in lines[0], lines[0]
    assert proc.stdout == ""


@pytest.mark.parametrize(
    ("args", "message"), BAD_INPUT, ids=lambda a: " ".join(a) if isinstance(a, list) else ""
)
def test_bad_input_one_line_exit_2(args, message):
    _refused(run_cli("integrals", *args), message)


# the same through `python -m heundisk`: the first case by default, every case in the slow suite
@pytest.mark.parametrize(
    ("args", "message"),
    in_a_process(BAD_INPUT),
    ids=lambda a: " ".join(a) if isinstance(a, list) else "",
)
def test_bad_input_one_line_exit_2_in_a_process(args, message):
    _refused(run("integrals", *args), message)
