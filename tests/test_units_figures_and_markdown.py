"""Units on the figures and under the Markdown tables (issue 19: one way to give units).

- :func:`heundisk.plots.table_figure` and :func:`heundisk.plots.steady_figure` take ``units=``;
  ``plot steady`` takes ``--radius [--g]``. The reference of every SI curve is an independent
  computation: the same physical state solved in SI (``solve(..., units=)``), or the rate factor
  sqrt(g/r) written here by hand in mpmath.
- The Markdown outputs of ``table`` and ``motion`` end with a line naming each column's unit;
  CSV keeps its header alone (scripts read it).
"""

import mpmath
import numpy as np
import pytest

from heundisk import Disk, InitialState, solve
from heundisk.cli import main
from heundisk.errors import ParameterError
from heundisk.motion import Motion
from heundisk.units import Units

R, G = "0.05", "9.81"
SI = Units.si(R, G)
STATE = InitialState("1", "1", "-2")  # dimensionless
THETAS = ["pi/6", "pi/4", "pi/3", "pi/2"]
# float64 figures of 16-digit tables: a few ulps of each value, times 4 and more
RTOL = 1e-13


def _rate() -> float:
    with mpmath.workdps(30):
        return float(mpmath.sqrt(mpmath.mpf(G) / mpmath.mpf(R)))


def _si_state() -> InitialState:
    k = _rate()
    with mpmath.workdps(30):
        b0, v0 = (mpmath.nstr(mpmath.mpf(x) * mpmath.mpf(k), 25) for x in ("1", "-2"))
    return InitialState("1", b0, v0)


def _lines(fig):
    return [ln for ax in fig.axes for ln in ax.get_lines() if not ln.get_label().startswith("_")]


def test_a_dimensionless_state_drawn_in_si_is_the_state_solved_in_si():
    from heundisk.plots import table_figure

    dimless = solve(Disk.thin(), THETAS, solution=STATE, dps=16)
    si = solve(Disk.thin(), THETAS, solution=_si_state(), units=SI, dps=16)
    for y in ("b", "db_dtheta", "v0"):
        drawn = table_figure([("x", dimless)], y=y, units=SI, scale="none")
        ref = table_figure([("x", si)], y=y, scale="none")
        (a,), (b,) = _lines(drawn), _lines(ref)
        got, want = np.asarray(a.get_ydata()), np.asarray(b.get_ydata())
        err = float(np.max(np.abs(got - want) / np.abs(want)))
        assert err < RTOL, (y, err)
        assert drawn.axes[0].get_ylabel().endswith("(rad/s)"), drawn.axes[0].get_ylabel()
        assert ref.axes[0].get_ylabel() == drawn.axes[0].get_ylabel()


def test_the_factor_is_sqrt_g_over_r_and_back():
    from heundisk.plots import table_figure

    dimless = solve(Disk.thin(), THETAS, solution=STATE, dps=16)
    si = solve(Disk.thin(), THETAS, solution=_si_state(), units=SI, dps=16)
    (a,) = _lines(table_figure([("x", dimless)], units=SI, scale="none"))
    (b,) = _lines(table_figure([("x", si)], units=Units(), scale="none"))
    plain = np.array([float(v) for v in dimless.b])
    assert np.allclose(a.get_ydata(), plain * _rate(), rtol=RTOL, atol=0)
    assert np.allclose(b.get_ydata(), plain, rtol=RTOL, atol=0)


def test_a_basis_table_is_the_same_in_every_unit_system():
    from heundisk.plots import table_figure

    t = solve(Disk.thin(), THETAS, dps=16)
    a = table_figure([("b1", t)], units=SI)
    b = table_figure([("b1", t)])
    (la,), (lb,) = _lines(a), _lines(b)
    assert np.array_equal(la.get_ydata(), lb.get_ydata())
    assert a.axes[0].get_ylabel() == b.axes[0].get_ylabel()
    assert a.axes[0].get_ylabel().endswith("(per unit p, q)"), a.axes[0].get_ylabel()


def test_states_in_two_units_need_units_to_share_an_axis():
    from heundisk.plots import table_figure

    dimless = solve(Disk.thin(), THETAS, solution=STATE, dps=16)
    si = solve(Disk.thin(), THETAS, solution=_si_state(), units=SI, dps=16)
    with pytest.raises(ParameterError, match="the same units"):
        table_figure([("a", dimless), ("b", si)], scale="none")
    fig = table_figure([("a", dimless), ("b", si)], units=SI, scale="none")
    a, b = _lines(fig)
    err = float(np.max(np.abs(np.asarray(a.get_ydata()) / np.asarray(b.get_ydata()) - 1)))
    assert err < RTOL, err  # the same physical state: one curve on the other


def test_the_steady_figure_in_si_is_the_dimensionless_one_times_the_rate():
    from heundisk.plots import steady_figure
    from heundisk.steady import critical_spin

    k = _rate()
    one = steady_figure(Disk.euler_toy(), points=30, b_max=3.0)
    si = steady_figure(Disk.euler_toy(), points=30, b_max=3.0 * k, units=SI)
    assert si.axes[0].get_ylabel() == "precession rate b = dφ/dt (rad/s)"
    assert si.axes[0].get_ylim() == pytest.approx((-3.0 * k, 3.0 * k), rel=1e-15)
    la, lb = si.axes[0].get_lines(), one.axes[0].get_lines()
    assert len(la) == len(lb)
    for a, b in zip(la, lb, strict=True):
        ya, yb = np.asarray(a.get_ydata(), float), np.asarray(b.get_ydata(), float)
        assert np.array_equal(np.isnan(ya), np.isnan(yb))
        ok = ~np.isnan(yb)
        assert np.allclose(ya[ok], yb[ok] * k, rtol=RTOL, atol=1e-300), a.get_label()
    # the legend's critical rolling rate, in rad/s: the dimensionless one times sqrt(g/r)
    vc = float(critical_spin(Disk.euler_toy(), dps=16)) * k
    texts = [t.get_text() for t in si.legends[0].get_texts()]
    assert any(f"{vc:.4g} rad/s" in t for t in texts), texts


