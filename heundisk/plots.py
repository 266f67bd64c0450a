"""Figures for a paper: the planar limit δ = 0, and b(θ), db/dθ or v0(θ) of several solutions.

Every function here builds a :class:`matplotlib.figure.Figure` and returns it: no pyplot, no
change of backend, no global state left behind (the house style is applied inside
:func:`style`, a ``matplotlib.rc_context``). :func:`save_figure` writes PNG, PDF or SVG
reproducibly: no timestamp or version string enters the file, so the same figure gives the same
bytes; PDF fonts are embedded as TrueType (``pdf.fonttype`` 42), which journals accept.

The shared style, for every figure of heundisk (other modules adopt it by building their figures
with :func:`new_figure` and labelling with :func:`axis_label` and :func:`panel_letters`):

- :data:`PALETTE`: the Okabe–Ito colour-blind-safe palette, with :data:`MARKERS` so that curves
  also differ in black and white;
- :data:`STYLE`: 9 pt text, 8 pt legends, light grid, TrueType fonts in PDF and PS;
- axis labels carry units: θ (rad) with ticks at multiples of π/8, rates in rad/s or √(g/r).

``planar_figure`` draws four panels:

(a) the regular solution b1(θ) of planar bodies (δ = 0: the thin disk, the hoop and two more
    values of β, a planar body having α = β/2) against its closed form, the Gegenbauer function
    2F1(A, 3 − A; 2; sin²(θ/2)) with A(3 − A) = γ (markers, computed by mpmath's hyp2f1 alone);
(b) the logarithmic solution, sin²θ · b2(θ), against the closed form c1 f1 + c2 f2 with
    f2 = 2F1(A, 3 − A; 2; cos²(θ/2)), the constants fixed by b2 and b2' at θ = π/2 only;
(c) the effect of thickness: [b1(θ; e) − b1(θ; 0)] / b1(θ; 0) for uniform cylinders;
(d) the agreement of the three methods, the relative difference of b from that of the heun
    method, on a log axis against the requested tolerance 10^-dps.
"""

from __future__ import annotations

import contextlib
import math
import os
from collections.abc import Iterator, Sequence
from fractions import Fraction
from typing import TYPE_CHECKING, Any

from .output import check_writable, write_atomically
from .parameters import Disk

if TYPE_CHECKING:
    from matplotlib.axes import Axes
    from matplotlib.figure import Figure

    from .units import Units

__all__ = [
    "MARKERS",
    "PALETTE",
    "SCALES",
    "STYLE",
    "apply_ylim",
    "axis_label",
    "check_figure_path",
    "motion_figure",
    "new_figure",
    "panel_letters",
    "planar_figure",
    "save_figure",
    "steady_figure",
    "style",
    "table_figure",
    "theta_axis",
]

THICKNESSES = (Fraction(1, 10), Fraction(3, 10), Fraction(1, 3), Fraction(1, 2))

# Okabe & Ito (2008), "Color Universal Design": distinguishable with every common colour-vision
# deficiency. Black last: it is kept for reference lines.
PALETTE = ("#0072B2", "#D55E00", "#009E73", "#CC79A7", "#E69F00", "#56B4E9", "#F0E442", "#000000")
MARKERS = ("o", "s", "^", "D", "v", "P", "X", "*")

STYLE: dict[str, Any] = {
    "font.family": "DejaVu Sans",  # ships with matplotlib: the same glyphs, hence bytes, anywhere
    "font.size": 9,
    "axes.titlesize": 9,
    "axes.labelsize": 9,
    "legend.fontsize": 8,
    "xtick.labelsize": 8,
    "ytick.labelsize": 8,
    "legend.frameon": False,
    "axes.grid": True,
    "grid.alpha": 0.3,
    "grid.linewidth": 0.6,
    "lines.linewidth": 1.4,
    "lines.markersize": 4.5,
    "pdf.fonttype": 42,  # TrueType, not Type 3
    "ps.fonttype": 42,
    "svg.fonttype": "path",
    "svg.hashsalt": "heundisk",  # fixed ids in SVG
    "savefig.dpi": 200,
    "figure.dpi": 100,
}


@contextlib.contextmanager
def style() -> Iterator[None]:
    """The house style inside a block (a ``matplotlib.rc_context``: restored on exit).

    Examples
    --------
    >>> import matplotlib
    >>> with style():
    ...     matplotlib.rcParams["pdf.fonttype"]
    42
    """
    import matplotlib
    from cycler import cycler

    rc: dict[str, Any] = {**STYLE, "axes.prop_cycle": cycler(color=PALETTE)}
    with matplotlib.rc_context(rc):  # type: ignore[arg-type]  # keys are checked at run time
        yield


# the width and height of a figure in inches, and the resolution of a PNG, as the CLI's
# --size and --dpi allow them: matplotlib fails deep inside on a zero size or dpi
_SIZE_RANGE = (1.0, 50.0)
_DPI_RANGE = (20, 2400)


def _check_size(size: object, name: str = "size") -> tuple[float, float] | None:
    """`size` as (width, height) in inches, each in [1, 50], or None (the default).

    Raises
    ------
    ParameterError
        For anything else, naming `name` (matplotlib would fail deep inside on a zero size).

    Examples
    --------
    >>> _check_size((7, 4.5))
    (7.0, 4.5)
    """
    from .errors import ParameterError

    if size is None:
        return None
    low, high = _SIZE_RANGE
    allowed = f"(width, height) in inches, each in [{low:g}, {high:g}]"
    try:
        w, h = (float(x) for x in size)  # type: ignore[attr-defined]
    except (TypeError, ValueError):
        raise ParameterError(name, repr(size), allowed) from None
    if isinstance(size, str) or not (low <= w <= high and low <= h <= high):
        raise ParameterError(name, repr(size), allowed)
    return (w, h)


def new_figure(nrows: int = 1, ncols: int = 1, size: tuple[float, float] = (6.4, 4.2)):
    """A styled Figure (not attached to pyplot) and its axes, an array of shape (nrows, ncols).

    Call it, and draw, inside :func:`style` so that the fonts and colours apply.

    Examples
    --------
    >>> with style():
    ...     fig, axes = new_figure(1, 2)
    >>> axes.shape
    (1, 2)
    """
    import numpy as np
    from matplotlib.figure import Figure

    fig = Figure(figsize=_check_size(size), layout="constrained")
    axes = np.asarray(fig.subplots(nrows, ncols, squeeze=False))
    for i, ax in enumerate(axes.ravel()):
        ax.set_label(f"({chr(ord('a') + i)})")  # the panel's name for apply_ylim
    return fig, axes


