r"""The report: the verdicts of :mod:`.checks` as Markdown or JSON, and ``docs/paper-check.md``.

The count is honest: an entry is an equation, a constant, a coefficient or a statement of the
text that was checked, or else a definition with nothing to check, a repeat of another entry, or
a cross-check that is not in the paper (:data:`~.transcription.KINDS`); :func:`tally` says which.

Examples
--------
>>> from .checks import PaperEntry
>>> e = PaperEntry("(5)", r"\dot\theta = a", "verified", "definition", kind="definition")
>>> print(render_paper_report([e]).splitlines()[2])
| (5) | verified | `\dot\theta = a` | definition |  |  |
>>> print(tally([e]))  # doctest: +NORMALIZE_WHITESPACE
1 entry: 0 printed items checked, 0 right as printed and 0 slips;
1 definition with nothing to check: (5)
"""

from __future__ import annotations

import json
from dataclasses import asdict

from ..errors import ParameterError
from .checks import STATUSES, PaperEntry
from .transcription import KINDS, PAPER_TEXT, PSI_FROM

__all__ = ["CHECKED_KINDS", "paper_check_document", "render_paper_report", "tally"]

CHECKED_KINDS = ("equation", "constant", "coefficient", "statement")
"""Kinds of entries that carry a claim of the paper (not: definitions, repeats, cross-checks)."""

_PLURAL = {
    "equation": "equations",
    "constant": "constants",
    "coefficient": "coefficients",
    "statement": "statements",
    "definition": "definitions",
    "repeat": "repeats",
    "cross-check": "cross-checks",
}
_WHAT = {
    "definition": "with nothing to check",
    "repeat": "of another entry",
    "cross-check": "not in the paper",
}


def _n(count: int, kind: str) -> str:
    return f"{count} {kind if count == 1 else _PLURAL.get(kind, kind + 's')}"


def tally(entries: list[PaperEntry]) -> str:
    """One sentence counting the entries by kind and verdict.

    Printed items (equations, constants, coefficients, statements of the text) are counted apart
    from definitions (nothing to check), repeats and cross-checks that are not in the paper.
    """
    by_kind = {kd: [x for x in entries if x.kind == kd] for kd in KINDS}
    checked = [x for x in entries if x.kind in CHECKED_KINDS]
    right = sum(x.status == "verified" for x in checked)
    parts = [_n(len(by_kind[kd]), kd) for kd in CHECKED_KINDS if by_kind[kd]]
    slips = len(checked) - right
    head = f"{_n(len(entries), 'entry').replace('entrys', 'entries')}: "
    inner = f" ({', '.join(parts)})" if parts else ""
    text = (
        f"{head}{len(checked)} printed items checked{inner}, "
        f"{right} right as printed and {slips} {'slip' if slips == 1 else 'slips'}"
    )
    for kd in ("definition", "repeat", "cross-check"):
        if by_kind[kd]:
            labels = ", ".join(x.label for x in by_kind[kd])
            text += f"; {_n(len(by_kind[kd]), kd)} {_WHAT[kd]}: {labels}"
    return text


def render_paper_report(entries: list[PaperEntry], fmt: str = "markdown") -> str:
    r"""Render the entries as a Markdown table (with the corrected forms) or as JSON.

    Examples
    --------
    >>> e = PaperEntry("(21)", "b''=...", "verified", "symbolic", source="§2.5, line 417")
    >>> render_paper_report([e]).splitlines()[2]
    "| (21) | verified | `b''=...` | symbolic |  | §2.5, line 417 |"
    """
    if fmt == "json":
        from .. import __version__

        doc = {
            "meta": {
                "version": __version__,
                "source": "Cendra & Díaz, Regul. Chaotic Dyn. 12 (2007)",
                "source_text": PAPER_TEXT,
                "statuses": {s: sum(e.status == s for e in entries) for s in STATUSES},
                "kinds": {kd: sum(e.kind == kd for e in entries) for kd in KINDS},
                "tally": tally(entries),
            },
            "entries": [asdict(x) for x in entries],
        }
        return json.dumps(doc, indent=2, ensure_ascii=False) + "\n"
    if fmt != "markdown":
        raise ParameterError("fmt", fmt, "one of 'markdown', 'json'")
    lines = [
        "| eq. | status | printed (as read) | evidence | reading (OCR) | source |",
        "|---|---|---|---|---|---|",
    ]
    for x in entries:
        cells = [x.label, x.status, f"`{x.printed}`", x.evidence, x.reading, x.source]
        lines.append("| " + " | ".join(c.replace("|", "\\|") for c in cells) + " |")
    bad = [x for x in entries if x.status != "verified"]
    if bad:
        lines += ["", "## Corrections", ""]
        for x in bad:
            why = x.evidence.split("differs: ")[-1]
            lines.append(f"- **{x.label}** ({x.status}): `{x.corrected}`. {why}")
    counts = {st: sum(x.status == st for x in entries) for st in STATUSES}
    lines += ["", "Summary: " + ", ".join(f"{v} {k_}" for k_, v in counts.items()), ""]
    lines += [f"Count: {tally(entries)}.", ""]
    return "\n".join(lines)


