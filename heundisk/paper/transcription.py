r"""The transcription: the paper's equations as printed, with where they are printed.

This module is data. Each :class:`Printed` entry of :data:`PRINTED` is one equation, constant,
coefficient or statement of Cendra & Díaz (2007) as it stands in the shared OCR text of the paper
(``cendra-diaz-euler-disk.md``; its :class:`Source` gives the section and the line), in LaTeX,
with the reading chosen where the OCR is damaged and, for a slip of the paper, the corrected form.
The sympy forms of the printed equations are the module constants below (``P1`` … ``P24``,
``FROB_B1``, ``FROB_B2``, ``PSI_FROM``); :mod:`.checks` compares them with the derivation of
:mod:`heundisk.equations`, and :mod:`.report` renders the verdicts. Nothing here is derived.

Kinds (what an entry is, for an honest count): ``equation`` (a printed formula), ``constant``
(γ, δ and the exponents of (23)), ``coefficient`` (a printed Frobenius coefficient),
``statement`` (a claim of the text, checkable against a printed formula), ``definition`` (a
definition with nothing to check), ``repeat`` (printed again under another number) and
``cross-check`` (not in the paper: an independent check of the derivation).

Examples
--------
>>> e = entry("(19)")
>>> e.source
Source(section='§2.5', line=405)
>>> e.kind, e.corrected is not None
('equation', True)
>>> sorted({x.kind for x in PRINTED})
['coefficient', 'constant', 'cross-check', 'definition', 'equation', 'repeat', 'statement']
"""

from __future__ import annotations

from dataclasses import dataclass

import sympy as sp

from ..equations import kinematics as k
from ..equations import reduction, transforms
from ..errors import ParameterError

__all__ = [
    "KINDS",
    "PAPER_TEXT",
    "PRINTED",
    "PSI_FROM",
    "Printed",
    "Source",
    "entry",
]

PAPER_TEXT = "cendra-diaz-euler-disk.md"
"""The OCR text of the paper that the line numbers refer to (in the project's shared papers)."""

KINDS = ("equation", "constant", "coefficient", "statement", "definition", "repeat", "cross-check")


@dataclass(frozen=True)
class Source:
    """Where an entry is printed: the section and the line of :data:`PAPER_TEXT` (1-based)."""

    section: str
    line: int

    def __str__(self) -> str:
        return f"{self.section}, line {self.line}"


@dataclass(frozen=True)
class Printed:
    """One entry of the paper as printed.

    Attributes
    ----------
    label : str
        The paper's number, e.g. ``"(19)"``, or a name (``"(23) a1"``, ``"b2 u^1"``).
    latex : str
        The entry as printed (LaTeX-like transcription of the OCR text, reading applied).
    source : Source or None
        Where it is printed; None for a cross-check that is not in the paper.
    kind : str
        One of :data:`KINDS`.
    reading : str
        OCR ambiguities and the reading chosen, or ``""``.
    corrected : str or None
        For a slip of the paper: the corrected form.
    slip : str
        For a slip: what differs.
    """

    label: str
    latex: str
    source: Source | None
    kind: str
    reading: str = ""
    corrected: str | None = None
    slip: str = ""

    def __post_init__(self) -> None:
        if self.kind not in KINDS:
            raise ParameterError(f"kind of {self.label!r}", repr(self.kind), f"one of {KINDS}")


# -- the paper's symbols ---------------------------------------------------------------------------
I1, I3, M, r, g, e = k.I1, k.I3, k.M, k.r, k.g, k.e
alpha, beta, gamma, delta = k.alpha, k.beta, k.gamma, k.delta
th, ph = k.theta, k.phi
a, b, v0 = k.thetad, k.phid, k.psid  # a = θ̇, b = φ̇, v0 = ψ̇  (Eqs. 5-7)
ad, bd, v0d = k.thetadd, k.phidd, k.psidd
v11, v12, v11d, v12d = k.x1d, k.x2d, k.x1dd, k.x2dd  # v1 = ẋ
db, dv0 = reduction.db, reduction.dv0  # d b/dθ, d v0/dθ
bR, v0R = reduction.b, reduction.v0  # b, v0 as functions of θ (Eqs. 17-20)
s, c = sp.sin(th), sp.cos(th)
sf, cf = sp.sin(ph), sp.cos(ph)
uu, z, t = transforms.u, transforms.z, transforms.t
ANG = [th, ph]


# -- the printed forms, in sympy -------------------------------------------------------------------
_u_dot_v1d = -v11d * cf - v12d * sf  # <v̇1, u> with u = (-cos φ, -sin φ, 0)

