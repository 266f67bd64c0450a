"""`heundisk plot motion`: reproducible bytes, TrueType fonts in PDF, pyplot left alone."""

import matplotlib
import pytest

from heundisk.cli import main

FAST = ["--points", "60", "--periods", "1"]


@pytest.mark.parametrize("ext", ["png", pytest.param("pdf", marks=pytest.mark.slow)])
def test_motion_figure_is_byte_identical_between_runs_and_leaves_the_backend(tmp_path, ext, capsys):
    before = matplotlib.get_backend()
    a, b = tmp_path / f"a.{ext}", tmp_path / f"b.{ext}"
    assert main(["plot", "motion", "--out", str(a), *FAST]) == 0
    assert main(["plot", "motion", "--out", str(b), *FAST]) == 0
    assert a.read_bytes() == b.read_bytes()
    assert "wrote" in capsys.readouterr().err
    assert matplotlib.get_backend() == before


def test_pdf_embeds_truetype_fonts(tmp_path):
    out = tmp_path / "m.pdf"
    assert main(["plot", "motion", "--out", str(out), *FAST]) == 0
    data = out.read_bytes()
    assert b"/FontFile2" in data and b"/Type3" not in data


@pytest.mark.slow
def test_plot_motion_takes_a_state_and_warns_when_it_lifts(tmp_path, capsys):
    out = tmp_path / "m.png"
    code = main(
        [
            "plot",
            "motion",
            "--out",
            str(out),
            "--theta0",
            "0.8",
            "--theta-dot0",
            "0",
            "--b0",
            "3",
            "--v0",
            "-1",
            *FAST,
        ]
    )
    assert code == 0 and out.exists()
    assert "heundisk: warning: the normal force becomes negative" in capsys.readouterr().err


def _state(theta0, theta_dot0, b0, v0):
    """The initial state of a motion, in the API of the day (InitialState with theta_dot0=, or
    the former MotionState(θ0, θ̇0, b0, v0))."""
    from heundisk import InitialState

    try:
        return InitialState(theta0, b0, v0, theta_dot0=theta_dot0)
    except TypeError:
        from heundisk.motion import MotionState

        return MotionState(theta0, theta_dot0, b0, v0)


def _si_motion(disk, state, units):
    """The Motion of `state` given in SI: ``units=`` where Motion takes it, else g/r in s^-2."""
    import inspect

    from heundisk.motion import Motion

    if "units" in inspect.signature(Motion).parameters:
        return Motion(disk, state, units=units)
    return Motion(disk, state, g_over_r=units.g / units.radius)


def _panel(fig, letter):
    (ax,) = (a for a in fig.axes if a.get_label() == f"({letter})")
    return ax


@pytest.fixture(scope="module")
def toy_motion():
    from heundisk import Disk
    from heundisk.motion import Motion

    motion = Motion(Disk.euler_toy(), _state("1.0", 0, 1, -2))
    motion.summary()  # the quadratures (a few seconds on a loaded machine), once for the module
    return motion


@pytest.mark.slow
def test_the_rolling_rate_panel_is_the_derivative_of_psi(toy_motion):
    # panel (c) against an independent route: the slope of ψ(t), which the figure does not draw
    import numpy as np

    from heundisk.plots import motion_figure

    fig = motion_figure(toy_motion, periods=1, points=100)
    t, psi_dot = (np.asarray(v, dtype=float) for v in _panel(fig, "c").get_lines()[0].get_data())
    psi = np.array([float(x) for x in toy_motion.at([repr(float(x)) for x in t]).columns["psi"]])
    slope = np.gradient(psi, t)
    # central differences, h = T/99 ≈ 0.03: error h²/6 |d³ψ/dt³| with |d³ψ/dt³| ≲ 0.3 (4π/T)²
    # ≈ 6 (ψ̇ swings by 0.55 at twice the nutation frequency): ≲ 1e-3; bound with a 4x margin
    err = np.max(np.abs(slope[1:-1] - psi_dot[1:-1]))
    assert err < 4e-3, err
    assert "rolling rate" in _panel(fig, "c").get_ylabel()
    assert "precession rate" in _panel(fig, "b").get_ylabel()


