"""Command-line options: negative numbers, formats from file names, Ctrl-C, printed tilts."""

import argparse
import csv
import importlib
import io
import json
import subprocess
import sys

import mpmath
import pytest

from heundisk import cli
from heundisk.cli import main
from heundisk.tilt import parse_theta


def run(capsys, *args):
    code = main(list(args))
    out, err = capsys.readouterr()
    return code, out, err


def one_error_line(err):
    lines = err.strip().splitlines()
    assert len(lines) == 1, err
    assert lines[0].startswith("heundisk: error: ")
    return lines[0]


STATE = ["--theta0", "1.2", "--theta", "0.7,pi/2", "--dps", "20"]


@pytest.mark.parametrize(
    ("spaced", "glued"),
    [
        (["--b0", "-1/3", "--v0", "-1e-3"], ["--b0=-1/3", "--v0=-1e-3"]),
        (["--b0", "-.5", "--v0", "-2E+0"], ["--b0=-.5", "--v0=-2E+0"]),
        (["--b0", "-3", "--v0", "-0.25"], ["--b0=-3", "--v0=-0.25"]),
    ],
)
def test_negative_numbers_in_any_notation_are_values(capsys, spaced, glued):
    code, out, err = run(capsys, "table", *STATE, *spaced)
    assert code == 0, err
    # the `--opt=value` form always worked: it is the reference
    assert (code, out) == run(capsys, "table", *STATE, *glued)[:2]


def test_negative_numbers_reach_parsers_registered_later(monkeypatch, capsys):
    # other modules add subcommands (motion, steady) with options such as --b, --theta-dot0
    def add_later(sub):
        p = sub.add_parser("later-command")
        p.add_argument("--b")
        p.add_argument("--theta-dot0")
        p.add_argument("--dps", type=int, default=16)
        p.set_defaults(handler=lambda args: print(args.b, args.theta_dot0) or 0)

    monkeypatch.setattr(cli, "COMMANDS", [*cli.COMMANDS, add_later])
    code, out, err = run(capsys, "later-command", "--b", "-1/3", "--theta-dot0", "-1e-3")
    assert (code, out, err) == (0, "-1/3 -1e-3\n", "")


def test_an_unknown_option_is_still_an_error(capsys):
    with pytest.raises(SystemExit) as info:
        main(["table", "--b0", "-x"])
    assert info.value.code == 2
    assert "expected one argument" in one_error_line(capsys.readouterr().err)


@pytest.mark.parametrize(
    ("name", "check"),
    [
        ("b.json", lambda text: json.loads(text)["rows"][0]["theta"] == 0.5),
        ("b.md", lambda text: text.startswith("| theta | b |")),
        ("b.csv", lambda text: text.startswith("theta,b,db_dtheta,v0\n")),
        ("b.txt", lambda text: text.startswith("theta,b,db_dtheta,v0\n")),  # unknown: csv
    ],
)
def test_output_format_follows_the_extension(tmp_path, capsys, name, check):
    out = tmp_path / name
    code, stdout, err = run(capsys, "table", "--theta", "0.5", "--output", str(out))
    assert (code, stdout, err) == (0, "", "")
    assert check(out.read_text())


def test_format_overrides_an_unknown_extension_and_a_conflict_is_an_error(tmp_path, capsys):
    out = tmp_path / "b.txt"
    assert run(capsys, "table", "--theta", "0.5", "--output", str(out), "--format", "json")[0] == 0
    assert json.loads(out.read_text())["rows"]
    bad = tmp_path / "b.md"
    code, _, err = run(capsys, "table", "--theta", "0.5", "--output", str(bad), "--format", "csv")
    assert code == 2
    assert "--format must satisfy the format the extension of --output" in one_error_line(err)
    assert not bad.exists()


def test_ctrl_c_is_one_line_and_status_130(monkeypatch, capsys):
    def interrupted(*args, **kwargs):
        raise KeyboardInterrupt

    # the module, not the function heundisk.solve (see heundisk/__init__.py)
    monkeypatch.setattr(importlib.import_module("heundisk.solving.front"), "solve", interrupted)
    code, _out, err = run(capsys, "table", "--theta", "0.5")
    assert code == 130
    assert err == "heundisk: interrupted\n"