P1 = (
    I3 * (v0d + bd * c - a * b * s)
    + M * r * _u_dot_v1d
    + M * r**2 * (bd * c - 2 * a * b * s)
    - M * e * r**2 * (bd * s + 2 * a * b * c) / 2
)
P2 = sp.Matrix([-v0 * r * cf, -v0 * r * sf])  # v1 = v0 r u with u = (-cos φ, -sin φ, 0)
P3 = (
    2 * (M * r**2 + I3 - I1) * a * b * s * c
    - (I1 * s**2 + (I3 + M * r**2) * c**2) * bd
    + M * r * c * (v11d * cf + v12d * sf)
    + I3 * (a * v0 * s - v0d * c)
    - M
    * r
    * e
    / 2
    * (
        r * e / 2 * (2 * a * b * s * c + bd * s**2)
        + s * (v11d * cf + v12d * sf)
        + 2 * r * a * b * (s**2 - c**2)
        - 2 * r * bd * s * c
    )
)
P4 = (
    (I1 - I3 - M * r**2) * b**2 * s * c
    - I3 * v0 * b * s
    - (I1 + M * r**2) * ad
    + M * r * s * (v12d * cf - v11d * sf)
    - M * g * r * c
    + M
    * r
    * e
    / 2
    * (
        r * e / 2 * b**2 * s * c
        + r * b**2 * (s**2 - c**2)
        + c * (v12d * cf - v11d * sf)
        + g * s
        - r * e * ad / 2
    )
)
_den1 = 4 * I1 * I3 + (4 * I1 + I3 * e**2) * M * r**2
_br10 = (
    4 * b * (3 * I1 - I3) * I3
    + b * (16 * I1 + (-4 + 3 * e**2) * I3) * M * r**2
    - 8 * I3 * (I3 + M * r**2) * v0 * c
    + b * I3 * (4 * I1 - 4 * I3 + (-4 + e**2) * M * r**2) * sp.cos(2 * th)
    + 4 * e * I3 * M * r**2 * (v0 + 2 * b * c) * s
)
_br9 = (
    e * b * I3 * M * r**2
    + b * (4 * I1 * (I3 + M * r**2) + I3 * (-2 * I3 + (-2 + e**2) * M * r**2)) * sp.cot(th)
    - 2 * I3 * (I3 + M * r**2) * v0 * sp.csc(th)
)
P8 = (
    -2 * e * b**2 * M * r**2 * sp.cos(2 * th)
    + 2 * (M * g * r * e - 2 * b * (I3 + M * r**2) * v0) * s
    + c
    * (
        -2 * M * r * (2 * g + b * e * r * v0)
        + b**2 * (4 * I1 - 4 * I3 + (-4 + e**2) * M * r**2) * s
    )
) / (4 * I1 + (4 + e**2) * M * r**2)
P9 = -2 * a / _den1 * _br9  # numerator "2a": see the reading
P10 = a * sp.csc(th) * _br10 / (2 * _den1)
P11 = (
    a
    * r
    * cf
    * (
        -2 * I3 * M * r**2 * e * (v0 + 2 * b * c)
        + 4 * I3 * (I3 + M * r**2) * v0 * sp.cot(th)
        - 2 * b * (4 * I1 * (I3 + M * r**2) + I3 * (-2 * I3 + (-2 + e**2) * M * r**2)) * sp.csc(th)
        + I3 * b * (4 * I1 - 4 * I3 + (-4 + e**2) * M * r**2) * s
    )
    + b * r * _den1 * v0 * sf
) / _den1
P12 = -(2 * b * r * _den1 * v0 * cf + a * r * sp.csc(th) * _br10 * sf) / (2 * _den1)

