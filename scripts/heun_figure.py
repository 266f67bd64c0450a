"""The figure of docs/heun.md: Hℓ on both edges of its cuts, and its phase over the plane.

Run:  .venv/bin/python scripts/heun_figure.py [OUT]   (default docs/heun.png; `make figures`)

Hℓ(−2, 0.3; 0.5, 1.5, 1.2, 0.7; z): real parameters, a = −2, so both cuts lie on the real line,
(−∞, −2] (from a) and [1, ∞) (from 1).

(a) Re and Im of Hℓ(x ± i0) on −3 < x < 3: the two edges agree on (−2, 1), where Hℓ is real,
    and are complex conjugates on the cuts (shaded), where they differ;
(b) Im Hℓ(z) over −3 < Re z < 3, −2 < Im z < 2 (a diverging colour map, white at 0): Hℓ is
    real on (−2, 1), so Im Hℓ passes through 0 smoothly there, and jumps from one sign to the
    other across the cuts (black).

Every value is heundisk.heun.heung's, 10 digits proven (far more than a plot shows); the house
style of heundisk.plots.
"""

from __future__ import annotations

import sys
from fractions import Fraction
from pathlib import Path

import numpy as np

from heundisk.errors import ParameterError
from heundisk.heun import heung
from heundisk.plots import PALETTE, new_figure, panel_letters, save_figure, style

PARS = ("-2", "0.3", "0.5", "1.5", "1.2", "0.7")
A = -2.0
EDGE = "1e-30"  # "x ± i0": a side of the cut, far below any plotted difference


def _exact(x: Fraction) -> str:
    return f"{x.numerator}/{x.denominator}"


def edges(points: int) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """x (cell centres of (−3, 3), never −2 or 1) and Hℓ(x + i0), Hℓ(x − i0) as complex arrays."""
    xs = [Fraction(-3) + Fraction(6 * (2 * k + 1), 2 * points) for k in range(points)]
    up = heung(*PARS, [f"{_exact(x)}+{EDGE}j" for x in xs], dps=10)
    down = heung(*PARS, [f"{_exact(x)}-{EDGE}j" for x in xs], dps=10)
    return (
        np.array([float(x) for x in xs]),
        np.array([complex(v) for v in up]),
        np.array([complex(v) for v in down]),
    )


def plane(nx: int, ny: int) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Cell centres of (−3, 3) × (−2, 2) (never on the real line) and Hℓ there (complex)."""
    if ny % 2:
        raise ParameterError("ny", ny, "an even number (a cell centre would lie on the cuts)")
    xs = [Fraction(-3) + Fraction(6 * (2 * k + 1), 2 * nx) for k in range(nx)]
    ys = [Fraction(-2) + Fraction(4 * (2 * k + 1), 2 * ny) for k in range(ny)]
    zs = [f"{_exact(x)}{'+' if y > 0 else '-'}{_exact(abs(y))}j" for y in ys for x in xs]
    vals = heung(*PARS, zs, dps=10)
    grid = np.array([complex(v) for v in vals]).reshape(ny, nx)
    return np.array([float(x) for x in xs]), np.array([float(y) for y in ys]), grid


def heun_figure(points: int = 240, nx: int = 120, ny: int = 80):
    """The two panels of the module docstring, as a matplotlib Figure."""
    x, up, down = edges(points)
    _gx, _gy, grid = plane(nx, ny)
    # no line drawn across the singular points -2 and 1
    cut = np.searchsorted(x, [A, 1.0])
    x, up, down = (np.insert(v.astype(complex), cut, np.nan) for v in (x, up, down))
    x = x.real
    im_max = float(np.abs(grid.imag).max())
    with style():
        fig, axes = new_figure(1, 2, size=(7.2, 3.2))
        ax, bx = axes[0]
        for lo, hi in ((-3, A), (1, 3)):
            ax.axvspan(lo, hi, color="0.9", lw=0, zorder=0)
        ax.plot(x, up.real, color=PALETTE[0], label="Re Hℓ(x + i0)")
        ax.plot(x, down.real, color=PALETTE[1], ls="--", label="Re Hℓ(x − i0)")
        ax.plot(x, up.imag, color=PALETTE[2], label="Im Hℓ(x + i0)")
        ax.plot(x, down.imag, color=PALETTE[3], ls="--", label="Im Hℓ(x − i0)")
        ax.set_xlim(-3, 3)
        ax.set_xlabel("x")
        ax.set_ylabel("Hℓ(−2, 0.3; 0.5, 1.5, 1.2, 0.7; x ± i0)")
        ax.legend(loc="upper right")
        ax.text(-2.5, 0.05, "cut", ha="center", transform=ax.get_xaxis_transform())
        ax.text(2.0, 0.05, "cut", ha="center", transform=ax.get_xaxis_transform())
        im = bx.imshow(
            grid.imag,
            extent=(-3, 3, -2, 2),
            origin="lower",
            cmap="PuOr",  # diverging, readable with the common colour-vision deficiencies
            vmin=-im_max,
            vmax=im_max,
            interpolation="nearest",
            aspect="auto",
        )
        bx.plot([-3, A], [0, 0], color="black", lw=1.6)
        bx.plot([1, 3], [0, 0], color="black", lw=1.6)
        bx.plot([0, 1, A], [0, 0, 0], "o", color="white", mec="black", ms=4)
        bx.grid(False)
        bx.set_xlabel("Re z")
        bx.set_ylabel("Im z")
        bar = fig.colorbar(im, ax=bx)
        bar.set_label("Im Hℓ(z)")
        panel_letters([ax, bx])
    return fig


def main() -> None:
    out = Path(sys.argv[1]) if len(sys.argv) > 1 else Path(__file__).parent.parent / "docs"
    if out.is_dir():
        out = out / "heun.png"
    save_figure(heun_figure(), out)
    print(out)


if __name__ == "__main__":
    main()
