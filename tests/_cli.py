"""The command line run in this process, read back as a finished process would be.

A fresh ``python -m heundisk`` costs an interpreter and the imports of heundisk (0.3-1 s); the
many bad-input cases of the CLI tests need only what :func:`heundisk.cli.main` does with them:
the exit status, stdout and stderr. :func:`run_cli` gives those as a
:class:`subprocess.CompletedProcess`, so a test reads them the same way. What only a process
shows is kept visible:

* a usage error of argparse is ``SystemExit``: its code is the exit status;
* a warning a process would print (Python's default filters: no DeprecationWarning outside
  ``__main__``) is appended to stderr the way Python prints it, so "one line on stderr" still
  fails when a warning leaks out; heundisk's own DeprecationWarning is an error, as in
  ``pyproject.toml``;
* any other exception propagates: the test fails with its traceback, as the process would have.

Each test file keeps at least one case through a real process (``python -m heundisk``): the
entry point itself is checked there, and the slow suite runs every case that way too.
"""

from __future__ import annotations

import contextlib
import io
import subprocess
import warnings

import pytest

from heundisk.cli import main

# the categories Python's default warning filters hide (outside __main__)
_HIDDEN = (DeprecationWarning, PendingDeprecationWarning, ImportWarning, ResourceWarning)


def run_cli(*args: str, cwd=None) -> subprocess.CompletedProcess:
    """``heundisk ARGS`` in this process; returncode, stdout and stderr as a process gives them."""
    out, err = io.StringIO(), io.StringIO()
    with contextlib.ExitStack() as stack:
        if cwd is not None:
            stack.enter_context(contextlib.chdir(cwd))
        shown = stack.enter_context(warnings.catch_warnings(record=True))
        warnings.resetwarnings()
        warnings.simplefilter("default")
        for category in _HIDDEN:
            warnings.filterwarnings("ignore", category=category)
        warnings.filterwarnings("error", category=DeprecationWarning, module="heundisk")
        stack.enter_context(contextlib.redirect_stdout(out))
        stack.enter_context(contextlib.redirect_stderr(err))
        try:
            code = main(list(args))
        except SystemExit as exc:  # argparse: usage errors (2), --help and --version (0)
            if exc.code is None or isinstance(exc.code, int):
                code = exc.code or 0
            else:  # SystemExit("message"): Python prints it and exits 1
                print(exc.code, file=err)
                code = 1
    printed = "".join(
        warnings.formatwarning(w.message, w.category, w.filename, w.lineno, w.line) for w in shown
    )
    return subprocess.CompletedProcess(
        ["heundisk", *args], code, out.getvalue(), printed + err.getvalue()
    )


def in_a_process(cases: list) -> list:
    """The cases for a run through ``python -m heundisk``: the first by default, all when slow."""
    return [pytest.param(*c, marks=[pytest.mark.slow] if i else []) for i, c in enumerate(cases)]
