"""The derivation's fingerprint, written into every generated module.

Regenerating ``_numeric.py``, ``_numeric_forces.py``, ``_riemann.py`` and
``heundisk/steady/_closed_forms.py`` means re-deriving the equations with sympy (minutes in
all), so the default test suite
cannot afford to compare each generated file with a fresh derivation (those comparisons are
``slow`` tests). What it can afford is this: every generated file ends with the SHA-256 of the
derivation's source files (the modules of :mod:`heundisk.equations` that are not generated) as
they were when it was written. A fast test recomputes the digest; an edit of the derivation
without regeneration changes it, and the test fails. The digest says *when* a generated file
was written, not *that* it is right: the slow tests decide that.

Examples
--------
>>> from heundisk.equations.stamp import derivation_digest, recorded_digest
>>> from heundisk.equations.codegen import NUMERIC_PATH
>>> recorded_digest(NUMERIC_PATH) == derivation_digest()
True
"""

from __future__ import annotations

import hashlib
import re
from pathlib import Path

__all__ = ["GENERATED_MARK", "derivation_digest", "digest_line", "recorded_digest"]

GENERATED_MARK = "GENERATED, do not edit"

_HERE = Path(__file__).resolve().parent
_LINE = "# derivation sources sha256: {}\n"
_PATTERN = re.compile(r"^# derivation sources sha256: ([0-9a-f]{64})$", re.MULTILINE)


def derivation_sources() -> list[Path]:
    """The derivation's source files: ``heundisk/equations/*.py`` without the generated ones."""
    files = sorted(_HERE.glob("*.py"))
    return [p for p in files if GENERATED_MARK not in p.read_text(encoding="utf-8")[:300]]


def derivation_digest() -> str:
    """SHA-256 (hex) over the names and contents of :func:`derivation_sources`.

    Line endings are normalised, so that a checkout with CRLF endings gives the same digest.
    """
    h = hashlib.sha256()
    for p in derivation_sources():
        h.update(p.name.encode())
        h.update(b"\0")
        h.update(p.read_text(encoding="utf-8").replace("\r\n", "\n").encode())
        h.update(b"\0")
    return h.hexdigest()


def digest_line() -> str:
    """The last line of a generated module: the current :func:`derivation_digest`."""
    return _LINE.format(derivation_digest())


def recorded_digest(path: Path) -> str | None:
    """The digest a generated module records (None if it records none)."""
    m = _PATTERN.search(Path(path).read_text(encoding="utf-8"))
    return m.group(1) if m else None
