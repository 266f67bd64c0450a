"""Every generated module records the digest of the derivation it was written from.

The slow tests (``test_numeric_module_is_current``, ``test_generated_force_module_is_current``,
``test_generated_closed_forms_are_current``) regenerate each file and compare it byte for byte;
these fast ones catch the commonest way a generated file goes stale (the derivation edited, the
file not regenerated) without running sympy.
"""

import shutil

import pytest

from heundisk.equations import stamp
from heundisk.equations.codegen import NUMERIC_PATH
from heundisk.equations.forces import NUMERIC_PATH as FORCES_PATH
from heundisk.equations.steady import CLOSED_FORMS_PATH
from heundisk.equations.transforms import RIEMANN_PATH

GENERATED = {
    "scripts/generate_numeric.py": NUMERIC_PATH,
    "scripts/generate_numeric_forces.py": FORCES_PATH,
    "heundisk.equations.steady.write_closed_forms()": CLOSED_FORMS_PATH,
    "scripts/generate_riemann.py": RIEMANN_PATH,
}


@pytest.mark.parametrize("how", list(GENERATED))
def test_generated_module_records_the_current_derivation(how):
    path = GENERATED[how]
    recorded, current = stamp.recorded_digest(path), stamp.derivation_digest()
    assert recorded == current, f"{path.name}: recorded {recorded}, now {current}: run {how}"


def test_the_generated_modules_are_not_sources_of_the_derivation():
    names = {p.name for p in stamp.derivation_sources()}
    assert "codegen.py" in names and "stamp.py" in names and "motion.py" in names
    assert not names & {"_numeric.py", "_numeric_forces.py", "_riemann.py"}


def test_an_edit_of_the_derivation_changes_the_digest(tmp_path, monkeypatch):
    # the check can fail: a copy of the equations package with one comment added to a
    # derivation module has another digest, so every generated file would be reported stale
    copy = tmp_path / "equations"
    shutil.copytree(stamp._HERE, copy, ignore=shutil.ignore_patterns("__pycache__"))
    monkeypatch.setattr(stamp, "_HERE", copy)
    before = stamp.derivation_digest()
    assert before == stamp.recorded_digest(NUMERIC_PATH)
    with open(copy / "kinematics.py", "a", encoding="utf-8") as f:
        f.write("# an edit\n")
    assert stamp.derivation_digest() != before
    # and an edit of a generated file alone does not (it is not a source)
    monkeypatch.setattr(stamp, "_HERE", tmp_path / "again")
    shutil.copytree(copy, tmp_path / "again")
    after = stamp.derivation_digest()
    with open(tmp_path / "again" / "_numeric.py", "a", encoding="utf-8") as f:
        f.write("# an edit\n")
    assert stamp.derivation_digest() == after


def test_a_file_without_a_digest_records_none(tmp_path):
    p = tmp_path / "x.py"
    p.write_text('"""nothing"""\n')
    assert stamp.recorded_digest(p) is None