P14 = (
    (I3 + M * r**2) * v0d
    + ((I3 + M * r**2) * c - M * r**2 * e * s / 2) * bd
    - ((I3 + 2 * M * r**2) * s + M * r**2 * e * c) * a * b
)
P15 = (
    2
    * ((M * r**2 + I3 - I1 - M * r**2 * e**2 / 4) * s * c - M * r**2 * e * (s**2 - c**2) / 2)
    * a
    * b
    - (I1 * s**2 + (I3 + M * r**2) * c**2 + M * r**2 * e**2 * s**2 / 4 - M * r**2 * e * s * c) * bd
    - ((I3 + M * r**2) * c - M * r**2 * e * s / 2) * v0d
    + I3 * a * v0 * s
)
P16 = (
    ((I1 - I3 - M * r**2 + M * r**2 * e**2 / 4) * s * c + M * r**2 * e * (s**2 - c**2) / 2) * b**2
    - (I1 + M * r**2 + M * r**2 * e**2 / 4) * ad
    - (I3 + M * r**2) * b * v0 * s
    - M * g * r * c
    - M * r**2 * e * v0 * b * c / 2
    + M * g * r * e * s / 2
)
_cc = (beta + 1) * c - e * s / 2  # the divisor of (19)-(20)
_SS = alpha * s**2 + (beta + 1) * c**2 + e**2 * s**2 / 4 - e * s * c
_B1 = (beta + 2) * s + e * c
_B2 = 2 * ((1 + beta - alpha - e**2 / 4) * s * c - e * (s**2 - c**2) / 2)
P17 = (beta + 1) * dv0 + _cc * db - _B1 * bR
P18 = _cc * dv0 + _SS * db - _B2 * bR - beta * v0R * s
P19_rhs = _B1 / _cc * bR + (beta + 1) / _cc * dv0
P19_fix = _B1 / _cc * bR - (beta + 1) / _cc * dv0
P20_rhs = (
    (2 * (beta - alpha + 1 - e**2 / 4) * s * c - e * (s**2 - c**2)) / _cc * bR
    - _SS / _cc * db
    + beta * s / _cc * v0R
)
_D = beta * e**2 + 4 * alpha * (beta + 1)
P21_P = 3 * sp.cot(th)  # b'' = -P b' - Q b
P21_Q = -2 * ((2 + e**2) * beta + 4 * alpha * (beta + 1) + e * beta * sp.cot(th)) / _D
Pu_p = -uu / (1 + uu**2)
Pu_q = -2 * ((2 + e**2) * beta + 4 * alpha * (beta + 1) + e * beta * uu) / _D / (1 + uu**2) ** 2
P22_p = -(1 - 2 * z) / (2 * z * (1 - z))
P22_q = (gamma + delta * (1 - 2 * z) * sp.I) / (4 * z**2 * (1 - z) ** 2)
_R0 = sp.sqrt(sp.Rational(9, 16) - (gamma + delta * sp.I) / 4)
_R1 = sp.sqrt(sp.Rational(9, 16) - (gamma - delta * sp.I) / 4)
A1, A2 = sp.Rational(3, 4) + _R0, sp.Rational(3, 4) - _R0
B1e, B2e = sp.Rational(3, 4) + _R1, sp.Rational(3, 4) - _R1
C1, C2 = sp.Integer(0), sp.Integer(-2)
P24_p = (3 - t**2) / (t * (1 + t**2))
P24_q = -(4 * gamma * t - 2 * delta * t**2 + 2 * delta) / (t * (1 + t**2) ** 2)

# Frobenius coefficients printed in the Erratum (variable t = tan(θ/2), written u there)
Ca0, c2s = sp.symbols("Ca0 c2")  # C a0 (log coefficient) and the free constant c2
_G = gamma - 2 - delta**2
FROB_B1 = {
    1: sp.Rational(2, 3) * delta,
    2: gamma / 2 + delta**2 / 6,
    3: -sp.Rational(2, 9) * delta + sp.Rational(11, 45) * gamma * delta + delta**3 / 45,
}
FROB_B2 = {
    "log": Ca0,
    -2: Ca0 / (2 * _G),
    -1: -Ca0 * delta / _G,
    0: c2s,
    1: sp.Rational(2, 3) * delta * c2s - Ca0 * delta * (20 * gamma - 19 - 8 * delta**2) / (9 * _G),
    2: -sp.Rational(3, 8) * Ca0 * (gamma + delta**2 / 3)
    + (gamma + delta**2 / 3) * c2s / 2
    - Ca0 * (9 - 14 * delta**2 + 10 * delta**2 * gamma - 4 * delta**4) / (18 * _G),
}


PW = sp.Matrix([a * cf + v0 * s * sf, a * sf - v0 * cf * s, b + v0 * c])
PO = sp.Matrix(
    [
        -a * sp.sin(k.psi) + b * sp.cos(k.psi) * s,
        -a * sp.cos(k.psi) - b * s * sp.sin(k.psi),
        b * c + v0,
    ]
)
PL = (
    -M * g * r * s
    + (I1 + M * r**2 * e**2 / 4) * (a**2 + b**2 * s**2) / 2
    + M * (v11**2 + v12**2) / 2
    + M * r**2 * a**2 / 2
    + M * r**2 * b**2 * c**2 / 2
    + M * r * v11 * (a * s * sf - b * c * cf)
    - M * r * v12 * (a * cf * s + b * c * sf)
    + I3 * (b * c + v0) ** 2 / 2
    + M
    * r
    * e
    / 2
    * (v11 * (b * cf * s + a * sf * c) + v12 * (b * sf * s - a * c * cf) - b**2 * r * c * s)
    - M * g * r * e * c / 2
)


