"""Figures: reproducible bytes in every format, TrueType fonts, pyplot and the backend untouched."""

import subprocess
import sys

import pytest

from heundisk.cli import main

FAST = ["--points", "40", "--dps", "12"]


@pytest.fixture(scope="module")
def two_builds():
    """The planar figure built twice, independently (small settings: the panels are the same)."""
    from heundisk.plots import planar_figure

    return [planar_figure(points=40, digits_dps=10, digits_points=4) for _ in range(2)]


@pytest.mark.parametrize("ext", ["png", "pdf", "svg"])
def test_planar_figure_is_byte_identical_between_builds(tmp_path, two_builds, ext):
    from heundisk.plots import save_figure

    a, b = tmp_path / f"a.{ext}", tmp_path / f"b.{ext}"
    save_figure(two_builds[0], a)
    save_figure(two_builds[1], b)
    assert a.read_bytes() == b.read_bytes()
    assert len(a.read_bytes()) > 10_000


def test_pdf_fonts_are_truetype_not_type3(tmp_path, two_builds):
    from heundisk.plots import save_figure

    out = tmp_path / "planar.pdf"
    save_figure(two_builds[0], out)
    pdf = out.read_bytes()
    assert b"/Type3" not in pdf
    assert b"/TrueType" in pdf or b"/CIDFontType2" in pdf


def test_a_plot_imports_no_pyplot_and_leaves_the_backend_alone(tmp_path):
    # one fresh process (each costs an import of everything and a planar figure): the library
    # figures do not import pyplot, and the backend the user chose (here "pdf") survives them
    code = f"""
import sys, matplotlib
matplotlib.use("pdf")
from heundisk.plots import planar_figure, save_figure, table_figure
from heundisk import Disk, solve
fig = planar_figure(points=20, digits_dps=8, digits_points=2)
print('matplotlib.pyplot' in sys.modules)
save_figure(fig, {str(tmp_path / "p.png")!r})
save_figure(table_figure([("thin", solve(Disk.thin(), ["0.5", "1"]))]), {str(tmp_path / "t.svg")!r})
import matplotlib.pyplot as plt
print(matplotlib.get_backend(), plt.get_backend())
"""
    proc = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True)
    assert proc.returncode == 0, proc.stderr
    assert proc.stdout.split() == ["False", "pdf", "pdf"], proc.stdout + proc.stderr


def test_planar_panels_have_letters_units_and_the_tolerance_line(two_builds):
    from heundisk.plots import PALETTE

    axes = two_builds[0].axes[:4]
    assert [t.get_text() for ax in axes for t in ax.texts if t.get_text().startswith("(")] == [
        "(a)",
        "(b)",
        "(c)",
        "(d)",
    ]
    assert all(ax.get_xlabel() == "tilt θ (rad)" for ax in axes)
    assert axes[3].get_yscale() == "log"
    labels = [t.get_text() for t in axes[3].get_legend().get_texts()]
    assert "requested tolerance $10^{-10}$" in labels
    assert all(line.get_color() in PALETTE for ax in axes for line in ax.get_lines()[:2])


def test_planar_closed_form_markers_sit_on_the_curves(two_builds):
    # panels (a), (b): the Gegenbauer closed form (markers) against the Frobenius float64 path
    import numpy as np

    from heundisk import Disk
    from heundisk.frobenius import evaluate_float64

    bodies = [Disk.thin(), Disk.hoop(), Disk("1/8", "1/4", 0), Disk("3/8", "3/4", 0)]
    a, b = two_builds[0].axes[:2]
    for k, disk in enumerate(bodies):
        x, y = a.get_lines()[2 * k + 1].get_data()
        assert np.allclose(evaluate_float64(disk, x, 1.0, 0.0)[0], y, rtol=1e-13, atol=0)
        x, y = b.get_lines()[2 * k + 1].get_data()
        b2 = np.sin(x) ** 2 * evaluate_float64(disk, x, 0.0, 1.0)[0]
        assert np.allclose(b2, y, rtol=1e-12, atol=1e-12)


def test_plot_table_several_disks_and_solutions(tmp_path, capsys):
    out = tmp_path / "v0.pdf"
    args = ["plot", "table", "--disk", "thin,hoop", "--solution", "regular,log", "--y", "v0"]
    assert main([*args, "--theta", "0.2:pi/2:12", "--out", str(out)]) == 0
    assert out.read_bytes().startswith(b"%PDF")
    again = tmp_path / "again.pdf"
    assert main([*args, "--theta", "0.2:pi/2:12", "--out", str(again)]) == 0
    assert out.read_bytes() == again.read_bytes()


def test_plot_table_labels_rates_in_si(tmp_path):
    from heundisk import Disk, solve
    from heundisk.plots import table_figure

    t = solve(Disk.thin(), ["0.5", "1"], dps=16)
    assert table_figure([("x", t)], y="b", unit="rad/s").axes[0].get_ylabel() == (
        "precession rate b = dφ/dt (rad/s)"
    )


@pytest.mark.parametrize(
    ("args", "fragment"),
    [
        (["--solution", "both"], "--solution must satisfy regular, log or regular,log"),
        (["--out", "t.gif"], "--out must satisfy a file name ending in .png, .pdf or .svg"),
        (["--g", "9.8"], "--radius must satisfy given with --g"),
        (["--disk", "penny"], "disk must satisfy one of"),
    ],
)
def test_plot_table_bad_options(tmp_path, args, fragment):
    proc = subprocess.run(
        [sys.executable, "-m", "heundisk", "plot", "table", *args],
        capture_output=True,
        text=True,
        cwd=tmp_path,
    )
    assert proc.returncode == 2
    lines = proc.stderr.strip().splitlines()
    assert len(lines) == 1 and fragment in lines[0], proc.stderr
    assert list(tmp_path.iterdir()) == []
