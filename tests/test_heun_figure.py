"""The figure of docs/heun.md (scripts/heun_figure.py) on a coarse grid: what it claims to show.

Reference: the reflection symmetry of a real Heun equation, Hℓ(z̄) = conj Hℓ(z) (its Maclaurin
coefficients are real), not the figure's code: the two edges of a cut are conjugates, and on
(−2, 1), off the cuts, they agree and are real. Values carry 10 proven digits (relative error
≤ 10^(1−10) each, the error model of tests/test_heun_logarithmic.py), so two of them differ by
≤ 2·10^-9 of their size (the 1e-30 between the edges is far below); asked to 8·10^-9, a margin of 4.
"""

from __future__ import annotations

import importlib.util
from pathlib import Path

import numpy as np
import pytest

_PATH = Path(__file__).resolve().parent.parent / "scripts" / "heun_figure.py"
_spec = importlib.util.spec_from_file_location("heun_figure", _PATH)
assert _spec is not None and _spec.loader is not None
heun_figure = importlib.util.module_from_spec(_spec)
_spec.loader.exec_module(heun_figure)


def test_edges_agree_off_the_cuts_and_are_conjugate_on_them():
    x, up, down = heun_figure.edges(12)
    scale = np.abs(up)
    tol = 4 * 2 * 10.0**-9
    conj = np.max(np.abs(up - np.conj(down)) / scale)
    assert conj <= tol, f"edges not conjugate: {conj:.3e} relative"
    inside = (x > -2) & (x < 1)
    off = np.max(np.abs(up[inside] - down[inside]) / scale[inside])
    assert off <= tol, f"edges differ off the cuts: {off:.3e} relative"
    # on the cuts the edges differ: the figure shows something (the check can fail)
    jump = np.min(np.abs(up[~inside].imag))
    assert jump > 1e-3, f"no jump on the cuts: min |Im| {jump:.3e}"


@pytest.mark.slow  # matplotlib's layout: seconds; the data are checked by the test above
def test_figure_builds_with_two_panels_and_a_colour_bar():
    fig = heun_figure.heun_figure(points=8, nx=4, ny=4)
    assert len(fig.axes) == 3  # (a), (b) and the colour bar of (b)
    assert fig.axes[1].get_xlabel() == "Re z"
