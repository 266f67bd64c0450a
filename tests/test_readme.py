"""Every command the README and the guide pages show is run here, and its output compared.

Console blocks list commands after ``$ ``, each followed by its exact output. The README's
reference sections live in ``docs/`` (:data:`PAGES`); their commands are checked the same way.
The quickstart's ``make demo`` / ``make test`` are what CI runs (``.ci/run``); here the demo's
recipe is checked to be the table the README shows.
"""

import re
import shlex
import subprocess
import sys
from pathlib import Path

import pytest
from _cli import in_a_process, run_cli

ROOT = Path(__file__).resolve().parent.parent
README = (ROOT / "README.md").read_text()
#: The pages whose console examples are run (the README and the guide pages of docs/).
PAGES = ("README.md", "docs/cli.md", "docs/motions.md")


def console_examples(text: str):
    examples = []
    for block in re.findall(r"```console\n(.*?)```", text, flags=re.S):
        current = None
        for line in block.splitlines():
            if line.startswith("$ "):
                current = [line[2:], []]
                examples.append(current)
            elif current is not None:
                current[1].append(line)
    return [(cmd, "\n".join(out)) for cmd, out in examples]


README_EXAMPLES = console_examples(README)
EXAMPLES = [ex for page in PAGES for ex in console_examples((ROOT / page).read_text())]


def test_readme_has_examples():
    assert len(README_EXAMPLES) >= 2
    assert len(EXAMPLES) >= 10


def test_every_page_with_console_examples_is_checked():
    # a guide page with a `$ heundisk` example that PAGES forgot would go unchecked
    shown = {
        str(p.relative_to(ROOT))
        for p in [ROOT / "README.md", *(ROOT / "docs").glob("*.md")]
        if "```console\n$ heundisk" in p.read_text()
    }
    assert shown == set(PAGES)


def _shows_what_the_page_says(run, command, expected):
    argv = shlex.split(command)
    assert argv[0] == "heundisk"
    proc = run(argv[1:])
    shown = proc.stdout + proc.stderr
    assert shown.rstrip("\n") == expected.rstrip("\n")


def _in_a_process(args):
    return subprocess.run(
        [sys.executable, "-m", "heundisk", *args], capture_output=True, text=True, cwd=ROOT
    )


@pytest.mark.parametrize(("command", "expected"), EXAMPLES, ids=[c for c, _ in EXAMPLES])
def test_readme_command_prints_what_the_readme_says(command, expected):
    _shows_what_the_page_says(lambda args: run_cli(*args, cwd=ROOT), command, expected)


# the same through `python -m heundisk`: the first example by default, all in the slow suite
@pytest.mark.parametrize(
    ("command", "expected"), in_a_process(EXAMPLES), ids=[c for c, _ in EXAMPLES]
)
def test_readme_command_in_a_process_prints_what_the_readme_says(command, expected):
    _shows_what_the_page_says(_in_a_process, command, expected)


def test_make_demo_runs_the_table_the_readme_shows():
    makefile = (ROOT / "Makefile").read_text()
    recipe = re.search(r"^demo:.*\n\t\$\(BIN\)/(heundisk .*)$", makefile, flags=re.M).group(1)
    assert any(cmd == recipe for cmd, _ in README_EXAMPLES)
