"""`heundisk motion` in SI (--radius, --g, --mass): SI in, SI out, against the dimensionless
motion of the hand-converted state, converted back by hand (the factors are written here, not
taken from heundisk.units)."""

import csv
import io
import json
from decimal import Decimal

import mpmath
import pytest

from heundisk.cli import main

R, G, M = "0.0381", "9.81", "0.4"  # the Euler's Disk toy: 3.81 cm rim, 400 g
# an SI state: rates in rad/s
SI_STATE = {"theta0": "1.0", "theta_dot0": "-4.8", "b0": "-5.35", "v0": "-32"}


def run(capsys, *argv):
    code = main(list(argv))
    out, err = capsys.readouterr()
    return code, out, err


def _argv(state):
    return [
        "--theta0", state["theta0"], "--theta-dot0", state["theta_dot0"],
        "--b0", state["b0"], "--v0", state["v0"],
    ]  # fmt: skip


def _hand():
    """sqrt(g/r) [1/s], sqrt(r/g) [s], r [m], M g [N], M g r [J], by hand at 40 digits."""
    with mpmath.workdps(40):
        r, g, m = mpmath.mpf(R), mpmath.mpf(G), mpmath.mpf(M)
        return {
            "rate": mpmath.sqrt(g / r),
            "time": mpmath.sqrt(r / g),
            "length": r,
            "force": m * g,
            "energy": m * g * r,
        }


def _dimensionless_state(f):
    with mpmath.workdps(40):
        out = dict(SI_STATE)
        for k in ("theta_dot0", "b0", "v0"):
            out[k] = mpmath.nstr(mpmath.mpf(SI_STATE[k]) / f["rate"], 35)
        return out


def _close(a, b, rel=1e-12):
    a, b = mpmath.mpf(a), mpmath.mpf(b)
    return abs(a - b) <= rel * max(abs(a), abs(b), mpmath.mpf("1e-300"))


def test_si_summary_equals_the_dimensionless_summary_converted_by_hand(capsys):
    f = _hand()
    si = ["--radius", R, "--g", G, "--mass", M]
    code, out, _ = run(capsys, "motion", *_argv(SI_STATE), *si, "--format", "json")
    assert code == 0
    s = _summary(out)
    code, out, _ = run(capsys, "motion", *_argv(_dimensionless_state(f)), "--format", "json")
    assert code == 0
    d = _summary(out)
    assert s["kind"] == d["kind"] == "nutation"
    scale = {
        "energy": f["energy"],
        "theta_min": 1,
        "theta_max": 1,
        "period": f["time"],
        "delta_phi": 1,
        "delta_psi": 1,
        "normal_force_min": f["force"],
        "friction_ratio_max": 1,
        "time_to_theta_min": f["time"],
        "time_to_theta_max": f["time"],
        "contact_displacement_x1": f["length"],
        "contact_displacement_x2": f["length"],
        # the rosette (issue 22): Δφ/T a rate, the centre and radius lengths, the drift a
        # velocity (0 off resonance)
        "mean_precession": 1 / f["time"],
        "rotation_number_phi": 1,
        "rotation_number_psi": 1,
        "rosette_centre_x1": f["length"],
        "rosette_centre_x2": f["length"],
        "rosette_radius": f["length"],
        "drift_velocity_x1": f["length"] / f["time"],
        "drift_velocity_x2": f["length"] / f["time"],
    }
    with mpmath.workdps(40):
        for key, factor in scale.items():
            assert _close(s[key], mpmath.mpf(d[key]) * factor), key
    units = s["meta"]["units"]
    assert units["system"] == "SI" and units["radius_m"] == R and units["mass_kg"] == M
    assert units["t"] == "s" and units["forces"] == "N" and units["energy"] == "J"


def test_si_time_series_equals_the_dimensionless_series_converted_by_hand(capsys):
    f = _hand()
    si = ["--radius", R, "--g", G, "--mass", M]
    t_si = ["0", "0.05", "0.3"]
    code, out, _ = run(capsys, "motion", *_argv(SI_STATE), *si, "--t", ",".join(t_si))
    assert code == 0
    s = list(csv.DictReader(io.StringIO(out)))
    with mpmath.workdps(40):
        t_dim = ",".join(mpmath.nstr(mpmath.mpf(t) / f["time"], 35) for t in t_si)
    code, out, _ = run(capsys, "motion", *_argv(_dimensionless_state(f)), "--t", t_dim)
    assert code == 0
    d = list(csv.DictReader(io.StringIO(out)))
    scale = {
        "theta": 1,
        "theta_dot": f["rate"],
        "phi": 1,
        "psi": 1,
        "x1": f["length"],
        "x2": f["length"],
        "normal_force": f["force"],
    }
    assert [row["t"] for row in s] == ["0.0", "0.05", "0.3"]
    with mpmath.workdps(40):
        for a, b in zip(s[1:], d[1:], strict=True):
            for key, factor in scale.items():
                assert _close(a[key], mpmath.mpf(b[key]) * factor, 1e-11), key


def test_without_mass_forces_stay_in_mg_and_energy_is_per_kilogram(capsys):
    f = _hand()
    code, out, _ = run(
        capsys, "motion", *_argv(SI_STATE), "--radius", R, "--g", G, "--format", "json"
    )
    assert code == 0
    s = _summary(out)
    code, out, _ = run(capsys, "motion", *_argv(_dimensionless_state(f)), "--format", "json")
    d = _summary(out)
    with mpmath.workdps(40):
        g, r = mpmath.mpf(G), mpmath.mpf(R)
        assert _close(s["energy"], mpmath.mpf(d["energy"]) * g * r)
        assert _close(s["normal_force_min"], d["normal_force_min"])
    assert s["meta"]["units"]["forces"].startswith("M g")


@pytest.mark.parametrize(
    "extra, option",
    [
        (["--mass", "1"], "--radius"),
        (["--g", G], "--radius"),
        (["--mass", M], "--radius"),
        (["--radius", "-1", "--g", G], "--radius"),
        (["--radius", R, "--g", G, "--g-over-r", "2"], "--g-over-r"),
    ],
)
def test_half_given_or_conflicting_si_options_exit_2_naming_the_option(capsys, extra, option):
    code, out, err = run(capsys, "motion", *_argv(SI_STATE), *extra)
    assert code == 2 and out == ""
    assert err.startswith(f"heundisk: error: {option} ") and err.count("\n") == 1


def _summary(out: str) -> dict:
    """The JSON summary with every printed digit (as text) and its ``meta``."""
    doc = json.loads(out, parse_float=Decimal)
    assert set(doc) == {"meta", "summary"}
    values = {k: str(v) if isinstance(v, Decimal) else v for k, v in doc["summary"].items()}
    return {**values, "meta": doc["meta"]}