def _panels(fig: Figure) -> dict[str, Axes]:
    """The panels of a heundisk figure by letter ("a", "b", ...), from their labels "(a)"."""
    out = {}
    for ax in fig.axes:
        label = str(ax.get_label())
        if len(label) == 3 and label[0] == "(" and label[2] == ")" and label[1].isalpha():
            out[label[1]] = ax
    return out


def apply_ylim(fig: Figure, limits: Sequence[tuple[str | None, float, float]]) -> None:
    """Set the y range of panels: ``(letter, low, high)``, the letter None for every panel.

    Raises
    ------
    ParameterError
        For a letter the figure has no panel of, or low >= high (naming ``--ylim``).

    Examples
    --------
    >>> with style():
    ...     fig, axes = new_figure(1, 2)
    >>> apply_ylim(fig, [(None, 0, 1), ("b", -2, 2)])
    >>> [tuple(map(float, ax.get_ylim())) for ax in axes.ravel()]
    [(0.0, 1.0), (-2.0, 2.0)]
    """
    from .errors import ParameterError

    panels = _panels(fig)
    for letter, low, high in limits:
        if not low < high:
            raise ParameterError("--ylim", f"{low},{high}", "LOW,HIGH with LOW < HIGH")
        if letter is not None and letter not in panels:
            names = ", ".join(sorted(panels))
            raise ParameterError("--ylim", f"{letter}:{low},{high}", f"a panel among {names}")
        for ax in [panels[letter]] if letter is not None else panels.values():
            ax.set_ylim(low, high)


def panel_letters(axes: Sequence[Axes]) -> None:
    """Bold letters (a), (b), ... at the upper left of each panel, outside the plotting area.

    Examples
    --------
    >>> with style():
    ...     fig, axes = new_figure(1, 2)
    ...     panel_letters(axes.ravel())
    >>> [t.get_text() for ax in axes.ravel() for t in ax.texts]
    ['(a)', '(b)']
    """
    for i, ax in enumerate(axes):
        ax.text(
            -0.02,
            1.02,
            f"({chr(ord('a') + i)})",
            transform=ax.transAxes,
            ha="right",
            va="bottom",
            fontweight="bold",
            fontsize=10,
        )


def theta_axis(ax: Axes, top_degrees: bool = False) -> None:
    """Label the x axis "tilt θ (rad)" with ticks at 0, π/8, ..., π/2 (and degrees on top).

    Examples
    --------
    >>> with style():
    ...     fig, axes = new_figure()
    ...     theta_axis(axes[0, 0])
    >>> axes[0, 0].get_xlabel()
    'tilt θ (rad)'
    """
    import numpy as np

    ticks = np.arange(5) * np.pi / 8
    ax.set_xticks(ticks, ["0", "π/8", "π/4", "3π/8", "π/2"])
    ax.set_xlim(0, np.pi / 2 * 1.02)
    ax.set_xlabel("tilt θ (rad)")
    if top_degrees:
        top = ax.secondary_xaxis("top", functions=(np.degrees, np.radians))
        top.set_xticks([0, 15, 30, 45, 60, 75, 90])
        top.set_xlabel("θ (deg)")


# dotted rates in mathtext: the combining dot of "ψ̇" is lost at screen resolutions (100 dpi)
THETA_DOT, PHI_DOT, PSI_DOT = r"$\dot\theta$", r"$\dot\varphi$", r"$\dot\psi$"
ABS_PSI_DOT = r"$|\dot\psi|$"


def axis_label(quantity: str, unit: str | None) -> str:
    """A label "quantity (unit)", or the quantity alone for a pure number.

    Examples
    --------
    >>> axis_label("b = dφ/dt", "rad/s"), axis_label("b₁", None)
    ('b = dφ/dt (rad/s)', 'b₁')
    """
    return quantity if not unit else f"{quantity} ({unit})"


def _planar(beta: Fraction) -> Disk:
    return Disk(beta / 2, beta, 0, name=f"planar β = {beta}")


def _gegenbauer(disk: Disk, thetas: Sequence[float], dps: int = 17):
    """f1 = b1 and f2 (regular at θ = π) of a planar disk, with d/dθ, by mpmath's hyp2f1 alone.

    With δ = 0 and x = cos θ, (21) is (1 − x²) y'' − 4x y' − γ y = 0, Gegenbauer's equation
    of order 3/2: 2F1(A, 3 − A; 2; (1 ∓ x)/2) with A(3 − A) = γ (see
    tests/test_planar_closed_form.py).
    """
    import mpmath

    out = []
    with mpmath.workdps(dps):
        g = mpmath.mpf(disk.gamma.numerator) / disk.gamma.denominator
        A = (3 + mpmath.sqrt(9 - 4 * g)) / 2
        B = 3 - A
        for t in thetas:
            th = mpmath.mpf(t)
            s, c = mpmath.sin(th / 2), mpmath.cos(th / 2)
            row = []
            for w, dw in ((s**2, s * c), (c**2, -s * c)):
                f = mpmath.hyp2f1(A, B, 2, w)
                df = A * B / 2 * mpmath.hyp2f1(A + 1, B + 1, 3, w) * dw
                row.append((mpmath.re(f), mpmath.re(df)))
            out.append(row)
    return out


def planar_figure(
    points: int = 400,
    digits_dps: int = 30,
    digits_points: int = 24,
    *,
    size: tuple[float, float] | None = None,
) -> Figure:
    """Build the planar-limit figure (a matplotlib Figure, not yet saved).

    Parameters
    ----------
    points : int
        Points per curve (float64 path of the Frobenius solver).
    digits_dps : int
        Precision requested in the method-agreement panel (d).
    digits_points : int
        Tilts in panel (d).
    size : (float, float), optional
        Width and height in inches (default 7.2 x 5.6).

    Returns
    -------
    matplotlib.figure.Figure

    Examples
    --------
    >>> fig = planar_figure(points=50, digits_dps=12, digits_points=4)
    >>> [ax.get_xlabel() for ax in fig.axes][:4]
    ['tilt θ (rad)', 'tilt θ (rad)', 'tilt θ (rad)', 'tilt θ (rad)']
    """
    size = _check_size(size)
    with style():
        return _planar_figure(points, digits_dps, digits_points, size or (7.2, 5.6))