def test_the_steady_figure_refuses_a_bad_b_range():
    from heundisk.plots import steady_figure

    for bad in (0.0, -1.0, float("nan"), float("inf")):
        with pytest.raises(ParameterError, match="b_max"):
            steady_figure(Disk.thin(), points=20, b_max=bad)


def test_plot_steady_takes_the_radius(tmp_path, capsys):
    out = tmp_path / "s.svg"
    assert main(["plot", "steady", "--radius", R, "--points", "20", "--out", str(out)]) == 0
    assert "rad/s" in out.read_text()
    assert main(["plot", "steady", "--g", G, "--out", str(out)]) == 2
    assert "--radius" in capsys.readouterr().err


# ---- the units line under the Markdown tables


def _md(capsys, argv):
    assert main(argv) == 0
    return capsys.readouterr().out


def test_table_markdown_names_the_units(capsys):
    base = ["table", "--disk", "thin", "--theta", "pi/4", "--dps", "8", "--format"]
    state = ["--theta0", "1", "--b0", "1", "--v0", "-2"]
    si = _md(capsys, [*base, "markdown", *state, "--radius", R, "--errors"])
    assert si.endswith(
        "\nUnits: theta in rad; b, db_dtheta, v0, b_err, db_dtheta_err, v0_err in rad/s.\n"
    ), si
    plain = _md(capsys, [*base, "markdown", *state])
    assert plain.endswith("Units: theta in rad; b, db_dtheta, v0 in sqrt(g/r).\n"), plain
    basis = _md(capsys, [*base, "markdown", "--radius", R])
    assert "basis solution dimensionless in every unit system" in basis, basis
    assert "p and q in rad/s" in basis, basis
    csv = _md(capsys, [*base, "csv", *state, "--radius", R])
    assert "Units" not in csv and csv.splitlines()[0] == "theta,b,db_dtheta,v0", csv


def test_motion_markdown_names_the_units(capsys):
    argv = [
        "motion", "--disk", "thin", "--theta0", "1", "--b0", "1", "--v0", "-2",
        "--theta-dot0", "0", "--dps", "8",
    ]  # fmt: skip
    si = _md(capsys, [*argv, "--radius", R, "--mass", "0.1"])
    lines = si.splitlines()
    assert lines[0] == "| quantity | value | unit |", lines[0]
    unit = {ln.split(" | ")[0].lstrip("| "): ln.rstrip(" |").split(" | ")[-1] for ln in lines[2:]}
    want = {
        "energy": "J", "period": "s", "time_to_theta_min": "s", "normal_force_min": "N",
        "theta_min": "rad", "delta_psi": "rad", "contact_displacement_x1": "m",
        "rosette_radius": "m", "drift_velocity_x2": "m/s", "mean_precession": "rad/s",
        "friction_ratio_max": "1", "rotation_number_psi": "1",
    }  # fmt: skip
    assert {k: unit[k] for k in want} == want, unit
    assert lines[2 + list(unit).index("kind")].endswith("|  |"), lines  # a word: no unit
    # dimensionless, the column reads Motion.unit (no summary needed to ask it); the CSV keeps
    # its two columns (tests/test_json_schema.py reads them)
    plain = Motion(Disk.thin(), InitialState(1, 1, -2, theta_dot0=0), dps=8)
    got = [plain.unit(k) for k in ("energy", "period", "contact_displacement_x2")]
    assert got == ["M g r", "sqrt(r/g)", "r"], got
    series = _md(capsys, [*argv, "--t", "0,0.5", "--format", "markdown", "--radius", R])
    assert series.endswith(
        "Units: t in s; theta, phi, psi in rad; theta_dot, phi_dot, psi_dot in rad/s; x1, x2 "
        "in m; normal_force in M g.\n"
    ), series


def test_the_parts_of_a_complex_output_have_its_unit():
    mo = Motion(Disk.thin(), InitialState(1, 1, -2, theta_dot0=0), units=SI, dps=10)
    assert mo.unit("contact_displacement_x1") == mo.unit("contact_displacement") == "m"
    assert mo.unit("rosette_centre_x2") == "m"
    assert mo.unit("drift_velocity_x1") == "m/s"
    assert mo.unit("delta_psi") == "rad" and mo.unit("rotation_number_psi") == "1"


def test_steady_markdown_names_the_units(capsys):
    base = ["steady", "--disk", "euler-toy", "--theta", "1.2", "--dps", "6", "--format", "markdown"]
    si = _md(capsys, [*base, "--v0", "-40", "--radius", R]).splitlines()[-1]
    assert si == (
        "Units: theta in rad; b, v0, spin in rad/s; omega2 in 1/s^2; contact_radius, cm_radius "
        "in m."
    ), si
    plain = _md(capsys, [*base, "--v0", "-3"]).splitlines()[-1]
    assert plain == (
        "Units: theta in rad; b, v0, spin in sqrt(g/r); omega2 in g/r; contact_radius, "
        "cm_radius in r."
    ), plain
    critical = _md(capsys, ["steady", "--disk", "thin", "--critical", "--format", "markdown"])
    assert critical.splitlines()[-1] == "Units: theta in rad; v0_critical in sqrt(g/r).", critical
