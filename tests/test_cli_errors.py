"""Every bad input of `heundisk table`: one line on stderr naming the option, exit 2, no file."""

import subprocess
import sys

import pytest
from _cli import run_cli

GOOD = ["table", "--theta", "0.5"]


def run(*args, cwd=None):
    return subprocess.run(
        [sys.executable, "-m", "heundisk", *args],
        capture_output=True,
        text=True,
        check=False,
        cwd=cwd,
    )


CASES = [
    (
        ["table", "--theta", "2.0"],
        "--theta must satisfy 0 < theta <= pi/2 for a thick disk (e > 0), got 2.0",
    ),
    (
        ["table", "--theta", "0"],
        "--theta must satisfy 0 < theta <= pi/2 for a thick disk (e > 0), got 0",
    ),
    (
        ["table", "--theta=-pi/4"],
        "--theta must satisfy 0 < theta <= pi/2 for a thick disk (e > 0), got -pi/4",
    ),
    (["table", "--theta", "0.1:0.5"], "--theta must satisfy a value or a range START:STOP:N"),
    (["table", "--theta", "0.1:0.5:x"], "START:STOP:N with N an integer >= 2, got '0.1:0.5:x'"),
    (["table", "--theta", "0.1:0.5:0"], "START:STOP:N with N an integer >= 2"),
    (["table", "--theta", "0.1,,0.3"], "comma-separated items, none empty"),
    (["table", "--theta", "nan"], "--theta must satisfy a number or an expression in pi, got nan"),
    (
        ["table", "--theta", "0.1:3:4"],
        "--theta must satisfy 0 < theta <= pi/2 for a thick disk (e > 0), got 3",
    ),
    (["table", "--disk", "penny"], "disk must satisfy one of cylinder, euler-toy, hoop"),
    (["table", "--alpha", "0", "--beta", "1/2"], "alpha must satisfy alpha > 0, got 0"),
    (["table", "--alpha", "-1", "--beta", "1/2"], "alpha must satisfy alpha > 0, got -1"),
    (["table", "--alpha", "1/4", "--beta", "0.6"], "beta must satisfy 0 < beta <= 2*alpha = 1/2"),
    (["table", "--alpha", "1/4", "--beta", "1/2", "--e", "-0.1"], "e must satisfy e >= 0"),
    (["table", "--alpha", "nan", "--beta", "1/2"], "--alpha must satisfy a finite real number"),
    (["table", "--alpha", "1/4", "--beta", "inf"], "--beta must satisfy a finite real number"),
    (["table", "--alpha", "1/4"], "--beta must satisfy given whenever --alpha or --beta is"),
    (["table", "--disk", "thin", "--alpha", "1/4"], "--disk must satisfy not given together"),
    (["table", "--disk", "thin", "--e", "0.1"], "--e must satisfy only with --disk cylinder"),
    (["table", "--disk", "cylinder", "--e", "-1"], "e must satisfy e >= 0, got -1"),
    (["table", "--dps", "0"], "--dps must satisfy an integer in [1, 10000], got 0"),
    (["table", "--dps", "10001"], "--dps must satisfy an integer in [1, 10000], got 10001"),
    (["table", "--dps", "ten"], "argument --dps: invalid int value: 'ten'"),
    (["table", "--theta0", "1.2"], "--b0 must satisfy given with --theta0"),
    (["table", "--theta0", "1.2", "--b0", "1"], "--v0 must satisfy given with --theta0, --b0"),
    (["table", "--b0", "1", "--v0", "2"], "--theta0 must satisfy given with --b0, --v0"),
    (["table", "--theta0", "2", "--b0", "1", "--v0", "1"], "theta0 must satisfy 0 < theta <= pi/2"),
    (["table", "--theta0", "1", "--b0", "nan", "--v0", "1"], "--b0 must satisfy a finite real"),
    (
        ["table", "--solution", "log", "--theta0", "1", "--b0", "1", "--v0", "1"],
        "--solution must satisfy not given with --theta0/--b0/--v0",
    ),
    (["table", "--method", "magic"], "argument --method: invalid choice: 'magic'"),
    (["table", "--format", "xml"], "argument --format: invalid choice: 'xml'"),
    (
        ["table", "--theta", "0.5", "--output", "/nonexistent-dir/b.csv"],
        "--output must satisfy a file in an existing, writable folder, got /nonexistent-dir/b.csv",
    ),
]


def _refused(proc, fragment, folder):
    assert proc.returncode == 2, proc.stderr
    lines = proc.stderr.strip().splitlines()
    assert len(lines) == 1, proc.stderr
    assert lines[0].startswith("heundisk: error: ")
    assert fragment in lines[0]
    assert "Traceback" not in proc.stderr
    assert proc.stdout == ""
    assert list(folder.iterdir()) == []  # no partial file, no temporary left behind


IDS = [" ".join(c[0][1:]) for c in CASES]


@pytest.mark.parametrize(("args", "fragment"), CASES, ids=IDS)
def test_bad_input_one_line_exit_2(args, fragment, tmp_path):
    _refused(run_cli(*args, cwd=tmp_path), fragment, tmp_path)


# the same through `python -m heundisk`: the first case by default, every case in the slow suite
@pytest.mark.parametrize(
    ("args", "fragment"),
    [pytest.param(*c, marks=[pytest.mark.slow] if i else []) for i, c in enumerate(CASES)],
    ids=IDS,
)
def test_bad_input_one_line_exit_2_in_a_process(args, fragment, tmp_path):
    _refused(run(*args, cwd=tmp_path), fragment, tmp_path)


def test_output_into_a_directory_is_refused(tmp_path):
    proc = run(*GOOD, "--output", str(tmp_path))
    assert proc.returncode == 2
    assert "--output must satisfy a file in an existing, writable folder" in proc.stderr


def test_the_run_in_this_process_shows_a_leaked_warning_as_a_process_would(monkeypatch, tmp_path):
    # the check above must be able to fail: a warning leaking out of a command is a second
    # stderr line for `python -m heundisk`, so the in-process run shows it too
    import warnings

    import heundisk.cli

    def leaky(*args):
        warnings.warn("a leaked warning", UserWarning, stacklevel=1)
        warnings.warn(
            "hidden, as Python's default filters hide it", DeprecationWarning, stacklevel=1
        )

    monkeypatch.setattr(heundisk.cli, "check_dps", leaky)
    args, fragment = CASES[0]
    proc = run_cli(*args, cwd=tmp_path)
    assert "UserWarning: a leaked warning" in proc.stderr and "hidden" not in proc.stderr
    with pytest.raises(AssertionError):
        _refused(proc, fragment, tmp_path)
