"""`heundisk table`: every option, against independent references where there are numbers."""

import csv
import io
import json
import subprocess
import sys
from decimal import Decimal

import mpmath
import pytest

from heundisk import Disk
from heundisk.cli import main


def table(capsys, *args):
    code = main(["table", *args])
    out, err = capsys.readouterr()
    return code, out, err


def parse_csv(text):
    return list(csv.DictReader(io.StringIO(text)))


def gegenbauer_b1(gamma, theta, dps):
    """b1 of a planar disk, 2F1(A, 3-A; 2; sin²(θ/2)) with A(3-A) = γ (see test_planar_...)."""
    with mpmath.workdps(dps + 10):
        A = (3 + mpmath.sqrt(9 - 4 * mpmath.mpf(gamma.numerator) / gamma.denominator)) / 2
        return mpmath.re(mpmath.hyp2f1(A, 3 - A, 2, mpmath.sin(theta / 2) ** 2))


def test_default_csv_header_and_grid(capsys):
    code, out, err = table(capsys)
    assert code == 0 and err == ""
    lines = out.splitlines()
    assert lines[0] == "theta,b,db_dtheta,v0"
    assert len(lines) == 1 + 18  # default grid pi/36:pi/2:18
    assert lines[-1].startswith("1.570796326794896,")  # π/2 rounded toward the interior


def test_thin_disk_table_matches_the_gegenbauer_closed_form(capsys):
    code, out, _ = table(capsys, "--disk", "thin", "--theta", "0.2:1.4:4,pi/2", "--dps", "30")
    assert code == 0
    for row in parse_csv(out):
        with mpmath.workdps(40):
            theta = mpmath.mpf(row["theta"])
            if row is not None and row["theta"].startswith("1.5707963"):
                theta = mpmath.pi / 2
            ref = gegenbauer_b1(Disk.thin().gamma, theta, 30)
            assert abs(mpmath.mpf(row["b"]) - ref) <= abs(ref) * mpmath.mpf(10) ** -29


def test_dps_gives_that_many_significant_digits(capsys):
    _, out, _ = table(capsys, "--theta", "pi/2", "--dps", "50")
    theta = parse_csv(out)[0]["theta"]
    assert (
        theta == mpmath.nstr(mpmath.pi / 2, 50, strip_zeros=False)
        or len(theta.replace(".", "")) <= 51
    )
    with mpmath.workdps(60):
        assert abs(mpmath.mpf(theta) - mpmath.pi / 2) < mpmath.mpf(10) ** -49


def test_disk_by_parameters_equals_the_preset(capsys):
    _, by_preset, _ = table(capsys, "--disk", "euler-toy", "--theta", "0.4,1.1")
    _, by_cylinder, _ = table(capsys, "--disk", "cylinder", "--e", "1/3", "--theta", "0.4,1.1")
    _, by_numbers, _ = table(
        capsys, "--alpha", "7/27", "--beta", "1/2", "--e", "1/3", "--theta", "0.4,1.1"
    )
    assert by_preset == by_cylinder == by_numbers


def test_initial_state_is_reproduced_at_theta0(capsys):
    args = ["--theta0", "1.2", "--b0", "0.75", "--v0", "-2.5", "--theta", "0.3,1.2", "--dps", "25"]
    for method in ("heun", "hypergeometric", "ode"):
        code, out, _ = table(capsys, *args, "--method", method)
        assert code == 0
        at_theta0 = parse_csv(out)[1]
        assert mpmath.mpf(at_theta0["b"]) == mpmath.mpf("0.75")
        assert mpmath.mpf(at_theta0["v0"]) == mpmath.mpf("-2.5")


def test_log_solution_differs_and_grows_at_small_theta(capsys):
    _, out, _ = table(capsys, "--solution", "log", "--theta", "1e-3,1.0")
    small, _ = parse_csv(out)
    # b2 ~ t^-2 = (2/θ)^2 = 4e6 at θ = 1e-3 (d0 = 1): an independent leading-order check
    assert abs(float(small["b"]) / 4e6 - 1) < 1e-2


def test_method_all_has_a_digits_column_and_exits_0(capsys):
    code, out, _ = table(capsys, "--method", "all", "--theta", "0.2,pi/2", "--dps", "20")
    assert code == 0
    rows = parse_csv(out)
    assert list(rows[0]) == ["theta", "b", "db_dtheta", "v0", "digits"]
    assert all(int(r["digits"]) == 20 for r in rows)