def _planar_figure(
    points: int, digits_dps: int, digits_points: int, size: tuple[float, float]
) -> Figure:
    import mpmath
    import numpy as np

    from .frobenius import evaluate_float64
    from .solving.front import GUARD_DIGITS, METHODS, solve
    from .state import wronskian_projection

    theta = np.linspace(0.02, np.pi / 2, points)
    marks = np.linspace(0.15, np.pi / 2, 8)
    fig, grid = new_figure(2, 2, size=size)
    ax1, ax2, ax3, ax4 = grid.ravel()

    bodies = [("thin disk", Disk.thin()), ("hoop", Disk.hoop())]
    bodies += [(f"planar β = {b}", _planar(b)) for b in (Fraction(1, 4), Fraction(3, 4))]
    for k, (label, disk) in enumerate(bodies):
        color, marker = PALETTE[k], MARKERS[k]
        b1, _ = evaluate_float64(disk, theta, 1.0, 0.0)
        b2, _ = evaluate_float64(disk, theta, 0.0, 1.0)
        closed = _gegenbauer(disk, [float(t) for t in marks] + [float(mpmath.pi / 2)])
        # b2 = c1 f1 + c2 f2, the constants from b2, b2' at π/2 alone (30 digits)
        ref = solve(disk, "pi/2", solution="log", dps=30)
        (f1, df1), (f2, df2) = closed[-1]
        with mpmath.workdps(20):
            c1, c2 = wronskian_projection(ref.b[0], ref.db_dtheta[0], f1, df1, f2, df2)
            cb1 = [float(row[0][0]) for row in closed[:-1]]
            cb2 = [float(c1 * row[0][0] + c2 * row[1][0]) for row in closed[:-1]]
        ax1.plot(theta, b1, color=color, label=f"{label} (γ = {disk.gamma})")
        ax1.plot(marks, cb1, marker, color=color, mfc="none", ls="none")
        ax2.plot(theta, np.sin(theta) ** 2 * b2, color=color, label=label)
        ax2.plot(
            marks, np.sin(marks) ** 2 * np.array(cb2), marker, color=color, mfc="none", ls="none"
        )
    for ax in (ax1, ax2):
        ax.plot([], [], "o", color="0.3", mfc="none", label="closed form (Gegenbauer 2F1)")
    ax1.set(title="planar bodies (δ = 0): regular solution", ylabel="b₁ (b₁ → 1 as θ → 0)")
    ax2.set(title="planar bodies: logarithmic solution", ylabel="sin²θ · b₂")

    base, _ = evaluate_float64(Disk.thin(), theta, 1.0, 0.0)
    for k, e in enumerate(THICKNESSES):
        disk = Disk.cylinder(e)
        b1, _ = evaluate_float64(disk, theta, 1.0, 0.0)
        ax3.plot(theta, (b1 - base) / base, color=PALETTE[k], label=f"e = {e} (δ = {disk.delta})")
    ax3.axhline(0, color=PALETTE[-1], lw=0.8)
    ax3.set(
        title="uniform cylinders: effect of thickness e = h/r",
        ylabel="[b₁(θ; e) − b₁(θ; 0)] / b₁(θ; 0)",
    )

    tilts = [f"{k}*pi/{2 * digits_points}" for k in range(1, digits_points + 1)]
    tables = {m: solve(Disk.thin(), tilts, method=m, dps=digits_dps) for m in METHODS}
    ref = tables[METHODS[0]]
    x = np.array([float(t) for t in ref.theta])
    floor = 10.0 ** -(digits_dps + GUARD_DIGITS + 2)  # exact agreement is drawn here
    for k, m in enumerate(METHODS[1:]):
        with mpmath.workdps(digits_dps + 20):
            rel = [abs(a - r) / abs(r) for a, r in zip(tables[m].b, ref.b, strict=True)]
        y = np.maximum([float(v) for v in rel], floor)
        ax4.semilogy(
            x,
            y,
            MARKERS[k] + "-",
            color=PALETTE[k],
            mfc="none" if k else PALETTE[k],
            ms=5 - k,
            lw=0.9,
            label=f"{m} vs heun",
        )
    ax4.axhline(
        10.0**-digits_dps,
        color=PALETTE[-1],
        ls="--",
        lw=0.9,
        label=f"requested tolerance $10^{{-{digits_dps}}}$",
    )
    ax4.axhspan(floor / 3, floor * 3, color="0.88", lw=0)
    ax4.text(
        0.04,
        floor * 4,
        f"identical in all {digits_dps + GUARD_DIGITS} digits carried (plotted here)",
        fontsize=7,
        va="bottom",
    )
    ax4.set_ylim(floor / 3, 10.0 ** -(digits_dps - 6))
    ax4.set(title="thin disk: agreement of the methods", ylabel="|b − b_heun| / |b_heun|")

    for ax in (ax1, ax2, ax3, ax4):
        theta_axis(ax)
        ax.legend(loc="best")
    panel_letters([ax1, ax2, ax3, ax4])
    return fig


QUANTITIES = {
    "b": ("precession rate b = dφ/dt", "b"),
    "db_dtheta": ("db/dθ", "db_dtheta"),
    "v0": ("rolling rate v0 = dψ/dt", "v0"),
}

SCALES = ("auto", "sin2", "symlog", "none")
"""The y scales of :func:`table_figure`.

``auto`` (the default): the regular solution b1 as it is, every other curve (the logarithmic
solution b2 and the particular states, whose b2 part grows as θ⁻² at θ = 0) multiplied by
sin²θ (db/dθ, which grows as θ⁻³, by sin³θ), as panel (b) of the planar figure does; when both
kinds are drawn they get a panel each. ``sin2``: every curve so scaled, on one panel.
``symlog``: the values as they are on a symmetric-log axis (linear within ±1). ``none``: as
they are, on a linear axis."""

# b and v0 of b2 grow as θ^-2 at θ = 0 (b2 ~ θ^-2 is its normalisation), db/dθ as θ^-3
_POWER = {"b": 2, "db_dtheta": 3, "v0": 2}
_SUPERSCRIPT = {2: "²", 3: "³"}


