"""Sphinx configuration of the heundisk documentation (`make docs`; built with -W by a test)."""

import re

import heundisk

project = "heundisk"
author = "heundisk developers"
copyright = "2026, heundisk developers"
release = version = heundisk.__version__

extensions = [
    "sphinx.ext.autodoc",
    "sphinx.ext.mathjax",
    "sphinx.ext.viewcode",
    "numpydoc",
    "myst_parser",
]
source_suffix = {".rst": "restructuredtext", ".md": "markdown"}
exclude_patterns = ["_build"]
myst_heading_anchors = 3
# the README starts at level 1 and jumps levels once, and links to repository files (benchmark
# results) that are files, not pages
suppress_warnings = ["myst.header", "myst.xref_missing"]

# no default "members": Sphinx 9 replaces an explicit `:members: a, b` list by a default True,
# and api.rst lists each entry (tests/test_api_page.py reads those lists)
autodoc_default_options = {"member-order": "bysource"}
autodoc_typehints = "none"  # numpydoc's Parameters sections carry the types
numpydoc_show_class_members = False
numpydoc_class_members_toctree = False
numpydoc_xref_param_type = False

html_theme = "alabaster"
html_static_path: list[str] = []
html_last_updated_fmt = None


_BARS = re.compile(r"(?<![\\`])\|(?=[^|`\n]+\|)([^|`\n]+)\|")
_LITERAL = re.compile(r"(:math:`[^`]*`|``[^`]*``|`[^`]*`)")  # spans the bars stay in
_TABLE = re.compile(r"^\s*(\|.*\||[+][-=+]+)\s*$")  # a grid or line-block table row


def _escape_absolute_values(app, what, name, obj, options, lines):
    """|x| in a docstring is an absolute value, not a reStructuredText substitution."""
    in_math = False
    for i, line in enumerate(lines):
        stripped = line.strip()
        if stripped.startswith(".. math::"):
            in_math = True
            continue
        if in_math and stripped and not line.startswith((" ", "\t")):
            in_math = False
        if in_math or _TABLE.match(line):
            continue
        parts = _LITERAL.split(line)  # odd indices: literal or math spans, left alone
        for k in range(0, len(parts), 2):
            parts[k] = _BARS.sub(lambda m: "\\|" + m.group(1) + "\\|", parts[k])
        lines[i] = "".join(parts)


def setup(app):
    """Register the docstring filter."""
    app.connect("autodoc-process-docstring", _escape_absolute_values)
