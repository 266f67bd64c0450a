"""`heundisk motion`: the contract names, negative values, files, and bad input (exit 2)."""

import csv
import io
import json
from decimal import Decimal

import mpmath
import pytest

from heundisk.cli import main

STATE = ["--theta0", "1.0", "--theta-dot0", "-0.3", "--b0", "-1/3", "--v0", "-2"]
KEYS = [
    "energy",
    "theta_min",
    "theta_max",
    "period",
    "delta_phi",
    "delta_psi",
    "normal_force_min",
    "friction_ratio_max",
    "kind",
]


def run(capsys, *argv):
    code = main(list(argv))
    out, err = capsys.readouterr()
    return code, out, err


def test_summary_json_has_the_contract_keys_with_dps_digits(capsys):
    code, out, err = run(capsys, "motion", *STATE, "--dps", "30", "--format", "json")
    assert code == 0 and err == ""
    full = json.loads(out, parse_float=Decimal)
    assert set(full) == {"meta", "summary"}
    doc = full["summary"]
    assert all(k in doc for k in KEYS)
    assert doc["kind"] == "nutation"
    digits = len(str(doc["period"]).replace(".", "").lstrip("0"))
    assert digits == 30
    meta = full["meta"]
    assert meta["dps"] == 30 and meta["state"]["b0"] == "-1/3"
    assert meta["disk"]["name"] == "euler-toy"
    # the printed period is the quadrature's, independently checked elsewhere; here: it rounds
    with mpmath.workdps(40):
        period = mpmath.mpf(str(doc["period"]))
        assert abs(period - mpmath.mpf("1.8933580447976243888682669271")) < 1e-27


def test_time_series_csv_columns_and_rows(capsys):
    code, out, _ = run(capsys, "motion", *STATE, "--t", "0:2:5")
    assert code == 0
    rows = list(csv.reader(io.StringIO(out)))
    assert rows[0] == [
        "t", "theta", "theta_dot", "phi", "psi", "x1", "x2", "normal_force", "phi_dot", "psi_dot",
    ]  # fmt: skip
    assert len(rows) == 6 and rows[1][:2] == ["0.0", "1.0"] and rows[-1][0] == "2.0"


def test_time_list_and_output_file(capsys, tmp_path):
    f = tmp_path / "m.json"
    code, out, _ = run(
        capsys, "motion", *STATE, "--t", "0,1.5,1e3", "--format", "json", "--output", str(f)
    )
    assert code == 0 and out == ""
    doc = json.loads(f.read_text())
    assert [r["t"] for r in doc["rows"]] == [0.0, 1.5, 1000.0]


def test_markdown_summary(capsys):
    code, out, _ = run(
        capsys,
        "motion",
        "--disk",
        "thin",
        "--theta0",
        "0.8",
        "--theta-dot0",
        "0.2",
        "--b0",
        "1.5",
        "--v0",
        "-1",
    )
    assert code == 0
    assert out.startswith("| quantity | value |") and "| kind | nutation |" in out


@pytest.mark.parametrize(
    ("args", "option"),
    [
        (["--theta0", "2.0"], "--theta0"),
        (["--theta-dot0", "fast"], "--theta-dot0"),
        (["--b0", "nan"], "--b0"),
        (["--g-over-r", "-1"], "--g-over-r"),
        (["--dps", "0"], "--dps"),
        (["--t", "-1"], "--t"),
        (["--t", "0:1:x"], "--t"),
        (["--t", "inf"], "--t"),
    ],
)
def test_bad_input_is_one_line_naming_the_option(capsys, args, option):
    argv = list(STATE)
    for k in range(0, len(args), 2):
        if args[k] in argv:
            argv[argv.index(args[k]) + 1] = args[k + 1]
        else:
            argv += args[k : k + 2]
    code, _, err = run(capsys, "motion", *argv)
    assert code == 2
    assert err.count("\n") == 1 and err.startswith(f"heundisk: error: {option} ")


def test_negative_values_in_any_notation(capsys):
    code, out, err = run(
        capsys,
        "motion",
        "--theta0",
        "1.0",
        "--theta-dot0",
        "-3e-1",
        "--b0",
        "-1/3",
        "--v0",
        "-2",
        "--format",
        "json",
    )
    assert code == 0, err
    assert json.loads(out)["meta"]["state"]["theta_dot0"] == "-3/10"