def _singular(table: Any) -> bool:
    """Whether a table's curve has a b2 part (every solution but the regular one)."""
    return not (isinstance(table.solution, str) and table.solution == "regular")


def table_figure(
    curves: Sequence[tuple[str, Any]],
    y: str = "b",
    unit: str | None = None,
    *,
    scale: str = "auto",
    units: Units | None = None,
    size: tuple[float, float] | None = None,
) -> Figure:
    """b, db/dθ or v0 of several solutions (labelled :class:`~heundisk.Table` s), readable at θ → 0.

    b2 grows as θ⁻² at θ = 0 (its normalisation); on a linear axis it flattens every other
    curve. By default (``scale="auto"``, :data:`SCALES`) the curves with a b2 part are drawn
    times sin²θ (db/dθ times sin³θ), which stays finite, on their own panel when regular
    curves are drawn too.

    Parameters
    ----------
    curves : sequence of (str, Table)
        Legend label and table of each curve. Curves of the same disk share a colour; the
        regular solution is drawn solid, the logarithmic one dashed, a state dash-dotted.
    y : {"b", "db_dtheta", "v0"}
        The column drawn.
    unit : str, optional
        The axis label's unit, overriding the one the tables and `units` give (kept for
        callers; prefer `units`).
    scale : {"auto", "sin2", "symlog", "none"}
        See :data:`SCALES`.
    units : heundisk.units.Units, optional
        The units of the axis. Default: the tables' own (:attr:`heundisk.Table.units`, set by
        ``solve(..., units=)``). A state's table in other units is converted: its b, db/dθ
        and v0 are rates, multiplied by the ratio of the rate units (the system in θ is linear
        and homogeneous). The basis solutions b1, b2 are dimensionless in every system
        (:mod:`heundisk.units`): b = p b1 + q b2 with the constants p, q carrying the unit of
        rate, so their axis says "per unit p, q" in any units.
    size : (float, float), optional
        Width and height in inches (default 5.0 x 3.6 for one panel, 8.4 x 3.6 for two).

    Examples
    --------
    >>> from heundisk import Disk, solve
    >>> t = solve(Disk.thin(), ["pi/8", "pi/4", "pi/2"], dps=16)
    >>> fig = table_figure([("thin disk, b₁", t)], y="v0")
    >>> fig.axes[0].get_ylabel()
    'rolling rate v0 = dψ/dt (per unit p, q)'
    >>> t2 = solve(Disk.thin(), ["pi/8", "pi/4", "pi/2"], solution="log", dps=16)
    >>> fig = table_figure([("b₁", t), ("b₂", t2)])
    >>> [ax.get_ylabel() for ax in fig.axes]
    ['precession rate b = dφ/dt (per unit p, q)', 'sin²θ · b (per unit p, q)']

    A state computed dimensionless, drawn in rad/s for a disk of 5 cm radius:

    >>> from heundisk import InitialState
    >>> from heundisk.units import Units
    >>> s = solve(Disk.thin(), ["pi/4", "pi/2"], solution=InitialState(1, 1, -2), dps=16)
    >>> fig = table_figure([("a state", s)], units=Units.si("0.05"), scale="none")
    >>> fig.axes[0].get_ylabel()
    'precession rate b = dφ/dt (rad/s)'
    """
    from .errors import ParameterError
    from .solving.table import Float64Table, Table

    if y not in QUANTITIES:
        raise ParameterError("y", y, "one of " + ", ".join(QUANTITIES))
    if scale not in SCALES:
        raise ParameterError("scale", scale, "one of " + ", ".join(SCALES))
    size = _check_size(size)
    if not curves:
        raise ParameterError("curves", "nothing", "at least one (label, table)")
    for curve in curves:
        if not (
            isinstance(curve, tuple | list)
            and len(curve) == 2
            and isinstance(curve[0], str)
            and isinstance(curve[1], Table | Float64Table)
        ):
            raise ParameterError(
                "curves", repr(curve)[:60], "(label, table) pairs: a str and a result of solve"
            )
    quantity, column = QUANTITIES[y]
    factors, label = _table_units(curves, units)
    unit = unit or label
    k = _POWER[y]
    power = f"sin{_SUPERSCRIPT[k]}θ · {quantity.split(' = ')[0].split()[-1]}"
    # which curves are scaled, and on which panel
    if scale == "auto":
        scaled = [_singular(t) for _, t in curves]
        two = any(scaled) and not all(scaled)
    else:
        scaled = [scale == "sin2"] * len(curves)
        two = False
    panel_of = [int(two and sc) for sc in scaled]
    colours: dict[str, str] = {}
    with style():
        fig, axes = new_figure(1, 2 if two else 1, size=size or ((8.4, 3.6) if two else (5.0, 3.6)))
        axs = list(axes.ravel())
        for i, (label, table) in enumerate(curves):
            key = getattr(getattr(table, "disk", None), "name", None) or label.split(",")[0]
            colour = colours.setdefault(key, PALETTE[len(colours) % (len(PALETTE) - 1)])
            solution = getattr(table, "solution", None)
            ls = "-" if solution == "regular" else "--" if solution == "log" else "-."
            xs = [float(t) for t in table.theta]
            ys = [float(v) * factors[i] for v in getattr(table, column)]
            if scaled[i]:
                ys = [v * math.sin(x) ** k for x, v in zip(xs, ys, strict=True)]
            axs[panel_of[i]].plot(xs, ys, color=colour, ls=ls, label=label)
        for j, ax in enumerate(axs):
            ax.axhline(0, color=PALETTE[-1], lw=0.6)
            theta_axis(ax, top_degrees=True)
            on_this = [sc for sc, pj in zip(scaled, panel_of, strict=True) if pj == j]
            ax.set_ylabel(axis_label(power if on_this and all(on_this) else quantity, unit))
            if scale == "symlog":
                ax.set_yscale("symlog", linthresh=1.0)
            ax.legend(loc="best")
        if two:
            panel_letters(axs)
    return fig


