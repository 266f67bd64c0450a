"""Figures: reproducible bytes in every format, TrueType fonts, pyplot and the backend untouched."""

import subprocess
import sys

import pytest
from _cli import in_a_process, run_cli

from heundisk.cli import main

FAST = ["--points", "40", "--dps", "12"]


@pytest.fixture(scope="module")
def two_builds():
    """The planar figure built twice, independently (small settings: the panels are the same)."""
    from heundisk.plots import planar_figure

    return [planar_figure(points=40, digits_dps=10, digits_points=4) for _ in range(2)]


# png: slow; by default test_plot_planar compares a fresh build with the committed docs/planar.png
@pytest.mark.parametrize("ext", [pytest.param("png", marks=pytest.mark.slow), "pdf", "svg"])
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


@pytest.mark.slow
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


# What a library figure must not do, and what the process above would show: import pyplot (or
# call what imports it: matplotlib.get_backend), or choose a backend.
_PYPLOT = ("matplotlib.pyplot", "pylab", "matplotlib.pylab")
_BACKEND_CALLS = {"use", "switch_backend", "get_backend"}


# every construct looked for below spells one of these (a file without them has none)
_WORDS = (
    "pyplot",
    "pylab",
    "get_backend",
    "switch_backend",
    "matplotlib.use",
    "mpl.use",
    "plt.use",
)


def _pyplot_uses(path):
    import ast

    text = path.read_text()
    if not any(w in text for w in _WORDS):
        return []
    tree = ast.parse(text, str(path))
    found = []
    for node in ast.walk(tree):
        if isinstance(node, ast.Import):
            found += [a.name for a in node.names if a.name in _PYPLOT]
        elif isinstance(node, ast.ImportFrom) and node.module:
            names = {f"{node.module}.{a.name}" for a in node.names} | {node.module}
            found += sorted(names & set(_PYPLOT))
        elif isinstance(node, ast.Attribute) and node.attr in _BACKEND_CALLS:
            if isinstance(node.value, ast.Name) and node.value.id in ("matplotlib", "mpl", "plt"):
                found.append(f"{node.value.id}.{node.attr}")
        elif isinstance(node, ast.Constant) and node.value in _PYPLOT:
            found.append(node.value)  # importlib.import_module("matplotlib.pyplot")
    return found


def test_no_module_of_the_library_imports_pyplot_or_sets_the_backend(tmp_path):
    # the fast sibling of the subprocess test above (slow: a fresh interpreter and a planar figure)
    from pathlib import Path

    root = Path(__file__).resolve().parent.parent / "heundisk"
    found = {str(p.relative_to(root)): _pyplot_uses(p) for p in sorted(root.rglob("*.py"))}
    assert {k: v for k, v in found.items() if v} == {}
    # the scan can fail: each way of reaching pyplot or the backend, written once
    bad = tmp_path / "bad.py"
    bad.write_text(
        "import matplotlib.pyplot as plt\nfrom matplotlib import pyplot\nimport matplotlib\n"
        "matplotlib.use('agg')\nmatplotlib.get_backend()\nplt.switch_backend('agg')\n"
        "importlib.import_module('matplotlib.pyplot')\n"
    )
    assert len(_pyplot_uses(bad)) == 6, _pyplot_uses(bad)


def test_a_figure_is_not_attached_to_pyplot_and_saving_keeps_the_backend(tmp_path, two_builds):
    import matplotlib

    from heundisk import Disk, solve
    from heundisk.plots import save_figure, table_figure

    # the backend as set, unresolved (reading rcParams["backend"] would resolve it via pyplot)
    before = dict.__getitem__(matplotlib.rcParams, "backend")
    table = table_figure([("thin", solve(Disk.thin(), ["0.5", "1"]))])
    save_figure(table, tmp_path / "t.svg")  # one save_figure for all; the planar one is saved above
    for fig in (two_builds[0], table):
        assert fig.canvas.manager is None  # a pyplot figure has a manager (and a number)
    assert dict.__getitem__(matplotlib.rcParams, "backend") == before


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


PLOT_TABLE_BAD = [
    (["--solution", "both"], "--solution must satisfy regular, log or regular,log"),
    (["--out", "t.gif"], "--out must satisfy a file name ending in .png, .pdf or .svg"),
    (["--g", "9.8"], "--radius must satisfy given with --g"),
    (["--disk", "penny"], "disk must satisfy one of"),
]


def _plot_table_refused(proc, fragment, folder):
    assert proc.returncode == 2
    lines = proc.stderr.strip().splitlines()
    assert len(lines) == 1 and fragment in lines[0], proc.stderr
    assert list(folder.iterdir()) == []


@pytest.mark.parametrize(("args", "fragment"), PLOT_TABLE_BAD)
def test_plot_table_bad_options(tmp_path, args, fragment):
    _plot_table_refused(run_cli("plot", "table", *args, cwd=tmp_path), fragment, tmp_path)


@pytest.mark.parametrize(("args", "fragment"), in_a_process(PLOT_TABLE_BAD))
def test_plot_table_bad_options_in_a_process(tmp_path, args, fragment):
    proc = subprocess.run(
        [sys.executable, "-m", "heundisk", "plot", "table", *args],
        capture_output=True,
        text=True,
        cwd=tmp_path,
    )
    _plot_table_refused(proc, fragment, tmp_path)
