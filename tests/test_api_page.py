"""The API page (docs/api.rst) lists every public name and no private one.

Fast: the page is parsed, not built (``tests/test_docs.py`` builds it with Sphinx, marked slow).
A name counts as listed when an autodoc directive names it, names it in its ``:members:``, or
is an ``automodule`` with a bare ``:members:`` whose ``__all__`` holds it (what autodoc
documents). A public name re-exported elsewhere (``heundisk.Table`` is
``heundisk.solving.table.Table``) is listed when the object it names is.
"""

from __future__ import annotations

import importlib
import inspect
import re
from pathlib import Path
from types import ModuleType

import pytest

ROOT = Path(__file__).resolve().parent.parent
API = ROOT / "docs" / "api.rst"

#: The modules whose every ``__all__`` name the page must list (issue 19).
PUBLIC_MODULES = (
    "heundisk",
    "heundisk.motion",
    "heundisk.steady",
    "heundisk.methods",
    "heundisk.units",
    "heundisk.integrability",
    "heundisk.heun",
    "heundisk.results",
)

#: The results a user holds: each, and each of its public methods and properties, is listed.
RESULT_TYPES = (
    "heundisk.solving.table.Table",
    "heundisk.solving.table.Float64Table",
    "heundisk.motion.TimeSeries",
    "heundisk.motion.MotionSummary",
    "heundisk.steady.SteadyMotion",
    "heundisk.integrability.Integrals",
    "heundisk.integrability.KimuraVerdict",
    "heundisk.steady.SteadyMotions",
)

_DIRECTIVE = re.compile(r"^\.\. auto(\w+):: (\S+)\s*$")
_OPTION = re.compile(r"^   :([\w-]+):(.*)$")


def directives(text: str) -> list[tuple[str, str, dict[str, str]]]:
    """(kind, target, options) of every autodoc directive; an option may continue on lines
    indented deeper than the option itself."""
    out: list[tuple[str, str, dict[str, str]]] = []
    lines = text.splitlines()
    i = 0
    while i < len(lines):
        m = _DIRECTIVE.match(lines[i])
        i += 1
        if not m:
            continue
        options: dict[str, str] = {}
        last = None
        while i < len(lines) and lines[i].startswith("   ") and lines[i].strip():
            o = _OPTION.match(lines[i])
            if o:
                last = o.group(1)
                options[last] = o.group(2).strip()
            elif last is not None and lines[i].startswith("      "):
                options[last] += " " + lines[i].strip()
            i += 1
        out.append((m.group(1), m.group(2), options))
    return out


def resolve(dotted: str) -> object:
    """The object a dotted name imports as (the longest importable module, then attributes)."""
    parts = dotted.split(".")
    for k in range(len(parts), 0, -1):
        try:
            obj: object = importlib.import_module(".".join(parts[:k]))
        except ImportError:
            continue
        for attr in parts[k:]:
            obj = getattr(obj, attr)
        return obj
    raise ImportError(dotted)


def listed_names(text: str) -> set[str]:
    """Every dotted name the page documents."""
    names: set[str] = set()
    for kind, target, options in directives(text):
        names.add(target)
        if "members" not in options:
            continue
        members = [m.strip() for m in options["members"].split(",") if m.strip()]
        if not members:  # bare :members: autodoc takes __all__ (or the public attributes)
            obj = resolve(target)
            if kind == "module":
                assert isinstance(obj, ModuleType)
                members = list(getattr(obj, "__all__", []))
            else:
                members = [n for n in vars(obj) if not n.startswith("_")]
        names.update(f"{target}.{m}" for m in members)
    return names


def _by_identity(obj: object) -> bool:
    # a class, function or container is the same object under every name; a str or int is not
    return not isinstance(obj, str | int | float | bool | tuple | frozenset | type(None))


def _private(dotted: str) -> bool:
    return any(p.startswith("_") and not p.endswith("__") for p in dotted.split("."))