@pytest.mark.slow
def test_a_real_sigint_exits_130_without_a_traceback():
    import signal
    import time

    proc = subprocess.Popen(
        [sys.executable, "-m", "heundisk", "table", "--theta", "0.1:1.5:200", "--dps", "3000"],
        stdout=subprocess.PIPE,
        stderr=subprocess.PIPE,
        text=True,
    )
    time.sleep(4)  # past the imports, inside the computation
    proc.send_signal(signal.SIGINT)
    _out, err = proc.communicate(timeout=60)
    assert proc.returncode == 130
    assert err == "heundisk: interrupted\n"


def printed_tilts(capsys, *args):
    code, out, err = run(capsys, "table", *args, "--format", "csv")
    assert code == 0, err
    return [row["theta"] for row in csv.DictReader(io.StringIO(out))]


@pytest.mark.parametrize("dps", [1, 2, 3, 7, 15, 16, 17, 30, 50])
def test_every_printed_tilt_reads_back_as_a_valid_tilt(capsys, dps):
    grid = "pi/2,1.5707963:pi/2:4,0.1:pi/2:5,1e-6,90deg,89.999999deg"
    # a thick disk: the domain (0, pi/2] ends at pi/2 (a planar disk's goes on to pi)
    for text in printed_tilts(capsys, "--theta", grid, "--dps", str(dps), "--disk", "euler-toy"):
        parse_theta(text, 60)  # raises if outside (0, pi/2]
        # and within one unit of its last digit of the tilt it stands for
        assert len(text.replace(".", "").replace("-", "").lstrip("0").split("e")[0]) <= dps + 1
    # π/2 prints as π/2 rounded *down* at every dps (rounding to nearest would go above)
    top = printed_tilts(capsys, "--theta", "pi/2", "--dps", str(dps), "--disk", "euler-toy")[0]
    with mpmath.workdps(dps + 20):
        half = mpmath.pi / 2
        assert mpmath.mpf(top) < half
        assert half - mpmath.mpf(top) < mpmath.mpf(10) ** -(dps - 1)


@pytest.mark.parametrize("dps", [2, 16, 30])
def test_planar_tilts_above_half_pi_print_to_nearest_and_read_back(capsys, dps):
    # review: 1.6 printed as 1.599999999999999 beside b(1.6) (rounded down as if pi/2 bounded it)
    texts = printed_tilts(
        capsys, "--theta", "1.6,2.2,pi/2,3.14159", "--dps", str(dps), "--disk", "thin"
    )
    for text, exact in zip(texts, ["1.6", "2.2", "pi/2", "3.14159"], strict=True):
        parse_theta(text, 60, planar=True)  # inside (0, pi)
        with mpmath.workdps(dps + 20):
            gap = abs(mpmath.mpf(text) - parse_theta(exact, dps + 20, planar=True))
            assert gap <= mpmath.mpf(10) ** (1 - dps) / 2  # nearest: half a unit (1 <= x < 10)
    assert texts[0] == "1.6" and texts[1] == "2.2"


def test_a_printed_tilt_is_accepted_back_as_theta_and_theta0(capsys):
    top = printed_tilts(capsys, "--theta", "pi/2")[0]
    assert top == "1.570796326794896"
    state = ["--theta0", top, "--b0", "1", "--v0", "1"]
    code, _, err = run(capsys, "table", "--theta", top, *state)
    assert code == 0, err


def _commands(parser, path=()):
    """(path, parser) of every command and subcommand of `parser`."""
    yield path, parser
    for action in parser._actions:
        if isinstance(action, argparse._SubParsersAction):
            for name, sub in action.choices.items():
                yield from _commands(sub, (*path, name))


def _required_rest(parser, tested):
    """The arguments that make `parser` accept a command line with the option `tested`."""
    rest = []
    for action in parser._actions:
        if action.required and action.option_strings and action is not tested:
            rest += [action.option_strings[0], "1"]
    for group in parser._mutually_exclusive_groups:
        if group.required and tested not in group._group_actions:
            first = group._group_actions[0]
            rest += [first.option_strings[0]] + ([] if first.nargs == 0 else ["1"])
    return rest


def _string_options():
    """(path, parser, action) of every option of every command that takes one string value."""
    for path, parser in _commands(cli.build_parser()):
        for action in parser._actions:
            takes_text = action.nargs is None and action.type is None and action.choices is None
            if action.option_strings and takes_text:
                yield path, parser, action


