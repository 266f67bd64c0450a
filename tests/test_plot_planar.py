"""`heundisk plot planar`: formats from the extension, reproducible bytes, clear errors."""

import subprocess
import sys

import pytest
from _cli import in_a_process, run_cli

from heundisk.cli import main

FAST = ["--points", "40", "--dps", "12"]


# slow: the committed-figure test below compares a fresh build with one of another process (and
# test_figures two builds of one process, in pdf and svg)
@pytest.mark.slow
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


BAD_OPTIONS = [
    (["--out", "planar.gif"], "--out must satisfy a file name ending in .png, .pdf or .svg"),
    (["--out", "/nonexistent/planar.png"], "--out must satisfy a file in an existing"),
    (["--points", "1"], "--points must satisfy an integer in [2, 100000]"),
    (["--dps", "0"], "--dps must satisfy an integer in [1, 10000]"),
]


def _refused(proc, fragment, folder):
    assert proc.returncode == 2
    assert proc.stderr.strip().splitlines() == [proc.stderr.strip()]
    assert fragment in proc.stderr
    assert list(folder.iterdir()) == []


@pytest.mark.parametrize(("args", "fragment"), BAD_OPTIONS)
def test_bad_plot_options(args, fragment, tmp_path):
    _refused(run_cli("plot", "planar", *args, cwd=tmp_path), fragment, tmp_path)


@pytest.mark.parametrize(("args", "fragment"), in_a_process(BAD_OPTIONS))
def test_bad_plot_options_in_a_process(args, fragment, tmp_path):
    proc = subprocess.run(
        [sys.executable, "-m", "heundisk", "plot", "planar", *args],
        capture_output=True,
        text=True,
        check=False,
        cwd=tmp_path,
    )
    _refused(proc, fragment, tmp_path)


def test_committed_figure_is_what_the_script_makes(tmp_path, capsys):
    # docs/planar.png is produced by scripts/make_figures.py with these settings
    from pathlib import Path

    out = tmp_path / "planar.png"
    assert main(["plot", "planar", "--out", str(out), "--points", "400", "--dps", "30"]) == 0
    assert "wrote" in capsys.readouterr().err
    assert out.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    committed = Path(__file__).resolve().parent.parent / "docs" / "planar.png"
    assert out.read_bytes() == committed.read_bytes()