def problems(text: str) -> list[str]:
    """What the page gets wrong: unlisted public names, private or unresolvable entries."""
    names = listed_names(text)
    found: list[str] = []
    objects = {}
    for n in sorted(names):
        if _private(n):
            found.append(f"private name listed: {n}")
            continue
        try:
            objects[n] = resolve(n)
        except (ImportError, AttributeError):
            found.append(f"listed but not importable: {n}")
    ids = {id(o) for o in objects.values() if _by_identity(o)}
    modules = {t for k, t, _ in directives(text) if k == "module"}

    def listed(dotted: str, obj: object) -> bool:
        return dotted in names or (_by_identity(obj) and id(obj) in ids)

    for mod_name in PUBLIC_MODULES:
        if mod_name not in modules:
            found.append(f"module without an automodule entry: {mod_name}")
        module = importlib.import_module(mod_name)
        for name in module.__all__:
            if not listed(f"{mod_name}.{name}", getattr(module, name)):
                found.append(f"public name not listed: {mod_name}.{name}")
    for dotted in RESULT_TYPES:
        cls = resolve(dotted)
        assert inspect.isclass(cls)
        if id(cls) not in ids:
            found.append(f"result type not listed: {dotted}")
            continue
        for attr, owner in _public_methods(cls):
            # listed on the result type itself, or (an inherited method: the result protocol's
            # to_numpy) where it is defined
            entries = [n for n, o in objects.items() if o is owner or o is cls]
            if not any(f"{e}.{attr}" in names for e in entries):
                found.append(f"member of a result type not listed: {dotted}.{attr}")
    return found


def _public_methods(cls: type) -> list[tuple[str, type]]:
    """(name, defining class) of the public methods and properties of `cls` from heundisk."""
    out = []
    for attr in dir(cls):
        if attr.startswith("_"):
            continue
        owner = next(k for k in cls.__mro__ if attr in vars(k))
        value = vars(owner)[attr]
        if owner.__module__.startswith("heundisk") and (
            inspect.isfunction(value) or _is_descriptor(value)
        ):
            out.append((attr, owner))
    return out


def _is_descriptor(value: object) -> bool:
    return isinstance(value, property | classmethod | staticmethod)


def test_the_api_page_lists_every_public_name_and_no_private_one():
    assert problems(API.read_text()) == []


def test_sphinx_takes_the_member_lists_as_written():
    # a default "members" in autodoc_default_options makes Sphinx 9 replace every explicit
    # `:members: a, b` list by all members (duplicates under -W): the lists above would lie
    conf = (ROOT / "docs" / "conf.py").read_text()
    defaults = re.search(r"^autodoc_default_options = (\{.*\})$", conf, flags=re.M)
    assert defaults is not None
    assert "members" not in eval(defaults.group(1))  # a literal dict


def test_the_check_fails_on_a_missing_entry_and_on_a_private_one():
    text = API.read_text()
    # one public function of heundisk.steady taken out of its :members: list
    assert re.search(r"\bfrom_v0, ", text), "the page lists heundisk.steady.from_v0"
    broken = re.sub(r"\bfrom_v0, ", "", text, count=1)
    assert "public name not listed: heundisk.steady.from_v0" in problems(broken)
    # the result protocol's to_pandas taken out (every result type inherits it)
    broken = re.sub(r"(autoclass:: heundisk\.results\.Result\n   :members: .*?), to_pandas\b",
                    r"\1", text)  # fmt: skip
    assert broken != text
    missing = "member of a result type not listed: heundisk.solving.table.Table.to_pandas"
    assert missing in problems(broken)
    # a private helper and a stale entry put in
    broken = text + "\n.. autofunction:: heundisk.steady._certify\n"
    broken += "\n.. autoclass:: heundisk.motion.NoSuchClass\n"
    found = problems(broken)
    assert "private name listed: heundisk.steady._certify" in found
    assert "listed but not importable: heundisk.motion.NoSuchClass" in found


@pytest.mark.parametrize("dotted", ["heundisk._lazy", "heundisk.equations._numeric.f"])
def test_a_private_module_or_name_is_private(dotted):
    assert _private(dotted)
    assert not _private("heundisk.__version__")
