"""Figures a reader can read: every curve visible, units on the axes, the options of every plot.

"Visible" is measured on the figure's own data: a curve whose vertical extent is a small
fraction of its panel's y span is drawn as a flat line. The old `plot table` default (a linear
axis from θ = π/120, where b2 ~ 4/θ² reaches 6000) fails that check, and is kept here as the
case the check must catch.
"""

import math
import struct

import numpy as np
import pytest

from heundisk import Disk, InitialState, solve
from heundisk.cli import main
from heundisk.plots import table_figure

VISIBLE = 0.05  # a curve spans at least 5% of its panel's y range


def _curves(fig):
    """(panel label, line) of every data line (the zero line and markers excluded)."""
    out = []
    for ax in fig.axes:
        for line in ax.get_lines():
            if not str(line.get_label()).startswith("_"):
                out.append((ax, line))
    return out


def _flattest(fig):
    """The smallest vertical extent of a curve, as a fraction of its panel's y span."""
    worst = math.inf
    for ax, line in _curves(fig):
        y = np.asarray(line.get_ydata(), dtype=float)
        lo, hi = ax.get_ylim()
        worst = min(worst, (y.max() - y.min()) / (hi - lo))
    return worst


def _readme_curves(grid):
    curves = []
    for disk in (Disk.thin(), Disk.hoop(), Disk.euler_toy()):
        for solution, name in (("regular", "b₁"), ("log", "b₂")):
            curves.append((f"{disk.name}, {name}", solve(disk, grid, solution=solution, dps=16)))
    return curves


@pytest.fixture(scope="module")
def near_zero():
    # a coarse grid starting where the old default did (π/120): the b2 spike is there
    return _readme_curves(["pi/120", *[f"{k}*pi/16" for k in range(1, 9)]])


@pytest.mark.parametrize("y", ["b", "v0", "db_dtheta"])
def test_every_curve_is_visible_by_default(near_zero, y):
    fig = table_figure(near_zero, y=y)
    assert len(_curves(fig)) == 6
    assert _flattest(fig) > VISIBLE, _flattest(fig)


def test_the_linear_axis_flattens_the_regular_curves(near_zero):
    # the check above can fail: the old default (linear, unscaled) is caught by it
    fig = table_figure(near_zero, y="v0", scale="none")
    assert _flattest(fig) < 1e-2, _flattest(fig)


def test_scaled_curves_are_sin_squared_times_the_table(near_zero):
    fig = table_figure(near_zero, y="v0")
    a, b = (ax for ax in fig.axes if ax.get_label() in ("(a)", "(b)"))
    assert a.get_ylabel() == "rolling rate v0 = dψ/dt (per unit p, q)"
    assert b.get_ylabel() == "sin²θ · v0 (per unit p, q)"
    (label, table), line = near_zero[1], b.get_lines()[0]
    assert line.get_label() == label == "thin, b₂"
    x = np.array([float(t) for t in table.theta])
    want = np.sin(x) ** 2 * np.array([float(v) for v in table.v0])
    assert np.allclose(line.get_ydata(), want, rtol=1e-15, atol=0)
    # db/dθ of b2 grows as θ⁻³: scaled by sin³θ
    fig = table_figure(near_zero, y="db_dtheta")
    assert fig.axes[1].get_ylabel() == "sin³θ · db/dθ (per unit p, q)"


def test_symlog_and_a_state_in_si():
    t = solve(
        Disk.thin(), ["0.1", "0.5", "1", "pi/2"], solution=InitialState("1.2", "1", "-2"), dps=16
    )
    fig = table_figure([("thin", t)], y="v0", unit="rad/s", scale="symlog")
    (ax,) = (a for a in fig.axes if a.get_label() == "(a)")
    assert ax.get_yscale() == "symlog" and ax.get_ylabel() == "rolling rate v0 = dψ/dt (rad/s)"
    fig = table_figure([("thin", t)], y="v0", unit="rad/s")
    assert fig.axes[0].get_ylabel() == "sin²θ · v0 (rad/s)"


def _png_size(path):
    head = path.read_bytes()[:24]
    assert head[:8] == b"\x89PNG\r\n\x1a\n"
    return struct.unpack(">II", head[16:24])