def _result(entries: list[PaperEntry], bad: list[PaperEntry], listing: str) -> str:
    """The headline count: printed items right as printed and slips (not definitions etc.)."""
    checked = [x for x in entries if x.kind in CHECKED_KINDS]
    right = sum(x.status == "verified" for x in checked)
    rest = len(entries) - len(checked)
    return (
        f"{len(checked)} printed items checked, {right} right as printed and {len(bad)} not: "
        f"{listing}; the other {rest} entries (definitions, a repeat, a cross-check not in the "
        "paper) hold too, but are not counted as confirmations of the paper"
    )


def paper_check_document(entries: list[PaperEntry], dps: int = 50) -> str:
    """The text of ``docs/paper-check.md``: an introduction, the table and the corrections."""
    import sympy as sp

    from .. import __version__
    from ..equations import reduction

    bad = [x for x in entries if x.status != "verified"]
    listing = ", ".join(f"{x.label} ({x.status})" for x in bad) or "none"
    y_sign = "−y" if PSI_FROM < 0 else "+y"
    head = f"""# Machine check of the equations of Cendra & Díaz (2007)

Generated by `scripts/write_paper_check.py` (heundisk {__version__}); do not edit by hand.
Reproduce with `heundisk verify paper` (Markdown) or `heundisk verify paper --format json`.

Every entry below was transcribed from the OCR text of the paper (`{PAPER_TEXT}`; the
`source` column gives the section and the line; `printed` is the entry with the reading chosen
where the OCR is damaged) and compared with the derivation of `heundisk.equations`: the
Lagrangian of the rigid body, the rolling constraint derived from the zero velocity of the material
contact point, the Lagrange–d'Alembert equations, the reduction to θ, and the changes of variable.
A verdict is symbolic (a trigonometric normal form / `cancel` of a residual that must vanish) and
is confirmed numerically at random points at {dps} digits. The transcription is
`heundisk.paper.transcription`, the checks `heundisk.paper.checks`, this report
`heundisk.paper.report`.

**Result:** {_result(entries, bad, listing)}.

**Count:** {tally(entries)}.

Notes on the derivation beyond the printed equations:

- The rolling constraint derived from the rigid body is exactly the paper's (2), ẋ = ψ̇ r u.
- The text of §2.2 defines ψ as the angle from {y_sign} to A e₁, but its matrix A has
  A e₁ = +y at ψ = 0: the matrix implies ψ measured from **+y** (entry ψ (§2.2)). The equations
  of motion use the matrix, so nothing else changes; from −y, ψ would be shifted by π.
- The printed (19)–(20) divide by (β+1)cosθ − (e/2)sinθ, which vanishes at tanθ = 2(β+1)/e,
  inside (0, π/2) for every e > 0. The system (17)–(18) itself has determinant sin²θ·D/4 ≠ 0,
  so the explicit db/dθ, dv0/dθ of `heundisk.equations.reduction` (and of the generated
  `theta_rhs_np/_mp`) are regular on all of (0, π/2].
- (21) and the Heun form (24) are reproduced exactly for general α, β, e; an independent
  derivation by Kane's method (`sympy.physics.mechanics`) agrees at e = 0.
- The numerator of the prefactor of (9) is lost in the OCR text; see its reading.

"""
    dbdt, dv0dt = reduction.first_order_system()
    derived = f"""
## Derived forms to use instead of the implicit (19)–(20)

Dimensionless (M = r = 1; b = φ̇, v0 = ψ̇ as functions of θ, D = βe² + 4α(β+1)):

$$\\frac{{db}}{{d\\theta}} = {sp.latex(dbdt)}$$

$$\\frac{{dv_0}}{{d\\theta}} = {sp.latex(dv0dt)}$$

$$v_0(\\theta, b, b') = {sp.latex(reduction.v0_from_db().subs(reduction.db, sp.Symbol("b'")))}$$

Energy integral (E in units of M g r, time in units of √(r/g)):

$$\\dot\\theta^2 = {sp.latex(reduction.theta_dot_squared())}$$
"""
    return head + render_paper_report(entries, "markdown") + derived
