"""`heundisk steady` in SI (--radius, --g): SI in, SI out, against the dimensionless steady
motions of the hand-converted input, converted back by hand (factors written here)."""

import csv
import io
import json
from decimal import Decimal

import mpmath
import pytest

from heundisk.cli import main

R, G = "0.0381", "9.81"


def run(capsys, *argv):
    code = main(list(argv))
    out, err = capsys.readouterr()
    return code, out, err


def rows(text):
    return list(csv.DictReader(io.StringIO(text)))


def _rate():
    with mpmath.workdps(40):
        return mpmath.sqrt(mpmath.mpf(G) / mpmath.mpf(R))  # 1 sqrt(g/r) in rad/s


def _close(a, b, rel):
    a, b = mpmath.mpf(a), mpmath.mpf(b)
    return abs(a - b) <= rel * max(abs(a), abs(b))


def _compare(si_rows, dim_rows, rel=1e-14):
    w, r = _rate(), mpmath.mpf(R)
    assert len(si_rows) == len(dim_rows) >= 1
    with mpmath.workdps(40):
        for s, d in zip(si_rows, dim_rows, strict=True):
            assert s["theta"] == d["theta"] and s["stable"] == d["stable"]
            assert _close(s["b"], mpmath.mpf(d["b"]) * w, rel)
            assert _close(s["v0"], mpmath.mpf(d["v0"]) * w, rel)
            assert _close(s["spin"], mpmath.mpf(d["spin"]) * w, rel)
            assert _close(s["omega2"], mpmath.mpf(d["omega2"]) * w**2, rel)
            assert _close(s["contact_radius"], mpmath.mpf(d["contact_radius"]) * r, rel)
            assert _close(s["cm_radius"], mpmath.mpf(d["cm_radius"]) * r, rel)


@pytest.mark.parametrize(
    "option, si_value, kind",
    [("--b", "20", "rate"), ("--v0", "-40", "rate"), ("--circle-radius", "0.2", "length")],
)
def test_si_steady_equals_the_dimensionless_one_converted_by_hand(capsys, option, si_value, kind):
    code, out, _ = run(
        capsys, "steady", "--theta", "1.2", option, si_value, "--radius", R, "--g", G
    )
    assert code == 0
    with mpmath.workdps(40):
        f = _rate() if kind == "rate" else mpmath.mpf(R)
        dim_value = mpmath.nstr(mpmath.mpf(si_value) / f, 35)
    code, out_dim, _ = run(capsys, "steady", "--theta", "1.2", option, dim_value, "--dps", "16")
    assert code == 0
    _compare(rows(out), rows(out_dim))


def test_si_critical_spin_in_rad_per_s(capsys):
    code, out, _ = run(capsys, "steady", "--critical", "--disk", "thin", "--radius", R, "--g", G,
                       "--format", "json")  # fmt: skip
    assert code == 0
    doc = json.loads(out, parse_float=Decimal)
    doc = {**{k: str(v) for k, v in doc["rows"][0].items()}, "meta": doc["meta"]}
    # the upright thin disk: psi_dot_c^2 = g/(3r) (Routh, Advanced Rigid Dynamics, sec. 244)
    with mpmath.workdps(40):
        exact = mpmath.sqrt(mpmath.mpf(G) / (3 * mpmath.mpf(R)))
        assert _close(doc["v0_critical"], exact, 1e-15)
    units = doc["meta"]["units"]
    assert units["system"] == "SI" and units["v0_critical"] == "rad/s"


def test_json_meta_records_si_units(capsys):
    code, out, _ = run(capsys, "steady", "--theta", "85deg", "--b", "3", "--radius", R, "--g", G,
                       "--format", "json")  # fmt: skip
    assert code == 0
    units = json.loads(out)["meta"]["units"]
    assert units["radius_m"] == R and units["g_m_per_s2"] == G
    assert units["omega2"] == "1/s^2" and units["contact_radius"] == "m"


@pytest.mark.parametrize(
    "extra, option",
    [
        (["--mass", "1"], "--radius"),
        (["--g", G], "--radius"),
        (["--radius", R, "--g", "0"], "--g"),
        (["--radius", R, "--g", G, "--g-over-r", "2"], "--g-over-r"),
    ],
)
def test_half_given_si_options_exit_2_naming_the_option(capsys, extra, option):
    code, out, err = run(capsys, "steady", "--theta", "1.2", "--b", "2", *extra)
    assert code == 2 and out == ""
    assert err.startswith(f"heundisk: error: {option} ") and err.count("\n") == 1