def _table_units(curves: Sequence[tuple[str, Any]], units: Units | None) -> tuple[list, str]:
    """(factor of each curve, the axis unit) of :func:`table_figure` in `units`."""
    from .errors import ParameterError
    from .units import Units

    states = [not isinstance(getattr(t, "solution", "regular"), str) for _, t in curves]
    if not any(states):
        return [1.0] * len(curves), "per unit p, q"  # dimensionless in every system
    own = [getattr(t, "units", None) or Units() for _, t in curves]
    target = units if units is not None else next(u for u, s in zip(own, states, strict=True) if s)
    rate = float(target.factor("rate", dps=17))
    factors = []
    for (label, _), u, state in zip(curves, own, states, strict=True):
        if not state:
            factors.append(1.0)
            continue
        if units is None and _units_key(u) != _units_key(target):
            raise ParameterError(
                "curves", f"{label!r} in {u!r}", "every state in the same units, or units="
            )
        # the values are rates in u: to the dimensionless convention, then to the target
        factors.append(rate / float(u.factor("rate", dps=17)))
    label = _pretty(target.unit("rate"))
    return factors, label if all(states) else f"{label}; b₁, b₂ per unit p, q"


def check_figure_path(path: str | os.PathLike[str], option: str = "--out") -> str:
    """Return the format of `path` (png, pdf, svg) or raise ParameterError naming `option`.

    The path must also be writable (:func:`heundisk.output.check_writable`): checked before the
    work that draws the figure, not after it.

    Examples
    --------
    >>> check_figure_path("figure.pdf")
    'pdf'
    >>> check_figure_path("figure.gif")
    Traceback (most recent call last):
    ...
    heundisk.errors.ParameterError: --out must satisfy a file name ending in .png, .pdf or .svg, ...
    """
    from .errors import ParameterError

    ext = os.path.splitext(os.fspath(path))[1].lower().lstrip(".")
    if ext not in ("png", "pdf", "svg"):
        raise ParameterError(option, os.fspath(path), "a file name ending in .png, .pdf or .svg")
    check_writable(path, option)
    return ext


def save_figure(fig: Figure, path: str | os.PathLike[str], *, dpi: float | None = None) -> None:
    """Save `fig` to `path` (png, pdf or svg from the extension), reproducibly and atomically.

    No timestamp and no version string enter the file, so the same figure gives the same bytes;
    PDF and PS fonts are TrueType (``fonttype`` 42); the file appears whole or not at all
    (:func:`heundisk.output.write_atomically`, the one writer of every heundisk file).
    Only the figure's own canvas is used: pyplot and the backend are left alone. `dpi`: the
    resolution of a PNG (default :data:`STYLE`'s ``savefig.dpi``, 200; PDF and SVG are vector
    drawings, where it only sets the resolution of embedded images).

    Raises
    ------
    ParameterError
        On an unknown extension or an unwritable path (naming ``--out``), or a `dpi` outside
        [20, 2400].

    Examples
    --------
    >>> import tempfile
    >>> from pathlib import Path
    >>> from heundisk import Disk, solve
    >>> fig = table_figure([("thin disk", solve(Disk.thin(), ["0.5", "1", "pi/2"]))])
    >>> path = Path(tempfile.mkdtemp()) / "b.pdf"
    >>> save_figure(fig, path)
    >>> path.read_bytes()[:4]
    b'%PDF'
    """
    ext = check_figure_path(path)
    if dpi is not None:
        low, high = _DPI_RANGE
        if (
            isinstance(dpi, bool)
            or not isinstance(dpi, int | float)
            or not (math.isfinite(dpi) and low <= dpi <= high)
        ):
            from .errors import ParameterError

            raise ParameterError("dpi", repr(dpi), f"a number in [{low}, {high}]")
    metadata = {
        "png": {"Software": None},
        "pdf": {"CreationDate": None, "Producer": None, "Creator": None},
        "svg": {"Date": None, "Creator": None},
    }[ext]
    with style():
        write_atomically(
            path,
            lambda fh: fig.savefig(fh, format=ext, metadata=metadata, dpi=dpi),
            option="--out",
        )


def steady_figure(
    disk: Disk | None = None,
    points: int = 400,
    b_max: float = 3.0,
    *,
    units: Units | None = None,
    size: tuple[float, float] | None = None,
):
    r"""The stability diagram of circular rolling: b against θ, stable and unstable regions.

    Every point (θ, b ≠ 0) of the plane is one steady motion (v0 follows uniquely from the steady
    condition); it is shaded by the sign of its nutation ω² (float64 closed forms of
    :mod:`heundisk.steady._closed_forms`). The boundary ω² = 0 is drawn from the roots of the
    stability polynomial, the family with the centre of mass at rest dashed, and the straight
    rolling point (tan θ = 2/e, b = 0), where the boundary meets the θ axis, is marked. Built as a
    :class:`matplotlib.figure.Figure`, without pyplot and without touching the backend.

    Parameters
    ----------
    disk : Disk, optional
        Default: the Euler's Disk toy.
    points : int
        Grid points per axis.
    b_max : float
        The b axis spans [-b_max, b_max], in the rate unit of `units` (√(g/r) by default).
    units : heundisk.units.Units, optional
        The units of the axes and of the legend's critical rolling rate: SI (rad/s) or the
        dimensionless default. The stable and unstable regions are the same set of motions in
        any units: b in rad/s is b in √(g/r) times √(g/r).
    size : (float, float), optional
        Width and height in inches (default 6.4 x 4.6).

    Returns
    -------
    matplotlib.figure.Figure

    Examples
    --------
    >>> fig = steady_figure(Disk.thin(), points=40)
    >>> fig.axes[0].get_xlabel()
    'tilt θ (rad)'
    >>> from heundisk.units import Units
    >>> fig = steady_figure(Disk.euler_toy(), points=40, b_max=50, units=Units.si("0.0381"))
    >>> fig.axes[0].get_ylabel()
    'precession rate b = dφ/dt (rad/s)'
    """
    from .errors import ParameterError
    from .units import check_units

    disk = Disk.euler_toy() if disk is None else disk
    units = check_units(units)
    size = _check_size(size)
    if not (math.isfinite(b_max) and b_max > 0):
        raise ParameterError("b_max", b_max, "a finite rate > 0")
    with style():
        return _steady_figure(disk, points, b_max, units, size or (6.4, 4.6))


