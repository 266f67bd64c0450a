"""`heundisk plot planar`: formats from the extension, reproducible bytes, clear errors."""

import subprocess
import sys

import pytest

from heundisk.cli import main

FAST = ["--points", "40", "--dps", "12"]


def test_png_is_byte_identical_between_runs(tmp_path, capsys):
    a, b = tmp_path / "a.png", tmp_path / "b.png"
    assert main(["plot", "planar", "--out", str(a), *FAST]) == 0
    assert main(["plot", "planar", "--out", str(b), *FAST]) == 0
    assert a.read_bytes() == b.read_bytes()
    assert a.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    assert "wrote" in capsys.readouterr().err


@pytest.mark.parametrize(("ext", "magic"), [("pdf", b"%PDF"), ("svg", b"<?xml")])
def test_format_follows_the_extension(tmp_path, ext, magic):
    out = tmp_path / f"planar.{ext}"
    assert main(["plot", "planar", "--out", str(out), *FAST]) == 0
    assert out.read_bytes().startswith(magic)


@pytest.mark.parametrize(
    ("args", "fragment"),
    [
        (["--out", "planar.gif"], "--out must satisfy a file name ending in .png, .pdf or .svg"),
        (["--out", "/nonexistent/planar.png"], "--out must satisfy a file in an existing"),
        (["--points", "1"], "--points must satisfy an integer in [2, 100000]"),
        (["--dps", "0"], "--dps must satisfy an integer in [1, 10000]"),
    ],
)
def test_bad_plot_options(args, fragment, tmp_path):
    proc = subprocess.run(
        [sys.executable, "-m", "heundisk", "plot", "planar", *args],
        capture_output=True,
        text=True,
        check=False,
        cwd=tmp_path,
    )
    assert proc.returncode == 2
    assert proc.stderr.strip().splitlines() == [proc.stderr.strip()]
    assert fragment in proc.stderr
    assert list(tmp_path.iterdir()) == []


def test_committed_figure_is_what_the_script_makes(tmp_path):
    # docs/planar.png is produced by scripts/make_figures.py with these settings
    from pathlib import Path

    out = tmp_path / "planar.png"
    assert main(["plot", "planar", "--out", str(out), "--points", "400", "--dps", "30"]) == 0
    committed = Path(__file__).resolve().parent.parent / "docs" / "planar.png"
    assert out.read_bytes() == committed.read_bytes()
