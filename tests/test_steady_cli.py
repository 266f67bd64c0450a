"""`heundisk steady` and `heundisk plot steady`: columns, JSON keys, exit statuses, figures."""

import json
from decimal import Decimal

import matplotlib
import pytest

from heundisk.cli import main

COLUMNS = "theta,b,v0,omega2,stable,contact_radius,cm_radius,spin"


def run(capsys, *argv):
    code = main(list(argv))
    out, err = capsys.readouterr()
    return code, out, err


def test_csv_has_the_contract_columns_and_one_row_per_motion(capsys):
    code, out, _ = run(capsys, "steady", "--disk", "euler-toy", "--theta", "1.2", "--v0", "-3")
    lines = out.splitlines()
    assert code == 0 and lines[0] == COLUMNS and len(lines) == 3
    assert all(line.split(",")[2] == "-3.0" for line in lines[1:])


def test_json_has_motions_with_boolean_stable_and_provenance(capsys):
    code, out, _ = run(capsys, "steady", "--theta", "1.2", "--b", "0.8", "--format", "json")
    doc = json.loads(out)
    assert code == 0 and list(doc) == ["meta", "motions"]
    (m,) = doc["motions"]
    assert list(m) == COLUMNS.split(",")
    assert m["stable"] is True and isinstance(m["b"], float) and m["b"] == 0.8
    assert {"version", "disk", "dps", "method", "backends", "g_over_r"} <= set(doc["meta"])


def test_critical_json_key_and_no_theta_needed(capsys):
    code, out, _ = run(capsys, "steady", "--disk", "thin", "--critical", "--format", "json")
    doc = json.loads(out, parse_float=Decimal)
    assert code == 0 and list(doc) == ["meta", "rows"]
    (row,) = doc["rows"]
    assert str(row["v0_critical"]).startswith("0.577350269189625")
    assert str(row["theta"]).startswith("1.57079632679489")


@pytest.mark.parametrize(
    ("value", "shown"),
    [("-0.5", "-0.5"), ("-1/3", "-0.3333333333333333"), ("-1e-3", "-0.001"), ("-.25", "-0.25")],
)
def test_negative_option_values_are_values(capsys, value, shown):
    code, out, err = run(capsys, "steady", "--theta", "1.2", "--b", value)
    assert code == 0, err
    assert out.splitlines()[1].split(",")[1] == shown


def test_plain_argparse_takes_negative_fractions_for_options():
    # what the parser of `heundisk steady` is protected against (the check can fail)
    import argparse

    p = argparse.ArgumentParser(exit_on_error=False)
    p.add_argument("--b")
    with pytest.raises((argparse.ArgumentError, SystemExit)):
        p.parse_args(["--b", "-1/3"])


def test_no_steady_motion_is_one_line_exit_1(capsys):
    code, out, err = run(capsys, "steady", "--theta", "1.2", "--v0", "0.1")
    assert code == 1 and out == ""
    assert err.count("\n") == 1 and "no steady motion" in err and "at least" in err


def test_b_zero_off_the_straight_tilt_names_the_tilt(capsys):
    code, _, err = run(capsys, "steady", "--theta", "1.2", "--b", "0")
    assert code == 1 and err.count("\n") == 1
    assert "atan(2/e) = 1.40564764938027" in err
    code, _, err = run(capsys, "steady", "--disk", "thin", "--theta", "1.2", "--b", "0")
    assert code == 1 and "theta = pi/2" in err


@pytest.mark.parametrize(
    ("argv", "option"),
    [
        (["--theta", "2", "--b", "1"], "--theta"),
        (["--theta", "1", "--circle-radius", "-1"], "--circle-radius"),
        (["--theta", "1", "--b", "1", "--g-over-r", "0"], "--g-over-r"),
        (["--theta", "1", "--b", "x"], "--b"),
        (["--theta", "1", "--critical"], "--theta"),
        (["--b", "1"], "--theta"),
        (["--theta", "1", "--b", "1", "--dps", "0"], "--dps"),
        (["--theta", "1", "--b", "1", "--e", "-1", "--alpha", "1", "--beta", "1"], "--e"),
    ],
)
def test_out_of_range_options_exit_2_naming_the_option(capsys, argv, option):
    code, out, err = run(capsys, "steady", *argv)
    assert code == 2 and out == "" and err.count("\n") == 1
    assert err.startswith(f"heundisk: error: {option} ")


def test_one_of_b_v0_radius_critical_is_required(capsys):
    with pytest.raises(SystemExit) as exc:
        main(["steady", "--theta", "1"])
    assert exc.value.code == 2
    assert "one of the arguments" in capsys.readouterr().err


def test_circle_radius_rows(capsys):
    code, out, _ = run(capsys, "steady", "--theta", "1.3", "--circle-radius", "2.5", "--dps", "10")
    rows = [r.split(",") for r in out.splitlines()[1:]]
    assert code == 0 and rows and all(r[5] == "2.5" for r in rows)


@pytest.mark.parametrize("ext", ["png", "pdf"])
def test_plot_steady_is_byte_reproducible(tmp_path, capsys, ext):
    backend = matplotlib.get_backend()
    paths = [tmp_path / f"a.{ext}", tmp_path / f"b.{ext}"]
    for p in paths:
        assert main(["plot", "steady", "--disk", "thin", "--out", str(p), "--points", "40"]) == 0
    assert paths[0].read_bytes() == paths[1].read_bytes()
    assert matplotlib.get_backend() == backend
    if ext == "pdf":
        data = paths[0].read_bytes()
        assert b"/FontFile2" in data and b"/Type3" not in data


def test_the_font_check_can_fail(tmp_path):
    # saved without the TrueType setting (save_figure always sets it), PDF fonts are Type 3
    from heundisk.parameters import Disk
    from heundisk.plots import steady_figure

    p = tmp_path / "t3.pdf"
    with matplotlib.rc_context({"pdf.fonttype": 3}):
        steady_figure(Disk.thin(), points=20).savefig(p, format="pdf")
    assert b"/Type3" in p.read_bytes()
