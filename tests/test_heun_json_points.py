"""The z column of ``heundisk heun --format json`` follows the rule meta.complex states.

"A column with a complex value holds {"re": x, "im": y} in every row": z did not (a number for
a real point, a string for a complex one), so ``pd.json_normalize`` gave an object column.
The parts are the exact inputs, as JSON numbers when their decimal expansion ends.
"""

import json

import pytest

from heundisk.cli import main

PARS = ["--a", "2", "--q", "0.3", "--alpha", "0.5", "--beta", "1.5", "--gamma", "0.25",
        "--delta", "0.7"]  # fmt: skip


def _rows(capsys, z):
    assert main(["heun", *PARS, "--z", z, "--format", "json", "--dps", "8"]) == 0
    return json.loads(capsys.readouterr().out)["rows"]


def test_a_complex_point_makes_every_z_an_object(capsys):
    rows = _rows(capsys, "0.5,0.2+0.3j,-1/1024j")
    assert [r["z"] for r in rows] == [
        {"re": 0.5, "im": 0},
        {"re": 0.2, "im": 0.3},
        {"re": 0, "im": -0.0009765625},
    ]
    pd = pytest.importorskip("pandas")
    df = pd.json_normalize(rows)
    assert {str(df[c].dtype) for c in ("z.re", "z.im", "value.re", "value.im")} == {"float64"}


def test_real_points_stay_numbers_as_typed(capsys):
    assert [r["z"] for r in _rows(capsys, "0.5,0.25")] == [0.5, 0.25]


def test_a_part_without_a_finite_decimal_stays_exact(capsys):
    assert _rows(capsys, "1/3+0.1j")[0]["z"] == {"re": "1/3", "im": 0.1}
