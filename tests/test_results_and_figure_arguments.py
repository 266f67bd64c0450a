"""Results and figure arguments a new user hits (issue 19, found by an independent review).

- every result follows the protocol: ``heundisk.integrals`` gives a one-row record (``len``,
  ``to_numpy``, ``to_pandas``), and its SI values are the dimensionless ones times their units,
  the factors computed here by hand in mpmath (not through :class:`heundisk.units.Units`);
- bad figure arguments from Python (``size``, ``dpi``, ``units``, ``curves``) are one
  ParameterError naming the parameter, never a matplotlib or attribute traceback;
- ``--ylim`` and ``--size`` echo the whole value given.
"""

from __future__ import annotations

import mpmath
import pytest

from heundisk import Disk, InitialState, ParameterError, Units, integrals, solve
from heundisk.cli.plot import parse_size, parse_ylim

TOY = Disk.euler_toy()
STATE = InitialState(theta0="1", b0="-1/3", v0="-2", theta_dot0="1/2")  # √(g/r) units


def _si_state(w: mpmath.mpf) -> InitialState:
    """STATE with its rates times w (rad/s), as 40-digit decimal strings."""
    with mpmath.workdps(40):
        return InitialState(
            theta0="1",
            b0=mpmath.nstr(-w / 3, 40),
            v0=mpmath.nstr(-2 * w, 40),
            theta_dot0=mpmath.nstr(w / 2, 40),
        )


def test_integrals_follow_the_result_protocol():
    pd = pytest.importorskip("pandas")
    I = integrals(TOY, STATE, dps=20)
    assert len(I) == 1 and I.column_names == ("energy", "p", "q")
    a = I.to_numpy()
    assert a.shape == (1, 3) and a.dtype.kind == "f"
    assert a[0, 0] == float(mpmath.nstr(I.energy, 20))  # the double of the printed digits
    df = I.to_pandas()
    assert isinstance(df, pd.DataFrame) and list(df.columns) == ["energy", "p", "q"]
    assert df.attrs["guarantee"] == "proven" and df.attrs["units"]["energy"] == "M g r"
    assert "balls" not in repr(I) and "dps=20" in repr(I)
    with pytest.raises(ParameterError, match=r"column"):
        I.unit("theta")


def test_integrals_in_si_are_the_dimensionless_ones_times_their_units():
    # r = 0.0381 m, g = 9.80665 m/s², M = 0.2 kg: rates × √(g/r), energy × M g r (by hand)
    with mpmath.workdps(40):
        r, g, M = mpmath.mpf("0.0381"), mpmath.mpf("9.80665"), mpmath.mpf("0.2")
        w = mpmath.sqrt(g / r)
    si = Units.si(radius="0.0381", mass="0.2")
    I = integrals(TOY, STATE, dps=25)
    Is = integrals(TOY, _si_state(w), units=si, dps=25)
    assert (Is.unit("energy"), Is.unit("p"), Is.unit("q")) == ("J", "rad/s", "rad/s")
    with mpmath.workdps(40):
        # each side correct to 25 digits; the inputs carry 40
        for got, want in ((Is.energy, I.energy * M * g * r), (Is.p, I.p * w), (Is.q, I.q * w)):
            rel = abs(got / want - 1)
            assert rel < mpmath.mpf(10) ** -23, f"SI vs dimensionless: relative {rel}"
    assert Is.to_pandas().attrs["units"] == {"energy": "J", "p": "rad/s", "q": "rad/s"}


def _table():
    return solve(Disk.thin(), ["0.5", "1"], dps=10)


@pytest.mark.parametrize("size", [(0, 1), (3, -2), "ab", (float("nan"), 3), (3,), (100, 3)])
def test_figure_size_is_a_parameter_error(size):
    from heundisk.plots import steady_figure, table_figure

    with pytest.raises(ParameterError, match=r"^size must satisfy"):
        table_figure([("b1", _table())], size=size)
    with pytest.raises(ParameterError, match=r"^size must satisfy"):
        steady_figure(Disk.thin(), points=10, size=size)