@pytest.mark.parametrize("value", ["-pi", "-pi/3", "-(1/3)", "-1/3", "-1e-3", "-.5", "-2"])
def test_a_negative_number_is_a_value_on_every_option_of_every_command(value):
    # the `--opt=value` form always read a value: the spaced form must read the same
    tested = set()
    # one parser for each form, built once (parse_args leaves a parser as it was)
    spaced_parser, glued_parser = cli.build_parser(), cli.build_parser()
    for path, parser, action in _string_options():
        opt = action.option_strings[0]
        rest = _required_rest(parser, action)
        spaced = vars(spaced_parser.parse_args([*path, opt, value, *rest]))
        glued = vars(glued_parser.parse_args([*path, f"{opt}={value}", *rest]))
        assert spaced == glued, (path, opt, value)
        # a repeatable option (--ylim) keeps its values in a list
        want = [value] if isinstance(action, argparse._AppendAction) else value
        assert spaced[action.dest] == want, (path, opt, value)
        tested.add((" ".join(path), opt))
    # the walk reaches every command with a signed number (today's and, by construction, later)
    signed = {
        ("table", "--b0"),
        ("table", "--v0"),
        ("verify", "--v0"),
        ("verify methods", "--b0"),
        ("plot table", "--v0"),
        ("motion", "--theta-dot0"),
        ("motion", "--b0"),
        ("motion", "--v0"),
        ("plot motion", "--theta-dot0"),
        ("plot motion", "--v0"),
        ("steady", "--b"),
        ("steady", "--v0"),
    }
    assert signed <= tested, signed - tested


@pytest.mark.parametrize(
    "argv",
    [
        ["steady", "--theta", "1.2", "--v0", "-pi"],
        ["table", "--theta0", "1", "--b0", "1", "--v0", "-pi", "--theta", "0.5"],
        ["motion", "--theta0", "1", "--theta-dot0", "-(1/10)", "--b0", "1", "--v0", "-pi"],
    ],
)
def test_minus_pi_as_a_rate_is_refused_as_a_value_not_taken_for_an_option(capsys, argv):
    # a rate is a real number (no pi): the error names the option and the value, exit 2
    code, out, err = run(capsys, *argv)
    assert (code, out) == (2, "")
    assert "must satisfy a finite real number, got '-" in one_error_line(err)


# at 8 digits: the format of the output is what is tested, and a motion at 8 digits costs half
MOTION = ["motion", "--theta0", "1", "--theta-dot0", "0", "--b0", "1", "--v0", "-2", "--dps", "8"]
HEUN = ["heun", "--a", "2", "--q", "1", "--alpha", "1", "--beta", "1", "--gamma", "1"]
HEUN += ["--delta", "1", "--z", "0.5,2+1j"]
WITH_OUTPUT = [
    ["table", "--theta", "0.5"],
    MOTION,
    [*MOTION, "--t", "0:1:3"],
    ["integrals", *MOTION[1:]],
    ["integrability", "--gamma", "6", "--delta", "2"],
    HEUN,
]


def test_the_commands_with_output_are_those_tested_here():
    with_output = {
        path for path, parser, action in _string_options() if action.option_strings == ["--output"]
    }
    assert with_output == {(argv[0],) for argv in WITH_OUTPUT}


@pytest.mark.parametrize("argv", WITH_OUTPUT)
@pytest.mark.parametrize(("name", "fmt"), [("b.md", "csv"), ("b.json", "markdown")])
def test_a_format_that_contradicts_the_output_extension_is_refused(
    tmp_path, capsys, argv, name, fmt
):
    # regression: `motion --output x.md --format csv` wrote CSV into x.md with exit 0
    bad = tmp_path / name
    code, out, err = run(capsys, *argv, "--output", str(bad), "--format", fmt)
    assert (code, out) == (2, "")
    assert "--format must satisfy the format the extension of --output" in one_error_line(err)
    assert not bad.exists()


@pytest.mark.parametrize("argv", WITH_OUTPUT)
@pytest.mark.parametrize(
    ("name", "check"),
    [
        ("m.json", lambda text: "meta" in json.loads(text)),
        ("m.md", lambda text: text.startswith("| ")),
        ("m.csv", lambda text: "," in text.splitlines()[0] and "|" not in text),
    ],
)
def test_the_output_extension_gives_the_format_on_every_command(
    tmp_path, capsys, argv, name, check
):
    out = tmp_path / name
    code, stdout, err = run(capsys, *argv, "--output", str(out))
    assert (code, stdout) == (0, ""), err
    assert check(out.read_text())