def test_json_numbers_are_numbers_with_every_digit_and_provenance(capsys):
    _, out, _ = table(capsys, "--format", "json", "--theta", "pi/6", "--dps", "30")
    doc = json.loads(out)
    meta = doc["meta"]
    assert {"version", "disk", "solution", "method", "dps", "backends"} <= set(meta)
    assert meta["dps"] == 30 and meta["method"] == "heun" and meta["solution"] == "regular"
    assert meta["disk"]["gamma"] == "94/29"
    row = doc["rows"][0]
    assert all(isinstance(v, float) for v in row.values())
    _, csv_out, _ = table(capsys, "--theta", "pi/6", "--dps", "30")
    exact = json.loads(out, parse_float=Decimal)["rows"][0]
    printed = dict(zip(*(line.split(",") for line in csv_out.splitlines()), strict=True))
    assert {k: str(v) for k, v in exact.items()} == printed  # the 30 printed digits, as printed


def test_json_meta_records_an_initial_state(capsys):
    _, out, _ = table(
        capsys, "--format", "json", "--theta", "1", "--theta0", "pi/3", "--b0", "1", "--v0", "2"
    )
    assert json.loads(out)["meta"]["solution"] == {
        "initial_state": {"theta0": "pi/3", "b0": "1", "v0": "2"}
    }


def test_markdown(capsys):
    _, out, _ = table(capsys, "--format", "markdown", "--theta", "1")
    lines = out.splitlines()
    assert lines[0] == "| theta | b | db_dtheta | v0 |"
    assert lines[1] == "|---|---|---|---|"
    # one row, a blank line, the units (tests/test_units_figures_and_markdown.py)
    assert len(lines) == 5 and lines[3] == "" and lines[4].startswith("Units: theta in rad;")


def test_output_file_holds_what_stdout_would(capsys, tmp_path):
    target = tmp_path / "b.csv"
    _, expected, _ = table(capsys, "--theta", "0.5,1")
    code, out, err = table(capsys, "--theta", "0.5,1", "--output", str(target))
    assert code == 0 and out == "" and err == ""
    assert target.read_text() == expected
    assert sorted(p.name for p in tmp_path.iterdir()) == ["b.csv"]


def test_failed_run_leaves_an_existing_output_untouched(tmp_path):
    target = tmp_path / "b.csv"
    target.write_text("old\n")
    proc = subprocess.run(
        [sys.executable, "-m", "heundisk", "table", "--theta", "3", "--output", str(target)],
        capture_output=True,
        text=True,
        check=False,
    )
    assert proc.returncode == 2
    assert target.read_text() == "old\n"


def test_no_progress_bar_when_stderr_is_not_a_terminal():
    proc = subprocess.run(
        [sys.executable, "-m", "heundisk", "table", "--theta", "0.1:1.5:200", "--dps", "30"],
        capture_output=True,
        text=True,
        check=True,
    )
    assert proc.stderr == ""
    assert len(proc.stdout.splitlines()) == 201


def test_console_script_and_module_agree():
    import shutil

    exe = shutil.which("heundisk", path=str(__import__("pathlib").Path(sys.executable).parent))
    if exe is None:
        pytest.skip("console script not installed in this environment")
    a = subprocess.run([exe, "table", "--theta", "1"], capture_output=True, text=True, check=True)
    b = subprocess.run(
        [sys.executable, "-m", "heundisk", "table", "--theta", "1"],
        capture_output=True,
        text=True,
        check=True,
    )
    assert a.stdout == b.stdout


def test_a_state_with_zero_spin_prints_zero_spin_at_theta0(capsys):
    # v0 = 0 at theta0 is an exact zero of v0: it cancels at any precision, and must print as 0
    for method in ("heun", "hypergeometric", "ode"):
        code, out, _ = table(
            capsys,
            "--theta0",
            "1",
            "--b0",
            "1",
            "--v0",
            "0",
            "--theta",
            "0.5,1",
            "--method",
            method,
        )
        assert code == 0
        rows = parse_csv(out)
        assert mpmath.mpf(rows[1]["v0"]) == 0 and mpmath.mpf(rows[1]["b"]) == 1
        assert mpmath.mpf(rows[0]["v0"]) != 0


def test_the_trivial_state_is_zero_everywhere(capsys):
    code, out, _ = table(capsys, "--theta0", "1", "--b0", "0", "--v0", "0", "--theta", "0.5,1.5")
    assert code == 0
    assert all(float(r[k]) == 0 for r in parse_csv(out) for k in ("b", "db_dtheta", "v0"))