def test_period_and_theta_range_are_written_on_the_figure(toy_motion):
    from heundisk.plots import motion_figure

    s = toy_motion.summary()
    fig = motion_figure(toy_motion, periods=1, points=20)
    title = fig.get_suptitle()
    assert f"nutation period T = {float(s.period):.6g} √(r/g)" in title
    assert f"θ in [{float(s.theta_min):.6g}, {float(s.theta_max):.6g}] rad" in title
    ys = sorted(line.get_ydata()[0] for line in _panel(fig, "a").get_lines()[1:])
    assert ys == [float(s.theta_min), float(s.theta_max)]  # the turning points drawn
    # the fast sibling of the derivative test: (b) and (c) are the series' phi_dot, psi_dot
    t, psi_dot = _panel(fig, "c").get_lines()[0].get_data()
    cols = toy_motion.at([repr(float(x)) for x in t]).columns
    assert list(psi_dot) == [float(x) for x in cols["psi_dot"]]
    assert list(_panel(fig, "b").get_lines()[0].get_ydata()) == [float(x) for x in cols["phi_dot"]]


@pytest.mark.slow
def test_si_figure_is_the_dimensionless_one_times_its_units(toy_motion):
    # factors written here by hand: t·√(r/g), rates·√(g/r), x·r, N·M g
    import math

    import numpy as np

    from heundisk.plots import motion_figure
    from heundisk.units import Units

    r, g, M = 0.0381, 9.81, 0.4
    w = math.sqrt(g / r)
    st = toy_motion.state
    si_state = _state(
        st.theta0, repr(float(st.theta_dot0) * w), repr(float(st.b0) * w), repr(float(st.v0) * w)
    )
    units = Units.si(radius="0.0381", g="9.81", mass="0.4")
    si = _si_motion(toy_motion.disk, si_state, units)
    a = motion_figure(toy_motion, periods=1, points=25)
    b = motion_figure(si, periods=1, points=25, units=units)
    scale = {"a": (1 / w, 1), "b": (1 / w, w), "c": (1 / w, w), "d": (r, r), "e": (1 / w, M * g)}
    for letter, (fx, fy) in scale.items():
        (x0, y0), (x1, y1) = (
            (np.asarray(v, dtype=float) for v in _panel(f, letter).get_lines()[0].get_data())
            for f in (a, b)
        )
        assert np.allclose(x1, x0 * fx, rtol=1e-9, atol=1e-12), letter
        assert np.allclose(y1, y0 * fy, rtol=1e-9, atol=1e-12), letter
    assert _panel(b, "e").get_ylabel() == "normal force N (N)"
    assert _panel(b, "c").get_xlabel() == "time t (s)" and "(rad/s)" in _panel(b, "c").get_ylabel()
    assert " s;" in b.get_suptitle()


def test_si_axes(toy_motion):
    # the fast sibling of the SI figure test: the units on the axes (the factors: the slow test)
    from heundisk.plots import _motion_units
    from heundisk.units import Units

    for mass, force in (("0.4", "N"), (None, "M g")):
        units = Units.si(radius="0.0381", g="9.81", mass=mass)
        si = _si_motion(toy_motion.disk, _state("1.0", 0, 16, -32), units)
        kinds = _motion_units(si, units)[0]
        assert kinds == {"time": "s", "rate": "rad/s", "length": "m", "force": force}
    assert _motion_units(toy_motion, None)[0] == {
        "time": "√(r/g)",
        "rate": "√(g/r)",
        "length": "r",
        "force": "M g",
    }


def test_si_units_must_be_those_of_the_motion(toy_motion):
    from heundisk.errors import ParameterError
    from heundisk.plots import motion_figure
    from heundisk.units import Units

    with pytest.raises(ParameterError, match="units must satisfy the units of the motion"):
        motion_figure(toy_motion, units=Units.si(radius="0.0381", g="9.81"), points=10)