def _steady_figure(
    disk: Disk, points: int, b_max: float, units: Units, size: tuple[float, float]
) -> Figure:
    import numpy as np
    from matplotlib.patches import Patch

    from .steady import _closed_forms as F
    from .steady import critical_spin, straight_rolling_tilt

    blue, vermillion, green, black, orange = (PALETTE[i] for i in (0, 1, 2, 7, 4))
    a, bt, e = (float(q) for q in (disk.alpha, disk.beta, disk.e))
    # computed dimensionless (r = g = 1), drawn in `units`: a rate is times `rate`
    rate = float(units.factor("rate", dps=17))
    theta = np.linspace(0.05, np.pi / 2, points)
    # an even count keeps b = 0 (no circle) off the grid
    b = np.linspace(-b_max, b_max, 2 * (points // 2)) / rate
    T, Bm = np.meshgrid(theta, b)
    A, B, C = F.steady_coefficients_np(T, a, bt, e)
    v0 = -(A * Bm**2 + C) / (B * Bm)
    w2 = F.omega2_np(T, Bm, v0, 1.0, a, bt, e)

    fig, axes = new_figure(1, 1, size=size)
    ax = axes[0, 0]
    ax.contourf(
        T, Bm * rate, np.sign(w2), levels=[-2, 0, 2], colors=[vermillion, green], alpha=0.35
    )
    p2, p1, p0 = F.stability_polynomial_np(theta, a, bt, e)
    disc = p1**2 - 4 * p2 * p0
    with np.errstate(invalid="ignore"):
        for sign in (1, -1):
            x = (-p1 + sign * np.sqrt(disc)) / (2 * p2)
            root = np.where((disc >= 0) & (x >= 0), np.sqrt(x), np.nan)
            for s in (1, -1):
                (boundary,) = ax.plot(theta, s * rate * root, color=black, lw=1.2)
        b2, _ = F.centre_of_mass_rest_np(theta, 1.0, a, bt, e)
        rest = np.where(b2 > 0, np.sqrt(b2), np.nan)
    for s in (1, -1):
        (cm_rest,) = ax.plot(theta, s * rate * rest, color=blue, lw=1.2, ls="--")
    t_star = float(straight_rolling_tilt(disk, dps=16))
    v_crit = float(critical_spin(disk, units=units, dps=16))
    unit = _pretty(units.unit("rate"))
    (star,) = ax.plot([t_star], [0.0], marker="*", ms=13, color=orange, mec=black, ls="none")
    theta_axis(ax, top_degrees=True)
    ax.set(
        xlim=(theta[0], theta[-1]),  # the closed forms are sampled there, nothing beyond
        ylim=(-b_max, b_max),
        ylabel=axis_label("precession rate b = dφ/dt", unit),
    )
    # above the figure, not on the top axis's "θ (deg)" label (constrained layout places it)
    fig.suptitle(
        f"steady rolling of {disk.name or repr(disk)}: α = {disk.alpha}, β = {disk.beta}, "
        f"e = {disk.e}",
        fontsize=9,
    )
    handles = [
        Patch(color=green, alpha=0.35),
        Patch(color=vermillion, alpha=0.35),
        boundary,
        cm_rest,
        star,
    ]
    labels = [
        "stable (ω² > 0)",
        "unstable (ω² < 0)",
        "boundary ω² = 0",
        "centre of mass at rest",
        f"straight rolling, tan θ = 2/e; stable for rolling rate {ABS_PSI_DOT} > "
        f"{v_crit:.4g} {unit}",
    ]
    # below the axes: the regions fill the whole plot, a legend inside would hide a curve
    fig.legend(handles, labels, loc="outside lower center", ncol=2, frameon=False)
    return fig


def _pretty(unit: str) -> str:
    return unit.replace("sqrt(g/r)", "√(g/r)").replace("sqrt(r/g)", "√(r/g)").replace("^2", "²")


def _units_key(units) -> tuple:
    return (units.is_si, units.radius, units.g, units.mass)


def _motion_units(motion, units) -> tuple[dict[str, str], float, float | None]:
    """(axis units by kind, metres per r, newtons per M g or None) of a figure of `motion`.

    A Motion that carries its own ``units`` gives every output in them (only the labels are
    needed). Otherwise, in SI, the motion was built with g/r in s⁻²
    (:func:`heundisk.cli.options.g_over_r_from_args`): its times are then in s and its rates in
    rad/s already; lengths and forces need a factor.
    """
    from fractions import Fraction

    from .errors import ParameterError

    own = getattr(motion, "units", None)
    if own is not None:
        # a Motion built with units= gives every output in them already: labels only
        if units is not None and _units_key(units) != _units_key(own):
            raise ParameterError("units", repr(units), f"the units of the motion, {own!r}")
        if not own.is_si:
            return {"time": "√(r/g)", "rate": "√(g/r)", "length": "r", "force": "M g"}, 1.0, 1.0
        kinds = {k: _pretty(own.unit(k)) for k in ("time", "rate", "length")}
        kinds["force"] = "N" if own.mass is not None else "M g"
        return kinds, 1.0, 1.0
    if units is None or not units.is_si:
        kinds = {"time": "√(r/g)", "rate": "√(g/r)", "length": "r", "force": "M g"}
        return kinds, 1.0, 1.0
    G = units.g / units.radius
    if Fraction(str(motion.pot.g_over_r)) != G:
        raise ParameterError(
            "units", repr(units), f"the units of the motion, built with g_over_r = g/r = {G}"
        )
    kinds = {k: _pretty(units.unit(k)) for k in ("time", "rate", "length")}
    newtons = None if units.mass is None else float(units.factor("force", dps=17))
    kinds["force"] = "N" if newtons is not None else "M g"
    return kinds, float(units.factor("length", dps=17)), newtons


def motion_figure(
    motion,
    *,
    periods: int = 3,
    points: int = 600,
    units=None,
    size: tuple[float, float] | None = None,
):
    """θ(t), φ̇(t), ψ̇(t), the contact path and N(t) of one state (a Figure; no pyplot).

    The nutation period and the range of θ are written under the title, and the θ range drawn
    in panel (a).

    Parameters
    ----------
    motion : heundisk.motion.Motion
        The state (a nutation or a steady motion).
    periods : int
        Nutation periods shown (a steady motion: `periods` precession turns).
    points : int
        Times sampled.
    units : heundisk.units.Units, optional
        The units of the axes. A Motion built with ``units=`` is drawn in its own units (in SI:
        s, rad/s, m, and N with a mass, else M g); `units`, if given, must be the same. For a
        Motion built with the deprecated ``g_over_r`` = g/r in s⁻², SI `units` give the axes
        in s, rad/s, m and N; any other mismatch is a ParameterError.
    size : (float, float), optional
        Width and height in inches (default 8.4 x 7.2).

    Returns
    -------
    matplotlib.figure.Figure

    Examples
    --------
    >>> from heundisk import InitialState
    >>> from heundisk.motion import Motion
    >>> state = InitialState("1.0", 1, -2, theta_dot0=0)
    >>> fig = motion_figure(Motion(Disk.euler_toy(), state), points=50)
    >>> sorted(ax.get_label() for ax in fig.axes)
    ['(a)', '(b)', '(c)', '(d)', '(e)']
    >>> panels = {ax.get_label(): ax for ax in fig.axes}
    >>> panels["(c)"].get_ylabel().startswith("rolling rate")
    True
    """
    from .units import check_units

    size = _check_size(size)
    if units is not None:
        units = check_units(units)
    kinds, metres, newtons = _motion_units(motion, units)
    with style():
        return _motion_figure(motion, periods, points, kinds, metres, newtons, size or (8.4, 7.2))


def _motion_figure(
    motion, periods: int, points: int, kinds, metres: float, newtons, size
) -> Figure:
    import numpy as np
    from matplotlib.figure import Figure as _Figure

    s = motion.summary()
    if s.period is not None:
        span = periods * float(s.period)
    else:
        b = abs(float(motion.state.b0)) or 1.0
        span = periods * 2 * np.pi / b
    if s.time_to_end is not None:  # the motion stops at an event: draw it up to there
        span = min(span, float(s.time_to_end))
    times = [repr(float(t)) for t in np.linspace(0.0, span, points)]
    c = motion.at(times).columns
    t = np.array([float(x) for x in c["t"]])

    def col(key):
        return np.array([float(x) for x in c[key]])

    black = PALETTE[-1]
    fig = _Figure(figsize=size, layout="constrained")
    mosaic = fig.subplot_mosaic([["a", "d"], ["b", "d"], ["c", "e"]])
    for letter, ax in mosaic.items():
        ax.set_label(f"({letter})")
    a, b_, cc, d, e = (mosaic[k] for k in "abcde")
    time = axis_label("time t", kinds["time"])
    rate = kinds["rate"]
    a.plot(t, col("theta"), color=PALETTE[0])
    if s.theta_min is not None and s.theta_max is not None and s.kind != "steady":
        for x in (s.theta_min, s.theta_max):
            a.axhline(float(x), color=black, lw=0.7, ls=":")
    a.set(xlabel=time, ylabel=axis_label("tilt θ", "rad"))
    b_.plot(t, col("phi_dot"), color=PALETTE[1])
    b_.set(xlabel=time, ylabel=axis_label(f"precession rate {PHI_DOT}", rate))
    cc.plot(t, col("psi_dot"), color=PALETTE[4])
    cc.set(xlabel=time, ylabel=axis_label(f"rolling rate {PSI_DOT}", rate))
    d.plot(col("x1") * metres, col("x2") * metres, color=PALETTE[2], lw=1)
    d.plot([0], [0], "o", color=black, label="t = 0")
    d.set(
        xlabel=axis_label("contact point x₁", kinds["length"]),
        ylabel=axis_label("contact point x₂", kinds["length"]),
    )
    d.set_aspect("equal", adjustable="datalim")
    d.legend(loc="best")
    N = col("normal_force") * (newtons or 1.0)
    e.plot(t, N, color=PALETTE[3])
    e.axhline(0.0, color=black, lw=0.8, ls="--")
    if s.lifts_off:
        e.fill_between(
            t, N, 0.0, where=N < 0, color=PALETTE[1], alpha=0.3, label="N < 0: the model fails"
        )
        e.legend(loc="best")
    e.set(xlabel=time, ylabel=axis_label("normal force N", kinds["force"]))
    panel_letters([mosaic[k] for k in "abcde"])
    st = motion.state
    th0, td0, b0, v0 = (_short(x) for x in (st.theta0, st.theta_dot0, st.b0, st.v0))
    fig.suptitle(
        f"{motion.disk.name or 'disk'}: θ0 = {th0}, {THETA_DOT}0 = {td0}, "
        f"{PHI_DOT}0 = {b0}, {PSI_DOT}0 = {v0} ({rate}; {s.kind})\n"
        + _motion_facts(s, kinds["time"]),
        fontsize=9,
    )
    return fig


def _short(x) -> str:
    """An input number as a reader wrote it: -24/5 as -4.8, 1/3 as 0.333333 (6 digits)."""
    from fractions import Fraction

    if isinstance(x, Fraction) and x.denominator == 1:
        return str(x.numerator)
    try:
        return f"{float(x):.6g}"
    except (TypeError, ValueError):
        return str(x)


def _motion_facts(s, time_unit: str) -> str:
    """The second line of the motion figure's title: the period and the range of θ."""

    def num(x) -> str:
        return f"{float(x):.6g}"

    def deg(x) -> str:
        return f"{math.degrees(float(x)):.4g}°"

    parts = []
    if s.period is not None:
        parts.append(f"nutation period T = {num(s.period)} {time_unit}")
    # the range the state sweeps: an open end is the upright (reaches_upright) or 0 (falls_flat)
    low = s.theta_min if s.theta_min is not None else 0.0 if s.kind == "falls_flat" else None
    high = s.theta_max if s.theta_max is not None else None
    if high is None and s.kind == "reaches_upright":
        high = math.pi / 2
    if s.kind == "steady" and s.theta_min is not None:
        parts.append(f"θ ≡ {num(s.theta_min)} rad ({deg(s.theta_min)})")
    elif low is not None and high is not None:
        shown = "π/2" if s.theta_max is None and s.kind == "reaches_upright" else num(high)
        parts.append(f"θ in [{num(low)}, {shown}] rad ({deg(low)} to {deg(high)})")
    if s.time_to_end is not None:
        parts.append(f"{s.kind.replace('_', ' ')} at t = {num(s.time_to_end)} {time_unit}")
    return "; ".join(parts) or s.kind


def bifurcation_figure(
    disk: Disk | None = None,
    points: int = 60,
    data=None,
    *,
    units: Units | None = None,
    size: tuple[float, float] | None = None,
):
    r"""The energy–momentum diagram: the steady motions as curves in the (p, q) and (p, E) planes.

    (p, q) are the coefficients of the steady b(θ) in the basis (b1, b2), E the energy
    (:func:`heundisk.integrability.bifurcation.bifurcation`). Each thin curve is the family of
    circular steady motions at one tilt (b > 0; the time reversal (p, q) → (−p, −q) is not
    drawn), solid where ω² > 0 (a strict minimum of the reduced potential: Lyapunov stable),
    dashed where ω² < 0. The thick black line is straight rolling at the straight-rolling tilt
    (dotted below the critical rolling rate), the thick blue one the other family at that tilt (a
    planar disk spinning about its vertical diameter; thick disks: circles of radius |A/B|). They
    meet at the rest state (open circle); the star is the critical rolling rate ψ̇_c.

    Parameters
    ----------
    disk : Disk, optional
        Default: the Euler's Disk toy.
    points : int
        Steady motions per curve.
    data : BifurcationData, optional
        Precomputed data (then `points` is ignored, and the axes are in its units).
    units : heundisk.units.Units, optional
        The units of p, q and E (and of the critical rolling rate): SI (rad/s; J, or J/kg
        without a mass) or the dimensionless default. With `data`, they must be its units.
    size : (float, float), optional
        Width and height in inches (default 7.6 x 3.9).

    Returns
    -------
    matplotlib.figure.Figure

    Examples
    --------
    >>> fig = bifurcation_figure(Disk.thin(), points=4)
    >>> fig.axes[0].get_xlabel()
    'p (√(g/r))'
    >>> from heundisk.units import Units
    >>> fig = bifurcation_figure(Disk.thin(), points=4, units=Units.si("0.05"))
    >>> fig.axes[0].get_xlabel(), fig.axes[1].get_ylabel()
    ('p (rad/s)', 'energy E (J/kg)')
    """
    from .errors import ParameterError
    from .integrability.bifurcation import bifurcation

    disk = Disk.euler_toy() if disk is None else disk
    size = _check_size(size)
    if data is None:
        data = bifurcation(disk, points=points, units=units, dps=12)
    elif units is not None and _units_key(units) != _units_key(data.units):
        raise ParameterError("units", repr(units), f"the units of the data, {data.units!r}")
    with style():
        return _bifurcation_figure(data, size or (7.6, 3.9))


def _runs(rows):
    """Split a family's rows into runs of equal stability, joined across each change."""
    runs: list[list] = []
    for r in rows:
        if runs and runs[-1][-1].stable == r.stable:
            runs[-1].append(r)
        elif runs:
            runs.append([runs[-1][-1], r])  # the segment across the change takes r's style
        else:
            runs.append([r])
    return runs


def _bifurcation_figure(data, size: tuple[float, float]) -> Figure:
    from matplotlib.lines import Line2D

    disk = data.disk
    rate, energy = _pretty(data.unit("p")), _pretty(data.unit("energy"))
    fig, axes = new_figure(1, 2, size=size)
    ax_pq, ax_pe = axes[0, 0], axes[0, 1]
    black, blue = PALETTE[7], PALETTE[0]
    tilt_colors = [PALETTE[i] for i in (1, 2, 3, 4, 5)]
    fams: dict[tuple[str, str], list] = {}
    for r in data.rows:
        key = (r.family, r.theta if r.family == "circles" else "")
        fams.setdefault(key, []).append(r)

    def draw(rows, color, lw, unstable_ls):
        for run in _runs(rows):
            ls = "-" if run[-1].stable else unstable_ls
            p = [float(x.p) for x in run]
            for ax, y in (
                (ax_pq, [float(x.q) for x in run]),
                (ax_pe, [float(x.energy) for x in run]),
            ):
                ax.plot(p, y, color=color, lw=lw, ls=ls)

    handles, labels = [], []
    circle_keys = [k for k in fams if k[0] == "circles"]
    for i, key in enumerate(circle_keys):
        color = tilt_colors[i % len(tilt_colors)]
        draw(fams[key], color, 1.2, "--")
        deg = float(key[1]) * 180 / 3.141592653589793
        handles.append(Line2D([], [], color=color, lw=1.2))
        labels.append(f"circles at θ = {deg:.0f}°")
    if ("straight", "") in fams:
        draw(fams[("straight", "")], black, 2.4, ":")
        handles.append(Line2D([], [], color=black, lw=2.4))
        labels.append("straight rolling (b = 0)")
    if ("spinning", "") in fams:
        draw(fams[("spinning", "")], blue, 2.4, ":")
        handles.append(Line2D([], [], color=blue, lw=2.4))
        labels.append(
            "spinning about the vertical diameter"
            if disk.e == 0
            else "circles at the straight-rolling tilt"
        )
    rest, crit = data.points[0], data.points[1]
    for ax, yk in ((ax_pq, "q"), (ax_pe, "energy")):
        ax.plot(
            [float(rest.p)],
            [float(getattr(rest, yk))],
            marker="o",
            ms=7,
            mfc="white",
            mec=black,
            ls="none",
            zorder=5,
        )
        ax.plot(
            [float(crit.p)],
            [float(getattr(crit, yk))],
            marker="*",
            ms=12,
            color=PALETTE[4],
            mec=black,
            ls="none",
            zorder=5,
        )
    handles += [
        Line2D([], [], color="0.3", ls="-"),
        Line2D([], [], color="0.3", ls="--"),
        Line2D([], [], marker="o", mfc="white", mec=black, ls="none", ms=7),
        Line2D([], [], marker="*", color=PALETTE[4], mec=black, ls="none", ms=12),
    ]
    labels += [
        "stable, ω² > 0 (Lyapunov)",
        "unstable, ω² < 0 (dashed / dotted)",
        "rest at the straight-rolling tilt",
        f"critical rolling rate {PSI_DOT} = {float(crit.v0):.4g} {rate}",
    ]
    ax_pq.set(xlabel=axis_label("p", rate), ylabel=axis_label("q", rate))
    ax_pe.set(xlabel=axis_label("p", rate), ylabel=axis_label("energy E", energy))
    ax_pq.axhline(0, color="0.6", lw=0.6)
    ax_pq.axvline(0, color="0.6", lw=0.6)
    panel_letters([ax_pq, ax_pe])
    fig.suptitle(
        f"steady motions of {disk.name or repr(disk)} on the level sets of (p, q): "
        f"α = {disk.alpha}, β = {disk.beta}, e = {disk.e}",
        fontsize=9,
    )
    fig.legend(handles, labels, loc="outside lower center", ncol=3, frameon=False)
    return fig
