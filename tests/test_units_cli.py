"""The units options on every command that computes physics (issue 19): one way to give units.

``--radius [--g] [--mass]`` on table, motion, steady and integrals; ``--radius`` alone is
standard gravity; ``--g`` or ``--mass`` alone is one line, exit 2; the deprecated
``--g-over-r`` still works (without a warning reaching the user). The SI factors are written
here by hand.
"""

import csv
import io
import json
from decimal import Decimal

import mpmath
import pytest

from heundisk.cli import build_parser, main

R, G, M = "0.0381", "9.81", "0.2"
STATE = {"--theta0": "1.0", "--theta-dot0": "0.25", "--b0": "1", "--v0": "-2"}  # dimensionless


def _argv(state):
    return [x for kv in state.items() for x in kv]


def _rate():
    with mpmath.workdps(50):
        return mpmath.sqrt(mpmath.mpf(G) / mpmath.mpf(R))


def _si_state():
    k = _rate()
    with mpmath.workdps(50):
        return {
            key: value if key == "--theta0" else mpmath.nstr(mpmath.mpf(value) * k, 45)
            for key, value in STATE.items()
        }


def _json(capsys, argv):
    assert main(argv) == 0
    return json.loads(capsys.readouterr().out, parse_float=Decimal)


def test_integrals_in_si_are_the_dimensionless_ones_times_their_units(capsys):
    dps = 16
    common = ["integrals", "--disk", "euler-toy", "--dps", str(dps), "--format", "json"]
    a = _json(capsys, [*common, *_argv(STATE)])
    b = _json(capsys, [*common, *_argv(_si_state()), "--radius", R, "--g", G, "--mass", M])
    with mpmath.workdps(50):
        k = _rate()
        energy = mpmath.mpf(M) * mpmath.mpf(G) * mpmath.mpf(R)
        for key, f in (("energy", energy), ("p", k), ("q", k)):
            want = mpmath.mpf(str(a["integrals"][key])) * f
            got = mpmath.mpf(str(b["integrals"][key]))
            # each printed value correct to dps digits: two units in the last digit at most
            assert abs(got - want) <= 2 * mpmath.mpf(10) ** (1 - dps) * abs(want), (key, got, want)
    assert b["meta"]["units"]["energy"] == "J" and b["meta"]["units"]["p"] == "rad/s"
    assert a["meta"]["units"]["p"] == "sqrt(g/r)"


@pytest.mark.parametrize("command", ["table", "motion", "steady", "integrals"])
@pytest.mark.parametrize(
    ("extra", "fragment"),
    [
        (["--g", G], "--radius must satisfy given with --g"),
        (["--mass", M], "--radius must satisfy given with --mass"),
        (["--radius", "-1"], "--radius must satisfy radius > 0"),
    ],
    ids=["g-alone", "mass-alone", "negative-radius"],
)
def test_bad_units_are_one_line_exit_2_on_every_command(capsys, command, extra, fragment):
    args = {
        "table": ["--theta", "1"],
        "motion": _argv(STATE),
        "steady": ["--theta", "1.2", "--v0", "-3"],
        "integrals": _argv(STATE),
    }[command]
    assert main([command, *args, *extra]) == 2
    out, err = capsys.readouterr()
    assert out == ""
    lines = err.strip().splitlines()
    assert len(lines) == 1 and fragment in lines[0], err


@pytest.mark.parametrize("command", ["table", "motion", "steady", "integrals"])
def test_every_physics_command_offers_the_units_and_g_is_no_false_default(command):
    parser = build_parser()
    sub = next(a for a in parser._actions if a.dest == "command").choices[command]
    options = {o: a for a in sub._actions for o in a.option_strings}
    assert {"--radius", "--g", "--mass"} <= set(options)
    assert options["--g"].default is None
    assert "standard gravity" in options["--g"].help and "--radius" in options["--g"].help


def test_radius_alone_is_standard_gravity_on_steady(capsys):
    args = ["steady", "--theta", "1.2", "--v0", "-30", "--dps", "12"]
    assert main([*args, "--radius", R]) == 0
    alone = capsys.readouterr().out
    assert main([*args, "--radius", R, "--g", "9.80665"]) == 0
    assert capsys.readouterr().out == alone


def test_the_deprecated_g_over_r_still_works_and_warns_no_one(capsys):
    # --g-over-r 4 is the computation of --radius 1 --g 4 (r = 1 m: lengths in r); under the
    # test suite's filter a DeprecationWarning from heundisk would be an error
    args = ["steady", "--theta", "1.2", "--v0", "-6", "--dps", "14"]
    assert main([*args, "--g-over-r", "4"]) == 0
    old = list(csv.reader(io.StringIO(capsys.readouterr().out)))
    assert main([*args, "--radius", "1", "--g", "4"]) == 0
    new = list(csv.reader(io.StringIO(capsys.readouterr().out)))
    assert old == new and len(old) == 3
