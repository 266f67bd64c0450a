"""Regenerate the figures the README and the docs pages show (docs/*.png): `make figures`."""

import subprocess
import sys
from pathlib import Path

DOCS = Path(__file__).resolve().parent.parent / "docs"

subprocess.run(
    [
        sys.executable,
        "-m",
        "heundisk",
        "plot",
        "planar",
        "--out",
        str(DOCS / "planar.png"),
        "--points",
        "400",
        "--dps",
        "30",
    ],
    check=True,
)
steady = [sys.executable, "-m", "heundisk", "plot", "steady", "--out", str(DOCS / "steady.png")]
subprocess.run(steady, check=True)
motion = [sys.executable, "-m", "heundisk", "plot", "motion", "--out", str(DOCS / "motion.png")]
subprocess.run([*motion, "--periods", "4"], check=True)
heun = [sys.executable, str(Path(__file__).parent / "heun_figure.py"), str(DOCS)]
subprocess.run(heun, check=True)  # docs/heun.png
# the README's `plot table` example, as a PNG
table = [sys.executable, "-m", "heundisk", "plot", "table", "--disk", "thin,hoop,euler-toy"]
table += ["--solution", "regular,log", "--y", "v0", "--out", str(DOCS / "table.png")]
subprocess.run(table, check=True)