def test_size_dpi_and_ylim_of_plot_table(tmp_path, capsys):
    out = tmp_path / "t.png"
    args = ["plot", "table", "--disk", "thin", "--theta", "0.3,1", "--out", str(out)]
    assert main([*args, "--size", "4,3", "--dpi", "50", "--ylim", "-1,7"]) == 0
    assert _png_size(out) == (200, 150)
    t = solve(Disk.thin(), ["0.3", "1"], dps=16)
    assert tuple(table_figure([("b₁", t)]).get_size_inches()) == (5.0, 3.6)  # the default


def test_ylim_sets_the_named_panel():
    from heundisk.plots import apply_ylim

    t = solve(Disk.thin(), ["0.3", "1"], dps=16)
    t2 = solve(Disk.thin(), ["0.3", "1"], solution="log", dps=16)
    fig = table_figure([("b₁", t), ("b₂", t2)])
    apply_ylim(fig, [("b", -3.0, 5.0)])
    a, b = (ax for ax in fig.axes if ax.get_label() in ("(a)", "(b)"))
    assert tuple(map(float, b.get_ylim())) == (-3.0, 5.0)
    assert tuple(map(float, a.get_ylim())) != (-3.0, 5.0)


@pytest.mark.parametrize(
    ("kind", "args", "fragment"),
    [
        ("table", ["--ylim", "5,1"], "--ylim must satisfy [PANEL:]LOW,HIGH with LOW < HIGH"),
        ("table", ["--ylim", "z:0,1"], "--ylim must satisfy a panel among a, b"),
        ("table", ["--ylim", "0,nan"], "--ylim must satisfy"),
        ("steady", ["--dpi", "5"], "--dpi must satisfy an integer in [20, 2400]"),
        ("motion", ["--size", "0,3"], "--size must satisfy WIDTH,HEIGHT in inches"),
        ("bifurcation", ["--ylim", "c:0,1"], "--ylim must satisfy a panel among a, b"),
        ("planar", ["--size", "7"], "--size must satisfy WIDTH,HEIGHT"),
    ],
)
def test_bad_figure_options_are_one_line_exit_2(
    tmp_path, monkeypatch, capsys, kind, args, fragment
):
    monkeypatch.chdir(tmp_path)
    assert main(["plot", kind, *args]) == 2
    lines = capsys.readouterr().err.strip().splitlines()
    assert len(lines) == 1 and fragment in lines[0], lines
    assert list(tmp_path.iterdir()) == []  # refused before any work or file


def test_every_plot_kind_has_the_figure_options():
    from heundisk.cli import build_parser

    parser = build_parser()
    for kind in ("planar", "table", "motion", "steady", "bifurcation"):
        ns = parser.parse_args(["plot", kind, "--dpi", "72", "--size", "3,2", "--ylim=-1,1"])
        assert (ns.dpi, ns.size, ns.ylim) == (72, "3,2", ["-1,1"])


def test_steady_figure_legend_has_the_dotted_psi_and_the_title_is_above():
    from heundisk.plots import steady_figure

    fig = steady_figure(Disk.thin(), points=20)
    ax = fig.axes[0]
    (legend,) = fig.legends  # below the axes: the regions fill the plot
    texts = [t.get_text() for t in legend.get_texts()]
    assert any(r"$|\dot\psi|$" in t for t in texts), texts
    assert ax.get_legend() is None
    assert ax.get_title() == "" and "steady rolling of thin" in fig.get_suptitle()


@pytest.mark.slow
def test_the_readme_plot_table_example_shows_every_curve(tmp_path, monkeypatch):
    # the command the README shows, at its defaults; the figure is caught on its way to the file
    import re
    import shlex
    from pathlib import Path

    import heundisk.plots

    readme = (Path(__file__).resolve().parent.parent / "README.md").read_text()
    (command,) = re.findall(r"`(heundisk plot table [^`]*)`", readme.replace("\n", " "))
    argv = shlex.split(command)[1:]
    argv[argv.index("--out") + 1] = str(tmp_path / Path(argv[argv.index("--out") + 1]).name)
    seen = []
    save = heundisk.plots.save_figure
    monkeypatch.setattr(
        heundisk.plots, "save_figure", lambda fig, *a, **k: (seen.append(fig), save(fig, *a, **k))
    )
    assert main(argv) == 0
    (fig,) = seen
    assert len(_curves(fig)) == 6 and _flattest(fig) > VISIBLE, _flattest(fig)
