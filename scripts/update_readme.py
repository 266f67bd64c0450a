"""Rewrite the outputs of the console examples of the README and the guide pages from real runs
(tests/test_readme.py checks that they match; its PAGES are the pages rewritten here)."""

import re
import shlex
import subprocess
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
PAGES = ("README.md", "docs/cli.md", "docs/motions.md")  # = tests/test_readme.py's PAGES


def run(command: str) -> str:
    argv = shlex.split(command)
    proc = subprocess.run(
        [sys.executable, "-m", "heundisk", *argv[1:]], capture_output=True, text=True, cwd=ROOT
    )
    return (proc.stdout + proc.stderr).rstrip("\n")


def rewrite(match: re.Match) -> str:
    out = []
    for line in match.group(1).splitlines():
        if line.startswith("$ "):
            out += [line, run(line[2:])]
    return "```console\n" + "\n".join(out) + "\n```"


def block(match: re.Match) -> str:
    return rewrite(match) if "$ heundisk" in match.group(1) else match.group(0)


for page in PAGES:
    path = ROOT / page
    path.write_text(re.sub(r"```console\n(.*?)```", block, path.read_text(), flags=re.S))
