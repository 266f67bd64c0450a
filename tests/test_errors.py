"""The exception hierarchy: every exception heundisk defines lives in errors.py under
HeundiskError, and heundisk raises no bare built-in exception a user can reach."""

import ast
import builtins
import inspect
from pathlib import Path

import pytest

import heundisk
from heundisk import errors

PACKAGE = Path(heundisk.__file__).parent
BUILTIN_EXCEPTIONS = {
    name
    for name, obj in vars(builtins).items()
    if isinstance(obj, type) and issubclass(obj, BaseException)
}
# The built-in raises that stay, each for a reason (file, exception):
KEPT = {
    # the module __getattr__ protocol (heundisk.motion's keeps the deprecated MotionState)
    ("__init__.py", "AttributeError"),
    ("motion/__init__.py", "AttributeError"),
    # `python -m heundisk`: the CLI's exit status
    ("__main__.py", "SystemExit"),
    # to_pandas without pandas installed: the Python convention for a missing optional
    # dependency (the one to_pandas of every result, in the result protocol)
    ("results.py", "ImportError"),
    # the exact tilt parser's internal signals (a degree above the cap, a division by zero, an
    # unsupported node), caught in tilt._read and re-raised as one ParameterError
    ("tilt.py", "OverflowError"),
    ("tilt.py", "ZeroDivisionError"),
    ("tilt.py", "ValueError"),
}


def _modules():
    for path in sorted(PACKAGE.rglob("*.py")):
        yield path.relative_to(PACKAGE).as_posix(), ast.parse(path.read_text(encoding="utf-8"))


def _raised_builtins(tree):
    for node in ast.walk(tree):
        if isinstance(node, ast.Raise) and node.exc is not None:
            exc = node.exc.func if isinstance(node.exc, ast.Call) else node.exc
            if isinstance(exc, ast.Name) and exc.id in BUILTIN_EXCEPTIONS:
                yield exc.id, node.lineno


def test_no_bare_builtin_exception_is_raised():
    found = [
        f"{rel}:{line} raises {name}"
        for rel, tree in _modules()
        for name, line in _raised_builtins(tree)
        if (rel, name) not in KEPT
    ]
    assert not found, "\n".join(found)


def test_the_walk_finds_a_bare_raise():
    # the check above can fail: the same walk on a module that raises a bare ValueError
    tree = ast.parse("def f():\n    raise ValueError('x')\n")
    assert list(_raised_builtins(tree)) == [("ValueError", 2)]


def _exception_classes(tree, known):
    """Names of the classes a module defines whose bases include an exception class."""
    out = []
    for node in ast.walk(tree):
        if isinstance(node, ast.ClassDef):
            bases = {getattr(b, "id", getattr(b, "attr", "")) for b in node.bases}
            if bases & known:
                out.append(node.name)
    return out


def test_every_exception_class_lives_in_errors_py():
    known = BUILTIN_EXCEPTIONS | set(errors.__all__)
    stray = [
        f"{rel}: {name}"
        for rel, tree in _modules()
        if rel != "errors.py"
        for name in _exception_classes(tree, known)
    ]
    assert not stray, stray
    stray_tree = ast.parse("class Oops(ParameterError):\n    pass\n")
    assert _exception_classes(stray_tree, known) == ["Oops"]


def test_every_class_in_errors_derives_from_heundisk_error():
    classes = [obj for _, obj in inspect.getmembers(errors, inspect.isclass)]
    mine = [c for c in classes if c.__module__ == errors.__name__]
    assert sorted(c.__name__ for c in mine) == sorted(errors.__all__)
    for c in mine:
        assert issubclass(c, errors.HeundiskError), c


def test_the_old_public_locations_still_export_the_same_classes():
    from heundisk import steady
    from heundisk.methods import base

    assert steady.NoSteadyMotionError is errors.NoSteadyMotionError
    assert base.UnresolvedValue is errors.UnresolvedValue


def test_a_failed_derivation_check_is_an_internal_error():
    from heundisk.paper import transcription

    with pytest.raises(errors.ParameterError, match="label"):
        transcription.entry("(no such label)")
    assert issubclass(errors.DerivationError, RuntimeError)
    assert not issubclass(errors.DerivationError, errors.ParameterError)


def test_agreement_names_its_parameter():
    from heundisk import Disk, solve
    from heundisk.verify import agreement

    t = solve(Disk.thin(), ["pi/6"], dps=10)
    with pytest.raises(errors.ParameterError, match="tables must satisfy at least two tables"):
        agreement({"heun": t}, 10)
