"""The Sphinx site builds without a single warning (-W), from a fresh environment (-E)."""

import subprocess
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parent.parent


@pytest.mark.slow
def test_sphinx_builds_warning_free(tmp_path):
    pytest.importorskip("sphinx")
    proc = subprocess.run(
        [sys.executable, "-m", "sphinx", "-E", "-W", "--keep-going", "-q", "-b", "html",
         str(ROOT / "docs"), str(tmp_path / "html")],
        capture_output=True,
        text=True,
    )  # fmt: skip
    assert proc.returncode == 0, proc.stderr
    assert proc.stderr == ""
    api = (tmp_path / "html" / "api.html").read_text()
    for name in ("to_pandas", "to_numpy", "Units", "planar_figure", "from_physical"):
        assert name in api


def test_every_public_function_has_a_runnable_example():
    # the modules this documentation describes: each public function's docstring has >>>
    import inspect

    from heundisk import output, plots, units
    from heundisk.core import numbers

    missing = []
    for module in (numbers, output, plots, units):
        for name in module.__all__:
            obj = getattr(module, name)
            if inspect.isfunction(obj) and ">>>" not in (obj.__doc__ or ""):
                missing.append(f"{module.__name__}.{name}")
    assert missing == []


def test_every_page_with_examples_is_a_doctest():
    # a page with >>> examples that pyproject's testpaths forgot would go unchecked
    import tomllib

    opts = tomllib.loads((ROOT / "pyproject.toml").read_text())["tool"]["pytest"]["ini_options"]
    collected = {p for p in opts["testpaths"] if p.endswith(".md")}
    globs = {g.split("=", 1)[1] for g in opts["addopts"].split() if g.startswith("--doctest-glob")}
    pages = [ROOT / "README.md", *sorted((ROOT / "docs").glob("*.md"))]
    with_examples = {str(p.relative_to(ROOT)) for p in pages if "\n>>> " in p.read_text()}
    assert with_examples <= collected, with_examples - collected
    assert {Path(p).name for p in collected} <= globs, (collected, globs)