def test_motion_and_bifurcation_figures_check_size_and_units_first():
    from heundisk.motion import Motion
    from heundisk.plots import bifurcation_figure, motion_figure

    mo = Motion(TOY, STATE, dps=10)
    with pytest.raises(ParameterError, match=r"^units must satisfy a heundisk.units.Units"):
        motion_figure(mo, units="si", points=10)
    with pytest.raises(ParameterError, match=r"^size must satisfy"):
        motion_figure(mo, size=(0, 0), points=10)
    with pytest.raises(ParameterError, match=r"^size must satisfy"):
        bifurcation_figure(Disk.thin(), points=2, size=(1, 0))


@pytest.mark.parametrize("dpi", [0, -5, 1e9, "x", float("inf"), True])
def test_save_figure_dpi_is_a_parameter_error(dpi, tmp_path):
    from heundisk.plots import save_figure, table_figure

    fig = table_figure([("b1", _table())])
    with pytest.raises(ParameterError, match=r"^dpi must satisfy a number in \[20, 2400\]"):
        save_figure(fig, tmp_path / "a.png", dpi=dpi)
    assert not (tmp_path / "a.png").exists()


def test_table_figure_names_its_python_parameters():
    from heundisk.plots import table_figure

    with pytest.raises(ParameterError, match=r"^y must satisfy"):
        table_figure([("b1", _table())], y="theta_dot")
    with pytest.raises(ParameterError, match=r"^scale must satisfy"):
        table_figure([("b1", _table())], scale="log")
    for bad in ([("b1", [1.0, 2.0])], [_table()], [("b1", _table(), "x")], [(1, _table())]):
        with pytest.raises(ParameterError, match=r"^curves must satisfy"):
            table_figure(bad)


def test_cli_ylim_and_size_echo_the_whole_value():
    with pytest.raises(ParameterError, match=r"got 0,nan$"):
        parse_ylim("0,nan")
    with pytest.raises(ParameterError, match=r"got a:1,x$"):
        parse_ylim("a:1,x")
    with pytest.raises(ParameterError, match=r"got 3,inf$"):
        parse_size("3,inf")


def test_bifurcation_data_follows_the_result_protocol():
    pytest.importorskip("pandas")
    from heundisk.integrability.bifurcation import COLUMNS, bifurcation

    d = bifurcation(Disk.thin(), points=2, tilts=("pi/4",), dps=10)
    assert len(d) == len(d.rows) > 0 and d.column_names == COLUMNS
    a = d.to_numpy()  # every column but the text column family
    assert a.shape == (len(d), len(COLUMNS) - 1) and a.dtype.kind == "f"
    df = d.to_pandas()
    assert list(df.columns) == list(COLUMNS) and df["energy"].dtype.kind == "f"
    assert df.attrs["guarantee"] == "proven" and df.attrs["tilts"] == ["pi/4"]
    # the thin disk at rest upright (straight family, v0 = 0): its centre of mass at height r,
    # E = M g r, i.e. 1 (closed form); p = q = 0
    (rest,) = [row for row in d if row.family == "straight" and float(row.v0) == 0]
    assert (float(rest.energy), float(rest.p), float(rest.q)) == (1.0, 0.0, 0.0)
    (row,) = df[(df["family"] == "straight") & (df["v0"] == 0)].to_dict("records")
    assert row["energy"] == 1.0 and row["stable"] == rest.stable
    assert "'" not in repr(d).splitlines()[1]  # the cells shown as printed, not as str reprs


def test_integrals_markdown_names_its_units(capsys):
    from heundisk.cli import main

    state = ["--theta0", "1", "--theta-dot0", "0.5", "--b0", "-1/3", "--v0", "-2", "--dps", "8"]
    assert main(["integrals", *state, "--format", "markdown"]) == 0
    assert capsys.readouterr().out.endswith("\nUnits: energy in M g r; p, q in sqrt(g/r).\n")
    si = ["--radius", "0.0381", "--mass", "0.2"]
    assert main(["integrals", *state, *si, "--format", "markdown"]) == 0
    assert capsys.readouterr().out.endswith("\nUnits: energy in J; p, q in rad/s.\n")
    assert main(["integrals", *state, *si]) == 0  # the CSV keeps its header alone
    assert "Units" not in capsys.readouterr().out