# ψ is measured "from the vector -y to the vector A e1 ... counterclockwise, as viewed from z"
# (§2.2, line 75): the sign of y in that sentence
PSI_FROM = -1

_LOST_DOT = "OCR lost the dots of v̇11, v̇12 (printed v11, v12); read as accelerations (dimensions)."

PRINTED: list[Printed] = [
    Printed(
        "A (§2.2)",
        r"A(\theta,\varphi,\psi)\in SO(3);\ A(0,\pi/2,\pi)=I;\ u=z\times y,\ u=(-\cos\varphi,-\sin\varphi,0)",
        Source("§2.2", 80),
        "equation",
        reading="The matrix A as printed; checked: orthogonal, det 1, identity at the stated initial position, and u = z × y with y = u × z, y_3 = sin θ > 0.",
    ),
    Printed(
        "ψ (§2.2)",
        r"\psi\text{ is the angle from the vector }-y\text{ to the vector }A\mathbf e_1\text{, counterclockwise as viewed from }z",
        Source("§2.2", 75),
        "statement",
        reading="The definition of the angle ψ in the text, checked against the printed matrix A: "
        "A e_1 = cos ψ y_0 + sin ψ (z × y_0) with y_0 the vector ψ is measured from.",
        corrected=r"\psi\text{ is the angle from the vector }+y\text{ to }A\mathbf e_1",
        slip="the sign of y: the printed matrix A has A e_1 = y at ψ = 0, so ψ is measured from "
        "+y (from -y it would be A e_1 = -y at ψ = 0, i.e. ψ shifted by π). The matrix, not the "
        "sentence, is what the equations of motion use.",
    ),
    Printed(
        "ω (§2.2)",
        r"\omega=(\dot\theta\cos\varphi+\dot\psi\sin\theta\sin\varphi,\ \dot\theta\sin\varphi-\dot\psi\cos\varphi\sin\theta,\ \dot\varphi+\dot\psi\cos\theta)",
        Source("§2.2", 93),
        "equation",
        reading=r"Derived from \hat\omega = \dot A A^{-1} (unsimplified).",
    ),
    Printed(
        "Ω (§2.2)",
        r"\Omega=(-\dot\theta\sin\psi+\dot\varphi\cos\psi\sin\theta,\ -\dot\theta\cos\psi-\dot\varphi\sin\theta\sin\psi,\ \dot\varphi\cos\theta+\dot\psi)",
        Source("§2.2", 99),
        "equation",
        reading=r"Derived from \hat\Omega = A^{-1}\dot A (unsimplified).",
    ),
    Printed(
        "L (§2.3)",
        r"L=-Mgr\sin\theta+\tfrac12(I_1+\tfrac14Mr^2e^2)(\dot\theta^2+\dot\varphi^2\sin^2\theta)+\tfrac12M\dot x^2+\tfrac12Mr^2\dot\theta^2+\tfrac12Mr^2\dot\varphi^2\cos^2\theta+Mr\dot x_1(\dot\theta\sin\theta\sin\varphi-\dot\varphi\cos\theta\cos\varphi)-Mr\dot x_2(\dot\theta\cos\varphi\sin\theta+\dot\varphi\cos\theta\sin\varphi)+\tfrac12I_3(\dot\varphi\cos\theta+\dot\psi)^2+\tfrac12Mre[\dot x_1(\dot\varphi\cos\varphi\sin\theta+\dot\theta\sin\varphi\cos\theta)+\dot x_2(\dot\varphi\sin\varphi\sin\theta-\dot\theta\cos\theta\cos\varphi)-\dot\varphi^2r\cos\theta\sin\theta]-\tfrac12Mgre\cos\theta",
        Source("§2.3", 234),
        "equation",
        reading="Unnumbered Lagrangian of §2.3 (second form); compared with T - V of the rigid body, T = ½I1|ż|² + ½I3(Ω³)² + ½M|dw̃/dt|², unsimplified.",
    ),
    Printed(
        "(1)",
        r"I_3(\dot v_0+\ddot\varphi\cos\theta-\dot\theta\dot\varphi\sin\theta)+Mr\langle\dot v_1,u\rangle+Mr^2(\ddot\varphi\cos\theta-2\dot\theta\dot\varphi\sin\theta)-\tfrac12 Mer^2(\ddot\varphi\sin\theta+2\dot\theta\dot\varphi\cos\theta)=0",
        Source("§2.3", 326),
        "equation",
        reading=r"The numbered (1) prints v_0 without its dot; the same equation displayed just before it has \dot v_0. Read \dot v_0. v_1 = \dot x free (not yet constrained).",
    ),
    Printed(
        "(2)",
        r"v_0\, r\, u = v_1",
        Source("§2.3", 328),
        "equation",
        reading="Compared with the rolling constraint derived from the zero velocity of the material rim point at the contact.",
    ),
    Printed(
        "(3)",
        r"2(Mr^2+I_3-I_1)\dot\theta\dot\varphi\sin\theta\cos\theta-(I_1\sin^2\theta+(I_3+Mr^2)\cos^2\theta)\ddot\varphi+Mr\cos\theta(\dot v_{11}\cos\varphi+\dot v_{12}\sin\varphi)+I_3(\dot\theta v_0\sin\theta-\dot v_0\cos\theta)-\tfrac12Mre(\tfrac12re(2\dot\theta\dot\varphi\sin\theta\cos\theta+\ddot\varphi\sin^2\theta)+\sin\theta(\dot v_{11}\cos\varphi+\dot v_{12}\sin\varphi)+2r\dot\theta\dot\varphi(\sin^2\theta-\cos^2\theta)-2r\ddot\varphi\sin\theta\cos\theta)=0",
        Source("§2.3", 329),
        "equation",
        reading=_LOST_DOT,
    ),
    Printed(
        "(4)",
        r"(I_1-I_3-Mr^2)\dot\varphi^2\sin\theta\cos\theta-I_3v_0\dot\varphi\sin\theta-(I_1+Mr^2)\ddot\theta+Mr\sin\theta(\dot v_{12}\cos\varphi-\dot v_{11}\sin\varphi)-Mgr\cos\theta+\tfrac12Mre(\tfrac12re\dot\varphi^2\sin\theta\cos\theta+r\dot\varphi^2(\sin^2\theta-\cos^2\theta)+\cos\theta(\dot v_{12}\cos\varphi-\dot v_{11}\sin\varphi)+g\sin\theta-\tfrac12re\ddot\theta)=0",
        Source("§2.3", 333),
        "equation",
        reading=_LOST_DOT,
    ),
    Printed(
        "(5)",
        r"\dot\theta = a",
        Source("§2.4", 347),
        "definition",
        reading="Definition of a; nothing to check.",
    ),
    Printed(
        "(6)",
        r"\dot\varphi = b",
        Source("§2.4", 348),
        "definition",
        reading="Definition of b; nothing to check.",
    ),
    Printed(
        "(7)",
        r"\dot\psi = v_0",
        Source("§2.4", 349),
        "definition",
        reading="Definition of v_0 (the rolling rate ψ̇, the generator of the SO(2) symmetry).",
    ),
    Printed(
        "(8)",
        r"\dot a=\frac{-2eb^2Mr^2\cos2\theta+2(Mgre-2b(I_3+Mr^2)v_0)\sin\theta+\cos\theta(-2Mr(2g+berv_0)+b^2(4I_1-4I_3+(-4+e^2)Mr^2)\sin\theta)}{4I_1+(4+e^2)Mr^2}",
        Source("§2.4", 350),
        "equation",
        reading=r"The equation number (8) is printed one line low, on the \dot b line; the last line of \dot a is displaced into the numerator of \dot b's fraction.",
    ),
    Printed(
        "(9)",
        r"\dot b=-\frac{2a}{4I_1I_3+(4I_1+I_3e^2)Mr^2}\big(ebI_3Mr^2+b(4I_1(I_3+Mr^2)+I_3(-2I_3+(-2+e^2)Mr^2))\cot\theta-2I_3(I_3+Mr^2)v_0\csc\theta\big)",
        Source("§2.4", 356),
        "equation",
        reading=r"The numerator of the prefactor is lost in the OCR (its place holds the last line of (8)). Read 2a: \dot b must be a multiple of a (Eqs. (14)-(15) have no term free of \dot\theta), and 2a is the only constant multiple consistent with the printed (17)-(18), which the paper says follow from (8)-(10); with 'a' alone (9) would be off by a factor 2. The bracket, which carries the content, is checked as printed.",
    ),
    Printed(
        "(10)",
        r"\dot v_0=\frac{a\csc\theta}{8I_1I_3+2(4I_1+I_3e^2)Mr^2}\big(4b(3I_1-I_3)I_3+b(16I_1+(-4+3e^2)I_3)Mr^2-8I_3(I_3+Mr^2)v_0\cos\theta+bI_3(4I_1-4I_3+(-4+e^2)Mr^2)\cos2\theta+4eI_3Mr^2(v_0+2b\cos\theta)\sin\theta\big)",
        Source("§2.4", 358),
        "equation",
    ),
    Printed(
        "(11)",
        r"\dot v_{11}=\frac{1}{4I_1I_3+(4I_1+I_3e^2)Mr^2}\big(ar\cos\varphi(-2I_3Mr^2e(v_0+2b\cos\theta)+4I_3(I_3+Mr^2)v_0\cot\theta-2b(4I_1(I_3+Mr^2)+I_3(-2I_3+(-2+e^2)Mr^2))\csc\theta+I_3b(4I_1-4I_3+(-4+e^2)Mr^2)\sin\theta)+br(4I_1I_3+(4I_1+I_3e^2)Mr^2)v_0\sin\varphi\big)",
        Source("§2.4", 361),
        "equation",
        reading=r"Label printed v_{\dot{11}}; read \dot v_{11} = \ddot x_1.",
    ),
    Printed(
        "(12)",
        r"\dot v_{12}=-\frac{1}{8I_1I_3+2(4I_1+I_3e^2)Mr^2}\big(2br(4I_1I_3+(4I_1+I_3e^2)Mr^2)v_0\cos\varphi+ar\csc\theta(\dots\text{ bracket of (10) }\dots)\sin\varphi\big)",
        Source("§2.4", 364),
        "equation",
        reading=r"Label printed v_{12} (dot lost); read \dot v_{12} = \ddot x_2.",
    ),
    Printed(
        "Kane e=0 vs (8)-(10)",
        r"\ddot\theta,\ddot\varphi,\ddot\psi\text{ of the thin rolling disc by Kane's method}",
        None,
        "cross-check",
        reading="Independent cross-check (sympy.physics.mechanics, yaw/lean/spin coordinates, contact point at rest) mapped by θ = π/2 - q2, φ = q1 + π, ψ = q3; the map is checked on the symmetry axis and on ω.",
    ),
    Printed(
        "(13)",
        r"v_0\, r\, u = v_1",
        Source("§2.5", 378),
        "repeat",
        reading="Same as (2).",
    ),
    Printed(
        "(14)",
        r"(I_3+Mr^2)\dot v_0+((I_3+Mr^2)\cos\theta-\tfrac12Mr^2e\sin\theta)\ddot\varphi-((I_3+2Mr^2)\sin\theta+Mr^2e\cos\theta)\dot\theta\dot\varphi=0",
        Source("§2.5", 379),
        "equation",
    ),
    Printed(
        "(15)",
        r"2((Mr^2+I_3-I_1-\tfrac14Mr^2e^2)\sin\theta\cos\theta-\tfrac12Mr^2e(\sin^2\theta-\cos^2\theta))\dot\theta\dot\varphi-(I_1\sin^2\theta+(I_3+Mr^2)\cos^2\theta+\tfrac14Mr^2e^2\sin^2\theta-Mr^2e\sin\theta\cos\theta)\ddot\varphi-((I_3+Mr^2)\cos\theta-\tfrac12Mr^2e\sin\theta)\dot v_0+I_3\dot\theta v_0\sin\theta=0",
        Source("§2.5", 381),
        "equation",
    ),
    Printed(
        "(16)",
        r"((I_1-I_3-Mr^2+\tfrac14Mr^2e^2)\sin\theta\cos\theta+\tfrac12Mr^2e(\sin^2\theta-\cos^2\theta))\dot\varphi^2-(I_1+Mr^2+\tfrac14Mr^2e^2)\ddot\theta-(I_3+Mr^2)\dot\varphi v_0\sin\theta-Mgr\cos\theta-\tfrac12Mr^2ev_0\dot\varphi\cos\theta+\tfrac12Mgre\sin\theta=0",
        Source("§2.5", 384),
        "equation",
    ),
    Printed(
        "(17)",
        r"(\beta+1)v_0'+((\beta+1)\cos\theta-\tfrac12e\sin\theta)b'-((\beta+2)\sin\theta+e\cos\theta)b=0",
        Source("§2.5", 394),
        "equation",
        reading=r"Derived: (14) divided by M r^2 \dot\theta, with \ddot\varphi = \dot\theta b'.",
    ),
    Printed(
        "(18)",
        r"((\beta+1)\cos\theta-\tfrac12e\sin\theta)v_0'+(\alpha\sin^2\theta+(\beta+1)\cos^2\theta+\tfrac14e^2\sin^2\theta-e\sin\theta\cos\theta)b'-2((1+\beta-\alpha-\tfrac14e^2)\sin\theta\cos\theta-\tfrac12e(\sin^2\theta-\cos^2\theta))b-\beta v_0\sin\theta=0",
        Source("§2.5", 395),
        "equation",
        reading=r"Numbered (18) only; the line without a number is (17). Derived: the φ equation divided by M r^2 \dot\theta.",
    ),
    Printed(
        "(19)",
        r"b'=\frac{(\beta+2)\sin\theta+e\cos\theta}{(\beta+1)\cos\theta-\frac12e\sin\theta}b+\frac{\beta+1}{(\beta+1)\cos\theta-\frac12e\sin\theta}v_0'",
        Source("§2.5", 405),
        "equation",
        corrected=r"b'=\frac{(\beta+2)\sin\theta+e\cos\theta}{(\beta+1)\cos\theta-\frac12e\sin\theta}b-\frac{\beta+1}{(\beta+1)\cos\theta-\frac12e\sin\theta}v_0'",
        slip="sign of the v_0' term (it is (17) solved for b'); also, like (20), it divides by (β+1)cosθ - (e/2)sinθ, which vanishes at tanθ = 2(β+1)/e inside (0, π/2) for e > 0 — use the explicit solution (det = sin²θ D/4 ≠ 0) instead.",
    ),
    Printed(
        "(20)",
        r"v_0'=\frac{2(\beta-\alpha+1-\frac14e^2)\sin\theta\cos\theta-e(\sin^2\theta-\cos^2\theta)}{c}b-\frac{\alpha\sin^2\theta+(\beta+1)\cos^2\theta+\frac14e^2\sin^2\theta-e\sin\theta\cos\theta}{c}b'+\frac{\beta\sin\theta}{c}v_0,\quad c=(\beta+1)\cos\theta-\tfrac12e\sin\theta",
        Source("§2.5", 406),
        "equation",
        reading="Correct as an identity on solutions, but singular where c = 0 (tanθ = 2(β+1)/e, inside (0, π/2) for e > 0); (19)-(20) are an implicit pair.",
    ),
    Printed(
        "(21)",
        r"b''=-3\cot\theta\,b'+\frac{2((2+e^2)\beta+4\alpha(\beta+1)+e\beta\cot\theta)}{\beta e^2+4\alpha(\beta+1)}b",
        Source("§2.5", 417),
        "equation",
    ),
    Printed(
        "γ, δ (after 22)",
        r"\gamma=\frac{2(2+e^2)\beta+8\alpha(\beta+1)}{\beta e^2+4\alpha(\beta+1)},\ \delta=\frac{2\beta e}{\beta e^2+4\alpha(\beta+1)}",
        Source("§2.5", 438),
        "constant",
        reading="Compared with -Q(θ) of the derived (21) = γ + δ cot θ (the constant and the cot θ parts read off the derived coefficient).",
    ),
    Printed(
        "(21u)",
        r"\frac{d^2b}{du^2}-\frac{u}{1+u^2}\frac{db}{du}-\frac{2((2+e^2)\beta+4\alpha(\beta+1)+e\beta u)}{\beta e^2+4\alpha(\beta+1)}\frac{1}{(1+u^2)^2}b=0,\quad u=\cot\theta",
        Source("§2.5", 424),
        "equation",
        reading="Unnumbered equation between (21) and (22). Compared after writing 2((2+e^2)β+4α(β+1))/D = γ and 2eβ/D = δ.",
    ),
    Printed(
        "(22)",
        r"\frac{d^2b}{dz^2}-\frac{1-2z}{2z(1-z)}\frac{db}{dz}+\frac{\gamma+\delta(1-2z)i}{4z^2(1-z)^2}b=0,\quad z=\frac{1+iu}{2}",
        Source("§2.5", 431),
        "equation",
    ),
    Printed(
        "(23)",
        "z^2(z-1)^2b''+((1-a_1-a_2)z(z-1)^2+(1-b_1-b_2)z^2(z-1))b'+(a_1a_2(1-z)+b_1b_2z+c_1c_2z(z-1))b=0",
        Source("§2.5", 445),
        "equation",
        reading="With the printed a1..c2 substituted (the 'y' in 'c_1 = 0 y c_2 = -2' is Spanish 'and').",
    ),
    Printed(
        "(23) a1",
        r"a_1=\tfrac34+\sqrt{\tfrac9{16}-\tfrac{\gamma+\delta i}4}",
        Source("§2.5", 450),
        "constant",
        reading="Checked as a root of the derived indicial equation at z = 0.",
    ),
    Printed(
        "(23) a2",
        r"a_2=\tfrac34-\sqrt{\tfrac9{16}-\tfrac{\gamma+\delta i}4}",
        Source("§2.5", 450),
        "constant",
    ),
    Printed(
        "(23) b1",
        r"b_1=\tfrac34+\sqrt{\tfrac9{16}-\tfrac{\gamma-\delta i}4}",
        Source("§2.5", 450),
        "constant",
        reading="Exponents at z = 1.",
    ),
    Printed(
        "(23) b2",
        r"b_2=\tfrac34-\sqrt{\tfrac9{16}-\tfrac{\gamma-\delta i}4}",
        Source("§2.5", 453),
        "constant",
    ),
    Printed(
        "(23) c1",
        "c_1=0",
        Source("§2.5", 453),
        "constant",
        reading="Exponents at z = ∞ in the convention b ~ z^{-c}.",
    ),
    Printed(
        "(23) c2",
        "c_2=-2",
        Source("§2.5", 453),
        "constant",
    ),
    Printed(
        "(23) 2F1",
        r"b=z^{a_1}(1-z)^{b_1}f,\ f={}_2F_1(a,b;c;x)\text{ or }kx^{1-c}{}_2F_1(a+1-c,b+1-c;2-c;x),\ a=a_1+b_1+c_1,\ b=a_1+b_1+c_2,\ c=1+a_1-a_2",
        Source("§2.5", 456),
        "equation",
        corrected=r"f={}_2F_1(a,b;c;z)\text{ or }z^{1-c}{}_2F_1(a+1-c,b+1-c;2-c;z)",
        slip="the argument is printed x; it must be z (the parameters a, b, c are right).",
    ),
    Printed(
        "(24)",
        r"b''+\frac{3-u^2}{u(1+u^2)}b'-\frac{4\gamma u-2\delta u^2+2\delta}{u(1+u^2)^2}b=0,\quad u=\tan(\theta/2)",
        Source("§2.5, Erratum", 463),
        "equation",
        reading="The Erratum introduces the variable as z = tan(θ/2) but writes the equation and the series in u (not the u = cot θ of (22)); read u = tan(θ/2).",
    ),
    Printed(
        "b1 u^1",
        r"\frac23\delta",
        Source("§2.5, Erratum", 470),
        "coefficient",
        reading="Coefficient of u^n in b1/a0, u = tan(θ/2). Every Frobenius entry is checked twice: against the series of the derived (24) computed here, and against the recurrence of the solver (heundisk.frobenius; for b2 in its normalisation C a0 = 2(γ-2-δ²), c2 = 0).",
    ),
    Printed(
        "b1 u^2",
        r"\frac12\gamma+\frac16\delta^2",
        Source("§2.5, Erratum", 470),
        "coefficient",
    ),
    Printed(
        "b1 u^3",
        r"-\frac29\delta+\frac{11}{45}\gamma\delta+\frac1{45}\delta^3",
        Source("§2.5, Erratum", 470),
        "coefficient",
    ),
    Printed(
        "b2 u^-2",
        r"\frac{Ca_0}{2(\gamma-2-\delta^2)}",
        Source("§2.5, Erratum", 478),
        "coefficient",
        reading="b2 = C a0 b1 ln u + Σ d_m u^m; C a0 is the log coefficient and c2 the free "
        "constant term, as printed.",
    ),
    Printed(
        "b2 u^-1",
        r"-\frac{Ca_0\delta}{\gamma-2-\delta^2}",
        Source("§2.5, Erratum", 478),
        "coefficient",
    ),
    Printed(
        "b2 u^0",
        "c_2",
        Source("§2.5, Erratum", 478),
        "coefficient",
    ),
    Printed(
        "b2 u^1",
        r"\frac23\delta c_2-\frac{Ca_0\delta(20\gamma-19-8\delta^2)}{9(\gamma-2-\delta^2)}",
        Source("§2.5, Erratum", 478),
        "coefficient",
    ),
    Printed(
        "b2 u^2",
        r"-\frac38Ca_0(\gamma+\frac13\delta^2)+\frac12(\gamma+\frac13\delta^2)c_2-\frac{Ca_0(9-14\delta^2+10\delta^2\gamma-4\delta^4)}{18(\gamma-2-\delta^2)}",
        Source("§2.5, Erratum", 479),
        "coefficient",
    ),
    Printed(
        "Liouvillian (§4)",
        r"\text{in the case of the planar disk, for physical realistic examples the solution "
        r"cannot be written in terms of Liouvillean functions}",
        Source("§4", 491),
        "statement",
        reading="The acknowledgement's observation (attributed to A. J. Maciejewski), read as: for "
        "a planar disk (e = 0) with positive moments of inertia, Eq. (21) has no Liouvillian "
        "solution. Decided by Kimura's theorem on (23) (heundisk.integrability.kimura; proof in "
        "docs/integrability.md); the identity the proof rests on, gamma - 2 - delta^2 = "
        "16 alpha beta (beta + 1)/D^2, is the residual.",
    ),
]
"""Every entry, in the order of the paper."""


def entry(label: str) -> Printed:
    """The entry of :data:`PRINTED` with this label.

    Raises
    ------
    ParameterError
        If there is none.
    """
    for x in PRINTED:
        if x.label == label:
            return x
    raise ParameterError("label", repr(label), "the label of an entry, e.g. (19)")
